#!/usr/bin/python3
"""Run a list of capsule cases and collect their steady observables into one CSV.

usage: scripts/capsule_sweep.py CASES OUT.csv [--jobs N] [--exe PATH] [--backend cpu|reference|gpu] [--runs DIR]

CASES is a text file, one case per line: a tag, then `section.key=value` overrides of
data/scenes/capsule_shear.toml (or `scene=PATH` to start from another scene), e.g.
    nh_ca0.1  cells.Ca0=0.1 shear.t_end=8
Blank lines and lines starting with # are skipped. Each case runs on one thread
(--threads 1, so wall times compare) into runs/sweep/<tag> (or DIR/<tag>); N cases run at once.
With --backend gpu the cases run on the CUDA solver (one at a time is best: they share the card).

Steady values are the means over the last unit of strain; `drift` is the change of D between
the last two units of strain (how far from steady the run still is). phi = V_cell / lattice
volume for one cell: V_cell = 4/3 pi a0^3 for a sphere (the nominal capsule of radius a0, as the
boundary-integral literature normalises), the reference mesh's enclosed volume for an RBC
(`rbcrheo mesh --shape S --level L --json`).
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import subprocess
import sys
try:
    import tomllib
except ImportError:  # Python < 3.11: the resolved scene.toml is flat "key = value" sections
    tomllib = None

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIELDS = ["tag", "law", "C", "Ca0", "lambda", "a0_nodes", "mesh_level", "Re", "tau0", "collision", "backend", "t_end", "steps",
          "wall_seconds", "phi", "taylor_D", "drift", "theta_over_pi", "a_max", "mu_sp",
          "mu_sp_over_phi", "N1", "N2", "wall_stress", "wall_spreading"]


def parse_cases(path):
    cases = []
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        tag, *sets = line.split()
        cases.append((tag, sets))
    return cases


def load_toml(path):
    if tomllib:
        return tomllib.load(open(path, "rb"))
    out, sec = {}, None
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if line.startswith("[") and line.endswith("]"):
            sec = out.setdefault(line[1:-1], {})
        elif "=" in line:
            k, v = (t.strip() for t in line.split("=", 1))
            v = v.strip('"')
            try:
                v = float(v) if any(c in v for c in ".e") else int(v)
            except ValueError:
                pass
            (sec if sec is not None else out)[k] = v
    return out


def window_mean(rows, key, t0, t1):
    v = [float(r[key]) for r in rows if t0 < float(r["t"]) <= t1]
    return sum(v) / len(v) if v else float("nan")


def case_command(exe, tag, sets, runs, backend="reference"):
    """The rbcrheo command line of one case (one thread) and its run directory."""
    scene = os.path.join(ROOT, "data/scenes/capsule_shear.toml")
    overrides = []
    for s in sets:
        if s.startswith("scene="):
            scene = os.path.join(ROOT, s.split("=", 1)[1])
        else:
            overrides += ["--set", s]
    out = os.path.join(runs, tag)
    # --overwrite: a rerun of the sweep replaces the case's earlier run (docs/reliability.md)
    return [exe, "run", scene, *overrides, "--threads", "1", "--backend", backend, "--quiet", "--overwrite",
            "--out", out], out


def cell_volume(exe, shape, level):
    """Volume of one cell [a0^3]: the sphere's 4/3 pi, or the RBC reference mesh's (see above)."""
    if shape in (None, "sphere"):
        return 4.0 / 3.0 * math.pi
    p = subprocess.run([exe, "mesh", "--shape", shape, "--level", str(level), "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"mesh --shape {shape}: exit {p.returncode}: {p.stderr.strip()}")
    return json.loads(p.stdout)["volume"]


def run_case(exe, tag, sets, backend="reference", runs=None):
    cmd, out = case_command(exe, tag, sets, runs or os.path.join(ROOT, "runs/sweep"), backend)
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{tag}: exit {p.returncode}: {p.stderr.strip()}")
    j = json.load(open(os.path.join(out, "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
    sc = load_toml(os.path.join(out, "scene.toml"))  # the resolved scene
    t_end = float(rows[-1]["t"])
    lat = j["lattice"]
    a0 = lat["a0_nodes"]
    cells_sc = sc.get("cells", {})
    phi = cell_volume(exe, cells_sc.get("shape"), cells_sc.get("mesh_level", 4)) * a0 ** 3 / lat["nodes"]
    D = window_mean(rows, "taylor_D", t_end - 1, t_end)
    D_prev = window_mean(rows, "taylor_D", t_end - 2, t_end - 1)
    mu = window_mean(rows, "mu_sp", t_end - 1, t_end)
    cells = sc.get("cells", {})
    return {
        "tag": tag, "law": cells.get("law"), "C": cells.get("C"), "Ca0": cells.get("Ca0"),
        "lambda": cells.get("lambda"), "a0_nodes": a0, "mesh_level": cells.get("mesh_level"),
        "Re": sc.get("fluid", {}).get("Re"), "tau0": sc.get("fluid", {}).get("tau0"),
        "collision": sc.get("fluid", {}).get("collision", "bgk"), "backend": j["backend"], "t_end": t_end, "steps": j["steps"],
        "wall_seconds": round(j["wall_seconds"], 1), "phi": f"{phi:.6g}",
        "taylor_D": f"{D:.6f}", "drift": f"{D - D_prev:.2e}",
        "theta_over_pi": f"{window_mean(rows, 'theta', t_end - 1, t_end) / math.pi:.5f}",
        "a_max": f"{window_mean(rows, 'a_max', t_end - 1, t_end):.5f}",
        "mu_sp": f"{mu:.6f}", "mu_sp_over_phi": f"{mu / phi:.4f}",
        "N1": f"{window_mean(rows, 'N1', t_end - 1, t_end):.6f}",
        "N2": f"{window_mean(rows, 'N2', t_end - 1, t_end):.6f}",
        "wall_stress": f"{window_mean(rows, 'wall_stress', t_end - 1, t_end):.6f}",
        "wall_spreading": cells.get("wall_spreading", "mirror"),
    }


def case_list_arguments(doc, default_runs):
    """The arguments every case-list runner takes: CASES OUT.csv --jobs --exe --runs."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases")
    ap.add_argument("out")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    ap.add_argument("--runs", default=None, help=f"run directories go under DIR (default {default_runs})")
    return ap



def write_rows(path, fields, cases, results):
    """The results as a CSV, one row per case that has one, in the case list's order."""
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        for tag, _ in cases:
            if tag in results:
                w.writerow(results[tag])

def main():
    ap = case_list_arguments(__doc__, "runs/sweep")
    ap.add_argument("--backend", default="cpu", choices=["cpu", "reference", "gpu"])
    a = ap.parse_args()
    cases = parse_cases(a.cases)
    results = {}
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = {ex.submit(run_case, a.exe, tag, sets, a.backend, a.runs): tag for tag, sets in cases}
        for f in cf.as_completed(futs):
            tag = futs[f]
            try:
                results[tag] = f.result()
                r = results[tag]
                print(f"{tag}: D {r['taylor_D']} (drift {r['drift']}) theta/pi {r['theta_over_pi']} "
                      f"mu_sp/phi {r['mu_sp_over_phi']} in {r['wall_seconds']} s", flush=True)
            except Exception as e:  # keep the other cases going, report at the end
                print(f"FAILED {e}", file=sys.stderr, flush=True)
    write_rows(a.out, FIELDS, cases, results)
    missing = [t for t, _ in cases if t not in results]
    if missing:
        sys.exit(f"{len(missing)} case(s) failed: {' '.join(missing)}")


if __name__ == "__main__":
    main()
