"""Volumes of spheres and lenses, and the neck radius of the sintering law."""
import numpy as np


def sphere_volume(r):
    return 4.0 / 3.0 * np.pi * np.asarray(r, dtype=float) ** 3


def lens_volume(r1, r2, d):
    """Volume common to two spheres of radii r1, r2 whose centres are d apart.

    0 when they do not overlap (d >= r1 + r2); the smaller sphere when one lies
    inside the other (d <= |r1 - r2|); otherwise the two-cap lens
        V = pi (r1 + r2 - d)^2 (d^2 + 2 d (r1 + r2) - 3 (r1 - r2)^2) / (12 d).
    """
    r1, r2, d = np.broadcast_arrays(np.asarray(r1, float), np.asarray(r2, float),
                                    np.asarray(d, float))
    v = np.zeros(r1.shape)
    inside = d <= np.abs(r1 - r2)
    v[inside] = sphere_volume(np.minimum(r1, r2)[inside])
    lens = (~inside) & (d < r1 + r2)
    a, b, dd = r1[lens], r2[lens], d[lens]
    v[lens] = (np.pi * (a + b - dd) ** 2 *
               (dd * dd + 2 * dd * (a + b) - 3 * (a - b) ** 2) / (12 * dd))
    return v if v.ndim else float(v)


def effective_radius(r1, r2):
    """R* = r1 r2 / (r1 + r2)."""
    r1 = np.asarray(r1, float)
    r2 = np.asarray(r2, float)
    return r1 * r2 / (r1 + r2)


def law_neck_radius_sq(r1, r2, overlap, stored=None, cap_factor=None):
    """Neck radius squared a^2 of the sintering law (MODEL.md section 1).

    a^2 = max(4 R* xi, stored) (stored: the history value with neck memory),
    limited to the end-of-sintering neck a_cap^2 = 4 R* c_max 2 R* where
    cap_factor (c_max) > 0.
    """
    rs = effective_radius(r1, r2)
    a2 = 4.0 * rs * np.maximum(np.asarray(overlap, float), 0.0)
    if stored is not None:
        a2 = np.maximum(a2, np.asarray(stored, float))
    if cap_factor is not None:
        c = np.broadcast_to(np.asarray(cap_factor, float), a2.shape)
        cap = 8.0 * c * rs * rs
        a2 = np.where(c > 0, np.minimum(a2, cap), a2)
    return a2
