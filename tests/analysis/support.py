"""Shared helpers of the analysis tests: the inputs/ packages on sys.path and
small constructed configurations whose answers can be worked out by hand."""
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INPUTS = os.path.join(ROOT, "inputs")
if INPUTS not in sys.path:
    sys.path.insert(0, INPUTS)
sys.dont_write_bytecode = True

from analysis.configuration import Configuration  # noqa: E402


def build_dir():
    """The build under test: from SINTER_LAUNCHER (<build>/bin/liggghts-sinter)."""
    launcher = os.environ.get("SINTER_LAUNCHER")
    if launcher:
        return os.path.dirname(os.path.dirname(os.path.abspath(launcher)))
    return os.path.join(ROOT, "build")


def configuration(positions, radii, types, box_len, box_lo=None):
    positions = np.asarray(positions, float)
    n = len(positions)
    box_len = np.broadcast_to(np.asarray(box_len, float), (3,)).copy()
    lo = np.zeros(3) if box_lo is None else np.asarray(box_lo, float)
    return Configuration(box_lo=lo, box_len=box_len, ids=np.arange(1, n + 1),
                         types=np.broadcast_to(np.asarray(types), (n,)).astype(int).copy(),
                         radii=np.broadcast_to(np.asarray(radii, float), (n,)).copy(),
                         positions=positions)


def simple_cubic(n, spacing, radius, types=1):
    """n^3 spheres on a simple cubic lattice filling a periodic cube n*spacing."""
    g = (np.arange(n) + 0.5) * spacing
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    pos = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    if callable(types):
        types = types(pos)
    return configuration(pos, radius, types, n * spacing)
