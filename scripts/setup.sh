#!/usr/bin/env bash
# Installs every Debian 12 package gsdem's build, tests and benchmarks need.
# Idempotent: when everything is already installed it returns in a second or two.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config ccache
  # solver
  libeigen3-dev libcli11-dev catch2 libyaml-cpp-dev nlohmann-json3-dev libomp-dev
  # a run on several ranks (mpirun) and its tests
  libopenmpi-dev openmpi-bin
  # ParaView (bundled VTK, Catalyst, pvpython) and what its CMake config searches for (docs/architecture.md)
  paraview paraview-dev python3-paraview
  qtbase5-dev libqt5opengl5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev
  libboost-dev libexpat1-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev libhdf5-openmpi-dev libjpeg-dev
  liblz4-dev liblzma-dev libxml2-dev mpi-default-dev libnetcdf-dev libgl-dev libglu1-mesa-dev
  libpng-dev libpython3-dev libtheora-dev libtiff-dev libx11-dev libxt-dev zlib1g-dev
  libdouble-conversion-dev libutfcpp-dev python3-mpi4py libjsoncpp-dev libprotobuf-dev
  libcgns-dev libpugixml-dev libfmt-dev
  # the mutated-scene test (tests/fuzz/); the study figures (pipelines/figures/, matplotlib in pvpython)
  python3 python3-yaml python3-matplotlib
  # the Python module (python/: import gsdem) and its tests
  pybind11-dev python3-numpy python3-pytest
  # off-screen rendering for pvpython tests
  xvfb xauth libgl1-mesa-dri
  # where a step's time goes (bench/profile.sh, bench/pass_scale.sh)
  linux-perf
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
