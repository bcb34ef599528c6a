#!/usr/bin/python3
"""scripts/sweep.py (docs/sweeps.md): the plan (one job-array index per case, stable order,
--array=0-(n-1), --requeue), the task script's choice run / resume / done with a fake rbcrheo that
records its arguments, the requeue near the time limit, malformed lists and arguments (exit 2,
nothing written), and a local run + analyze of two tiny cell-free cases with the real binary.

usage: test_sweep_script.py RBCRHEO [unittest arguments, e.g. SweepScript.testPlanWritesOneArrayTaskPerCase]
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts", "sweep.py")
RBCRHEO = None  # argv[1]

# Records each call (arguments one per line, then "--") in $FAKE_LOG; `run ... --out D` and
# `resume D` write D/summary.json, unless FAKE_SLEEP is set: then D/checkpoint.bin (with FAKE_CKPT=1)
# and sleep, to be stopped by the task's time-limit trap.
FAKE = r'''#!/bin/bash
rec=$(printf '%s\n' "$@" --)
{ flock 9; printf '%s\n' "$rec" >> "$FAKE_LOG"; } 9>> "$FAKE_LOG.lock"  # the plan checks cases in parallel
cmd=$1; out=
[ "$cmd" = resume ] && out=$2
while [ $# -gt 0 ]; do [ "$1" = --out ] && out=$2; shift; done
[ "$cmd" = info ] && exit 0
mkdir -p "$out"
if [ -n "${FAKE_SLEEP:-}" ]; then
  [ "${FAKE_CKPT:-0}" = 1 ] && echo ckpt > "$out/checkpoint.bin"
  touch "$FAKE_LOG.started"
  exec sleep "$FAKE_SLEEP"
fi
echo '{}' > "$out/summary.json"
'''

GRID = '''scene = "default"
set = ["cells.Ca0=0.05"]
periods = 12
[grid]
"shear.f_in" = [0.5, 1, 2]
"cells.phi" = [0.11, 0.41]
[[case]]
"shear.mode" = "steady"
"shear.t_end" = 50
'''
NAMES = ["f_in=0.5,phi=0.11", "f_in=0.5,phi=0.41", "f_in=1,phi=0.11", "f_in=1,phi=0.41", "f_in=2,phi=0.11",
         "f_in=2,phi=0.41", "mode=steady,t_end=50"]


def read(path):
    with open(path) as f:
        return f.read()


def sweep(*args, env=None):
    return subprocess.run(["/usr/bin/python3", SCRIPT] + list(args), capture_output=True, text=True, env=env)


def calls(log):
    """The fake's recorded calls, each a list of arguments."""
    if not os.path.exists(log):
        return []
    out, cur = [], []
    with open(log) as f:
        text = f.read()
    for line in text.splitlines():
        if line == "--":
            out.append(cur)
            cur = []
        else:
            cur.append(line)
    return out


class SweepScript(unittest.TestCase):
    def setUp(self):
        self.d = tempfile.mkdtemp(prefix="rbcrheo_sweep_")
        self.fake = os.path.join(self.d, "fake_rbcrheo")
        with open(self.fake, "w") as f:
            f.write(FAKE)
        os.chmod(self.fake, 0o755)
        self.log = os.path.join(self.d, "calls.log")
        self.env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "RBC_SWEEP"))}
        self.env["FAKE_LOG"] = self.log

    def tearDown(self):
        shutil.rmtree(self.d, ignore_errors=True)

    def write(self, name, text):
        p = os.path.join(self.d, name)
        with open(p, "w") as f:
            f.write(text)
        return p

    def task(self, out, k, **extra):
        env = dict(self.env, SLURM_ARRAY_TASK_ID=str(k), **extra)
        return subprocess.run(["bash", os.path.join(out, "sweep.slurm")], capture_output=True, text=True, env=env)

    def testPlanWritesOneArrayTaskPerCase(self):
        lst, out = self.write("grid.toml", GRID), os.path.join(self.d, "out")
        p = sweep("plan", lst, out, "--exe", self.fake, "--time", "01:30:00", "--partition", "gpu", "--backend", "gpu",
                  "--checkpoint-interval", "2", env=self.env)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = [l.split("\t") for l in read(os.path.join(out, "cases.tsv")).splitlines() if not l.startswith("#")]
        self.assertEqual([r[0] for r in rows], [str(i) for i in range(7)])
        self.assertEqual([r[1] for r in rows], NAMES)  # grid product (last key fastest), then [[case]]
        self.assertEqual(rows[0][2:], ["cells.Ca0=0.05", "shear.f_in=0.5", "cells.phi=0.11", "shear.t_end=24.0",
                                       "output.checkpoint_interval=2.0"])  # t_end = periods / f_in
        self.assertEqual(rows[6][2:], ["cells.Ca0=0.05", 'shear.mode="steady"', "shear.t_end=50",
                                       "output.checkpoint_interval=2.0"])  # steady: no periods rule
        s = read(os.path.join(out, "sweep.slurm"))
        for line in ("#SBATCH --array=0-6", "#SBATCH --requeue", "#SBATCH --time=01:30:00", "#SBATCH --partition=gpu",
                     "#SBATCH --gres=gpu:1", "#SBATCH --output=%s/logs/task-%%a.out" % out):
            self.assertIn(line + "\n", s)
        c = calls(self.log)
        self.assertEqual(len(c), 7)  # every case checked with `rbcrheo info` ...
        self.assertTrue(all(x[0] == "info" for x in c))  # ... and nothing run
        self.assertIn(["info", "default"] + sum((["--set", v] for v in rows[0][2:]), []), c)
        before = [read(os.path.join(out, f)) for f in ("cases.tsv", "sweep.slurm")]
        self.assertEqual(sweep("plan", lst, out, "--exe", self.fake, "--time", "01:30:00", "--partition", "gpu",
                               "--backend", "gpu", "--checkpoint-interval", "2", env=self.env).returncode, 0)
        self.assertEqual(before, [read(os.path.join(out, f)) for f in ("cases.tsv", "sweep.slurm")])
        # Another sweep's overrides under the same case names are refused (finished dirs would be reused).
        p = sweep("plan", self.write("other.toml", GRID.replace("Ca0=0.05", "Ca0=0.1")), out, "--exe", self.fake,
                  env=self.env)
        self.assertEqual(p.returncode, 2)
        self.assertIn("cells.Ca0=0.1", p.stderr)

    def testTaskRunsResumesOrSkips(self):
        lst, out = self.write("grid.toml", GRID), os.path.join(self.d, "out")
        self.assertEqual(sweep("plan", lst, out, "--exe", self.fake, "--checkpoint-interval", "2",
                               env=self.env).returncode, 0)
        os.remove(self.log)
        os.makedirs(os.path.join(out, NAMES[1]))
        self.write(os.path.join(out, NAMES[1], "checkpoint.bin"), "")
        os.makedirs(os.path.join(out, NAMES[2]))
        self.write(os.path.join(out, NAMES[2], "summary.json"), "")
        self.write(os.path.join(out, NAMES[2], "checkpoint.bin"), "")  # summary.json wins
        for k in (0, 1, 2):
            p = self.task(out, k)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        c = calls(self.log)
        self.assertEqual(len(c), 2, c)
        self.assertEqual(c[0], ["run", "default", "--set", "cells.Ca0=0.05", "--set", "shear.f_in=0.5", "--set",
                                "cells.phi=0.11", "--set", "shear.t_end=24.0", "--set", "output.checkpoint_interval=2.0",
                                "--overwrite", "--backend", "cpu", "--threads", "0", "--out",
                                os.path.join(out, NAMES[0])])
        self.assertEqual(c[1], ["resume", os.path.join(out, NAMES[1]), "--backend", "cpu", "--threads", "0"])
        self.assertTrue(os.path.exists(os.path.join(out, NAMES[0], "summary.json")))
        self.assertIn("task 2 %s: done" % NAMES[2], self.task(out, 2).stdout)
        p = self.task(out, 3, SLURM_CPUS_PER_TASK="4")  # threads from Slurm's allocation
        self.assertEqual(calls(self.log)[-1][-4:], ["--threads", "4", "--out", os.path.join(out, NAMES[3])])
        p = self.task(out, 7)
        self.assertEqual(p.returncode, 2)
        self.assertIn("no such case", p.stderr)

    def testTaskRequeuesNearTimeLimit(self):
        lst, out = self.write("grid.toml", GRID), os.path.join(self.d, "out")
        p = sweep("plan", lst, out, "--exe", self.fake, "--checkpoint-interval", "2", "--requeue-before", "120",
                  env=self.env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("#SBATCH --signal=B:USR1@120\n", read(os.path.join(out, "sweep.slurm")))
        bindir = os.path.join(self.d, "bin")
        os.makedirs(bindir)
        self.write("bin/scontrol", '#!/bin/sh\necho "$@" >> "$FAKE_LOG.scontrol"\n')
        os.chmod(os.path.join(bindir, "scontrol"), 0o755)
        for ckpt, requeued in (("1", True), ("0", False)):
            for f in (self.log + ".started", self.log + ".scontrol"):
                if os.path.exists(f):
                    os.remove(f)
            env = dict(self.env, SLURM_ARRAY_TASK_ID="0", SLURM_ARRAY_JOB_ID="77", FAKE_SLEEP="20", FAKE_CKPT=ckpt,
                       PATH=bindir + os.pathsep + self.env["PATH"])
            shutil.rmtree(os.path.join(out, NAMES[0]), ignore_errors=True)
            t = subprocess.Popen(["bash", os.path.join(out, "sweep.slurm")], env=env, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
            t0 = time.time()
            while not os.path.exists(self.log + ".started") and time.time() - t0 < 10:
                time.sleep(0.05)
            t.send_signal(signal.SIGUSR1)  # what Slurm sends --requeue-before seconds before the limit
            o, e = t.communicate(timeout=10)
            self.assertLess(time.time() - t0, 10, "the trap did not stop rbcrheo")
            self.assertEqual(t.returncode, 3, o + e)
            got = read(self.log + ".scontrol") if os.path.exists(self.log + ".scontrol") else ""
            self.assertEqual(got, "requeue 77_0\n" if requeued else "", o + e)

    def testMalformedListExitsTwo(self):
        bad = {
            "syntax": ('scene = "default"\n[grid\n"shear.f_in" = [1]\n', "line 2"),
            "unknown key": ('scene = "default"\n[grd]\n"shear.f_in" = [1]\n', "'grd'"),
            "not a list": ('scene = "default"\n[grid]\n"shear.f_in" = 0.5\n', "shear.f_in = 0.5"),
            "no section": ('scene = "default"\n[grid]\nf_in = [0.5]\n', "'f_in'"),
            "periods": ('scene = "default"\nperiods = -1\n[grid]\n"shear.f_in" = [1]\n', "periods = -1"),
            "periods without f_in": ('scene = "default"\nperiods = 3\n[grid]\n"cells.Ca0" = [0.1]\n', "needs shear.f_in"),
            "no scene": ('[grid]\n"shear.f_in" = [1]\n', "scene = None"),
            "missing scene file": ('scene = "nowhere.toml"\n[grid]\n"shear.f_in" = [1]\n', "nowhere.toml"),
            "bad set": ('scene = "default"\nset = ["cells.Ca0"]\n[grid]\n"shear.f_in" = [1]\n', "'cells.Ca0'"),
            "no cases": ('scene = "default"\n', "no cases"),
            "duplicate": ('scene = "default"\n[grid]\n"shear.f_in" = [1, 1.0]\n', "distinct"),
        }
        for what, (text, msg) in bad.items():
            out = os.path.join(self.d, "out_" + what.replace(" ", "_"))
            p = sweep("plan", self.write("bad.toml", text), out, "--exe", self.fake, env=self.env)
            self.assertEqual(p.returncode, 2, what + ": " + p.stdout + p.stderr)
            self.assertIn(msg, p.stderr, what)
            self.assertFalse(os.path.exists(out), what)
        lst = self.write("grid.toml", GRID)
        for args, msg in ((["run", "--jobs", "0"], "--jobs 0"), (["plan", "--time", "1 hour"], "--time '1 hour'"),
                          (["plan", "--checkpoint-interval", "-1"], "--checkpoint-interval -1"),
                          (["plan", "--requeue-before", "60"], "needs --checkpoint-interval"),
                          (["plan", "--backend", "cuda"], "invalid choice: 'cuda'")):
            out = os.path.join(self.d, "out_args")
            p = sweep(args[0], lst, out, "--exe", self.fake, *args[1:], env=self.env)
            self.assertEqual(p.returncode, 2, args)
            self.assertIn(msg, p.stderr, args)
            self.assertFalse(os.path.exists(out), args)
        # A value the scene schema refuses: `rbcrheo info` says so, exit 2, nothing written.
        out = os.path.join(self.d, "out_schema")
        p = sweep("plan", self.write("ca.toml", 'scene = "default"\n[grid]\n"cells.Ca0" = [0.05, -1]\n'), out,
                  "--exe", RBCRHEO, env=self.env)
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        self.assertIn("case 1 (Ca0=-1)", p.stderr)
        self.assertIn("cells.Ca0 = -1", p.stderr)
        self.assertFalse(os.path.exists(out))

    def testLocalRunThenAnalyze(self):
        # Two cell-free cases of 3 periods (strain 1.5 and 0.6): well under a second each.
        lst = self.write("tiny.toml", 'scene = "default"\nset = ["cells.count=0", "output.vtk=false", '
                                      '"shear.samples_per_period=48"]\nperiods = 3\n[grid]\n"shear.f_in" = [2, 5]\n')
        out = os.path.join(self.d, "out")
        run = ["run", lst, out, "--jobs", "2", "--exe", RBCRHEO, "--checkpoint-interval", "0.5"]
        p = sweep(*run, env=self.env)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        for n in ("f_in=2", "f_in=5"):
            self.assertTrue(os.path.exists(os.path.join(out, n, "summary.json")), n)
            self.assertTrue(os.path.exists(os.path.join(out, n, "checkpoint.bin")), n)
        self.assertIn("t_end = 0.6", read(os.path.join(out, "f_in=5", "scene.toml")))
        os.remove(os.path.join(out, "f_in=2", "summary.json"))  # as if stopped after its checkpoint at t = 1
        p = sweep("analyze", out, "--exe", RBCRHEO, env=self.env)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("unfinished, skipped: case 0 f_in=2: checkpoint.bin (resumable)", p.stdout)
        self.assertEqual(len(list(csv.DictReader(read(os.path.join(out, "sweep_results.csv")).splitlines()))), 1)
        p = sweep(*run, env=self.env)  # the interrupted sweep goes on
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertRegex(p.stdout, r"0 f_in=2 +resume .* ok")
        self.assertRegex(p.stdout, r"1 f_in=5 +done .* ok")
        p = sweep("analyze", out, "--exe", RBCRHEO, env=self.env)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        rows = list(csv.DictReader(read(os.path.join(out, "sweep_results.csv")).splitlines()))
        self.assertEqual([(r["index"], r["name"], r["shear.f_in"]) for r in rows], [("0", "f_in=2", "2"), ("1", "f_in=5", "5")])
        self.assertEqual([float(r["f_in"]) for r in rows], [2.0, 5.0])
        self.assertTrue(all(r["output_column"] == "wall_stress" and float(r["amplitude"]) > 1 for r in rows), rows)
        self.assertTrue(os.path.getsize(os.path.join(out, "sweep_figure.png")) > 1000)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    RBCRHEO = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
