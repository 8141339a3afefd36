"""Helpers shared by the plugin's pvpython / pvbatch tests: a scene on neghip shown as
"Hybrid Volume", the window's pixels, the reference on the view's renderer, image comparisons."""
import math
import os
import sys

import numpy as np

from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import numpy_to_vtk

SIZE = 96


def argument(name, default=None):
    """The value after `name` on the command line."""
    if name in sys.argv:
        return sys.argv[sys.argv.index(name) + 1]
    return default


def load_plugin():
    """Loads the plugin given with --plugin (the built HybridVolume.so)."""
    path = argument("--plugin")
    pv.LoadPlugin(path, remote=False, ns=globals())
    return path


def psnr(a, b):
    """PSNR of two uint8 images (dB; inf where equal) and the largest difference (0-255)."""
    d = a.astype(np.float64) - b.astype(np.float64)
    rmse = math.sqrt(np.mean(d ** 2)) / 255.0
    return (float("inf") if rmse == 0.0 else 20.0 * math.log10(1.0 / rmse)), int(np.abs(d).max())


def make_view():
    view = pv.CreateRenderView()
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    # No FXAA (ParaView turns it on by default): it would smooth the images being compared,
    # and in parallel it runs on the composited image only.
    if "UseFXAA" in view.ListProperties():
        view.UseFXAA = 0
    # Black background (ParaView 5.11 takes it from the palette unless told otherwise).
    if "UseColorPaletteForBackground" in view.ListProperties():
        view.UseColorPaletteForBackground = 0
    if "BackgroundColorMode" in view.ListProperties():
        view.BackgroundColorMode = "Single Color"
    view.Background = [0.0, 0.0, 0.0]
    # An oblique view of neghip (64^3, centre 31.5).
    view.CameraFocalPoint = [31.5, 31.5, 31.5]
    view.CameraPosition = [31.5 + 120.0, 31.5 - 70.0, 31.5 + 90.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0
    return view


def set_transfer_functions(array, color_space="RGB"):
    """An RGB colour map and an opacity ramp for neghip's byte values (0-255)."""
    lut = pv.GetColorTransferFunction(array)
    lut.ColorSpace = color_space
    lut.RGBPoints = [0.0, 0.0, 0.0, 0.0,
                     60.0, 0.95, 0.45, 0.25,
                     150.0, 0.3, 0.7, 0.95,
                     255.0, 1.0, 1.0, 0.85]
    lut.AutomaticRescaleRangeMode = "Never"
    pwf = pv.GetOpacityTransferFunction(array)
    pwf.Points = [0.0, 0.0, 0.5, 0.0,
                  40.0, 0.0, 0.5, 0.0,
                  120.0, 0.35, 0.5, 0.0,
                  255.0, 0.9, 0.5, 0.0]
    return lut, pwf


def window_pixels(view):
    """Renders the view; its RGB pixels (uint8, rows bottom-up, as glReadPixels gives them)."""
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    pv.Render(view)
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ReadFrontBufferOff()
    grab.SetInputBufferTypeToRGB()
    grab.ShouldRerenderOff()
    grab.Update()
    image = grab.GetOutput()
    w, h = image.GetDimensions()[:2]
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, 3).copy()


def hybrid_representation(display):
    """The vtkHybridVolumeRepresentation behind a display (builtin session)."""
    return display.GetClientSideObject().GetActiveRepresentation()


def reference_pixels(view, display, step_fraction=1.0 / 16.0):
    """The reference image (optical model) of the view's renderer and the representation's
    volume, quantised like the window (uint8, bottom-up)."""
    import hybridvolume
    rep = hybrid_representation(display)
    ref = hybridvolume.vtkHybridVolumeReference()
    ref.SetStepFraction(step_fraction)
    renderer = view.GetRenderer()
    if not ref.Compute(renderer, rep.GetActor()):
        raise RuntimeError("the reference could not be computed")
    out = ref.GetOutput()
    w, h = out.GetDimensions()[:2]
    values = vtk_to_numpy(out.GetPointData().GetArray("reference")).reshape(h, w, 3)
    return np.clip(np.rint(values * 255.0), 0, 255).astype(np.uint8)


def write_png(pixels, path):
    h, w, _ = pixels.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    array = numpy_to_vtk(pixels.reshape(-1, 3).copy(), deep=1)
    image.GetPointData().SetScalars(array)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def read_png(path):
    if not os.path.exists(path):
        return None
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h = image.GetDimensions()[:2]
    values = vtk_to_numpy(image.GetPointData().GetScalars())
    return values.reshape(h, w, -1)[:, :, :3].copy()


class Checks:
    """Counts failed checks and prints each check's figures."""

    def __init__(self):
        self.failures = 0

    def check(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        sys.stdout.flush()
        if not ok:
            self.failures += 1

    def finish(self):
        print("%d failed checks" % self.failures)
        return 1 if self.failures else 0
