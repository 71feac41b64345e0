#!/usr/bin/env bash
# Configures and builds slidebeam in build/ (Release, 2 jobs unless JOBS is set).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSLIDEBEAM_NATIVE=ON "$@"
cmake --build build -j"${JOBS:-2}"
