#!/usr/bin/env bash
# Installs the Debian 12 packages Formation Designer needs (as root), then
# configures and builds everything into build/. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config
  qt6-base-dev libqt6svg6-dev libgl-dev
  libqcustomplot-dev
  libeigen3-dev libboost-graph-dev libmuparser-dev nlohmann-json3-dev
  googletest libgtest-dev libbenchmark-dev
  libtbb-dev
  clang libclang-rt-14-dev clang-format
  libhdf5-dev python3-h5py python3-numpy python3-scipy
  pybind11-dev python3-dev python3-pytest python3-matplotlib
  python3-distributed
  python3-xarray python3-tqdm python3-pandas
  python3-setuptools python3-wheel python3-pybind11 python3-venv python3-pip
  ffmpeg poppler-utils
  help2man bash-completion libssl-dev shared-mime-info python3-yaml
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
# FD_CMAKE_ARGS: more configure options, e.g. FD_CMAKE_ARGS="-DFD_WERROR=ON" (.ci/run).
# shellcheck disable=SC2086
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo ${FD_CMAKE_ARGS:-}
cmake --build build -j"$jobs"
