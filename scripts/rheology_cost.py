#!/usr/bin/python3
"""Error against run time for the rheology: |mu_sp|^amp, delta, eta' and eta'' of SAOS runs with a known answer.

usage: scripts/rheology_cost.py RUN_DIR ... [--csv OUT.csv] [--plot OUT.png] [--markdown] [--exe PATH]

Each RUN_DIR is an `rbcrheo run` of one spherical capsule in oscillatory shear (for example the cases of
data/validation/capsule_saos_cost.cases). The answer is the small-deformation theory of
core/analytic/capsule_saos.hpp at the run's f_in, Ca0, lambda and law (scripts/capsule_saos_theory.py,
the same formulas). The simulated values are taken against the shear rate the cells see
(summary.json rheology.delta_seen_over_pi, docs/method/04 sec. 4.6), which removes the Stokes layer's
lag at mid-gap: eta* = |mu_sp|^amp e^{i delta_seen} / phi, as capsule_saos_theory.py's 'seen' columns.

Errors are relative: |x_sim/x_theory - 1| for |mu_sp|^amp, delta, eta' and eta''. The cost is the
run's wall seconds per unit strain (summary.json wall_seconds / t_end; the sweeps run one thread per
case, so costs compare). A run is on a quantity's Pareto front when no other run is both cheaper and
more accurate for it; the front is printed, marked in the CSV and drawn in the plot.
"""
import argparse
import cmath
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_saos_theory import ROOT, read_run, theory, write_rows  # noqa: E402
from capsule_sweep import load_toml  # noqa: E402

QUANTITIES = [("amp", "amplitude"), ("delta", "delta"), ("eta_p", "eta'"), ("eta_pp", "eta''")]


def run_row(d, exe):
    """Theory, simulation ('seen' convention) and cost of one run directory."""
    r = read_run(d, exe)
    sc = load_toml(os.path.join(d, "scene.toml"))
    j = json.load(open(os.path.join(d, "summary.json")))
    lat = j["lattice"]
    if math.isnan(r["delta_seen"]):
        raise RuntimeError(f"{d}: summary.json has no rheology.delta_seen_over_pi")
    eta_th, _, _ = theory(r["f_in"], r["Ca0"], r["lambda"], r["law"], r["C"])
    seen = r["amp"] * cmath.exp(1j * r["delta_seen"])
    t_end = float(sc["shear"]["t_end"])
    th = {"amp": abs(eta_th), "delta": cmath.phase(eta_th), "eta_p": eta_th.real, "eta_pp": -eta_th.imag}
    sim = {"amp": r["amp"], "delta": r["delta_seen"], "eta_p": seen.real, "eta_pp": -seen.imag}
    row = {"run": r["run"], "Ca0": r["Ca0"], "lambda": r["lambda"], "collision": lat.get("collision", "bgk"), "Lambda": sc["fluid"].get("Lambda", ""),
           "a0_nodes": lat["a0_nodes"], "tau0": lat["tau0"], "mesh_level": sc["cells"].get("mesh_level", 4),
           "delta_kernel": sc["cells"].get("delta_kernel", "cosine4"), "retraction": float(sc["cells"].get("retraction", 0.0)),
           "f_in": r["f_in"], "Re": r["Re"], "phi": r["phi"], "steps": j["steps"], "threads": j.get("threads", ""),
           "wall_seconds": j["wall_seconds"], "seconds_per_strain": j["wall_seconds"] / t_end}
    for q, _ in QUANTITIES:
        row[f"th_{q}"] = th[q]
        row[f"sim_{q}"] = sim[q]
        row[f"err_{q}"] = abs(sim[q] / th[q] - 1)
    return row


def pareto(rows, q):
    """Indices of the runs no other run beats in both cost and the error of quantity q."""
    front = []
    for i, r in enumerate(rows):
        dominated = any(s["seconds_per_strain"] <= r["seconds_per_strain"] and s[f"err_{q}"] <= r[f"err_{q}"]
                        and (s["seconds_per_strain"], s[f"err_{q}"]) != (r["seconds_per_strain"], r[f"err_{q}"])
                        for s in rows)
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: rows[i]["seconds_per_strain"])


def label(r):
    col = "BGK" if r["collision"] == "bgk" else f"TRT L={float(r['Lambda']):g}"
    return f"{col} a0={r['a0_nodes']} tau0={r['tau0']:g}" + variant(r)


def variant(r):
    """The immersed boundary's options, where they differ from the paper's (docs/scenes.md)."""
    out = "" if r.get("delta_kernel", "cosine4") == "cosine4" else f" {r['delta_kernel']}"
    return out + (f" r_d={r['retraction']:g}" if r.get("retraction") else "")


def plot(rows, fronts, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(10, 8), sharex=True)
    styles = {}
    for ax, (q, name) in zip(axes.flat, QUANTITIES):
        for r in rows:
            trt = r["collision"] == "trt"
            lam = float(r["Lambda"]) if trt else None
            m = ("^" if r["tau0"] < 1.5 else "D") if trt and lam > 1 else ("v" if trt else ("o" if r["tau0"] < 1.5 else "s"))
            if variant(r):
                m = "*"
            c = {4: "tab:blue", 6: "tab:orange", 8: "tab:green", 12: "tab:red", 16: "tab:purple"}.get(r["a0_nodes"], "k")
            lab = (f"TRT L={lam:g}" if trt else "BGK") + f" tau0={r['tau0']:g}" + variant(r)
            ax.loglog(r["seconds_per_strain"], max(r[f"err_{q}"], 1e-5), m, color=c, mfc=c if trt else "none",
                      label=None if lab in styles.get(q, set()) else lab)
            styles.setdefault(q, set()).add(lab)
            ax.annotate(str(r["a0_nodes"]), (r["seconds_per_strain"], max(r[f"err_{q}"], 1e-5)), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        f = fronts[q]
        ax.loglog([rows[i]["seconds_per_strain"] for i in f], [max(rows[i][f"err_{q}"], 1e-5) for i in f], "k--", lw=1,
                  label="Pareto front")
        ax.set_title(f"{'|mu_sp| amplitude' if q == 'amp' else name} against small-deformation theory")
        ax.set_ylabel("relative error")
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("wall seconds per unit strain (one core)")
    axes[0, 0].legend(fontsize=7, title="numbers: a0", title_fontsize=7)
    cases = sorted({f"Ca0 = {r['Ca0']:g}, lambda = {r['lambda']:g}, f_in = {r['f_in']:g}" for r in rows})
    fig.suptitle(f"Dilute capsule in SAOS ({'; '.join(cases)}): error against run time", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--csv", default=None)
    ap.add_argument("--plot", default=None)
    ap.add_argument("--markdown", action="store_true", help="print the table as markdown")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    a = ap.parse_args()
    rows = sorted((run_row(d, a.exe) for d in a.runs), key=lambda r: r["seconds_per_strain"])
    fronts = {q: pareto(rows, q) for q, _ in QUANTITIES}
    for i, r in enumerate(rows):
        r["front"] = " ".join(name for q, name in QUANTITIES if i in fronts[q])
    th = rows[0]
    print(f"# theory (f_in = {th['f_in']:g}): |[eta*]| {th['th_amp']:.4f}, delta/pi {th['th_delta'] / math.pi:.4f}, "
          f"[eta'] {th['th_eta_p']:.4f}, [eta''] {th['th_eta_pp']:.4f}")
    if a.markdown:
        print("| run | s per strain | \\|[η*]\\| (err) | δ/π (err) | [η′] (err) | [η″] (err) | on the front of |")
        print("|---|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {label(r)} | {r['seconds_per_strain']:.3g} | {r['sim_amp']:.4f} ({100 * r['err_amp']:.1f}%) | "
                  f"{r['sim_delta'] / math.pi:.4f} ({100 * r['err_delta']:.1f}%) | {r['sim_eta_p']:.4f} "
                  f"({100 * r['err_eta_p']:.1f}%) | {r['sim_eta_pp']:.4f} ({100 * r['err_eta_pp']:.1f}%) | {r['front'] or '–'} |")
    else:
        print(f"{'run':>28} {'s/strain':>9} {'err amp':>8} {'err d':>8} {'err eta_p':>9} {'err eta_pp':>10}  front")
        for r in rows:
            print(f"{label(r):>28} {r['seconds_per_strain']:9.3g} {r['err_amp']:8.4f} {r['err_delta']:8.4f} "
                  f"{r['err_eta_p']:9.4f} {r['err_eta_pp']:10.4f}  {r['front']}")
    if a.csv:
        write_rows(a.csv, rows)
    if a.plot:
        plot(rows, fronts, a.plot)


if __name__ == "__main__":
    main()
