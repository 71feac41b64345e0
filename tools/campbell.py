#!/usr/bin/python3
"""Campbell diagram: the frequencies of an eigen analysis against a swept parameter,
with divergence and flutter marked (matplotlib, PNG output).

Usage:
  slidebeam study MODEL --vary v=0:4:0.05 --out DIR        (every run writes modes.csv)
  tools/campbell.py DIR PARAM [--modes N] [-o campbell.png] [--csv table.csv]
                    [--reference FILE.csv=LABEL] [--hz] [--title T]

DIR is a study directory (study.csv and runs/<run>/modes.csv, kept by the default
--keep sensors). Every mode row of modes.csv is a point: Im(lambda) = omega [rad/s] (or Hz
with --hz) against PARAM. A mode that is not stable is drawn red: divergence where
lambda is real and positive (omega = 0, its growth rate Re(lambda) is drawn as a cross
on a second axis), flutter where a complex pair has Re(lambda) > 0. --reference adds
points from a CSV file whose first column is PARAM and the others frequencies (for
example the Galerkin solution printed by the tests). --csv writes the points read.
"""
import argparse
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # pragma: no cover
    sys.exit(f"campbell.py: {e}; install python3-matplotlib (scripts/install-deps.sh) and run with /usr/bin/python3")


def read_modes(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    need = ["mode", "real", "imag", "omega", "stable"]
    if rows and any(c not in rows[0] for c in need):
        sys.exit(f"campbell.py: {path} lacks one of the columns {', '.join(need)}")
    return [{k: float(r[k]) for k in need} for r in rows]


def runs_of(directory, param):
    """(value of param, path of modes.csv) of every completed run."""
    study = os.path.join(directory, "study.csv")
    out, skipped = [], 0
    if os.path.exists(study):
        with open(study, newline="") as f:
            rows = list(csv.DictReader(f))
        if rows and param not in rows[0]:
            sys.exit(f"campbell.py: {study} has no parameter column '{param}' (columns: {', '.join(rows[0])})")
        for r in rows:
            path = os.path.join(directory, "runs", r["run"], "modes.csv")
            if r.get("status") != "completed" or not os.path.exists(path):
                skipped += 1
                continue
            out.append((float(r[param]), path))
    else:
        sys.exit(f"campbell.py: {directory} is not a study directory (no study.csv)")
    if not out:
        sys.exit(f"campbell.py: no completed run with modes.csv in {directory}")
    return sorted(out), skipped


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("param")
    ap.add_argument("--modes", type=int, default=0, help="rows of modes.csv per run to draw (0: all)")
    ap.add_argument("-o", "--output", default="campbell.png")
    ap.add_argument("--csv", help="write the points as a table")
    ap.add_argument("--reference", action="append", default=[])
    ap.add_argument("--hz", action="store_true", help="frequency in Hz instead of rad/s")
    ap.add_argument("--title")
    a = ap.parse_args()
    runs, skipped = runs_of(a.dir, a.param)
    unit = 1 / (2 * 3.141592653589793) if a.hz else 1.0
    stable, flutter, divergence, table = [], [], [], []
    for x, path in runs:
        rows = read_modes(path)
        for r in rows[: a.modes or None]:
            table.append((x, r["mode"], r["real"], r["imag"], r["stable"]))
            if r["stable"]:
                if r["omega"] > 0:  # a decaying real eigenvalue has no frequency to draw
                    stable.append((x, r["omega"] * unit))
            elif abs(r["imag"]) > 0:
                flutter.append((x, r["omega"] * unit))
            else:
                divergence.append((x, r["real"]))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot([p[0] for p in stable], [p[1] for p in stable], "k.", ms=3, label="stable")
    if flutter:
        ax.plot([p[0] for p in flutter], [p[1] for p in flutter], "r^", ms=4, label="flutter (Re $\\lambda$ > 0)")
    if divergence:
        xs = sorted({p[0] for p in divergence})
        ax.axvspan(xs[0], xs[-1], color="r", alpha=0.08, label="divergence (real $\\lambda$ > 0)")
        ax2 = ax.twinx()
        ax2.plot([p[0] for p in divergence], [p[1] for p in divergence], "rx", ms=4)
        ax2.set_ylabel("divergence growth rate Re $\\lambda$ [1/s]", color="r")
    for ref in a.reference:
        path, _, label = ref.partition("=")
        with open(path, newline="") as f:
            data = [row for row in csv.reader(f)][1:]
        for k in range(1, len(data[0]) if data else 1):
            pts = [(float(d[0]), float(d[k]) * unit) for d in data if d[k] != ""]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", mfc="none", mec="tab:blue", ms=5, mew=0.7,
                    label=(label or path) if k == 1 else None)
    ax.set_xlabel(a.param)
    ax.set_ylabel("frequency [Hz]" if a.hz else "$\\omega$ = Im $\\lambda$ [rad/s]")
    ax.set_title(a.title or f"Campbell diagram ({len(runs)} runs)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow([a.param, "mode", "real", "imag", "stable"])
            w.writerows(table)
    print(f"campbell.py: {a.output} ({len(runs)} runs, {len(divergence)} divergent and {len(flutter)} fluttering "
          f"mode points" + (f", {skipped} failed runs left out" if skipped else "") + ")")


if __name__ == "__main__":
    main()
