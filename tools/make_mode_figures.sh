#!/usr/bin/env bash
# Regenerates the figures of docs/validation.md "Linearized analysis" (issue 10).
# Usage: tools/make_mode_figures.sh [BUILD_DIR]   (python3-matplotlib; pvbatch + xvfb for the render)
source "$(dirname "$0")/figure_setup.sh"

# Campbell diagram of the pinned-pinned travelling beam against the Galerkin reference.
"$B/slidebeam" study models/benchmarks/travelling_beam_modes.xml --vary v=0:8:0.1 --set n=64 --set modes=5 \
  --out "$O/campbell" --quiet
/usr/bin/python3 tools/travelling_beam_reference.py --v 0:8:0.2 --modes 5 -o "$O/reference.csv"
/usr/bin/python3 tools/campbell.py "$O/campbell" v --modes 5 -o $F/campbell_travelling_beam.png \
  --reference "$O/reference.csv=Galerkin, 40 sine modes" --title "Pinned-pinned travelling beam, P = 0 (SBF, 64 elements)"

# Cantilever, s = 20: bending frequencies against the exact Timoshenko values.
for n in 8 16 32 64 128 256; do
  "$B/slidebeam" run models/benchmarks/cantilever_modes.xml --set s=20 --set n=$n --set modes=10 --out "$O/c$n" --quiet
done
/usr/bin/python3 - "$O" "$F" <<'PY'
import csv, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
o, f = sys.argv[1], sys.argv[2]
s = 20.0
EI, rA, EA = 1.0, 1.0, s * s
GA, rI = 5 / 6 * EA / 2.6, 1 / (s * s)
def det(w):  # the transfer-matrix frequency equation of tests/integration/test_modes_cantilever.cpp
    A = np.array([[0, 1, 0, 0], [-rA * w * w / GA, 0, 0, 1], [0, 0, 0, 1], [0, -GA / EI, (GA - rI * w * w) / EI, 0]])
    lam, V = np.linalg.eig(A)
    F = (V @ np.diag(np.exp(lam)) @ np.linalg.inv(V)).real
    return (F[1, 1] - F[2, 1]) * F[3, 3] - (F[1, 3] - F[2, 3]) * F[3, 1]
exact, w = [], 0.01
while len(exact) < 5:
    if det(w) * det(w + 0.01) < 0:
        a, b = w, w + 0.01
        for _ in range(80):
            m = 0.5 * (a + b)
            a, b = (a, m) if det(a) * det(m) <= 0 else (m, b)
        exact.append(0.5 * (a + b))
    w += 0.01
ns, err = [8, 16, 32, 64, 128, 256], []
for n in ns:
    modes = list(csv.DictReader(open(f"{o}/c{n}/modes.csv")))
    shapes = list(csv.DictReader(open(f"{o}/c{n}/mode_sensors.csv")))
    bend = [float(m["omega"]) for m, sh in zip(modes, shapes) if abs(float(sh["tip.u2.re"])) > abs(float(sh["tip.u1.re"]))]
    err.append([abs(bend[k] / exact[k] - 1) for k in range(5)])
fig, ax = plt.subplots(figsize=(7, 4.5))
for k in range(5):
    ax.loglog(ns, [e[k] for e in err], "o-", ms=4, label=f"mode {k + 1} (exact {exact[k]:.4f} rad/s)")
ax.loglog(ns, [0.5 * (8 / n) ** 2 for n in ns], "k--", lw=0.8, label="slope 2")
ax.set_xlabel("elements"); ax.set_ylabel("|omega / omega_exact - 1|"); ax.grid(alpha=0.3, which="both"); ax.legend(fontsize=8)
ax.set_title("Cantilever, L/r = 20: bending frequencies vs exact Timoshenko")
fig.tight_layout(); fig.savefig(f"{f}/cantilever_modes_convergence.png", dpi=130)
PY

# A mode of the static spaghetti as ParaView draws its series.
"$B/slidebeam" run models/paper/sliding_spaghetti_modes.xml --out "$O/spaghetti" --quiet
if command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null; then
  for k in 1 2; do
    xvfb-run -a pvbatch tools/render.py "$O/spaghetti/sliding_spaghetti_modes_mode$k.pvd" --overlay --every 3 \
      -o $F/spaghetti_mode$k.png > /dev/null 2>&1 ||
      xvfb-run -a pvbatch tools/render.py "$O/spaghetti/sliding_spaghetti_modes_mode$k.pvd" --overlay --every 3 \
        -o $F/spaghetti_mode$k.png > /dev/null
  done
fi
rm -rf "$O"
echo "figures written to $F"
