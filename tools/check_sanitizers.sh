#!/usr/bin/env bash
# The unit tests, the scene-loader fuzz regressions among them (tests/fuzz/regressions,
# run by test_fuzz_regressions.cpp), under AddressSanitizer (with leak detection) and
# UndefinedBehaviorSanitizer: a Debug build with the asan preset (CMakePresets.json).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan > /dev/null
cmake --build --preset asan --target unit_tests slidebeam -j"${JOBS:-2}" > build-asan/build.log 2>&1 || {
  tail -30 build-asan/build.log; exit 1; }
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  build-asan/tests/unit_tests --gtest_brief=1
echo "check_sanitizers: unit tests and fuzz regressions pass under ASan and UBSan"
