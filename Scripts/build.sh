#!/usr/bin/env bash
# Configures and builds HybridVolume (Release, Ninja) into ./build, with the tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${HYBRIDVOLUME_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON \
  ${HYBRIDVOLUME_DATA:+-DHYBRIDVOLUME_DATA_DIR="$HYBRIDVOLUME_DATA"}
cmake --build "$build" -j "$(nproc)"
