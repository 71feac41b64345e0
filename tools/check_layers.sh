#!/usr/bin/env bash
# Fails when an #include runs against the layering of docs/architecture.md: every layer
# may include only itself and the layers below it.
#   core < output < elements < constraints < solvers < model < scene < apps
# (solvers sit on core and output only: they never see a beam, a guide or a scene).
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A allowed=(
  [core]="core"
  [output]="core output"
  [elements]="core output elements"
  [constraints]="core output elements constraints"
  [solvers]="core output solvers"
  [model]="core output elements constraints solvers model"
  [scene]="core output elements constraints solvers model scene"
  [apps]="core output elements constraints solvers model scene apps"
)
bad=0
for layer in "${!allowed[@]}"; do
  [ -d "$layer" ] || continue
  while IFS= read -r hit; do
    file=${hit%%:*}
    target=$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"$hit")
    [ -n "${allowed[$target]+x}" ] || continue   # not a project layer (tests/, tools/)
    if ! grep -qw "$target" <<<"${allowed[$layer]}"; then
      echo "layer violation: $hit  ($layer may include only: ${allowed[$layer]})"
      bad=1
    fi
  done < <(grep -rnE '^#include "[a-z_]+/' "$layer" --include='*.h' --include='*.cpp' || true)
done
# Only the scene layer may know the XML library.
if grep -rnE '#include <tinyxml2' core output elements constraints solvers model apps 2>/dev/null; then
  echo "layer violation: tinyxml2 outside scene/"; bad=1
fi
# VTK headers stay in one translation unit.
vtk=$(grep -rlE '#include <vtk' core output elements constraints solvers model scene apps | wc -l)
if [ "$vtk" -gt 1 ]; then echo "VTK headers in $vtk translation units (at most 1)"; bad=1; fi
[ $bad -eq 0 ] && echo "check_layers: include graph follows the layers"
exit $bad
