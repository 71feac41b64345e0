#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install what is missing, build, and run the
# main demo (the dynamic sliding spaghetti), which writes output/sliding_spaghetti/
# sensors.csv and the ParaView series sliding_spaghetti.pvd, then plots the tip history.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./build/slidebeam run models/paper/sliding_spaghetti.xml --out output/sliding_spaghetti
/usr/bin/python3 tools/plot.py output/sliding_spaghetti/sensors.csv tip.u1 tip.u2 \
  -o output/sliding_spaghetti/tip.png --title "Sliding spaghetti: tip displacement"
echo "demo: open output/sliding_spaghetti/sliding_spaghetti.pvd in ParaView"
