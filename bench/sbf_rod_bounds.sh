#!/usr/bin/env bash
# What bounds the sliding rod against GEBT (docs/performance.md, "Session 11"): the
# shipped axial rod with the sliding-beam formulation, modified Newton as shipped and full
# Newton (an exact matrix at every iteration), against GEBT on the same mesh; and the
# transport Courant number C = |Ẋ_2| Δt / h of the section at x = 1.5 m, the number of
# elements the material slides through that section per step (Ẋ_2 by differences of the
# sensor x2.X, h the ξ-length of an element of domain d2).
# Usage: bench/sbf_rod_bounds.sh [BUILD_DIR] [n ...] > table.md
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
shift || true
NS=${*:-256 1024 4096}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
sed 's#<dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd"/>#<dynamic integrator="trapezoidal" dt="dt" tEnd="tEnd" newton="full"/>#' \
  models/paper/axial_rod_sbf.xml > "$T/axial_rod_sbf_full.xml"
grep -q 'newton="full"' "$T/axial_rod_sbf_full.xml"
for n in $NS; do
  "$B/slidebeam" run models/paper/axial_rod_sbf.xml --set n="$n" --out "$T/sbf$n" --quiet > /dev/null
  "$B/slidebeam" run "$T/axial_rod_sbf_full.xml" --set n="$n" --out "$T/full$n" --quiet > /dev/null
  "$B/slidebeam" run models/paper/axial_rod_gebt.xml --set n="$n" --out "$T/gebt$n" --quiet > /dev/null
done
/usr/bin/python3 - "$T" $NS <<'PY'
import csv, json, statistics, sys
d, ns = sys.argv[1], [int(x) for x in sys.argv[2:]]
def run(f, n):
    r = json.load(open(f"{d}/{f}{n}/run.json"))
    return r, r["newtonIterations"] / r["steps"], r["jacobianUpdates"] / r["steps"]
print("| n | SBF solves/step (modified) | SBF matrices/step | SBF solves/step, full Newton | GEBT solves/step | C median | C max | ΔC per step, median | ΔC, 90th percentile |")
print("|---|---|---|---|---|---|---|---|---|")
for n in ns:
    _, ms, mm = run("sbf", n)
    _, fs, _ = run("full", n)
    _, gs, _ = run("gebt", n)
    rows = list(csv.DictReader(open(f"{d}/sbf{n}/sensors.csv")))
    t = [float(r["t"]) for r in rows]
    X = [float(r["x2.X"]) for r in rows]
    h = 0.5 / (n // 4)  # domain d2: ξ-length 0.5 m, n/4 elements
    v = [(X[i + 1] - X[i]) / (t[i + 1] - t[i]) for i in range(len(X) - 1)]
    dt = t[1] - t[0]
    C = [abs(x) * dt / h for x in v[10:]]
    dC = [abs(v[i + 1] - v[i]) * dt / h for i in range(10, len(v) - 1)]
    p90 = sorted(dC)[int(0.9 * len(dC))]
    print(f"| {n} | {ms:.2f} | {mm:.3f} | {fs:.2f} | {gs:.2f} | {statistics.median(C):.3f} | {max(C):.2f} | {statistics.median(dC):.4f} | {p90:.4f} |")
PY
