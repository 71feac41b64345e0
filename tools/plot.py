#!/usr/bin/python3
"""Plot sensor histories from slidebeam's sensors.csv files (matplotlib, PNG output).

Usage examples (see README "Figures"):
  tools/plot.py output/sliding_spaghetti/sensors.csv tip.u1 tip.u2 -o tip.png
  tools/plot.py a/sensors.csv=SBF b/sensors.csv=GEBT tip.u1 -o rod.png
  tools/plot.py s.csv tip.u2 -x tip.u1 -o trajectory.png --equal      # trajectory
  tools/plot.py m.csv "mid.u1 - 0.1*t" -o mid.png                     # expressions of columns

Positional arguments are CSV files (optionally FILE=LABEL) followed by the quantities to
plot: column names or Python expressions of column names (numpy available as np).
"""
import argparse
import csv
import os
import re
import sys


def die(msg):
    sys.exit(f"plot.py: {msg}")


try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # pragma: no cover
    die(f"{e}; install python3-matplotlib and python3-numpy (scripts/install-deps.sh) and run with /usr/bin/python3")


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or rows[0][:1] != ["t"]:
        die(f"{path}: not a slidebeam sensors.csv (first column must be t)")
    header = [h.strip() for h in rows[0]]
    data = {h: [] for h in header}
    for r in rows[1:]:
        for h, v in zip(header, r + [""] * (len(header) - len(r))):
            data[h].append(float(v) if v.strip() else np.nan)
    return {h: np.array(v) for h, v in data.items()}


def evaluate(expr, cols, path):
    if expr in cols:
        return cols[expr]
    names = sorted(cols, key=len, reverse=True)
    pattern = re.compile("|".join(re.escape(n) for n in names))
    code = pattern.sub(lambda m: f'c["{m.group(0)}"]', expr)
    try:
        return eval(code, {"np": np, "c": cols, "pi": np.pi})
    except Exception as e:
        die(f"{path}: cannot evaluate '{expr}': {e} (columns: {', '.join(cols)})")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("items", nargs="+", help="CSV files (FILE or FILE=LABEL), then quantities")
    ap.add_argument("-x", default="t", help="abscissa (default t)")
    ap.add_argument("-o", "--output", default="plot.png")
    ap.add_argument("--title", default="")
    ap.add_argument("--xlabel")
    ap.add_argument("--ylabel")
    ap.add_argument("--equal", action="store_true", help="equal axis scales (trajectories)")
    ap.add_argument("--every", type=int, default=1, help="plot every k-th row")
    a = ap.parse_args()
    files = [i for i in a.items if i.split("=")[0].endswith(".csv")]
    quantities = [i for i in a.items if i not in files]
    if not files:
        die("give at least one sensors.csv")
    if not quantities:
        die("give at least one column or expression to plot")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for f in files:
        path, _, label = f.partition("=")
        if not os.path.exists(path):
            die(f"{path}: no such file")
        cols = read_csv(path)
        x = evaluate(a.x, cols, path)[:: a.every]
        for q in quantities:
            y = evaluate(q, cols, path)[:: a.every]
            name = q if len(files) == 1 else (f"{label} {q}" if len(quantities) > 1 else (label or path))
            ax.plot(x, y, label=name, lw=1.2)
    ax.set_xlabel(a.xlabel or (a.x if a.x != "t" else "t [s]"))
    if a.ylabel:
        ax.set_ylabel(a.ylabel)
    if a.equal:
        ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend()
    if a.title:
        ax.set_title(a.title)
    fig.tight_layout()
    fig.savefig(a.output, dpi=130)
    print(a.output)


if __name__ == "__main__":
    main()
