#!/usr/bin/env bash
# Installs the Debian 12 packages slidebeam needs, only when some are missing.
# Build against ParaView's own VTK (paraview-dev): python3-paraview conflicts with
# libvtk9-dev, see docs/architecture.md "Dependencies".
set -euo pipefail
PKGS=(
  cmake g++ make pkg-config
  libeigen3-dev libtinyxml2-dev libsuitesparse-dev
  paraview-dev python3-paraview xvfb xauth
  libgtest-dev libmuparser-dev libcli11-dev libbenchmark-dev
  python3-matplotlib python3-numpy
  clang-format
  libopenmpi-dev openmpi-bin
  libspectra-dev
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
