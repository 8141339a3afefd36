"""The plugin under MPI (issue 10): neghip as "Hybrid Volume" rendered by `mpiexec -n N pvbatch`
for N = 1, 2, 3; the N-rank images must equal the 1-rank image (at least 50 dB, no pixel off by
more than 4/255). Then a 3 x 3 x 3-point part of it on 3 ranks, where one rank holds only ghost
cells (nothing of its own): it must draw nothing, the image again that of 1 rank. Cell scalars
(PointDatatoCellData) on 2 ranks. A thin 3 x 3 x 25-point part on 3 ranks, point and cell scalars:
its grazing rays cross the seams inside steps where the gradient vanishes, so a step cut by a seam
must be shaded as the whole ray shades it. Run by /usr/bin/python3 (numpy, VTK's PNG reader):

TestHybridVolumeParallel.py --pvbatch PVBATCH --mpiexec MPIEXEC --plugin HybridVolume.so
  --data DIR --work DIR
"""
import math
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

HERE = os.path.dirname(os.path.abspath(__file__))


def argument(name):
    return sys.argv[sys.argv.index(name) + 1]


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h = image.GetDimensions()[:2]
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]


failures = 0
work = argument("--work")
os.makedirs(work, exist_ok=True)


def render(n, name, extra):
    global failures
    output = os.path.join(work, "parallel_%s_%d.png" % (name, n))
    command = [argument("--mpiexec"), "--allow-run-as-root", "--oversubscribe", "-n", str(n),
               argument("--pvbatch"), os.path.join(HERE, "HybridVolumeParallelRender.py"),
               "--plugin", argument("--plugin"), "--data", argument("--data"),
               "--output", output] + extra
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(result.stdout.strip())
    if result.returncode != 0 or not os.path.exists(output) or "ERR" in result.stdout:
        print("FAIL %s, %d ranks: pvbatch exited with %d" % (name, n, result.returncode))
        failures += 1
        return None
    return read(output).astype(np.float64)


def compare(name, n, image, serial):
    global failures
    if image is None or serial is None:
        return
    d = image - serial
    rmse = math.sqrt(np.mean(d ** 2)) / 255.0
    db = float("inf") if rmse == 0.0 else 20.0 * math.log10(1.0 / rmse)
    largest = int(np.abs(d).max())
    ok = db >= 50.0 and largest <= 4 and serial.max() > 40
    print("%s %s, %d ranks against 1: %.1f dB, max %d/255 (at least 50 dB, at most 4/255)"
          % ("ok  " if ok else "FAIL", name, n, db, largest))
    failures += 0 if ok else 1


serial = render(1, "neghip", [])
for n in (2, 3):
    compare("neghip", n, render(n, "neghip", []), serial)
cells = ["--cells"]
compare("cell scalars", 2, render(2, "cells", cells), render(1, "cells", cells))
small = ["--voi", "20,22,20,22,30,32"]
compare("3x3x3 part, an empty rank", 3, render(3, "small", small), render(1, "small", small))
for name, extra in (("thin part", []), ("thin part, cell scalars", ["--cells"])):
    thin = ["--voi", "20,22,20,22,5,29"] + extra
    compare(name, 3, render(3, name.replace(" ", "_").replace(",", ""), thin),
            render(1, name.replace(" ", "_").replace(",", ""), thin))
sphere = ["--sphere"]
compare("an opaque sphere through the volume", 2, render(2, "sphere", sphere),
        render(1, "sphere", sphere))
print("%d failed checks" % failures)
sys.exit(1 if failures else 0)
