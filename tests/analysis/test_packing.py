"""Green compacts of inputs/packing.in hit their targets.

Tolerances (stated in docs/sweep.md):
  particle counts   exact (N_Ni/N_Al from the volume-fraction formula, rounded)
  Ni volume fraction of the solid: within half a particle's volume
  green density (lens-corrected): within 0.003 of the target
  overlaps: mean <= 1.5 %, largest <= 3 % of the smaller diameter
  seeded: the same seed gives the same file

  test_packing.py Quick    one small packing with unequal radii (seconds)
  test_packing.py Study    the eight compositions of the study (long)
"""
import filecmp
import os
import shutil
import tempfile
import unittest

import support
from sweep.packing import PackingSpec, make_packing, check_packing

BUILD = support.build_dir()


def check(testcase, spec, path):
    c = check_packing(path, spec)
    testcase.assertEqual((c.n_ni, c.n_al), spec.counts())
    vol = spec.r_ni ** 3 * c.n_ni + spec.r_al ** 3 * c.n_al
    half_particle = 0.5 * max(spec.r_ni, spec.r_al) ** 3 / vol
    testcase.assertLessEqual(abs(c.phi_ni - spec.phi_ni), half_particle + 1e-12)
    testcase.assertLessEqual(abs(c.green_density - spec.phi_green), 0.003)
    testcase.assertAlmostEqual(c.green_density_raw, spec.phi_green, places=9)
    testcase.assertLessEqual(c.mean_overlap, 0.015)
    testcase.assertLessEqual(c.max_overlap, 0.03)
    testcase.assertGreater(c.acn, 3.0)
    return c


class Quick(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sinter_pack_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_unequal_radii_and_reproducible(self):
        spec = PackingSpec(n_particles=150, phi_ni=0.4, r_ni=0.6e-6, r_al=0.45e-6, seed=3,
                           phi_green=0.58)
        a = os.path.join(self.tmp, "a.data")
        b = os.path.join(self.tmp, "b.data")
        make_packing(spec, a, BUILD, timeout=300)
        c = check(self, spec, a)
        # N_Ni/N_Al = (0.4/0.6) (0.45/0.6)^3 = 0.28125 -> 33 Ni + 117 Al2O3
        self.assertEqual((c.n_ni, c.n_al), (33, 117))
        make_packing(spec, b, BUILD, timeout=300)
        self.assertTrue(filecmp.cmp(a, b, shallow=False), "same seed, different packing")


class Study(unittest.TestCase):
    def test_the_eight_compositions(self):
        tmp = tempfile.mkdtemp(prefix="sinter_pack_")
        try:
            for p in (100, 90, 80, 60, 40, 20, 10, 0):
                spec = PackingSpec(n_particles=1000, phi_ni=p / 100.0)
                path = os.path.join(tmp, f"ni{p}.data")
                make_packing(spec, path, BUILD, timeout=900)
                with self.subTest(percent=p):
                    check(self, spec, path)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
