"""One run of one renderer, and the merging of interleaved rounds into medians.

A *run* is one renderer at one sample distance on one case, in one process: the first frame of
a fresh mapper, `frames` still frames, one frame right after a transfer-function edit, the
pixels of the last still frame, and the process's memory over all of it. Between still frames
the camera turns by a tiny angle (JITTER_DEGREES about the view up) and back, so that no
renderer can show its last image again; the last still frame, whose pixels are kept, is at the
scene's exact camera.

The benchmark repeats the runs of each case in *rounds* that alternate between the peer process
and its own (peer batch, ours, peer batch, ours, ...), and merge_rounds() turns the rounds of
one renderer at one distance into one record of medians.

Pure Python: the calling process's VTK comes in as an argument.
"""
import statistics
import time

from . import BenchmarkError
from . import machine
from . import renderers
from . import scenes

# A turn this small moves the image by a fraction of a pixel: it changes the camera (no renderer
# may reuse its last frame) without changing the work.
JITTER_DEGREES = 0.05


class MessageLog:
    """Collects the errors and warnings a VTK object reports (instead of printing them)."""

    def __init__(self, vtk, vtk_object):
        self.errors = []
        self.warnings = []
        vtk_object.AddObserver(vtk.vtkCommand.ErrorEvent, self.collector(vtk, self.errors))
        vtk_object.AddObserver(vtk.vtkCommand.WarningEvent, self.collector(vtk, self.warnings))

    @staticmethod
    def collector(vtk, messages):
        def collect(_caller, _event, call_data=None):
            messages.append(" ".join(str(call_data).split()) if call_data else "(no message)")
        collect.CallDataType = vtk.VTK_STRING  # VTK passes the message text
        return collect


class Stage:
    """The one render window and renderer of a process; shows one volume at a time."""

    def __init__(self, vtk, size, background=(0.0, 0.0, 0.0)):
        self.vtk = vtk
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(size[0], size[1])
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(*background)
        self.window.AddRenderer(self.renderer)
        self.window.Render()  # creates the context (and the headlight)

    def show(self, volume, camera=None):
        self.renderer.RemoveAllViewProps()
        self.renderer.AddVolume(volume)
        if camera is not None:
            self.set_camera(camera)

    def set_camera(self, camera, azimuth_degrees=0.0):
        scenes.apply_camera_parameters(self.renderer.GetActiveCamera(), camera, azimuth_degrees)

    def clear(self, volume):
        volume.ReleaseGraphicsResources(self.window)
        self.renderer.RemoveAllViewProps()

    def timed_render(self):
        start = time.perf_counter()
        self.window.Render()
        return time.perf_counter() - start

    def read_pixels(self):
        """The RGB pixels of the frame just rendered (back buffer, no re-render), bottom-up, as
        vtkImageData of unsigned char."""
        vtk = self.vtk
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


def still_frame_turns(frames):
    """The camera's turn (degrees) for each still frame: alternating, the last one at 0."""
    return [JITTER_DEGREES if (frames - 1 - index) % 2 else 0.0 for index in range(frames)]


def median_of_each(records):
    """Per key, the median over the records (None where a record lacks a number)."""
    keys = [key for key in records[0] if not isinstance(records[0][key], dict)]
    return {key: (statistics.median(record[key] for record in records)
                  if all(isinstance(record.get(key), (int, float)) for record in records)
                  else records[-1].get(key))
            for key in keys}


def measure_run(stage, scene, image, prop, renderer, vtk, hybridvolume, voxel_distance,
                frames, extra_frames=None):
    """One run of `renderer` (a renderers.Renderer) on the scene at `voxel_distance`.

    Returns (record, pixels): the record's figures (times in seconds) and the vtkImageData of the
    last still frame. `extra_frames(stage, mapper)`, where given, runs after the still frames and
    before the edit (the interactive preview) and returns figures to add to the record.
    """
    world_distance = scenes.world_sample_distance(scene, voxel_distance)
    camera = scene["camera"]
    memory = machine.MemoryProbe()
    mapper = renderer.create(vtk, hybridvolume, image, world_distance)
    scenes.apply_scene_to_mapper(mapper, scene)
    log = MessageLog(vtk, mapper)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    stage.show(volume, camera)
    statistics_of = renderer.statistics or (lambda _mapper: None)

    first_frame = stage.timed_render()
    first_statistics = statistics_of(mapper)
    still_frames, records = [], []
    for turn in still_frame_turns(frames):
        stage.set_camera(camera, turn)
        still_frames.append(stage.timed_render())
        figures = statistics_of(mapper)
        if figures is not None:
            records.append(figures)
    pixels = stage.read_pixels()
    record = extra_frames(stage, mapper) if extra_frames else {}

    restore = scenes.edit_transfer_function(prop)
    try:
        tf_edit_frame = stage.timed_render()
        tf_edit_statistics = statistics_of(mapper)
    finally:
        restore()
    record.update({
        "first_frame_s": first_frame,
        "first_frame_statistics": first_statistics,
        "still_frames_s": still_frames,
        "still_median_s": statistics.median(still_frames),
        "still_min_s": min(still_frames),
        "tf_edit_frame_s": tf_edit_frame,
        "memory": memory.finish(),
        "statistics": median_of_each(records) if records else None,
        "tf_edit_statistics": tf_edit_statistics,
        "still_frames_reused": sum(figures.get("frame_reused", 0) for figures in records),
        "mapper_settings": renderers.mapper_settings(mapper),
        "vtk_errors": log.errors,
        "vtk_warnings": log.warnings,
    })
    stage.clear(volume)
    return record, pixels


def merge_rounds(rounds):
    """One record from the rounds of one renderer at one distance (each a measure_run record):
    still frames pooled (median, min), first and TF-edit frames as medians over the rounds, the
    mapper's statistics as medians, memory of the first round (later rounds reuse pages)."""
    if not rounds:
        raise BenchmarkError("no rounds to merge")
    first = rounds[0]
    pooled = [time_s for one in rounds for time_s in one["still_frames_s"]]
    tf_edits = [one["tf_edit_frame_s"] for one in rounds]
    merged = {
        "rounds": len(rounds),
        "round_still_medians_s": [one["still_median_s"] for one in rounds],
        "first_frame_s": statistics.median(one["first_frame_s"] for one in rounds),
        "first_frames_s": [one["first_frame_s"] for one in rounds],
        "still_frames_s": pooled,
        "still_median_s": statistics.median(pooled),
        "still_min_s": min(pooled),
        "tf_edit_frame_s": statistics.median(tf_edits),
        "tf_edit_frames_s": tf_edits,
        "memory": first["memory"],
        "passes": None,
        "tf_edit_passes": first.get("tf_edit_statistics"),
        "still_frames_reused": sum(one["still_frames_reused"] for one in rounds),
        "mapper_settings": first["mapper_settings"],
        "vtk_errors": [message for one in rounds for message in one["vtk_errors"]],
        "vtk_warnings": sorted({message for one in rounds for message in one["vtk_warnings"]}),
    }
    merged["tf_edit_over_still"] = merged["tf_edit_frame_s"] / merged["still_median_s"]
    statistics_records = [one["statistics"] for one in rounds if one.get("statistics")]
    if statistics_records:
        # Our mapper's Table 1 columns are "passes" (as in results of schema 1); another
        # mapper's own figures (vtkSmartVolumeMapper's pick) are "mapper_statistics".
        key = "passes" if "samples_per_ray" in statistics_records[0] else "mapper_statistics"
        merged[key] = median_of_each(statistics_records)
    for key in ("preview_frames_s", "preview_median_s"):
        values = [one[key] for one in rounds if one.get(key)]
        merged[key] = values[0] if values else ([] if key == "preview_frames_s" else None)
    return merged
