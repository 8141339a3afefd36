"""Seeded random stress: a few hundred frames of random volumes (every scalar type the mapper
reads, NaN and infinities in float data), random cameras (inside the volume too), transfer
functions, steps, blend modes and window sizes. Every frame must either render a finite image
(premultiplied RGBA in [0, 1], checked on the mapper's float image) or report a clear error; none
may crash or hang.

Usage: TestRandomStress.py [--seed N] [--frames N]
"""
import sys
import time

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

from stability_scene import Checks, Scene, image_from_array


def option(name, default):
    return int(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default


def random_volume(rng):
    dims = rng.integers(2, 64, size=3)
    kind = rng.choice(["uint8", "int16", "uint16", "float32"])
    shape = (dims[2], dims[1], dims[0])
    z, y, x = np.meshgrid(*[np.linspace(-1, 1, n) for n in shape], indexing="ij")
    field = np.sin(3 * x + rng.normal()) * np.cos(2 * y) + z * rng.normal() + \
        0.3 * rng.normal(size=shape)
    if kind == "float32":
        scale = 10.0 ** rng.uniform(-30, 30)
        values = (field * scale).astype(np.float32)
        if rng.random() < 0.5:
            mask = rng.random(shape) < rng.uniform(0, 0.3)
            values[mask] = rng.choice([np.nan, np.inf, -np.inf])
    else:
        info = np.iinfo(kind)
        span = float(info.max) - float(info.min)
        values = ((field - field.min()) / (np.ptp(field) + 1e-12) * span + info.min)
        values = np.clip(values, info.min, info.max).astype(kind)
    spacing = tuple(10.0 ** rng.uniform(-3, 3, size=3)) if rng.random() < 0.3 else (1.0, 1.0, 1.0)
    origin = tuple(rng.normal(size=3) * 10.0 ** rng.uniform(0, 8))
    return image_from_array(values, spacing=spacing, origin=origin)


def random_transfer_function(scene, rng):
    low, high = scene.range()
    opacity = vtkPiecewiseFunction()
    colors = vtkColorTransferFunction()
    points = np.sort(rng.uniform(low, high, size=rng.integers(2, 6)))
    for p in points:
        opacity.AddPoint(float(p), float(rng.choice([0.0, 1.0, rng.uniform(0, 1.5)])))
        colors.AddRGBPoint(float(p), *rng.uniform(0, 1, size=3))
    scene.property.SetScalarOpacity(opacity)
    scene.property.SetColor(colors)
    scene.property.SetShade(int(rng.random() < 0.7))
    scene.property.SetScalarOpacityUnitDistance(float(10.0 ** rng.uniform(-2, 2)))
    if rng.random() < 0.25:
        scene.mapper.SetBlendModeToIsoSurface()
        scene.property.GetIsoSurfaceValues().SetValue(0, float(rng.uniform(low, high)))
    elif rng.random() < 0.4:
        # maximum, minimum, average intensity (with a random range) or additive
        scene.mapper.SetBlendMode(int(rng.choice([1, 2, 3, 4])))
        scene.mapper.SetAverageIPScalarRange(*sorted(float(v) for v in rng.uniform(low, high, 2)))
    else:
        scene.mapper.SetBlendModeToComposite()


def random_camera(scene, rng):
    renderer = scene.renderer
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(int(rng.random() < 0.3))
    bounds = scene.image.GetBounds()
    centre = np.array([(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                       (bounds[4] + bounds[5]) / 2])
    radius = 0.5 * np.linalg.norm([bounds[1] - bounds[0], bounds[3] - bounds[2],
                                   bounds[5] - bounds[4]])
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    distance = radius * (rng.uniform(0.05, 0.9) if rng.random() < 0.3 else rng.uniform(1.5, 4))
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*(centre + distance * direction))
    up = np.cross(direction, rng.normal(size=3))
    camera.SetViewUp(*(up / (np.linalg.norm(up) + 1e-12)))
    camera.SetViewAngle(float(rng.uniform(10, 90)))
    renderer.ResetCameraClippingRange()
    if distance < radius:
        camera.SetClippingRange(radius * 1e-3, radius * 4)
    camera.SetParallelScale(radius * float(rng.uniform(0.1, 1.5)))


def main():
    rng = np.random.default_rng(option("--seed", 1))
    frames = option("--frames", 400)
    checks = Checks()
    scene = Scene()
    start = time.time()
    rendered = reported = drawn = 0
    for frame in range(frames):
        if frame % 4 == 0:
            scene.set_input(random_volume(rng))
        random_transfer_function(scene, rng)
        random_camera(scene, rng)
        scene.mapper.SetSampleDistance(float(10.0 ** rng.uniform(-2, 0.6)) *
                                       min(scene.image.GetSpacing()))
        scene.mapper.SetUsePassOneBounds(int(rng.random() < 0.8))
        scene.mapper.SetNumberOfThreads(int(rng.integers(0, 4)))
        scene.window.SetSize(int(rng.integers(1, 200)), int(rng.integers(1, 200)))
        scene.errors.clear()
        frame_start = time.time()
        scene.render()
        elapsed = time.time() - frame_start
        image = scene.float_image()
        if scene.errors:
            reported += 1
            ok = all("Cannot" in e for e in scene.errors)
        else:
            rendered += 1
            drawn += 1 if scene.mapper.GetLastRaysCast() > 0 else 0
            ok = image.size > 0 and bool(np.all(np.isfinite(image))) and \
                bool(np.all(image >= 0)) and bool(np.all(image <= 1 + 1e-4))
        ok = ok and elapsed < 20.0
        if not ok:
            checks.check(False, "frame %d (seed %d): errors %s, %.1f s" %
                         (frame, option("--seed", 1), scene.errors[:1], elapsed))
    checks.check(rendered > frames // 2 and drawn > rendered // 3,
                 "%d frames rendered finite images (%d of them cast rays), %d reported an error, "
                 "in %.0f s" % (rendered, drawn, reported, time.time() - start))
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
