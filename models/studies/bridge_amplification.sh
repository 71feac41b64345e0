#!/usr/bin/env bash
# The dynamic amplification factor of models/benchmarks/moving_load_bridge.xml for 200
# speeds from 0.5 to 100 m/s: max|mid.u2| over the crossing and 0.5 s after, divided by
# the static mid-span deflection P L^3/(48 EI) = 0.0208333 m, against the modal (Fryba)
# solution. Extra arguments go to `slidebeam study` (e.g. -j 2, --resume).
#   models/studies/bridge_amplification.sh            # writes output/studies/bridge_amplification/
#   mpirun -n 8 --hostfile H ... works too: see the README, "Studies on a cluster".
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
OUT=${OUT:-output/studies/bridge_amplification}
${LAUNCH:-} "$BUILD/slidebeam" study models/benchmarks/moving_load_bridge.xml --vary v=0.5:100:0.5 --set n=32 --set dt=5e-4 \
  --reduce 'daf=max(abs(mid.u2))/(1000*10^3/(48*1e6))' --keep none --out "$OUT" "$@"
/usr/bin/python3 tools/fryba_daf.py --v 0.5:100:0.5 -o "$OUT/fryba_daf.csv"
/usr/bin/python3 tools/study_plot.py "$OUT/study.csv" v daf --reference "$OUT/fryba_daf.csv=modal series (Fryba)" \
  --xlabel "speed v [m/s]" --ylabel "max |w(L/2)| / w_static" --title "Moving load on a simply supported bridge" \
  -o "$OUT/amplification.png"
