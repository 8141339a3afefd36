"""The benchmark's kernel row (issue 8): pass 2's kernels in samples per second on one core, and a
whole castRays frame at 1 and 2 threads, from the build's microbenchmark `bin/hvKernelBenchmark`
(Google Benchmark; built where libbenchmark-dev is installed). The figures go into results.json
("kernels") and the report's "Pass-2 kernels" section; `benchmark.py --kernels-into RESULTS`
measures them alone into an existing results.json and remakes its report.
"""
import datetime
import json
import os
import subprocess

from . import BenchmarkError

# Google Benchmark's record fields that are not figures of the kernel.
_BOOKKEEPING = {"name", "run_name", "family_index", "per_family_instance_index", "repetitions",
                "repetition_index", "threads", "run_type", "aggregate_name", "aggregate_unit",
                "iterations", "time_unit", "label"}
_CONTEXT = ("date", "num_cpus", "mhz_per_cpu", "load_avg", "library_build_type", "dataset",
            "image_size", "hardware_threads")


def binary(build_dir):
    """The microbenchmark's executable (None where the build has none)."""
    path = os.path.join(build_dir, "bin", "hvKernelBenchmark")
    return path if os.path.isfile(path) and os.access(path, os.X_OK) else None


def available(build_dir):
    """Why the row cannot be measured here (None where it can)."""
    if not binary(build_dir):
        return ("no bin/hvKernelBenchmark in %s (Google Benchmark, libbenchmark-dev, was not "
                "found at build time)" % build_dir)
    return None


def kept_records(records):
    """One record per benchmark: the median of a repeated one, the only run of the others."""
    medians = {r["run_name"] for r in records if r.get("aggregate_name") == "median"}
    kept = []
    for r in records:
        if r.get("run_type") == "aggregate":
            if r.get("aggregate_name") == "median":
                kept.append(r)
        elif r["run_name"] not in medians:
            kept.append(r)
    return kept


def summarise(raw, command):
    """The report's row from Google Benchmark's JSON output."""
    context = raw.get("context", {})
    rows = []
    for r in kept_records(raw.get("benchmarks", [])):
        figures = {k: v for k, v in r.items()
                   if k not in _BOOKKEEPING and isinstance(v, (int, float))}
        rows.append({"name": r["run_name"], "statistic": r.get("aggregate_name") or "one run",
                     "time_unit": r.get("time_unit", "ns"), "figures": figures})
    return {"command": command, "context": {k: context.get(k) for k in _CONTEXT},
            "benchmarks": rows}


def measure(build_dir, data_dir, work_dir, git, timeout_s=1800):
    """Runs the microbenchmark once (its own repetitions) and returns the report's row."""
    executable = binary(build_dir)
    if not executable:
        raise BenchmarkError(available(build_dir))
    os.makedirs(work_dir, exist_ok=True)
    out = os.path.join(work_dir, "hvKernelBenchmark.json")
    # Five repetitions of every kernel, their median kept (castRays sets its own five).
    command = [executable, "--data", data_dir, "--benchmark_repetitions=5",
               "--benchmark_out=" + out, "--benchmark_out_format=json"]
    started = datetime.datetime.now().isoformat(timespec="seconds")
    try:
        completed = subprocess.run(command, cwd=work_dir, stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        raise BenchmarkError("hvKernelBenchmark ran past %d s" % timeout_s)
    if completed.returncode != 0 or not os.path.isfile(out):
        raise BenchmarkError("hvKernelBenchmark failed (exit %d): %s" % (
            completed.returncode, completed.stdout[-2000:]))
    with open(out) as stream:
        raw = json.load(stream)
    row = summarise(raw, " ".join(["build/bin/hvKernelBenchmark", "--data", data_dir,
                                   "--benchmark_repetitions=5"]))
    row["started"] = started
    row["git"] = git
    return row


def _rate(value):
    return "%.1f M/s" % (value / 1e6)


def section(row, heading="##"):
    """The report's section for a measured row (a dict of measure()); '' without one."""
    if not row:
        return ""
    context = row["context"]
    git = row.get("git") or {}
    lines = [
        "%s Pass-2 kernels (microbenchmark)" % heading,
        "",
        "`%s` (Google Benchmark), run %s on commit `%s`%s: %s CPUs at %s MHz, load %s. The "
        "kernels run on a synthetic volume on one core; `BM_CastRays` renders the %s data set at "
        "%sx%s (steep:1 the steep transfer function, steep:0 the smooth one) with `hv::castRays` "
        "alone, no OpenGL. Samples per second are the frame's throughput; per thread, its share "
        "of each worker (cpu/wall near the thread count: the cores were free)." % (
            row["command"], row.get("started", "?"), (git.get("describe") or "?")[:7],
            " (with uncommitted changes)" if git.get("uncommitted_changes") else "",
            context.get("num_cpus"), context.get("mhz_per_cpu"),
            ", ".join("%.2f" % x for x in context.get("load_avg") or []),
            context.get("dataset"), context.get("image_size"), context.get("image_size")),
        "",
        "| benchmark | statistic | time | samples/s | samples/s per thread | other |",
        "|---|---|---|---|---|---|",
    ]
    for b in row["benchmarks"]:
        f = b["figures"]
        rate = _rate(f["samples_per_s"]) if "samples_per_s" in f else ""
        per_thread = _rate(f["samples_per_s_per_thread"]) if "samples_per_s_per_thread" in f \
            else ""
        other = []
        if "calls_per_s" in f:
            other.append("%.0f calls/s" % f["calls_per_s"])
        if "cpu_per_wall" in f:
            other.append("cpu/wall %.2f" % f["cpu_per_wall"])
        if "samples" in f:
            other.append("%.0f samples" % f["samples"])
        lines.append("| `%s` | %s | %.3g %s | %s | %s | %s |" % (
            b["name"], b["statistic"], f.get("real_time", float("nan")), b["time_unit"], rate,
            per_thread, ", ".join(other)))
    lines.append("")
    return "\n".join(lines)
