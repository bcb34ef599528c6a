#!/usr/bin/env python3
"""Error and cost of cells.update_every = k against k = 1 (docs/method/09-multirate.md).

Runs one scene at each k (every other key as the scene has it, plus --set overrides) and reads
each run's summary.json: the capsule's final D and mu_sp (steady shear), or |mu_sp|amp, delta,
eta' and eta'' (oscillatory shear), and the wall seconds. The error of each quantity is its
relative deviation from the k = 1 run (the paper's scheme on the same lattice), so it isolates
what the update cycle adds; the cell stages' share of the step is what k divides.

    scripts/update_every_error.py data/scenes/capsule_shear.toml --k 1 2 4 8 16 32 \\
        --csv data/validation/update_every_capsule.csv --plot docs/figures/update_every_capsule.png
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import concurrent.futures as cf

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STEADY = ["taylor_D", "mu_sp"]
SAOS = ["mu_sp_amplitude", "delta_over_pi", "eta_prime", "eta_double_prime"]


def run_one(exe, scene, k, sets, out, threads):
    cmd = [exe, "run", scene, "--quiet", "--overwrite", "--threads", str(threads), "--out", out,
           "--set", "cells.update_every=%d" % k] + [x for s in sets for x in ("--set", s)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return {"k": k, "failed": (r.stderr.strip().splitlines() or ["exit %d" % r.returncode])[-1]}
    with open(os.path.join(out, "summary.json")) as f:
        j = json.load(f)
    row = {"k": k, "wall_seconds": j["wall_seconds"], "steps": j["steps"]}
    rh = j.get("rheology") or {}
    if "eta_prime" in rh:
        row.update({q: rh[q] for q in SAOS})
    else:
        last = j["last_cell_observables"]
        row.update({"taylor_D": last["taylor_D"], "mu_sp": last["mu_sp"]})
    for name, sec in j["phase_seconds"].items():
        row["seconds_" + name] = sec
    return row


def relative_errors(rows):
    """Each quantity's |q_k / q_1 - 1| (delta: |delta_k - delta_1| / |delta_1|)."""
    base = next((r for r in rows if r["k"] == 1 and "failed" not in r), None)
    if base is None:
        sys.exit("update_every_error: the k = 1 run is needed as the reference (add 1 to --k)")
    qs = [q for q in STEADY + SAOS if q in base]
    for r in rows:
        if "failed" in r:
            continue
        for q in qs:
            r["err_" + q] = abs(r[q] - base[q]) / abs(base[q])
        r["speedup"] = base["wall_seconds"] / r["wall_seconds"]
    return qs


def plot(rows, qs, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if "failed" not in r and r["k"] > 1]
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    for q in qs:
        ax[0].loglog([r["k"] for r in ok], [max(r["err_" + q], 1e-16) for r in ok], "o-", label=q)
        ax[1].loglog([r["wall_seconds"] for r in ok], [max(r["err_" + q], 1e-16) for r in ok], "o-", label=q)
    ks = [r["k"] for r in ok]
    if ks:
        e0 = max(ok[0]["err_" + q] for q in qs)
        ax[0].loglog(ks, [e0 * (k - 1) / (ks[0] - 1) for k in ks], "k:", label="~ (k - 1)")
    ax[0].set_xlabel("cells.update_every k")
    ax[0].set_ylabel("relative deviation from k = 1")
    ax[1].set_xlabel("wall seconds")
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scene")
    ap.add_argument("--k", type=int, nargs="+", default=[1, 2, 4, 8])
    ap.add_argument("--set", action="append", default=[], help="scene override, as rbcrheo run --set")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    ap.add_argument("--runs", default="runs/update_every", help="run directories go here")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once (each with --threads 1 when > 1)")
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    ap.add_argument("--replot", metavar="CSV", help="no runs: plot the rows of an earlier --csv")
    a = ap.parse_args()
    if a.replot:
        with open(a.replot) as f:
            rows = [{k: (float(v) if k not in ("failed",) and v not in ("",) else v) for k, v in r.items()}
                    for r in csv.DictReader(f)]
        for r in rows:
            r["k"] = int(r["k"])
            if not r.get("failed"):
                r.pop("failed", None)
        qs = [q for q in STEADY + SAOS if q in rows[0] and rows[0][q] != ""]
        if a.plot:
            plot(rows, qs, a.plot, "%s, cells.update_every against k = 1" % os.path.basename(a.scene))
        return
    if any(k < 1 for k in a.k):
        ap.error("--k: allowed 1 or more")
    name = os.path.splitext(os.path.basename(a.scene))[0]
    threads = 1 if a.jobs > 1 else 0
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futs = [ex.submit(run_one, a.exe, a.scene, k, a.set, os.path.join(a.runs, "%s_k%d" % (name, k)), threads)
                for k in sorted(set(a.k))]
        rows = [f.result() for f in futs]
    qs = relative_errors(rows)
    for r in rows:
        if "failed" in r:
            print("k = %3d: failed: %s" % (r["k"], r["failed"]))
            continue
        errs = "  ".join("%s %.2e" % (q, r["err_" + q]) for q in qs)
        print("k = %3d: %7.1f s (x%.2f)  %s" % (r["k"], r["wall_seconds"], r["speedup"], errs))
    if a.csv:
        fields = sorted({f for r in rows for f in r}, key=lambda f: (f != "k", f))
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)
    if a.plot:
        plot(rows, qs, a.plot, "%s, cells.update_every against k = 1 %s" % (name, " ".join(a.set)))


if __name__ == "__main__":
    main()
