#!/usr/bin/env bash
# The SBF scaling table of docs/performance.md (issue 15): the shipped axial rod with the
# sliding-beam formulation and with GEBT on the same mesh, n = 256 ... 16384, run one
# after the other with `slidebeam run` (solver time from run.json, output excluded).
# Usage: bench/sbf_scaling.sh [BUILD_DIR] [n ...] > table.md
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
shift || true
NS=${*:-256 1024 4096 8192 16384}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for n in $NS; do
  for f in sbf gebt; do
    "$B/slidebeam" run "models/paper/axial_rod_$f.xml" --set n="$n" --out "$T/$f$n" > /dev/null 2>&1 || true
  done
done
/usr/bin/python3 - "$T" $NS <<'PY'
import json, sys
d, ns = sys.argv[1], [int(x) for x in sys.argv[2:]]
def rd(f, n):
    r = json.load(open(f"{d}/{f}{n}/run.json"))
    steps = max(r["steps"], 1)
    return r, r["solverSeconds"] / steps / n * 1e9, r["newtonIterations"] / steps
print("| n | SBF status | SBF ns per element and step | SBF Newton/step | SBF Jacobians | SBF halvings | GEBT ns per element and step | GEBT Newton/step | SBF/GEBT |")
print("|---|---|---|---|---|---|---|---|---|")
base = None
for n in ns:
    s, sc, si = rd("sbf", n)
    g, gc, gi = rd("gebt", n)
    base = base or sc
    print(f"| {n} | {s['status']} | {sc:.0f} ({sc/base:.2f}× n={ns[0]}) | {si:.2f} | {s['jacobianUpdates']} | {s['stepHalvings']} | {gc:.0f} | {gi:.2f} | {sc/gc:.2f} |")
PY
