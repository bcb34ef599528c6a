#!/usr/bin/python3
"""Sweeps of independent cases: a Slurm job array over a sweep list, or the same cases locally,
then `rbcrheo analyze` over the finished ones and the paper's six-panel frequency figure
(Fig. 5, fig:hct01ca005lam5). Chapter: docs/sweeps.md.

usage:
  scripts/sweep.py plan LIST OUTDIR [--exe PATH] [--backend cpu|reference|gpu] [--checkpoint-interval STRAIN]
                        [--time HH:MM:SS] [--partition P] [--gpus N] [--cpus N] [--requeue-before SECONDS]
  scripts/sweep.py run LIST OUTDIR --jobs N [the options of plan]
  scripts/sweep.py analyze OUTDIR [--exe PATH]

LIST is a TOML file:
    scene = "data/scenes/rbc_saos.toml"    # or "default"; a relative path is relative to the current directory
    set = ["cells.Ca0=0.05"]               # --set overrides applied to every case (optional)
    periods = 12                           # optional: oscillatory cases get shear.t_end = periods / f_in
    name = "phi-sweep"                     # optional: the Slurm job name (default: the file's name)
    [grid]                                 # the cases are the Cartesian product, last key fastest
    "shear.f_in" = [0.5, 1, 2, 5]
    "cells.phi"  = [0.11, 0.41]
    [[case]]                               # optional: extra single cases after the grid's
    "shear.mode" = "steady"
    "shear.t_end" = 50

`plan` writes OUTDIR/cases.tsv (index, name, the --set overrides of each case) and
OUTDIR/sweep.slurm (#SBATCH --array=0-(n-1), --requeue). Each task of the array, and each case of
`run`, does: OUTDIR/<name>/summary.json exists -> done; else checkpoint.bin exists -> `rbcrheo resume`;
else `rbcrheo run SCENE --set ... --out OUTDIR/<name>`. So a requeued or interrupted sweep goes on.
`run` writes the same plan and runs the tasks locally, N at a time, one thread each.
Every case is checked with `rbcrheo info` first: a bad key or value exits 2 and nothing is written.
`analyze` writes OUTDIR/sweep_results.csv (one row per finished case) and OUTDIR/sweep_figure.png.
Bad arguments or a malformed list exit 2 with a message naming the key, the value and what is allowed.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # the sweep_*.py modules beside this script
from sweep_figure import analyze  # noqa: E402
from sweep_list import SweepError  # noqa: E402
from sweep_slurm import plan, run_local  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_EXE = os.path.join(ROOT, "build/release/apps/rbcrheo")


class Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's own errors exit 2 as well; name the command
        self.print_usage(sys.stderr)
        sys.stderr.write("sweep: error: %s\n" % message)
        sys.exit(2)


def main():
    ap = Parser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True, parser_class=Parser)
    for cmd in ("plan", "run"):
        p = sub.add_parser(cmd, help="write cases.tsv and sweep.slurm" + (" and run the cases here" if cmd == "run" else ""))
        p.add_argument("list", help="sweep list (TOML; docs/sweeps.md)")
        p.add_argument("outdir")
        p.add_argument("--exe", default=DEFAULT_EXE, help="rbcrheo (default: build/release/apps/rbcrheo)")
        p.add_argument("--backend", default="cpu", choices=["cpu", "reference", "gpu"])
        p.add_argument("--checkpoint-interval", type=float, metavar="STRAIN",
                       help="strain between checkpoints (output.checkpoint_interval): a requeued case resumes")
        p.add_argument("--time", help="Slurm time limit per task, e.g. 12:00:00")
        p.add_argument("--partition")
        p.add_argument("--gpus", type=int, help="GPUs per task (#SBATCH --gres=gpu:N; default 1 with --backend gpu)")
        p.add_argument("--cpus", type=int, help="CPUs per task (#SBATCH --cpus-per-task; OpenMP threads)")
        p.add_argument("--requeue-before", type=int, metavar="SECONDS",
                       help="requeue a task this long before its time limit (#SBATCH --signal=B:USR1@SECONDS)")
        if cmd == "run":
            p.add_argument("--jobs", type=int, default=1, help="cases at once (one thread each)")
    p = sub.add_parser("analyze", help="rbcrheo analyze over the finished cases, sweep_results.csv, sweep_figure.png")
    p.add_argument("outdir")
    p.add_argument("--exe", default=DEFAULT_EXE)
    a = ap.parse_args()
    try:
        if a.cmd == "plan":
            plan(a)
            return 0
        return run_local(a) if a.cmd == "run" else analyze(a)
    except SweepError as e:
        print("sweep: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
