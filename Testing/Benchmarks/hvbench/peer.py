#!/usr/bin/env python3
"""The peer process: renders one scene description with VTK's own volume mappers.

    <venv>/bin/python Testing/Benchmarks/hvbench/peer.py JOB.json

Run by the benchmark (hvbench.peers) with the Python of a virtual environment that holds the
optimised pip wheel of VTK (vtk==9.7.2) and numpy. It imports that VTK, numpy and this package's
pure-Python modules (scenes, renderers, measurement, machine), never the project's compiled
module: the project is built against Debian's VTK 9.2 and cannot be loaded beside the wheel's.

JOB.json holds the scene description ("scene", see hvbench.scenes), the runs ("runs": renderer
name, sample distance in voxels and number of still frames, in order), where the images go
("image_dir") and where the result goes ("result_file"). Each run is measured exactly
as the benchmark measures its own renderers (hvbench.measurement.measure_run) in one offscreen
window of the scene's size; the last still frame's RGB pixels are saved as .npy (unsigned char,
bottom-up rows, as vtkWindowToImageFilter reads them) so that the benchmark computes the error
against the reference as it does for its own frames.

The benchmark also runs this script with Debian's /usr/bin/python3 and "build_dir" set, to
measure this project's mapper alone in a fresh process (its peak added memory, next to the
fixed-point mapper's in a fresh process of its own): only then is the project's package imported.

The result (JSON) has the process's VTK, OpenGL and Python ("process"), its start-up time, one
record per run, and the errors of runs that failed; the exit status is 0 unless the job could not
start at all.
"""
import os
import sys
import time
import traceback

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
os.environ.setdefault("VTK_SMP_BACKEND_IN_USE", "STDThread")

from hvbench import BenchmarkError  # noqa: E402
from hvbench import machine, measurement, renderers, scenes  # noqa: E402


def pixels_to_numpy(numpy, numpy_support, image):
    width, height, _ = image.GetDimensions()
    array = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return numpy.array(array, dtype=numpy.uint8).reshape(height, width, -1)[:, :, :3]


def camera_drift(stage, camera):
    """The largest difference between the window's camera and the scene's (0 where VTK kept the
    camera as set, as it must: every renderer is to see the same camera)."""
    found = scenes.camera_parameters(stage.renderer.GetActiveCamera())
    drift = 0.0
    for key, value in camera.items():
        values = value if isinstance(value, list) else [value]
        others = found[key] if isinstance(found[key], list) else [found[key]]
        drift = max([drift] + [abs(a - b) for a, b in zip(values, others)])
    return drift


def run_job(job):
    started = time.perf_counter()
    import vtk
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL implementations)
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (VTK's volume mappers)
    import numpy
    from vtkmodules.util import numpy_support
    vtk.vtkSMPTools.SetBackend("STDThread")
    hybridvolume = renderers.import_hybridvolume(job["build_dir"]) if job.get("build_dir") else None

    scene = job["scene"]
    image = scenes.read_scene_volume(vtk, scene)
    prop = scenes.property_from_scene(vtk, scene)
    stage = measurement.Stage(vtk, scene["window"]["size"], scene["window"]["background"])
    result = {"process": machine.describe_process(vtk, stage.window), "runs": [], "errors": [],
              "numpy_version": numpy.__version__}
    result["startup_s"] = time.perf_counter() - started
    os.makedirs(job["image_dir"], exist_ok=True)
    for item in job["runs"]:
        name, voxels = item["renderer"], item["sample_distance_voxels"]
        try:
            renderer = renderers.RENDERERS[name]
            if renderer.family == "hybrid" and hybridvolume is None:
                raise BenchmarkError("%s needs the project's package (build_dir)" % name)
            record, pixels = measurement.measure_run(stage, scene, image, prop, renderer, vtk,
                                                     hybridvolume, voxels, item["frames"])
            record["camera_drift"] = camera_drift(stage, scene["camera"])
            image_file = os.path.join(job["image_dir"], "%s-%g.npy" % (name, voxels))
            numpy.save(image_file, pixels_to_numpy(numpy, numpy_support, pixels))
            record.update({"renderer": name, "sample_distance_voxels": voxels,
                           "image_file": image_file})
            result["runs"].append(record)
        except Exception as error:  # recorded; the other runs still run
            result["errors"].append("%s at %g voxel: %s\n%s" % (name, voxels, error,
                                                                traceback.format_exc()))
    result["wall_s"] = time.perf_counter() - started
    return result


def main(argv):
    if len(argv) != 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    job = scenes.load_json(argv[1])
    try:
        result = run_job(job)
    except Exception as error:
        print("peer.py: %s\n%s" % (error, traceback.format_exc()), file=sys.stderr)
        return 1
    scenes.save_json(result, job["result_file"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
