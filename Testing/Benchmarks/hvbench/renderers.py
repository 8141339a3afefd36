"""The renderers by name: this project's mapper, and VTK's mappers from two builds.

Families:
- "hybrid": vtkHybridVolumeMapper, in the benchmark's process (Debian's Python and VTK, the
  project's Release build).
- "pip": VTK's mappers from the optimised pip wheel (vtk==9.7.2), in a peer process of the
  wheel's virtual environment (peer.py): the headline peers.
- "debian": the same VTK mappers from Debian's ParaView VTK 9.2, compiled -O0 (about 1.7x too
  slow), in the benchmark's process: an extra column, never a headline peer.

Each factory takes (vtk, hybridvolume, image, world sample distance), where `vtk` is the calling
process's VTK and `hybridvolume` the project's package (None in the peer process), and returns
a mapper. Pure Python.
"""
import collections
import os

Renderer = collections.namedtuple("Renderer", [
    "name", "label", "family", "create",
    # "all": measured in every interleaved round; "first": in the first round only (extras).
    "rounds",
    # "all": at every sample distance; "table1": at the Table-1 distance only (thread scaling).
    "distances",
    # (mapper) -> dict of the mapper's own per-frame figures, or None.
    "statistics",
])

FAMILY_LABELS = {
    "hybrid": "this project (Release build)",
    "pip": "pip wheel vtk (optimised)",
    "debian": "Debian -O0 (not a headline peer)",
}


def all_cores():
    return len(os.sched_getaffinity(0)) or os.cpu_count() or 1


# ------------------------------------------------------------------------------------------------
# This project's mapper
# ------------------------------------------------------------------------------------------------
def hybrid_factory(brick_size=None, skipping=True, scalar_slices=False, threads=0):
    """The mapper at its defaults but for the named settings; skipping=False turns every skip off
    (pass-1 bounds and empty-space leaping): the same ray caster, entry to exit."""
    def create(vtk, hybridvolume, image, world_sample_distance):
        mapper = hybridvolume.vtkHybridVolumeMapper()
        mapper.SetInputData(image)
        mapper.SetSampleDistance(world_sample_distance)
        if brick_size is not None:
            mapper.SetBrickSize(brick_size)
        mapper.SetUsePassOneBounds(skipping)
        if hasattr(mapper, "SetUseEmptySpaceLeaping"):
            mapper.SetUseEmptySpaceLeaping(skipping)
        if scalar_slices:
            mapper.SetPassOneModeToScalarSlices()  # the paper's pass 1, view-independent slices
        mapper.SetNumberOfThreads(threads)
        if hasattr(mapper, "SetReuseUnchangedFrames"):
            mapper.SetReuseUnchangedFrames(0)  # every still frame casts its rays again
        return mapper
    return create


# (JSON key, getter of vtkHybridVolumeMapper, Table 1 column)
PASS_COLUMNS = [
    ("samples_per_ray", "GetLastSamplesPerRay", "#Smp"),
    ("texrnd_s", "GetLastPassOneTime", "TexRnd"),
    ("zbops_s", "GetLastReadBackTime", "ZbOps"),
    ("raycast_s", "GetLastRayCastTime", "RayCast"),
    ("display_s", "GetLastDisplayTime", "Display"),
    ("total_s", "GetLastTotalTime", "Total"),
    ("rays_cast", "GetLastRaysCast", "rays"),
    ("samples", "GetLastSamples", "samples"),
]
# Getters of the mapper's last frame that are read by name above or below, or that need
# arguments; any other GetLast...() a newer mapper has is recorded under "more".
KNOWN_GETTERS = {getter for _, getter, _ in PASS_COLUMNS} | {
    "GetLastFrameReused", "GetLastOracleSamples", "GetLastOracleSamplesPerRay",
    "GetLastHitDepths", "GetLastImage"}


def hybrid_statistics(mapper):
    """The last frame's figures of vtkHybridVolumeMapper (Table 1 columns, counts, the oracle,
    and whatever other number-valued GetLast...() getter the build has)."""
    figures = {key: getattr(mapper, getter)() for key, getter, _ in PASS_COLUMNS}
    if hasattr(mapper, "GetLastFrameReused"):
        figures["frame_reused"] = int(mapper.GetLastFrameReused())
    if hasattr(mapper, "GetLastOracleSamples"):
        oracle, rays = mapper.GetLastOracleSamples(), figures["rays_cast"]
        figures["oracle_samples"] = oracle
        figures["oracle_samples_per_ray"] = (
            mapper.GetLastOracleSamplesPerRay() if hasattr(mapper, "GetLastOracleSamplesPerRay")
            else (oracle / rays if rays else 0.0))
        # Comparable across pass-1 modes (which cast different numbers of rays): samples taken
        # per sample an ideal skipper would take.
        figures["samples_over_oracle"] = figures["samples"] / oracle if oracle else None
    for name in dir(mapper):
        if name.startswith("GetLast") and name not in KNOWN_GETTERS:
            try:
                value = getattr(mapper, name)()
            except TypeError:  # needs arguments
                continue
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                figures.setdefault("more", {})[name[len("GetLast"):]] = value
    return figures


# ------------------------------------------------------------------------------------------------
# VTK's mappers (the same code for Debian's VTK 9.2 and the pip wheel's 9.7)
# ------------------------------------------------------------------------------------------------
def create_fixed_point(vtk, hybridvolume, image, world_sample_distance):
    """vtkFixedPointVolumeRayCastMapper at full quality: the requested step (world units), one
    ray per pixel, all cores."""
    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetLockSampleDistanceToInputSpacing(0)
    mapper.SetSampleDistance(world_sample_distance)
    mapper.SetImageSampleDistance(1.0)
    mapper.SetNumberOfThreads(all_cores())
    return mapper


def create_gpu(vtk, hybridvolume, image, world_sample_distance):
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


def create_smart(vtk, hybridvolume, image, world_sample_distance):
    """vtkSmartVolumeMapper in its default render mode (it picks its mapper: what a user who just
    asks VTK for a volume mapper gets), given the requested step with SetSampleDistance and
    otherwise at its defaults. Its still frames do not adjust the step (InteractiveAdjust-
    SampleDistances, on by default, turns the picked mapper's AutoAdjustSampleDistances off
    below the interactive update rate), but the mappers it creates lock the step to the input
    spacing (LockSampleDistanceToInputSpacing, which it does not expose): they sample at a step
    of their own, derived from the spacing and the number of voxels, whatever is requested."""
    mapper = vtk.vtkSmartVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetSampleDistance(world_sample_distance)
    return mapper


def smart_statistics(mapper):
    """Which mapper vtkSmartVolumeMapper picked for the last frame."""
    mode = mapper.GetLastUsedRenderMode()
    names = [name for name in dir(mapper) if name.endswith("RenderMode") and
             not name.startswith(("Get", "Set")) and getattr(mapper, name) == mode]
    return {"last_used_render_mode": mode, "last_used_render_mode_name":
            names[0] if names else "unknown"}


RENDERERS = collections.OrderedDict((renderer.name, renderer) for renderer in [
    Renderer("hybrid-s1", "HybridVolume, defaults (brick faces, leaping)", "hybrid",
             hybrid_factory(), "all", "all", hybrid_statistics),
    Renderer("hybrid-b4", "HybridVolume, bricks of 4 cells", "hybrid", hybrid_factory(4),
             "first", "all", hybrid_statistics),
    Renderer("hybrid-b16", "HybridVolume, bricks of 16 cells", "hybrid", hybrid_factory(16),
             "first", "all", hybrid_statistics),
    Renderer("hybrid-slices", "HybridVolume, pass 1 = the paper's scalar slices", "hybrid",
             hybrid_factory(scalar_slices=True), "first", "table1", hybrid_statistics),
    Renderer("hybrid-nobounds", "HybridVolume, every skip off (no pass-1 bounds, no leaping)",
             "hybrid", hybrid_factory(skipping=False), "first", "all", hybrid_statistics),
    Renderer("hybrid-t1", "HybridVolume, 1 thread", "hybrid", hybrid_factory(threads=1),
             "all", "table1", hybrid_statistics),
    Renderer("hybrid-t2", "HybridVolume, 2 threads", "hybrid", hybrid_factory(threads=2),
             "all", "table1", hybrid_statistics),
    Renderer("pip-fixed-point", "vtkFixedPointVolumeRayCastMapper (pip vtk)", "pip",
             create_fixed_point, "all", "all", None),
    # At the Table-1 distance only: on llvmpipe it takes 10-30x as long as the ray casters (a
    # GPU mapper on a CPU), so its curve would cost most of the full run's time.
    Renderer("pip-gpu", "vtkGPUVolumeRayCastMapper (pip vtk)", "pip", create_gpu,
             "all", "table1", None),
    # At one distance only: its mappers sample at a step of their own (see create_smart).
    Renderer("pip-smart", "vtkSmartVolumeMapper (pip vtk)", "pip", create_smart,
             "all", "table1", smart_statistics),
    Renderer("fixed-point", "vtkFixedPointVolumeRayCastMapper (Debian -O0)", "debian",
             create_fixed_point, "first", "all", None),
    # At the Table-1 distance only: on llvmpipe it is the slowest renderer by far, and the pip
    # wheel's GPU mapper gives its curve.
    Renderer("gpu", "vtkGPUVolumeRayCastMapper (Debian -O0)", "debian", create_gpu,
             "first", "table1", None),
])

# The renderer whose figures stand for "this project" in the headline: the mapper's defaults.
HEADLINE_RENDERER = "hybrid-s1"
HEADLINE_PEERS = ["pip-fixed-point", "pip-gpu", "pip-smart"]
# Each pass-1 mode of the mapper (brick faces, the default; the paper's scalar slices), the same
# ray caster with every skip off, thread scaling, the pip peers and Debian's.
DEFAULT_RENDERERS = ["hybrid-s1", "hybrid-slices", "hybrid-nobounds", "hybrid-t1", "hybrid-t2",
                     "pip-fixed-point", "pip-gpu", "pip-smart", "fixed-point", "gpu"]
# The fixed-point mapper has no iso-surface mode.
NO_ISO_SURFACE = {"fixed-point", "pip-fixed-point"}

MAPPER_SETTINGS = ["SampleDistance", "SliceDistance", "BrickSize", "UsePassOneBounds",
                   "UseEmptySpaceLeaping", "AlphaTestThreshold",
                   "EarlyRayTerminationOpacity", "RefinementThreshold", "ReuseUnchangedFrames",
                   "NumberOfThreads", "AutoAdjustSampleDistances", "ImageSampleDistance",
                   "LockSampleDistanceToInputSpacing", "UseJittering", "RequestedRenderMode",
                   "InteractiveAdjustSampleDistances", "RayCastKernel"]


def mapper_settings(mapper):
    """The settings a mapper has among MAPPER_SETTINGS, as the mapper reports them."""
    return {name: getattr(mapper, "Get" + name)() for name in MAPPER_SETTINGS
            if hasattr(mapper, "Get" + name)}


def family_of(name):
    """A renderer's family; names of older results (schema 1) map onto Debian's peers."""
    renderer = RENDERERS.get(name)
    return renderer.family if renderer else "debian"


# ------------------------------------------------------------------------------------------------
# The project's Python package
# ------------------------------------------------------------------------------------------------
def hybridvolume_package_dirs(build_dir):
    """Folders under a build tree that hold the `hybridvolume` package."""
    lib = os.path.join(build_dir, "lib")
    if not os.path.isdir(lib):
        return []
    return [os.path.join(lib, name, "site-packages") for name in sorted(os.listdir(lib))
            if name.startswith("python3") and
            os.path.isdir(os.path.join(lib, name, "site-packages", "hybridvolume"))]


def import_hybridvolume(build_dir):
    """The project's package, from PYTHONPATH or the build tree (Debian's Python only: it is
    built against Debian's VTK)."""
    import sys
    for folder in hybridvolume_package_dirs(build_dir):
        if folder not in sys.path:
            sys.path.insert(0, folder)
    import hybridvolume
    return hybridvolume
