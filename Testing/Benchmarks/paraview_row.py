#!/usr/bin/env python3
"""The benchmark's ParaView row (issue 10): one scene rendered by ParaView's own "Volume"
representation and by the plugin's "Hybrid Volume" under `mpiexec -n N pvbatch`, N = 1 and 2,
through Examples/Python/paraview_hybrid_volume.py (same data, window, camera moves, colour and
opacity maps, ParaView's light kit). Prints the medians and writes results-paraview/results.md.

Caveat, written into the report: Debian's ParaView is compiled -O0, so its "Volume" mappers run
about 1.7x slower than an optimised build would (../shared/docs/environment.md), while the
plugin's mapper is this project's Release build; the GPU mode runs on Mesa's llvmpipe here.

Usage (from the repository root, after Scripts/build.sh; needs an X server, e.g. xvfb-run):
  /usr/bin/python3 Testing/Benchmarks/paraview_row.py [--data ../shared/data/mrhead.vti]
"""
import argparse
import datetime
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))


def run(ranks, mode, arguments, plugin_dir):
    command = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-x", "PV_PLUGIN_PATH",
               "-n", str(ranks), "pvbatch",
               os.path.join(ROOT, "Examples", "Python", "paraview_hybrid_volume.py"),
               arguments.data, "--size", str(arguments.size), "--frames", str(arguments.frames),
               "--threads", str(max(1, arguments.cores // ranks)), "--compare-volume",
               "--volume-mode", mode, "--output",
               os.path.join(arguments.work_dir, "hv_%d_%s.png" % (ranks, mode.split()[0]))]
    env = dict(os.environ, PV_PLUGIN_PATH=plugin_dir)
    out = subprocess.run(command, env=env, capture_output=True, text=True, timeout=900)
    text = out.stdout + out.stderr
    hybrid = re.search(r"Hybrid Volume: median frame ([0-9.]+) s", text)
    volume = re.search(r"Volume \(ParaView's own, [^)]*\): median frame ([0-9.]+) s", text)
    if out.returncode != 0 or not hybrid or not volume:
        raise SystemExit("pvbatch failed (%s ranks, %s):\n%s" % (ranks, mode, text[-3000:]))
    return float(hybrid.group(1)), float(volume.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data", "mrhead.vti"))
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--cores", type=int, default=len(os.sched_getaffinity(0)))
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    parser.add_argument("--work-dir", default="/tmp/hybridvolume-paraview-row")
    parser.add_argument("--output-dir", default=os.path.join(HERE, "results-paraview"))
    arguments = parser.parse_args()
    plugin_dir = os.path.join(arguments.build_dir, "lib", "paraview-5.11", "plugins",
                              "HybridVolume")
    if not os.path.isdir(plugin_dir):
        raise SystemExit("no plugin at %s: build with ParaView's CMake package found" % plugin_dir)
    os.makedirs(arguments.work_dir, exist_ok=True)
    rows = []
    for mode in ("Ray Cast Only", "GPU Based"):
        for ranks in (1, 2):
            hybrid, volume = run(ranks, mode, arguments, plugin_dir)
            print("%d rank(s), Volume as %s: Hybrid Volume %.3f s, Volume %.3f s, ratio %.2fx" %
                  (ranks, mode, hybrid, volume, hybrid / volume))
            sys.stdout.flush()
            rows.append((ranks, mode, hybrid, volume))
    os.makedirs(arguments.output_dir, exist_ok=True)
    lines = [
        "# pvbatch: ParaView's \"Volume\" against \"Hybrid Volume\"",
        "",
        "Made by `Testing/Benchmarks/paraview_row.py` on %s: %s, %dx%d, median of %d frames "
        "(the camera moves a little every frame), ParaView's light kit, %d cores shared by the "
        "ranks (threads per rank = cores / ranks)." % (
            datetime.date.today().isoformat(), os.path.basename(arguments.data), arguments.size,
            arguments.size, arguments.frames, arguments.cores),
        "",
        "| ranks | \"Volume\" render mode | Hybrid Volume s | Volume s | Hybrid / Volume |",
        "|---|---|---|---|---|",
    ]
    for ranks, mode, hybrid, volume in rows:
        lines.append("| %d | %s | %.3f | %.3f | %.2fx |" % (ranks, mode, hybrid, volume,
                                                           hybrid / volume))
    lines += [
        "",
        "Caveats: Debian's ParaView is compiled -O0, so its \"Volume\" mappers (the fixed-point "
        "ray caster for \"Ray Cast Only\", the GPU ray caster on Mesa's llvmpipe for \"GPU "
        "Based\") run about 1.7x slower than an optimised build; the plugin's mapper is this "
        "project's Release build. The headline peers of the main benchmark are the optimised "
        "pip wheel's mappers (`results/`). The machine is shared: read ratios, not seconds.",
        "",
    ]
    with open(os.path.join(arguments.output_dir, "results.md"), "w") as report:
        report.write("\n".join(lines))
    print("Wrote %s" % os.path.join(arguments.output_dir, "results.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
