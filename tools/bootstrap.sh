#!/usr/bin/env bash
# Installs the Debian packages sphlua needs to build, test and post-process,
# only when one is missing (so a configured machine pays nothing).
set -euo pipefail
pkgs=(cmake ninja-build g++ make pkg-config liblua5.4-dev libeigen3-dev libhdf5-dev catch2
      nlohmann-json3-dev libfmt-dev libcli11-dev python3 python3-h5py python3-matplotlib
      python3-numpy python3-scipy hdf5-tools lua5.4 python3-dev python3-pybind11)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "bootstrap: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
