"""Facts about the machine and the process: CPU, cores, memory, git, OpenGL strings, RSS.

Pure Python; the functions that need VTK take the VTK objects they read as arguments, so that
both the benchmark's process (Debian's VTK) and the peer process (the pip wheel's) use them.
"""
import ctypes
import os
import platform
import subprocess
import sys


def cpu_model():
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def read_status_kib(field, path="/proc/self/status"):
    """A field of /proc/self/status (or another /proc file) in KiB; NaN where absent."""
    try:
        with open(path) as status:
            for line in status:
                if line.startswith(field + ":"):
                    return float(line.split()[1])
    except OSError:
        pass
    return float("nan")


def memory_total_mib():
    return read_status_kib("MemTotal", "/proc/meminfo") / 1024.0


def git_state(repository_root):
    def git(*arguments):
        try:
            return subprocess.run(["git", "-C", repository_root] + list(arguments),
                                  capture_output=True, text=True, check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return None
    # Changes to the code and inputs: the benchmark's own output folders (results*: tables,
    # plots, scene descriptions), which a run rewrites before its kernel row, do not count.
    status = git("status", "--porcelain", "--", ".", ":(exclude)Testing/Benchmarks/results*")
    return {"commit": git("rev-parse", "HEAD"), "describe": git("log", "-1", "--format=%h %s"),
            "uncommitted_changes": bool(status) if status is not None else None}


def opengl_strings(window):
    """The OpenGL renderer, version and vendor strings of a render window's context."""
    found = {}
    for line in window.ReportCapabilities().splitlines():
        for key in ("renderer", "version", "vendor"):
            prefix = "OpenGL %s string:" % key
            if line.startswith(prefix):
                found[key] = line[len(prefix):].strip()
    return found


def describe_process(vtk, window):
    """The VTK, OpenGL and Python of this process (its render window must have rendered)."""
    return {
        "opengl": opengl_strings(window),
        "render_window_class": window.GetClassName(),
        "vtk_rendering_backend": window.GetRenderingBackend(),
        "vtk_version": vtk.vtkVersion.GetVTKVersion(),
        "vtk_smp_backend": vtk.vtkSMPTools.GetBackend(),
        "python": platform.python_version(),
        "python_executable": sys.executable,
        "python_prefix": sys.prefix,
    }


def describe_machine(vtk, window):
    facts = {
        "cpu": cpu_model(),
        "logical_cores": os.cpu_count(),
        "cores_available_to_process": len(os.sched_getaffinity(0)),
        "memory_total_mib": round(memory_total_mib()),
        "load_average_at_start": [round(value, 2) for value in os.getloadavg()],
        "platform": platform.platform(),
    }
    facts.update(describe_process(vtk, window))
    return facts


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
