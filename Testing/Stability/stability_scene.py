"""Scenes of the stability suite: one window, renderer, volume and reference per test process.

Every case asserts what the optical model (../shared/docs/optical-model.md) says the image is:
against the reference integrator (vtkHybridVolumeReference), or an exact property (equal to
another frame, bit for bit). The oblique view is the project's one definition of it
(vtkHybridVolumePresets.ApplyObliqueView), shared with the C++ tests and the benchmark.
"""
import math
import sys

import numpy as np
import vtk  # noqa: F401  (VTK's Python, next to the project's package)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations)

from hybridvolume import (vtkHybridVolumeImageCompare, vtkHybridVolumeMapper,
                          vtkHybridVolumePresets, vtkHybridVolumeReference)


def data_folder():
    return sys.argv[sys.argv.index("-D") + 1] if "-D" in sys.argv else "../shared/data"


def read(name, voi=None):
    """A data set of the data folder, optionally cut to a VOI (i0, i1, j0, j1, k0, k1)."""
    reader = vtkXMLImageDataReader()
    reader.SetFileName("%s/%s.vti" % (data_folder(), name))
    reader.Update()
    image = reader.GetOutput()
    if voi is None:
        return image
    extract = vtk.vtkExtractVOI()
    extract.SetInputData(image)
    extract.SetVOI(*voi)
    extract.Update()
    out = vtkImageData()
    out.DeepCopy(extract.GetOutput())
    return out


def image_from_array(values, spacing=(1, 1, 1), origin=(0, 0, 0), extent_start=(0, 0, 0)):
    """vtkImageData of a numpy array indexed [k, j, i] (x fastest in memory)."""
    nz, ny, nx = values.shape
    image = vtkImageData()
    s = extent_start
    image.SetExtent(s[0], s[0] + nx - 1, s[1], s[1] + ny - 1, s[2], s[2] + nz - 1)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    array = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=1)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image


def as_float(image, scale=1.0):
    """The same image with float scalars, multiplied by scale."""
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float64) * scale
    out = vtkImageData()
    out.CopyStructure(image)
    array = numpy_to_vtk(values.astype(np.float32), deep=1)
    array.SetName("scalars")
    out.GetPointData().SetScalars(array)
    return out


def message_observer(store):
    """A VTK observer that appends each event's message (error or warning text) to `store`."""
    @calldata_type(VTK_STRING)
    def callback(obj, event, message):
        store.append(message)
    return callback


class Scene:
    """A window of its own, a renderer, a mapper and a volume with a simple property."""

    def __init__(self, size=96):
        self.mapper = vtkHybridVolumeMapper()
        # Early termination off: the suite measures what hostile input does to the image, not the
        # few dB that the default termination at 0.95 opacity costs every scene.
        self.mapper.SetEarlyRayTerminationOpacity(1.0)
        self.property = vtkVolumeProperty()
        self.property.SetInterpolationTypeToLinear()
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(self.property)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(size, size)
        self.window.AddRenderer(self.renderer)
        self.errors = []
        self.warnings = []
        self.mapper.AddObserver(vtkCommand.ErrorEvent, message_observer(self.errors))
        self.mapper.AddObserver(vtkCommand.WarningEvent, message_observer(self.warnings))

    def set_input(self, image):
        self.image = image
        self.mapper.SetInputData(image)

    def transfer_function(self, kind="smooth", name="piece", shade=True):
        low, high = self.range()
        assert vtkHybridVolumePresets.ApplyTransferFunction(self.property, name, low, high, kind)
        if shade:
            vtkHybridVolumePresets.ApplyShading(self.property)
        else:
            self.property.ShadeOff()

    def window_function(self, centre, half_width, peak=0.8, color=(1.0, 0.85, 0.7)):
        """A triangular opacity window (a thin transfer-function feature)."""
        low, high = self.range()
        opacity = vtkPiecewiseFunction()
        opacity.AddPoint(low, 0.0)
        opacity.AddPoint(centre - half_width, 0.0)
        opacity.AddPoint(centre, peak)
        opacity.AddPoint(centre + half_width, 0.0)
        opacity.AddPoint(high, 0.0)
        colors = vtkColorTransferFunction()
        colors.AddRGBPoint(low, *color)
        colors.AddRGBPoint(high, *color)
        self.property.SetScalarOpacity(opacity)
        self.property.SetColor(colors)

    def range(self):
        values = vtk_to_numpy(self.image.GetPointData().GetScalars()).astype(np.float64)
        finite = values[np.isfinite(values)]
        return (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)

    def oblique(self, parallel=False):
        vtkHybridVolumePresets.ApplyObliqueView(self.renderer, parallel)

    def render(self):
        """Renders; returns the window's RGB pixels (uint8, rows bottom-up)."""
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.ReadFrontBufferOff()
        grab.SetInputBufferTypeToRGB()
        grab.ShouldRerenderOff()
        grab.Update()
        self.pixels_image = grab.GetOutput()
        w, h = self.window.GetSize()
        return vtk_to_numpy(self.pixels_image.GetPointData().GetScalars()).reshape(h, w, 3).copy()

    def float_image(self):
        """The mapper's composited premultiplied RGBA of the last frame (numpy, h x w x 4)."""
        rgba = vtkFloatArray()
        self.mapper.GetLastImage(rgba)
        w, h = self.window.GetSize()
        values = vtk_to_numpy(rgba)
        return values.reshape(h, w, 4) if values.size else values

    def reference(self, step_fraction=1.0 / 16.0):
        ref = vtkHybridVolumeReference()
        ref.SetStepFraction(step_fraction)
        assert ref.Compute(self.renderer, self.volume), "the reference could not be computed"
        self.reference_image = ref.GetOutput()
        return self.reference_image

    def psnr_against(self, reference):
        compare = vtkHybridVolumeImageCompare()
        compare.SetInputData(0, self.pixels_image)
        compare.SetInputData(1, reference)
        compare.Update()
        return compare.GetPSNR(), compare.GetMaximumDifference(), compare.GetBadPixelFraction()


def psnr(a, b):
    """PSNR of two uint8 images (dB; inf where equal)."""
    rmse = math.sqrt(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)) / 255.0
    return float("inf") if rmse == 0.0 else 20.0 * math.log10(1.0 / rmse)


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
