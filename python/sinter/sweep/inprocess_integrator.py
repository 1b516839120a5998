"""The sweep's explicit scheme in process: the plugin's fix sinter/explicit
(plugin/explicit, doc/fix_sinter_explicit.md) does inside LIGGGHTS what
explicit_integrator.py does between 50-step runs (the logarithmic step
dt = eps t, the per-particle mass scaling from the necks predicted for the end
of each segment, the zero-mean-stress box control, the stop at a density or an
end time). Python only sets it up and analyses the snapshots it asks for at
planned times, a few per decade of time (docs/sweep.md, "The explicit scheme
in process").

Each advance() is one LIGGGHTS `run` that ends on the first segment end at or
after the next planned time: the fix keeps 50-step segments from its start,
t_{k+1} = t_k (1 + steps eps), so the step count is known in advance. The fix
stops (holds) on its own at the density or end time; a run then ends early in
physical time and the state says why (SegmentState.stopped).
"""
import math
from dataclasses import dataclass

import numpy as np

from .explicit_integrator import pair_style_line
from .integrator import SegmentPlan, STATE_EXPRESSION_FIRST, parse_state

# LIGGGHTS writes no per-segment output: the dumps and thermo of
# inputs/sintering_output.in ("every nSeg") only come at step 0; the snapshots
# are written with write_dump
NO_PERIODIC_OUTPUT = 10 ** 9

# f_explicit[k] after each run, in this order (doc/fix_sinter_explicit.md)
_FIX_WORDS = ("time", "dt", "segments", "rate", "pressure_avg", "sigma", "S_min", "S_median",
              "S_max", "stop", "rho_mass", "rho_lens")
STATE_EXPRESSION = ("$(step) $(xlo) $(ylo) $(zlo) $(lx) $(ly) $(lz) $(f_explicit[5]) $(c_pVir) "
                    "$(ke) $(v_rhoRaw) " +
                    " ".join(f"$(f_explicit[{k + 1}])" for k in range(len(_FIX_WORDS))))
STOP_REASONS = {1: "reached the stop density", 2: "reached the end time",
                3: "sintering ended (every neck past c_max)"}

# the dumps of inputs/sintering_output.in, written on demand
_CONTACT_COLUMNS = " ".join(f"c_cpl[{k}]" for k in range(1, 12))
_CONTACT_FORMAT = "%.10g %.10g %.10g %.10g %.10g %.10g %.0f %.0f %.0f %.10g %.10g"
_ATOM_FORMAT = "%d %.10g %.10g %.10g %.10g %.10g %.10g %.12g"


@dataclass
class InprocessSettings:
    eps: float = 1e-3             # dt / t
    stability: float = 0.5        # f of the mass scaling
    steps_per_segment: int = 50   # steps between two mass scalings
    box_gain: float = 1.0         # kappa of the box controller
    rate_exponent: float = 2.0 / 3.0
    start_factor: float = 0.02    # t0 = start_factor * (fastest neck doubling time)
    # lightest scaled mass / heaviest: none, the fix's stability guard raises
    # the masses of a contact that outgrows the plan (docs/sweep.md)
    mass_contrast: float = 0.0
    snapshots_per_decade: int = 4  # planned analysis times t = 10^(k / n) s
    steps_per_run: int = NO_PERIODIC_OUTPUT   # nSeg of inputs/sintering_output.in

    def pair_keywords(self):
        return (f"explicitScheme on explicitEps {self.eps:.10g} "
                f"explicitStability {self.stability:.10g} "
                f"explicitSegmentSteps {int(self.steps_per_segment)} "
                f"explicitBoxGain {self.box_gain:.10g} "
                f"explicitMassContrast {self.mass_contrast:.10g} "
                f"explicitRateExponent {self.rate_exponent:.10g}")


def next_planned_time(t, per_decade):
    """The first time 10^(k / per_decade) s clearly after t."""
    k = math.floor(per_decade * math.log10(t) + 1e-9) + 1
    return 10.0 ** (k / per_decade)


def segments_until(t, target, growth):
    """Segments of the fix from t (t <- t growth each) to the first segment
    end at or after target; at least 1."""
    n = 0
    while t < target * (1.0 - 1e-12):
        t *= growth
        n += 1
    return max(n, 1)


class InprocessIntegrator:
    """The explicit scheme of the sweep in one fix (see module docstring)."""
    name = "inprocess"

    def __init__(self, settings=None):
        self.settings = settings or InprocessSettings()
        self.t_end = None
        self.rho_stop = None
        self.stop_measure = "rho"

    def describe(self):
        s = self.settings
        return (f"explicit in process (fix sinter/explicit), dt = {s.eps:g} t, per-particle "
                f"mass scaling with stability margin f = {s.stability:g}, "
                f"{s.steps_per_segment} steps per segment, box gain {s.box_gain:g}, "
                f"{s.snapshots_per_decade} snapshots per decade")

    def setup_commands(self, pair_keywords=""):
        return [pair_style_line(pair_keywords, self.settings.pair_keywords()), "pair_coeff * *"]

    def set_stop(self, t_end, rho_stop, measure):
        """The run's own ends, for the fix (the run loop checks them too)."""
        self.t_end, self.rho_stop, self.stop_measure = t_end, rho_stop, measure

    def start(self, session, dump_dir):
        self.session = session
        self.dump_dir = dump_dir
        self.started = False
        self.fix_time, self.fix_segments = None, 0
        self.resumed_from = None
        session.send("run 0 post no")
        return parse_state(session.sync(STATE_EXPRESSION_FIRST), dump_dir)[0]

    def _commands(self, t, state):
        s = self.settings
        cmds = []
        if not self.started:
            cmds.append(f"fix_modify explicit startTime {t:.17g}")
            if self.t_end:
                cmds.append(f"fix_modify explicit endTime {self.t_end:.17g}")
            if self.rho_stop:
                measure = "mass" if self.stop_measure == "rho_mass" else "lens"
                cmds.append(f"fix_modify explicit stopDensity {self.rho_stop:.17g} {measure}")
            # a run of no steps in which the fix plans its first segment (dt,
            # masses), so that the pair style's stability guard checks the
            # first real run with them
            cmds.append("run 0 post no")
            self.started = True
        target = next_planned_time(t, s.snapshots_per_decade)
        if self.t_end:
            target = min(target, self.t_end)
        nseg = segments_until(t, target, 1.0 + s.steps_per_segment * s.eps)
        steps = nseg * s.steps_per_segment
        step = state.step + steps
        d = self.dump_dir
        cmds += [f"run {steps} post no",
                 f"write_dump all local {d}/contacts.{step}.dump {_CONTACT_COLUMNS} "
                 f"modify format \"{_CONTACT_FORMAT}\"",
                 f"write_dump all custom {d}/atoms.{step}.dump id x y z vx vy vz radius "
                 f"modify format \"{_ATOM_FORMAT}\" sort id"]
        return cmds

    def checkpoint_state(self):
        """The driver's state between runs (sweep/checkpoint.py). The scheme's
        own state (schedule, time, dt, segment counters, box controller, stop
        flag, S_i by atom tag) is the fix's global state in the restart file
        (doc/fix_sinter_explicit.md, "Restart"); kept here: whether the
        schedule was sent, and the fix's time and segment count, against
        which resume() checks what the fix restored."""
        return dict(started=self.started, time=self.fix_time, segments=self.fix_segments)

    def resume(self, session, dump_dir, saved):
        """Instead of start() after read_restart (the set-up repeats the
        pair_style line, which re-creates the fix). Nothing runs here: the
        fix restores its state at the init of the next run, the first
        advance(), which then checks it (no `run 0` first: its setup would
        solve the radii of massConservation once more, which moves them by
        rounding). The schedule (startTime, endTime, stopDensity) is in the
        restored state and is not sent again."""
        self.session = session
        self.dump_dir = dump_dir
        self.started = saved["started"]
        self.fix_time, self.fix_segments = saved["time"], saved["segments"]
        self.resumed_from = (saved["time"], saved["segments"]) if self.started else None

    def advance(self, t, state, config, contacts, laws, masses):
        """One run to the next planned time; returns (state, plan, None)."""
        self.session.send(self._commands(t, state))
        new_state, rest = parse_state(self.session.sync(STATE_EXPRESSION), self.dump_dir)
        fix = dict(zip(_FIX_WORDS, rest))
        new_state.time = fix["time"]
        segments = int(round(fix["segments"]))
        if self.resumed_from is not None:
            # the fix continued the checkpoint's schedule: it counted this
            # run's segments on top of the restored ones (fewer if it stopped
            # in this run) and its time went on
            t0, seg0 = self.resumed_from
            self.resumed_from = None
            expected = seg0 + (new_state.step - state.step) // self.settings.steps_per_segment
            held = int(round(fix["stop"])) != 0
            counted = seg0 < segments <= expected if held else segments == expected
            if not counted or not fix["time"] > t0:
                raise RuntimeError(
                    f"fix explicit after read_restart: {segments} segments and t = "
                    f"{fix['time']!r} s after the first resumed run, expected {expected} "
                    f"segments after t = {t0!r} s (is the restart file's state of the fix "
                    f"missing?)")
        self.fix_time, self.fix_segments = fix["time"], segments
        stop = int(round(fix["stop"]))
        new_state.stopped = STOP_REASONS.get(stop)
        plan = SegmentPlan(dt=fix["dt"], steps=new_state.step - state.step,
                           scaling=np.array([fix["S_min"], fix["S_median"], fix["S_max"]]),
                           rate=fix["rate"], rate_change=0.0)
        return new_state, plan, None
