# Sourced by the tools/make_*figures.sh scripts: strict mode, the project root, the build
# directory B (first argument, default build), a scratch directory O and the figure
# directory F.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
B=${1:-build}
O=$(mktemp -d)
F=docs/figures
mkdir -p "$F"
