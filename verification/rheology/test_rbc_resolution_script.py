#!/usr/bin/python3
"""scripts/rbc_resolution.py (docs/rheology-accuracy.md sec. 1, "The same cell against a0 and the mesh"):
the first-order extrapolation chi = chi_inf + c/a0 through the two finest a0 whose mesh has
h <= 0.8 dx, per retraction, on rows made here from a known chi_inf and c (no solver run).

usage: test_rbc_resolution_script.py [unittest arguments, e.g. RbcResolution.testRecoversAKnownLimit]
"""
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
import rbc_resolution  # noqa: E402


def row(a0, h, rd, inf, c):
    v = inf + c / a0
    return {"a0_nodes": a0, "h_dx": h, "retraction": rd, "amp": v, "eta_p": 0.9 * v, "eta_pp": 0.3 * v}


class RbcResolution(unittest.TestCase):
    def testRecoversAKnownLimit(self):
        # The two finest fine-mesh a0 (8, 12) carry the limit; a0 = 6 and a coarse-mesh a0 = 16 row that
        # lie off the line must be ignored.
        rows = [row(6, 0.78, 0.0, 5.0, 0.0), row(8, 0.52, 0.0, 1.0, 20.0), row(12, 0.78, 0.0, 1.0, 20.0),
                row(16, 1.04, 0.0, 9.0, 0.0),
                row(8, 0.52, 0.65, 0.9, 12.0), row(12, 0.78, 0.65, 0.9, 12.0)]
        fits = rbc_resolution.extrapolate(rows)
        self.assertEqual(sorted(fits), [0.0, 0.65])
        a_lo, a_hi, fit = fits[0.0]
        self.assertEqual((a_lo, a_hi), (8, 12))
        # two points of a line: exact to round-off (1e-12 of values near 3)
        self.assertAlmostEqual(fit["amp"][0], 1.0, delta=1e-12)
        self.assertAlmostEqual(fit["amp"][1], 20.0, delta=1e-10)
        self.assertAlmostEqual(fit["eta_pp"][0], 0.3, delta=1e-12)
        self.assertAlmostEqual(fits[0.65][2]["eta_p"][0], 0.81, delta=1e-12)

    def testNoFitFromOneResolution(self):
        rows = [row(8, 0.52, 0.0, 1.0, 20.0), row(8, 0.52, 0.0, 1.0, 20.0), row(12, 1.2, 0.0, 1.0, 20.0)]
        self.assertEqual(rbc_resolution.extrapolate(rows), {})


if __name__ == "__main__":
    unittest.main()
