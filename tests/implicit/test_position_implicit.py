"""The forces that the implicit step makes implicit in the position
(docs/implicit.md, "Springs and the turn of the forces"), each linearised
about the start of the step, velocities included.

usage: test_position_implicit.py capped_spring|loaded_chain

  capped_spring  a capped neck (capLaw elastic): two Ni spheres, real masses,
                 compressed 20 % beyond the cap overlap xi_max, fixed steps of
                 1e-6 s, 500 times the neck's relaxation time eta_n / k. The
                 step is
                     (m*/dt + eta + dt k) (w_{k+1} - w_k) = -k e_k - eta w_k - dt k w_k,
                     e_{k+1} = e_k + dt w_{k+1}
                 (e = xi - xi_max, w = de/dt), a backward Euler decay
                 e_{k+1} / e_k -> eta / (eta + dt k) = 0.002; LIGGGHTS' h(t)
                 against this recurrence replayed in Python. Without the
                 last term of the right-hand side the step is
                 e_{k+1} = e_k - e_{k-1} for dt k >> eta: an oscillation of
                 period six steps that does not decay (it held the sweep's
                 late stage at its minimum step); the test then fails.
  loaded_chain   the turn of an attractive normal force with the line of
                 centres: two Ni spheres that form a periodic chain along x
                 (each touches the other and its image, box 2 (2r - h0)), so
                 both necks pull with F_s and cannot approach; sphere 2 is
                 moved across the chain by 1e-3 h0. The chain's transverse
                 stiffness 2 F_s / d against the tangential dashpots 2 eta_t
                 makes an explicit turn unstable beyond dt ~ eta_t d / F_s
                 (1e-5 s); with steps of 1e-3 s the offset must decay
                 monotonically, by eta_t / (eta_t + dt F_s / d) per step
                 (without the turn in the step it grows by about -230 per
                 step and the run fails).

    test_position_implicit.py capped_spring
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

# two spheres of radius R, the second at (x2, y2, 0); every step prints the
# columns `record` (LIGGGHTS variables defined in `variables`) into out.txt
TWO_SPHERES = """{box}{properties}
pair_style gran model sintering tangential sintering {keywords}
pair_coeff * *
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {x2} {y2} 0 units box
set atom * diameter {d} density {rho}
{variables}
timestep {dt}
fix out all print 1 "$(step) {record}" file out.txt screen no title "# step {record}"
run {steps}
"""


def two_sphere_input(boundary, box, cmax, keywords, x2, y2, variables, record, dt, steps):
    """The input of TWO_SPHERES: one atom type, the direct route (GAMMA,
    DELTA, eta_t 0.01, c_max cmax), E and NU for a capped neck."""
    properties = testing.direct_property_lines([[GAMMA]], [[DELTA]], eta_t=0.01, cmax=cmax)
    properties += "\n".join("fix p%s all property/global %s peratomtype %s"
                             % (name, name, testing.fmt(value))
                             for name, value in (("youngsModulus", E), ("poissonsRatio", NU)))
    keywords = " ".join([testing.route_keywords("direct"), keywords,
                         testing.implicit_keywords(tol=1e-13, maxit=200, adaptive=False)])
    return (testing.header(boundary) + testing.neighbor_lines("1e-7")
            + TWO_SPHERES.format(box=box, properties=properties, keywords=keywords,
                                 x2=testing.fmt(x2), y2=testing.fmt(y2), d=testing.fmt(2 * R),
                                 rho=testing.fmt(DENSITY), variables=variables,
                                 record=" ".join("${%s}" % v for v in record), dt=testing.fmt(dt),
                                 steps=steps))


def run_two_spheres(name, text):
    directory = testing.workdir("implicit_" + name)
    testing.run(text, directory, name, timeout=60)
    data = np.atleast_2d(testing.read_table(directory + "/out.txt"))
    return data[:, 0].astype(int), data[:, 1:]


def capped_input():
    box = ("region          box block -2e-6 4e-6 -2e-6 2e-6 -2e-6 2e-6 units box\n"
           "create_box      1 box\n")
    h = "variable h equal %s-sqrt((x[2]-x[1])^2+(y[2]-y[1])^2+(z[2]-z[1])^2)" % testing.fmt(2 * R)
    return two_sphere_input("f f f", box, CMAX, "capLaw elastic", 2 * R - H0, 0.0, h, ["h"], DT,
                            STEPS)


def capped_replay(consistent=True):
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


def capped_spring(checks):
    steps, columns = run_two_spheres("capped_spring", capped_input())
    h = columns[:, 0]
    e = h - XI_MAX
    ref, ratio = capped_replay()
    e0 = H0 - XI_MAX
    checks.check(len(steps) == STEPS and steps[0] == 1 and steps[-1] == STEPS, "every step written",
                 "%d rows" % len(steps))
    dev = np.max(np.abs(e - ref[steps])) / e0
    checks.below(dev, 1e-6, "LIGGGHTS vs the recurrence with the v_k term, max |de| / e0")
    stale, _ = capped_replay(consistent=False)
    checks.above(np.max(np.abs(e - stale[steps])) / e0, 0.1,
                 "the recurrence without the v_k term is far off (it oscillates), max |de| / e0")
    checks.close(e[0] / e0, ratio, "first step: e1/e0 = eta / (eta + dt k) (m*/dt aside)", rel=0.01)
    checks.below(np.max(np.abs(e[steps >= 3])) / e0, 1e-6, "decayed after three steps, max |e| / e0")
    checks.check(bool(np.all(e[:4] >= 0)), "monotone: no overshoot below xi_max",
                 " ".join("%.3g" % (x / e0) for x in e[:5]))


CHAIN_H0 = 0.02 * R
CHAIN_OFFSET = 1e-3 * CHAIN_H0
CHAIN_DT = 1e-3
CHAIN_STEPS = 8
def chain_input():
    half = 2 * R - CHAIN_H0  # centre distance; the box holds two of them
    box = ("region          box block 0 %s -4e-6 4e-6 -4e-6 4e-6 units box\ncreate_box      1 box\n"
           % testing.fmt(2 * half))
    variables = "variable u equal y[2]-y[1]\nvariable gap equal x[2]-x[1]"
    return two_sphere_input("p p p", box, 0.0, "", half, CHAIN_OFFSET, variables, ["u", "gap"],
                            CHAIN_DT, CHAIN_STEPS)


def loaded_chain(checks):
    steps, columns = run_two_spheres("loaded_chain", chain_input())
    u, gap = columns[:, 0], columns[:, 1]
    r_star = law.effective_radius(R, R)
    force = law.driving_force(r_star, GAMMA)
    eta_t = law.tangential_viscosity(4.0 * r_star * CHAIN_H0, r_star, 0.01, DELTA)
    ratio = eta_t / (eta_t + CHAIN_DT * force / (2 * R - CHAIN_H0))
    checks.check(len(steps) == CHAIN_STEPS and steps[-1] == CHAIN_STEPS, "every step written",
                 "%d rows" % len(steps))
    checks.close(u[0] / CHAIN_OFFSET, ratio, "first step: u1/u0 = eta_t / (eta_t + dt F_s/d)",
                 rel=0.05)
    checks.check(bool(np.all(u >= 0) and np.all(np.diff(u) <= 0)), "monotone decay, no overshoot",
                 " ".join("%.3g" % (x / CHAIN_OFFSET) for x in u[:4]))
    checks.below(np.max(np.abs(u[steps >= 3])) / CHAIN_OFFSET, 1e-5,
                 "decayed after three steps, max |u| / u0")
    checks.below(np.max(np.abs(gap - (2 * R - CHAIN_H0))) / CHAIN_H0, 1e-6,
                 "the chain holds (both necks pull, no approach), max |gap - d0| / h0")


def main():
    testing.run_named_case({"capped_spring": capped_spring, "loaded_chain": loaded_chain},
                           "implicit, position-implicit forces", __doc__)


if __name__ == "__main__":
    main()
