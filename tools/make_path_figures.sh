#!/usr/bin/env bash
# Regenerates the figures of docs/validation.md "Path following" (issue 12).
# Usage: tools/make_path_figures.sh [BUILD_DIR]   (python3-matplotlib; pvbatch + xvfb for the render)
source "$(dirname "$0")/figure_setup.sh"
for n in 10 40; do
  "$B/slidebeam" run models/benchmarks/lee_frame.xml --set n=$n --set step=100 --out "$O/lee$n" --quiet
done
/usr/bin/python3 - "$O" "$F" <<'PY'
import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
o, f = sys.argv[1], sys.argv[2]
# Turning points of the shooting reference (tests/integration/test_lee_frame.cpp).
ref = [(18544.528, 26.879, -48.755, "P_max"), (-9392.489, 90.177, -58.225, "P_min"), (11943.279, 61.728, -61.016, "snap-back")]
fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
for n, style in (("10", "--"), ("40", "-")):
    rows = list(csv.DictReader(open(f"{o}/lee{n}/sensors.csv")))
    P = [float(r["lambda"]) for r in rows]
    ax[0].plot([-float(r["load_point.u2"]) for r in rows], P, style, marker=".", ms=3, label=f"{n} elements per member")
    ax[1].plot([float(r["load_point.u1"]) for r in rows], P, style, marker=".", ms=3, label=f"{n} elements per member")
for P, u1, u2, label in ref:
    ax[0].plot(-u2, P, "ko", mfc="none", ms=8)
    ax[1].plot(u1, P, "ko", mfc="none", ms=8)
ax[0].plot([], [], "ko", mfc="none", label="shooting reference: turning points")
for a, x in zip(ax, ("-u2 (vertical, downward) of the load point", "u1 (horizontal) of the load point")):
    a.set_xlabel(x); a.set_ylabel("P = lambda"); a.grid(alpha=0.3); a.legend(fontsize=8)
fig.suptitle("Lee's frame traced by arc length")
fig.tight_layout(); fig.savefig(f"{f}/lee_frame_path.png", dpi=130)
PY
if command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null; then
  xvfb-run -a pvbatch tools/render.py "$O/lee40/lee_frame_path.pvd" --overlay --every 4 -o $F/lee_frame_shapes.png > /dev/null 2>&1 ||
    xvfb-run -a pvbatch tools/render.py "$O/lee40/lee_frame_path.pvd" --overlay --every 4 -o $F/lee_frame_shapes.png > /dev/null
fi
rm -rf "$O"
echo "figures written to $F"
