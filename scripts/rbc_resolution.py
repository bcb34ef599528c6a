#!/usr/bin/python3
"""The rheology of one RBC in SAOS against the resolution: a0, the mesh spacing and the retraction.

usage: scripts/rbc_resolution.py RUN_DIR ... [--csv OUT.csv] [--plot OUT.png] [--markdown] [--exe PATH]

Each RUN_DIR is an `rbcrheo run` of one cell in oscillatory shear (for example the cases of
data/validation/rbc_retraction.cases and rbc_retraction_a0.cases). Per run: a0, the mesh level and
its mean edge h in lattice spacings (`rbcrheo mesh --json`), the retraction r_d, and per volume
fraction the amplitude |mu_sp|^amp, eta' and eta'' (docs/method/04), with delta and the phase
against the shear rate the cells see (delta_seen, sec. 4.6).

With --markdown the runs are also grouped by r_d, and for each group the two finest a0 whose mesh
has h <= 0.8 dx give a first-order extrapolation chi(a0) = chi_inf + c / a0 of the amplitude, eta'
and eta'' (two points: an estimate, not a convergence study; docs/rheology-accuracy.md sec. 1).
"""
import argparse
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_saos_theory import ROOT, read_run  # noqa: E402
from capsule_sweep import load_toml  # noqa: E402

H_MAX = 0.8  # [dx] meshes coarser than this are left out of the extrapolation


def mesh_spacing(exe, shape, level, a0_nodes):
    """The mean membrane edge in lattice spacings (`rbcrheo mesh --json`: edge_mean in a0)."""
    out = subprocess.run([exe, "mesh", "--shape", shape, "--level", str(level), "--json"], capture_output=True,
                         text=True, check=True).stdout
    return float(json.loads(out)["edge_mean"]) * a0_nodes


def run_row(d, exe):
    r = read_run(d, exe)
    sc = load_toml(os.path.join(d, "scene.toml"))
    j = json.load(open(os.path.join(d, "summary.json")))
    rh, a0, level = j["rheology"], j["lattice"]["a0_nodes"], int(sc["cells"].get("mesh_level", 4))
    return {"run": r["run"], "a0_nodes": a0, "mesh_level": level,
            "h_dx": mesh_spacing(exe, sc["cells"].get("shape", "sphere"), level, a0), "retraction": float(sc["cells"].get("retraction", 0.0)), "phi": r["phi"],
            "amp": r["amp"], "eta_p": r["eta"].real, "eta_pp": -r["eta"].imag, "delta_over_pi": rh["delta_over_pi"],
            "delta_seen_over_pi": rh.get("delta_seen_over_pi", float("nan")), "periods": r["periods"],
            "wall_seconds": j["wall_seconds"]}


def extrapolate(rows):
    """chi_inf and c of chi = chi_inf + c/a0 through the two finest a0 with h <= H_MAX, per r_d."""
    out = {}
    for rd in sorted({r["retraction"] for r in rows}):
        g = sorted((r for r in rows if r["retraction"] == rd and r["h_dx"] <= H_MAX), key=lambda r: r["a0_nodes"])
        if len(g) < 2 or g[-1]["a0_nodes"] == g[-2]["a0_nodes"]:
            continue
        lo, hi = g[-2], g[-1]
        x0, x1 = 1.0 / lo["a0_nodes"], 1.0 / hi["a0_nodes"]
        fit = {}
        for q in ("amp", "eta_p", "eta_pp"):
            c = (lo[q] - hi[q]) / (x0 - x1)
            fit[q] = (hi[q] - c * x1, c)
        out[rd] = (lo["a0_nodes"], hi["a0_nodes"], fit)
    return out


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    for ax, (q, name) in zip(axes, (("amp", "|mu_sp|^amp / phi"), ("eta_p", "eta' / phi"), ("eta_pp", "eta'' / phi"))):
        for rd, col in ((0.0, "tab:blue"), (0.65, "tab:red")):
            for fine in (True, False):
                g = sorted((r for r in rows if r["retraction"] == rd and (r["h_dx"] <= H_MAX) == fine),
                           key=lambda r: r["a0_nodes"])
                if not g:
                    continue
                ax.plot([1 / r["a0_nodes"] for r in g], [r[q] for r in g], "o-" if fine else "s",
                        color=col, mfc=col if fine else "none",
                        label=f"r_d = {rd:g}, h {'<=' if fine else '>'} {H_MAX} dx")
        ax.set_xlabel("1 / a0 [1/nodes]")
        ax.set_title(name)
        ax.set_xlim(left=0)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("The paper's RBC in SAOS (C = 100, Ca0 = 0.05, lambda = 5, f_in = 0.1, BGK tau0 = 1) against resolution",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--csv", default=None)
    ap.add_argument("--plot", default=None)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    a = ap.parse_args()
    rows = sorted((run_row(d, a.exe) for d in a.runs), key=lambda r: (r["a0_nodes"], r["h_dx"], r["retraction"]))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {a.csv}")
    if a.markdown:
        print("| a0 | level | h [dx] | r_d | \\|mu_sp\\|^amp/phi | eta'/phi | eta''/phi | delta/pi | delta_seen/pi | periods |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r['a0_nodes']} | {r['mesh_level']} | {r['h_dx']:.2f} | {r['retraction']:g} | {r['amp']:.3f} | "
                  f"{r['eta_p']:.3f} | {r['eta_pp']:.3f} | {r['delta_over_pi']:.4f} | {r['delta_seen_over_pi']:.4f} | "
                  f"{r['periods']} |")
        for rd, (a_lo, a_hi, fit) in extrapolate(rows).items():
            print(f"r_d = {rd:g}: chi_inf + c/a0 through a0 = {a_lo} and {a_hi} (h <= {H_MAX} dx): " +
                  ", ".join(f"{q} {v[0]:.3f} (c = {v[1]:.2f})" for q, v in fit.items()))
    else:
        for r in rows:
            print(r)
    if a.plot:
        plot(rows, a.plot)


if __name__ == "__main__":
    main()
