#!/usr/bin/env bash
# Regenerates the figures of docs/validation.md from the shipped models and tools.
# Usage: tools/make_figures.sh [BUILD_DIR]   (needs python3-matplotlib; pvbatch + xvfb for renders)
source "$(dirname "$0")/figure_setup.sh"
run() { "$B/slidebeam" run "$@" --quiet; }
plot() { /usr/bin/python3 tools/plot.py "$@" > /dev/null; }
# xvfb-run -a occasionally loses the race for a display: try twice.
render() {
  if command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null; then
    xvfb-run -a pvbatch tools/render.py "$@" > /dev/null 2>&1 || xvfb-run -a pvbatch tools/render.py "$@" > /dev/null
  fi
}

# Axial rod (paper Fig. 4/5): SBF vs GEBT at n = 256, and the fixed sections.
run models/paper/axial_rod_sbf.xml --set n=256 --out "$O/rod_sbf"
run models/paper/axial_rod_gebt.xml --set n=256 --out "$O/rod_gebt"
plot "$O/rod_sbf/sensors.csv=SBF" "$O/rod_gebt/sensors.csv=GEBT" tip.u1 -o $F/axial_rod_tip.png --title "Axial rod, n = 256: tip displacement u1(L, t)" --ylabel "u1 [m]"
plot "$O/rod_sbf/sensors.csv" x1.u1 x2.u1 -o $F/axial_rod_sections.png --title "Axial rod SBF: u1 at the fixed sections x = 1, 1.5 m" --ylabel "u1 [m]"
plot "$O/rod_sbf/sensors.csv" x1.X x2.X -o $F/axial_rod_material.png --title "Axial rod SBF: material point X at the fixed sections" --ylabel "X [m]"

# Sliding spaghetti (paper Fig. 7-9).
run models/paper/sliding_spaghetti.xml --out "$O/spaghetti"
plot "$O/spaghetti/sensors.csv" tip.u1 tip.u2 -o $F/spaghetti_tip.png --title "Sliding spaghetti: tip displacement" --ylabel "[m]"
plot "$O/spaghetti/sensors.csv" tip.u2 -x "tip.u1 + 6" --equal -o $F/spaghetti_trajectory.png --title "Sliding spaghetti: tip trajectory" --xlabel "x [m]" --ylabel "y [m]"
plot "$O/spaghetti/sensors.csv" opening.X outside.length -o $F/spaghetti_opening.png --title "Material point at the opening and outside length" --ylabel "[m]"
render "$O/spaghetti/sliding_spaghetti.pvd" --overlay --every 1 -o $F/spaghetti_snapshots.png

# Axially moving beam (paper Fig. 11-12), three speeds.
for v in 0 0.1 0.2; do run models/paper/axially_moving_beam.xml --set v0=$v --out "$O/mb$v"; done
plot "$O/mb0/sensors.csv=v0=0" "$O/mb0.1/sensors.csv=v0=0.1" "$O/mb0.2/sensors.csv=v0=0.2" mid.u2 -o $F/moving_beam_u2.png --title "Axially moving beam: mid-span deflection" --ylabel "u2(D/2, t) [m]"
/usr/bin/python3 - "$O" "$F" <<'PY'
import sys, csv, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
o, f = sys.argv[1], sys.argv[2]
fig, ax = plt.subplots(figsize=(7, 4.5))
for v in ("0", "0.1", "0.2"):
    rows = list(csv.DictReader(open(f"{o}/mb{v}/sensors.csv")))
    t = [float(r["t"]) for r in rows]
    ax.plot(t, [float(r["mid.u1"]) - float(v) * ti for r, ti in zip(rows, t)], label=f"v0={v}")
ax.set_xlabel("t [s]"); ax.set_ylabel("u1(D/2, t) - v0 t [m]"); ax.grid(alpha=0.3); ax.legend()
ax.set_title("Axially moving beam: mid-span axial displacement relative to the sliding")
fig.tight_layout(); fig.savefig(f"{f}/moving_beam_u1.png", dpi=130)
PY
render "$O/mb0.2/axially_moving_beam.pvd" --overlay -o $F/moving_beam_snapshots.png
# Rigid bodies with beams (issue 4).
run models/benchmarks/spin_up.xml --out "$O/spin"
plot "$O/spin/sensors.csv" tip.y -o $F/spin_up_tip.png --title "Spin-up: tip deflection in the hub frame" --ylabel "y [m]"
run models/benchmarks/pendulum.xml --out "$O/pend"
plot "$O/pend/sensors.csv" rod.phi -o $F/pendulum_angle.png --title "Compound pendulum, theta0 = 2 rad" --ylabel "phi [rad]"
run models/demos/rotating_deployment.xml --out "$O/deploy"
plot "$O/deploy/sensors.csv" tip.y outside.length -o $F/deployment.png --title "Rotating deployment: tip in the hub frame, outside length" --ylabel "[m]"
render "$O/deploy/rotating_deployment.pvd" --overlay --every 3 -o $F/deployment_snapshots.png
run models/demos/vehicle_bridge.xml --out "$O/vehicle"
plot "$O/vehicle/sensors.csv" contact.lambda_transverse -x vehicle.x -o $F/vehicle_contact.png --title "Vehicle on the bridge: contact force" --xlabel "vehicle x [m]" --ylabel "[N]"
run models/benchmarks/moving_load_bridge.xml --out "$O/bridge"
/usr/bin/python3 - "$O" "$F" <<'PY'
import sys, csv, math, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
o, f = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(f"{o}/bridge/sensors.csv")))
t = [float(r["t"]) for r in rows]; w = [float(r["mid.u2"]) for r in rows]
L, EI, rA, P, x0, x1, v = 10, 1e6, 100, -1000, 0.5, 9.5, 20
t1 = (x1 - x0) / v
def mid(s):  # Fryba's modal series, tests/integration/test_moving_load.cpp
    out = 0
    for n in range(1, 61):
        k = n * math.pi / L; om = k * k * math.sqrt(EI / rA); Om = k * v; ph = k * x0
        A = 2 * P / (rA * L) / (om * om - Om * Om)
        q = lambda u: A * (math.sin(Om * u + ph) - math.sin(ph) * math.cos(om * u) - Om / om * math.cos(ph) * math.sin(om * u))
        qd = lambda u: A * (Om * math.cos(Om * u + ph) + om * math.sin(ph) * math.sin(om * u) - Om * math.cos(ph) * math.cos(om * u))
        qn = q(s) if s <= t1 else q(t1) * math.cos(om * (s - t1)) + qd(t1) / om * math.sin(om * (s - t1))
        out += qn * math.sin(n * math.pi / 2)
    return out
fig, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(t, w, label="SBF, n = 64"); ax.plot(t, [mid(s) for s in t], "--", label="modal series (Fryba)")
ax.set_xlabel("t [s]"); ax.set_ylabel("u2(L/2) [m]"); ax.grid(alpha=0.3); ax.legend()
ax.set_title("Moving load, v = 20 m/s: mid-span deflection")
fig.tight_layout(); fig.savefig(f"{f}/moving_load_mid.png", dpi=130)
PY
rm -rf "$O"
echo "figures written to $F"
