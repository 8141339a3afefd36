"""Runs a complete VTK volume program (Programs/<name>.py) as a user would, with this mapper, and
again with VTK's own mapper swapped in on its one import line (the program is otherwise
unedited), and checks:

- the image equals the program's baseline (VTK-style regression, at least 45 dB: the same code
  gives the same image; llvmpipe's rasterisation of geometry and pass 1 may differ in a few pixels);
- no error or warning from this mapper;
- where the program has one volume and no other props, the image is within 40 dB of the reference
  (optical model), and at least as close to VTK's image as the reference is (within 1 dB): what
  differs from VTK is VTK's own departure from the model;
- otherwise the picture is the same as VTK's (at least 25 dB, RMSE 14/255: the same objects, in
  the same places and colours; VTK's mappers step 1 voxel by default where this one steps 1/2).

Usage: TestDropInPrograms.py -D <data> --program <name> [--peer <VTK mapper class>]
       [--make-baseline]   (writes Baseline/<name>.png from this mapper's image)
"""
import math
import os
import sys

import numpy as np
import vtk  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

from hybridvolume import vtkHybridVolumeReference

HERE = os.path.dirname(os.path.abspath(__file__))
OURS = "from hybridvolume import vtkHybridVolumeMapper as VolumeMapper"
PEERS = {
    "vtkGPUVolumeRayCastMapper": "from vtkmodules.vtkRenderingVolume import "
                                 "vtkGPUVolumeRayCastMapper as VolumeMapper",
    "vtkFixedPointVolumeRayCastMapper": "from vtkmodules.vtkRenderingVolume import "
                                        "vtkFixedPointVolumeRayCastMapper as VolumeMapper",
}


def argument(flag, default=None):
    return sys.argv[sys.argv.index(flag) + 1] if flag in sys.argv else default


def run(path, import_line):
    """Executes the program with `import_line` for its mapper; returns its namespace and the
    window's RGB pixels."""
    source = open(path).read()
    if source.count(OURS) != 1:
        raise SystemExit("FAIL %s must choose its mapper on one line: %s" % (path, OURS))
    namespace = {"__name__": "dropin", "__file__": path}
    exec(compile(source.replace(OURS, import_line), path, "exec"), namespace)
    window = namespace["renWin"]
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    w, h = window.GetSize()
    pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(h, w, 3).copy()
    return namespace, pixels, grab.GetOutput()


def psnr(a, b):
    rmse = math.sqrt(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)) / 255.0
    return float("inf") if rmse == 0.0 else 20.0 * math.log10(1.0 / rmse)


failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    sys.stdout.flush()
    failures += 0 if ok else 1


def main():
    os.environ["HYBRIDVOLUME_DATA"] = argument("-D", os.path.join(HERE, "../../../shared/data"))
    name = argument("--program")
    path = os.path.join(HERE, "Programs", name + ".py")
    baseline = os.path.join(HERE, "Baseline", name + ".png")

    messages = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(messages)
    namespace, ours, ours_image = run(path, OURS)
    output = messages.GetOutput()
    check("vtkHybridVolumeMapper" not in output,
          "%s: no error or warning from the mapper%s" % (name, (":\n" + output) if output else ""))

    if "--make-baseline" in sys.argv:
        writer = vtkPNGWriter()
        writer.SetFileName(baseline)
        writer.SetInputData(ours_image)
        writer.Write()
        print("wrote %s" % baseline)
    reader = vtkPNGReader()
    reader.SetFileName(baseline)
    reader.Update()
    h, w = ours.shape[:2]
    expected = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    expected = expected.reshape(h, w, -1)[..., :3] if expected.size >= h * w * 3 else None
    db = psnr(ours, expected) if expected is not None else -1.0
    check(expected is not None and db >= 45.0, "%s: %.1f dB against the baseline %s (at least 45)"
          % (name, db, os.path.basename(baseline)))

    renderer = namespace["ren"]
    volumes = renderer.GetVolumes()
    single = volumes.GetNumberOfItems() == 1 and renderer.GetActors().GetNumberOfItems() == 0
    reference = None
    if single:
        volumes.InitTraversal()
        volume = volumes.GetNextVolume()
        ref = vtkHybridVolumeReference()
        ok = ref.Compute(renderer, volume)
        check(ok, "%s: the reference can be computed" % name)
        if ok:
            values = vtk_to_numpy(ref.GetOutput().GetPointData().GetScalars()).reshape(h, w, 3)
            reference = np.clip(np.rint(values * 255.0), 0, 255).astype(np.uint8)
            db = psnr(ours, reference)
            check(db >= 40.0, "%s: %.1f dB against the reference (at least 40)" % (name, db))

    peer = argument("--peer", "vtkGPUVolumeRayCastMapper")
    vtkOutputWindow.SetInstance(vtkStringOutputWindow())
    _, theirs, _ = run(path, PEERS[peer])
    db = psnr(ours, theirs)
    if reference is not None:
        model = psnr(reference, theirs)
        check(db >= model - 1.0, "%s: %.1f dB against VTK's %s, the reference %.1f dB"
              % (name, db, peer, model))
    else:
        check(db >= 25.0, "%s: %.1f dB against VTK's %s (at least 25: the same picture)"
              % (name, db, peer))
    print("%d failed checks" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
