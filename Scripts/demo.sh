#!/usr/bin/env bash
# Installs everything, builds, and renders a real data set to hybridvolume.png, printing the
# per-pass times of each frame (the camera turns a little between frames, so that each casts its
# rays; --turn 0 keeps it still and the frames after the first are labelled reused) and the rays
# and samples of the last ray-cast frame.
# Usage: Scripts/demo.sh [volume.vti|.mha|.mhd|.nrrd] [HybridVolumeRender options]
# Without a volume it renders ../shared/data/aneurism.vti (or $HYBRIDVOLUME_DATA/aneurism.vti).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/Scripts/install-dependencies.sh"
"$root/Scripts/build.sh"
build="${HYBRIDVOLUME_BUILD_DIR:-$root/build}"
if [ $# -eq 0 ]; then
  set -- --output hybridvolume.png
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$build/bin/HybridVolumeRender" "$@"
