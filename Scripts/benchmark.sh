#!/usr/bin/env bash
# Installs everything, builds, and runs the benchmark: the quick run by default (about 5 minutes,
# results in Testing/Benchmarks/results-quick/), or the full run with --full (about 2.5 hours,
# results in Testing/Benchmarks/results/), or with --features the features of a drop-in mapper
# (MIP, cropping, two components; about 10 minutes, Testing/Benchmarks/results-features/). The first run also creates the virtual environment of
# the optimised peers (pip vtk==9.7.2 and numpy, in ~/.cache/hybridvolume/ unless --peer-venv
# says otherwise). Further options go to benchmark.py (see its --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/Scripts/install-dependencies.sh"
"$root/Scripts/build.sh"
build="${HYBRIDVOLUME_BUILD_DIR:-$root/build}"
mode=(--quick)
if [ "${1:-}" = "--full" ]; then
  mode=()
  shift
elif [ "${1:-}" = "--features" ]; then
  mode=(--features)
  shift
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" /usr/bin/python3 \
  "$root/Testing/Benchmarks/benchmark.py" --build-dir "$build" "${mode[@]}" "$@"
