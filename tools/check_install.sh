#!/usr/bin/env bash
# Installs slidebeam as a package (default options: no -march=native) into a temporary
# prefix and builds and runs tests/consumer, a project outside the tree that finds it
# with find_package(slidebeam CONFIG REQUIRED).
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S . -B "$work/package" -DCMAKE_BUILD_TYPE=Release -DSLIDEBEAM_TESTS=OFF -DSLIDEBEAM_BENCH=OFF \
  -DSLIDEBEAM_EXAMPLES=OFF > "$work/configure.log"
cmake --build "$work/package" -j"${JOBS:-2}" > "$work/build.log"
cmake --install "$work/package" --prefix "$work/prefix" > "$work/install.log"
cmake -S tests/consumer -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/consumer.log"
cmake --build "$work/consumer" -j"${JOBS:-2}" >> "$work/consumer.log"
"$work/consumer/consumer"
echo "check_install: the installed package builds and runs a consumer project"
