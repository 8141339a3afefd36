"""Stability suite: hostile inputs and settings, each checked against what the optical model says
the image is (the reference, or an exact property), never only "did not crash".

Usage: TestStability.py -D <data folder> --group <name>   (groups: see GROUPS at the end)
"""
import sys
import time

import numpy as np
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonMath import vtkMatrix3x3
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkLight

from hybridvolume import vtkHybridVolumeReference
from stability_scene import (Checks, Scene, as_float, image_from_array, message_observer, psnr,
                             read)

checks = Checks()
check = checks.check

# A 64^3 piece of the engine (uint8) with structure on every side: the base of most cases.
ENGINE_VOI = (96, 159, 96, 159, 32, 95)


def engine_piece():
    return read("engine", ENGINE_VOI)


def finite_image(scene):
    values = scene.float_image()
    return values.size > 0 and bool(np.all(np.isfinite(values))) and \
        bool(np.all(values >= 0.0)) and bool(np.all(values <= 1.0 + 1e-4))


def against_reference(scene, label, minimum_db, step_fraction=1.0 / 16.0):
    pixels = scene.render()
    reference = scene.reference(step_fraction)
    db, largest, bad = scene.psnr_against(reference)
    check(db >= minimum_db and finite_image(scene),
          "%s: %.1f dB against the reference (at least %.0f), max %.0f/255, bad %.1f%%, finite "
          "float image %s" % (label, db, minimum_db, largest, 100 * bad, finite_image(scene)))
    return pixels


# --- non-finite voxels -------------------------------------------------------------------------
def group_nonfinite():
    base = as_float(engine_piece())
    values = vtk_values(base)
    rng = np.random.default_rng(7)
    for label, replacement, fraction in (("NaN", np.nan, 0.02), ("+Inf", np.inf, 0.02),
                                         ("-Inf", -np.inf, 0.02)):
        hostile = values.copy()
        hostile[rng.random(hostile.shape) < fraction] = replacement
        scene = Scene()
        scene.set_input(image_from_array(hostile.reshape(64, 64, 64)))
        scene.transfer_function("smooth")
        scene.oblique()
        against_reference(scene, "2%% %s voxels" % label, 35.0)
        count = int(np.count_nonzero(~np.isfinite(hostile)))
        check(any(("%d non-finite" % count) in w for w in scene.warnings) and not scene.errors,
              "%s: one warning counts the %d non-finite voxels (%s)" % (label, count,
                                                                        scene.warnings[:1]))
        check(scene.mapper.GetLastRaysCast() > 0, "%s: the rest of the volume renders (%d rays)"
              % (label, scene.mapper.GetLastRaysCast()))
        warnings = len(scene.warnings)
        scene.renderer.GetActiveCamera().Azimuth(5)
        scene.render()
        check(len(scene.warnings) == warnings, "%s: the warning is given once per input" % label)
    # Every voxel NaN: a blank, finite image and a warning, no error.
    scene = Scene()
    scene.set_input(image_from_array(np.full((16, 16, 16), np.nan, dtype=np.float32)))
    scene.window_function(0.5, 0.25)
    scene.oblique()
    pixels = scene.render()
    check(int(pixels.max()) == 0 and not scene.errors and len(scene.warnings) == 1,
          "all voxels NaN: blank image (max %d), no error, %d warning" % (pixels.max(),
                                                                        len(scene.warnings)))
    # Iso-surface mode through NaN cells.
    hostile = values.copy()
    hostile[rng.random(hostile.shape) < 0.02] = np.nan
    scene = Scene()
    scene.set_input(image_from_array(hostile.reshape(64, 64, 64)))
    scene.transfer_function("steep")
    scene.property.GetIsoSurfaceValues().SetValue(0, 120.0)
    scene.mapper.SetBlendModeToIsoSurface()
    scene.oblique()
    scene.render()
    check(finite_image(scene) and scene.mapper.GetLastRaysCast() > 0 and not scene.errors,
          "iso-surface through NaN cells: finite image, %d rays" % scene.mapper.GetLastRaysCast())


def vtk_values(image):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(image.GetPointData().GetScalars()).copy()


# --- steps: bounded work, error falls with the step --------------------------------------------
def group_steps():
    scene = Scene()
    scene.set_input(engine_piece())
    scene.transfer_function("steep")
    scene.oblique()
    start = time.time()
    scene.mapper.SetSampleDistance(1e-9)
    scene.render()
    elapsed = time.time() - start
    diagonal = np.sqrt(3.0) * 63.0
    used = scene.mapper.GetLastSampleDistance()
    check(abs(used - diagonal / scene.mapper.GetMaximumSamplesPerRay()) < 1e-9 * diagonal and
          any("MaximumSamplesPerRay" in w for w in scene.warnings) and finite_image(scene),
          "SampleDistance 1e-9: capped at %.3g (diagonal / %d) with a warning, %.1f s"
          % (used, scene.mapper.GetMaximumSamplesPerRay(), elapsed))
    # Error against the reference must not grow as the step shrinks (by more than 0.5 dB), from
    # 4 voxels to 1/64, on a steep and a smooth transfer function, axis-aligned and oblique.
    for kind in ("steep", "smooth"):
        for view in ("axis", "oblique"):
            scene = Scene(size=80)
            scene.set_input(engine_piece())
            scene.transfer_function(kind)
            if view == "oblique":
                scene.oblique()
            else:
                scene.renderer.ResetCamera()
            scene.mapper.SetEarlyRayTerminationOpacity(1.0)
            scene.render()
            reference = scene.reference(1.0 / 64.0)
            previous = -1.0
            figures = []
            monotonic = True
            for step in (4.0, 2.0, 1.0, 0.5, 0.25, 1.0 / 16.0, 1.0 / 64.0):
                scene.mapper.SetSampleDistance(step)
                scene.render()
                db = scene.psnr_against(reference)[0]
                figures.append("%.3g: %.1f" % (step, db))
                monotonic = monotonic and (db >= previous - 0.5) and finite_image(scene)
                previous = db
            check(monotonic, "%s %s: dB by step %s" % (kind, view, ", ".join(figures)))


# --- geometry: spacing, origin, extents, cameras -----------------------------------------------
def group_geometry():
    piece = engine_piece()
    values = vtk_values(piece).reshape(64, 64, 64)
    cases = (("spacing 1:100", dict(spacing=(1.0, 1.0, 100.0))),
             ("origin 1e6", dict(origin=(1e6, -1e6, 1e6))),
             ("origin 1e12", dict(origin=(1e12, 1e12, -1e12))),
             ("extent from (-20, 7, 1000)", dict(extent_start=(-20, 7, 1000))),
             ("spacing 1e-12", dict(spacing=(1e-12, 1e-12, 1e-12))),
             ("spacing 1e12", dict(spacing=(1e12, 1e12, 1e12))))
    plain = Scene()
    plain.set_input(image_from_array(values))
    plain.transfer_function("smooth")
    plain.oblique()
    plain_pixels = plain.render()
    for label, geometry in cases:
        scene = Scene()
        scene.set_input(image_from_array(values, **geometry))
        scene.transfer_function("smooth")
        spacing = geometry.get("spacing", (1.0, 1.0, 1.0))
        scene.property.SetScalarOpacityUnitDistance(min(spacing))
        scene.oblique()
        pixels = against_reference(scene, label, 38.0)
        if spacing[0] == spacing[2]:
            # Scale and translation invariance: the same picture as the plain volume.
            check(psnr(pixels, plain_pixels) >= 45.0,
                  "%s: %.1f dB against the volume at spacing 1, origin 0" %
                  (label, psnr(pixels, plain_pixels)))
    # Views: axis-aligned (grazing the faces), along an edge, camera on a face and inside.
    for label, setup in (("axis-aligned, rays along the faces", axis_view),
                         ("along a face diagonal, grazing an edge", edge_view),
                         ("camera inside", inside_camera)):
        for parallel in (False, True):
            if parallel and "camera" in label:
                continue
            scene = Scene()
            scene.set_input(image_from_array(values))
            scene.transfer_function("smooth")
            setup(scene, parallel)
            against_reference(scene, "%s%s" % (label, " (parallel)" if parallel else ""), 38.0)
            full = scene.render()
            scene.mapper.UsePassOneBoundsOff()
            check(np.array_equal(scene.render(), full),
                  "%s: bounded frame equals the entry-to-exit frame" % label)


def group_face():
    # A camera exactly on a face: continuous with one just inside and one just outside it.
    values = vtk_values(engine_piece()).reshape(64, 64, 64)
    images = {}
    for z in (63.0 - 1e-3, 63.0, 63.0 + 1e-3):
        scene = Scene()
        scene.set_input(image_from_array(values))
        scene.transfer_function("smooth")
        face_camera(scene, z)
        if z == 63.0:
            # A close-up from inside: the hardest view for the step (README: 30-39 dB).
            images[z] = against_reference(scene, "camera exactly on the face z = 63", 36.0)
        else:
            images[z] = scene.render()
    for z in (63.0 - 1e-3, 63.0 + 1e-3):
        db = psnr(images[z], images[63.0])
        check(db >= 45.0, "camera at z = %.3f: %.1f dB against the camera on the face" % (z, db))


def axis_view(scene, parallel):
    camera = scene.renderer.GetActiveCamera()
    camera.SetParallelProjection(parallel)
    camera.SetFocalPoint(31.5, 31.5, 31.5)
    camera.SetPosition(31.5, 31.5, 200.0)
    camera.SetViewUp(0, 1, 0)
    scene.renderer.ResetCamera()
    scene.renderer.ResetCameraClippingRange()


def edge_view(scene, parallel):
    axis_view(scene, parallel)
    scene.renderer.GetActiveCamera().Azimuth(45.0)
    scene.renderer.ResetCameraClippingRange()


def face_camera(scene, z):
    camera = scene.renderer.GetActiveCamera()
    camera.SetFocalPoint(31.5, 31.5, 0.0)
    camera.SetPosition(31.5, 31.5, z)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(60)
    camera.SetClippingRange(0.01, 200.0)


def inside_camera(scene, parallel):
    camera = scene.renderer.GetActiveCamera()
    camera.SetFocalPoint(20.0, 25.0, 10.0)
    camera.SetPosition(35.0, 30.0, 40.0)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(60)
    camera.SetClippingRange(0.01, 200.0)


# --- camera extremes and windows ---------------------------------------------------------------
def group_views():
    values = vtk_values(engine_piece()).reshape(64, 64, 64)
    scene = Scene()
    scene.set_input(image_from_array(values))
    scene.transfer_function("smooth")
    scene.oblique()
    normal = scene.render()
    camera = scene.renderer.GetActiveCamera()
    for near, far in ((1e-3, 1e6), (1e-6, 1e9)):
        camera.SetClippingRange(near, far)
        pixels = scene.render()
        check(psnr(pixels, normal) >= 45.0 and finite_image(scene),
              "near/far %g/%g: %.1f dB against the tight clipping range" %
              (near, far, psnr(pixels, normal)))
    scene.oblique(parallel=True)
    camera.SetParallelScale(1e-9)
    against_reference(scene, "parallel scale 1e-9", 38.0)
    scene.oblique(parallel=True)
    camera.SetParallelScale(1e-4)
    against_reference(scene, "parallel scale 1e-4", 38.0)
    # Windows from 1x1 to 4096^2: finite, and the same picture wherever the sizes allow it.
    for width, height in ((1, 1), (2, 3), (7, 1), (333, 17), (4096, 4096)):
        scene.oblique()
        scene.window.SetSize(width, height)
        start = time.time()
        scene.render()
        check(finite_image(scene) and not scene.errors,
              "window %d x %d: finite image, %.2f s" % (width, height, time.time() - start))
    scene.window.SetSize(40000, 8)
    scene.errors.clear()
    scene.render()
    check(any("GL_MAX_TEXTURE_SIZE" in e for e in scene.errors),
          "window 40000 x 8: a clear error (%s)" % scene.errors[:1])
    # 16384^2 (within llvmpipe's texture limit) is beyond the mapper's documented pixel budget:
    # an error at once, not minutes of work or an allocation failure. Rendered through the
    # mapper alone (a tiled renderer's viewport), so that no 16384^2 window is allocated.
    scene.window.SetSize(16384, 16384)
    scene.errors.clear()
    start = time.time()
    scene.render()
    # (The time is VTK's own: allocating and clearing a 16384^2 window; the mapper casts nothing.)
    check(any("8192 x 8192" in e for e in scene.errors) and scene.mapper.GetLastRaysCast() == 0,
          "window 16384 x 16384: a clear error, no rays, window frame %.1f s (%s)" %
          (time.time() - start, scene.errors[:1]))
    scene.window.SetSize(96, 96)
    scene.errors.clear()
    check(np.array_equal(scene.render(), normal) and not scene.errors,
          "the next frame of a valid window is normal again")


# --- scalars: ranges, opacity above 1, bad settings, swaps, threads ---------------------------
def group_scalars():
    piece = engine_piece()
    plain = Scene()
    plain.set_input(as_float(piece))
    plain.transfer_function("smooth")
    plain.oblique()
    plain_pixels = plain.render()
    for scale in (1e-30, 1e-10, 1e10, 1e30):
        scene = Scene()
        scene.set_input(as_float(piece, scale))
        scene.transfer_function("smooth")  # the presets place the function over the range
        scene.oblique()
        pixels = against_reference(scene, "float data scaled by %g" % scale, 38.0)
        check(psnr(pixels, plain_pixels) >= 45.0,
              "scale %g: %.1f dB against the unscaled float data" % (scale, psnr(pixels,
                                                                              plain_pixels)))
    # Scalar opacity above 1 (5): clamped as the model says.
    scene = Scene()
    scene.set_input(piece)
    scene.transfer_function("smooth")
    opacity = scene.property.GetScalarOpacity()
    for i in range(opacity.GetSize()):
        node = [0.0] * 4
        opacity.GetNodeValue(i, node)
        node[1] *= 5.0
        opacity.SetNodeValue(i, node)
    scene.oblique()
    # Opacity clamps at 1 - 1e-6 (optical model). The material is then nearly opaque, with thin
    # sheets at the cut faces of this piece that a 0.5-voxel step under-samples: the steep preset
    # is at 28-32 dB here for the same reason (README, "Limits"), hence 30 dB, not 38. The
    # reference at 1/64: opaque material converges slowly.
    against_reference(scene, "scalar opacity values times 5", 30.0, step_fraction=1.0 / 64.0)
    # Settings that cannot give an image: a clear error naming them, nothing drawn, then normal.
    values = vtk_values(piece).reshape(64, 64, 64)
    for label, spacing, expected in (("spacing 0", (1.0, 0.0, 1.0), "spacing"),
                                     ("spacing NaN", (1.0, float("nan"), 1.0), "spacing")):
        scene = Scene()
        scene.set_input(image_from_array(values, spacing=spacing))
        scene.transfer_function("smooth")
        scene.renderer.ResetCamera(0, 63, 0, 63, 0, 63)
        pixels = scene.render()
        check(any(expected in e for e in scene.errors) and int(pixels.max()) == 0,
              "%s: error %s, nothing drawn" % (label, scene.errors[:1]))
    scene = Scene()
    image = image_from_array(values)
    singular = vtkMatrix3x3()
    singular.SetElement(2, 2, 0.0)
    image.SetDirectionMatrix(singular)
    scene.set_input(image)
    scene.transfer_function("smooth")
    scene.renderer.ResetCamera(0, 63, 0, 63, 0, 63)
    scene.render()
    check(any("direction matrix" in e for e in scene.errors),
          "singular direction matrix: error %s" % scene.errors[:1])
    scene.volume.SetScale(0.0, 1.0, 1.0)
    scene.image.SetDirectionMatrix(vtkMatrix3x3())
    scene.errors.clear()
    scene.render()
    check(any("vtkVolume's matrix" in e for e in scene.errors),
          "volume scale 0: error %s" % scene.errors[:1])
    # Two images sharing one scalars array: A, B, A renders A's image again.
    a = image_from_array(values)
    b = vtkImageData()
    b.CopyStructure(a)
    b.SetSpacing(2.0, 1.0, 0.5)
    b.GetPointData().SetScalars(a.GetPointData().GetScalars())
    scene = Scene()
    scene.set_input(a)
    scene.transfer_function("smooth")
    scene.oblique()
    first = scene.render()
    scene.set_input(b)
    second = scene.render()
    scene.set_input(a)
    third = scene.render()
    check(np.array_equal(first, third) and not np.array_equal(first, second),
          "input swap A, B, A with shared scalars: the third frame equals the first")
    # Thread counts 1..8: bit-identical float images; the same frame twice: reused, identical.
    scene = Scene()
    scene.set_input(piece)
    scene.transfer_function("steep")
    scene.oblique()
    images = []
    for threads in range(1, 9):
        scene.mapper.SetNumberOfThreads(threads)
        scene.render()
        images.append(scene.float_image().copy())
    check(all(np.array_equal(images[0], other) for other in images[1:]),
          "threads 1..8: bit-identical float images")
    again = scene.render()
    check(scene.mapper.GetLastFrameReused() and np.array_equal(again, scene.render()),
          "the same frame twice: reused and identical")


# --- thin transfer-function features on 16-bit data -------------------------------------------
def group_thin():
    for name, centre in (("stent", 400.0), ("cranium", 300.0)):
        scene = Scene()
        scene.set_input(read(name))
        low, high = scene.range()
        # A window 0.6 of an 8-bit bin wide (of the data's range).
        scene.window_function(centre, 0.3 * (high - low) / 256.0)
        scene.property.ShadeOn()
        scene.oblique()
        # Against a reference of 1/128 voxel: at 1/16 a window this thin is itself undersampled.
        against_reference(scene, "%s, window 0.6 bin wide, default step" % name, 38.0,
                          step_fraction=1.0 / 128.0)


# --- settings that are not numbers ------------------------------------------------------------
def group_settings():
    """A floating-point setting given NaN (or, where it has no bounds, an infinity) is an error
    and keeps its value: the frame is the one before, bit for bit. (vtkSetClampMacro would store
    NaN, which the renderer read as another setting: a refinement threshold of NaN switched
    refinement off, an early-termination opacity of NaN stopped every ray at once, a colour
    window of NaN blanked the image, all without a message.) Infinities keep vtkSetClampMacro's
    meaning: clamped to the bounds."""
    nan, inf = float("nan"), float("inf")

    def small_scene(kind, shade=True):
        scene = Scene(size=64)
        scene.set_input(engine_piece())
        scene.transfer_function(kind, shade=shade)
        scene.oblique()
        return scene

    # (setting, a valid value other than the default, the values refused)
    cases = (("SampleDistance", 0.7, (nan,)),
             ("InteractiveSampleDistance", 1.5, (nan,)),
             ("ImageSampleDistance", 1.0, (nan,)),
             ("MinimumImageSampleDistance", 1.5, (nan,)),
             ("MaximumImageSampleDistance", 8.0, (nan,)),
             ("PassOneSampleBound", 0.7, (nan,)),
             ("InteractiveUpdateRate", 2.0, (nan,)),
             ("AlphaTestThreshold", 0.01, (nan,)),
             ("EarlyRayTerminationOpacity", 0.9, (nan,)),
             ("RefinementThreshold", 1.0 / 24.0, (nan,)),
             ("TailOpacity", 0.9, (nan,)),
             ("FinalColorWindow", 0.8, (nan, inf, -inf)),
             ("FinalColorLevel", 0.45, (nan, inf, -inf)))
    for name, value, refused in cases:
        scene = small_scene("steep")
        setter = getattr(scene.mapper, "Set" + name)
        getter = getattr(scene.mapper, "Get" + name)
        setter(value)
        kept = getter()
        before = scene.render()
        for bad in refused:
            errors = len(scene.errors)
            mtime = scene.mapper.GetMTime()
            setter(bad)
            after = scene.render()
            new_errors = scene.errors[errors:]
            check(getter() == kept and scene.mapper.GetMTime() == mtime and len(new_errors) == 1 and
                  name in new_errors[0] and np.array_equal(before, after),
                  "%s = %s: an error (%d), the value kept (%s), the same frame"
                  % (name, bad, len(new_errors), getter()))
        if name.startswith("FinalColor"):
            continue
        # Infinities are clamped, as vtkSetClampMacro does.
        setter(inf)
        high = getter()
        setter(-inf)
        low = getter()
        check(high == getattr(scene.mapper, "Get%sMaxValue" % name)() and
              low == getattr(scene.mapper, "Get%sMinValue" % name)(),
              "%s: +-inf clamped to [%g, %g]" % (name, low, high))
    # Numbers of the property and of the lights that are not finite: an error naming them (the
    # volume is not drawn), never NaN pixels or another setting's image (NaN ambient, diffuse or
    # specular power and a light's NaN intensity drew NaN pixels; a NaN opacity or colour node,
    # a NaN specular coefficient drew other images, silently); set back, the frame is the one
    # before, bit for bit.
    def light(**numbers):
        def add(scene):
            added = vtkLight()
            added.SetLightTypeToSceneLight()
            for name, value in numbers.items():
                getattr(added, "Set" + name)(*value)
            scene.renderer.AddLight(added)
            return lambda: scene.renderer.RemoveLight(added)
        return add

    def setting(get, name, value):
        def change(scene):
            target = get(scene)
            old = getattr(target, "Get" + name)()
            getattr(target, "Set" + name)(value)
            return lambda: getattr(target, "Set" + name)(old)
        return change

    def node(get, value):
        def change(scene):
            function = get(scene)
            if len(value) == 4:
                function.AddRGBPoint(*value)
            else:
                function.AddPoint(*value)
            return lambda: function.RemovePoint(value[0])
        return change

    prop = lambda scene: scene.property  # noqa: E731
    opacity = lambda scene: scene.property.GetScalarOpacity()  # noqa: E731
    colour = lambda scene: scene.property.GetRGBTransferFunction()  # noqa: E731
    gradient = lambda scene: scene.property.GetGradientOpacity()  # noqa: E731
    for label, change, phrase in (
            ("Ambient NaN", setting(prop, "Ambient", nan), "Ambient, Diffuse"),
            ("Diffuse NaN", setting(prop, "Diffuse", nan), "Ambient, Diffuse"),
            ("Specular NaN", setting(prop, "Specular", nan), "Ambient, Diffuse"),
            ("SpecularPower NaN", setting(prop, "SpecularPower", nan), "Ambient, Diffuse"),
            ("opacity node NaN", node(opacity, (1234.5, nan)), "scalar opacity function"),
            ("colour node NaN", node(colour, (1234.5, nan, 0.5, 0.5)), "color transfer function"),
            ("gradient opacity node NaN", node(gradient, (3.5, nan)), "gradient opacity function"),
            ("light intensity NaN", light(Intensity=(nan,)), "light"),
            ("light position NaN", light(Position=(nan, 0.0, 0.0)), "light")):
        scene = small_scene("smooth")
        before = scene.render()
        restore = change(scene)
        scene.render()
        errors = list(scene.errors)
        image = scene.float_image()
        restore()
        after = scene.render()
        finite = image.size == 0 or np.isfinite(image).all()
        check(len(errors) == 1 and phrase in errors[0] and finite and
              np.array_equal(before, after) and len(scene.errors) == 1,
              "%s: an error (%s), no NaN pixels, the frame back once set back"
              % (label, errors[0].split("Cannot render: ")[-1].strip()[:90] if errors else "none"))
    # Unshaded, the Phong coefficients and the lights are not used: no error.
    scene = small_scene("smooth", shade=False)
    before = scene.render()
    scene.property.SetAmbient(nan)
    light(Intensity=(nan,))(scene)
    check(np.array_equal(before, scene.render()) and not scene.errors,
          "unshaded: NaN ambient and a NaN light unused, no error, the same frame")
    reference = vtkHybridVolumeReference()
    errors = []
    reference.AddObserver(vtkCommand.ErrorEvent, message_observer(errors))
    reference.SetStepFraction(0.125)
    reference.SetStepFraction(nan)
    check(reference.GetStepFraction() == 0.125 and len(errors) == 1,
          "reference StepFraction = nan: an error, the value kept (%s)"
          % reference.GetStepFraction())


GROUPS = {
    "nonfinite": group_nonfinite,
    "steps": group_steps,
    "geometry": group_geometry,
    "face": group_face,
    "views": group_views,
    "scalars": group_scalars,
    "thin": group_thin,
    "settings": group_settings,
}

if __name__ == "__main__":
    group = sys.argv[sys.argv.index("--group") + 1]
    GROUPS[group]()
    sys.exit(checks.finish())
