#!/usr/bin/env bash
# Installs everything, builds, and runs the whole test suite under Xvfb.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/Scripts/install-dependencies.sh"
"$root/Scripts/build.sh"
build="${HYBRIDVOLUME_BUILD_DIR:-$root/build}"
cd "$build"
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j 2 "$@"
