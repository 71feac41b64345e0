#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install what is missing, build, and run the
# whole test suite (unit and integration tests through ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
cd build
ctest --output-on-failure -j"${JOBS:-2}" --timeout 1500
