#!/usr/bin/python3
"""The dynamic amplification factor of a simply supported beam crossed by a constant
force (Fryba, "Vibration of solids and structures under moving loads", ch. 1), by the
modal series that tests/integration/test_moving_load.cpp uses as reference: the largest
mid-span deflection while the force crosses from x0 to x1 and during 0.5 s of free
vibration after, divided by the static mid-span deflection P L^3 / (48 EI).

Usage: tools/fryba_daf.py --v 0.5:100:0.5 [-o daf.csv]   (writes v,daf)
"""
import argparse
import sys

try:
    import numpy as np
except ImportError as e:  # pragma: no cover
    sys.exit(f"fryba_daf.py: {e}; install python3-numpy and run with /usr/bin/python3")

L, EI, RHOA, P, X0, X1, MODES = 10.0, 1e6, 100.0, -1000.0, 0.5, 9.5, 60


def mid_history(v, dt=2e-4):
    t1 = (X1 - X0) / v
    t = np.arange(0.0, t1 + 0.5 + dt, dt)
    w = np.zeros_like(t)
    on = t <= t1
    for n in range(1, MODES + 1):
        k = n * np.pi / L
        om, Om, ph = k * k * np.sqrt(EI / RHOA), k * v, k * X0
        A = 2 * P / (RHOA * L) / (om * om - Om * Om)
        q = lambda s: A * (np.sin(Om * s + ph) - np.sin(ph) * np.cos(om * s) - Om / om * np.cos(ph) * np.sin(om * s))
        qd = lambda s: A * (Om * np.cos(Om * s + ph) + om * np.sin(ph) * np.sin(om * s) - Om * np.cos(ph) * np.cos(om * s))
        qn = np.where(on, q(t), q(t1) * np.cos(om * (t - t1)) + qd(t1) / om * np.sin(om * (t - t1)))
        w += qn * np.sin(n * np.pi / 2)
    return w


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--v", default="0.5:100:0.5", help="speeds a:b:step [m/s]")
    ap.add_argument("-o", "--output", default="fryba_daf.csv")
    a = ap.parse_args()
    lo, hi, step = (float(x) for x in a.v.split(":"))
    static = abs(P) * L ** 3 / (48 * EI)
    with open(a.output, "w") as f:
        f.write("v,daf\n")
        for v in np.arange(lo, hi + step / 2, step):
            f.write(f"{v:.12g},{np.max(np.abs(mid_history(v))) / static:.12g}\n")
    print(f"fryba_daf.py: {a.output}")


if __name__ == "__main__":
    main()
