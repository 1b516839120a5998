"""The explicit scheme's stability guard (docs/sweep.md, "The stability
guard"): with no floor on the scaled masses (explicitMassContrast 0, the
sweep's default), a
light Ni particle that meets a slow neighbour forms a neck whose eta/m_eff
outgrows the segment's plan within the segment. Without the guard that
stopped the run with "beyond the explicit stability limit"; with it the fix
raises the two particles' masses within the step and the run goes on. Case:
300 particles, 90 vol.% Ni, 1400 C, to t = 1 s (the Ni stage, where nearly
all necks form), eps 1e-3 and 5e-4, and once on two ranks. Checks: the
runs end at their end time, the guard acted (the fix's line in the log),
the density is finite and in the range of the converged figure, and two
ranks give the same run to within the scatter of one packing."""
import glob
import os
import re
import shutil

from sinter import testing
from sinter.sweep.sweep import SweepOptions, composition_name, run_one

PARTICLES = 300
NI = 90.0
T_END = 1.0
SCATTER = 0.005


def run(base, eps, ranks):
    """The sweep's own run at its defaults (no mass floor), one case."""
    out = os.path.join(base, f"eps{eps:g}-np{ranks}")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    packings = os.path.join(base, "packings")
    os.makedirs(packings, exist_ok=True)
    os.symlink(packings, os.path.join(out, "packings"))
    opts = SweepOptions(out=out, build=testing.build_dir(), compositions=(NI,),
                        particles=PARTICLES, t_end=T_END, integrator="inprocess", eps=eps,
                        ranks=ranks, checkpoint_segments=0, checkpoint_wall=0, resume=False,
                        quiet=True)
    summary = run_one(opts, NI, "fast")
    raised = 0
    for log in glob.glob(os.path.join(out, "fast", composition_name(NI), "log.liggghts*")):
        with open(log) as f:
            raised += sum(int(m.group(1)) for m in re.finditer(
                r"stability guard raised the scaled masses of (\d+) particles", f.read()))
    summary["raised"] = raised
    print(f"  eps {eps:g} np {ranks}: rho {summary['rho_final']:.4f} at t = "
          f"{summary['time_final']:.4g} s, {summary['steps']} steps, guard raised {raised} "
          f"particles ({summary['reason']})")
    return summary


def main():
    c = testing.Checks("explicit.stability_guard")
    base = testing.workdir("explicit_stability_guard")
    runs = {(eps, ranks): run(base, eps, ranks) for eps, ranks in
            ((1e-3, 1), (5e-4, 1), (1e-3, 2))}
    for (eps, ranks), s in runs.items():
        c.check("time limit" in s["reason"], f"eps {eps:g}, {ranks} rank(s): runs to its end",
                s["reason"])
        c.check(0.60 < s["rho_final"] < 0.90, f"eps {eps:g}, {ranks} rank(s): density sinters "
                "and stays finite", f"{s['rho_final']:.4f}")
    c.check(runs[(1e-3, 1)]["raised"] > 0, "the guard acted (without it the run stops)",
            f"{runs[(1e-3, 1)]['raised']} particles raised")
    a, b = runs[(1e-3, 1)], runs[(1e-3, 2)]
    c.check(abs(a["rho_final"] - b["rho_final"]) <= SCATTER,
            "two ranks: the same run to within the scatter of one packing",
            f"{b['rho_final']:.4f} vs {a['rho_final']:.4f}")
    c.finish()


if __name__ == "__main__":
    main()
