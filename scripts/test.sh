#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install what is missing, build, and run the
# whole test suite: the layering of the includes, the code style, the installed package
# with a consumer project outside the tree, the unit tests and fuzz regressions under
# ASan and UBSan, and the unit and integration tests (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./tools/check_layers.sh
./tools/check_format.sh
./scripts/build.sh
./tools/check_install.sh
./tools/check_sanitizers.sh
cd build
ctest --output-on-failure -j"${JOBS:-2}" --timeout 1500
