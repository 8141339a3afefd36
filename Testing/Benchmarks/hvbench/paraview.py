"""The benchmark's ParaView row (issue 10): one scene rendered by ParaView's own "Volume"
representation and by the plugin's "Hybrid Volume" under `mpiexec -n N pvbatch`, N = 1 and 2,
through Examples/Python/paraview_hybrid_volume.py (same data, window, camera moves, colour and
opacity maps, ParaView's light kit), for both of the "Volume" representation's CPU and GPU render
modes. The rows go into results.json ("paraview") and the report's "ParaView (pvbatch)" section.

Caveat, written into the report: Debian's ParaView is compiled -O0, so its "Volume" mappers run
about 1.7x slower than an optimised build would (../shared/docs/environment.md), while the
plugin's mapper is this project's Release build; the GPU mode runs on Mesa's llvmpipe here.
"""
import os
import re
import shutil
import subprocess

from . import BenchmarkError

REPOSITORY_ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                               "..", "..", ".."))
EXAMPLE = os.path.join(REPOSITORY_ROOT, "Examples", "Python", "paraview_hybrid_volume.py")
MODES = ("Ray Cast Only", "GPU Based")
RANKS = (1, 2)


def plugin_dir(build_dir):
    """The built plugin's folder (None where the build has no plugin)."""
    path = os.path.join(build_dir, "lib", "paraview-5.11", "plugins", "HybridVolume")
    return path if os.path.isfile(os.path.join(path, "HybridVolume.so")) else None


def available(build_dir):
    """Why the row cannot be measured here (None where it can)."""
    if not plugin_dir(build_dir):
        return "no plugin in %s (ParaView's CMake package was not found at build time)" % build_dir
    for tool in ("mpiexec", "pvbatch"):
        if not shutil.which(tool):
            return "no %s on PATH" % tool
    return None


def run_once(ranks, mode, data, size, frames, cores, build_dir, work_dir):
    """Median frame times (Hybrid Volume, Volume) in seconds of one pvbatch run."""
    command = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-x", "PV_PLUGIN_PATH",
               "-n", str(ranks), "pvbatch", EXAMPLE, data, "--size", str(size),
               "--frames", str(frames), "--threads", str(max(1, cores // ranks)),
               "--compare-volume", "--volume-mode", mode, "--output",
               os.path.join(work_dir, "hv_%d_%s.png" % (ranks, mode.split()[0]))]
    env = dict(os.environ, PV_PLUGIN_PATH=plugin_dir(build_dir))
    out = subprocess.run(command, env=env, capture_output=True, text=True, timeout=900)
    text = out.stdout + out.stderr
    hybrid = re.search(r"Hybrid Volume: median frame ([0-9.]+) s", text)
    volume = re.search(r"Volume \(ParaView's own, [^)]*\): median frame ([0-9.]+) s", text)
    if out.returncode != 0 or not hybrid or not volume:
        raise BenchmarkError("pvbatch failed (%s ranks, %s):\n%s" % (ranks, mode, text[-3000:]))
    return float(hybrid.group(1)), float(volume.group(1))


def measure(data, size, frames, cores, build_dir, work_dir, progress=print):
    """The row: a dict for results.json."""
    why = available(build_dir)
    if why:
        raise BenchmarkError("the ParaView row cannot run: %s" % why)
    os.makedirs(work_dir, exist_ok=True)
    rows = []
    for mode in MODES:
        for ranks in RANKS:
            hybrid, volume = run_once(ranks, mode, data, size, frames, cores, build_dir, work_dir)
            progress("ParaView row: %d rank(s), Volume as %s: Hybrid Volume %.3f s, Volume %.3f s,"
                     " ratio %.2fx" % (ranks, mode, hybrid, volume, hybrid / volume))
            rows.append({"ranks": ranks, "volume_mode": mode, "hybrid_s": hybrid,
                         "volume_s": volume})
    return {"data": os.path.basename(data), "size": size, "frames": frames, "cores": cores,
            "rows": rows}


def section(row, heading="##"):
    """The report's section for a measured row (a dict of measure()); '' without one."""
    if not row:
        return ""
    lines = [
        "%s ParaView (pvbatch): \"Volume\" against \"Hybrid Volume\"" % heading,
        "",
        "%s, %dx%d, median of %d frames (the camera moves a little every frame), ParaView's light "
        "kit, `mpiexec -n N pvbatch Examples/Python/paraview_hybrid_volume.py`, %d cores shared by "
        "the ranks (threads per rank = cores / ranks)." % (
            row["data"], row["size"], row["size"], row["frames"], row["cores"]),
        "",
        "| ranks | \"Volume\" render mode | Hybrid Volume s | Volume s | Hybrid / Volume |",
        "|---|---|---|---|---|",
    ]
    for r in row["rows"]:
        lines.append("| %d | %s | %.3f | %.3f | %.2fx |" % (
            r["ranks"], r["volume_mode"], r["hybrid_s"], r["volume_s"],
            r["hybrid_s"] / r["volume_s"]))
    lines += [
        "",
        "Caveats: Debian's ParaView is compiled -O0, so its \"Volume\" mappers (the fixed-point "
        "ray caster for \"Ray Cast Only\", the GPU ray caster on Mesa's llvmpipe for \"GPU "
        "Based\") run about 1.7x slower than an optimised build; the plugin's mapper is this "
        "project's Release build. The headline peers are the optimised pip wheel's mappers "
        "(the tables above). The machine is shared: read ratios, not seconds.",
        "",
    ]
    return "\n".join(lines)
