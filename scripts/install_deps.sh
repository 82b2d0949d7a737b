#!/usr/bin/env bash
# Installs steadymap's build and test dependencies from Debian's archive. Idempotent: runs
# apt-get update + install only when a package is missing. Needs root (or sudo).
set -euo pipefail
PACKAGES=(
  cmake g++ make ccache pkg-config git
  libeigen3-dev libhdf5-dev hdf5-tools
  libpcl-dev pcl-tools liboctomap-dev octomap-tools
  libceres-dev libboost-serialization-dev
  libgtest-dev libgmock-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libtbb-dev libpng-dev
  libzstd-dev liblz4-dev   # the MCAP bag reader and writer's chunk compression (third_party/mcap)
  python3-numpy python3-h5py python3-matplotlib
  pybind11-dev python3-pybind11 python3-dev
  slurm-wlm munge parallel   # the cluster tests: a one-node Slurm cluster, GNU parallel (tests/e2e/cluster_engines.py)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "[steadymap] installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
