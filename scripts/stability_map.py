#!/usr/bin/python3
"""Run stiff and extreme cases and record whether each stays stable (docs/stability.md).

usage: scripts/stability_map.py CASES OUT.csv [--jobs N] [--exe PATH] [--runs DIR]

CASES has the format of scripts/capsule_sweep.py (a tag, then `section.key=value` overrides of
data/scenes/capsule_shear.toml, or `scene=PATH`). Each case runs on one thread. A case is
  stable     the run finished and every sampled value is finite;
  stopped    the solver stopped it (its first error line is recorded: an input check, exit 2,
             or a run-time check such as a marker leaving the channel, exit 1);
  diverged   the run finished but some sampled value is not finite.
Recorded per case: the strain reached, the largest and the last Taylor D and a_max/a0, and the
wall time.
"""
import concurrent.futures as cf
import csv
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_sweep import ROOT, case_command, case_list_arguments, parse_cases  # noqa: E402

FIELDS = ["tag", "overrides", "status", "exit", "t_reached", "D_max", "D_last", "a_max_max", "wall_seconds",
          "message"]


def finite(rows, key):
    return all(math.isfinite(float(r[key])) for r in rows if r.get(key) not in (None, ""))


def run_case(exe, tag, sets, runs):
    cmd, out = case_command(exe, tag, sets, runs or os.path.join(ROOT, "runs/stability"))
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    rows = []
    ts = os.path.join(out, "timeseries.csv")
    if os.path.exists(ts):
        try:
            rows = [r for r in csv.DictReader(open(ts)) if r.get("taylor_D") not in (None, "")]
        except csv.Error:
            rows = []
    err = [ln for ln in p.stderr.strip().splitlines() if "error" in ln or "failure" in ln]
    if p.returncode != 0:
        status, message = "stopped", (err[-1] if err else p.stderr.strip()[-300:])
    elif not (finite(rows, "taylor_D") and finite(rows, "mu_sp")):
        status, message = "diverged", "non-finite sampled value"
    else:
        status, message = "stable", ""

    def col(key, f):
        v = [float(r[key]) for r in rows if math.isfinite(float(r[key]))]
        return f"{f(v):.4f}" if v else ""

    return {
        "tag": tag, "overrides": " ".join(sets), "status": status, "exit": p.returncode,
        "t_reached": rows[-1]["t"] if rows else "", "D_max": col("taylor_D", max),
        "D_last": col("taylor_D", lambda v: v[-1]), "a_max_max": col("a_max", max),
        "wall_seconds": f"{wall:.1f}", "message": message.replace("\n", " ")[:300],
    }


def main():
    a = case_list_arguments(__doc__, "runs/stability").parse_args()
    cases = parse_cases(a.cases)
    results = {}
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = {ex.submit(run_case, a.exe, tag, sets, a.runs): tag for tag, sets in cases}
        for f in cf.as_completed(futs):
            r = f.result()
            results[r["tag"]] = r
            print(f"{r['tag']}: {r['status']} (t {r['t_reached']}, D max {r['D_max']}, {r['wall_seconds']} s) "
                  f"{r['message']}", flush=True)
    with open(a.out, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=FIELDS)
        w.writeheader()
        for tag, _ in cases:
            w.writerow(results[tag])


if __name__ == "__main__":
    main()
