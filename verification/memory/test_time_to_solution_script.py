#!/usr/bin/python3
"""scripts/gpu_time_to_solution.py (docs/gpu-performance.md, "Time to solution"): the step-time model on a scene whose
counts `rbcrheo info --json` gives, against the model's formula worked by hand from a model file written
here (t_node = 1e-6 ms, t_marker = 1e-4 ms, FP32 storage at 3/4 of the lattice part and FP32
arithmetic at 1/2, and a run of 1e5 nodes and
1e4 markers at 1.6 ms a step, so t_0 = 1.6 - 0.1 - 1.0 = 0.5 ms), a scene the solver refuses at that
resolution reported as such, and a model whose run is faster than its parts refused.

usage: test_time_to_solution_script.py RBCRHEO [unittest arguments]
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts", "gpu_time_to_solution.py")
EXE = sys.argv.pop(1)

MODEL = """quantity,value,unit,card,commit,date,source
fluid_step_fp64,1.0,ms,test card,0000000,2026-01-01,test
fluid_nodes,1000000,nodes,test card,0000000,2026-01-01,test
coupled_step_fp64,11.0,ms,test card,0000000,2026-01-01,test
coupled_markers,100000,membrane nodes,test card,0000000,2026-01-01,test
fluid_step_fp32,0.75,ms,test card,0000000,2026-01-01,test
fluid_step_fp32_arithmetic,0.5,ms,test card,0000000,2026-01-01,test
run_step_fp64,1.6,ms,test card,0000000,2026-01-01,test
run_nodes,100000,nodes,test card,0000000,2026-01-01,test
run_markers,10000,membrane nodes,test card,0000000,2026-01-01,test
"""


def info(sets):
    cmd = [EXE, "info", "default", "--json"] + [x for s in sets for x in ("--set", s)]
    return json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)


class TimeToSolution(unittest.TestCase):
    def run_script(self, d, *sets, model_text=MODEL, check=True):
        model = os.path.join(d, "model.csv")
        with open(model, "w") as f:
            f.write(model_text)
        out = os.path.join(d, "rows.csv")
        cmd = [sys.executable, SCRIPT, "default", "--exe", EXE, "--model", model, "--a0", "4", "--csv", out,
               "--markdown", os.path.join(d, "t.md")]
        for s in sets:
            cmd += ["--set", s]
        r = subprocess.run(cmd, check=check, capture_output=True, text=True)
        if not check:
            return r
        with open(out) as f:
            return list(csv.DictReader(f))

    def testStepTimeIsTheModelOnTheScenesCounts(self):
        with tempfile.TemporaryDirectory() as d:
            rows = self.run_script(d)
        j = info(["domain.a0_nodes=4", "cells.mesh_level=2"])
        N, M, steps = j["lattice"]["nodes"], j["cells"] * j["nodes_per_cell"], j["total_steps"]
        fp64 = next(r for r in rows if r["precision"] == "fp64")
        fp32 = next(r for r in rows if r["precision"] == "fp32")
        t64 = 0.5 + 1e-6 * N + 1e-4 * M  # t_0 + t_node N + t_marker M, t_marker = (11 - 1) ms / 1e5
        fp32a = next(r for r in rows if r["precision"] == "fp32-arithmetic")
        t32 = 0.5 + 0.75e-6 * N + 1e-4 * M
        t32a = 0.5 + 0.5e-6 * N + 1e-4 * M
        self.assertAlmostEqual(float(fp64["ms_per_step"]), t64, places=12)
        self.assertAlmostEqual(float(fp32["ms_per_step"]), t32, places=12)
        self.assertAlmostEqual(float(fp32a["ms_per_step"]), t32a, places=12)
        self.assertEqual(fp32a["gpu_memory_gb"], fp32["gpu_memory_gb"])  # both store 4-byte populations
        self.assertAlmostEqual(float(fp64["gpu_minutes"]), steps * t64 / 6e4, places=12)
        self.assertEqual(int(fp64["steps"]), steps)
        self.assertAlmostEqual(float(fp64["gpu_memory_gb"]), j["gpu_memory_gb"], places=12)
        self.assertAlmostEqual(float(fp64["gpu_memory_gb"]) - float(fp32["gpu_memory_gb"]), 152 * N * 1e-9, places=12)

    def testARefusedSceneIsReportedNotTimed(self):
        with tempfile.TemporaryDirectory() as d:
            rows = self.run_script(d, "cells.count=0", "cells.phi=0.9")
            text = open(os.path.join(d, "t.md")).read()
        self.assertTrue(all(r["refused"] for r in rows))
        self.assertIn("cannot run at this a0", text)

    def testARunFasterThanItsPartsIsRefused(self):
        with tempfile.TemporaryDirectory() as d:
            r = self.run_script(d, model_text=MODEL.replace("run_step_fp64,1.6,", "run_step_fp64,1.0,"), check=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("faster than its lattice and membrane parts", r.stderr)


if __name__ == "__main__":
    unittest.main()
