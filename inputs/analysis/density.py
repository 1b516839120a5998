"""Relative density of a periodic packing (MODEL.md section 7)."""
import numpy as np

from .geometry import lens_volume, sphere_volume


def solid_volume(config, contacts=None):
    """Volume of the solid: sum of the spheres minus the lens of every
    overlapping pair (pairwise; the volume shared by three spheres at once is
    subtracted twice, which is negligible below about 95 % density)."""
    v = float(sphere_volume(config.radii).sum())
    if contacts is not None and contacts.n:
        d = np.linalg.norm(contacts.bond, axis=1)
        v -= float(lens_volume(config.radii[contacts.i], config.radii[contacts.j], d).sum())
    return v


def relative_density(config, contacts=None):
    """Solid volume over box volume; with contacts, the lens-corrected value."""
    return solid_volume(config, contacts) / config.volume


def raw_relative_density(config):
    """Sum of sphere volumes over box volume (what LIGGGHTS' thermo shows)."""
    return float(sphere_volume(config.radii).sum()) / config.volume
