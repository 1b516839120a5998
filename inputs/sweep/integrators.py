"""The integrator switch of the sweep.

'explicit' (the default for now): fix nve/sphere with logarithmic time steps
and per-particle mass scaling (sweep/explicit.py, ExplicitIntegrator).
'implicit': the plugin's implicit viscous integrator (docs/implicit.md) in the
same segment loop and box control (ImplicitIntegrator); experimental here
until its issue makes it the default, which is one line: DEFAULT below.
An integrator has: settings (eps, steps_per_segment, ...), describe(),
setup_commands() (pair style and integration fix), start(session, dump_dir)
and advance(t, state, config, contacts, laws, masses).
"""
from .explicit import (ExplicitIntegrator, ExplicitSettings, ImplicitIntegrator,
                       ImplicitSettings)

DEFAULT = "explicit"


class IntegratorUnavailable(RuntimeError):
    pass


def make_integrator(name, **options):
    if name == "explicit":
        return ExplicitIntegrator(ExplicitSettings(**options))
    if name == "implicit":
        return ImplicitIntegrator(ImplicitSettings(**options))
    raise ValueError(f"unknown integrator '{name}' (explicit or implicit)")


NAMES = ("explicit", "implicit")
