#!/usr/bin/env bash
# Installs the Debian 12 packages servotree builds and runs with. Run as root.
# One list for every part of the project, so the README, CI and a new machine agree.
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: run as root (e.g. sudo $0)" >&2
  exit 2
fi
packages=(
  # build tools
  build-essential cmake ninja-build pkg-config git
  # engine/: XML parser; ZeroMQ for live monitoring in Groot2; tests and benchmarks
  libtinyxml2-dev cppzmq-dev libzmq3-dev libgtest-dev libgmock-dev libbenchmark-dev
  # servo/: geometry, vision, demo manifests
  libeigen3-dev libopencv-dev libopencv-contrib-dev nlohmann-json3-dev libpcl-dev
  # sim/: physics, inverse kinematics, headless rendering
  libbullet-dev libnlopt-dev libnlopt-cxx-dev
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  # servotree eval: plots; a single-node Slurm for the sharded evaluation and its test
  gnuplot-nox slurm-wlm munge
)
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${packages[@]}"
