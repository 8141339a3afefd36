"""hvbench: the HybridVolume benchmark (time against error, next to VTK's own volume mappers).

Modules:
- machine: facts about the machine and the process (CPU, memory, OpenGL strings, RSS probes).
- scenes: the data sets, transfer functions and views, and the JSON *scene description* that
  fully describes one case (data file and reader, scalar range, transfer-function nodes, shading,
  camera, window, sample distances); it builds VTK objects from a description in any VTK.
- renderers: the renderers by name (this project's mapper, VTK's mappers from Debian's -O0 build
  in this process, and VTK's mappers from the optimised pip wheel in a peer process).
- measurement: one run of one renderer (first frame, still frames with a camera that moves a
  little each frame, a frame after a transfer-function edit, memory), and the merging of
  interleaved rounds into medians.
- references: the cache of reference images of the optical model, and the error measure.
- peers: the virtual environment of the pip wheel and the peer process (peer.py) it runs.
- analysis: comparisons and headline figures, computed from the runs alone.
- report: results.md. plots: the charts (matplotlib).
- cli: the command line and the whole run; ../benchmark.py is its entry point.

Every module but references, cli and the parts of renderers that name the project's classes
imports nothing compiled at import time, so that peer.py runs in the pip wheel's interpreter
with this package's pure-Python code and without the project's compiled module.
"""

# Bump when the layout of results.json changes in a way analysis must know about. 1: the one-
# process benchmark (runs of Debian's peers with family "peer", no rounds); 2: rounds, pip peers
# in a peer process, thread scaling and fresh-process memory.
RESULTS_SCHEMA = 2


class BenchmarkError(Exception):
    """A real error: the benchmark (or a peer process) cannot go on."""
