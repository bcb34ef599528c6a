#!/usr/bin/python3
"""scripts/rheology_cost.py (docs/rheology-accuracy.md sec. 2): the errors of |mu_sp|^amp, delta, eta', eta''
against the small-deformation theory, the cost per unit strain and the Pareto front, on run
directories written here whose answers are known by construction (no solver run).

usage: test_rheology_cost_script.py [unittest arguments, e.g. RheologyCost.testExactRunHasNoError]
"""
import cmath
import csv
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
import rheology_cost  # noqa: E402
from capsule_saos_theory import theory  # noqa: E402

F_IN, CA0 = 0.8, 0.05
A0, NODES = 8, 48 * 64 * 64
PHI = 4 / 3 * math.pi * A0 ** 3 / NODES  # a sphere's phi, as capsule_sweep.cell_volume gives it


def write_run(root, name, amp_factor=1.0, delta_factor=1.0, wall=100.0, t_end=7.5, collision="bgk"):
    """A run directory whose 'seen' eta* is the theory's, its modulus times amp_factor, its phase times delta_factor."""
    eta, _, _ = theory(F_IN, CA0, 1.0, "neo-hookean")
    amp, delta_seen = abs(eta) * amp_factor, cmath.phase(eta) * delta_factor
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, "scene.toml"), "w") as fh:
        fh.write(f'name = "{name}"\n[domain]\na0_nodes = {A0}\nH = 8.0\n[fluid]\nRe = 0.025\ntau0 = 2.0\n'
                 f'collision = "{collision}"\nLambda = 4.5\n[shear]\nmode = "oscillatory"\nf_in = {F_IN}\n'
                 f't_end = {t_end}\n[cells]\nshape = "sphere"\nmesh_level = 3\nlaw = "neo-hookean"\nC = 1.0\n'
                 f'Ca0 = {CA0}\nlambda = 1.0\n')
    delta_walls = delta_seen - 0.05  # the walls' delta holds the Stokes lag; the script must not use it
    summary = {"steps": 38400, "threads": 1, "wall_seconds": wall,
               "lattice": {"a0_nodes": A0, "nodes": NODES, "tau0": 2.0, "collision": collision},
               "rheology": {"mu_sp_amplitude": amp * PHI, "delta": delta_walls, "periods_used": 4,
                            "eta_prime": amp * PHI * math.cos(delta_walls), "eta_double_prime": -amp * PHI * math.sin(delta_walls),
                            "delta_seen_over_pi": delta_seen / math.pi, "warnings": []}}
    with open(os.path.join(d, "summary.json"), "w") as fh:
        json.dump(summary, fh)
    return d


class RheologyCost(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def testExactRunHasNoError(self):
        r = rheology_cost.run_row(write_run(self.tmp.name, "exact"), exe="unused-for-spheres")
        for q, _ in rheology_cost.QUANTITIES:
            # only rounding of the JSON round trip and of phi: 1e-12
            self.assertLess(r[f"err_{q}"], 1e-12, q)
        self.assertAlmostEqual(r["seconds_per_strain"], 100.0 / 7.5, places=12)

    def testKnownErrors(self):
        r = rheology_cost.run_row(write_run(self.tmp.name, "off", amp_factor=1.1, delta_factor=0.9), exe="unused")
        self.assertAlmostEqual(r["err_amp"], 0.1, places=12)
        self.assertAlmostEqual(r["err_delta"], 0.1, places=12)
        eta, _, _ = theory(F_IN, CA0, 1.0, "neo-hookean")
        sim = 1.1 * abs(eta) * cmath.exp(0.9j * cmath.phase(eta))
        self.assertAlmostEqual(r["err_eta_p"], abs(sim.real / eta.real - 1), places=12)
        self.assertAlmostEqual(r["err_eta_pp"], abs(sim.imag / eta.imag - 1), places=12)

    def testParetoFront(self):
        rows = [{"seconds_per_strain": c, "err_amp": e} for c, e in
                [(1, 0.3), (2, 0.1), (3, 0.2), (4, 0.05), (5, 0.05), (0.5, 0.5)]]
        # (3, 0.2) is beaten by (2, 0.1); (5, 0.05) by (4, 0.05); the rest form the front, cheapest first
        self.assertEqual(rheology_cost.pareto(rows, "amp"), [5, 0, 1, 3])

    def testScriptWritesCsvWithTheFront(self):
        dirs = [write_run(self.tmp.name, "cheap_bad", amp_factor=1.3, wall=10),
                write_run(self.tmp.name, "dear_good", amp_factor=1.01, wall=1000, collision="trt"),
                write_run(self.tmp.name, "dear_bad", amp_factor=1.2, wall=2000)]
        out = os.path.join(self.tmp.name, "cost.csv")
        p = subprocess.run([sys.executable, os.path.join(SCRIPTS, "rheology_cost.py"), *dirs, "--csv", out, "--markdown"],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = {r["run"]: r for r in csv.DictReader(open(out))}
        self.assertIn("amplitude", rows["cheap_bad"]["front"])
        self.assertIn("amplitude", rows["dear_good"]["front"])
        self.assertNotIn("amplitude", rows["dear_bad"]["front"])
        self.assertIn("| TRT L=4.5 a0=8 tau0=2 |", p.stdout)


if __name__ == "__main__":
    unittest.main()
