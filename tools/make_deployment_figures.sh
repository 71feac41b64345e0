#!/usr/bin/env bash
# Regenerates the figures of docs/validation.md "Retrieval to the end and deployment from
# stowed" (issue 11). Usage: tools/make_deployment_figures.sh [BUILD_DIR]
# (python3-matplotlib; pvbatch + xvfb for the renders)
source "$(dirname "$0")/figure_setup.sh"
run() { "$B/slidebeam" run "$@" --quiet; }
plot() { /usr/bin/python3 tools/plot.py "$@" > /dev/null; }
render() {
  if command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null; then
    xvfb-run -a pvbatch tools/render.py "$@" > /dev/null 2>&1 || xvfb-run -a pvbatch tools/render.py "$@" > /dev/null
  fi
}

# Retrieval of the paper's spaghetti to 8 s (the tip enters the guide about 6.03 s), with
# an energy sensor added to the shipped scene.
sed 's#<sensor name="tip"#<sensor name="energy" energy="1"/>\n  <sensor name="tip"#' \
  models/paper/sliding_spaghetti.xml > "$O/retrieval.xml"
run "$O/retrieval.xml" --set tEnd=8 --out "$O/retrieval"
plot "$O/retrieval/sensors.csv" tip.u1 tip.u2 "tip.u1 - retrieval.u1" -o $F/retrieval_tip.png \
  --title "Spaghetti retrieved to 8 s: tip, and tip minus retrieved end" --ylabel "[m]"
plot "$O/retrieval/sensors.csv" outside.length opening.X -o $F/retrieval_opening.png \
  --title "Retrieval: outside length (0 once the tip is in) and material at the opening" --ylabel "[m]"
plot "$O/retrieval/sensors.csv" energy.kinetic energy.strain energy.work_support energy.work_guide energy.transfer \
  energy.balance -o $F/retrieval_energy.png --title "Retrieval to 8 s: energy account [J]" --ylabel "[J]"
render "$O/retrieval/retrieval.pvd" --overlay --every 4 -o $F/retrieval_snapshots.png

# Deployment from stowed at 1 m/s until 5 m hang out, then held.
run models/demos/spaghetti_deploy.xml --set remesh=2 --out "$O/deploy"
plot "$O/deploy/sensors.csv" tip.y tip.x outside.length -o $F/deploy_tip.png \
  --title "Deployment from stowed: tip position and outside length" --ylabel "[m]"
plot "$O/deploy/sensors.csv" energy.kinetic energy.strain energy.work_load energy.work_support energy.transfer \
  energy.balance -o $F/deploy_energy.png --title "Deployment from stowed: energy account [J]" --ylabel "[J]"
render "$O/deploy/spaghetti_deploy.pvd" --overlay --every 5 -o $F/deploy_snapshots.png
echo "figures written to $F"
