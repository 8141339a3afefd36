#!/usr/bin/env python3
"""Time against error: vtkHybridVolumeMapper next to VTK's own volume mappers.

Renders, in one process, one render window and with one camera, window size and transfer
function per case, every renderer at every sample distance; measures the first frame, still
frames (median and min), a frame right after a transfer-function edit, the process memory, and
the error against the reference image of the optical model (../shared/docs/optical-model.md);
writes a JSON file of every figure, a Markdown report and matplotlib charts.

Renderers: vtkHybridVolumeMapper (pass-1 slice distance 1 and 4, and with pass-1 bounds off),
vtkFixedPointVolumeRayCastMapper at full quality, vtkGPUVolumeRayCastMapper (Mesa's llvmpipe on
machines without a GPU). Cases: data set x transfer function (steep, smooth; shaded) x view
(axis-aligned parallel, oblique perspective, perspective close-up).

Run it under an X server with the Python that has VTK:

    xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 Testing/Benchmarks/benchmark.py --quick

The benchmark never fails on time; it exits non-zero only on real errors (missing data, a
renderer or the reference reporting an error, an unusable environment).
"""
import argparse
import ctypes
import datetime
import hashlib
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time
import traceback

BENCHMARK_DIR = os.path.dirname(os.path.abspath(__file__))
REPOSITORY_ROOT = os.path.abspath(os.path.join(BENCHMARK_DIR, "..", ".."))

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

ALL_DATA_SETS = ["aneurism", "engine", "cthead8", "cranium", "stent", "bunny"]
ALL_VIEWS = ["axis", "oblique", "closeup"]
ALL_TRANSFER_FUNCTIONS = ["steep", "smooth"]
# "iso": iso-surface blending at the data set's threshold + 1% of its range (the paper's Figure 7,
# left column). No reference image exists for it (the optical model defines composite images), and
# vtkFixedPointVolumeRayCastMapper has no iso-surface mode: times only, our mapper and the GPU's.
TRANSFER_FUNCTION_CHOICES = ALL_TRANSFER_FUNCTIONS + ["iso"]

# What each mode runs; command-line options override any entry.
MODES = {
    "full": {
        "datasets": ALL_DATA_SETS,
        "views": ALL_VIEWS,
        "transfer_functions": ALL_TRANSFER_FUNCTIONS,
        "sample_distances": [2.0, 1.0, 0.5, 0.25],
        "size": 512,
        "frames": 5,
        "output_dir": os.path.join(BENCHMARK_DIR, "results"),
    },
    "quick": {
        "datasets": ["aneurism", "engine"],
        "views": ["oblique"],
        "transfer_functions": ALL_TRANSFER_FUNCTIONS,
        "sample_distances": [2.0, 1.0, 0.5],
        "size": 256,
        "frames": 5,
        "output_dir": os.path.join(BENCHMARK_DIR, "results-quick"),
    },
}

# The renderer whose figures stand for "this project" in the headline: the mapper's defaults.
HEADLINE_RENDERER = "hybrid-s1"
# Table 1 of the paper: 0.5 voxel (the mapper's default step) from the oblique view.
TABLE1_SAMPLE_DISTANCE = 0.5
TABLE1_VIEW = "oblique"

PASS_COLUMNS = [  # (JSON key, getter of vtkHybridVolumeMapper, Table 1 column)
    ("samples_per_ray", "GetLastSamplesPerRay", "#Smp"),
    ("texrnd_s", "GetLastPassOneTime", "TexRnd"),
    ("zbops_s", "GetLastReadBackTime", "ZbOps"),
    ("raycast_s", "GetLastRayCastTime", "RayCast"),
    ("display_s", "GetLastDisplayTime", "Display"),
    ("total_s", "GetLastTotalTime", "Total"),
    ("rays_cast", "GetLastRaysCast", "rays"),
    ("samples", "GetLastSamples", "samples"),
]

# Filled by import_libraries() once the command line is parsed (so that --help needs no VTK).
vtk = None
numpy = None
numpy_support = None
pyplot = None
hybridvolume = None


class BenchmarkError(Exception):
    """A real error: the benchmark cannot go on."""


# ------------------------------------------------------------------------------------------------
# Libraries and the machine
# ------------------------------------------------------------------------------------------------
def python_package_dirs(build_dir):
    """Folders under a build tree that may hold the `hybridvolume` package."""
    lib = os.path.join(build_dir, "lib")
    if not os.path.isdir(lib):
        return []
    return [os.path.join(lib, name, "site-packages") for name in sorted(os.listdir(lib))
            if name.startswith("python3") and
            os.path.isdir(os.path.join(lib, name, "site-packages", "hybridvolume"))]


def import_libraries(build_dir):
    """Imports VTK, numpy, matplotlib and the project's package (from PYTHONPATH or the build
    tree)."""
    global vtk, numpy, numpy_support, pyplot, hybridvolume
    os.environ.setdefault("VTK_SMP_BACKEND_IN_USE", "STDThread")
    try:
        import vtk as vtk_module
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations)
        import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (VTK's volume mappers)
        from vtkmodules.util import numpy_support as numpy_support_module
        import numpy as numpy_module
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot_module
    except ImportError as error:
        raise BenchmarkError("cannot import VTK, numpy or matplotlib (%s); run the benchmark "
                             "with Debian's /usr/bin/python3, which has ParaView's VTK "
                             "(python3-numpy, python3-matplotlib)" % error)
    for folder in python_package_dirs(build_dir):
        if folder not in sys.path:
            sys.path.insert(0, folder)
    try:
        import hybridvolume as hybridvolume_module
    except ImportError as error:
        raise BenchmarkError("cannot import the project's Python package (%s): build it "
                             "(Scripts/build.sh) and pass --build-dir, or put its site-packages "
                             "folder on PYTHONPATH" % error)
    vtk, numpy, numpy_support, pyplot, hybridvolume = (
        vtk_module, numpy_module, numpy_support_module, pyplot_module, hybridvolume_module)
    vtk.vtkSMPTools.SetBackend("STDThread")  # ParaView's VTK defaults to Sequential


def project_class(name):
    """A class of the project's package, or None where this build does not have it yet."""
    return getattr(hybridvolume, name, None)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def memory_total_mib():
    return read_status_kib("MemTotal", "/proc/meminfo") / 1024.0


def git_state():
    def git(*arguments):
        try:
            return subprocess.run(["git", "-C", REPOSITORY_ROOT] + list(arguments),
                                  capture_output=True, text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return None
    status = git("status", "--porcelain")
    return {"commit": git("rev-parse", "HEAD"), "describe": git("log", "-1", "--format=%h %s"),
            "uncommitted_changes": bool(status) if status is not None else None}


def opengl_strings(window):
    """The OpenGL renderer, version and vendor strings of the render window's context."""
    found = {}
    for line in window.ReportCapabilities().splitlines():
        for key in ("renderer", "version", "vendor"):
            prefix = "OpenGL %s string:" % key
            if line.startswith(prefix):
                found[key] = line[len(prefix):].strip()
    return found


def describe_machine(window):
    return {
        "cpu": cpu_model(),
        "logical_cores": os.cpu_count(),
        "cores_available_to_process": len(os.sched_getaffinity(0)),
        "memory_total_mib": round(memory_total_mib()),
        "load_average_at_start": [round(value, 2) for value in os.getloadavg()],
        "opengl": opengl_strings(window),
        "vtk_rendering_backend": window.GetRenderingBackend(),
        "vtk_version": vtk.vtkVersion.GetVTKVersion(),
        "vtk_smp_backend": vtk.vtkSMPTools.GetBackend(),
        "python": platform.python_version(),
        "platform": platform.platform(),
    }


# ------------------------------------------------------------------------------------------------
# Memory: resident set size of the whole process (/proc/self/status)
# ------------------------------------------------------------------------------------------------
def read_status_kib(field, path="/proc/self/status"):
    with open(path) as status:
        for line in status:
            if line.startswith(field + ":"):
                return float(line.split()[1])
    return float("nan")


def reset_peak_rss():
    """Resets VmHWM (the peak RSS) to the current RSS; False where the kernel refuses."""
    try:
        with open("/proc/self/clear_refs", "w") as clear_refs:
            clear_refs.write("5")
        return True
    except OSError:
        return False


def return_free_heap_to_system():
    """Hands freed malloc memory back to the system, so that a run's RSS growth is its own."""
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass


class MemoryProbe:
    """RSS before, after and at its peak over one renderer's run, in MiB."""

    def __init__(self):
        return_free_heap_to_system()
        self.peak_is_per_run = reset_peak_rss()
        self.before_mib = read_status_kib("VmRSS") / 1024.0

    def finish(self):
        peak = read_status_kib("VmHWM") / 1024.0
        after = read_status_kib("VmRSS") / 1024.0
        return {
            "rss_before_mib": round(self.before_mib, 1),
            "rss_after_mib": round(after, 1),
            "peak_rss_mib": round(peak, 1),
            "peak_growth_mib": round(peak - self.before_mib, 1) if self.peak_is_per_run else None,
            "peak_is_per_run": self.peak_is_per_run,
        }


# ------------------------------------------------------------------------------------------------
# Data, transfer functions, views
# ------------------------------------------------------------------------------------------------
def read_data_set(data_dir, name):
    path = os.path.join(data_dir, name + ".vti")
    if not os.path.isfile(path):
        raise BenchmarkError("data set %s not found at %s (use --data-dir)" % (name, path))
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        raise BenchmarkError("%s has no point scalars" % path)
    if not image.GetDirectionMatrix().IsIdentity():
        # The GPU mapper measures distances in data units; equal to world units only here.
        raise BenchmarkError("%s has a direction matrix; the benchmark's unit conversion for "
                             "vtkGPUVolumeRayCastMapper assumes none" % path)
    stat = os.stat(path)
    info = {
        "name": name,
        "file": os.path.basename(path),
        "file_bytes": stat.st_size,
        "file_mtime_ns": stat.st_mtime_ns,
        "dimensions": list(image.GetDimensions()),
        "spacing": list(image.GetSpacing()),
        "scalar_type": scalars.GetDataTypeAsString(),
        "scalar_range": list(scalars.GetRange()),
        "smallest_spacing": min(image.GetSpacing()),
    }
    return image, info


def make_property(data_info, transfer_function):
    prop = vtk.vtkVolumeProperty()
    low, high = data_info["scalar_range"]
    presets = hybridvolume.vtkHybridVolumePresets
    iso = transfer_function == "iso"
    if iso:
        threshold = presets.GetThreshold(data_info["name"], low, high)
        prop.GetIsoSurfaceValues().SetValue(0, threshold + 0.01 * (high - low))
    if not presets.ApplyTransferFunction(prop, data_info["name"], low, high,
                                         "steep" if iso else transfer_function):
        raise BenchmarkError("no %s transfer function for %s" % (transfer_function,
                                                                 data_info["name"]))
    presets.ApplyShading(prop)
    return prop


def function_nodes(function, values_per_node):
    nodes = []
    for index in range(function.GetSize()):
        node = [0.0] * values_per_node
        function.GetNodeValue(index, node)
        nodes.append(node)
    return nodes


def describe_property(prop):
    """Everything of the property that the image depends on (part of the reference key)."""
    return {
        "opacity_nodes": function_nodes(prop.GetScalarOpacity(0), 4),
        "color_nodes": function_nodes(prop.GetRGBTransferFunction(0), 6),
        "scalar_opacity_unit_distance": prop.GetScalarOpacityUnitDistance(0),
        "shade": prop.GetShade(0),
        "ambient": prop.GetAmbient(0),
        "diffuse": prop.GetDiffuse(0),
        "specular": prop.GetSpecular(0),
        "specular_power": prop.GetSpecularPower(0),
        "interpolation": prop.GetInterpolationTypeAsString(),
    }


def set_named_view(renderer, view):
    """Puts the active camera in one of the benchmark's views of the volumes in `renderer`.

    axis: parallel projection, looking down -z with y up (the slice stack faces the viewer).
    oblique: perspective, the tests' view (vtkHybridVolumePresets.ApplyObliqueView: turned 35
    degrees about up and 25 about right).
    closeup: perspective from another oblique direction, the camera 1.2 bounding-sphere radii
    from the centre: near the data, which fills the window and reaches beyond it.
    """
    camera = renderer.GetActiveCamera()
    camera.SetViewAngle(30.0)
    if view == "oblique":
        hybridvolume.vtkHybridVolumePresets.ApplyObliqueView(renderer, False)
        return
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(0.0, 0.0, 1.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetParallelProjection(view == "axis")
    renderer.ResetCamera()
    if view == "closeup":
        camera.Azimuth(-50.0)
        camera.Elevation(20.0)
        bounds = renderer.ComputeVisiblePropBounds()
        radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
        camera.Dolly(camera.GetDistance() / (1.2 * radius))
    elif view != "axis":
        raise BenchmarkError("unknown view %s" % view)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()


CAMERA_FIELDS = [  # (key, getter, setter)
    ("position", "GetPosition", "SetPosition"),
    ("focal_point", "GetFocalPoint", "SetFocalPoint"),
    ("view_up", "GetViewUp", "SetViewUp"),
    ("view_angle", "GetViewAngle", "SetViewAngle"),
    ("parallel_scale", "GetParallelScale", "SetParallelScale"),
    ("parallel_projection", "GetParallelProjection", "SetParallelProjection"),
    ("clipping_range", "GetClippingRange", "SetClippingRange"),
]


def camera_parameters(camera):
    def plain(value):
        return list(value) if isinstance(value, tuple) else value
    return {key: plain(getattr(camera, getter)()) for key, getter, _ in CAMERA_FIELDS}


def apply_camera_parameters(camera, parameters):
    for key, _, setter in CAMERA_FIELDS:
        value = parameters[key]
        arguments = value if isinstance(value, list) else [value]
        getattr(camera, setter)(*arguments)


# ------------------------------------------------------------------------------------------------
# Renderers
# ------------------------------------------------------------------------------------------------
def hybrid_factory(slice_distance, use_pass_one_bounds, scalar_slices=False):
    def create(image, world_sample_distance):
        mapper = hybridvolume.vtkHybridVolumeMapper()
        mapper.SetInputData(image)
        mapper.SetSampleDistance(world_sample_distance)
        mapper.SetSliceDistance(slice_distance)
        mapper.SetUsePassOneBounds(use_pass_one_bounds)
        if scalar_slices:
            mapper.SetPassOneModeToScalarSlices()  # the paper's pass 1, view-independent slices
        mapper.SetNumberOfThreads(0)
        if hasattr(mapper, "SetReuseUnchangedFrames"):
            mapper.SetReuseUnchangedFrames(0)  # every still frame casts its rays again
        return mapper
    return create


def create_fixed_point(image, world_sample_distance):
    """vtkFixedPointVolumeRayCastMapper at full quality: the requested step (world units), one
    ray per pixel, all threads."""
    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetLockSampleDistanceToInputSpacing(0)
    mapper.SetSampleDistance(world_sample_distance)
    mapper.SetImageSampleDistance(1.0)
    mapper.SetNumberOfThreads(os.cpu_count() or 1)
    return mapper


def create_gpu(image, world_sample_distance):
    """vtkGPUVolumeRayCastMapper with the requested step. Its SampleDistance is in data units;
    the volumes here have identity matrices and no direction matrix, so data = world units."""
    mapper = vtk.vtkGPUVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetLockSampleDistanceToInputSpacing(0)
    mapper.SetSampleDistance(world_sample_distance)
    mapper.SetImageSampleDistance(1.0)
    mapper.SetUseJittering(0)
    return mapper


RENDERERS = {  # name: (label, family, factory)
    "hybrid-s1": ("HybridVolume, slice distance 1", "hybrid", hybrid_factory(1, 1)),
    "hybrid-s2": ("HybridVolume, slice distance 2", "hybrid", hybrid_factory(2, 1)),
    "hybrid-s4": ("HybridVolume, slice distance 4", "hybrid", hybrid_factory(4, 1)),
    "hybrid-slices": ("HybridVolume, pass 1 = the paper's scalar slices", "hybrid",
                      hybrid_factory(1, 1, scalar_slices=True)),
    "hybrid-nobounds": ("HybridVolume, pass-1 bounds off", "hybrid", hybrid_factory(1, 0)),
    "fixed-point": ("vtkFixedPointVolumeRayCastMapper", "peer", create_fixed_point),
    "gpu": ("vtkGPUVolumeRayCastMapper", "peer", create_gpu),
}
# Each pass-1 mode of the mapper (brick ranges, the default; the paper's scalar slices), the same
# ray caster without pass-1 bounds, and the two peers.
DEFAULT_RENDERERS = ["hybrid-s1", "hybrid-slices", "hybrid-nobounds", "fixed-point", "gpu"]
# The large data set is rendered from one view only, so that the full run fits in about an hour.
DATASET_VIEWS = {"bunny": ["oblique"]}


def views_for(dataset, views):
    return [view for view in views if view in DATASET_VIEWS.get(dataset, views)]


class MessageLog:
    """Collects the errors and warnings a VTK object reports (instead of printing them)."""

    def __init__(self, vtk_object):
        self.errors = []
        self.warnings = []
        vtk_object.AddObserver(vtk.vtkCommand.ErrorEvent, self.collector(self.errors))
        vtk_object.AddObserver(vtk.vtkCommand.WarningEvent, self.collector(self.warnings))

    @staticmethod
    def collector(messages):
        def collect(_caller, _event, call_data=None):
            messages.append(" ".join(str(call_data).split()) if call_data else "(no message)")
        collect.CallDataType = vtk.VTK_STRING  # VTK passes the message text
        return collect


# ------------------------------------------------------------------------------------------------
# The window, reading it back, the reference and the error
# ------------------------------------------------------------------------------------------------
class Stage:
    """The one render window and renderer of the process; shows one volume at a time."""

    def __init__(self, size):
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(size, size)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.window.AddRenderer(self.renderer)
        self.window.Render()  # creates the context (and the headlight)

    def show(self, volume, camera=None):
        self.renderer.RemoveAllViewProps()
        self.renderer.AddVolume(volume)
        if camera is not None:
            apply_camera_parameters(self.renderer.GetActiveCamera(), camera)

    def clear(self, volume):
        volume.ReleaseGraphicsResources(self.window)
        self.renderer.RemoveAllViewProps()

    def timed_render(self):
        start = time.perf_counter()
        self.window.Render()
        return time.perf_counter() - start

    def read_pixels(self):
        """The RGB pixels of the frame just rendered (back buffer, no re-render), bottom-up."""
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.ShouldRerenderOff()
        grab.Update()
        image = vtk.vtkImageData()
        image.DeepCopy(grab.GetOutput())
        return image

    def size(self):
        return list(self.window.GetSize())


def numpy_to_rgb_image(pixels):
    """A (height, width, 3) float array as vtkImageData with 3-component point scalars."""
    height, width, _ = pixels.shape
    array = numpy_support.numpy_to_vtk(pixels.reshape(-1, 3), deep=1,
                                       array_type=vtk.VTK_FLOAT)
    array.SetName("reference")
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(array)
    return image


def rgb_image_to_numpy(image):
    width, height, _ = image.GetDimensions()
    array = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return numpy.array(array, dtype=numpy.float32).reshape(height, width, -1)[:, :, :3]


def source_digest(relative_paths):
    digest = hashlib.sha256()
    for relative in relative_paths:
        path = os.path.join(REPOSITORY_ROOT, relative)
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

    def __init__(self, folder, step_fraction, recompute):
        self.folder = folder
        self.step_fraction = step_fraction
        self.recompute = recompute
        self.reference_class = project_class("vtkHybridVolumeReference")
        self.integrator_digest = source_digest(REFERENCE_SOURCE_FILES)

    def key(self, data_info, transfer_function, prop, camera, stage):
        return {
            "format": REFERENCE_CACHE_FORMAT,
            "data": {field: data_info[field] for field in ("file", "file_bytes", "file_mtime_ns")},
            "transfer_function": transfer_function,
            "property": describe_property(prop),
            "camera": camera,
            "window_size": stage.size(),
            "background": list(stage.renderer.GetBackground()),
            "step_fraction": self.step_fraction,
            "integrator_source": self.integrator_digest,
        }

    def get(self, case_id, key, stage, volume):
        """(reference image, how it was obtained, seconds spent, cache file)."""
        key_hash = hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:20]
        stem = os.path.join(self.folder, "%s-%dx%d-%s" % (case_id.replace("/", "-"),
                                                          key["window_size"][0],
                                                          key["window_size"][1], key_hash))
        start = time.perf_counter()
        if os.path.isfile(stem + ".npy") and not self.recompute:
            pixels = numpy.load(stem + ".npy")
            if list(pixels.shape) == [key["window_size"][1], key["window_size"][0], 3]:
                return numpy_to_rgb_image(pixels), "cached", time.perf_counter() - start, stem
        reference = self.reference_class()
        reference.SetStepFraction(self.step_fraction)
        reference.SetNumberOfThreads(0)
        log = MessageLog(reference)
        if not reference.Compute(stage.renderer, volume):
            raise BenchmarkError("the reference of %s failed: %s" % (case_id,
                                                                    "; ".join(log.errors)))
        pixels = rgb_image_to_numpy(reference.GetOutput())
        if list(pixels.shape[:2]) != [key["window_size"][1], key["window_size"][0]]:
            raise BenchmarkError("the reference of %s is %dx%d, the window %dx%d" % (
                case_id, pixels.shape[1], pixels.shape[0], key["window_size"][0],
                key["window_size"][1]))
        os.makedirs(self.folder, exist_ok=True)
        numpy.save(stem + ".npy", pixels)
        with open(stem + ".json", "w") as key_file:
            json.dump(key, key_file, indent=1, sort_keys=True)
        return numpy_to_rgb_image(pixels), "computed", time.perf_counter() - start, stem


def compare_images(comparator_class, test_image, reference_image):
    comparator = comparator_class()
    log = MessageLog(comparator)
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


# ------------------------------------------------------------------------------------------------
# One run: one renderer at one sample distance on one case
# ------------------------------------------------------------------------------------------------
def hybrid_statistics(mapper):
    """The last frame's figures of vtkHybridVolumeMapper (Table 1 columns, counts, the oracle)."""
    figures = {key: getattr(mapper, getter)() for key, getter, _ in PASS_COLUMNS}
    if hasattr(mapper, "GetLastFrameReused"):
        figures["frame_reused"] = int(mapper.GetLastFrameReused())
    if hasattr(mapper, "GetLastOracleSamples"):
        oracle, rays = mapper.GetLastOracleSamples(), figures["rays_cast"]
        figures["oracle_samples"] = oracle
        figures["oracle_samples_per_ray"] = oracle / rays if rays else 0.0
        # Comparable across pass-1 modes (which cast different numbers of rays): samples taken
        # per sample an ideal skipper would take.
        figures["samples_over_oracle"] = figures["samples"] / oracle if oracle else None
    return figures


MAPPER_SETTINGS = ["SampleDistance", "SliceDistance", "UsePassOneBounds", "AlphaTestThreshold",
                   "EarlyRayTerminationOpacity", "RefinementThreshold", "ReuseUnchangedFrames",
                   "NumberOfThreads", "AutoAdjustSampleDistances", "ImageSampleDistance",
                   "LockSampleDistanceToInputSpacing", "UseJittering"]


def mapper_settings(mapper):
    """The settings a mapper has among MAPPER_SETTINGS, as the mapper reports them."""
    return {name: getattr(mapper, "Get" + name)() for name in MAPPER_SETTINGS
            if hasattr(mapper, "Get" + name)}


def median_of_each(records):
    return {key: (statistics.median(record[key] for record in records)
                  if all(record[key] is not None for record in records) else None)
            for key in records[0]}


def edit_transfer_function(prop):
    """Lowers the first non-zero scalar-opacity node by 2%; returns how to undo it."""
    opacity = prop.GetScalarOpacity(0)
    for index, node in enumerate(function_nodes(opacity, 4)):
        if node[1] > 0.0:
            edited = list(node)
            edited[1] = 0.98 * node[1]
            opacity.SetNodeValue(index, edited)
            return lambda: opacity.SetNodeValue(index, node)
    raise BenchmarkError("the transfer function has no visible node to edit")


def run_renderer(stage, image, prop, camera, renderer_name, voxel_distance, data_info, settings,
                 reference_image, comparator_class, image_stem, iso_surface=False):
    """Renders one renderer at one sample distance: first frame, still frames, the error of the
    last still frame, a frame after a transfer-function edit; memory over all of it."""
    label, family, factory = RENDERERS[renderer_name]
    world_distance = voxel_distance * data_info["smallest_spacing"]
    memory = MemoryProbe()
    mapper = factory(image, world_distance)
    if iso_surface:
        mapper.SetBlendModeToIsoSurface()
    log = MessageLog(mapper)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    stage.show(volume, camera)

    first_frame = stage.timed_render()
    still_frames, pass_records = [], []
    for _ in range(settings.frames):
        still_frames.append(stage.timed_render())
        if family == "hybrid":
            pass_records.append(hybrid_statistics(mapper))
    frame = stage.read_pixels()

    # Interaction (the paper's Figure 6): frames of pass 1's own preview, no rays, for the
    # headline mapper at the Table 1 step.
    preview_frames = []
    if renderer_name == HEADLINE_RENDERER and voxel_distance == TABLE1_SAMPLE_DISTANCE:
        mapper.SetInteractiveMode(mapper.INTERACTIVE_ALWAYS_PREVIEW)
        for _ in range(settings.frames):
            preview_frames.append(stage.timed_render())
        mapper.SetInteractiveMode(mapper.INTERACTIVE_AUTO)

    restore = edit_transfer_function(prop)
    tf_edit_frame = stage.timed_render()
    tf_edit_passes = hybrid_statistics(mapper) if family == "hybrid" else None
    restore()

    run = {
        "renderer": renderer_name,
        "renderer_label": label,
        "family": family,
        "sample_distance_voxels": voxel_distance,
        "sample_distance_world": world_distance,
        "first_frame_s": first_frame,
        "still_frames_s": still_frames,
        "still_median_s": statistics.median(still_frames),
        "still_min_s": min(still_frames),
        "tf_edit_frame_s": tf_edit_frame,
        "preview_frames_s": preview_frames,
        "preview_median_s": statistics.median(preview_frames) if preview_frames else None,
        "memory": memory.finish(),
        "error": (compare_images(comparator_class, frame, reference_image)
                  if reference_image is not None else None),
        "passes": median_of_each(pass_records) if pass_records else None,
        "tf_edit_passes": tf_edit_passes,
        "still_frames_reused": sum(record.get("frame_reused", 0) for record in pass_records),
        "mapper_settings": mapper_settings(mapper),
        "vtk_errors": log.errors,
        "vtk_warnings": log.warnings,
    }
    if image_stem:
        write_png(frame, "%s-%s-%g.png" % (image_stem, renderer_name, voxel_distance))
    stage.clear(volume)
    return run


# ------------------------------------------------------------------------------------------------
# Matched error: the comparison of the headline
# ------------------------------------------------------------------------------------------------
def runs_of(runs, case_id, renderer_name):
    return [run for run in runs if run["case"] == case_id and run["renderer"] == renderer_name]


def psnr_of(run):
    error = run.get("error")
    if not error:
        return None
    return error["psnr_db"] if error["psnr_db"] is not None else float("inf")


def fastest_reaching(runs, psnr_target):
    candidates = [run for run in runs if psnr_of(run) is not None and psnr_of(run) >= psnr_target]
    return min(candidates, key=lambda run: run["still_median_s"]) if candidates else None


def matched_error_comparison(runs, case_id, peer_name, own_name=HEADLINE_RENDERER):
    """The most demanding accuracy both renderers reach on this case (the lower of their best
    PSNRs), and the fastest setting of each that reaches it."""
    own, peer = runs_of(runs, case_id, own_name), runs_of(runs, case_id, peer_name)
    own_psnrs = [psnr_of(run) for run in own if psnr_of(run) is not None]
    peer_psnrs = [psnr_of(run) for run in peer if psnr_of(run) is not None]
    if not own_psnrs or not peer_psnrs:
        return None
    target = min(max(own_psnrs), max(peer_psnrs))
    own_run, peer_run = fastest_reaching(own, target), fastest_reaching(peer, target)
    return {
        "case": case_id,
        "peer": peer_name,
        "psnr_target_db": target,
        "own": summary_of(own_run),
        "peer_run": summary_of(peer_run),
        "peer_time_over_own_time": peer_run["still_median_s"] / own_run["still_median_s"],
        "own_best_psnr_db": max(own_psnrs),
        "peer_best_psnr_db": max(peer_psnrs),
    }


def equal_step_comparison(runs, case_id, peer_name, voxel_distance, own_name=HEADLINE_RENDERER):
    own = [run for run in runs_of(runs, case_id, own_name)
           if run["sample_distance_voxels"] == voxel_distance]
    peer = [run for run in runs_of(runs, case_id, peer_name)
            if run["sample_distance_voxels"] == voxel_distance]
    if not own or not peer:
        return None
    return {"case": case_id, "peer": peer_name, "own": summary_of(own[0]),
            "peer_run": summary_of(peer[0]),
            "peer_time_over_own_time": peer[0]["still_median_s"] / own[0]["still_median_s"]}


def summary_of(run):
    return {"sample_distance_voxels": run["sample_distance_voxels"],
            "still_median_s": run["still_median_s"], "psnr_db": psnr_of(run)}


def geometric_mean(values):
    values = [value for value in values if value > 0]
    return math.exp(sum(math.log(value) for value in values) / len(values)) if values else None


# ------------------------------------------------------------------------------------------------
# Reports: JSON, Markdown, charts
# ------------------------------------------------------------------------------------------------
def format_seconds(value):
    return "-" if value is None else ("%.3f" % value if value < 10 else "%.1f" % value)


def format_psnr(value):
    if value is None:
        return "-"
    return "identical" if math.isinf(value) else "%.1f" % value


def format_distance(voxels):
    return "%g" % voxels


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(cell) for cell in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


READING_GUIDE = """\
## How to read this

- **Times** are wall-clock seconds around `vtkRenderWindow::Render()` in one process, one
  offscreen window, `{size}x{size}` pixels, one renderer at a time. *first*: the first frame of a
  fresh mapper (it includes each mapper's set-up: our bricks and tables, the fixed-point mapper's
  gradient volumes, the GPU mapper's textures and, for its first use in the process, shader
  compilation); *median* and *min*: {frames} still frames that follow; *TF edit*: the frame right
  after one node of the scalar opacity function is lowered by 2%. On these shared machines times
  drift from run to run: compare ratios within one run.
- **Sample distance** is in voxels: the smallest voxel spacing times this factor. Each mapper gets
  the same length in its own units (ours and the fixed-point mapper's: world units; the GPU
  mapper's: data units, equal to world units here as the volumes have identity matrices).
  The fixed-point mapper runs at full quality (AutoAdjustSampleDistances off, ImageSampleDistance
  1, all threads); the GPU mapper runs on `{gl_renderer}` with AutoAdjustSampleDistances off.
- **Error** is against the reference image of the optical model (`shared/docs/optical-model.md`,
  step = smallest spacing x {step_fraction:g}), computed by `vtkHybridVolumeReference` for the
  same camera, window and property, compared by `vtkHybridVolumeImageCompare` with the window's
  8-bit pixels of the last still frame: PSNR in dB (higher is better), RMSE in 1/255 steps, *max*
  the largest channel difference in 1/255 steps, *bad* the fraction of pixels off by more than
  2/255.
- **Memory** is the resident set size (RSS) of the whole benchmark process from
  `/proc/self/status`: it includes Python, VTK, the loaded data set (shared by all renderers, read
  before the run) and, on llvmpipe, what the GPU mapper's textures and buffers occupy in system
  memory. *peak +MiB* is the peak RSS during the run (VmHWM, reset before each run) minus the RSS
  before it, after freed heap memory is handed back to the system: the memory a renderer adds on
  top of the data. Memory it reuses from earlier runs without touching new pages is not counted.
- **Matched error** (the headline): for each case and peer, the target is the lower of the two
  renderers' best PSNRs over the sample distances run (the most demanding accuracy both reach);
  for each renderer the fastest setting (median still frame) that reaches it is taken, and the
  ratio of their times is given (>1: this project is faster). This project is `{headline}` (the
  mapper's default pass-1 mode). The sample distances form a coarse grid (factors of 2), so a
  matched pair can differ in PSNR by a few dB; both PSNRs are printed.
"""


PASS_HEADER = ["#Smp", "oracle #Smp", "#Smp / oracle", "TexRnd s", "ZbOps s", "RayCast s",
               "Display s", "Total s"]


def pass_cells(passes):
    """Table 1 cells of one run of our mapper (medians over its still frames)."""
    def number(key):
        value = passes.get(key)
        return "-" if value is None else "%.1f" % value
    return [number("samples_per_ray"), number("oracle_samples_per_ray"),
            number("samples_over_oracle")] + [
        format_seconds(passes[key]) for key in ("texrnd_s", "zbops_s", "raycast_s", "display_s",
                                                "total_s")]


def time_and_error(summary, with_step=True):
    text = "%s s, %s dB" % (format_seconds(summary["still_median_s"]),
                            format_psnr(summary["psnr_db"]))
    return text + (" @ %s" % format_distance(summary["sample_distance_voxels"])
                   if with_step else "")


def machine_section(machine):
    return "## Machine\n\n" + markdown_table(
        ["CPU", "cores", "memory", "OpenGL renderer", "OpenGL version", "VTK", "load at start"],
        [[machine["cpu"], machine["cores_available_to_process"],
          "%d MiB" % machine["memory_total_mib"], machine["opengl"].get("renderer", "?"),
          machine["opengl"].get("version", "?"), machine["vtk_version"],
          " ".join(map(str, machine["load_average_at_start"]))]])


def every_run_section(runs):
    rows = []
    for run in runs:
        error = run["error"] or {}
        memory = run["memory"]
        rows.append([
            run["case"], run["renderer"], format_distance(run["sample_distance_voxels"]),
            format_seconds(run["first_frame_s"]), format_seconds(run["still_median_s"]),
            format_seconds(run["still_min_s"]), format_seconds(run["tf_edit_frame_s"]),
            format_psnr(psnr_of(run)),
            "%.2f" % (255 * error["rmse"]) if error else "-",
            "%.0f" % error["max_255"] if error else "-",
            "%.1f%%" % (100 * error["bad_fraction"]) if error else "-",
            "%.0f" % memory["peak_rss_mib"],
            "-" if memory["peak_growth_mib"] is None else "%+.0f" % memory["peak_growth_mib"]])
    out = ["## Every run\n\n", markdown_table(
        ["case", "renderer", "step (voxels)", "first s", "median s", "min s", "TF edit s",
         "PSNR dB", "RMSE /255", "max /255", "bad", "peak RSS MiB", "peak +MiB"], rows)]
    rows = [[run["case"], run["renderer"], format_distance(run["sample_distance_voxels"])] +
            pass_cells(run["passes"]) + [format_seconds(run["still_median_s"])]
            for run in runs if run["passes"]]
    if rows:
        out.append("\n## Our mapper's passes in every run (medians over the still frames)\n\n")
        out.append(markdown_table(["case", "renderer", "step (voxels)"] + PASS_HEADER +
                                  ["frame s"], rows))
    return "".join(out)


def markdown_report(report):
    benchmark = report["benchmark"]
    settings = benchmark["settings"]
    machine = report["machine"]
    git = benchmark["git"]
    out = ["# HybridVolume benchmark (%s run)\n\n" % benchmark["mode"],
           "Run %s, %.0f s, commit `%s`%s.\nCommand: `%s`.\n\n" % (
               benchmark["started"], benchmark["wall_s"], git.get("describe"),
               " (with uncommitted changes)" if git.get("uncommitted_changes") else "",
               benchmark["command"]),
           machine_section(machine), "\n",
           READING_GUIDE.format(size=settings["size"], frames=settings["frames"],
                                step_fraction=settings["step_fraction"],
                                gl_renderer=machine["opengl"].get("renderer", "?"),
                                headline=HEADLINE_RENDERER)]
    out += ["- **Note:** %s\n" % note for note in report["notes"]]
    out += ["\n", headline_section(report), "\n", table1_section(report), "\n",
            preview_section(report), "\n", every_run_section(report["runs"])]
    if report["problems"]:
        out.append("\n## Problems\n\n" + "".join("- %s\n" % p for p in report["problems"]))
    return "".join(out)


def preview_section(report):
    """Frame rate of the interactive preview (pass 1's own image) against the still frame."""
    rows = []
    for run in report["runs"]:
        if run.get("preview_median_s"):
            rows.append([run["case"], format_seconds(run["preview_median_s"]),
                         "%.1f" % (1.0 / run["preview_median_s"]),
                         format_seconds(run["still_median_s"]),
                         "%.1f" % (1.0 / run["still_median_s"])])
    if not rows:
        return ""
    return ("## Interaction: preview against still frames\n\n"
            "The preview is what the mapper shows while the user interacts (pass 1's composited "
            "slices, unshaded, no rays); the still frame casts rays (%s at %g voxel). Medians; "
            "on llvmpipe pass 1 runs on the CPU too, so the preview is not always the faster.\n\n"
            % (HEADLINE_RENDERER, TABLE1_SAMPLE_DISTANCE)
            + markdown_table(["case", "preview s", "preview fps", "still s", "still fps"], rows))


def headline_section(report):
    renderers = report["benchmark"]["settings"]["renderers"]
    peers = [name for name in renderers if RENDERERS[name][1] == "peer"]
    out = ["## Headline: this project's time and error next to each peer's\n\n"]
    if HEADLINE_RENDERER not in renderers or not peers:
        return out[0] + "Not available: the run lacks %s or a peer.\n" % HEADLINE_RENDERER
    matched = [comparison for comparison in report["matched_error"] if comparison]
    if matched:
        for peer in peers:
            ratios = [c["peer_time_over_own_time"] for c in matched if c["peer"] == peer]
            if ratios:
                out.append("- **%s**: at matched error its still frame takes **%.2fx** the time "
                           "of ours (geometric mean over %d cases; range %.2f-%.2f).\n" % (
                               peer, geometric_mean(ratios), len(ratios), min(ratios),
                               max(ratios)))
        rows = [[c["case"], c["peer"], format_psnr(c["psnr_target_db"]),
                 time_and_error(c["own"]), time_and_error(c["peer_run"]),
                 "%.2f" % c["peer_time_over_own_time"],
                 "%s / %s" % (format_psnr(c["own_best_psnr_db"]),
                              format_psnr(c["peer_best_psnr_db"]))] for c in matched]
        out.append("\nAt matched error (see *How to read this*); median still frame, PSNR @ "
                   "sample distance in voxels:\n\n")
        out.append(markdown_table(["case", "peer", "target dB", HEADLINE_RENDERER, "peer",
                                   "peer time / ours", "best dB ours / peer"], rows))
    else:
        out.append("No error figures in this run (no reference), so no matched-error "
                   "comparison.\n")
    equal = [comparison for comparison in report["equal_step"] if comparison]
    if equal:
        out.append("\nAt the same sample distance (%g voxel), for reference:\n\n" %
                   TABLE1_SAMPLE_DISTANCE)
        rows = [[c["case"], c["peer"], time_and_error(c["own"], False),
                 time_and_error(c["peer_run"], False), "%.2f" % c["peer_time_over_own_time"]]
                for c in equal]
        out.append(markdown_table(["case", "peer", HEADLINE_RENDERER, "peer",
                                   "peer time / ours"], rows))
    return "".join(out)


def table1_runs(report):
    """The runs of the paper's Table 1: per data set and transfer function, every hybrid renderer
    at the Table-1 sample distance (or the nearest run) from the Table-1 view (or the first)."""
    settings = report["benchmark"]["settings"]
    view = TABLE1_VIEW if TABLE1_VIEW in settings["views"] else settings["views"][0]
    distance = min(settings["sample_distances"], key=lambda d: abs(d - TABLE1_SAMPLE_DISTANCE))
    selected = [run for run in report["runs"] if run["family"] == "hybrid" and run["passes"] and
                run["view"] == view and run["sample_distance_voxels"] == distance]
    return selected, view, distance


def table1_section(report):
    selected, view, distance = table1_runs(report)
    size = report["benchmark"]["settings"]["size"]
    out = ["## The paper's Table 1: our mapper's passes\n\n"]
    if not selected:
        return out[0] + "No runs of our mapper.\n"
    out.append("View `%s`, sample distance %g voxel, %dx%d, medians over the still frames. #Smp: "
               "samples per ray cast; oracle #Smp: the samples per ray cast an ideal skipper "
               "would still take (first to last visible sample before termination); #Smp / "
               "oracle: all samples over the oracle's (comparable across pass-1 modes, which "
               "cast different numbers of rays). Times in seconds. Chart: `passes.png`.\n\n" % (
                   view, distance, size, size))
    rows = [[run["dataset"], run["transfer_function"], run["renderer"]] +
            pass_cells(run["passes"]) for run in selected]
    out.append(markdown_table(["data", "TF", "renderer"] + PASS_HEADER, rows))
    return "".join(out)


RENDERER_STYLES = {  # colour, marker
    "hybrid-s1": ("tab:red", "o"), "hybrid-s2": ("tab:pink", "v"), "hybrid-s4": ("tab:orange", "s"),
    "hybrid-nobounds": ("tab:brown", "^"), "hybrid-slices": ("tab:purple", "X"),
    "fixed-point": ("tab:blue", "D"),
    "gpu": ("tab:green", "P"),
}


def plot_pareto(report, output_dir):
    """Per data set: one panel per transfer function and view, median still time against PSNR,
    one curve per renderer through its sample distances."""
    settings = report["benchmark"]["settings"]
    written = []
    for dataset in [info["name"] for info in report["datasets"]]:
        if not any(run["dataset"] == dataset for run in report["runs"]):
            continue
        rows, columns = settings["transfer_functions"], settings["views"]
        figure, axes = pyplot.subplots(len(rows), len(columns), squeeze=False,
                                       figsize=(max(7.5, 4.6 * len(columns)), 3.8 * len(rows)))
        has_error = any(run["error"] for run in report["runs"] if run["dataset"] == dataset)
        for row, tf in enumerate(rows):
            for column, view in enumerate(columns):
                axis = axes[row][column]
                case_id = "%s/%s/%s" % (dataset, tf, view)
                for name in settings["renderers"]:
                    runs = sorted(runs_of(report["runs"], case_id, name),
                                  key=lambda run: -run["sample_distance_voxels"])
                    points = [(psnr_of(run) if has_error else run["sample_distance_voxels"],
                               run["still_median_s"], run["sample_distance_voxels"])
                              for run in runs if not has_error or psnr_of(run) is not None]
                    points = [p for p in points if not math.isinf(p[0])]
                    if not points:
                        continue
                    colour, marker = RENDERER_STYLES[name]
                    axis.plot([p[0] for p in points], [p[1] for p in points], marker=marker,
                              color=colour, label=name)
                    for x, y, distance in points:
                        axis.annotate(format_distance(distance), (x, y), fontsize=7,
                                      textcoords="offset points", xytext=(3, 3))
                axis.set_yscale("log")
                axis.set_title("%s, %s, %s" % (dataset, tf, view), fontsize=10)
                axis.set_xlabel("PSNR vs reference (dB)" if has_error else
                                "sample distance (voxels; no reference)")
                axis.set_ylabel("median still frame (s)")
                axis.grid(True, which="both", alpha=0.3)
        handles, labels = axes[0][0].get_legend_handles_labels()
        if labels:
            figure.legend(handles, labels, loc="lower center", ncol=min(len(labels), 3),
                          fontsize=8)
        figure.suptitle("%s: time against error at %dx%d\n(point labels: sample distance in "
                        "voxels; lower right is better)" % (dataset, settings["size"],
                                                             settings["size"]), fontsize=10)
        figure.tight_layout(rect=(0, 0.1 if len(rows) < 2 else 0.06, 1, 0.93))
        path = os.path.join(output_dir, "pareto_%s.png" % dataset)
        figure.savefig(path, dpi=110)
        pyplot.close(figure)
        written.append(path)
    return written


def plot_passes(report, output_dir):
    """Stacked bars of our mapper's pass times per data set and transfer function (Table 1)."""
    selected, view, distance = table1_runs(report)
    if not selected:
        return []
    parts = [("texrnd_s", "TexRnd (pass 1)", "tab:blue"), ("zbops_s", "ZbOps (read-back)",
                                                           "tab:orange"),
             ("raycast_s", "RayCast (pass 2)", "tab:red"), ("display_s", "Display", "tab:green")]
    figure, axis = pyplot.subplots(figsize=(max(6.0, 0.55 * len(selected) + 2), 4.5))
    positions, labels, group_starts = [], [], []
    position, previous_group = 0.0, None
    for run in selected:
        group = (run["dataset"], run["transfer_function"])
        if group != previous_group:
            position += 0.6 if previous_group else 0.0
            group_starts.append((position, "%s\n%s" % group))
            previous_group = group
        positions.append(position)
        labels.append(run["renderer"].replace("hybrid-", ""))
        position += 1.0
    bottoms = [0.0] * len(selected)
    for key, label, colour in parts:
        heights = [run["passes"][key] for run in selected]
        axis.bar(positions, heights, bottom=bottoms, color=colour, label=label, width=0.8)
        bottoms = [b + h for b, h in zip(bottoms, heights)]
    for x, run, top in zip(positions, selected, bottoms):
        axis.annotate("%.0f" % run["passes"]["samples_per_ray"], (x, top), ha="center",
                      fontsize=7, textcoords="offset points", xytext=(0, 2))
    axis.set_xticks(positions)
    axis.set_xticklabels(labels, fontsize=7)
    for start, text in group_starts:
        axis.annotate(text, (start - 0.4, 0), xycoords=("data", "axes fraction"),
                      xytext=(0, -30), textcoords="offset points", fontsize=8, va="top")
    axis.set_ylabel("seconds (median still frame)")
    axis.set_title("Our mapper's passes, view %s, %g voxel, %dx%d (numbers: samples per ray)" % (
        view, distance, report["benchmark"]["settings"]["size"],
        report["benchmark"]["settings"]["size"]), fontsize=9)
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.subplots_adjust(bottom=0.25)
    path = os.path.join(output_dir, "passes.png")
    figure.savefig(path, dpi=110)
    pyplot.close(figure)
    return [path]


def finite_or_none(value):
    """The report with every NaN or infinity replaced by None (JSON has neither)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: finite_or_none(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_or_none(item) for item in value]
    return value


def write_json(report, output_dir):
    os.makedirs(output_dir, exist_ok=True)
    json_path = os.path.join(output_dir, "results.json")
    with open(json_path + ".tmp", "w") as json_file:
        json.dump(finite_or_none(report), json_file, indent=1, allow_nan=False)
    os.replace(json_path + ".tmp", json_path)
    return json_path


def write_reports(report, output_dir):
    json_path = write_json(report, output_dir)
    markdown_path = os.path.join(output_dir, "results.md")
    with open(markdown_path, "w") as markdown_file:
        markdown_file.write(markdown_report(report))
    return ([json_path, markdown_path] + plot_pareto(report, output_dir) +
            plot_passes(report, output_dir))


# ------------------------------------------------------------------------------------------------
# The whole run
# ------------------------------------------------------------------------------------------------
class RunSettings:
    def __init__(self, arguments, mode):
        plan = dict(MODES[mode])
        for key in ("datasets", "views", "transfer_functions", "sample_distances", "size",
                    "frames", "output_dir"):
            value = getattr(arguments, key)
            if value is not None:
                plan[key] = value
        self.mode = mode
        self.datasets = plan["datasets"]
        self.views = plan["views"]
        self.transfer_functions = plan["transfer_functions"]
        self.sample_distances = sorted(plan["sample_distances"], reverse=True)
        self.size = plan["size"]
        self.frames = plan["frames"]
        self.output_dir = os.path.abspath(plan["output_dir"])
        self.renderers = arguments.renderers or DEFAULT_RENDERERS
        self.data_dir = os.path.abspath(arguments.data_dir)
        self.cache_dir = os.path.abspath(arguments.cache_dir)
        self.step_fraction = arguments.step_fraction

    def as_dict(self):
        return dict(vars(self))

    def number_of_cases(self):
        return sum(len(views_for(dataset, self.views)) for dataset in self.datasets) * len(
            self.transfer_functions)


def progress(text):
    print(text, flush=True)


def describe_error(run):
    error = run["error"]
    if not error:
        return ""
    return ", PSNR %s dB, max %.0f, bad %.1f%%" % (format_psnr(psnr_of(run)), error["max_255"],
                                                  100 * error["bad_fraction"])


def describe_run(run):
    text = "    %-16s %5s vox: first %s s, median %s s, min %s s, TF edit %s s%s, peak +%s MiB" % (
        run["renderer"], format_distance(run["sample_distance_voxels"]),
        format_seconds(run["first_frame_s"]), format_seconds(run["still_median_s"]),
        format_seconds(run["still_min_s"]), format_seconds(run["tf_edit_frame_s"]),
        describe_error(run), "?" if run["memory"]["peak_growth_mib"] is None
        else "%.0f" % run["memory"]["peak_growth_mib"])
    passes = run["passes"]
    if passes:
        text += "\n%27s#Smp %.1f%s, TexRnd %s, ZbOps %s, RayCast %s, Total %s" % (
            "", passes["samples_per_ray"],
            " (oracle %.1f)" % passes["oracle_samples_per_ray"]
            if "oracle_samples_per_ray" in passes else "",
            format_seconds(passes["texrnd_s"]), format_seconds(passes["zbops_s"]),
            format_seconds(passes["raycast_s"]), format_seconds(passes["total_s"]))
    for message in run["vtk_errors"]:
        text += "\n      VTK error: " + message
    return text


def benchmark_case(stage, image, data_info, transfer_function, view, settings, references,
                   comparator_class, report, image_folder):
    case_id = "%s/%s/%s" % (data_info["name"], transfer_function, view)
    image_stem = os.path.join(image_folder, case_id.replace("/", "-")) if image_folder else None
    prop = make_property(data_info, transfer_function)

    # The view and the reference are set up with a volume of our mapper (at its defaults).
    scene_volume = vtk.vtkVolume()
    scene_volume.SetMapper(hybrid_factory(1, 1)(image, 0.0))
    scene_volume.SetProperty(prop)
    stage.show(scene_volume)
    set_named_view(stage.renderer, view)
    camera = camera_parameters(stage.renderer.GetActiveCamera())
    case = {"id": case_id, "dataset": data_info["name"], "transfer_function": transfer_function,
            "view": view, "camera": camera, "property": describe_property(prop),
            "reference": None}
    reference_image = None
    iso_surface = transfer_function == "iso"
    if iso_surface:
        scene_volume.GetMapper().SetBlendModeToIsoSurface()
    if references is not None and not iso_surface:
        key = references.key(data_info, transfer_function, prop, camera, stage)
        reference_image, how, seconds, stem = references.get(case_id, key, stage, scene_volume)
        case["reference"] = {"status": how, "seconds": seconds, "cache_file": stem + ".npy"}
        progress("  reference %s in %.1f s (%s.npy)" % (how, seconds, os.path.basename(stem)))
        if image_stem:
            write_png(reference_image, image_stem + "-reference.png")
    stage.clear(scene_volume)
    report["cases"].append(case)

    for renderer_name in settings.renderers:
        if iso_surface and renderer_name == "fixed-point":
            continue  # no iso-surface mode
        for voxel_distance in settings.sample_distances:
            run = run_renderer(stage, image, prop, camera, renderer_name, voxel_distance,
                               data_info, settings, reference_image, comparator_class,
                               image_stem, iso_surface)
            run.update({"case": case_id, "dataset": data_info["name"],
                        "transfer_function": transfer_function, "view": view})
            report["runs"].append(run)
            progress(describe_run(run))
            if run["still_frames_reused"]:
                report["problems"].append("%s, %s at %g voxel: %d still frames reused the last "
                                          "image (times not valid)" % (
                                              case_id, renderer_name, voxel_distance,
                                              run["still_frames_reused"]))
            if run["vtk_errors"]:
                report["problems"].append("%s, %s at %g voxel: %s" % (
                    case_id, renderer_name, voxel_distance, "; ".join(run["vtk_errors"])))


def new_report(settings, stage):
    return {
        "benchmark": {"mode": settings.mode,
                      "started": datetime.datetime.now().isoformat(timespec="seconds"),
                      "command": " ".join([os.path.basename(sys.executable)] + sys.argv),
                      "git": git_state(), "settings": settings.as_dict(), "partial": True},
        "machine": describe_machine(stage.window),
        "datasets": [], "cases": [], "runs": [], "notes": [], "problems": [],
    }


def note_skipped(report, text):
    report["notes"].append(text)
    progress("  skipped: " + text)


def error_instruments(settings, arguments, report):
    """The reference cache and the comparator class, or (None, None) where errors are skipped."""
    if arguments.no_reference:
        report["notes"].append("run with --no-reference: no error figures.")
        return None, None
    missing = [name for name in ("vtkHybridVolumeReference", "vtkHybridVolumeImageCompare")
               if project_class(name) is None]
    if missing:
        note_skipped(report, "this build has no %s: error figures (PSNR, RMSE, max, bad) are "
                             "skipped; rebuild once they exist." % " and no ".join(missing))
        return None, None
    return (ReferenceCache(settings.cache_dir, settings.step_fraction,
                           arguments.recompute_references),
            project_class("vtkHybridVolumeImageCompare"))


def check_instruments(settings, report):
    if not hasattr(hybridvolume.vtkHybridVolumeMapper, "GetLastOracleSamples"):
        note_skipped(report, "this build's vtkHybridVolumeMapper has no GetLastOracleSamples(): "
                             "the oracle's samples per ray are skipped.")
    if not hasattr(hybridvolume.vtkHybridVolumeMapper, "SetReuseUnchangedFrames"):
        report["notes"].append("this build's vtkHybridVolumeMapper cannot reuse frames; every "
                               "still frame is rendered anew.")
    if not reset_peak_rss():
        report["notes"].append("the kernel refused to reset the peak RSS (/proc/self/clear_refs): "
                               "peak growth per run is not measured, only the process peak.")
    if settings.frames < 5:
        report["notes"].append("%d still frames per run: fewer than the 5 the benchmark is "
                               "meant to take." % settings.frames)


def summarise(report, settings):
    cases = [case["id"] for case in report["cases"]]
    peers = [name for name in settings.renderers if RENDERERS[name][1] == "peer"]
    report["matched_error"] = [matched_error_comparison(report["runs"], case_id, peer)
                               for case_id in cases for peer in peers]
    report["equal_step"] = [equal_step_comparison(report["runs"], case_id, peer,
                                                  TABLE1_SAMPLE_DISTANCE)
                            for case_id in cases for peer in peers]


def record_problem(report, where, error):
    text = "%s: %s" % (where, error)
    if not isinstance(error, BenchmarkError):
        text += "\n" + traceback.format_exc()
    report["problems"].append(text)
    progress("  PROBLEM: " + text)


def run_benchmark(settings, arguments):
    wall_start = time.perf_counter()
    stage = Stage(settings.size)
    report = new_report(settings, stage)
    progress("HybridVolume benchmark, %s run: %d cases x %d renderers x %d sample distances at "
             "%dx%d on %s, %s (%d cores)" % (
                 settings.mode, settings.number_of_cases(), len(settings.renderers),
                 len(settings.sample_distances), settings.size, settings.size,
                 report["machine"]["opengl"].get("renderer", "?"), report["machine"]["cpu"],
                 report["machine"]["cores_available_to_process"]))
    references, comparator_class = error_instruments(settings, arguments, report)
    check_instruments(settings, report)
    image_folder = os.path.join(settings.output_dir, "images") if arguments.save_images else None
    if image_folder:
        os.makedirs(image_folder, exist_ok=True)

    case_number = 0
    for dataset in settings.datasets:
        try:
            image, data_info = read_data_set(settings.data_dir, dataset)
        except BenchmarkError as error:
            case_number += len(settings.transfer_functions) * len(views_for(dataset,
                                                                              settings.views))
            record_problem(report, dataset, error)
            continue
        report["datasets"].append(data_info)
        for transfer_function in settings.transfer_functions:
            for view in views_for(dataset, settings.views):
                case_number += 1
                progress("[case %d/%d, %.0f s] %s/%s/%s: %s, %s" % (
                    case_number, settings.number_of_cases(), time.perf_counter() - wall_start,
                    dataset, transfer_function, view,
                    "x".join(map(str, data_info["dimensions"])), data_info["scalar_type"]))
                try:
                    benchmark_case(stage, image, data_info, transfer_function, view, settings,
                                   references, comparator_class, report, image_folder)
                except Exception as error:  # recorded; the other cases still run
                    record_problem(report, "%s/%s/%s" % (dataset, transfer_function, view),
                                   error)
                report["benchmark"]["wall_s"] = time.perf_counter() - wall_start
                write_json(report, settings.output_dir)  # what a long run has so far
        del image

    summarise(report, settings)
    report["benchmark"]["partial"] = False
    report["benchmark"]["finished"] = datetime.datetime.now().isoformat(timespec="seconds")
    report["benchmark"]["wall_s"] = time.perf_counter() - wall_start
    written = write_reports(report, settings.output_dir)
    progress("Done in %.0f s. Wrote to %s: %s" % (
        report["benchmark"]["wall_s"], settings.output_dir,
        ", ".join(os.path.basename(path) for path in written)))
    for problem in report["problems"]:
        progress("PROBLEM: " + problem)
    return 1 if report["problems"] else 0


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        epilog="Modes: the full run (default) renders %s x %s TFs x %s views at sample distances "
               "%s voxel, %dx%d; --quick renders %s x %s x %s at %s voxel, %dx%d (under 3 "
               "minutes here, cold reference cache included). Every option above overrides the "
               "mode's choice. Outputs: results.json, results.md, pareto_<data>.png, passes.png."
               % (", ".join(MODES["full"]["datasets"]), len(MODES["full"]["transfer_functions"]),
                  len(MODES["full"]["views"]),
                  ", ".join(map(format_distance, MODES["full"]["sample_distances"])),
                  MODES["full"]["size"], MODES["full"]["size"],
                  ", ".join(MODES["quick"]["datasets"]),
                  "/".join(MODES["quick"]["transfer_functions"]),
                  "/".join(MODES["quick"]["views"]),
                  ", ".join(map(format_distance, MODES["quick"]["sample_distances"])),
                  MODES["quick"]["size"], MODES["quick"]["size"]),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true",
                        help="a small subset (see the end); output to Testing/Benchmarks/"
                             "results-quick/")
    parser.add_argument("--size", type=int, help="window width and height in pixels "
                        "(full: 512)")
    parser.add_argument("--data-dir", default=os.environ.get(
        "HYBRIDVOLUME_DATA", os.path.join(REPOSITORY_ROOT, "..", "shared", "data")),
        help="folder of the .vti data sets (default: $HYBRIDVOLUME_DATA or ../shared/data "
             "beside the repository)")
    parser.add_argument("--datasets", nargs="+", choices=ALL_DATA_SETS, metavar="NAME",
                        help="data sets (%s)" % ", ".join(ALL_DATA_SETS))
    parser.add_argument("--views", nargs="+", choices=ALL_VIEWS, help="views")
    parser.add_argument("--transfer-functions", nargs="+", choices=TRANSFER_FUNCTION_CHOICES,
                        help="transfer function presets")
    parser.add_argument("--renderers", nargs="+", choices=sorted(RENDERERS), metavar="NAME",
                        help="renderers (%s; default: %s)" % (", ".join(sorted(RENDERERS)),
                                                              " ".join(DEFAULT_RENDERERS)))
    parser.add_argument("--sample-distances", nargs="+", type=float, metavar="VOXELS",
                        help="sample distances in voxels (times the smallest spacing)")
    parser.add_argument("--frames", type=int, help="still frames per run (default 5)")
    parser.add_argument("--step-fraction", type=float, default=1.0 / 16.0,
                        help="reference step as a fraction of the smallest spacing (default "
                             "1/16, the optical model's)")
    parser.add_argument("--output-dir", help="where the reports go (default Testing/Benchmarks/"
                        "results/, or results-quick/ with --quick)")
    parser.add_argument("--cache-dir", default=os.path.join(BENCHMARK_DIR, "cache"),
                        help="reference image cache (default Testing/Benchmarks/cache/)")
    parser.add_argument("--recompute-references", action="store_true",
                        help="recompute reference images even where the cache has them")
    parser.add_argument("--no-reference", action="store_true",
                        help="skip the reference and the error figures")
    parser.add_argument("--save-images", action="store_true",
                        help="also write every run's frame and each reference as PNG under "
                             "<output>/images/")
    parser.add_argument("--build-dir", default=os.environ.get(
        "HYBRIDVOLUME_BUILD_DIR", os.path.join(REPOSITORY_ROOT, "build")),
        help="build tree whose lib/python3.*/site-packages holds the `hybridvolume` package "
             "(default $HYBRIDVOLUME_BUILD_DIR or build/); PYTHONPATH works too")
    arguments = parser.parse_args(argv)
    if arguments.frames is not None and arguments.frames < 1:
        parser.error("--frames must be at least 1")
    if arguments.size is not None and arguments.size < 8:
        parser.error("--size must be at least 8")
    if arguments.sample_distances and min(arguments.sample_distances) <= 0:
        parser.error("sample distances must be positive")
    return arguments


def main(argv=None):
    arguments = parse_arguments(sys.argv[1:] if argv is None else argv)
    settings = RunSettings(arguments, "quick" if arguments.quick else "full")
    try:
        import_libraries(arguments.build_dir)
        return run_benchmark(settings, arguments)
    except BenchmarkError as error:
        print("benchmark.py: error: %s" % error, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
