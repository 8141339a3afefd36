#!/usr/bin/env bash
# Installs what HybridVolume builds, tests and renders with on Debian 12: ParaView 5.11's VTK
# (C++ headers, CMake package, Python), GLM, GLEW and MPI headers (needed by that CMake package),
# Xvfb for rendering without a display, Google Benchmark (the optional kernel microbenchmark),
# the compilers and tools, and Python's venv module (the benchmark puts the optimised pip-wheel
# VTK peers in a virtual environment of their own).
set -euo pipefail
packages=(
  build-essential cmake ninja-build git
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools
  libglm-dev libglew-dev libopenmpi-dev
  xvfb xauth
  libbenchmark-dev
  python3-numpy python3-matplotlib python3-venv
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: everything is installed"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-dependencies: installing ${missing[*]}"
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
