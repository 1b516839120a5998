"""Time-series helpers, the material data as the sweep reads them, and the
pure parts of the explicit integrator (mass scaling, box controller)."""
import math
import os
import unittest

import numpy as np

import support
from analysis.timeseries import (linear_shrinkage, densification_rate, time_to_density,
                                 value_at_time)
from analysis.contacts import find_contacts
from sweep.materials import (parse_material_line, diffusion_parameter, densities_from_file,
                             MATERIAL_EXPRESSION)
from sweep.explicit import (ContactLaws, contact_mechanics, mass_scaling, BoxController,
                            affine_bulk_response, start_time, ExplicitSettings)
from sweep.packing import particle_counts, seed_primes, _is_prime

LINE = ("gamma 2 1.1 1 dD 3.5e-15 1.3e-08 1.3e-08 Q 115000 475000 475000 "
        "Om 1.09e-29 8.47e-30 8.47e-30 eta 0.01 0.01 0.01 cmax 0.2784 0.2784 0 "
        "E 200000000000 390000000000 nu 0.31 0.22 rho 8900 3980").split()


class TimeSeries(unittest.TestCase):
    def test_shrinkage(self):
        np.testing.assert_allclose(linear_shrinkage([10.0, 9.0, 8.0]), [0, 0.1, 0.2])

    def test_rate_of_a_linear_density(self):
        t = np.array([0.0, 1.0, 3.0, 7.0])
        np.testing.assert_allclose(densification_rate(t, 0.6 + 0.01 * t), 0.01)

    def test_time_to_density(self):
        self.assertAlmostEqual(time_to_density([0, 10, 20], [0.6, 0.8, 0.9], 0.85), 15.0)
        self.assertTrue(math.isnan(time_to_density([0, 1], [0.6, 0.7], 0.9)))
        self.assertAlmostEqual(value_at_time([1, 100], [0.0, 2.0], 10.0), 1.0)


class Materials(unittest.TestCase):
    def test_alumina_matches_musen_default(self):
        # MODEL.md: Delta = 1.28e-34 m^5/(N s) at about 1220 C with these data
        m = parse_material_line(LINE, 1220 + 273.15)
        self.assertAlmostEqual(m.laws["AlAl"].delta / 1.28e-34, 1.0, delta=0.02)

    def test_ratio_of_the_phases(self):
        # MODEL.md: Delta_Ni / Delta_Al2O3 about 2e6 at 1200 C and 6e4 at 1400 C
        for T, ratio in ((1200, 2e6), (1400, 6e4)):
            m = parse_material_line(LINE, T + 273.15)
            r = m.laws["NiNi"].delta / m.laws["AlAl"].delta
            self.assertLess(abs(math.log10(r / ratio)), 0.15)

    def test_slow_rule_and_moduli(self):
        m = parse_material_line(["MAT"] + LINE, 1673.15)
        self.assertEqual(m.laws["NiAl"].delta, m.laws["AlAl"].delta)
        self.assertEqual(m.density, {1: 8900.0, 2: 3980.0})
        estar = 1 / ((1 - 0.31 ** 2) / 200e9 + (1 - 0.22 ** 2) / 390e9)
        self.assertAlmostEqual(m.laws["NiAl"].estar / estar, 1.0, places=12)

    def test_formula(self):
        T = 1500.0
        d = 1e-29 * 1e-10 * math.exp(-300e3 / (8.314462618 * T)) / (1.380649e-23 * T)
        self.assertAlmostEqual(diffusion_parameter(1e-29, 1e-10, 300e3, T) / d, 1.0, places=12)

    def test_materials_file_and_expression_agree(self):
        path = os.path.join(support.INPUTS, "materials.in")
        self.assertEqual(densities_from_file(path), {1: 8900.0, 2: 3980.0})
        with open(path) as f:
            text = f.read()
        for name in ("gam_Ni", "gam_12", "dD_12", "Q_12", "Om_12", "cmax_12", "rho_Al"):
            self.assertIn("${%s}" % name, MATERIAL_EXPRESSION)
            self.assertIn("variable %s " % name, text)


class Counts(unittest.TestCase):
    def test_number_ratio_follows_the_volume_fraction(self):
        # N_Ni / N_Al = (phi_Ni / phi_Al) (r_Al / r_Ni)^3
        n_ni, n_al = particle_counts(10000, 0.4, 1.0e-6, 0.5e-6)
        self.assertEqual(n_ni + n_al, 10000)
        self.assertAlmostEqual(n_ni / n_al, (0.4 / 0.6) * 0.125, delta=1.0 / n_al)
        self.assertEqual(particle_counts(100, 1.0, 1e-6, 1e-6), (100, 0))
        self.assertEqual(particle_counts(100, 0.0, 1e-6, 1e-6), (0, 100))
        self.assertEqual(particle_counts(1000, 0.9, 1e-6, 1e-6), (900, 100))

    def test_seed_primes(self):
        p = seed_primes(7)
        self.assertEqual(len(set(p)), 5)
        self.assertTrue(all(_is_prime(x) and x > 10000 for x in p))
        self.assertEqual(p, seed_primes(7))
        self.assertNotEqual(p, seed_primes(8))


class ExplicitPlanner(unittest.TestCase):
    def setUp(self):
        self.mat = parse_material_line(LINE, 1673.15)
        self.laws = ContactLaws.from_materials(self.mat)
        # two Al2O3 spheres r = 0.5 um with an overlap of 1 % of r, and a Ni pair
        r = 0.5e-6
        pos = [[1e-6, 2e-6, 2e-6], [1e-6 + 2 * r - 0.01 * r, 2e-6, 2e-6],
               [1e-6, 4e-6, 4e-6], [1e-6 + 2 * r - 0.01 * r, 4e-6, 4e-6]]
        self.cfg = support.configuration(pos, r, [2, 2, 1, 1], 8e-6)
        self.con = find_contacts(self.cfg)
        self.m = 4 / 3 * math.pi * r ** 3 * np.array([3980, 3980, 8900, 8900.0])

    def test_viscosities(self):
        mech = contact_mechanics(self.cfg, self.con, self.laws)
        r = 0.5e-6
        a2 = 4 * (r / 2) * 0.01 * r
        for k in range(self.con.n):
            code = self.con.type_codes(self.cfg.types)[k]
            d = self.laws.delta[code]
            self.assertAlmostEqual(mech.eta_n[k] / (math.pi * a2 * a2 / (8 * d)), 1.0, places=10)
            self.assertAlmostEqual(mech.eta_t[k] / (0.01 * math.pi * a2 * r * r / (8 * d)), 1.0,
                                   places=10)

    def test_every_particle_relaxes_in_dt_over_f(self):
        mech = contact_mechanics(self.cfg, self.con, self.laws)
        dt, f = 1e-3, 0.5
        S = mass_scaling(dt, self.m, self.cfg.types, mech, f, contrast=0.0)
        tau = S * self.m / mech.damping        # relaxation time of each particle
        np.testing.assert_allclose(tau, dt / f, rtol=1e-12)
        # explicit stability: largest eigenvalue of M^-1 C at most 2 f / dt
        self.assertLessEqual(np.max(2 * mech.damping / (S * self.m)) * dt, 2 * f * (1 + 1e-12))

    def test_mass_contrast(self):
        mech = contact_mechanics(self.cfg, self.con, self.laws)
        S = mass_scaling(1e-3, self.m, self.cfg.types, mech, 0.5, contrast=0.01)
        M = S * self.m
        self.assertGreaterEqual(M.min(), 0.01 * M.max() * (1 - 1e-12))

    def test_start_time_is_before_the_fastest_necks_grow(self):
        t0 = start_time(self.cfg, self.con, self.laws, ExplicitSettings())
        # Ni pair: t* = 8 R* h0^3 / (27 gamma Delta_Ni)
        r = 0.5e-6
        tstar = 8 * (r / 2) * (0.01 * r) ** 3 / (27 * 2.0 * self.laws.delta[0])
        self.assertAlmostEqual(t0 / (0.02 * tstar), 1.0, places=6)

    def test_box_controller(self):
        mech = contact_mechanics(self.cfg, self.con, self.laws)
        B, K = affine_bulk_response(self.con, mech, self.cfg.volume)
        self.assertGreater(B, 0)
        self.assertEqual(K, 0.0)                            # no neck past c_max
        box = BoxController(gain=1.0, exponent=0.0)
        sigma = 1e6
        c1 = box.update(-0.5e6, B, K, 1e-12, 1.0, 1.1, sigma)
        # first rate: the affine estimate, times exp(kappa |P| / sigma)
        self.assertAlmostEqual(c1 / (0.5e6 / B * math.exp(0.5)), 1.0, places=12)
        c2 = box.update(-0.5e6, B, K, 1e-12, 1.1, 1.2, sigma)
        self.assertAlmostEqual(c2 / c1, math.exp(0.5), places=12)   # tension: faster
        c3 = box.update(+0.5e6, B, K, 1e-12, 1.2, 1.3, sigma)
        self.assertAlmostEqual(c3 / c2, math.exp(-0.25), places=12)  # sign change: kappa/2
        c4 = box.update(+10e6, B, K, 1e-12, 1.3, 1.4, sigma)
        self.assertAlmostEqual(c4 / c3, 0.5, places=12)             # at most a factor 2
        c5 = box.update(0.0, B, K, 1.0, 1.4, 1.5, sigma)
        self.assertEqual(c5, min(c4, 1e-2))               # at most 1 % strain per segment


if __name__ == "__main__":
    unittest.main()
