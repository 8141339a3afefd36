"""A scene built from Python with the wrapped vtkHybridVolumeMapper, compared to its baseline.

Usage: TestHybridVolumePython.py -D <data folder> -V <baseline.png> -T <temporary folder>
"""
import math
import os
import subprocess
import sys

import vtk  # noqa: F401  (VTK's Python, next to the project's package)
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty
from vtkmodules.vtkTestingRendering import vtkTesting
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations)

from hybridvolume import vtkHybridVolumeMapper, vtkHybridVolumePresets


def argument(flag):
    return sys.argv[sys.argv.index(flag) + 1]


def main():
    reader = vtkXMLImageDataReader()
    reader.SetFileName(argument("-D") + "/engine.vti")
    reader.Update()
    image = reader.GetOutput()
    low, high = image.GetPointData().GetScalars().GetRange()

    mapper = vtkHybridVolumeMapper()
    mapper.SetInputData(image)
    prop = vtkVolumeProperty()
    assert vtkHybridVolumePresets.ApplyTransferFunction(prop, "engine", low, high, "smooth")
    vtkHybridVolumePresets.ApplyShading(prop)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0.2, 0.2, 0.25)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(200, 200)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    renderer.ResetCamera()
    camera.Azimuth(-40)
    camera.Elevation(30)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()
    window.Render()

    print("samples per ray %.2f, TexRnd %.4f s, ZbOps %.4f s, RayCast %.4f s, Total %.4f s, "
          "rays %d, samples %d" % (mapper.GetLastSamplesPerRay(), mapper.GetLastPassOneTime(),
                                   mapper.GetLastReadBackTime(), mapper.GetLastRayCastTime(),
                                   mapper.GetLastTotalTime(), mapper.GetLastRaysCast(),
                                   mapper.GetLastSamples()))
    failures = 0
    if not 0 < mapper.GetLastRaysCast() < 200 * 200:
        print("rays cast out of range")
        failures += 1
    if mapper.GetLastSampleDistance() != 0.5:
        print("automatic sample distance is not half the spacing")
        failures += 1
    # The wrapped settings reach the mapper.
    mapper.SetEarlyRayTerminationOpacity(0.5)
    if mapper.GetEarlyRayTerminationOpacity() != 0.5:
        failures += 1
    mapper.SetEarlyRayTerminationOpacity(0.95)
    # The tail's setting: wrapped, its documented default, clamped to [0, 1].
    if mapper.GetTailOpacity() != 0.95:
        print("TailOpacity's default is not 0.95")
        failures += 1
    mapper.SetTailOpacity(7.0)
    if mapper.GetTailOpacity() != 1.0:
        print("TailOpacity is not clamped to 1")
        failures += 1
    mapper.SetTailOpacity(0.95)
    # The ray caster's kernel: named, in PrintSelf, and the baseline where the environment asks
    # for it (read once per process: asked of a fresh one).
    kernel = mapper.GetRayCastKernel()
    if kernel not in ("baseline", "x86-64-v3") or ("RayCastKernel: " + kernel) not in str(mapper):
        print("RayCastKernel %r not reported" % kernel)
        failures += 1
    environment = dict(os.environ, HYBRIDVOLUME_RAY_CAST_KERNEL="baseline")
    asked = subprocess.run(
        [sys.executable, "-c", "from hybridvolume import vtkHybridVolumeMapper as M; "
         "print(M().GetRayCastKernel())"], env=environment, capture_output=True, text=True)
    if asked.stdout.strip() != "baseline":
        print("HYBRIDVOLUME_RAY_CAST_KERNEL=baseline gave %r (%s)" % (asked.stdout, asked.stderr))
        failures += 1
    print("ray cast kernel: %s" % kernel)
    window.Render()

    testing = vtkTesting()
    for arg in sys.argv[1:]:
        testing.AddArgument(arg)
    testing.SetRenderWindow(window)
    result = testing.RegressionTest(0.15)
    if result == vtkTesting.FAILED:
        print("image differs from the baseline")
        failures += 1

    # The wrapped oblique view (the benchmark's and the C++ tests'), in a renderer of its own, so
    # that the image above does not depend on it: from +z, turned 35 degrees about up, 25 about
    # right.
    oblique = vtkRenderer()
    oblique.AddVolume(volume)
    oblique.GetActiveCamera().SetPosition(3.0, -2.0, 1.0)  # wherever the camera was before
    vtkHybridVolumePresets.ApplyObliqueView(oblique, True)
    camera = oblique.GetActiveCamera()
    offset = [p - f for p, f in zip(camera.GetPosition(), camera.GetFocalPoint())]
    length = math.sqrt(sum(c * c for c in offset))
    azimuth, elevation = math.radians(35.0), math.radians(25.0)
    expected = [math.sin(azimuth) * math.cos(elevation), math.sin(elevation),
                math.cos(azimuth) * math.cos(elevation)]
    if not camera.GetParallelProjection() or max(
            abs(c / length - e) for c, e in zip(offset, expected)) > 1e-9:
        print("ApplyObliqueView: unexpected camera", camera.GetPosition(), camera.GetFocalPoint())
        failures += 1
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
