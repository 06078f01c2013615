#!/usr/bin/env bash
# Installs every Debian 12 package that fishsim's build, tests and tools need.
# Idempotent: when all packages are present it changes nothing and touches no network.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev          # sim
  libyaml-cpp-dev        # config
  libcli11-dev           # fishsim CLI
  nlohmann-json3-dev     # summary JSON (world, fishsim)
  libtbb-dev             # world: fish stepped on threads (oneTBB)
  libpagmo-dev           # tune: CMA-ES (pagmo 2)
  libnlopt-cxx-dev       # tune: Nelder-Mead, Sbplx (NLopt)
  libopenmpi-dev openmpi-bin  # tune, sweep: trials over MPI ranks (optional in CMake; the tune_mpi test)
  libgtest-dev           # tests
  libbenchmark-dev       # bench
  libglm-dev libstb-dev  # render: matrices, PNG/JPEG
  libegl-dev libopengl-dev libgl-dev libglx-dev libegl-mesa0 libglx-mesa0 libgl1-mesa-dri  # GL
  libglfw3-dev libimgui-dev  # fishsim view
  ffmpeg                 # fishsim render --video
  xvfb xauth             # the viewer's test (xvfb-run)
  clang-14 libclang-rt-14-dev valgrind  # tools/reliability.sh: ASan, UBSan, libFuzzer, memcheck
  jq                     # tools/reliability.sh: reads ctest's and GoogleTest's JSON
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module and its tests
  python3-matplotlib     # tools/python_sweep.py (the figure of docs/python.md)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
