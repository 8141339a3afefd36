#!/usr/bin/env bash
# Screenshot of the ParaView GUI showing "Hybrid Volume" and its property group, under a private
# Xvfb: Documentation/images/paraview_hybrid_volume.png.
#   Scripts/paraview/paraview_gui_screenshot.sh [build dir] [data dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$here/../.."
build="${1:-$root/build}"
export HYBRIDVOLUME_PLUGIN="$build/lib/paraview-5.11/plugins/HybridVolume/HybridVolume.so"
export HYBRIDVOLUME_DATA="${2:-$root/../shared/data}"
display=":$((70 + RANDOM % 20))"
Xvfb "$display" -screen 0 1600x1800x24 -noreset >/dev/null 2>&1 &
xvfb=$!
sleep 2
DISPLAY="$display" PYTHONPATH="$build/lib/python3.11/site-packages" \
  paraview --dr --script="$here/gui_scene.py" >/dev/null 2>&1 &
gui=$!
sleep 35
/usr/bin/python3 "$here/resize_window.py" "$display" 1400 1700
sleep 8
/usr/bin/python3 - "$display" "$root/Documentation/images/paraview_hybrid_volume.png" <<'PY'
import sys
from PIL import Image, ImageGrab
im = ImageGrab.grab(xdisplay=sys.argv[1])
im = im.crop(im.convert("L").point(lambda p: 255 if p > 0 else 0).getbbox()).convert("RGB")
im = im.resize((im.width * 7 // 10, im.height * 7 // 10), Image.LANCZOS)
im.quantize(colors=192, method=Image.Quantize.MEDIANCUT).save(sys.argv[2], optimize=True)
print("Wrote", sys.argv[2])
PY
kill "$gui" || true
sleep 1
kill "$xvfb" || true
