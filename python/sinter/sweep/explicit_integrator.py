"""The explicit integrator of the sweep: LIGGGHTS' fix nve/sphere, driven in
short segments with a logarithmic time step, per-particle mass scaling and a
stress-controlled periodic box.

Why (docs/sweep.md, "Time integration"). With literature data the diffusion
parameters of Ni and Al2O3 differ by 1e4-1e6 at one temperature, so a single
mass-scaling factor S is either far too large for the fast phase (its motion
becomes inertial) or forces a time step 1e4-1e6 times too small for the slow
one. Instead, in every segment:

  dt   = eps * t                      (t: physical time at the segment start)
  S_i  = max( dt D_i / (f m_i),  dt^2 K_i / (2 f^2 m_i) )

with D_i the sum of the normal and tangential viscosities of particle i's
contacts, K_i the sum of the elastic stiffnesses 2 E* a_cap of its contacts
past the end of sintering, m_i its real mass and f < 1 a stability margin;
D_i and K_i are taken for the necks predicted at the end of the segment
(contact_mechanics, horizon), since a young neck stiffens quickly. New
contacts are not known in advance: a light (fast-phase) particle that runs
into a slow-phase neighbour is stopped by a neck whose viscosity grows as xi^2,
which can exceed what its own necks required; no scaled mass is therefore
allowed below a fraction 'mass_contrast' of the heaviest (mass_scaling).
Every particle then relaxes viscously in S_i m_i / D_i = dt / f, a fixed
small fraction of the physical time, whatever its phase: the lag behind the
inertia-free (quasi-static) motion is of order eps / f for every particle, and
explicit stability holds because the largest eigenvalue of M^-1 C is at most
max_i 2 D_i / (S_i m_i) = 2 f / dt (Gershgorin). This is dynamic relaxation
with per-node fictitious masses. The inertial error is measured by halving eps
(which halves every S_i and dt): docs/sweep.md gives the numbers.

The box follows the stress (sweep/box_control.py).
"""
import os
from dataclasses import dataclass

import numpy as np

from .box_control import BoxController
from .integrator import (SegmentPlan, STATE_EXPRESSION, STATE_EXPRESSION_FIRST, parse_state)
from .mechanics import affine_bulk_response, contact_mechanics, sintering_stress


@dataclass
class ExplicitSettings:
    eps: float = 1e-3            # dt / t
    stability: float = 0.5       # f: dt = f * (smallest S_i m_i / D_i)
    steps_per_segment: int = 50  # t grows by about eps * steps per segment
    box_gain: float = 1.0        # kappa of the box controller
    rate_exponent: float = 2.0 / 3.0  # feed-forward c ~ t^-exponent
    start_factor: float = 0.02   # t0 = start_factor * (fastest neck doubling time)
    # lightest scaled mass / heaviest (see mass_scaling); the driver keeps this
    # floor: it has no in-step stability guard (the in-process fix does)
    mass_contrast: float = 0.01

    @property
    def steps_per_run(self):
        return self.steps_per_segment



def mass_scaling(dt, masses, types, mech, stability, contrast=0.01):
    """Per-particle factors S_i >= 1 (see the module docstring).

    contrast: no scaled mass below contrast * the largest one. A light particle
    that runs into a neighbour through a new slow (alumina-like) neck would be
    stopped by a viscosity that grows as xi^2 (and the tangential one as xi)
    faster than its own necks allow for; keeping every mass within a factor
    1/contrast of the heaviest keeps such collisions stable (docs/sweep.md).
    Particles without contacts get the largest factor of their phase."""
    f = stability
    S = np.maximum(dt * mech.damping / (f * masses),
                   dt * dt * mech.elastic / (2.0 * f * f * masses))
    free = S <= 0
    S = np.maximum(S, 1.0)     # never lighter than the real particle
    if free.any():
        for t in np.unique(types):
            sel = types == t
            ref = S[sel & ~free]
            fill = ref.max() if ref.size else (S[~free].max() if (~free).any() else 1.0)
            S[sel & free] = fill
    M = S * masses
    S = np.maximum(S, contrast * M.max() / masses)
    return S



def plan_segment(t, config, contacts, laws, masses, pressure, box, settings, volume):
    """Everything the next segment needs, from the state at time t.
    box: the BoxController (updated here)."""
    mech = contact_mechanics(config, contacts, laws)
    dt = settings.eps * t
    seg_time = dt * settings.steps_per_segment
    predicted = contact_mechanics(config, contacts, laws, horizon=seg_time)
    S = mass_scaling(dt, masses, config.types, predicted, settings.stability,
                     settings.mass_contrast)
    B, K = affine_bulk_response(contacts, mech, volume)
    old_rate = box.rate
    sigma = sintering_stress(config, contacts, laws, mech, volume)
    new_rate = box.update(pressure, B, K, seg_time, t, t + seg_time, sigma)
    return SegmentPlan(dt=dt, steps=settings.steps_per_segment, scaling=S,
                       rate=new_rate, rate_change=new_rate - old_rate), mech


def write_atomfile(path, ids, values):
    """A LAMMPS 'variable atomfile' file: count, then 'id value' lines."""
    with open(path, "w") as f:
        f.write(f"# per-atom values\n{len(ids)}\n")
        for i, v in zip(ids, values):
            f.write(f"{int(i)} {v:.10e}\n")


def segment_commands(k, plan, t, step, box_lo, box_len, mass_file, density_file,
                     momentum_file=None, unfix_box=None):
    """LIGGGHTS commands of one segment (after the state at 'step', time t).
    mass_file, density_file: per-atom scaled masses and densities (S_i m_i,
    S_i rho_i).

    momentum_file: per-atom min(1, S_old / S_new); the velocities are scaled by
    it so that a growing mass scaling keeps each particle's momentum (keeping
    the velocity instead would pump energy into weakly damped elastic modes
    every time S grows); a falling one keeps the velocity.

    unfix_box: whether the last segment's fix deform exists (default: k > 0;
    not in the first segment after read_restart, sweep/checkpoint.py)."""
    if unfix_box is None:
        unfix_box = k > 0
    cmds = []
    if momentum_file:
        cmds += [f"variable pS{k} atomfile {momentum_file}"]
        cmds += [f"variable pS{k}{a} atom v{a}*v_pS{k}" for a in "xyz"]
        cmds += [f"velocity all set v_pS{k}x v_pS{k}y v_pS{k}z"]
        cmds += [f"variable pS{k}{a} delete" for a in "xyz"] + [f"variable pS{k} delete"]
    # The scaled mass and, scaled alike, the density: the true volume
    # m_i / rho_i, from which massConservation grows the radius, must not
    # change. 'density' also sets the mass (from the current sphere), so
    # 'mass' comes after it. The 'mass 1.0' before 'density': LIGGGHTS 3.8
    # checks the value of a keyword before reading it from a variable, and
    # for 'density' that value is left unset (the run fails at random,
    # set.cpp); a number before it sets it on every rank. One atomfile
    # variable at a time, in the slot the next one takes: LIGGGHTS 3.8 keeps
    # the freed file reader's pointer in the slots remove() vacates
    # (variable.cpp), and a later atom variable there frees it again.
    if mass_file:
        cmds += [f"variable dS{k} atomfile {density_file}",
                 f"set group all mass 1.0 density v_dS{k}",
                 f"variable dS{k} delete",
                 f"variable mS{k} atomfile {mass_file}",
                 f"set group all mass v_mS{k}",
                 f"variable mS{k} delete"]
    cmds += [f"timestep {plan.dt:.10e}"]
    if plan.rate_change != 0.0:
        # the change of c as an affine velocity field (kick_setup_commands)
        for ax, x in enumerate("xyz"):
            lo = box_lo[ax]
            hi = box_lo[ax] + box_len[ax]
            c = 0.5 * (lo + hi)
            vlo = -plan.rate_change * (lo - c)
            vhi = -plan.rate_change * (hi - c)
            cmds += [f"variable kLo{x} equal {lo:.10e}", f"variable kHi{x} equal {hi:.10e}",
                     f"variable kVlo{x} equal {vlo:.10e}", f"variable kVhi{x} equal {vhi:.10e}"]
        cmds.append("velocity all set v_kCx v_kCy v_kCz sum yes units box")
    cmds += ["velocity all zero linear",
             "unfix boxRate" if unfix_box else "",
             f"fix boxRate all deform 1 x trate {-plan.rate:.10e} y trate {-plan.rate:.10e} "
             f"z trate {-plan.rate:.10e} remap v",
             f"variable tPhys equal {t:.10e}+(step-{step})*{plan.dt:.10e}",
             f"run {plan.steps} post no"]
    return [c for c in cmds if c]


def kick_setup_commands():
    """The atom-style variables of the affine kick of a segment whose rate
    changes (segment_commands sets their parameters, once per run, before
    any atomfile variable: LIGGGHTS 3.8 can free a deleted atomfile
    variable's reader again through a new atom variable in its slot).

    The arithmetic is that of 'velocity ramp' (v += v_lo + (x - lo) /
    (hi - lo) (v_hi - v_lo)), but of the position wrapped into the box as
    LIGGGHTS' periodic remap would put it: a sphere that left the box since
    the last neighbour build is still outside it when the kick is given,
    unless write_restart (which remaps every atom) has just run. 'ramp'
    clamps such a sphere to the edge's velocity, so that a checkpoint would
    change its kick; x - lx (times 1 or 0) is the remap's own x -= prd, and
    the kick is the same, bit for bit, with and without a checkpoint
    (sweep/checkpoint.py)."""
    cmds = []
    for x in "xyz":
        cmds += [f"variable {v}{x} equal 0.0" for v in ("kLo", "kHi", "kVlo", "kVhi")]
        wrapped = f"({x}-l{x}*({x}>={x}hi)+l{x}*({x}<{x}lo))"
        cmds.append(f"variable kC{x} atom v_kVlo{x}+(({wrapped}-v_kLo{x})/(v_kHi{x}-v_kLo{x}))"
                    f"*(v_kVhi{x}-v_kVlo{x})")
    return cmds


# the law as in the plugin's defaults (the MUSEN law), written out; the
# implicit integrator adds its keywords
PAIR_STYLE = ("pair_style gran model sintering tangential sintering neckMemory on "
              "tangentialRotation off")


def pair_style_line(*keywords):
    """PAIR_STYLE followed by the non-empty keyword groups."""
    return " ".join([PAIR_STYLE] + [k for k in keywords if k])


class ExplicitIntegrator:
    """Drives one LIGGGHTS session segment by segment (see module docstring)."""
    name = "explicit"

    def __init__(self, settings=None):
        self.settings = settings or ExplicitSettings()

    def describe(self):
        s = self.settings
        return (f"explicit (fix nve/sphere), dt = {s.eps:g} t, per-particle mass scaling "
                f"with stability margin f = {s.stability:g}, {s.steps_per_segment} steps "
                f"per segment, box gain {s.box_gain:g}")

    def setup_commands(self, pair_keywords=""):
        """Pair style (with the model's pair_keywords) and integration, between
        sintering.in and sintering_output.in."""
        return [pair_style_line(pair_keywords), "pair_coeff * *", "fix integ all nve/sphere"]

    def start(self, session, dump_dir):
        """After the set-up: the initial contacts (step 0) and state."""
        self.session = session
        self.dump_dir = dump_dir
        self.k = 0
        self.box = BoxController(self.settings.box_gain, self.settings.rate_exponent)
        self.scaling = None
        self.box_fix = False
        session.send(kick_setup_commands())
        session.send("run 0 post no")
        return parse_state(session.sync(STATE_EXPRESSION_FIRST), dump_dir)[0]

    def checkpoint_state(self):
        """The driver's state between segments (sweep/checkpoint.py): the
        segment count, the box controller and the last mass scaling (the
        momentum rule of the next segment needs it)."""
        return dict(k=self.k, box=self.box.state(),
                    scaling=None if self.scaling is None else self.scaling.tolist())

    def resume(self, session, dump_dir, saved):
        """Instead of start() after read_restart: the state of checkpoint_state().
        Nothing runs here: the next segment's commands are those an
        uninterrupted run sends, except that no fix deform exists yet."""
        self.session = session
        self.dump_dir = dump_dir
        self.k = saved["k"]
        self.box = BoxController(self.settings.box_gain, self.settings.rate_exponent)
        self.box.restore(saved["box"])
        self.scaling = None if saved["scaling"] is None else np.array(saved["scaling"])
        self.box_fix = False
        session.send(kick_setup_commands())

    def advance(self, t, state, config, contacts, laws, masses):
        """Runs one segment from (t, state); returns (new state, plan, mech)."""
        plan, mech = plan_segment(t, config, contacts, laws, masses, state.pressure_avg,
                                  self.box, self.settings, state.volume)
        mass_file = os.path.join(self.dump_dir, "mass.atomfile")
        write_atomfile(mass_file, config.ids, plan.scaling * masses)
        density_file = os.path.join(self.dump_dir, "density.atomfile")
        write_atomfile(density_file, config.ids, plan.scaling * config.densities)
        momentum_file = None
        if self.scaling is not None:
            momentum_file = os.path.join(self.dump_dir, "momentum.atomfile")
            # keep the momentum when S grows; never speed a particle up when S
            # drops (a particle that was heavy would leave at a huge velocity)
            write_atomfile(momentum_file, config.ids,
                           np.minimum(1.0, self.scaling / plan.scaling))
        self.session.send(segment_commands(self.k, plan, t, state.step, state.box_lo,
                                           state.box_len, mass_file, density_file,
                                           momentum_file, unfix_box=self.box_fix))
        self.box_fix = True
        self.scaling = plan.scaling
        new_state = parse_state(self.session.sync(STATE_EXPRESSION), self.dump_dir)[0]
        self.k += 1
        return new_state, plan, mech
