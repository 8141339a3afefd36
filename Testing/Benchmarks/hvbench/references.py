"""Reference images of the optical model (cached on disk) and the error of a frame against one.

Runs in the benchmark's process only: it needs the project's vtkHybridVolumeReference and
vtkHybridVolumeImageCompare, Debian's VTK and numpy, which come in through init().
"""
import hashlib
import json
import math
import os
import time

from . import BenchmarkError
from .measurement import MessageLog

# Bump when the layout of a cached reference changes; old entries are then recomputed.
REFERENCE_CACHE_FORMAT = 1
# The sources whose content is part of a cached reference's key: the integrator and the code it
# calls (ray geometry, box clipping, opacity correction, trilinear sampling, scene matrices).
# Editing any of them invalidates every cached reference (hvParallel, threads only, is left out).
REFERENCE_SOURCE_FILES = [
    "Rendering/Core/hvReference.h",
    "Rendering/Core/hvReference.cxx",
    "Rendering/Core/hvCulling.h",
    "Rendering/Core/hvCulling.cxx",
    "Rendering/Core/hvRayGeometry.h",
    "Rendering/Core/hvRayGeometry.cxx",
    "Rendering/Core/hvTransferTable.h",
    "Rendering/Core/hvTransferTable.cxx",
    "Rendering/Core/hvVolume.h",
    "Rendering/vtkHybridVolumeScene.h",
    "Rendering/vtkHybridVolumeScene.cxx",
    "Rendering/vtkHybridVolumeReference.h",
    "Rendering/vtkHybridVolumeReference.cxx",
]

vtk = None
numpy = None
numpy_support = None


def init(vtk_module, numpy_module, numpy_support_module):
    global vtk, numpy, numpy_support
    vtk, numpy, numpy_support = vtk_module, numpy_module, numpy_support_module


def numpy_to_rgb_image(pixels):
    """A (height, width, 3) array, bottom-up, as vtkImageData with 3-component point scalars:
    float where the array is float (a reference), unsigned char where it is (a frame)."""
    height, width, _ = pixels.shape
    array_type = vtk.VTK_UNSIGNED_CHAR if pixels.dtype == numpy.uint8 else vtk.VTK_FLOAT
    array = numpy_support.numpy_to_vtk(numpy.ascontiguousarray(pixels).reshape(-1, 3), deep=1,
                                       array_type=array_type)
    array.SetName("pixels")
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(array)
    return image


def rgb_image_to_numpy(image):
    width, height, _ = image.GetDimensions()
    array = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return numpy.array(array, dtype=numpy.float32).reshape(height, width, -1)[:, :, :3]


def source_digest(repository_root, relative_paths):
    digest = hashlib.sha256()
    for relative in relative_paths:
        path = os.path.join(repository_root, relative)
        digest.update(relative.encode())
        if os.path.isfile(path):
            with open(path, "rb") as source:
                digest.update(source.read())
        else:
            digest.update(b"(absent)")
    return digest.hexdigest()[:16]


class ReferenceCache:
    """Reference images of the optical model on disk (.npy), keyed by a hash of everything they
    depend on: the data file (name, size, mtime), the property (transfer function nodes, shading),
    the camera, the window size, the background, the step and the integrator's source."""

    def __init__(self, folder, step_fraction, recompute, reference_class, repository_root):
        self.folder = folder
        self.step_fraction = step_fraction
        self.recompute = recompute
        self.reference_class = reference_class
        self.integrator_digest = source_digest(repository_root, REFERENCE_SOURCE_FILES)

    def key(self, scene):
        """The cache key of a scene description's reference (the same keys as before scene
        descriptions existed, so that cached references stay valid)."""
        data = scene["data"]
        key = {
            "format": REFERENCE_CACHE_FORMAT,
            "data": {"file": os.path.basename(data["path"]), "file_bytes": data["file_bytes"],
                     "file_mtime_ns": data["file_mtime_ns"]},
            "transfer_function": scene["transfer_function"],
            "property": scene["property"],
            "camera": scene["camera"],
            "window_size": scene["window"]["size"],
            "background": scene["window"]["background"],
            "step_fraction": self.step_fraction,
            "integrator_source": self.integrator_digest,
        }
        # What only the feature cases have (absent elsewhere, so the other keys stay as before).
        for name in ("derivation", "components"):
            if name in data:
                key[name] = data[name]
        if scene.get("blend_mode", "composite") != "composite":
            key["blend_mode"] = scene["blend_mode"]
        if scene.get("cropping"):
            key["cropping"] = scene["cropping"]
        return key

    def get(self, scene, stage, volume):
        """(reference image, how it was obtained, seconds spent, cache file stem) of the scene
        shown on `stage` with `volume`."""
        key = self.key(scene)
        key_hash = hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:20]
        width, height = key["window_size"]
        stem = os.path.join(self.folder, "%s-%dx%d-%s" % (scene["id"].replace("/", "-"), width,
                                                          height, key_hash))
        start = time.perf_counter()
        if os.path.isfile(stem + ".npy") and not self.recompute:
            pixels = numpy.load(stem + ".npy")
            if list(pixels.shape) == [height, width, 3]:
                return numpy_to_rgb_image(pixels), "cached", time.perf_counter() - start, stem
        reference = self.reference_class()
        reference.SetStepFraction(self.step_fraction)
        reference.SetNumberOfThreads(0)
        log = MessageLog(vtk, reference)
        if not reference.Compute(stage.renderer, volume):
            raise BenchmarkError("the reference of %s failed: %s" % (scene["id"],
                                                                    "; ".join(log.errors)))
        pixels = rgb_image_to_numpy(reference.GetOutput())
        if list(pixels.shape[:2]) != [height, width]:
            raise BenchmarkError("the reference of %s is %dx%d, the window %dx%d" % (
                scene["id"], pixels.shape[1], pixels.shape[0], width, height))
        os.makedirs(self.folder, exist_ok=True)
        numpy.save(stem + ".npy", pixels)
        with open(stem + ".json", "w") as key_file:
            json.dump(key, key_file, indent=1, sort_keys=True)
        return numpy_to_rgb_image(pixels), "computed", time.perf_counter() - start, stem


def compare_images(comparator_class, test_image, reference_image):
    """The error of a frame (vtkImageData, 8-bit RGB) against a reference."""
    comparator = comparator_class()
    log = MessageLog(vtk, comparator)
    comparator.SetInputData(0, test_image)
    comparator.SetInputData(1, reference_image)
    comparator.Update()
    if log.errors:
        raise BenchmarkError("vtkHybridVolumeImageCompare failed: " + "; ".join(log.errors))
    psnr = comparator.GetPSNR()
    return {
        "rmse": comparator.GetRMSE(),
        "psnr_db": psnr if math.isfinite(psnr) else None,  # None: identical images
        "max_255": comparator.GetMaximumDifference(),
        "bad_fraction": comparator.GetBadPixelFraction(),
    }


def write_png(image, path):
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    if image.GetPointData().GetScalars().GetDataType() != vtk.VTK_UNSIGNED_CHAR:
        cast = vtk.vtkImageShiftScale()
        cast.SetInputData(image)
        cast.SetScale(255.0)
        cast.ClampOverflowOn()
        cast.SetOutputScalarTypeToUnsignedChar()
        writer.SetInputConnection(cast.GetOutputPort())
    else:
        writer.SetInputData(image)
    writer.Write()
