#!/usr/bin/python3
"""Run stiff and extreme cases and record whether each stays stable, and how accurate it is
(docs/stability.md, sections 2-3 and "A map of accuracy, not only of divergence").

usage: scripts/stability_map.py CASES OUT.csv [--jobs N] [--exe PATH] [--runs DIR] [--backend B] [--missing]

CASES has the format of scripts/capsule_sweep.py (a tag, then `section.key=value` overrides of
data/scenes/capsule_shear.toml, or `scene=PATH`). Each case runs on one thread, on the reference
backend unless --backend says otherwise (cpu gives the same bits, README.md). With --missing a
case that has a record of an earlier run of the same command by the same build (`earlier_run`) is
read, not rerun, so a case list can grow without rerunning it. A case is
  stable        the run finished and every sampled value is finite;
  stopped       the solver stopped it (its first error line is recorded: an input check, exit 2,
                or a run-time check such as a marker leaving the channel, exit 1);
  not packable  an input check of exit 2 that the random placement could not pack the requested
                phi (docs/method/08-dense-packing.md); its message gives the largest phi reached;
  diverged      the run finished but some sampled value is not finite.
Recorded per case: the strain reached, the largest and the last Taylor D and a_max/a0, and the
wall time; and, for the accuracy map,
  D_mean        mean Taylor D over the `quality` window of summary.json (t >= t_end/2), from
                timeseries.csv (summary.json holds only the last row's D);
  D_ref, D_err_pct, ref_source   the reference D of `reference_D` and 100 (D_mean - D_ref)/D_ref;
  fluct_D_pct, fluct_mu_sp_pct   summary.json quality.fluctuation of taylor_D and mu_sp, in %;
  quality_warning   the observables that the run warned about (quality.warnings, > 2%);
  steps, loop_seconds, s_per_strain   time steps, wall time of the time loop and that per unit
                strain, from summary.json (finished runs only).
"""
import concurrent.futures as cf
import csv
import functools
import json
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_sweep import ROOT, case_command, case_list_arguments, load_toml, parse_cases  # noqa: E402

FIELDS = ["tag", "overrides", "status", "exit", "t_reached", "D_max", "D_last", "a_max_max", "wall_seconds",
          "message",
          # accuracy map (docs/stability.md, "A map of accuracy, not only of divergence")
          "law", "C", "Ca0", "lambda", "tau0", "a0_nodes", "mode", "f_in", "phi", "cells", "delta_kernel",
          "t_end", "D_mean", "D_ref", "ref_source", "D_err_pct", "fluct_D_pct", "fluct_mu_sp_pct",
          "quality_warning", "steps", "loop_seconds", "s_per_strain"]

BI_CSV = os.path.join(ROOT, "data/validation/capsule_bi_literature.csv")
# Small-deformation theory holds to a few % only at small Ca0: at Ca0 = 0.075 the boundary-integral
# D of Ramanujan & Pozrikidis (1998) is already 4% below (25/12) Ca0 (capsule_bi_literature.md),
# so beyond 0.1 the theory's own error reaches the 5% this map tests for.
SMALL_CA0_LIMIT = 0.1


def reference_D(sc):
    """Reference steady Taylor D for the resolved scene `sc`, as (D, source), or (None, why not).

    One initially spherical capsule without bending in steady shear (unbounded references: the
    box's walls are part of the error measured).
      neo-Hookean, lambda = 1, Ca0 of a row of capsule_bi_literature.csv: that row's boundary-
        integral D (Ramanujan & Pozrikidis 1998, Ca0 = 3 Ca_published; docs/accuracy.md);
      otherwise Ca0 <= SMALL_CA0_LIMIT: D = (5/4)(2 + 3C)/(1 + 2C) Ca0 (Barthes-Biesel & Rallison
        1981, O(Ca), independent of lambda); neo-Hookean is C = 1 there (K = 3 Gs): (25/12) Ca0.
    """
    cells, shear = sc.get("cells", {}), sc.get("shear", {})
    if shear.get("mode") != "steady":
        return None, "oscillatory: no steady D"
    if cells.get("count", 0) != 1 or cells.get("shape") != "sphere" or float(cells.get("kb", 0)) != 0.0:
        return None, "not one spherical capsule without bending"
    law, Ca0, lam = cells.get("law"), float(cells["Ca0"]), float(cells.get("lambda", 1))
    if law == "neo-hookean" and lam == 1.0:
        for r in csv.DictReader(open(BI_CSV)):
            if r["law"] == "neo-hookean" and math.isclose(float(r["Ca0_Gs"]), Ca0, rel_tol=1e-9):
                return float(r["D"]), "RP98 boundary integral"
    if Ca0 <= SMALL_CA0_LIMIT:
        C = 1.0 if law == "neo-hookean" else float(cells["C"])
        return 1.25 * (2 + 3 * C) / (1 + 2 * C) * Ca0, "BB&R81 small deformation"
    return None, f"Ca0 > {SMALL_CA0_LIMIT} and no boundary-integral value"


def finite(rows, key):
    return all(math.isfinite(float(r[key])) for r in rows if r.get(key) not in (None, ""))


def scene_of(out, sets):
    """The resolved scene.toml of the run, or the overrides alone where none was written (exit 2)."""
    path = os.path.join(out, "scene.toml")
    if os.path.exists(path):
        return load_toml(path)
    sc = {}
    for s in sets:
        if "=" in s and "." in s.split("=", 1)[0]:
            k, v = s.split("=", 1)
            sec, key = k.split(".", 1)
            try:
                v = float(v)
            except ValueError:
                pass
            sc.setdefault(sec, {})[key] = v
    return sc


def g(v):
    """A scene value as written in the case list (10, not 10.0)."""
    return f"{v:g}" if isinstance(v, (int, float)) and not isinstance(v, bool) else v


def accuracy(out, sets, rows, status, log):
    """The accuracy-map columns of one case (see the module docstring)."""
    sc = scene_of(out, sets)
    cells, fluid, shear, dom = (sc.get(k, {}) for k in ("cells", "fluid", "shear", "domain"))
    r = {"law": cells.get("law", ""), "C": cells.get("C", ""), "Ca0": cells.get("Ca0", ""),
         "lambda": cells.get("lambda", ""), "tau0": fluid.get("tau0", ""), "a0_nodes": dom.get("a0_nodes", ""),
         "mode": shear.get("mode", ""), "f_in": shear.get("f_in", "") if shear.get("mode") == "oscillatory" else "",
         "phi": cells.get("phi", ""), "cells": "".join(re.findall(r"^\s*cells\s+(\d+)\s", log, re.M)[:1]), "delta_kernel": cells.get("delta_kernel", ""),
         "t_end": shear.get("t_end", "")}
    r = {k: g(v) for k, v in r.items()}
    if not r["cells"] and cells.get("count") == 1:
        r["cells"] = "1"
    if not r["cells"] and re.search(r"did not pack (\d+) cells", log):  # the count requested
        r["cells"] = re.search(r"did not pack (\d+) cells", log).group(1)
    sj = os.path.join(out, "summary.json")
    if status != "stable" or not os.path.exists(sj):
        return r  # cost of an unfinished run: wall_seconds and t_reached
    j = json.load(open(sj))
    q = j.get("quality") or {}
    fl = q.get("fluctuation") or {}
    t_from = q.get("t_from", float(rows[-1]["t"]) / 2)
    D = [float(x["taylor_D"]) for x in rows if float(x["t"]) >= t_from]
    D_mean = sum(D) / len(D) if D else float("nan")
    D_ref, src = reference_D(sc)
    t_end = float(shear.get("t_end", rows[-1]["t"]))
    warned = [w.split()[0] for w in q.get("warnings", [])]
    r.update({
        "D_mean": f"{D_mean:.5f}", "D_ref": f"{D_ref:.5f}" if D_ref else "", "ref_source": src,
        "D_err_pct": f"{100 * (D_mean - D_ref) / D_ref:.2f}" if D_ref else "",
        "fluct_D_pct": f"{100 * fl['taylor_D']:.3f}" if fl.get("taylor_D") is not None else "",
        "fluct_mu_sp_pct": f"{100 * fl['mu_sp']:.3f}" if fl.get("mu_sp") is not None else "",
        "quality_warning": " ".join(warned), "steps": j["steps"], "loop_seconds": f"{j['wall_seconds']:.1f}",
        "s_per_strain": f"{j['wall_seconds'] / t_end:.2f}",
    })
    return r


@functools.lru_cache(maxsize=None)
def build_of(exe):
    """`git describe` of the build, as `rbcrheo --version` prints it (and provenance.git holds)."""
    m = re.search(r"\((\S+)\)", subprocess.run([exe, "--version"], capture_output=True, text=True).stdout)
    return m.group(1) if m else ""


def earlier_run(cmd, out):
    """With --missing: the record of an earlier run of exactly this command by this build, or (None, None).

    The record is OUT.stability_map.json, written after every run; a finished run without one
    (from before the record existed) is taken from its summary.json when the command line and the
    build there are the same, with the time loop's wall time for the process's. The build is told
    by `git describe` only (a -dirty build is not told from another -dirty build of the same commit).
    """
    rec = out + ".stability_map.json"
    if os.path.exists(rec):
        j = json.load(open(rec))
        if j["command"] == cmd and j.get("build") == build_of(cmd[0]):
            return subprocess.CompletedProcess(cmd, j["exit"], j["stdout"], j["stderr"]), j["wall"]
    sj = os.path.join(out, "summary.json")
    if os.path.exists(sj):
        j = json.load(open(sj))
        pv = j.get("provenance", {})
        if pv.get("command_line") == " ".join(cmd) and pv.get("git") == build_of(cmd[0]):
            ci = os.path.join(out, "cells_initial.csv")
            n = sum(1 for _ in open(ci)) - 1 if os.path.exists(ci) else 0
            return subprocess.CompletedProcess(cmd, 0, f"  cells {n} (cells_initial.csv)\n", ""), j["wall_seconds"]
    return None, None


def run_case(exe, tag, sets, runs, backend="reference", missing=False):
    cmd, out = case_command(exe, tag, sets, runs or os.path.join(ROOT, "runs/stability"), backend)
    p, wall = earlier_run(cmd, out) if missing else (None, None)
    if p is None:
        t0 = time.time()
        p = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.time() - t0
        with open(out + ".stability_map.json", "w") as fh:  # beside the run directory, for --missing
            json.dump({"command": cmd, "build": build_of(exe), "exit": p.returncode, "wall": wall,
                       "stdout": p.stdout, "stderr": p.stderr}, fh)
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
        if p.returncode == 2 and "did not pack" in message:
            status = "not packable"
            message = message[message.find("the largest reached"):] if "the largest reached" in message else message
    elif not (finite(rows, "taylor_D") and finite(rows, "mu_sp")):
        status, message = "diverged", "non-finite sampled value"
    else:
        status, message = "stable", ""

    def col(key, f):
        v = [float(r[key]) for r in rows if math.isfinite(float(r[key]))]
        return f"{f(v):.4f}" if v else ""

    t_stop = re.search(r"instability at t = ([0-9.eE+-]+)", message)
    res = {
        "tag": tag, "overrides": " ".join(sets), "status": status, "exit": p.returncode,
        "t_reached": rows[-1]["t"] if rows else (t_stop.group(1) if t_stop else ""), "D_max": col("taylor_D", max),
        "D_last": col("taylor_D", lambda v: v[-1]), "a_max_max": col("a_max", max),
        "wall_seconds": f"{wall:.1f}", "message": message.replace("\n", " ")[:300],
    }
    res.update(accuracy(out, sets, rows, status, p.stdout + p.stderr))
    return res


def main():
    ap = case_list_arguments(__doc__, "runs/stability")
    ap.add_argument("--backend", default="reference", choices=["reference", "cpu", "gpu"])
    ap.add_argument("--missing", action="store_true",
                    help="run only the cases without a record of an earlier run of the same command")
    a = ap.parse_args()
    cases = parse_cases(a.cases)
    results = {}
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = {ex.submit(run_case, a.exe, tag, sets, a.runs, a.backend, a.missing): tag for tag, sets in cases}
        for f in cf.as_completed(futs):
            r = f.result()
            results[r["tag"]] = r
            print(f"{r['tag']}: {r['status']} (t {r['t_reached']}, D max {r['D_max']}, D mean {r.get('D_mean') or '-'}, "
                  f"err {r.get('D_err_pct') or '-'}%, fluct D {r.get('fluct_D_pct') or '-'}%, {r['wall_seconds']} s) "
                  f"{r['message']}", flush=True)
    with open(a.out, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=FIELDS)
        w.writeheader()
        for tag, _ in cases:
            w.writerow(results[tag])


if __name__ == "__main__":
    main()
