#!/usr/bin/env bash
# Fails when a C++ file differs from the house style of .clang-format.
# Fix with: clang-format -i $(git ls-files '*.cpp' '*.h')
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format > /dev/null; then
  echo "check_format: clang-format is missing (scripts/install-deps.sh installs it)"; exit 1
fi
files=$(git ls-files '*.cpp' '*.h' 2>/dev/null || find . -name '*.cpp' -o -name '*.h' | grep -v '^./build')
if ! clang-format --dry-run --Werror $files; then
  echo "check_format: the files above are not formatted; run clang-format -i on them"; exit 1
fi
echo "check_format: $(echo "$files" | wc -w) files follow .clang-format"
