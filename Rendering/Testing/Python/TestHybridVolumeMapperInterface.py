"""The common mapper interface of VTK's ray casters on vtkHybridVolumeMapper, called the way VTK
programs call it (written for vtkFixedPointVolumeRayCastMapper, vtkGPUVolumeRayCastMapper or
vtkSmartVolumeMapper), each setting checked for its documented effect.

Usage: TestHybridVolumeMapperInterface.py -D <data folder>
"""
import math
import sys

import numpy as np
import vtk  # noqa: F401  (VTK's Python, next to the project's package)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkFloatArray
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkRenderWindowInteractor, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations)

from hybridvolume import (vtkHybridVolumeImageCompare, vtkHybridVolumeMapper,
                          vtkHybridVolumePresets, vtkHybridVolumeReference)

SIZE = 128
failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    sys.stdout.flush()
    if not ok:
        failures += 1


def messages(store):
    @calldata_type(VTK_STRING)
    def callback(obj, event, message):
        store.append(message)
    return callback


def data_folder():
    return sys.argv[sys.argv.index("-D") + 1] if "-D" in sys.argv else "../shared/data"


def read(name):
    reader = vtkXMLImageDataReader()
    reader.SetFileName("%s/%s.vti" % (data_folder(), name))
    reader.Update()
    return reader.GetOutput()


class Scene:
    def __init__(self, mapper_settings=None):
        self.image = read("engine")
        low, high = self.image.GetPointData().GetScalars().GetRange()
        self.mapper = vtkHybridVolumeMapper()
        self.mapper.SetInputData(self.image)
        self.property = vtkVolumeProperty()
        assert vtkHybridVolumePresets.ApplyTransferFunction(self.property, "engine", low, high,
                                                            "smooth")
        vtkHybridVolumePresets.ApplyShading(self.property)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(self.property)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(SIZE, SIZE)
        self.window.AddRenderer(self.renderer)
        vtkHybridVolumePresets.ApplyObliqueView(self.renderer, False)
        self.warnings = []
        self.errors = []
        self.mapper.AddObserver(vtkCommand.WarningEvent, messages(self.warnings))
        self.mapper.AddObserver(vtkCommand.ErrorEvent, messages(self.errors))
        # Rays in every frame, whatever the window asks for (the preview is another feature).
        self.mapper.SetInteractiveMode(vtkHybridVolumeMapper.INTERACTIVE_NEVER_PREVIEW)

    def render(self):
        """Renders; the window's RGB pixels (uint8, h x w x 3) and the vtkImageData of them."""
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.ReadFrontBufferOff()
        grab.SetInputBufferTypeToRGB()
        grab.ShouldRerenderOff()
        grab.Update()
        self.pixels_image = vtk.vtkImageData()
        self.pixels_image.DeepCopy(grab.GetOutput())
        return vtk_to_numpy(self.pixels_image.GetPointData().GetScalars()).reshape(
            SIZE, SIZE, 3).astype(np.int32)

    def float_image(self):
        rgba = vtkFloatArray()
        self.mapper.GetLastImage(rgba)
        w, h = self.mapper.GetLastImageSize()
        return vtk_to_numpy(rgba).reshape(h, w, 4).copy()

    def reference(self):
        ref = vtkHybridVolumeReference()
        assert ref.Compute(self.renderer, self.volume)
        out = vtk.vtkImageData()
        out.DeepCopy(ref.GetOutput())
        return out

    def psnr_against(self, reference):
        compare = vtkHybridVolumeImageCompare()
        compare.SetInputData(0, self.pixels_image)
        compare.SetInputData(1, reference)
        compare.Update()
        return compare.GetPSNR(), compare.GetMaximumDifference(), compare.GetBadPixelFraction()


def psnr(a, b):
    rmse = math.sqrt(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)) / 255.0
    return float("inf") if rmse == 0.0 else 20.0 * math.log10(1.0 / rmse)


def gpu_images(scene, image_sample_distances, jitter=False):
    """The window's pixels with vtkGPUVolumeRayCastMapper in the scene's volume (same data,
    property, camera, the same step), one per image sample distance; the scene's mapper is put
    back afterwards."""
    from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    gpu = vtkGPUVolumeRayCastMapper()
    gpu.SetInputData(scene.image)
    gpu.AutoAdjustSampleDistancesOff()
    gpu.SetSampleDistance(scene.mapper.GetLastSampleDistance())
    gpu.SetUseJittering(1 if jitter else 0)
    scene.volume.SetMapper(gpu)
    images = []
    for isd in image_sample_distances:
        gpu.SetImageSampleDistance(isd)
        images.append(scene.render())
    scene.volume.SetMapper(scene.mapper)
    return images


def test_defaults_and_script():
    """A program written for vtkSmartVolumeMapper / vtkFixedPointVolumeRayCastMapper runs
    unchanged: every call exists, and the defaults keep the still image."""
    s = Scene()
    m = s.mapper
    check(m.GetAutoAdjustSampleDistances() == 1 and m.GetImageSampleDistance() == 1.0 and
          m.GetMinimumImageSampleDistance() == 1.0 and
          m.GetMaximumImageSampleDistance() == 10.0 and m.GetUseJittering() == 0 and
          m.GetLockSampleDistanceToInputSpacing() == 0 and
          m.GetInteractiveSampleDistance() == 0.0 and m.GetIntermixIntersectingGeometry() == 1 and
          m.GetFinalColorWindow() == 1.0 and m.GetFinalColorLevel() == 0.5,
          "defaults as documented (VTK's, where VTK has them)")
    check(m.IsRenderSupported(s.window, s.property) == 1, "IsRenderSupported")
    check(m.GetLastUsedRenderMode() == vtkHybridVolumeMapper.UndefinedRenderMode,
          "GetLastUsedRenderMode before the first frame: undefined")
    pixels = s.render()
    first = s.float_image()
    check(m.GetLastImageSampleDistance() == 1.0 and tuple(m.GetLastImageSize()) == (SIZE, SIZE),
          "still frame with AutoAdjustSampleDistances on (the default): full resolution")
    check(m.GetLastUsedRenderMode() == vtkHybridVolumeMapper.RayCastRenderMode,
          "GetLastUsedRenderMode after a ray-cast frame")
    check(m.GetTimeToDraw() == m.GetLastTotalTime() and m.GetTimeToDraw() > 0.0,
          "TimeToDraw is the frame's time (vtkVolume's estimated render time)")
    reference = s.reference()
    p, mx, bad = s.psnr_against(reference)
    print("    default still frame vs reference: PSNR %.2f dB, max %d, bad %.4f" % (p, mx, bad))
    check(p >= 40.0, "default still frame vs reference >= 40 dB")

    # The calls of a vtkSmartVolumeMapper program (VTK's own tests and examples): each accepted.
    m.SetRequestedRenderModeToGPU()
    m.SetRequestedRenderMode(vtkHybridVolumeMapper.RayCastRenderMode)
    m.SetRequestedRenderModeToDefault()
    m.SetInteractiveUpdateRate(1.0)
    m.SetInteractiveAdjustSampleDistances(0)
    m.SetSampleDistance(-1.0)  # vtkSmartVolumeMapper's "automatic"
    m.SetMaxMemoryInBytes(512 * 1024 * 1024)
    m.SetMaxMemoryFraction(0.5)
    m.SetInterpolationModeToLinear()
    m.SetLowResMode(1)
    m.SetGlobalIlluminationReach(0.5)
    m.SetVolumetricScatteringBlending(1.0)
    # vtkGPUVolumeRayCastMapper's and vtkFixedPointVolumeRayCastMapper's.
    m.UseDepthPassOn()
    m.GetDepthPassContourValues().SetValue(0, 120.0)
    m.SetPartitions(2, 2, 1)
    m.SetNumberOfThreads(0)
    m.SetIntermixIntersectingGeometry(1)
    m.AutoAdjustSampleDistancesOn()
    m.SetMinimumImageSampleDistance(1.0)
    m.SetMaximumImageSampleDistance(10.0)
    m.SetImageSampleDistance(1.0)
    m.SetFinalColorWindow(1.0)
    m.SetFinalColorLevel(0.5)
    m.LockSampleDistanceToInputSpacingOff()
    m.UseJitteringOff()
    check(m.GetSampleDistance() == 0.0, "SetSampleDistance(-1): automatic")
    no_effect = ["RequestedRenderMode", "MaxMemoryInBytes", "MaxMemoryFraction",
                 "InterpolationMode", "LowResMode", "GlobalIlluminationReach",
                 "VolumetricScatteringBlending", "UseDepthPass", "Partitions"]
    for name in no_effect:
        said = [w for w in s.warnings if name + " has no effect" in w]
        check(len(said) == 1, "%s: accepted, one warning that it has no effect" % name)
    count = len(s.warnings)
    m.SetRequestedRenderModeToOSPRay()
    m.SetMaxMemoryInBytes(1024)
    m.SetGlobalIlluminationReach(0.25)
    check(len(s.warnings) == count, "each no-effect warning is given once")
    m.SetRequestedRenderMode(9)
    check(len(s.errors) == 1 and m.GetRequestedRenderMode() == vtkHybridVolumeMapper.OSPRayRenderMode,
          "an invalid render mode is an error and is not stored")
    del s.errors[:]
    printed = str(m)
    for name in ["AutoAdjustSampleDistances", "InteractiveAdjustSampleDistances",
                 "ImageSampleDistance", "MinimumImageSampleDistance",
                 "MaximumImageSampleDistance", "InteractiveSampleDistance",
                 "LockSampleDistanceToInputSpacing", "UseJittering",
                 "IntermixIntersectingGeometry", "FinalColorWindow", "FinalColorLevel",
                 "LastUsedRenderMode", "LastImageSampleDistance", "LastImageSize"] + no_effect:
        check(name + ":" in printed, "PrintSelf lists " + name)
    # None of these changes the still image.
    pixels_after = s.render()
    check(np.array_equal(s.float_image(), first) and np.array_equal(pixels_after, pixels),
          "after the script's calls the still frame is the same image, bit for bit")
    check(not s.errors, "no errors")


def test_image_sample_distance():
    s = Scene()
    m = s.mapper
    m.AutoAdjustSampleDistancesOff()
    full_pixels = s.render()
    full_rays = m.GetLastRaysCast()
    reference = s.reference()
    p_full = s.psnr_against(reference)[0]
    m.SetImageSampleDistance(2.0)
    half_pixels = s.render()
    half_rays = m.GetLastRaysCast()
    check(tuple(m.GetLastImageSize()) == (SIZE // 2, SIZE // 2) and
          m.GetLastImageSampleDistance() == 2.0,
          "ImageSampleDistance 2: a %d x %d ray image" % (SIZE // 2, SIZE // 2))
    check(s.float_image().shape == (SIZE // 2, SIZE // 2, 4), "GetLastImage is the ray image")
    ratio = half_rays / float(full_rays)
    print("    rays %d at full resolution, %d at ImageSampleDistance 2 (ratio %.4f)" %
          (full_rays, half_rays, ratio))
    # The rays that meet the volume: a quarter, to the silhouette's share (the volume covers
    # most of the view; its outline is a few hundred of the 16384 pixels).
    check(abs(ratio - 0.25) < 0.01, "ImageSampleDistance 2: rays cast = a quarter (+-1%)")
    coarse = s.float_image()
    p_half = psnr(half_pixels, full_pixels)
    p_ref, mx, bad = s.psnr_against(reference)
    print("    ImageSampleDistance 2 vs full: PSNR %.2f dB; vs reference %.2f dB (full: %.2f), "
          "max %d, bad %.4f" % (p_half, p_ref, p_full, mx, bad))
    # The rays of a coarse pixel are those of a window of half the size: the same image, bit
    # for bit (pass 1 at that resolution too).
    small = Scene()
    small.window.SetSize(SIZE // 2, SIZE // 2)
    small.mapper.AutoAdjustSampleDistancesOff()
    small.window.Render()
    check(np.array_equal(small.float_image(), coarse),
          "ImageSampleDistance 2: the ray image of a window of half the size, bit for bit")
    # Drawn stretched with bilinear filtering (texel centres at (i + 1/2) * 2 pixels, clamped at
    # the edges), over the black background.
    n = SIZE // 2
    u = np.clip((np.arange(SIZE) + 0.5) * n / SIZE - 0.5, 0.0, n - 1.0)
    i0 = np.minimum(np.floor(u).astype(int), n - 2)
    w = (u - i0)[:, None]
    rows = coarse[i0] * (1 - w[:, :, None]) + coarse[i0 + 1] * w[:, :, None]
    stretched = rows[:, i0] * (1 - w.T[:, :, None]) + rows[:, i0 + 1] * w.T[:, :, None]
    expected = np.clip(stretched[:, :, :3], 0.0, 1.0) * 255.0
    stretch_error = np.abs(half_pixels - expected).max()
    print("    the window against the bilinear stretch of the ray image: largest difference "
          "%.2f/255" % stretch_error)
    check(stretch_error <= 1.5, "ImageSampleDistance 2: the ray image drawn with bilinear "
          "filtering over the viewport")
    # A half-resolution image of detailed data (the engine's edges, 128 x 128): edges lose their
    # sharpness; the pixels stay those of the full image to about 10/255 (29 dB measured).
    check(p_half >= 25.0, "ImageSampleDistance 2 is close to the full image (>= 25 dB)")
    # vtkGPUVolumeRayCastMapper casts the same half-resolution grid and stretches it the same
    # way: its image departs from its own full image as much (29.35 dB measured, ours 29.09 dB).
    gpu_full, gpu_half = gpu_images(s, (1.0, 2.0))
    p_gpu = psnr(gpu_half, gpu_full)
    print("    vtkGPUVolumeRayCastMapper: ImageSampleDistance 2 vs its full image %.2f dB; ours "
          "vs its at ImageSampleDistance 2: %.2f dB (full resolution: %.2f dB)" %
          (p_gpu, psnr(half_pixels, gpu_half), psnr(full_pixels, gpu_full)))
    check(p_half >= p_gpu - 1.0, "ImageSampleDistance 2 departs from the full image no more "
          "than vtkGPUVolumeRayCastMapper's does from its own (+1 dB)")
    m.SetImageSampleDistance(0.5)
    fine_pixels = s.render()
    p_fine = psnr(fine_pixels, full_pixels)
    print("    ImageSampleDistance 0.5: %s ray image, vs full PSNR %.2f dB" %
          (tuple(m.GetLastImageSize()), p_fine))
    check(tuple(m.GetLastImageSize()) == (2 * SIZE, 2 * SIZE) and p_fine >= 35.0,
          "ImageSampleDistance 0.5: four rays per pixel, averaged, close to the full image")
    # Without auto-adjustment the setting is used as it is, outside [minimum, maximum] too.
    m.SetImageSampleDistance(16.0)
    s.render()
    check(m.GetLastImageSampleDistance() == 16.0 and
          tuple(m.GetLastImageSize()) == (SIZE // 16, SIZE // 16),
          "AutoAdjust off: ImageSampleDistance 16 used as it is")
    check(not s.errors, "no errors")


def test_geometry_at_coarse_resolution():
    """The opaque scene at the rays' resolution: no pixel of opaque geometry in front of the
    volume receives colour from behind it; IntermixIntersectingGeometry off ignores it."""
    s = Scene()
    m = s.mapper
    m.AutoAdjustSampleDistancesOff()
    s.renderer.SetBackground(0.0, 0.0, 0.0)
    alone = s.render()
    # An opaque square in front of the volume over the left half of the view, nearer than the
    # volume's nearest point.
    camera = s.renderer.GetActiveCamera()
    focal = np.array(camera.GetFocalPoint())
    position = np.array(camera.GetPosition())
    forward = (focal - position) / np.linalg.norm(focal - position)
    up = np.array(camera.GetViewUp())
    right = np.cross(forward, up)
    bounds = s.volume.GetBounds()
    radius = 0.5 * math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    centre = focal - forward * (radius * 1.05)
    plane = vtkPlaneSource()
    plane.SetOrigin(*(centre - right * 10 * radius - up * 10 * radius))
    plane.SetPoint1(*(centre - up * 10 * radius))
    plane.SetPoint2(*(centre - right * 10 * radius + up * 10 * radius))
    geometry = vtkPolyDataMapper()
    geometry.SetInputConnection(plane.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(geometry)
    actor.GetProperty().SetColor(0.0, 1.0, 0.0)
    actor.GetProperty().LightingOff()
    s.renderer.AddActor(actor)
    s.renderer.ResetCameraClippingRange()
    with_plane = s.render()
    covered = np.all(with_plane == np.array([0, 255, 0]), axis=2)
    check(0.3 < covered.mean() < 0.7, "the square covers part of the view (%.2f)" %
          covered.mean())
    for isd in (2.0, 3.0, 0.5):
        m.SetImageSampleDistance(isd)
        coarse = s.render()
        leaked = np.count_nonzero(np.any(coarse[covered] != np.array([0, 255, 0]), axis=1))
        check(leaked == 0, "ImageSampleDistance %g: no pixel of the square shows the volume "
              "behind it (%d do)" % (isd, leaked))
    m.SetImageSampleDistance(1.0)
    m.IntermixIntersectingGeometryOff()
    # The volume alone with the same camera (the square moved the near plane: the rays' origins,
    # and so the last bits of a few samples, are not those of the first image).
    actor.VisibilityOff()
    s.render()
    alone_image = s.float_image()
    actor.VisibilityOn()
    s.render()
    check(np.array_equal(s.float_image(), alone_image),
          "IntermixIntersectingGeometry off: the ray image ignores the square (bit for bit)")
    m.IntermixIntersectingGeometryOn()
    s.render()
    check(not np.array_equal(s.float_image(), alone_image),
          "IntermixIntersectingGeometry on: the rays stop at the square")
    check(alone.shape == with_plane.shape and not s.errors, "no errors")


def test_auto_adjust():
    s = Scene()
    m = s.mapper
    s.render()
    still = s.float_image()
    still_step = m.GetLastSampleDistance()
    still_seconds = m.GetLastTotalTime()
    still_rays = m.GetLastRaysCast()
    # The window asks for 4 / (the still frame's time) frames per second: the volume's
    # allocated time is a quarter of the full-resolution time, which asks for image sample
    # distance sqrt(4) = 2 (vtkFixedPointVolumeRayCastMapper's rule).
    s.window.SetDesiredUpdateRate(4.0 / still_seconds)
    s.render()
    allocated = s.volume.GetAllocatedRenderTime()
    expected = min(10.0, max(1.0, math.sqrt(still_seconds / allocated)))
    print("    still frame %.4f s; desired rate %.1f /s, allocated %.5f s: image sample distance "
          "%.4f (expected %.4f), sample distance %.4f (still %.4f), rays %d (still %d)" %
          (still_seconds, 4.0 / still_seconds, allocated, m.GetLastImageSampleDistance(),
           expected, m.GetLastSampleDistance(), still_step, m.GetLastRaysCast(), still_rays))
    check(abs(m.GetLastImageSampleDistance() - expected) < 1e-9 and expected > 1.0,
          "high desired update rate: image sample distance sqrt(full time / allocated time)")
    check(tuple(m.GetLastImageSize()) == tuple(int(SIZE / expected) for _ in range(2)) and
          m.GetLastRaysCast() < still_rays, "... and fewer rays")
    check(abs(m.GetLastSampleDistance() - 2.0 * still_step) < 1e-12,
          "interactive frame: InteractiveSampleDistance (automatic: twice the still distance)")
    m.SetInteractiveSampleDistance(0.75)
    s.render()
    check(m.GetLastSampleDistance() == 0.75, "InteractiveSampleDistance 0.75 in interactive frames")
    # A very high rate: the maximum.
    s.window.SetDesiredUpdateRate(1.0e6)
    s.render()
    check(m.GetLastImageSampleDistance() == 10.0, "desired rate 1e6: MaximumImageSampleDistance")
    m.SetMaximumImageSampleDistance(4.0)
    s.render()
    check(m.GetLastImageSampleDistance() == 4.0, "MaximumImageSampleDistance 4 bounds it")
    # The still frame again: full resolution, the still distance, the first image bit for bit.
    s.window.SetDesiredUpdateRate(0.0001)
    s.render()
    check(m.GetLastImageSampleDistance() == 1.0 and m.GetLastSampleDistance() == still_step and
          np.array_equal(s.float_image(), still),
          "still rate again: full resolution, the still image bit for bit")
    # Off: the interactive frame is cast as the still one.
    m.AutoAdjustSampleDistancesOff()
    s.window.SetDesiredUpdateRate(1.0e6)
    s.render()
    check(m.GetLastImageSampleDistance() == 1.0 and m.GetLastSampleDistance() == still_step,
          "AutoAdjustSampleDistances off: interactive frames at full resolution and step")
    # vtkSmartVolumeMapper's InteractiveAdjustSampleDistances: adjust exactly when interactive.
    m.InteractiveAdjustSampleDistancesOn()
    s.render()
    check(m.GetLastImageSampleDistance() == 4.0 and m.GetLastSampleDistance() == 0.75,
          "InteractiveAdjustSampleDistances on: interactive frames adjust (AutoAdjust off)")
    m.SetImageSampleDistance(2.0)
    s.window.SetDesiredUpdateRate(0.0001)
    s.render()
    check(m.GetLastImageSampleDistance() == 2.0 and m.GetLastSampleDistance() == still_step,
          "InteractiveAdjustSampleDistances on: still frames use ImageSampleDistance as set")
    check(not s.errors, "no errors")


def test_interactor():
    """Through an interactor: the drag renders at the interactor's desired update rate (coarse),
    the release renders the still frame at full resolution."""
    s = Scene()
    m = s.mapper
    interactor = vtkRenderWindowInteractor()
    interactor.SetInteractorStyle(vtkInteractorStyleTrackballCamera())
    interactor.SetRenderWindow(s.window)
    interactor.Initialize()
    interactor.SetDesiredUpdateRate(1.0e4)  # a frame in 0.1 ms: coarser than any machine needs
    s.window.Render()
    check(m.GetLastImageSampleDistance() == 1.0, "first still frame: full resolution")
    interactor.SetEventInformation(60, 60)
    interactor.InvokeEvent(vtkCommand.LeftButtonPressEvent)
    interactor.SetEventInformation(66, 63)
    interactor.InvokeEvent(vtkCommand.MouseMoveEvent)
    dragged = m.GetLastImageSampleDistance()
    check(dragged > 1.0 and m.GetLastRaysCast() > 0,
          "dragging: a coarser ray image (image sample distance %.2f)" % dragged)
    interactor.InvokeEvent(vtkCommand.LeftButtonReleaseEvent)
    check(m.GetLastImageSampleDistance() == 1.0 and
          tuple(m.GetLastImageSize()) == (SIZE, SIZE),
          "released: the still frame at full resolution")
    check(not s.errors, "no errors")


def test_jittering():
    s = Scene()
    m = s.mapper
    m.ReuseUnchangedFramesOff()
    plain_pixels = s.render()
    plain = s.float_image()
    reference = s.reference()
    p_plain = s.psnr_against(reference)[0]
    m.UseJitteringOn()
    jitter_pixels = s.render()
    jittered = s.float_image()
    p_jitter, mx, bad = s.psnr_against(reference)
    change = np.abs(jittered - plain).max()
    print("    jittering: largest change %.4f of the float image, vs unjittered %.2f dB; vs "
          "reference %.2f dB (unjittered %.2f), max %d, bad %.4f" %
          (change, psnr(jitter_pixels, plain_pixels), p_jitter, p_plain, mx, bad))
    gpu_plain, = gpu_images(s, (1.0,))
    gpu_jitter, = gpu_images(s, (1.0,), True)
    print("    vtkGPUVolumeRayCastMapper: jittered vs its unjittered image %.2f dB (ours %.2f dB)"
          % (psnr(gpu_jitter, gpu_plain), psnr(jitter_pixels, plain_pixels)))
    check(change > 0.0, "jittering changes the image")
    check(p_jitter >= 40.0, "jittered image vs reference >= 40 dB")
    s.render()
    check(np.array_equal(s.float_image(), jittered), "jittering is deterministic (bit for bit)")
    m.UsePassOneBoundsOff()
    m.UseEmptySpaceLeapingOff()
    full_samples_pixels = s.render()
    check(np.array_equal(s.float_image(), jittered) and
          np.array_equal(full_samples_pixels, jitter_pixels),
          "jittered: skips off gives the same image bit for bit (lossless)")
    check(not s.errors, "no errors")


def test_lock_to_spacing():
    s = Scene()
    m = s.mapper
    m.LockSampleDistanceToInputSpacingOn()
    s.render()
    spacing = s.image.GetSpacing()
    dims = s.image.GetDimensions()
    expected = sum(spacing) / 6.0
    cells = ((dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1)) ** 0.333
    if cells < 100:
        expected *= 0.01 + (1 - 0.01) * cells / 100
    print("    LockSampleDistanceToInputSpacing: %.6f (expected %.6f)" %
          (m.GetLastSampleDistance(), expected))
    check(abs(m.GetLastSampleDistance() - expected) < 1e-12 * expected,
          "LockSampleDistanceToInputSpacing: vtkVolumeMapper's spacing-adjusted distance")
    m.SetSampleDistance(3.0)
    s.render()
    check(abs(m.GetLastSampleDistance() - expected) < 1e-12 * expected,
          "... whatever SampleDistance says")
    s.window.SetDesiredUpdateRate(1.0e6)
    s.render()
    check(abs(m.GetLastSampleDistance() - 2.0 * expected) < 1e-12 * expected,
          "... twice that in interactive frames")
    # A small volume (24 x 20 x 16 cells): less than half the average spacing, in world units
    # (the volume's matrix scales the voxels' edges).
    extract = vtk.vtkExtractVOI()
    extract.SetInputData(s.image)
    extract.SetVOI(100, 124, 100, 120, 60, 76)
    extract.Update()
    s.mapper.SetInputData(extract.GetOutput())
    s.volume.SetScale(2.0, 1.0, 1.0)
    s.window.SetDesiredUpdateRate(0.0001)
    s.renderer.ResetCamera()
    s.render()
    edges = [2.0 * spacing[0], spacing[1], spacing[2]]
    cells = (24 * 20 * 16) ** 0.333
    small = sum(edges) / 6.0 * (0.01 + (1 - 0.01) * cells / 100)
    print("    small volume: %.6f (expected %.6f)" % (m.GetLastSampleDistance(), small))
    check(abs(m.GetLastSampleDistance() - small) < 1e-12 * small,
          "LockSampleDistanceToInputSpacing, small scaled volume: spacing-adjusted distance")
    check(not s.errors, "no errors")


def test_final_color_window_level():
    s = Scene()
    m = s.mapper
    s.renderer.SetBackground(0.0, 0.0, 0.0)
    plain = s.render()
    image = s.float_image()
    m.SetFinalColorWindow(0.5)
    m.SetFinalColorLevel(0.5)
    adjusted = s.render()
    check(np.array_equal(s.float_image(), image), "GetLastImage is before the window / level")
    scale, bias = 1.0 / 0.5, 0.5 - 0.5 / 0.5
    expected = np.clip(image[:, :, :3] * scale + bias * image[:, :, 3:4], 0.0, 1.0) * 255.0
    difference = np.abs(adjusted - expected).max()
    print("    window 0.5 level 0.5: largest difference from rgb * 2 - 0.5 alpha: %.2f/255; the "
          "image changed by up to %d/255" % (difference, np.abs(adjusted - plain).max()))
    check(difference <= 1.0 and np.abs(adjusted - plain).max() > 10,
          "FinalColorWindow / FinalColorLevel: rgb * scale + bias * alpha on the hand-back")
    check(not s.errors, "no errors")


def test_shader_property():
    s = Scene()
    s.render()
    check(not [w for w in s.warnings if "vtkShaderProperty" in w],
          "no warning without user shaders")
    s.volume.GetShaderProperty().AddFragmentShaderReplacement(
        "//VTK::Base::Dec", True, "//VTK::Base::Dec\n// user code", False)
    s.mapper.Modified()
    s.render()
    s.mapper.Modified()
    s.render()
    said = [w for w in s.warnings if "vtkShaderProperty" in w]
    check(len(said) == 1 and "not used" in said[0],
          "a vtkShaderProperty with replacements: one clear warning that it is not used")


def main():
    for test in (test_defaults_and_script, test_image_sample_distance,
                 test_geometry_at_coarse_resolution, test_auto_adjust, test_interactor,
                 test_jittering, test_lock_to_spacing, test_final_color_window_level,
                 test_shader_property):
        print(test.__name__)
        test()
    print("%d failed checks" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
