"""Green compacts: particle counts, seeds, running inputs/packing.in, checks."""
import math
import os
import subprocess
from dataclasses import dataclass, asdict

import numpy as np

from .session import launcher_command

INPUTS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def particle_counts(n_total, phi_ni, r_ni, r_al):
    """(N_Ni, N_Al) with N_Ni/N_Al = (phi_Ni/phi_Al)(r_Al/r_Ni)^3, rounded to the
    nearest whole particle; the same formula as inputs/packing.in."""
    q_ni = phi_ni * r_al ** 3
    q_al = (1.0 - phi_ni) * r_ni ** 3
    n_ni = int(math.floor(n_total * q_ni / (q_ni + q_al) + 0.5))
    return n_ni, n_total - n_ni


def _is_prime(n):
    if n < 2:
        return False
    if n % 2 == 0:
        return n == 2
    f = 3
    while f * f <= n:
        if n % f == 0:
            return False
        f += 2
    return True


def seed_primes(seed, count=5):
    """'count' distinct primes > 10000 derived from a user seed (LIGGGHTS wants
    prime seeds). Same seed, same primes."""
    if seed < 0:
        raise ValueError("seed must be >= 0")
    primes = []
    n = 10007 + 104729 * int(seed)
    while len(primes) < count:
        if _is_prime(n):
            primes.append(n)
            n += 1000      # spread them out
        n += 1
    return primes


@dataclass
class PackingSpec:
    n_particles: int = 1000
    phi_ni: float = 0.5
    r_ni: float = 0.5e-6
    r_al: float = 0.5e-6
    phi_green: float = 0.60
    seed: int = 1
    grow_steps: int = 5000
    relax_steps: int = 10000

    def counts(self):
        return particle_counts(self.n_particles, self.phi_ni, self.r_ni, self.r_al)


def make_packing(spec, data_file, build_dir, materials_file=None, timeout=None):
    """Runs inputs/packing.in on one rank (reproducible) and writes data_file.
    Returns the LIGGGHTS log path."""
    from .materials import densities_from_file
    materials_file = materials_file or os.path.join(INPUTS, "materials.in")
    rho = densities_from_file(materials_file)
    p = seed_primes(spec.seed)
    variables = dict(nParticles=spec.n_particles, phiNi=repr(spec.phi_ni),
                     rNi=repr(spec.r_ni), rAl=repr(spec.r_al), rhoNi=rho[1], rhoAl=rho[2],
                     phiGreen=repr(spec.phi_green), dataFile=os.path.abspath(data_file),
                     seedInsNi=p[0], seedInsAl=p[1], seedTplNi=p[2], seedTplAl=p[3],
                     seedDist=p[4], growSteps=spec.grow_steps, relaxSteps=spec.relax_steps)
    workdir = os.path.dirname(os.path.abspath(data_file))
    log = os.path.abspath(data_file) + ".log"
    # (not '-screen none': LIGGGHTS 3.8's insertion then writes to a NULL screen
    # and crashes, Region::reset_random)
    cmd = launcher_command(build_dir, 1) + ["-in", os.path.join(INPUTS, "packing.in"),
                                            "-log", log]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    r = subprocess.run(cmd, cwd=workdir, env=env, timeout=timeout,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0 or not os.path.exists(data_file):
        tail = open(log).read()[-3000:] if os.path.exists(log) else r.stdout[-3000:]
        raise RuntimeError(f"packing failed (exit {r.returncode}); log {log}:\n{tail}")
    return log


@dataclass
class PackingCheck:
    n_ni: int
    n_al: int
    n_ni_target: int
    n_al_target: int
    phi_ni: float            # Ni volume fraction of the solid, as packed
    phi_ni_target: float
    green_density: float     # lens-corrected solid volume / box volume
    green_density_raw: float
    phi_green_target: float
    mean_overlap: float      # mean overlap / mean diameter of the contacts
    max_overlap: float       # largest overlap / diameter of the smaller sphere
    acn: float

    def as_dict(self):
        return asdict(self)


class PackingError(RuntimeError):
    pass


def check_packing(data_file, spec, strict=True):
    """Measures a packing against its specification (see tests/analysis);
    strict: raise PackingError unless the particle counts are exact."""
    from analysis.configuration import read_data_file
    from analysis.contacts import find_contacts
    from analysis.density import relative_density, raw_relative_density
    from analysis.phases import NI, AL
    cfg = read_data_file(data_file)
    con = find_contacts(cfg)
    n_ni, n_al = spec.counts()
    if strict and (cfg.count(NI) != n_ni or cfg.count(AL) != n_al):
        raise PackingError(f"{data_file}: {cfg.count(NI)} Ni + {cfg.count(AL)} Al2O3 "
                           f"particles, {n_ni} + {n_al} requested (the insertion could not "
                           f"place them all; lower phiStart in inputs/packing.in)")
    dmin = 2 * np.minimum(cfg.radii[con.i], cfg.radii[con.j])
    dmean = 2 * cfg.radii.mean()
    return PackingCheck(
        n_ni=cfg.count(NI), n_al=cfg.count(AL), n_ni_target=n_ni, n_al_target=n_al,
        phi_ni=cfg.solid_volume_fraction(NI), phi_ni_target=spec.phi_ni,
        green_density=relative_density(cfg, con), green_density_raw=raw_relative_density(cfg),
        phi_green_target=spec.phi_green,
        mean_overlap=float(con.overlap.mean() / dmean) if con.n else 0.0,
        max_overlap=float((con.overlap / dmin).max()) if con.n else 0.0,
        acn=2.0 * con.n / cfg.n)
