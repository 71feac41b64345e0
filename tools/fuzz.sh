#!/usr/bin/env bash
# Builds the libFuzzer scene-loader target with clang (ASan + UBSan) and runs it, seeded
# with every shipped model. Crashes are written to build-fuzz/crashes/; copy fixed inputs
# to tests/fuzz/regressions/ (the unit test SceneFuzzRegressions replays them).
# Usage: tools/fuzz.sh [SECONDS]   (default 600); FUZZ_FLAGS adds libFuzzer flags, e.g.
# FUZZ_FLAGS="-fork=1 -ignore_crashes=1" to go on after a crash and collect them all.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${1:-600}
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSLIDEBEAM_FUZZ=ON \
  -DSLIDEBEAM_BENCH=OFF -DSLIDEBEAM_NATIVE=OFF > /dev/null
cmake --build build-fuzz -j"${JOBS:-2}" --target fuzz_scene_loader
mkdir -p build-fuzz/corpus build-fuzz/crashes
build-fuzz/tests/fuzz_scene_loader build-fuzz/corpus models/paper models/benchmarks models/demos tests/fuzz/regressions \
  -max_len=16384 -timeout=10 -rss_limit_mb=4096 -max_total_time="$SECONDS_TO_RUN" \
  -artifact_prefix=build-fuzz/crashes/ -print_final_stats=1 ${FUZZ_FLAGS:-}
