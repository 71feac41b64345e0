#!/usr/bin/python3
"""Reference frequencies of the pinned-pinned travelling beam (the Galerkin expansion of
tests/integration/test_modes_travelling.cpp, docs/theory.md §T-12.2) as a CSV table for
tools/campbell.py --reference: columns v, omega_1..omega_M (Im lambda of the rows with
Im lambda > 0 in increasing |lambda|; a divergent mode has no frequency and is left empty).

Usage: tools/travelling_beam_reference.py --v 0:8:0.05 [--P 0] [--EI 1] [--rhoA 1] [--L 1]
                                          [--modes 4] [--terms 40] -o reference.csv
"""
import argparse
import csv
import numpy as np


def eigenvalues(v, P, EI, mu, L, N):
    j = np.arange(1, N + 1)
    k = j * np.pi / L
    M = np.eye(N) * mu * L / 2
    K = np.diag(((P - mu * v * v) * k**2 + EI * k**4) * L / 2)
    G = np.zeros((N, N))
    for a in range(1, N + 1):
        for b in range(1, N + 1):
            if (a + b) % 2 == 1:
                G[a - 1, b - 1] = 2 * mu * v * a * b * 2.0 / (a * a - b * b)
    A = np.block([[np.zeros((N, N)), np.eye(N)], [-np.linalg.solve(M, K), -np.linalg.solve(M, G)]])
    return np.linalg.eigvals(A)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--v", default="0:8:0.05")
    ap.add_argument("--P", type=float, default=0.0)
    ap.add_argument("--EI", type=float, default=1.0)
    ap.add_argument("--rhoA", type=float, default=1.0)
    ap.add_argument("--L", type=float, default=1.0)
    ap.add_argument("--modes", type=int, default=4)
    ap.add_argument("--terms", type=int, default=40)
    ap.add_argument("-o", "--output", default="reference.csv")
    a = ap.parse_args()
    lo, hi, step = (float(x) for x in a.v.split(":"))
    with open(a.output, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["v"] + [f"omega_{m + 1}" for m in range(a.modes)])
        for v in np.arange(lo, hi + 0.5 * step, step):
            lam = eigenvalues(v, a.P, a.EI, a.rhoA, a.L, a.terms)
            scale = np.abs(lam).max()
            rows = sorted((l for l in lam if l.imag > 1e-9 * scale or abs(l.imag) <= 1e-9 * scale), key=abs)
            om = [l.imag if l.imag > 1e-9 * scale else None for l in rows[: a.modes]]
            w.writerow([f"{v:.6g}"] + ["" if o is None else f"{o:.10g}" for o in om])


if __name__ == "__main__":
    main()
