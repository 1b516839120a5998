"""The integrator switch of the sweep.

'explicit' (default for now): fix nve/sphere with logarithmic time steps and
per-particle mass scaling (sweep/explicit.py). 'implicit': the implicit
viscous integrator of a later issue; when it lands, it gets a class with the
same interface (settings, describe(), start(session, dump_dir), advance(...))
and DEFAULT changes to 'implicit' here, in one place.
"""
from .explicit import ExplicitIntegrator, ExplicitSettings

DEFAULT = "explicit"


class IntegratorUnavailable(RuntimeError):
    pass


def make_integrator(name, **options):
    if name == "explicit":
        return ExplicitIntegrator(ExplicitSettings(**options))
    if name == "implicit":
        raise IntegratorUnavailable(
            "the implicit viscous integrator is not available yet (a later issue adds "
            "it to the plugin); use --integrator explicit")
    raise ValueError(f"unknown integrator '{name}' (explicit or implicit)")


NAMES = ("explicit", "implicit")
