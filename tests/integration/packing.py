"""Seeded two-phase packings for the multi-particle tests, written as
LIGGGHTS data files with explicit atom ids, and the time step that keeps the
explicit integration of the sintering dashpots stable for them.

Generator: random centres in the box, then pairs closer than
(1 - max_overlap)(r_i + r_j) are pushed apart (minimum image where periodic)
until no overlap exceeds max_overlap; at packing fraction ~0.5 this leaves a
connected network with overlaps 0 .. max_overlap of the radius sum.

Stability: the sintering forces are linear in the velocities,
F = -C q' (+ the constant driving forces), q = (v_i, omega_i) of all
particles, C = sum over contacts of eta_n A^T A + eta_t B^T B (A: normal
relative velocity, B: tangential relative velocity of the contact points,
including the omega x r terms when the rotation is on). LIGGGHTS' velocity
Verlet is forward Euler on the half-step velocities for this part, stable for
dt < 2 / lambda_max(M^-1/2 C M^-1/2) (M the masses and moments of inertia,
times the mass scaling S). stable_time_step() computes lambda_max with
scipy's sparse eigensolver.
"""

import math

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import eigsh

import liggghts_run as lr


class Packing:
    def __init__(self, x, radius, types, density, box, periodic):
        self.x = x                    # (n, 3)
        self.radius = radius          # (n,)
        self.types = types            # (n,) 1 or 2
        self.density = density        # (n,) unscaled
        self.box = np.asarray(box)    # (3, 2) lo/hi
        self.periodic = periodic      # (3,) bool
        self.v = np.zeros_like(x)
        self.omega = np.zeros_like(x)

    @property
    def n(self):
        return len(self.radius)

    def mass(self, S=1.0):
        return lr.sphere_mass(self.radius, self.density * S)

    def contacts(self):
        """(i, j, overlap, unit normal from i to j) of all touching pairs."""
        L = self.box[:, 1] - self.box[:, 0]
        i, j = np.triu_indices(self.n, 1)
        d = self.x[j] - self.x[i]
        for k in range(3):
            if self.periodic[k]:
                d[:, k] -= L[k] * np.round(d[:, k] / L[k])
        dist = np.sqrt((d * d).sum(1))
        xi = self.radius[i] + self.radius[j] - dist
        c = xi > 0
        return i[c], j[c], xi[c], d[c] / dist[c, None]

    def write_data(self, path, S=1.0, title="sintering test packing"):
        """LIGGGHTS data file (atom_style granular): ids 1..n, density * S."""
        lines = [title, "", "%d atoms" % self.n, "2 atom types", ""]
        for k, ax in enumerate("xyz"):
            lines.append("%s %s %slo %shi" % (lr.fmt(self.box[k, 0]), lr.fmt(self.box[k, 1]), ax, ax))
        lines += ["", "Atoms", ""]
        for a in range(self.n):
            lines.append("%d %d %s %s %s %s %s" % (
                a + 1, self.types[a], lr.fmt(2 * self.radius[a]), lr.fmt(self.density[a] * S),
                lr.fmt(self.x[a, 0]), lr.fmt(self.x[a, 1]), lr.fmt(self.x[a, 2])))
        lines += ["", "Velocities", ""]
        for a in range(self.n):
            lines.append("%d %s" % (a + 1, " ".join(lr.fmt(u) for u in
                                                    list(self.v[a]) + list(self.omega[a]))))
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")


_CACHE = {}


def generate(n_ni, n_al, r_ni, r_al, phi, aspect=(2.0, 1.0, 1.0), periodic=(True,) * 3,
             max_overlap=0.03, seed=1, density=(8900.0, 3950.0)):
    """generate_new(), memoised within one process (returns a fresh copy)."""
    key = (n_ni, n_al, r_ni, r_al, phi, tuple(aspect), tuple(periodic), max_overlap, seed,
           tuple(density))
    if key not in _CACHE:
        _CACHE[key] = generate_new(*key)
    p = _CACHE[key]
    q = Packing(p.x.copy(), p.radius.copy(), p.types.copy(), p.density.copy(), p.box.copy(),
                p.periodic.copy())
    return q


def generate_new(n_ni, n_al, r_ni, r_al, phi, aspect=(2.0, 1.0, 1.0), periodic=(True,) * 3,
                 max_overlap=0.03, seed=1, density=(8900.0, 3950.0)):
    """A packing of n_ni Ni (type 1) and n_al Al2O3 (type 2) spheres.

    The box has the given aspect ratios and packing fraction phi (counting
    the spheres' full volume). Non-periodic directions get the same box, the
    packing then is a free cluster in it (callers add room around it).
    """
    rng = np.random.default_rng(seed)
    radius = np.concatenate([np.full(n_ni, r_ni), np.full(n_al, r_al)])
    types = np.concatenate([np.full(n_ni, 1), np.full(n_al, 2)])
    order = rng.permutation(len(radius))
    radius, types = radius[order], types[order]
    vol = (4.0 / 3.0 * math.pi * radius ** 3).sum() / phi
    a = np.asarray(aspect, dtype=float)
    L = a * (vol / a.prod()) ** (1.0 / 3.0)
    box = np.column_stack([np.zeros(3), L])
    x = rng.random((len(radius), 3)) * L
    rho = np.where(types == 1, density[0], density[1]).astype(float)
    p = Packing(x, radius, types, rho, box, np.asarray(periodic))
    i, j = np.triu_indices(p.n, 1)
    target = (1.0 - max_overlap) * (radius[i] + radius[j])
    for it in range(20000):
        d = p.x[j] - p.x[i]
        for k in range(3):
            if p.periodic[k]:
                d[:, k] -= L[k] * np.round(d[:, k] / L[k])
        dist = np.sqrt((d * d).sum(1))
        gap = target - dist
        bad = gap > 0
        if not bad.any() or gap[bad].max() < 1e-6 * r_al:
            break
        push = (0.55 * gap[bad] / dist[bad])[:, None] * d[bad]
        disp = np.zeros_like(p.x)
        np.add.at(disp, i[bad], -push)
        np.add.at(disp, j[bad], push)
        p.x += disp
        for k in range(3):
            if p.periodic[k]:
                p.x[:, k] %= L[k]
            else:  # keep the cluster inside the box
                p.x[:, k] = np.clip(p.x[:, k], radius, L[k] - radius)
    else:
        raise RuntimeError("packing generator did not converge")
    return p


def damping_matrix(p, delta, eta_t, rotation, neck_sq=None):
    """Sparse C (6n x 6n) of the sintering dashpots at the current overlaps.

    delta, eta_t: 2x2 per type pair. neck_sq: optional a^2 per contact (else
    4 R* xi). Returns (C, masses/inertias diagonal)."""
    i, j, xi, n = p.contacts()
    ti, tj = p.types[i] - 1, p.types[j] - 1
    D = np.asarray(delta)[ti, tj]
    et = np.asarray(eta_t)[ti, tj]
    rs = lr.effective_radius(p.radius[i], p.radius[j])
    a2 = 4.0 * rs * xi if neck_sq is None else neck_sq
    eta_n = math.pi * a2 * a2 / (8.0 * D)
    eta_tan = et * math.pi * a2 * 4.0 * rs * rs / (8.0 * D)
    ci = p.radius[i] - 0.5 * xi
    cj = p.radius[j] - 0.5 * xi
    rows, cols, vals = [], [], []
    eye = np.eye(3)
    for k in range(len(i)):
        nk = n[k]
        A = np.zeros((3, 12))
        # relative velocity v_i - v_j (+ contact point spin terms)
        A[:, 0:3] = eye
        A[:, 6:9] = -eye
        if rotation:
            nx = np.array([[0, -nk[2], nk[1]], [nk[2], 0, -nk[0]], [-nk[1], nk[0], 0]])
            A[:, 3:6] = -ci[k] * nx    # omega_i x (c_i n) = -c_i [n]x omega_i
            A[:, 9:12] = -cj[k] * nx   # omega_j x (-c_j n) relative: + c_j omega_j x n
        P = np.outer(nk, nk)
        Cn = eta_n[k] * (A[:, [0, 1, 2, 6, 7, 8]].T @ P @ A[:, [0, 1, 2, 6, 7, 8]])
        Ct = eta_tan[k] * (A.T @ (eye - P) @ A)
        idx = np.concatenate([6 * i[k] + np.arange(6), 6 * j[k] + np.arange(6)])
        idx_n = np.concatenate([6 * i[k] + np.arange(3), 6 * j[k] + np.arange(3)])
        rr, cc = np.meshgrid(idx, idx, indexing="ij")
        rows.append(rr.ravel()); cols.append(cc.ravel()); vals.append(Ct.ravel())
        rr, cc = np.meshgrid(idx_n, idx_n, indexing="ij")
        rows.append(rr.ravel()); cols.append(cc.ravel()); vals.append(Cn.ravel())
    C = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(6 * p.n, 6 * p.n))
    m = p.mass()
    inertia = 0.4 * m * p.radius ** 2
    diag = np.column_stack([m, m, m, inertia, inertia, inertia]).ravel()
    return C, diag


def lambda_max(p, delta, eta_t, rotation, S=1.0, neck_sq=None):
    """Largest eigenvalue of (S M)^-1 C (rate of the fastest viscous mode)."""
    C, diag = damping_matrix(p, delta, eta_t, rotation, neck_sq)
    w = 1.0 / np.sqrt(S * diag)
    K = sp.diags(w) @ C @ sp.diags(w)
    return float(eigsh(K, k=1, which="LA", return_eigenvectors=False)[0])


def stable_time_step(p, delta, eta_t, rotation, S, safety=0.25, neck_growth=2.0):
    """dt = safety * 2/lambda_max, with the necks' a^2 grown by neck_growth
    (eta_n ~ a^4, eta_t ~ a^2: the limit shrinks while the packing sinters)."""
    i, j, xi, _ = p.contacts()
    rs = lr.effective_radius(p.radius[i], p.radius[j])
    lam = lambda_max(p, delta, eta_t, rotation, S, neck_sq=neck_growth * 4.0 * rs * xi)
    return safety * 2.0 / lam, lam


def random_velocities(p, scale, spin_scale, rng):
    """Gaussian velocities and spins, with exactly balanced linear momentum
    (to rounding)."""
    m = p.mass()
    v = rng.normal(0.0, scale, (p.n, 3))
    v -= (m[:, None] * v).sum(0) / m.sum()
    p.v = v
    p.omega = rng.normal(0.0, spin_scale, (p.n, 3))
