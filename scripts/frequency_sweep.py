#!/usr/bin/python3
"""A frequency sweep: one oscillatory run per input frequency, then `rbcrheo analyze` over all of
them (|mu_sp|amp, delta, eta', eta'' against f_in, and the power law of eta''; paper Fig. 5(f)).

usage: scripts/frequency_sweep.py SCENE OUTDIR --f-in F [F ...] [--periods N] [--samples-per-period S]
                                  [--set section.key=value ...] [--jobs J] [--exe PATH] [--backend cpu|reference|gpu]

SCENE is a scene file or `default`. Each frequency F runs SCENE in oscillatory mode with
shear.f_in = F and shear.t_end = N / F (N whole periods, default 12) into OUTDIR/f_<F>, on one
thread (J runs at once, default 1); --set overrides apply to every run. Every run is checked
with `rbcrheo info` first: a bad key or value exits with code 2 and nothing is run or written.
Then `rbcrheo analyze OUTDIR/f_* --out-dir OUTDIR` writes OUTDIR/sweep.csv and the sweep plot.
"""
import argparse
import concurrent.futures as cf
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("outdir")
    ap.add_argument("--f-in", type=float, nargs="+", required=True)
    ap.add_argument("--periods", type=float, default=12)
    ap.add_argument("--samples-per-period", type=int, default=48)
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    ap.add_argument("--backend", default="cpu", choices=["cpu", "reference", "gpu"])
    a = ap.parse_args()
    if a.periods <= 0 or a.jobs < 1:
        print("frequency_sweep: --periods must be > 0 and --jobs >= 1 (got %g, %d)" % (a.periods, a.jobs),
              file=sys.stderr)
        return 2
    if not os.path.exists(a.exe):
        print("frequency_sweep: %s not found (build first: cmake --preset release && cmake --build --preset release)"
              % a.exe, file=sys.stderr)
        return 2

    def sets_for(f):
        s = ['shear.mode="oscillatory"', "shear.f_in=%r" % f, "shear.t_end=%r" % (a.periods / f),
             "shear.samples_per_period=%d" % a.samples_per_period] + a.sets
        return [x for kv in s for x in ("--set", kv)]

    for f in a.f_in:  # validate every run before any is started
        p = subprocess.run([a.exe, "info", a.scene] + sets_for(f), capture_output=True, text=True)
        if p.returncode != 0:
            sys.stderr.write("frequency_sweep: f_in = %g: %s" % (f, p.stderr or p.stdout))
            return 2

    def one(f):
        out = os.path.join(a.outdir, "f_%g" % f)
        t0 = time.time()
        p = subprocess.run([a.exe, "run", a.scene, "--threads", "1", "--quiet", "--backend", a.backend, "--overwrite",
                            "--out", out]
                           + sets_for(f), capture_output=True, text=True)
        return f, out, p.returncode, time.time() - t0, p.stderr[-2000:]

    os.makedirs(a.outdir, exist_ok=True)
    dirs, failed = [], 0
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for f, out, rc, dt, err in ex.map(one, a.f_in):
            print("f_in = %-8g strain %-8g %7.1f s  %s" % (f, a.periods / f, dt, "ok" if rc == 0 else "FAILED (%d)" % rc),
                  flush=True)
            if rc == 0:
                dirs.append(out)
            else:
                failed += 1
                sys.stderr.write(err)
    if not dirs:
        return 1
    p = subprocess.run([a.exe, "analyze"] + dirs + ["--out-dir", a.outdir])
    return 1 if failed or p.returncode else 0


if __name__ == "__main__":
    sys.exit(main())
