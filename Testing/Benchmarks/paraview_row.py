#!/usr/bin/env python3
"""The benchmark's ParaView row alone (hvbench/paraview.py; the full and quick benchmark runs
measure it too and put it in their report): ParaView's "Volume" against the plugin's "Hybrid
Volume" under `mpiexec -n N pvbatch`, N = 1 and 2. Prints the medians and writes
results.md and results.json in --output-dir (default /tmp/hybridvolume-paraview-row).

Usage (from the repository root, after Scripts/build.sh; needs an X server, e.g. xvfb-run):
  /usr/bin/python3 Testing/Benchmarks/paraview_row.py [--data ../shared/data/mrhead.vti]
"""
import argparse
import datetime
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from hvbench import BenchmarkError, paraview  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data", "mrhead.vti"))
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--cores", type=int, default=len(os.sched_getaffinity(0)))
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build"))
    parser.add_argument("--work-dir", default="/tmp/hybridvolume-paraview-row")
    parser.add_argument("--output-dir", default="/tmp/hybridvolume-paraview-row")
    arguments = parser.parse_args()
    try:
        row = paraview.measure(arguments.data, arguments.size, arguments.frames, arguments.cores,
                               arguments.build_dir, arguments.work_dir)
    except BenchmarkError as error:
        raise SystemExit("paraview_row.py: %s" % error)
    row["date"] = datetime.date.today().isoformat()
    os.makedirs(arguments.output_dir, exist_ok=True)
    with open(os.path.join(arguments.output_dir, "results.json"), "w") as out:
        json.dump(row, out, indent=1)
    with open(os.path.join(arguments.output_dir, "results.md"), "w") as out:
        out.write("Made by `Testing/Benchmarks/paraview_row.py` on %s.\n\n" % row["date"])
        out.write(paraview.section(row, heading="#"))
    print("Wrote %s" % os.path.join(arguments.output_dir, "results.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
