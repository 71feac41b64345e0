#!/usr/bin/python3
"""Plot a reduction of a study against a parameter (matplotlib, PNG output).

Usage:
  tools/study_plot.py DIR/study.csv PARAM REDUCTION [--by PARAM2] [-o out.png]
                      [--reference FILE.csv=LABEL] [--title T] [--xlabel X] [--ylabel Y]

One curve per value of --by (e.g. the mesh); failed runs are left out (and counted).
--reference adds a curve from a CSV file whose first two columns are x and y (for
example the modal solution written by tools/fryba_daf.py).
"""
import argparse
import csv
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # pragma: no cover
    sys.exit(f"study_plot.py: {e}; install python3-matplotlib (scripts/install-deps.sh) and run with /usr/bin/python3")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("x")
    ap.add_argument("y")
    ap.add_argument("--by")
    ap.add_argument("--reference", action="append", default=[])
    ap.add_argument("-o", "--output", default="study.png")
    ap.add_argument("--title")
    ap.add_argument("--xlabel")
    ap.add_argument("--ylabel")
    a = ap.parse_args()
    with open(a.study, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"study_plot.py: {a.study} has no runs")
    for c in [a.x, a.y] + ([a.by] if a.by else []):
        if c not in rows[0]:
            sys.exit(f"study_plot.py: {a.study} has no column '{c}' (columns: {', '.join(rows[0])})")
    curves, failed = {}, 0
    for r in rows:
        if r["status"] != "completed" or r[a.y] == "":
            failed += 1
            continue
        curves.setdefault(r[a.by] if a.by else None, []).append((float(r[a.x]), float(r[a.y])))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, pts in sorted(curves.items(), key=lambda kv: (kv[0] is None, float(kv[0]) if kv[0] else 0)):
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], ".-", ms=3, label=f"{a.by} = {key}" if a.by else a.y)
    for ref in a.reference:
        path, _, label = ref.partition("=")
        with open(path, newline="") as f:
            data = [row for row in csv.reader(f)][1:]
        ax.plot([float(d[0]) for d in data], [float(d[1]) for d in data], "k--", lw=1, label=label or path)
    ax.set_xlabel(a.xlabel or a.x)
    ax.set_ylabel(a.ylabel or a.y)
    if a.title:
        ax.set_title(a.title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print(f"study_plot.py: {a.output} ({sum(len(p) for p in curves.values())} runs" +
          (f", {failed} failed or empty left out" if failed else "") + ")")


if __name__ == "__main__":
    main()
