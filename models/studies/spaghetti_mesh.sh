#!/usr/bin/env bash
# The mesh convergence of the static sliding spaghetti (the paper's Table 3) as one
# study: the meshes of spaghetti_mesh.csv (1/5 of the elements inside the guide), with
# and without the guide-opening term; the tip displacement of each. Converged values
# (docs/theory.md §T-11.2): u1 = -0.548784, u2 = -2.144722 with the term,
# -0.548704, -2.145017 without.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
OUT=${OUT:-output/studies/spaghetti_mesh}
"$BUILD/slidebeam" study models/paper/sliding_spaghetti_static.xml --vary @models/studies/spaghetti_mesh.csv \
  --vary opening_term=1,0 --reduce 'tip_u1=last(tip.u1)' --reduce 'tip_u2=last(tip.u2)' \
  --reduce 'opening_X=last(opening.X)' --keep none --out "$OUT" "$@"
/usr/bin/python3 tools/study_plot.py "$OUT/study.csv" n_out tip_u2 --by opening_term \
  --xlabel "elements outside the guide" --ylabel "tip u2 [m]" -o "$OUT/tip_u2.png"
column -s, -t < "$OUT/study.csv" | cut -c1-160
