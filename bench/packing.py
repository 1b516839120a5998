"""Seeded generator of a dense, periodic, two-type sphere packing with real
contacts, written as a LIGGGHTS read_data file (atom_style granular).

Method: random positions in a cubic periodic box sized for a target solid
fraction above random close packing, then steepest descent on the harmonic
overlap energy  E = 1/2 sum_pairs max(0, r_i + r_j - d_ij)^2  with a capped
step.  Above jamming the energy cannot reach zero, so the result is a
mechanically (nearly) balanced jammed packing whose overlaps are all small and
whose mean coordination sits near the isostatic value 6.  Pure numpy: a cell
list builds a Verlet pair list with a skin that is rebuilt when particles have
moved half the skin.

Everything is a deterministic function of the arguments (the seed included),
so the same file comes out every time.
"""

import math

import numpy as np


class Packing:
    def __init__(self, x, radius, types, box):
        self.x = x            # (N, 3) positions in [0, box)
        self.radius = radius  # (N,)
        self.types = types    # (N,) 1 or 2
        self.box = box        # edge length of the cubic box


def _pairs_within(x, box, cutoff):
    """All pairs i < j with minimum-image distance < cutoff (cell list)."""
    n = len(x)
    ncell = max(3, int(box // cutoff))
    csize = box / ncell
    c = np.floor(x / csize).astype(np.int64) % ncell
    cid = (c[:, 0] * ncell + c[:, 1]) * ncell + c[:, 2]
    order = np.argsort(cid, kind="stable")
    counts = np.bincount(cid, minlength=ncell ** 3)
    maxocc = int(counts.max())
    start = np.concatenate(([0], np.cumsum(counts)[:-1]))
    table = np.full((ncell ** 3, maxocc), -1, dtype=np.int64)
    sorted_cid = cid[order]
    slot = np.arange(n) - start[sorted_cid]
    table[sorted_cid, slot] = order

    ii_all, jj_all = [], []
    idx = np.arange(n)
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                nc = (c + np.array([dx, dy, dz])) % ncell
                ncid = (nc[:, 0] * ncell + nc[:, 1]) * ncell + nc[:, 2]
                cand = table[ncid]                      # (n, maxocc)
                ii = np.repeat(idx, maxocc)
                jj = cand.ravel()
                keep = jj > ii
                ii, jj = ii[keep], jj[keep]
                d = x[jj] - x[ii]
                d -= box * np.round(d / box)
                keep = np.einsum("ij,ij->i", d, d) < cutoff * cutoff
                ii_all.append(ii[keep])
                jj_all.append(jj[keep])
    return np.concatenate(ii_all), np.concatenate(jj_all)


def overlaps(p, i=None, j=None):
    """Overlap r_i + r_j - d of every pair (i, j); pairs found if not given."""
    if i is None:
        i, j = _pairs_within(p.x, p.box, 2.0 * p.radius.max())
    d = p.x[j] - p.x[i]
    d -= p.box * np.round(d / p.box)
    return i, j, p.radius[i] + p.radius[j] - np.sqrt(np.einsum("ij,ij->i", d, d))


def generate(n, seed=12345, radius1=1.0e-6, radius2=0.8e-6, fraction1=0.5,
             polydispersity=0.05, solid_fraction=0.67, iterations=2000,
             log=None):
    """Returns a Packing of n spheres.

    type 1 (e.g. Ni) mean radius radius1, type 2 (e.g. Al2O3) radius2, a
    number fraction fraction1 of type 1, radii uniform within
    +-polydispersity of the mean.  solid_fraction is sum(V_sphere)/V_box; the
    jammed state of such a bidisperse mix lies near 0.64-0.65, so 0.67 gives
    small overlaps and about 6-7 contacts per sphere.
    """
    rng = np.random.default_rng(seed)
    types = np.where(rng.random(n) < fraction1, 1, 2)
    mean = np.where(types == 1, radius1, radius2)
    radius = mean * (1.0 + polydispersity * (2.0 * rng.random(n) - 1.0))
    box = (np.sum(4.0 / 3.0 * math.pi * radius ** 3) / solid_fraction) ** (1.0 / 3.0)
    x = rng.random((n, 3)) * box

    rmax = radius.max()
    skin = 0.3 * rmax
    step_cap = 0.02 * rmax
    i = j = None
    x_ref = None
    for it in range(iterations):
        if x_ref is None or np.max(np.abs(((x - x_ref + 0.5 * box) % box) - 0.5 * box)) > 0.5 * skin:
            i, j = _pairs_within(x, box, 2.0 * rmax + skin)
            x_ref = x.copy()
        d = x[j] - x[i]
        d -= box * np.round(d / box)
        dist = np.sqrt(np.einsum("ij,ij->i", d, d))
        ov = radius[i] + radius[j] - dist
        m = ov > 0.0
        if not m.any():
            break
        # force on j pushes it along d (away from i); i gets the opposite
        f = (ov[m] / np.maximum(dist[m], 1e-30))[:, None] * d[m]
        im, jm = i[m], j[m]
        disp = np.empty_like(x)
        for k in range(3):
            disp[:, k] = (np.bincount(jm, weights=f[:, k], minlength=n)
                          - np.bincount(im, weights=f[:, k], minlength=n))
        # steepest descent: move half-way towards resolving the overlaps,
        # capped so that the early, strongly overlapping state stays tame
        disp *= 0.5
        norm = np.sqrt(np.einsum("ij,ij->i", disp, disp))
        scale = np.minimum(1.0, step_cap / np.maximum(norm, 1e-300))
        x = (x + disp * scale[:, None]) % box
        if log and (it % 500 == 0 or it == iterations - 1):
            log("  packing iteration %5d: %d overlapping pairs, mean overlap/rmean %.4f"
                % (it, int(m.sum()), float(ov[m].mean() / radius.mean())))
    return Packing(x, radius, types, box)


def contact_stats(p):
    """Mean coordination and overlap statistics of the packing."""
    i, j, ov = overlaps(p)
    m = ov > 0.0
    n = len(p.x)
    z = 2.0 * m.sum() / n
    rs = p.radius[i[m]] * p.radius[j[m]] / (p.radius[i[m]] + p.radius[j[m]])
    rel = ov[m] / (2.0 * rs)  # overlap / (2 R*)
    kinds = {}
    for a, b, name in ((1, 1, "1-1"), (2, 2, "2-2"), (1, 2, "1-2")):
        ti, tj = p.types[i[m]], p.types[j[m]]
        sel = ((ti == a) & (tj == b)) | ((ti == b) & (tj == a))
        kinds[name] = int(sel.sum())
    return {
        "particles": n,
        "contacts": int(m.sum()),
        "coordination": z,
        "rattlers": int(np.sum(np.bincount(np.concatenate((i[m], j[m])), minlength=n) == 0)),
        "overlap_over_2Rstar_mean": float(rel.mean()),
        "overlap_over_2Rstar_max": float(rel.max()),
        "contacts_by_type": kinds,
        "solid_fraction": float(np.sum(4.0 / 3.0 * math.pi * p.radius ** 3) / p.box ** 3),
    }


def write_data(p, path, comment):
    """LIGGGHTS read_data file, atom_style granular: id type diameter density x y z.
    The density column is a placeholder (1.0): the inputs set densities with
    `set type T density RHO`, so the data file holds only the geometry."""
    n = len(p.x)
    with open(path, "w") as f:
        f.write("# %s\n\n" % comment)
        f.write("%d atoms\n2 atom types\n\n" % n)
        for axis in "xyz":
            f.write("0.0 %.17g %slo %shi\n" % (p.box, axis, axis))
        f.write("\nAtoms\n\n")
        for k in range(n):
            f.write("%d %d %.17g 1.0 %.17g %.17g %.17g\n"
                    % (k + 1, p.types[k], 2.0 * p.radius[k], p.x[k, 0], p.x[k, 1], p.x[k, 2]))
