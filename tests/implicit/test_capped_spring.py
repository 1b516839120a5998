"""A capped neck (capLaw elastic) in the implicit integrator: two Ni spheres,
real masses, compressed 20 % beyond the cap overlap xi_max, fixed steps of
1e-6 s, 500 times the neck's own relaxation time eta_n / k (docs/implicit.md,
"The scheme": the spring is implicit in the position).

The step linearises the spring force about the start of the step, v_k
included:

    (m*/dt + eta + dt k) (w_{k+1} - w_k) = -k e_k - eta w_k - dt k w_k,
    e_{k+1} = e_k + dt w_{k+1}

(e = xi - xi_max, w = de/dt, m* the reduced mass), so the elongation decays
as backward Euler, e_{k+1} / e_k -> eta / (eta + dt k) = 0.002. LIGGGHTS' h(t)
is compared with this recurrence replayed in Python. Without the last term
of the right-hand side the step is e_{k+1} = e_k - e_{k-1} for dt k >> eta:
an oscillation of period six steps that does not decay (it held the sweep's
late, flat stage at its minimum step: the necks next to the capped ones
were shaken at the overlap floor); the test then fails at the replay and at
the decay.

    test_capped_spring.py
"""

import numpy as np

from sinter import law, testing

R = 1.0e-6
DENSITY = 8900.0
E, NU = 2e11, 0.31
GAMMA = 2.0
DELTA = 1e-23
CMAX = 0.026
DT = 1e-6
STEPS = 12

R_STAR = law.effective_radius(R, R)
M_EFF = 0.5 * law.sphere_mass(R, DENSITY)
XI_MAX = CMAX * 2 * R_STAR
H0 = 1.2 * XI_MAX

BOX = """region          box block -2e-6 4e-6 -2e-6 2e-6 -2e-6 2e-6 units box
create_box      1 box
"""
TEMPLATE = """{properties}
pair_style gran model sintering tangential sintering {keywords}
pair_coeff * *
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {x2} 0 0 units box
set atom * diameter {d} density {rho}
variable h equal {d}-sqrt((x[2]-x[1])^2+(y[2]-y[1])^2+(z[2]-z[1])^2)
timestep {dt}
fix out all print 1 "$(step) ${{h}}" file h.txt screen no title "# step h"
run {steps}
"""


def lammps_input():
    def pair(name, value):
        return "fix p%s all property/global %s peratomtypepair 1 %s" % (name, name, testing.fmt(value))

    props = [pair("surfaceEnergy", GAMMA), pair("tangentialViscosity", 0.01),
             pair("maxOverlapFactor", CMAX), pair("diffusionParameter", DELTA),
             "fix pE all property/global youngsModulus peratomtype %s" % testing.fmt(E),
             "fix pNu all property/global poissonsRatio peratomtype %s" % testing.fmt(NU)]
    keywords = ("capLaw elastic directDiffusion on "
                + testing.implicit_keywords(tol=1e-13, maxit=200, adaptive=False))
    return (testing.header("f f f") + BOX + testing.neighbor_lines("1e-7")
            + TEMPLATE.format(properties="\n".join(props), keywords=keywords,
                              x2=testing.fmt(2 * R - H0), d=testing.fmt(2 * R),
                              rho=testing.fmt(DENSITY), dt=testing.fmt(DT), steps=STEPS))


def replay(consistent=True):
    """e_k of the linearly implicit step (module docstring)."""
    a2 = law.cap_neck_radius_sq(CMAX, R_STAR)
    k = law.capped_stiffness(law.effective_modulus(E, NU, E, NU), a2)
    eta = law.normal_viscosity(a2, DELTA)
    e, w = H0 - XI_MAX, 0.0
    out = [e]
    for _ in range(STEPS):
        rhs = -k * e - eta * w - (DT * k * w if consistent else 0.0)
        w += rhs / (M_EFF / DT + eta + DT * k)
        e += DT * w
        out.append(e)
    return np.array(out), eta / (eta + DT * k)


def main():
    checks = testing.Checks("implicit: capped neck, spring linearised about v_k")
    directory = testing.workdir("implicit_capped_spring")
    testing.run(lammps_input(), directory, "capped", timeout=60)
    data = np.atleast_2d(testing.read_table(directory + "/h.txt"))
    steps, h = data[:, 0].astype(int), data[:, 1]
    e = h - XI_MAX
    ref, ratio = replay()
    e0 = H0 - XI_MAX
    checks.check(len(steps) == STEPS and steps[0] == 1 and steps[-1] == STEPS, "every step written",
                 "%d rows" % len(steps))
    dev = np.max(np.abs(e - ref[steps])) / e0
    checks.below(dev, 1e-6, "LIGGGHTS vs the recurrence with the v_k term, max |de| / e0")
    stale, _ = replay(consistent=False)
    checks.above(np.max(np.abs(e - stale[steps])) / e0, 0.1,
                 "the recurrence without the v_k term is far off (it oscillates), max |de| / e0")
    checks.close(e[0] / e0, ratio, "first step: e1/e0 = eta / (eta + dt k) (m*/dt aside)", rel=0.01)
    checks.below(np.max(np.abs(e[steps >= 3])) / e0, 1e-6, "decayed after three steps, max |e| / e0")
    checks.check(bool(np.all(e[:4] >= 0)), "monotone: no overshoot below xi_max",
                 " ".join("%.3g" % (x / e0) for x in e[:5]))
    checks.finish()


if __name__ == "__main__":
    main()
