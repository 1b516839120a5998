"""Lens volumes, relative density, NCR and ACN on configurations that can be
checked by hand: two overlapping spheres, a simple cubic lattice."""
import math
import unittest

import numpy as np

import support  # noqa: F401  (sets sys.path)
from analysis.geometry import lens_volume, sphere_volume, law_neck_radius_sq
from analysis.contacts import find_contacts
from analysis.density import relative_density, raw_relative_density, union_relative_density
from analysis.necks import mean_ncr, affine_reference_ncr
from analysis.coordination import acn, phase_coordination
from analysis.phases import NI, AL


class LensVolume(unittest.TestCase):
    def test_equal_spheres_two_caps(self):
        # two unit spheres at distance d: twice a cap of height h = 1 - d/2,
        # cap volume pi h^2 (3 r - h) / 3
        for d in (1.9, 1.5, 1.0, 0.2):
            h = 1.0 - d / 2
            cap = math.pi * h * h * (3 - h) / 3
            self.assertAlmostEqual(lens_volume(1.0, 1.0, d), 2 * cap, places=12)

    def test_unequal_spheres_by_caps(self):
        # r1 = 2, r2 = 1, d = 2.5: the plane of intersection is at
        # x = (d^2 + r1^2 - r2^2) / (2 d) = 2.05 from centre 1
        r1, r2, d = 2.0, 1.0, 2.5
        x = (d * d + r1 * r1 - r2 * r2) / (2 * d)
        h1 = r1 - x
        h2 = r2 - (d - x)
        caps = math.pi * h1 * h1 * (3 * r1 - h1) / 3 + math.pi * h2 * h2 * (3 * r2 - h2) / 3
        self.assertAlmostEqual(lens_volume(r1, r2, d), caps, places=12)

    def test_limits(self):
        self.assertEqual(lens_volume(1.0, 1.0, 2.0), 0.0)
        self.assertEqual(lens_volume(1.0, 1.0, 3.0), 0.0)
        self.assertAlmostEqual(lens_volume(2.0, 0.5, 0.1), sphere_volume(0.5), places=12)
        np.testing.assert_allclose(lens_volume([1, 1], [1, 1], [1.0, 2.5]),
                                   [lens_volume(1, 1, 1.0), 0.0])


class TwoSpheres(unittest.TestCase):
    """Two spheres r = 1 um, overlap 0.1 um, in a 10 um periodic box."""

    def setUp(self):
        r = 1e-6
        self.r = r
        self.cfg = support.configuration([[2e-6, 5e-6, 5e-6], [3.9e-6, 5e-6, 5e-6]],
                                         r, [NI, AL], 10e-6)
        self.con = find_contacts(self.cfg)

    def test_one_contact_with_its_overlap(self):
        self.assertEqual(self.con.n, 1)
        self.assertAlmostEqual(self.con.overlap[0] / 1e-7, 1.0, places=9)
        np.testing.assert_allclose(self.con.bond[0], [1.9e-6, 0, 0], atol=1e-18)

    def test_density_minus_the_lens(self):
        box = 1e-15
        spheres = 2 * 4 / 3 * math.pi * self.r ** 3
        h = 0.05e-6                            # each cap: half the overlap
        lens = 2 * math.pi * h * h * (3 * self.r - h) / 3
        self.assertAlmostEqual(raw_relative_density(self.cfg), spheres / box, places=12)
        self.assertAlmostEqual(relative_density(self.cfg, self.con) / ((spheres - lens) / box),
                               1.0, places=12)

    def test_ncr_is_the_law_neck_over_r(self):
        # a^2 = 4 R* xi = 4 (r/2) (0.1 r) = 0.2 r^2: NCR = sqrt(0.2)
        n = mean_ncr(self.cfg, self.con)
        self.assertAlmostEqual(n["NiAl"], math.sqrt(0.2), places=12)
        self.assertTrue(math.isnan(n["NiNi"]) and math.isnan(n["AlAl"]))
        # a stored (neck memory) value larger than the geometric one wins
        self.con.neck_sq = np.array([0.3 * self.r ** 2])
        self.assertAlmostEqual(mean_ncr(self.cfg, self.con)["NiAl"], math.sqrt(0.3), places=12)
        # ... but not beyond the cap a_cap^2 = 8 c_max R*^2 = 2 c_max r^2
        capped = mean_ncr(self.cfg, self.con, {"NiAl": 0.1})["NiAl"]
        self.assertAlmostEqual(capped, math.sqrt(0.2), places=12)

    def test_acn(self):
        a = acn(self.cfg, self.con)
        self.assertEqual(a["all"], 1.0)                 # 2 * 1 contact / 2 particles
        self.assertEqual(a["NiAl"], 1.0)
        self.assertEqual(a["NiNi"] + a["AlAl"], 0.0)
        self.assertEqual(phase_coordination(self.cfg, self.con, NI, AL), 1.0)

    def test_union_by_grid_matches_the_lens(self):
        exact = relative_density(self.cfg, self.con)     # two spheres: exact
        self.assertAlmostEqual(union_relative_density(self.cfg, spacing=0.05e-6) / exact, 1.0,
                               delta=0.01)

    def test_contact_through_the_periodic_boundary(self):
        cfg = support.configuration([[0.5e-6, 5e-6, 5e-6], [8.6e-6, 5e-6, 5e-6]],
                                    self.r, [NI, NI], 10e-6)
        con = find_contacts(cfg)
        self.assertEqual(con.n, 1)
        self.assertAlmostEqual(con.overlap[0] / 1e-7, 1.0, places=8)


class SimpleCubic(unittest.TestCase):
    """4^3 spheres r = 1 at spacing 1.9 (overlap 0.1 with each of 6 neighbours)."""

    def setUp(self):
        self.cfg = support.simple_cubic(4, 1.9, 1.0)
        self.con = find_contacts(self.cfg)

    def test_six_contacts_each(self):
        self.assertEqual(self.con.n, 3 * 64)
        self.assertEqual(acn(self.cfg, self.con)["all"], 6.0)

    def test_density(self):
        v = 4 / 3 * math.pi
        lens = lens_volume(1.0, 1.0, 1.9)
        box = 1.9 ** 3
        self.assertAlmostEqual(raw_relative_density(self.cfg), v / box, places=12)
        self.assertAlmostEqual(relative_density(self.cfg, self.con), (v - 3 * lens) / box,
                               places=12)

    def test_union_counts_triple_overlaps_once(self):
        # spacing 1.4: the lenses of a cube's spheres overlap each other, the
        # pairwise correction then subtracts too much; the union does not
        cfg = support.simple_cubic(3, 1.4, 1.0)
        con = find_contacts(cfg)
        self.assertLess(relative_density(cfg, con), union_relative_density(cfg, spacing=0.05))
        self.assertLessEqual(union_relative_density(cfg, spacing=0.05), 1.0)
        full = support.simple_cubic(2, 1.0, 1.0)       # spheres fill the box
        self.assertEqual(union_relative_density(full, spacing=0.1), 1.0)
        self.assertAlmostEqual(union_relative_density(self.cfg, spacing=0.02),
                               relative_density(self.cfg, self.con), delta=0.003)

    def test_ncr(self):
        # a^2 = 4 R* xi = 4 * 0.5 * 0.1 = 0.2
        self.assertAlmostEqual(mean_ncr(self.cfg, self.con)["NiNi"], math.sqrt(0.2), places=12)

    def test_law_neck_helper(self):
        self.assertAlmostEqual(float(law_neck_radius_sq(1.0, 1.0, 0.1)), 0.2, places=14)

    def test_affine_reference(self):
        # eps = 1 - (rho0/rho)^(1/3); NCR = 2 sqrt(eps)
        rho0, rho = 0.6, 0.6 / 0.9 ** 3
        self.assertAlmostEqual(float(affine_reference_ncr(rho0, rho)), 2 * math.sqrt(0.1),
                               places=12)


if __name__ == "__main__":
    unittest.main()
