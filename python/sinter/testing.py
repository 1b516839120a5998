"""Shared helpers of the tests, the validation and the benchmarks: running
LIGGGHTS, the repeated blocks of their inputs, parsing its output, and the
one test idiom (a script with a Checks object: check() prints PASS/FAIL per
check, finish() exits non-zero if any failed).

Templates use `@name` / `@{name}` placeholders (string.Template with the
delimiter '@'), so LIGGGHTS' own `${var}` and `v_name` stay untouched.

Paths: SINTER_LAUNCHER, SINTER_PLUGIN and SINTER_WORKDIR (set by ctest);
without them the launcher and the plugin come from the build directory
SINTER_BUILD_DIR, by default the project's build/ (build_dir()).
"""

import math
import os
import shutil
import string
import subprocess
import sys
import time

import numpy as np

from . import implicit_diagnostics
from . import materials as mat

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


# ---------------------------------------------------------------- paths ---

def build_dir():
    """The build under test: SINTER_BUILD_DIR, else the one of SINTER_LAUNCHER
    (<build>/bin/liggghts-sinter), else the project's build/."""
    if os.environ.get("SINTER_BUILD_DIR"):
        return os.path.abspath(os.environ["SINTER_BUILD_DIR"])
    if os.environ.get("SINTER_LAUNCHER"):
        return os.path.dirname(os.path.dirname(os.path.abspath(os.environ["SINTER_LAUNCHER"])))
    return os.path.join(PROJECT, "build")


def launcher():
    path = os.environ.get("SINTER_LAUNCHER",
                          os.path.join(build_dir(), "bin", "liggghts-sinter"))
    if not os.access(path, os.X_OK):
        fail_now("launcher %s not found or not executable (build the project, "
                 "or set SINTER_BUILD_DIR or SINTER_LAUNCHER)" % path)
    return path


def plugin():
    return os.environ.get("SINTER_PLUGIN",
                          os.path.join(build_dir(), "lib", "libliggghts_sinter.so"))


def workdir(name):
    """A fresh, empty directory for one test."""
    base = os.environ.get("SINTER_WORKDIR", os.path.join("/tmp", "sinter-tests"))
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


# ------------------------------------------------- repeated input blocks ---

def header(boundary="f f f", processors=None, atom_map=True):
    """The first lines of every granular input (SI units, newton off, ghost
    velocities); processors: the `processors` grid ('* * *') or None."""
    lines = ["atom_style      granular"]
    if atom_map:
        lines.append("atom_modify     map array")
    lines += ["boundary        %s" % boundary,
              "newton          off",
              "communicate     single vel yes",
              "units           si"]
    if processors:
        lines.append("processors      %s" % processors)
    return "\n".join(lines) + "\n"


# after the header: a free box for a few spheres (and walls), the sintering
# pair style and fix nve/sphere; @placeholders for sinter.testing.render
FEW_BODY_SETUP = """\
region          box block @xlo @xhi @ylo @yhi @zlo @zhi units box
create_box      2 box
neighbor        @skin bin
neigh_modify    delay 0
@properties
pair_style      gran model sintering tangential sintering @keywords
pair_coeff      * *
@walls
@atoms
fix             integ all nve/sphere
"""


def few_body_input(comment):
    """The first lines of a few-body input template: a comment line, the
    header, FEW_BODY_SETUP."""
    return "# %s\n" % comment + header("f f f") + FEW_BODY_SETUP


def neighbor_lines(skin, every=None):
    """`neighbor SKIN bin` and `neigh_modify delay 0 [every N check yes]`."""
    modify = "neigh_modify    delay 0" + (" every %d check yes" % every if every else "")
    return "neighbor        %s bin\n%s\n" % (skin, modify)


def _matrix_line(fix_id, name, m):
    values = " ".join(fmt(m[i][j]) for i in range(2) for j in range(2))
    return "fix %s all property/global %s peratomtypepair 2 %s" % (fix_id, name, values)


def direct_delta_matrix(temperature=mat.T_REF):
    """Delta of the direct route: the two phases' Arrhenius values and their
    geometric mean for the mixed contact."""
    d11 = float(mat.arrhenius_delta(1, 1, temperature))
    d22 = float(mat.arrhenius_delta(2, 2, temperature))
    d12 = math.sqrt(d11 * d22)
    return [[d11, d12], [d12, d22]]


def property_lines(route, delta=None, temperature=mat.T_REF, temperature_variable=None,
                   gamma=mat.GAMMA, eta_t=mat.ETA_T, cmax=None, boundary_diffusivity=None):
    """The property fixes of the Ni/Al2O3 data (sinter.materials) for route
    'direct' (delta: 2x2 matrix) or 'arrhenius' (temperature scalar, or
    temperature_variable: an equal-style expression that becomes
    `variable sinteringTemperature equal ...`)."""
    cmax = cmax or [[0.0, 0.0], [0.0, 0.0]]
    lines = [_matrix_line("pGamma", "surfaceEnergy", gamma),
             _matrix_line("pEta", "tangentialViscosity", eta_t),
             _matrix_line("pCmax", "maxOverlapFactor", cmax)]
    if route == "direct":
        lines.append(_matrix_line("pDelta", "diffusionParameter", delta or direct_delta_matrix()))
    elif route == "arrhenius":
        lines += [_matrix_line("pDb", "boundaryDiffusivity",
                               boundary_diffusivity or mat.BOUNDARY_DIFFUSIVITY),
                  _matrix_line("pQ", "activationEnergy", mat.ACTIVATION_ENERGY),
                  _matrix_line("pOmega", "atomicVolume", mat.ATOMIC_VOLUME)]
        if temperature_variable is not None:
            lines.append("variable sinteringTemperature equal %s" % temperature_variable)
        else:
            lines.append("fix pT all property/global sinteringTemperature scalar %s"
                         % fmt(temperature))
    else:
        raise ValueError(route)
    return "\n".join(lines)


def route_keywords(route):
    return "directDiffusion on" if route == "direct" else "directDiffusion off"


def direct_property_lines(gamma, delta_matrix, eta_t=0.01, cmax=0.0):
    """Direct-Delta route for any number of types; gamma and delta_matrix are
    nested lists (ntypes^2), eta_t and cmax one value for every pair."""
    nt = len(gamma)
    flat = lambda m: " ".join(fmt(m[i][j]) for i in range(nt) for j in range(nt))
    etam = [[eta_t] * nt for _ in range(nt)]
    cm = [[cmax] * nt for _ in range(nt)]
    return "\n".join([
        "fix pG all property/global surfaceEnergy peratomtypepair %d %s" % (nt, flat(gamma)),
        "fix pD all property/global diffusionParameter peratomtypepair %d %s" % (nt, flat(delta_matrix)),
        "fix pE all property/global tangentialViscosity peratomtypepair %d %s" % (nt, flat(etam)),
        "fix pC all property/global maxOverlapFactor peratomtypepair %d %s" % (nt, flat(cm)),
    ]) + "\n"


def arrhenius_property_lines(nt, gamma, db, q, omega, temperature, eta_t="0.01", cmax="0"):
    """Arrhenius route for nt atom types: gamma, db (delta_b D_0b), q, omega are
    the nt*nt per-pair values as one string each ("2.0 1.1 1.1 1.0"); eta_t and
    cmax one value for every pair, or nt*nt values."""
    per_pair = lambda v: v if len(v.split()) == nt * nt else " ".join([v] * (nt * nt))
    return "\n".join([
        "fix pG all property/global surfaceEnergy peratomtypepair %d %s" % (nt, gamma),
        "fix pB all property/global boundaryDiffusivity peratomtypepair %d %s" % (nt, db),
        "fix pQ all property/global activationEnergy peratomtypepair %d %s" % (nt, q),
        "fix pO all property/global atomicVolume peratomtypepair %d %s" % (nt, omega),
        "fix pE all property/global tangentialViscosity peratomtypepair %d %s" % (nt, per_pair(eta_t)),
        "fix pC all property/global maxOverlapFactor peratomtypepair %d %s" % (nt, per_pair(cmax)),
        "fix pT all property/global sinteringTemperature scalar %s" % temperature,
    ]) + "\n"


def implicit_keywords(tol=1e-8, maxit=2000, precond=2, adaptive=True, change=0.01,
                      floor=1e-3, growth=1.5, dtmax=0.0, strict=True, extra=""):
    """The pair-style keywords of the implicit integrator (docs/implicit.md)."""
    s = "implicit on implicitTolerance %s implicitMaxIterations %d implicitPreconditioner %d" % (
        fmt(tol), maxit, precond)
    s += " implicitStrict %s" % ("on" if strict else "off")
    if adaptive:
        s += " implicitAdaptive on implicitMaxOverlapChange %s implicitOverlapFloor %s " \
             "implicitMaxGrowth %s" % (fmt(change), fmt(floor), fmt(growth))
        if dtmax > 0:
            s += " implicitMaxTimestep %s" % fmt(dtmax)
    return s + (" " + extra if extra else "")


# ---------------------------------------------------------------- running ---

class RunResult:
    def __init__(self, directory, name, seconds, log, returncode, maxrss_kb):
        self.directory = directory
        self.name = name
        self.seconds = seconds
        self.log = log
        self.returncode = returncode
        self.maxrss_kb = maxrss_kb

    def path(self, filename):
        return os.path.join(self.directory, filename)


def mpi_environment(env=None):
    """The environment for mpirun as root on a shared machine."""
    env = dict(os.environ if env is None else env)
    env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    env["OMPI_MCA_btl_vader_single_copy_mechanism"] = "none"
    # the cores are shared: let waiting ranks yield instead of spinning
    env["OMPI_MCA_mpi_yield_when_idle"] = "1"
    return env


def run(input_text, directory, name, np_ranks=1, timeout=600, expect_failure=False,
        preload=False, extra_env=None):
    """Write `name`.in into `directory` and run it there.

    Serial runs call the launcher directly; np_ranks > 1 uses
    `mpirun -np N launcher -in ...`; preload: Debian's /usr/bin/liggghts with
    the plugin in LD_PRELOAD. The run is killed (SIGKILL: LIGGGHTS catches
    SIGTERM) after `timeout` seconds. On a non-zero exit the test fails with
    the tail of the log, unless expect_failure is set.
    """
    infile = os.path.join(directory, name + ".in")
    logfile = os.path.join(directory, name + ".log")
    with open(infile, "w") as f:
        f.write(implicit_diagnostics.expand(input_text))
    env = mpi_environment()
    env.update(extra_env or {})
    cmd = ["timeout", "-s", "KILL", str(int(timeout))]
    if np_ranks > 1:
        cmd += ["mpirun", "-np", str(np_ranks), "--bind-to", "none", "--oversubscribe"]
        if preload:
            cmd += ["-x", "LD_PRELOAD=" + plugin()]
    elif preload:
        env["LD_PRELOAD"] = plugin()
    cmd += (["/usr/bin/liggghts"] if preload else [launcher()])
    cmd += ["-in", infile, "-log", logfile, "-echo", "none"]
    # (no "-screen none": fix mesh/surface then writes to a NULL screen and crashes)
    t0 = time.time()
    before = _children_maxrss()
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
        tail = "\n".join((log + "\n" + proc.stdout).strip().splitlines()[-30:])
        fail_now("LIGGGHTS run %s (np=%d) %s (exit code %d) after %.1f s; input %s\n%s"
                 % (name, np_ranks, "was killed by the timeout" if killed else "failed",
                    proc.returncode, seconds, infile, tail))
    print("  ran %-30s np=%d %8.2f s" % (name, np_ranks, seconds))
    return RunResult(directory, name, seconds, log + proc.stdout, proc.returncode,
                     max(_children_maxrss(), before))


def _children_maxrss():
    import resource
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss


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


def dump_frames(path):
    """The frames of a text dump (custom or local): (step, column names,
    the rows as lists of words), in file order."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            j = i + 4
            while not lines[j].startswith(("ITEM: ATOMS", "ITEM: ENTRIES")):
                j += 1
            yield step, lines[j].split()[2:], [l.split() for l in lines[j + 1:j + 1 + n]]
            i = j + 1 + n
        else:
            i += 1


def read_dump(path):
    """A text `dump custom` file: {timestep: (column names, array sorted by id)}.

    The array is sorted by the `id` column whatever the dump order was.
    """
    frames = {}
    for step, header, rows in dump_frames(path):
        data = np.array(rows, dtype=float).reshape(len(rows), len(header))
        if "id" in header:
            data = data[np.argsort(data[:, header.index("id")])]
        frames[step] = (header, data)
    if not frames:
        fail_now("no frames in dump %s" % path)
    return frames


def columns(frame, *names):
    header, data = frame
    return np.column_stack([data[:, header.index(n)] for n in names])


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

    def close(self, value, expected, what, rel=None, abs_tol=None):
        """Check |value - expected| <= rel |expected| (or <= abs_tol)."""
        tol = abs_tol if abs_tol is not None else rel * abs(expected)
        return self.check(bool(abs(value - expected) <= tol), what,
                          "%.6g vs %.6g (tolerance %.2e)" % (value, expected, tol))

    def finish(self):
        dt = time.time() - self.t0
        if self.failures:
            print("%s FAILED (%d check(s), %.1f s):" % (self.test_name, len(self.failures), dt))
            for f in self.failures:
                print("  " + f)
            sys.exit(1)
        print("%s passed (%.1f s)" % (self.test_name, dt))
        sys.exit(0)


def report(test_name, checks):
    """Checks of a list of (description, ok): prints each, exits (finish)."""
    c = Checks(test_name)
    for what, ok in checks:
        c.check(bool(ok), what)
    c.finish()


def run_named_case(cases, title, usage):
    """The script's one argument names the case: cases[name](checks), then
    finish(); any other argument prints usage and fails."""
    if len(sys.argv) != 2 or sys.argv[1] not in cases:
        fail_now(usage)
    checks = Checks("%s: %s" % (title, sys.argv[1]))
    cases[sys.argv[1]](checks)
    checks.finish()


def fail_now(message):
    print("FAIL: " + message)
    sys.stdout.flush()
    sys.exit(1)


# ------------------------------------------- small analysis configurations ---

def configuration(positions, radii, types, box_len, box_lo=None):
    """A sinter.analysis Configuration of given spheres in a periodic box."""
    from .analysis.configuration import Configuration
    positions = np.asarray(positions, float)
    n = len(positions)
    box_len = np.broadcast_to(np.asarray(box_len, float), (3,)).copy()
    lo = np.zeros(3) if box_lo is None else np.asarray(box_lo, float)
    return Configuration(box_lo=lo, box_len=box_len, ids=np.arange(1, n + 1),
                         types=np.broadcast_to(np.asarray(types), (n,)).astype(int).copy(),
                         radii=np.broadcast_to(np.asarray(radii, float), (n,)).copy(),
                         positions=positions)


def simple_cubic(n, spacing, radius, types=1):
    """n^3 spheres on a simple cubic lattice filling a periodic cube n*spacing."""
    g = (np.arange(n) + 0.5) * spacing
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    pos = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    if callable(types):
        types = types(pos)
    return configuration(pos, radius, types, n * spacing)


def stl_plane(m, p):
    """An ASCII STL of the square [m, p]^2 in the plane z = 0, two triangles
    with normal +z (LIGGGHTS refuses meshes smaller than 1e-4 in SI units)."""
    facets = ((m, m, p, m, p, p), (m, m, p, p, m, p))
    lines = ["solid plane"]
    for x1, y1, x2, y2, x3, y3 in facets:
        lines += ["facet normal 0 0 1", " outer loop"]
        lines += ["  vertex %s %s 0" % xy for xy in ((x1, y1), (x2, y2), (x3, y3))]
        lines += [" endloop", "endfacet"]
    return "\n".join(lines + ["endsolid plane"]) + "\n"


# ------------------------------------------------ checks of plain numbers ---

def _source_line(depth=3):
    """The source text of the check call `depth` frames up (its label)."""
    import inspect
    frame = inspect.stack()[depth]
    return frame.code_context[0].strip() if frame.code_context else "?"


class ValueChecks(Checks):
    """Checks with the comparisons of the pure-Python tests; each labels
    itself with its source line unless given a message."""

    def _check(self, ok, msg, detail):
        return self.check(bool(ok), msg or _source_line(), detail)

    def true(self, x, msg=None):
        return self._check(x, msg, "")

    def false(self, x, msg=None):
        return self._check(not x, msg, "")

    def equal(self, a, b, msg=None):
        return self._check(a == b, msg, "%r == %r" % (a, b))

    def almost_equal(self, a, b, places=7, msg=None, delta=None):
        tol = delta if delta is not None else 0.5 * 10.0 ** -places
        return self._check(abs(a - b) <= tol, msg, "%r vs %r (tolerance %.1e)" % (a, b, tol))

    def less(self, a, b, msg=None):
        return self._check(a < b, msg, "%r < %r" % (a, b))

    def less_equal(self, a, b, msg=None):
        return self._check(a <= b, msg, "%r <= %r" % (a, b))

    def greater(self, a, b, msg=None):
        return self._check(a > b, msg, "%r > %r" % (a, b))

    def greater_equal(self, a, b, msg=None):
        return self._check(a >= b, msg, "%r >= %r" % (a, b))

    def is_in(self, a, b, msg=None):
        return self._check(a in b, msg, "%r in ..." % (a,))

    def allclose(self, actual, desired, rtol=1e-7, atol=0.0, msg=None):
        a, d = np.asarray(actual, float), np.asarray(desired, float)
        ok = a.shape == d.shape or d.ndim == 0
        ok = ok and bool(np.all(np.abs(a - d) <= atol + rtol * np.abs(d)))
        return self._check(ok, msg, "rtol %.1e, atol %.1e" % (rtol, atol))


def run_groups(test_name, groups, argv=None):
    """Runs the check functions of the named groups (argv: group names; none:
    every group) with one ValueChecks, then finish(): the script's exit code."""
    names = list((sys.argv[1:] if argv is None else argv) or groups)
    unknown = [n for n in names if n not in groups]
    if unknown:
        fail_now("unknown group(s) %s; known: %s" % (", ".join(unknown), ", ".join(groups)))
    c = ValueChecks(test_name + ("" if len(names) == len(groups) else "." + ".".join(names)))
    for name in names:
        for fn in groups[name]:
            print("-- %s.%s" % (name, fn.__name__))
            fn(c)
    c.finish()
