"""The plugin under MPI (issue 10): neghip as "Hybrid Volume" rendered by `mpiexec -n N pvbatch`
for N = 1, 2, 3; the N-rank images must equal the 1-rank image (at least 50 dB, no pixel off by
more than 4/255). Run by /usr/bin/python3 (numpy, VTK's PNG reader):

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
images = {}
for n in (1, 2, 3):
    output = os.path.join(work, "parallel_%d.png" % n)
    command = [argument("--mpiexec"), "--allow-run-as-root", "--oversubscribe", "-n", str(n),
               argument("--pvbatch"), os.path.join(HERE, "HybridVolumeParallelRender.py"),
               "--plugin", argument("--plugin"), "--data", argument("--data"),
               "--output", output]
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(result.stdout.strip())
    if result.returncode != 0 or not os.path.exists(output):
        print("FAIL %d ranks: pvbatch exited with %d" % (n, result.returncode))
        failures += 1
        continue
    images[n] = read(output).astype(np.float64)
for n in (2, 3):
    if 1 not in images or n not in images:
        continue
    d = images[n] - images[1]
    rmse = math.sqrt(np.mean(d ** 2)) / 255.0
    db = float("inf") if rmse == 0.0 else 20.0 * math.log10(1.0 / rmse)
    largest = int(np.abs(d).max())
    ok = db >= 50.0 and largest <= 4
    print("%s %d ranks against 1: %.1f dB, max %d/255 (at least 50 dB, at most 4/255)"
          % ("ok  " if ok else "FAIL", n, db, largest))
    failures += 0 if ok else 1
print("%d failed checks" % failures)
sys.exit(1 if failures else 0)
