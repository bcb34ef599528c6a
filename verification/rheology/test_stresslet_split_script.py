#!/usr/bin/python3
"""scripts/stresslet_split.py (docs/rheology-accuracy.md sec. 1): the theory's split of [eta*] into the
membranes' load and the viscosity contrast's term, and the phasors it reads from a run's timeseries.csv,
on run directories written here whose answers are known by construction (no solver run).

usage: test_stresslet_split_script.py [unittest arguments, e.g. StressletSplit.testRecoversKnownPhasors]
"""
import cmath
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts")
sys.path.insert(0, SCRIPTS)
import stresslet_split  # noqa: E402

F_IN, CA0, LAM = 0.16, 0.05, 5.0
A0, NODES = 4, 24 * 32 * 32
PHI = 4 / 3 * math.pi * A0 ** 3 / NODES  # a sphere's phi, as capsule_sweep.cell_volume gives it


def write_run(root, name, zm, zc, zD, turn=0.1, split=True, periods=4, per_period=100):
    """A run whose mu_sp_membrane, mu_sp_contrast and D sin(2 theta) have the phasors zm, zc (times phi) and
    zD against gamma_dot = cos(2 pi f t), with delta_seen - delta = turn; mean parts added to each column."""
    d = os.path.join(root, name)
    os.makedirs(d)
    t_end = (periods + 2) / F_IN
    with open(os.path.join(d, "scene.toml"), "w") as fh:
        fh.write(f'name = "{name}"\n[domain]\na0_nodes = {A0}\nH = 8.0\n[fluid]\nRe = 0.0625\n[shear]\n'
                 f'mode = "oscillatory"\nf_in = {F_IN}\nt_end = {t_end}\n[cells]\nshape = "sphere"\nmesh_level = 2\n'
                 f'law = "neo-hookean"\nC = 1.0\nCa0 = {CA0}\nlambda = {LAM}\n')
    delta_walls = -0.3
    zt = zm + zc
    summary = {"lattice": {"a0_nodes": A0, "nodes": NODES},
               "rheology": {"mu_sp_amplitude": abs(zt), "delta": delta_walls, "periods_used": periods,
                            "eta_prime": 0.0, "eta_double_prime": 0.0,
                            "delta_seen_over_pi": (delta_walls + turn) / math.pi, "warnings": []}}
    with open(os.path.join(d, "summary.json"), "w") as fh:
        json.dump(summary, fh)
    cols = ["t", "gamma_dot", "wall_stress", "mu_sp", "N1", "N2", "taylor_D", "a_max", "theta", "T1", "T_iso"]
    if split:
        cols += ["mu_sp_membrane", "mu_sp_contrast"]
    dt = 1 / (F_IN * per_period)
    with open(os.path.join(d, "timeseries.csv"), "w") as fh:
        fh.write(",".join(cols) + "\n")
        n = 1
        while n * dt < t_end:
            t = n * dt
            e = cmath.exp(2j * math.pi * F_IN * t)
            m, c = 0.01 + (zm * e).real, 0.002 + (zc * e).real
            s = (zD * e).real  # D sin(2 theta) with D = |s| + 0.01 and theta chosen to match
            D = math.hypot(s, 0.01)
            theta = 0.5 * math.asin(s / D)
            row = {"t": t, "gamma_dot": e.real, "wall_stress": e.real, "mu_sp": m + c, "N1": 0, "N2": 0,
                   "taylor_D": D, "a_max": 1, "theta": theta, "T1": 0, "T_iso": 0,
                   "mu_sp_membrane": m, "mu_sp_contrast": c}
            fh.write(",".join(repr(float(row[k])) for k in cols) + "\n")
            n += 1
    return d


class StressletSplit(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def testTheorySplitAddsUpAndHasItsLimits(self):
        # omega -> inf: contrast -> Oldroyd's eta_inf, membrane -> 0 (remainders O(1/(W tau2)), W = 3e8);
        # omega -> 0: 5/2 and 0 (round-off); the steady shape 25/12 Ca0 (NH)
        for lam in (0.2, 1.0, 5.0):
            m, c, _ = stresslet_split.theory_split(1e9, CA0, lam, "neo-hookean")
            self.assertLess(abs(c - 5 * (lam - 1) / (2 * lam + 3)), 1e-6)
            self.assertLess(abs(m), 1e-6)
            m, c, D = stresslet_split.theory_split(0.0, CA0, lam, "neo-hookean")
            self.assertLess(abs(m - 2.5), 1e-13)
            self.assertEqual(abs(c), 0.0)
            self.assertAlmostEqual(D.real, 25 / 12 * CA0, places=13)  # steady D of a NH capsule

    def testRecoversKnownPhasors(self):
        zm, zc, zD = PHI * complex(2.1, -0.8), PHI * complex(0.26, 0.49), complex(0.08, -0.044)
        turn = 0.1
        r = stresslet_split.run_split(write_run(self.tmp.name, "known", zm, zc, zD, turn=turn), exe="unused")
        rot = cmath.exp(1j * turn)
        # least squares on exact sinusoids sampled at 100 per period: round-off of ~400-term sums
        for key, z in (("membrane", zm * rot / PHI), ("contrast", zc * rot / PHI), ("total", (zm + zc) * rot / PHI)):
            self.assertAlmostEqual(r[f"{key}_eta_p"], z.real, places=9, msg=key)
            self.assertAlmostEqual(r[f"{key}_eta_pp"], -z.imag, places=9, msg=key)
        self.assertAlmostEqual(r["D_amp"], abs(zD), places=9)
        self.assertAlmostEqual(r["D_phase_over_pi"], cmath.phase(zD * rot) / math.pi, places=9)
        th_m, th_c, th_D = stresslet_split.theory_split(F_IN, CA0, LAM, "neo-hookean")
        self.assertAlmostEqual(r["th_membrane_eta_pp"], -th_m.imag, places=12)
        self.assertAlmostEqual(r["th_D_amp"], abs(th_D), places=12)

    def testRunWithoutTheColumnsExitsTwo(self):
        d = write_run(self.tmp.name, "plain", 0.01, 0.001, 0.05, split=False)
        p = subprocess.run([sys.executable, os.path.join(SCRIPTS, "stresslet_split.py"), d], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        self.assertIn("output.stresslet_split=true", p.stderr)


if __name__ == "__main__":
    unittest.main()
