#!/usr/bin/env python3
"""Time against error: vtkHybridVolumeMapper next to VTK's own volume mappers.

The command line of the benchmark package `hvbench` (beside this file; see README.md there and
hvbench/__init__.py). Run it from the repository root under an X server with Debian's Python
(the one that has VTK and the project's build):

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" /usr/bin/python3 Testing/Benchmarks/benchmark.py --quick

It creates, where missing, the virtual environment of the optimised peers (pip vtk==9.7.2 and
numpy) and runs them in a process of their own. `--remake` rebuilds results.md and the plots
from an existing results.json without rendering. The benchmark never fails on time; it exits
non-zero only on real errors (missing data, a renderer or the reference reporting an error, a
peer process failing, an unusable environment).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from hvbench.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
