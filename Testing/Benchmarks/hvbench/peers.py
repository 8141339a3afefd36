"""The optimised peers: the pip wheel's virtual environment, and the peer process (peer.py).

Debian's VTK is compiled -O0, so its mappers are about 1.7x slower than a normal build; the
project's mapper, built against it, cannot be loaded beside another VTK. The headline peers are
therefore VTK's mappers from the pip wheel, rendered by peer.py in a process of its own, from
the same scene description, and interleaved with the benchmark's own runs.

ensure_environment() creates the virtual environment where it is missing (Debian's Python's
`venv` module, then `pip install` of PEER_REQUIREMENTS) and checks its VTK version.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

from . import BenchmarkError
from . import scenes

PINNED_VTK_VERSION = "9.7.2"
PEER_REQUIREMENTS = ["vtk==" + PINNED_VTK_VERSION, "numpy"]
PEER_SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "peer.py")

_PROBE = ("import json, numpy, vtk; print(json.dumps({'vtk': vtk.vtkVersion.GetVTKVersion(), "
          "'numpy': numpy.__version__}))")


def default_environment_dir():
    """Where the benchmark keeps the pip wheel's virtual environment unless told otherwise:
    $HYBRIDVOLUME_PEER_VENV, else ~/.cache/hybridvolume/peer-venv-vtk-<version> (shared by every
    checkout and build of the project on the machine)."""
    if os.environ.get("HYBRIDVOLUME_PEER_VENV"):
        return os.environ["HYBRIDVOLUME_PEER_VENV"]
    cache = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(cache, "hybridvolume", "peer-venv-vtk-" + PINNED_VTK_VERSION)


def peer_environment():
    """The environment of a peer process: no PYTHONPATH (Debian's VTK or the project's package
    must not shadow the wheel), vtkSMPTools on STDThread."""
    environment = dict(os.environ)
    environment.pop("PYTHONPATH", None)
    environment.pop("PYTHONHOME", None)
    environment["VTK_SMP_BACKEND_IN_USE"] = "STDThread"
    return environment


def probe(python):
    """{'vtk': version, 'numpy': version} of an interpreter, or None where it has not both."""
    if not os.path.isfile(python):
        return None
    try:
        found = subprocess.run([python, "-c", _PROBE], capture_output=True, text=True,
                               timeout=300, env=peer_environment())
    except (OSError, subprocess.TimeoutExpired):
        return None
    if found.returncode != 0:
        return None
    try:
        return json.loads(found.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        return None


def ensure_environment(folder, progress, base_python=None):
    """The Python of the peers' virtual environment in `folder`, created and filled with
    PEER_REQUIREMENTS where missing or holding another VTK. Returns (python, versions)."""
    python = os.path.join(folder, "bin", "python")
    versions = probe(python)
    if versions and versions["vtk"] == PINNED_VTK_VERSION:
        return python, versions
    base_python = base_python or sys.executable
    if not os.path.isfile(python):
        progress("Creating the peers' virtual environment in %s (%s -m venv)" % (folder,
                                                                               base_python))
        created = subprocess.run([base_python, "-m", "venv", folder], capture_output=True,
                                 text=True)
        if created.returncode != 0:
            raise BenchmarkError("cannot create the peers' virtual environment in %s: %s "
                                 "(Debian needs python3-venv)" % (folder, created.stderr.strip()))
    progress("Installing %s into %s (once; about 150 MB)" % (" ".join(PEER_REQUIREMENTS),
                                                            folder))
    installed = subprocess.run([python, "-m", "pip", "install", "--disable-pip-version-check",
                                "--quiet"] + PEER_REQUIREMENTS, capture_output=True, text=True,
                               env=peer_environment())
    if installed.returncode != 0:
        raise BenchmarkError("pip install %s into %s failed: %s" % (
            " ".join(PEER_REQUIREMENTS), folder, installed.stderr.strip()[-2000:]))
    versions = probe(python)
    if not versions or versions["vtk"] != PINNED_VTK_VERSION:
        raise BenchmarkError("the peers' environment %s has VTK %s after installing, not %s" % (
            folder, versions and versions["vtk"], PINNED_VTK_VERSION))
    return python, versions


def check_interpreter(python):
    """(python, versions) of an interpreter given on the command line; it must have VTK and
    numpy (any VTK: the report names the version)."""
    versions = probe(python)
    if not versions:
        raise BenchmarkError("%s cannot import vtk and numpy" % python)
    return python, versions


def run_job(python, job, work_dir, timeout_s, read, keep_pythonpath=False):
    """Runs peer.py with `python` on one job (see peer.py) and returns read(result), where
    result is what peer.py wrote. The job's files (its images included) live in a folder under
    work_dir until read() has returned."""
    os.makedirs(work_dir, exist_ok=True)
    folder = tempfile.mkdtemp(prefix="job-", dir=work_dir)
    job = dict(job, image_dir=os.path.join(folder, "images"),
               result_file=os.path.join(folder, "result.json"))
    job_file = os.path.join(folder, "job.json")
    try:
        scenes.save_json(job, job_file)
        return read(_run_job_file(python, job, job_file, timeout_s, keep_pythonpath))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _run_job_file(python, job, job_file, timeout_s, keep_pythonpath):
    environment = dict(os.environ) if keep_pythonpath else peer_environment()
    environment["VTK_SMP_BACKEND_IN_USE"] = "STDThread"
    try:
        finished = subprocess.run([python, PEER_SCRIPT, job_file], capture_output=True,
                                  text=True, timeout=timeout_s, env=environment)
    except subprocess.TimeoutExpired:
        raise BenchmarkError("the peer process ran past %d s on %s" % (timeout_s,
                                                                       job["scene"]["id"]))
    if finished.returncode != 0 or not os.path.isfile(job["result_file"]):
        raise BenchmarkError("the peer process failed (exit %d) on %s: %s" % (
            finished.returncode, job["scene"]["id"],
            (finished.stderr.strip() or finished.stdout.strip())[-3000:]))
    result = scenes.load_json(job["result_file"])
    result["stderr_tail"] = finished.stderr.strip()[-2000:]
    return result
