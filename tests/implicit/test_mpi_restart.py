"""A free two-phase cluster (about 200 spheres, Ni and Al2O3 literature data,
Arrhenius route, 1200 C) under the implicit integrator with the adaptive step:

1. 1 vs 2 MPI ranks agree to rounding: the same displacements and the same
   physical time after 60 steps (CG tolerance 1e-13), read_data with ids.
2. Restart continues exactly: 30 steps, write_restart, read_restart in a new
   run, 30 steps == 60 steps in one go (displacements, physical time, step
   size). Once with pair_style re-issued after read_restart (with its
   keywords), once without (the model and the implicit options then come
   from the restart file).
"""

import math

import numpy as np

import implicit_support as s

T = 1473.0
# type 1 Ni, type 2 Al2O3; mixed contact: alumina diffusion data, gamma 1.1
GAMMA = "2.0 1.1 1.1 1.0"
DB = "3.5e-15 1.3e-8 1.3e-8 1.3e-8"
Q = "115e3 475e3 475e3 475e3"
OMEGA = "1.09e-29 8.47e-30 8.47e-30 8.47e-30"

HEAD = """atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
processors      * * *
"""
PROPS = """neighbor        2e-7 bin
neigh_modify    delay 0
fix pG all property/global surfaceEnergy peratomtypepair 2 {gamma}
fix pB all property/global boundaryDiffusivity peratomtypepair 2 {db}
fix pQ all property/global activationEnergy peratomtypepair 2 {q}
fix pO all property/global atomicVolume peratomtypepair 2 {omega}
fix pE all property/global tangentialViscosity peratomtypepair 2 0.01 0.01 0.01 0.01
fix pC all property/global maxOverlapFactor peratomtypepair 2 0 0 0 0
fix pT all property/global sinteringTemperature scalar {temp}
""".format(gamma=GAMMA, db=DB, q=Q, omega=OMEGA, temp=T)
PAIR = "pair_style gran model sintering tangential sintering {kw}\npair_coeff * *\n"
OUT = """variable tf equal f_implicit[4]
variable dtn equal f_implicit[3]
thermo_style custom step time f_implicit[1] f_implicit[2] f_implicit[3] f_implicit[4]
thermo_modify format float %.15g
thermo 10
dump dd all custom {every} {dump} id x y z vx vy vz
dump_modify dd sort id format "%d %.17g %.17g %.17g %.17g %.17g %.17g"
fix tp all print 10 "${{tf}} ${{dtn}}" file {times} screen no
"""


def frame(path, step):
    frames = s.read_dump(path)
    header, data = frames[step]
    cols = [header.index(c) for c in ("x", "y", "z")]
    return data[:, cols]


def main():
    d = s.workdir("mpi_restart")
    ratio = (0.4 / 0.6) * 0.8 ** 3
    x, r, t = s.cluster(200, seed=11, number_fraction1=ratio / (1 + ratio))
    s.write_data(d + "/c.data", x, r, t, 2, 10e-6)
    kw = s.implicit_keywords(tol=1e-13, maxit=5000, adaptive=True, change=0.01, floor=0.01)
    start = HEAD + "read_data c.data\n" + PROPS + PAIR.format(kw=kw) + \
        "set type 1 density 8900\nset type 2 density 3950\ntimestep 1e-7\n"
    x0 = x  # read_data order == id order

    # 1. ranks
    for np_ranks in (1, 2):
        s.run(start + OUT.format(every=60, dump="np%d.txt" % np_ranks, times="t%d.txt" % np_ranks)
              + "run 60\n", d, "np%d" % np_ranks, np_ranks=np_ranks, timeout=120)
    a, b = frame(d + "/np1.txt", 60), frame(d + "/np2.txt", 60)
    disp = np.abs(a - x0).max()
    rank_diff = np.abs(a - b).max() / disp
    ta, tb = s.read_table(d + "/t1.txt"), s.read_table(d + "/t2.txt")
    rank_time = abs(ta[-1, 0] - tb[-1, 0]) / ta[-1, 0]
    checks = [("np1 vs np2: max |dx| / max displacement = %.1e <= 1e-6 (displacement %.2e m)"
               % (rank_diff, disp), rank_diff <= 1e-6),
              ("np1 vs np2: physical time %.9g s vs %.9g s (rel. %.1e <= 1e-8)"
               % (ta[-1, 0], tb[-1, 0], rank_time), rank_time <= 1e-8)]

    # 2. restart
    s.run(start + OUT.format(every=30, dump="first.txt", times="tfirst.txt") + "run 30\n"
          "write_restart half.restart\n", d, "first_half", timeout=120)
    for variant, pair in (("reissued", PAIR.format(kw=kw)), ("from_file", "")):
        out = OUT.format(every=30, dump="second_%s.txt" % variant, times="tsecond_%s.txt" % variant)
        if not pair:
            # the fix exists only from the first init on (docs/implicit.md): no
            # f_implicit in thermo_style before the run; fix print is fine
            out = out.replace("thermo_style custom step time f_implicit[1] f_implicit[2] f_implicit[3] "
                              "f_implicit[4]", "thermo_style custom step time")
        text = HEAD + "read_restart half.restart\n" + PROPS + pair + out + "run 30\n"
        s.run(text, d, "second_" + variant, timeout=120)
        c = frame(d + "/second_%s.txt" % variant, 60)
        restart_diff = np.abs(a - c).max() / disp
        tc = s.read_table(d + "/tsecond_%s.txt" % variant)
        t_rel = abs(tc[-1, 0] - ta[-1, 0]) / ta[-1, 0]
        dt_rel = abs(tc[-1, 1] - ta[-1, 1]) / ta[-1, 1]
        checks.append(("restart (%s): max |dx| / displacement = %.1e <= 1e-9" % (variant, restart_diff),
                       restart_diff <= 1e-9))
        checks.append(("restart (%s): physical time %.12g vs %.12g s, next step %.6g vs %.6g s "
                       "(rel. %.1e, %.1e <= 1e-9)" % (variant, tc[-1, 0], ta[-1, 0], tc[-1, 1], ta[-1, 1],
                                                      t_rel, dt_rel), t_rel <= 1e-9 and dt_rel <= 1e-9))
        # every printed step of the second half (40, 50, 60) equals the single run's
        same = tc.shape == ta[3:].shape and np.array_equal(tc, ta[3:])
        checks.append(("restart (%s): time and step size at steps 40, 50, 60 identical to the single run"
                       % variant, same))
    for c, ok in checks:
        print(("  ok   " if ok else "  FAIL ") + c)
    if not all(ok for _, ok in checks):
        s.fail("some checks failed")
    print("PASS")


if __name__ == "__main__":
    main()
