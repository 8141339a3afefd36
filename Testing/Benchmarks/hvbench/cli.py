"""The command line and the whole run: cases, interleaved rounds, peers, reports.

Per case (data set x transfer function x view) the benchmark makes the scene description, gets
the reference image, then runs `rounds` rounds; each round is one batch of the pip peers in a
fresh peer process, then the benchmark's own runs (this project's mapper; in the first round
also the extras: the other pass-1 modes and Debian's -O0 peers). The rounds of each renderer and
sample distance are merged into medians. Then, at the Table-1 sample distance, this project's
mapper and the pip fixed-point mapper each render the case once more in a fresh process of their
own, for a clean peak added memory. After each case results.json is rewritten; at the end
results.md and the plots. --remake rebuilds results.md and the plots from a results.json alone.
"""
import argparse
import datetime
import os
import shutil
import sys
import tempfile
import time
import traceback

from . import BenchmarkError, RESULTS_SCHEMA
from . import analysis, kernels, machine, measurement, paraview, peers, renderers, scenes

BENCHMARK_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPOSITORY_ROOT = os.path.abspath(os.path.join(BENCHMARK_DIR, "..", ".."))

# What each mode runs; command-line options override any entry.
MODES = {
    "full": {
        "datasets": scenes.ALL_DATA_SETS,
        "views": scenes.ALL_VIEWS,
        "transfer_functions": scenes.ALL_TRANSFER_FUNCTIONS,
        # About an hour on 2 cores: four steps (each renderer's fastest setting at matched error
        # lies among them; 4 voxels since this mapper's two-point shading reaches the peers'
        # errors at 2 voxels already), the GPU mappers at 0.5 voxel only, Debian's -O0 GPU mapper
        # left out.
        "sample_distances": [4.0, 2.0, 1.0, 0.5],
        "size": 512,
        "frames": 3,
        "rounds": 2,
        "renderers": [name for name in renderers.DEFAULT_RENDERERS if name != "gpu"],
        "output_dir": os.path.join(BENCHMARK_DIR, "results"),
        # The ParaView row (hvbench/paraview.py): the MR head under pvbatch, 1 and 2 ranks.
        "paraview": True,
        # The kernel row (hvbench/kernels.py): build/bin/hvKernelBenchmark, about a minute.
        "kernels": True,
    },
    "quick": {
        "datasets": ["aneurism", "engine"],
        "views": ["oblique"],
        "transfer_functions": scenes.ALL_TRANSFER_FUNCTIONS,
        "sample_distances": [4.0, 2.0, 1.0, 0.5],
        "size": 256,
        "frames": 2,
        "rounds": 2,
        # Debian's GPU mapper (the slowest renderer here, and not a headline peer) is left out.
        "renderers": [name for name in renderers.DEFAULT_RENDERERS if name != "gpu"],
        "output_dir": os.path.join(BENCHMARK_DIR, "results-quick"),
        "paraview": True,
        "kernels": True,
    },
    # The features of a drop-in mapper (issue 9): maximum-intensity projection and cropping of
    # two data sets, and two-component data, against the same peers.
    "features": {
        "datasets": ["aneurism", "engine", "engine-2c"],
        "views": ["oblique"],
        "transfer_functions": ["mip", "crop", "smooth"],
        "sample_distances": [1.0, 0.5],
        "size": 256,
        "frames": 2,
        "rounds": 2,
        "renderers": [name for name in renderers.DEFAULT_RENDERERS if name != "gpu"],
        "output_dir": os.path.join(BENCHMARK_DIR, "results-features"),
        "paraview": False,
        "kernels": False,
    },
}
# In the features mode: the transfer functions each data set gets (the derived data set is there
# for its components; the others for their blend mode and cropping).
FEATURE_CASES = {"engine-2c": ["smooth"], "aneurism": ["mip", "crop"], "engine": ["mip", "crop"]}
PEER_TIMEOUT_S = 3600

# Filled by import_libraries() once the command line is parsed (so that --help and --remake
# need no VTK).
vtk = None
numpy = None
hybridvolume = None
references = None


def progress(text):
    print(text, flush=True)


def import_libraries(build_dir):
    """Imports Debian's VTK, numpy and the project's package (from PYTHONPATH or the build)."""
    global vtk, numpy, hybridvolume, references
    os.environ.setdefault("VTK_SMP_BACKEND_IN_USE", "STDThread")
    try:
        import vtk as vtk_module
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations)
        import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (VTK's volume mappers)
        from vtkmodules.util import numpy_support
        import numpy as numpy_module
    except ImportError as error:
        raise BenchmarkError("cannot import VTK or numpy (%s); run the benchmark with Debian's "
                             "/usr/bin/python3, which has ParaView's VTK" % error)
    try:
        hybridvolume_module = renderers.import_hybridvolume(build_dir)
    except ImportError as error:
        raise BenchmarkError("cannot import the project's Python package (%s): build it "
                             "(Scripts/build.sh) and pass --build-dir, or put its site-packages "
                             "folder on PYTHONPATH" % error)
    from . import references as references_module
    references_module.init(vtk_module, numpy_module, numpy_support)
    vtk, numpy, hybridvolume, references = (vtk_module, numpy_module, hybridvolume_module,
                                            references_module)
    vtk.vtkSMPTools.SetBackend("STDThread")  # ParaView's VTK defaults to Sequential


def project_class(name):
    """A class of the project's package, or None where this build does not have it yet."""
    return getattr(hybridvolume, name, None)


# ------------------------------------------------------------------------------------------------
# Settings
# ------------------------------------------------------------------------------------------------
class RunSettings:
    def __init__(self, arguments, mode):
        plan = dict(MODES[mode])
        for key in ("datasets", "views", "transfer_functions", "sample_distances", "size",
                    "frames", "rounds", "renderers", "output_dir"):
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
        self.rounds = plan["rounds"]
        self.renderers = [name for name in plan["renderers"] if not (
            arguments.no_pip_peers and renderers.RENDERERS[name].family == "pip")]
        self.output_dir = os.path.abspath(plan["output_dir"])
        self.data_dir = os.path.abspath(arguments.data_dir)
        self.cache_dir = os.path.abspath(arguments.cache_dir)
        self.build_dir = os.path.abspath(arguments.build_dir)
        self.step_fraction = arguments.step_fraction
        self.peer_python = arguments.peer_python
        self.peer_venv = os.path.abspath(arguments.peer_venv)
        self.fresh_process_memory = not arguments.no_fresh_process_memory
        self.paraview = plan["paraview"] and not arguments.no_paraview
        self.kernels = plan["kernels"] and not arguments.no_kernels
        # The distance of the paper's Table 1 (0.5 voxel), or the nearest one run.
        self.table1_distance = min(self.sample_distances,
                                   key=lambda d: abs(d - analysis.TABLE1_SAMPLE_DISTANCE))

    def as_dict(self):
        return dict(vars(self))

    def transfer_functions_for(self, dataset):
        if self.mode == "features":
            return [tf for tf in self.transfer_functions if tf in FEATURE_CASES.get(dataset, [])]
        return self.transfer_functions

    def number_of_cases(self):
        return sum(len(scenes.views_for(dataset, self.views)) *
                   len(self.transfer_functions_for(dataset)) for dataset in self.datasets)

    def frames_for(self, renderer):
        """Still frames per round: every run gets frames x rounds of them in all, those of the
        renderers that run in the first round only all in that round."""
        return self.frames if renderer.rounds == "all" else self.frames * self.rounds

    def distances_for(self, renderer):
        return (self.sample_distances if renderer.distances == "all"
                else [self.table1_distance])

    def plan(self, family, round_index, iso_surface):
        """[(renderer, voxel distance)] of one round: of the pip peers (family "pip", the peer
        process) or of this process (family "own": our mapper and Debian's peers)."""
        planned = []
        for name in self.renderers:
            renderer = renderers.RENDERERS[name]
            in_family = (renderer.family == "pip") == (family == "pip")
            if not in_family:
                continue
            if round_index > 0 and renderer.rounds == "first":
                continue
            if iso_surface and name in renderers.NO_ISO_SURFACE:
                continue
            planned += [(renderer, distance) for distance in self.distances_for(renderer)]
        return planned


# ------------------------------------------------------------------------------------------------
# One case
# ------------------------------------------------------------------------------------------------
class Case:
    """Everything the runs of one case share: its scene description, property and reference."""

    def __init__(self, context, image, data_info, transfer_function, view):
        settings, stage = context.settings, context.stage
        presets = hybridvolume.vtkHybridVolumePresets
        preset = scenes.make_preset_property(vtk, presets, data_info, transfer_function)
        # The view is set up with a volume of our mapper (at its defaults).
        scene_volume = vtk.vtkVolume()
        scene_volume.SetMapper(renderers.hybrid_factory()(vtk, hybridvolume, image, 0.0))
        scene_volume.SetProperty(preset)
        stage.show(scene_volume)
        scenes.set_named_view(stage.renderer, view, presets)
        camera = scenes.camera_parameters(stage.renderer.GetActiveCamera())
        self.scene = scenes.make_scene(data_info, transfer_function, view, preset, camera,
                                       stage.size(), stage.renderer.GetBackground(),
                                       settings.sample_distances)
        self.id = self.scene["id"]
        self.image = image
        # Every renderer, ours included, gets the property built from the description.
        self.prop = scenes.property_from_scene(vtk, self.scene)
        scene_volume.SetProperty(self.prop)
        self.iso_surface = self.scene["blend_mode"] == "iso-surface"
        scenes.apply_scene_to_mapper(scene_volume.GetMapper(), self.scene)
        folder = os.path.join(settings.output_dir, "scenes")
        os.makedirs(folder, exist_ok=True)
        self.scene_file = os.path.join(folder, self.id.replace("/", "-") + ".json")
        scenes.save_json(self.scene, self.scene_file)
        self.record = {"id": self.id, "dataset": data_info["name"],
                       "transfer_function": transfer_function, "view": view,
                       "camera": camera, "property": self.scene["property"],
                       "scene_file": os.path.relpath(self.scene_file, settings.output_dir),
                       "reference": None}
        self.reference_image = None
        if context.references is not None and not self.iso_surface:
            self.reference_image, how, seconds, stem = context.references.get(
                self.scene, stage, scene_volume)
            self.record["reference"] = {"status": how, "seconds": seconds,
                                        "cache_file": stem + ".npy"}
            progress("  reference %s in %.1f s (%s.npy)" % (how, seconds, os.path.basename(stem)))
        stage.clear(scene_volume)
        self.image_stem = (os.path.join(context.image_folder, self.id.replace("/", "-"))
                           if context.image_folder else None)
        if self.image_stem and self.reference_image is not None:
            references.write_png(self.reference_image, self.image_stem + "-reference.png")
        # (renderer name, voxels) -> [round records]; and the error of each, from its first round.
        self.rounds = {}
        self.errors = {}

    def add_round(self, context, name, voxels, record, pixels):
        """Adds one round's record of a run; `pixels` (its last still frame, or a function that
        reads it) gives the run's error where it has none yet."""
        key = (name, voxels)
        if key not in self.errors:
            pixels = pixels() if callable(pixels) else pixels
            self.errors[key] = (references.compare_images(context.comparator_class, pixels,
                                                          self.reference_image)
                                if self.reference_image is not None else None)
            if self.image_stem:
                references.write_png(pixels, "%s-%s-%g.png" % (self.image_stem, name, voxels))
        self.rounds.setdefault(key, []).append(record)


def preview_frames(frames):
    """The interactive preview of our mapper (the paper's Figure 6): pass 1's own image."""
    def measure(stage, mapper):
        mapper.SetInteractiveMode(mapper.INTERACTIVE_ALWAYS_PREVIEW)
        times = [stage.timed_render() for _ in range(frames)]
        mapper.SetInteractiveMode(mapper.INTERACTIVE_AUTO)
        return {"preview_frames_s": times,
                "preview_median_s": sorted(times)[len(times) // 2]}
    return measure


def own_round(context, case, round_index):
    """This process's runs of one round: our mapper (and, in the first round, the extras)."""
    settings = context.settings
    for renderer, voxels in settings.plan("own", round_index, case.iso_surface):
        extra = (preview_frames(settings.frames_for(renderer))
                 if renderer.name == renderers.HEADLINE_RENDERER and round_index == 0 and
                 voxels == settings.table1_distance and not case.iso_surface else None)
        record, pixels = measurement.measure_run(
            context.stage, case.scene, case.image, case.prop, renderer, vtk, hybridvolume,
            voxels, settings.frames_for(renderer), extra)
        case.add_round(context, renderer.name, voxels, record, pixels)


def peer_image(path):
    return references.numpy_to_rgb_image(numpy.load(path))


def peer_round(context, case, round_index):
    """One batch of the pip peers in a fresh peer process."""
    planned = context.settings.plan("pip", round_index, case.iso_surface)
    if not planned or context.peer_python is None:
        return
    job = {"scene": case.scene,
           "runs": [{"renderer": renderer.name, "sample_distance_voxels": voxels,
                     "frames": context.settings.frames_for(renderer)}
                    for renderer, voxels in planned]}


    def read(result):
        context.note_peer_process(result)
        for message in result["errors"]:
            context.problem("%s, peer process: %s" % (case.id, message))
        for record in result["runs"]:
            case.add_round(context, record["renderer"], record["sample_distance_voxels"],
                           record, lambda path=record["image_file"]: peer_image(path))
            if record.get("camera_drift", 0.0) > 1e-9:
                context.problem("%s, %s: the peer process's camera moved by %g while "
                                "rendering" % (case.id, record["renderer"],
                                               record["camera_drift"]))
    peers.run_job(context.peer_python, job, context.work_dir, PEER_TIMEOUT_S, read)


def fresh_process_memory(context, case):
    """Our mapper and the pip fixed-point mapper, each alone in a fresh process, at the Table-1
    distance: the peak RSS each adds on top of the process with the data set and a window.
    (A composite case: the fixed-point mapper has no iso-surface mode.)"""
    voxels = context.settings.table1_distance
    measured = {}
    jobs = [(renderers.HEADLINE_RENDERER, sys.executable, True)]
    if context.peer_python and "pip-fixed-point" in context.settings.renderers and \
            not case.iso_surface:
        jobs.append(("pip-fixed-point", context.peer_python, False))
    for name, python, own in jobs:
        job = {"scene": case.scene,
               "runs": [{"renderer": name, "sample_distance_voxels": voxels,
                         "frames": context.settings.frames}],
               "build_dir": context.settings.build_dir if own else None}
        try:
            result = peers.run_job(python, job, context.work_dir, PEER_TIMEOUT_S,
                                   lambda found: found, keep_pythonpath=own)
        except BenchmarkError as error:
            context.problem("%s, fresh-process memory of %s: %s" % (case.id, name, error))
            continue
        for message in result["errors"]:
            context.problem("%s, fresh-process memory of %s: %s" % (case.id, name, message))
        for record in result["runs"]:
            measured[name] = {"sample_distance_voxels": voxels, "memory": record["memory"],
                              "first_frame_s": record["first_frame_s"],
                              "still_median_s": record["still_median_s"],
                              "vtk_version": result["process"]["vtk_version"]}
    return measured


def merged_runs(context, case):
    runs = []
    for (name, voxels), rounds in case.rounds.items():
        renderer = renderers.RENDERERS[name]
        run = {"renderer": name, "renderer_label": renderer.label, "family": renderer.family,
               "sample_distance_voxels": voxels,
               "sample_distance_world": scenes.world_sample_distance(case.scene, voxels),
               "case": case.id, "dataset": case.record["dataset"],
               "transfer_function": case.record["transfer_function"],
               "view": case.record["view"], "error": case.errors[(name, voxels)]}
        run.update(measurement.merge_rounds(rounds))
        runs.append(run)
    order = {name: index for index, name in enumerate(context.settings.renderers)}
    return sorted(runs, key=lambda run: (order[run["renderer"]], -run["sample_distance_voxels"]))


def benchmark_case(context, image, data_info, transfer_function, view):
    case = Case(context, image, data_info, transfer_function, view)
    context.report["cases"].append(case.record)
    for round_index in range(context.settings.rounds):
        started = time.perf_counter()
        try:
            peer_round(context, case, round_index)
        except BenchmarkError as error:
            context.problem("%s, round %d: %s" % (case.id, round_index + 1, error))
        peer_s = time.perf_counter() - started
        own_round(context, case, round_index)
        progress("  round %d/%d: peer process %.0f s, this process %.0f s" % (
            round_index + 1, context.settings.rounds, peer_s,
            time.perf_counter() - started - peer_s))
    # Memory depends on the data set (bricks, gradients, textures) and the window, hardly on
    # the transfer function or the view: measured on each data set's first case.
    if context.settings.fresh_process_memory and not any(
            other.get("fresh_process_memory") for other in context.report["cases"]
            if other["dataset"] == case.record["dataset"]):
        case.record["fresh_process_memory"] = fresh_process_memory(context, case)
    for run in merged_runs(context, case):
        context.report["runs"].append(run)
        progress(describe_run(run))
        if run["still_frames_reused"]:
            context.problem("%s, %s at %g voxel: %d still frames reused the last image (times "
                            "not valid)" % (case.id, run["renderer"],
                                            run["sample_distance_voxels"],
                                            run["still_frames_reused"]))
        if run["vtk_errors"]:
            context.problem("%s, %s at %g voxel: %s" % (case.id, run["renderer"],
                                                        run["sample_distance_voxels"],
                                                        "; ".join(run["vtk_errors"])))
    memory = case.record.get("fresh_process_memory") or {}
    if memory:
        progress("  fresh-process peak added memory: " + ", ".join(
            "%s %s MiB" % (name, "?" if figures["memory"]["peak_growth_mib"] is None
                           else "%+.0f" % figures["memory"]["peak_growth_mib"])
            for name, figures in memory.items()))


# ------------------------------------------------------------------------------------------------
# The whole run
# ------------------------------------------------------------------------------------------------
def describe_error(run):
    error = run["error"]
    if not error:
        return ""
    return ", PSNR %s dB, max %.0f, bad %.1f%%" % (
        analysis.format_psnr(analysis.psnr_of(run)), error["max_255"],
        100 * error["bad_fraction"])


def describe_run(run):
    text = "    %-16s %5s vox: first %s s, median %s s, min %s s, TF edit %s s%s, peak +%s MiB" % (
        run["renderer"], analysis.format_distance(run["sample_distance_voxels"]),
        analysis.format_seconds(run["first_frame_s"]),
        analysis.format_seconds(run["still_median_s"]),
        analysis.format_seconds(run["still_min_s"]),
        analysis.format_seconds(run["tf_edit_frame_s"]), describe_error(run),
        "?" if run["memory"]["peak_growth_mib"] is None
        else "%.0f" % run["memory"]["peak_growth_mib"])
    passes = run.get("passes")
    if passes:
        text += "\n%27s#Smp %.1f%s, TexRnd %s, ZbOps %s, RayCast %s, Total %s" % (
            "", passes["samples_per_ray"],
            " (oracle %.1f)" % passes["oracle_samples_per_ray"]
            if "oracle_samples_per_ray" in passes else "",
            analysis.format_seconds(passes["texrnd_s"]), analysis.format_seconds(passes["zbops_s"]),
            analysis.format_seconds(passes["raycast_s"]),
            analysis.format_seconds(passes["total_s"]))
    statistics = run.get("mapper_statistics")
    if statistics and "last_used_render_mode_name" in statistics:
        text += "\n%27spicked %s" % ("", statistics["last_used_render_mode_name"])
    for message in run["vtk_errors"]:
        text += "\n      VTK error: " + message
    return text


class Context:
    """The state of one benchmark run."""

    def __init__(self, settings, arguments):
        self.settings = settings
        self.stage = measurement.Stage(vtk, (settings.size, settings.size))
        self.report = {
            "schema": RESULTS_SCHEMA,
            "benchmark": {"mode": settings.mode,
                          "started": datetime.datetime.now().isoformat(timespec="seconds"),
                          "command": " ".join([os.path.basename(sys.executable)] + sys.argv),
                          "git": machine.git_state(REPOSITORY_ROOT),
                          "settings": settings.as_dict(), "partial": True},
            "machine": machine.describe_machine(vtk, self.stage.window),
            "peer_process": None, "datasets": [], "cases": [], "runs": [], "notes": [],
            "problems": [],
        }
        self.references, self.comparator_class = self.error_instruments(arguments)
        self.check_instruments()
        self.image_folder = (os.path.join(settings.output_dir, "images")
                             if arguments.save_images else None)
        if self.image_folder:
            os.makedirs(self.image_folder, exist_ok=True)
        self.work_dir = tempfile.mkdtemp(prefix="hvbench-")
        self.peer_python = self.peer_interpreter()

    def problem(self, text):
        self.report["problems"].append(text)
        progress("  PROBLEM: " + text)

    def note(self, text):
        self.report["notes"].append(text)
        progress("  note: " + text)

    def peer_interpreter(self):
        """The pip wheel's Python (created where missing), or None where the run has no pip
        peers or the environment cannot be made (a problem: the headline then lacks them)."""
        if not any(renderers.RENDERERS[name].family == "pip" for name in self.settings.renderers):
            self.note("run without the pip peers: no headline comparison.")
            return None
        try:
            if self.settings.peer_python:
                python, versions = peers.check_interpreter(self.settings.peer_python)
            else:
                python, versions = peers.ensure_environment(self.settings.peer_venv, progress)
        except BenchmarkError as error:
            self.problem("no pip peers: %s" % error)
            return None
        self.report["peer_process"] = {"python": python, "versions": versions,
                                       "requirements": peers.PEER_REQUIREMENTS}
        progress("Peers: VTK %s, numpy %s from %s" % (versions["vtk"], versions["numpy"],
                                                      python))
        return python

    def note_peer_process(self, result):
        facts = self.report["peer_process"]
        if facts is not None and "process" not in facts:
            facts["process"] = result["process"]
            facts["startup_s"] = result["startup_s"]
            facts["numpy_version"] = result.get("numpy_version")
            ours, theirs = (self.report["machine"]["opengl"].get("renderer"),
                            result["process"]["opengl"].get("renderer"))
            if ours != theirs:
                self.problem("the peer process renders with OpenGL renderer %r, this process "
                             "with %r" % (theirs, ours))

    def error_instruments(self, arguments):
        """The reference cache and the comparator class, or (None, None) where errors are
        skipped."""
        if arguments.no_reference:
            self.report["notes"].append("run with --no-reference: no error figures.")
            return None, None
        missing = [name for name in ("vtkHybridVolumeReference", "vtkHybridVolumeImageCompare")
                   if project_class(name) is None]
        if missing:
            self.note("this build has no %s: error figures (PSNR, RMSE, max, bad) are "
                      "skipped; rebuild once they exist." % " and no ".join(missing))
            return None, None
        return (references.ReferenceCache(self.settings.cache_dir, self.settings.step_fraction,
                                          arguments.recompute_references,
                                          project_class("vtkHybridVolumeReference"),
                                          REPOSITORY_ROOT),
                project_class("vtkHybridVolumeImageCompare"))

    def check_instruments(self):
        mapper_class = hybridvolume.vtkHybridVolumeMapper
        if not hasattr(mapper_class, "GetLastOracleSamples"):
            self.note("this build's vtkHybridVolumeMapper has no GetLastOracleSamples(): the "
                      "oracle's samples per ray are skipped.")
        if not hasattr(mapper_class, "SetReuseUnchangedFrames"):
            self.report["notes"].append("this build's vtkHybridVolumeMapper cannot reuse "
                                        "frames; every still frame is rendered anew.")
        if not machine.reset_peak_rss():
            self.report["notes"].append("the kernel refused to reset the peak RSS "
                                        "(/proc/self/clear_refs): peak growth per run is not "
                                        "measured, only the process peak.")
        if self.settings.frames * self.settings.rounds < 5:
            self.report["notes"].append(
                "%d still frames per run (%d per round x %d rounds): fewer than the 5 the "
                "benchmark is meant to take." % (self.settings.frames * self.settings.rounds,
                                                 self.settings.frames, self.settings.rounds))


def run_benchmark(settings, arguments):
    wall_start = time.perf_counter()
    context = Context(settings, arguments)
    report = context.report
    progress("HybridVolume benchmark, %s run: %d cases x %d renderers x %d sample distances, "
             "%d rounds, at %dx%d on %s, %s (%d cores)" % (
                 settings.mode, settings.number_of_cases(), len(settings.renderers),
                 len(settings.sample_distances), settings.rounds, settings.size, settings.size,
                 report["machine"]["opengl"].get("renderer", "?"), report["machine"]["cpu"],
                 report["machine"]["cores_available_to_process"]))
    case_number = 0
    for dataset in settings.datasets:
        case_views = scenes.views_for(dataset, settings.views)
        try:
            image, data_info = scenes.read_data_set(vtk, settings.data_dir, dataset)
        except BenchmarkError as error:
            case_number += len(settings.transfer_functions_for(dataset)) * len(case_views)
            context.problem("%s: %s" % (dataset, error))
            continue
        report["datasets"].append(data_info)
        for transfer_function in settings.transfer_functions_for(dataset):
            for view in case_views:
                case_number += 1
                progress("[case %d/%d, %.0f s] %s: %s, %s" % (
                    case_number, settings.number_of_cases(), time.perf_counter() - wall_start,
                    scenes.case_id_of(dataset, transfer_function, view),
                    "x".join(map(str, data_info["dimensions"])), data_info["scalar_type"]))
                try:
                    benchmark_case(context, image, data_info, transfer_function, view)
                except Exception as error:  # recorded; the other cases still run
                    text = "%s: %s" % (scenes.case_id_of(dataset, transfer_function, view), error)
                    if not isinstance(error, BenchmarkError):
                        text += "\n" + traceback.format_exc()
                    context.problem(text)
                report["benchmark"]["wall_s"] = time.perf_counter() - wall_start
                write_json(report, settings.output_dir)  # what a long run has so far
        del image

    if settings.paraview:
        paraview_row(context, settings)
    if settings.kernels:
        kernel_row(context, settings)
    shutil.rmtree(context.work_dir, ignore_errors=True)
    report["benchmark"]["partial"] = False
    report["benchmark"]["finished"] = datetime.datetime.now().isoformat(timespec="seconds")
    report["benchmark"]["wall_s"] = time.perf_counter() - wall_start
    written = write_reports(report, settings.output_dir)
    progress("Done in %.0f s. Wrote to %s: %s" % (
        report["benchmark"]["wall_s"], settings.output_dir,
        ", ".join(os.path.basename(path) for path in written)))
    for line in analysis.headline_lines(report):
        progress("HEADLINE " + line)
    for problem in report["problems"]:
        progress("PROBLEM: " + problem)
    return 1 if report["problems"] else 0


def paraview_row(context, settings):
    """The ParaView row (ParaView's "Volume" against "Hybrid Volume" under pvbatch, 1 and 2
    ranks) into the report; a note where this build or machine cannot run it."""
    why = paraview.available(settings.build_dir)
    if why:
        context.note("no ParaView row: %s" % why)
        return
    progress("ParaView row: mrhead under pvbatch, 1 and 2 ranks")
    try:
        context.report["paraview"] = paraview.measure(
            os.path.join(settings.data_dir, "mrhead.vti"), settings.size,
            max(3, settings.frames), context.report["machine"]["cores_available_to_process"],
            settings.build_dir, os.path.join(context.work_dir, "paraview"), progress)
    except BenchmarkError as error:
        context.problem("ParaView row: %s" % error)


def measure_kernels(build_dir, data_dir, work_dir):
    """The kernel row (hvbench/kernels.py), its figures printed as it comes."""
    progress("Kernel row: build/bin/hvKernelBenchmark (pass 2's kernels; castRays at 1 and 2 "
             "threads)")
    row = kernels.measure(build_dir, data_dir, work_dir, machine.git_state(REPOSITORY_ROOT))
    for benchmark in row["benchmarks"]:
        figures = benchmark["figures"]
        if "samples_per_s" in figures:
            progress("Kernel row: %s (%s): %.1f M samples/s" % (
                benchmark["name"], benchmark["statistic"], figures["samples_per_s"] / 1e6))
    return row


def kernel_row(context, settings):
    """The kernel row into the report; a note where this build has no microbenchmark."""
    why = kernels.available(settings.build_dir)
    if why:
        context.note("no kernel row: %s" % why)
        return
    try:
        context.report["kernels"] = measure_kernels(
            settings.build_dir, settings.data_dir, os.path.join(context.work_dir, "kernels"))
    except BenchmarkError as error:
        context.problem("kernel row: %s" % error)


def kernels_into(arguments):
    """Measures the kernel row alone into an existing results.json and remakes its report (the
    row carries its own time and commit)."""
    source = results_file(arguments.kernels_into)
    why = kernels.available(os.path.abspath(arguments.build_dir))
    if why:
        raise BenchmarkError(why)
    report = analysis.upgrade(scenes.load_json(source))
    work_dir = tempfile.mkdtemp(prefix="hybridvolume-kernels-")
    try:
        report["kernels"] = measure_kernels(
            os.path.abspath(arguments.build_dir), os.path.abspath(arguments.data_dir), work_dir)
    finally:
        shutil.rmtree(work_dir, ignore_errors=True)
    written = write_reports(report, os.path.dirname(os.path.abspath(source)))
    progress("Kernel row into %s: %s" % (
        source, ", ".join(os.path.relpath(path) for path in written)))
    return 0


def results_file(source):
    """The results.json that a command line names (the file, a pipe such as <(git show ...), or
    its folder); it must exist."""
    if os.path.isdir(source):
        source = os.path.join(source, "results.json")
    if not os.path.exists(source):
        raise BenchmarkError("no results.json at %s" % source)
    return source


def write_json(report, output_dir):
    os.makedirs(output_dir, exist_ok=True)
    path = os.path.join(output_dir, "results.json")
    scenes.save_json(report, path)
    return path


def write_reports(report, output_dir, with_json=True):
    """results.json (unless with_json is false), results.md and the plots."""
    from . import plots, report as report_module  # matplotlib only here
    written = [write_json(report, output_dir)] if with_json else []
    markdown_path = os.path.join(output_dir, "results.md")
    with open(markdown_path, "w") as markdown_file:
        markdown_file.write(report_module.markdown_report(report))
    return written + [markdown_path] + plots.write_plots(report, output_dir)


def compare(arguments):
    """Prints two existing runs side by side (analysis.comparison_lines), rendering nothing."""
    old, new = (analysis.upgrade(scenes.load_json(results_file(source)))
                for source in arguments.compare)
    for line in analysis.comparison_lines(old, new):
        print(line)
    return 0


def remake(arguments):
    """Rebuilds results.md and the plots from an existing results.json, rendering nothing."""
    source = results_file(arguments.remake)
    report = analysis.upgrade(scenes.load_json(source))
    output_dir = os.path.abspath(arguments.output_dir or os.path.dirname(source))
    os.makedirs(output_dir, exist_ok=True)
    written = write_reports(report, output_dir, with_json=False)
    progress("Remade from %s (schema %s, %d runs): %s" % (
        source, report.get("schema", 1), len(report["runs"]),
        ", ".join(os.path.relpath(path) for path in written)))
    for line in analysis.headline_lines(report):
        progress("HEADLINE " + line)
    return 0


def parse_arguments(argv):
    full, quick = MODES["full"], MODES["quick"]
    parser = argparse.ArgumentParser(
        description="Time against error: vtkHybridVolumeMapper next to VTK's own volume "
                    "mappers (the pip wheel's, in a peer process, and Debian's -O0 build).",
        epilog="Modes: the full run (default) renders %s x %s TFs x %s views at sample distances "
               "%s voxel, %dx%d, %d rounds of %d still frames (about 2.5 hours here); --quick "
               "renders %s x %s x %s at %s voxel, %dx%d, %d rounds of %d still frames (about 5 "
               "minutes here). Every "
               "option above overrides the mode's choice. Outputs: results.json, results.md, "
               "pareto_<data>.png, passes.png, ratios.png, scenes/<case>.json." % (
                   ", ".join(full["datasets"]), len(full["transfer_functions"]),
                   len(full["views"]), ", ".join(map(analysis.format_distance,
                                                     full["sample_distances"])),
                   full["size"], full["size"], full["rounds"], full["frames"],
                   ", ".join(quick["datasets"]), "/".join(quick["transfer_functions"]),
                   "/".join(quick["views"]),
                   ", ".join(map(analysis.format_distance, quick["sample_distances"])),
                   quick["size"], quick["size"], quick["rounds"], quick["frames"]),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true",
                        help="a small subset (see the end); output to Testing/Benchmarks/"
                             "results-quick/")
    parser.add_argument("--features", action="store_true",
                        help="the features of a drop-in mapper: maximum-intensity projection "
                             "and cropping of the aneurism and the engine, two-component data "
                             "(engine-2c), at 256x256; output to Testing/Benchmarks/"
                             "results-features/")
    parser.add_argument("--remake", metavar="RESULTS", nargs="?", const="",
                        help="render nothing: rebuild results.md and the plots from RESULTS "
                             "(a results.json or its folder; default: the mode's output folder) "
                             "into --output-dir (default: RESULTS' folder)")
    parser.add_argument("--compare", metavar=("OLD", "NEW"), nargs=2,
                        help="render nothing: this mapper's still frames of results NEW against "
                             "OLD (each a results.json or its folder), case by case at 0.5 "
                             "voxel, beside the pip fixed-point mapper's change (the machine's "
                             "drift), with PSNR and samples per ray")
    parser.add_argument("--size", type=int, help="window width and height in pixels "
                        "(full: 512)")
    parser.add_argument("--data-dir", default=os.environ.get(
        "HYBRIDVOLUME_DATA", os.path.join(REPOSITORY_ROOT, "..", "shared", "data")),
        help="folder of the .vti data sets (default: $HYBRIDVOLUME_DATA or ../shared/data "
             "beside the repository)")
    parser.add_argument("--datasets", nargs="+", choices=scenes.DATA_SET_CHOICES, metavar="NAME",
                        help="data sets (%s)" % ", ".join(scenes.DATA_SET_CHOICES))
    parser.add_argument("--views", nargs="+", choices=scenes.ALL_VIEWS, help="views")
    parser.add_argument("--transfer-functions", nargs="+",
                        choices=scenes.TRANSFER_FUNCTION_CHOICES,
                        help="transfer function presets")
    parser.add_argument("--renderers", nargs="+", choices=list(renderers.RENDERERS),
                        metavar="NAME", help="renderers (%s; default: %s)" % (
                            ", ".join(renderers.RENDERERS),
                            " ".join(renderers.DEFAULT_RENDERERS)))
    parser.add_argument("--sample-distances", nargs="+", type=float, metavar="VOXELS",
                        help="sample distances in voxels (times the smallest spacing)")
    parser.add_argument("--frames", type=int,
                        help="still frames per run and round (full: 3, quick: 2); a renderer "
                             "that runs in the first round only takes frames x rounds there")
    parser.add_argument("--rounds", type=int,
                        help="interleaved rounds per case (peer batch, ours, peer batch, ours, "
                             "...; default 2)")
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
    parser.add_argument("--peer-venv", default=peers.default_environment_dir(),
                        help="virtual environment of the pip peers (%s), created there where "
                             "missing (default $HYBRIDVOLUME_PEER_VENV or %s)" % (
                                 " ".join(peers.PEER_REQUIREMENTS),
                                 peers.default_environment_dir()))
    parser.add_argument("--peer-python", help="use this Python (with vtk and numpy) for the "
                        "pip peers instead of --peer-venv; nothing is installed")
    parser.add_argument("--no-pip-peers", action="store_true",
                        help="leave out the pip peers (no headline comparison)")
    parser.add_argument("--no-paraview", action="store_true",
                        help="leave out the ParaView row (pvbatch, 'Volume' against 'Hybrid "
                             "Volume', 1 and 2 ranks; measured in the full and quick runs where "
                             "the plugin is built)")
    parser.add_argument("--no-kernels", action="store_true",
                        help="leave out the kernel row (build/bin/hvKernelBenchmark; measured in "
                             "the full and quick runs where it is built)")
    parser.add_argument("--kernels-into", metavar="RESULTS",
                        help="only measure the kernel row, into this existing results.json (or "
                             "its folder), and remake its report")
    parser.add_argument("--no-fresh-process-memory", action="store_true",
                        help="skip the fresh-process memory runs of ours and the pip "
                             "fixed-point mapper")
    arguments = parser.parse_args(argv)
    if arguments.frames is not None and arguments.frames < 1:
        parser.error("--frames must be at least 1")
    if arguments.rounds is not None and arguments.rounds < 1:
        parser.error("--rounds must be at least 1")
    if arguments.size is not None and arguments.size < 8:
        parser.error("--size must be at least 8")
    if arguments.sample_distances and min(arguments.sample_distances) <= 0:
        parser.error("sample distances must be positive")
    return arguments


def main(argv=None):
    arguments = parse_arguments(sys.argv[1:] if argv is None else argv)
    mode = "quick" if arguments.quick else "features" if arguments.features else "full"
    try:
        if arguments.kernels_into:
            return kernels_into(arguments)
        if arguments.compare:
            return compare(arguments)
        if arguments.remake is not None:
            if not arguments.remake:
                arguments.remake = arguments.output_dir or MODES[mode]["output_dir"]
                arguments.output_dir = None
            return remake(arguments)
        settings = RunSettings(arguments, mode)
        import_libraries(settings.build_dir)
        return run_benchmark(settings, arguments)
    except BenchmarkError as error:
        print("benchmark.py: error: %s" % error, file=sys.stderr)
        return 2
