"""Validation of the sintering contact law (issue 4): LIGGGHTS runs against
the closed form of MODEL.md 6, against an independent YADE implementation, and
symmetric multi-particle outcomes.

The LIGGGHTS runner, the material data and the single-stage mass-scaling
chooser of the integration tests (tests/integration/liggghts_run.py,
materials.py, sinter_timestep.py) are reused, not copied: this package puts
that directory on sys.path.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATION = os.path.dirname(HERE)
PROJECT = os.path.dirname(VALIDATION)
INTEGRATION = os.path.join(PROJECT, "tests", "integration")
if INTEGRATION not in sys.path:
    sys.path.insert(0, INTEGRATION)
