"""Shared helpers of the LIGGGHTS integration tests.

Renders LIGGGHTS inputs from templates, runs the sintering launcher (serial
or under mpirun) with a hard `timeout -s KILL` (LIGGGHTS catches SIGTERM),
parses `fix print` files and sorted `dump custom` files, and collects the
test verdicts.

Templates use `@name` / `@{name}` placeholders (string.Template with the
delimiter '@'), so LIGGGHTS' own `${var}` and `v_name` stay untouched.

Paths come from the environment that CMake sets for every test
(SINTER_LAUNCHER, SINTER_PLUGIN, SINTER_WORKDIR); when a test is run by hand
they default to the build-integ tree next to this file's project.
"""

import os
import shutil
import string
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.abspath(os.path.join(HERE, "..", ".."))

# Physical constants, the same values as plugin/core/sintering_constants.h
K_BOLTZMANN = 1.380649e-23   # J/K
AVOGADRO = 6.02214076e23     # 1/mol
R_GAS = AVOGADRO * K_BOLTZMANN  # J/(mol K), exact as in the plugin


# ---------------------------------------------------------------- paths ---

def launcher():
    path = os.environ.get("SINTER_LAUNCHER",
                          os.path.join(PROJECT, "build-integ", "bin", "liggghts-sinter"))
    if not os.access(path, os.X_OK):
        fail_now("launcher %s not found or not executable (build the project, "
                 "or set SINTER_LAUNCHER)" % path)
    return path


def plugin():
    return os.environ.get("SINTER_PLUGIN",
                          os.path.join(PROJECT, "build-integ", "lib", "libliggghts_sinter.so"))


def workdir(name):
    """A fresh, empty directory for one test."""
    base = os.environ.get("SINTER_WORKDIR", os.path.join("/tmp", "sinter-integration"))
    path = os.path.join(base, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


# ------------------------------------------------------------ templates ---

class _Template(string.Template):
    delimiter = "@"


def render(template, **values):
    """Substitute @name placeholders; every placeholder must be given."""
    text = {k: fmt(v) if isinstance(v, float) else str(v) for k, v in values.items()}
    try:
        return _Template(template).substitute(text)
    except KeyError as e:
        fail_now("template placeholder %s has no value" % e)


def fmt(x):
    """A float as LIGGGHTS should read it: round-trip exact (17 digits)."""
    return repr(float(x))


# ---------------------------------------------------------------- running ---

class RunResult:
    def __init__(self, directory, name, seconds, log):
        self.directory = directory
        self.name = name
        self.seconds = seconds
        self.log = log

    def path(self, filename):
        return os.path.join(self.directory, filename)


def run(input_text, directory, name, np_ranks=1, timeout=300, expect_failure=False):
    """Write `name`.in into `directory` and run it there.

    Serial runs call the launcher directly; np_ranks > 1 uses
    `mpirun -np N launcher -in ...`. The run is killed (SIGKILL) after
    `timeout` seconds. On a non-zero exit the test fails with the tail of
    the log, unless expect_failure is set.
    """
    infile = os.path.join(directory, name + ".in")
    logfile = os.path.join(directory, name + ".log")
    with open(infile, "w") as f:
        f.write(input_text)
    cmd = ["timeout", "-s", "KILL", str(int(timeout))]
    env = dict(os.environ)
    if np_ranks > 1:
        cmd += ["mpirun", "-np", str(np_ranks), "--bind-to", "none", "--oversubscribe"]
        if os.geteuid() == 0:
            cmd.append("--allow-run-as-root")
        env["OMPI_MCA_btl_vader_single_copy_mechanism"] = "none"
        # the 2 cores are shared: let waiting ranks yield instead of spinning
        env["OMPI_MCA_mpi_yield_when_idle"] = "1"
    cmd += [launcher(), "-in", infile, "-log", logfile, "-echo", "none"]
    # (no "-screen none": fix mesh/surface then writes to a NULL screen and crashes)
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=directory, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True,
                          errors="replace")
    seconds = time.time() - t0
    log = ""
    if os.path.exists(logfile):
        with open(logfile, errors="replace") as f:
            log = f.read()
    if proc.returncode != 0 and not expect_failure:
        killed = proc.returncode in (137, -9, 124)
        tail = "\n".join((log + "\n" + proc.stdout).strip().splitlines()[-25:])
        fail_now("LIGGGHTS run %s (np=%d) %s (exit code %d) after %.1f s; input %s\n%s"
                 % (name, np_ranks, "was killed by the timeout" if killed else "failed",
                    proc.returncode, seconds, infile, tail))
    result = RunResult(directory, name, seconds, log + proc.stdout)
    result.returncode = proc.returncode
    print("  ran %-28s np=%d  %7.2f s" % (name, np_ranks, seconds))
    return result


# ---------------------------------------------------------------- parsing ---

def read_table(path):
    """Numeric rows of a whitespace table (fix print file); '#' lines skipped."""
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            rows.append([float(x) for x in s.split()])
    if not rows:
        fail_now("no data rows in %s" % path)
    return np.array(rows)


def read_dump(path):
    """A text `dump custom` file: {timestep: (column names, array sorted by id)}.

    The array is sorted by the `id` column whatever the dump order was.
    """
    frames = {}
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            natoms = int(lines[i + 3])
            header = lines[i + 8].split()[2:]
            data = np.array([[float(x) for x in l.split()]
                             for l in lines[i + 9:i + 9 + natoms]]).reshape(natoms, len(header))
            if "id" in header:
                data = data[np.argsort(data[:, header.index("id")])]
            frames[step] = (header, data)
            i += 9 + natoms
        else:
            i += 1
    if not frames:
        fail_now("no frames in dump %s" % path)
    return frames


def columns(frame, *names):
    header, data = frame
    return np.column_stack([data[:, header.index(n)] for n in names])


# ---------------------------------------------------------------- physics ---

def diffusion_parameter(boundary_diffusivity, activation_energy, atomic_volume, temperature):
    """Delta = Omega delta_b D_0b exp(-Q_b/(R T)) / (k_B T)  [m^5/(N s)], MODEL.md 2."""
    t = np.asarray(temperature, dtype=float)
    return (atomic_volume * boundary_diffusivity * np.exp(-activation_energy / (R_GAS * t))
            / (K_BOLTZMANN * t))


def effective_radius(ri, rj=None):
    """R* = ri rj/(ri + rj); rj None means a wall (R* = ri)."""
    return ri if rj is None else ri * rj / (ri + rj)


def closed_form_h(t, h0, gamma, delta, r_star):
    """h(t) of MODEL.md 6: h^3 = h0^3 + 27 gamma Delta t / (8 R*)."""
    return np.cbrt(h0 ** 3 + 27.0 * gamma * delta * np.asarray(t) / (8.0 * r_star))


def sphere_mass(radius, density):
    return 4.0 / 3.0 * np.pi * radius ** 3 * density


# ---------------------------------------------------------------- verdicts ---

class Checks:
    """Collects named checks; finish() prints a summary and exits non-zero
    if any failed."""

    def __init__(self, test_name):
        self.test_name = test_name
        self.failures = []
        self.t0 = time.time()
        print("== %s" % test_name)

    def check(self, ok, what, detail=""):
        line = "%s: %s%s" % ("PASS" if ok else "FAIL", what, ("  [" + detail + "]") if detail else "")
        print("  " + line)
        sys.stdout.flush()
        if not ok:
            self.failures.append(line)
        return ok

    def below(self, value, limit, what):
        """Check value <= limit (NaN fails)."""
        return self.check(bool(value <= limit), what, "%.3e <= %.3e" % (value, limit))

    def above(self, value, limit, what):
        return self.check(bool(value > limit), what, "%.3e > %.3e" % (value, limit))

    def finish(self):
        dt = time.time() - self.t0
        if self.failures:
            print("%s FAILED (%d check(s), %.1f s):" % (self.test_name, len(self.failures), dt))
            for f in self.failures:
                print("  " + f)
            sys.exit(1)
        print("%s passed (%.1f s)" % (self.test_name, dt))
        sys.exit(0)


def fail_now(message):
    print("FAIL: " + message)
    sys.stdout.flush()
    sys.exit(1)
