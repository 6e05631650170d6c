#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds, tests and plots with, if missing.
# Nothing is downloaded at build time; this is the only place packages come from.
set -euo pipefail
packages=(build-essential cmake ninja-build git libeigen3-dev libfmt-dev libgtest-dev libgmock-dev
          googletest libbenchmark-dev libcli11-dev gfortran python3 python3-matplotlib
          clang libclang-rt-14-dev nlohmann-json3-dev pybind11-dev python3-pybind11 python3-dev
          python3-numpy python3-scipy python3-pytest python3-vtk9)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}" ||
    { "${sudo_cmd[@]}" apt-get update && "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; }
fi
