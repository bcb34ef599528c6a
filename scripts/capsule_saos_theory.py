#!/usr/bin/python3
"""Small-deformation SAOS theory of a dilute capsule suspension, and simulated runs beside it.

usage: scripts/capsule_saos_theory.py [--ca0 X] [--lambda L] [--law neo-hookean|skalak] [--C C] [--f-in F ...]
                                      [--runs DIR ...] [--rigid-ref DIR] [--csv OUT] [--plot OUT.png] [--exe PATH]

Without --runs: a table of the theory's [eta'] = eta'/(mu0 phi), [eta''] = eta''/(mu0 phi) and delta/pi
against f_in (default: the slow relaxation frequency f_c1 = 1/(2 pi t1) times 2^-3 ... 2^4) for one
Ca0 = mu0 gd0 a0/Gs, viscosity ratio lambda and membrane law. eta' is the particle part, as the code's
summary.json rheology.eta_prime (mu_sp = Sigma^p_zy/(mu0 gd0); docs/method/04-rheology-analysis.md).

With --runs DIR ...: one row per run directory of `rbcrheo run` (oscillatory, one spherical capsule):
f_in, Ca0, lambda, law, C, Re and H come from the run's resolved scene.toml, the theory is evaluated at
those values, and the simulated [eta'], [eta''] are summary.json's rheology.eta_prime and
eta_double_prime over phi = V_cell a0^3 / lattice nodes (V_cell = 4/3 pi for a sphere, as
scripts/capsule_sweep.py computes it). Also printed: delta/pi against the walls' shear rate and against
the shear rate the cells see (rheology.delta_seen_over_pi, docs/method/04 sec. 4.6), the exact Stokes
layer's lag at mid-gap (what the fluid's inertia adds to delta; core/analytic/stokes_layer.hpp), and,
with --rigid-ref DIR (a nearly rigid capsule run in the same set-up, e.g. saos_l1_rigid_f0.8 of
data/validation/capsule_saos.cases), the 'scaled' columns: [eta*] against the cells' shear rate
(|mu_sp|^amp e^{i delta_seen}/phi, or the plain value where the run has no delta_seen) divided by the
reference run's bias |[eta*]|sim/|[eta*]|theory, which removes most of the immersed boundary's
resolution bias of mu_sp/phi (docs/accuracy.md sec. 4, 7; it corrects the magnitude, not the times).
--plot draws [eta'] and [eta''] against f_in: the theory's curves at the runs' Ca0 and lambda, the runs'
'seen' values as points (docs/rheology-accuracy.md sec. 1).

The formulas are those of core/analytic/capsule_saos.hpp (derivation, assumptions and citations there),
duplicated here only to tabulate and plot beside the runs; the C++ header is the implementation the
tests check (verification/analytic/test_capsule_saos.cpp). Keep the two in step.
"""
import argparse
import cmath
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_sweep import cell_volume, load_toml  # noqa: E402  (the same phi and scene reader)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def area_modulus(law, C):
    """Small-strain area modulus over Gs: NH 3, Skalak 1 + 2C."""
    if law in ("neo-hookean", "neo_hookean"):
        return 3.0
    if law == "skalak":
        return 1.0 + 2.0 * C
    raise ValueError(f"law '{law}' is unknown; allowed neo-hookean, skalak")


def theory(f_in, Ca0, lam, law, C=1.0):
    """[eta*] = [eta'] - i [eta''] and the relaxation times t1 >= t2 (strain units)."""
    k = area_modulus(law, C)
    W = 2 * math.pi * f_in * Ca0
    A1, A2 = 26 * lam + 16 + k * (23 * lam - 16), (lam - 1) * (19 * lam + 16)
    B1, B2 = 52 * lam + 48 + k * (46 * lam + 64), (2 * lam + 3) * (19 * lam + 16)
    s = 1j * W
    eta = 5 * (16 * k + s * (A1 + s * A2)) / (32 * k + s * (B1 + s * B2))
    b1, b2 = B1 / (32 * k), B2 / (32 * k)
    tau1 = 0.5 * (b1 + math.sqrt(b1 * b1 - 4 * b2))
    return eta, tau1 * Ca0, b2 / tau1 * Ca0


def stokes_midgap_lag(Re, f_in, H):
    """Phase [rad] of the exact Stokes layer's shear rate at mid-gap against the walls' (< 0: a lag)."""
    x = (1 + 1j) * math.sqrt(math.pi * Re * f_in) * H / 2
    return cmath.phase(x / cmath.sinh(x)) if abs(x) > 0 else 0.0


def write_rows(path, rows):
    """rows (dicts with the same keys) as a CSV file, the keys as its header."""
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {path}")


def read_run(d, exe):
    sc = load_toml(os.path.join(d, "scene.toml"))
    j = json.load(open(os.path.join(d, "summary.json")))
    if "rheology" not in j:
        raise RuntimeError(f"{d}: summary.json has no rheology block (not an oscillatory run with cells?)")
    cells, lat = sc.get("cells", {}), j["lattice"]
    phi = cell_volume(exe, cells.get("shape"), cells.get("mesh_level", 4)) * lat["a0_nodes"] ** 3 / lat["nodes"]
    rh = j["rheology"]
    return {
        "run": os.path.basename(os.path.normpath(d)), "f_in": float(sc["shear"]["f_in"]),
        "Ca0": float(cells["Ca0"]), "lambda": float(cells.get("lambda", 1.0)), "law": cells.get("law", "skalak"),
        "C": float(cells.get("C", 1.0)), "Re": float(sc["fluid"]["Re"]), "H": float(sc["domain"]["H"]), "phi": phi,
        "amp": rh["mu_sp_amplitude"] / phi, "delta": rh["delta"], "periods": rh["periods_used"],
        "eta": complex(rh["eta_prime"], -rh["eta_double_prime"]) / phi,
        "delta_seen": rh.get("delta_seen_over_pi", float("nan")) * math.pi, "warnings": rh.get("warnings", []),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ca0", type=float, default=0.05)
    ap.add_argument("--lambda", dest="lam", type=float, default=1.0)
    ap.add_argument("--law", default="neo-hookean")
    ap.add_argument("--C", type=float, default=1.0)
    ap.add_argument("--f-in", type=float, nargs="+")
    ap.add_argument("--runs", nargs="+", default=[])
    ap.add_argument("--rigid-ref", default=None)
    ap.add_argument("--csv", default=None)
    ap.add_argument("--plot", default=None)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    a = ap.parse_args()
    rows = []
    if not a.runs:
        _, t1, t2 = theory(0.0, a.ca0, a.lam, a.law, a.C)
        print(f"# theory: Ca0 = {a.ca0}, lambda = {a.lam}, law = {a.law}" + (f", C = {a.C}" if a.law == "skalak" else "")
              + f"; t1 = {t1:.5f}, t2 = {t2:.5f} (strain units); eta_0 = 2.5, eta_inf = {5 * (a.lam - 1) / (2 * a.lam + 3):.5f}")
        fs = a.f_in or [1 / (2 * math.pi * t1) * 2.0 ** n for n in range(-3, 5)]
        print(f"{'f_in':>10} {'omega t1':>10} {'[eta_p]':>10} {'[eta_pp]':>10} {'delta/pi':>10}")
        for f in fs:
            eta, t1, _ = theory(f, a.ca0, a.lam, a.law, a.C)
            print(f"{f:10.4g} {2 * math.pi * f * t1:10.4f} {eta.real:10.5f} {-eta.imag:10.5f} {cmath.phase(eta) / math.pi:10.5f}")
            rows.append({"f_in": f, "Ca0": a.ca0, "lambda": a.lam, "law": a.law, "C": a.C, "omega_t1": 2 * math.pi * f * t1,
                         "th_eta_p": eta.real, "th_eta_pp": -eta.imag, "th_delta_over_pi": cmath.phase(eta) / math.pi})
    else:
        scale = 1.0
        if a.rigid_ref:
            ref = read_run(a.rigid_ref, a.exe)
            eta_ref, _, _ = theory(ref["f_in"], ref["Ca0"], ref["lambda"], ref["law"], ref["C"])
            scale = ref["amp"] / abs(eta_ref)
            print(f"# rigid reference {ref['run']}: |[eta*]| simulated {ref['amp']:.4f}, theory {abs(eta_ref):.4f}: "
                  f"bias factor {scale:.4f} divided out of the 'scaled' columns")
        print("# [eta_p], [eta_pp]: eta'/(mu0 phi), eta''/(mu0 phi); sim = summary.json rheology / phi; "
              "seen = |mu_sp| e^{i delta_seen}/phi; lag = exact Stokes layer at mid-gap")
        hdr = (f"{'run':>20} {'f_in':>7} {'Ca0':>6} {'lam':>4} {'phi':>8} {'om t1':>6} | {'th eta_p':>8} {'th eta_pp':>9} "
               f"{'th d/pi':>8} | {'sim eta_p':>9} {'sim eta_pp':>10} {'d/pi':>8} {'seen d/pi':>9} {'lag/pi':>8} | "
               f"{'seen eta_p':>10} {'seen eta_pp':>11} | {'scaled eta_p':>12} {'scaled eta_pp':>13}")
        print(hdr)
        for d in a.runs:
            r = read_run(d, a.exe)
            eta, t1, _ = theory(r["f_in"], r["Ca0"], r["lambda"], r["law"], r["C"])
            lag = stokes_midgap_lag(r["Re"], r["f_in"], r["H"])
            sim = r["eta"]  # = |mu_sp|^amp e^{i delta} / phi
            has_seen = not math.isnan(r["delta_seen"])
            seen = r["amp"] * cmath.exp(1j * r["delta_seen"]) if has_seen else complex(math.nan, math.nan)
            sc = (seen if has_seen else sim) / scale  # 'scaled': seen (else sim) over the rigid run's bias
            row = {"run": r["run"], "f_in": r["f_in"], "Ca0": r["Ca0"], "lambda": r["lambda"], "law": r["law"], "C": r["C"],
                   "Re": r["Re"], "phi": r["phi"], "periods": r["periods"], "omega_t1": 2 * math.pi * r["f_in"] * t1,
                   "th_eta_p": eta.real, "th_eta_pp": -eta.imag, "th_delta_over_pi": cmath.phase(eta) / math.pi,
                   "sim_eta_p": sim.real, "sim_eta_pp": -sim.imag, "sim_delta_over_pi": r["delta"] / math.pi,
                   "sim_delta_seen_over_pi": r["delta_seen"] / math.pi, "stokes_lag_over_pi": lag / math.pi,
                   "seen_eta_p": seen.real, "seen_eta_pp": -seen.imag, "scaled_eta_p": sc.real, "scaled_eta_pp": -sc.imag}
            rows.append(row)
            print(f"{r['run']:>20} {r['f_in']:7.3g} {r['Ca0']:6.3g} {r['lambda']:4.3g} {r['phi']:8.5f} {row['omega_t1']:6.3f} | "
                  f"{eta.real:8.4f} {-eta.imag:9.4f} {row['th_delta_over_pi']:8.4f} | {sim.real:9.4f} {-sim.imag:10.4f} "
                  f"{row['sim_delta_over_pi']:8.4f} {row['sim_delta_seen_over_pi']:9.4f} {lag / math.pi:8.4f} | "
                  f"{seen.real:10.4f} {-seen.imag:11.4f} | {sc.real:12.4f} {-sc.imag:13.4f}")
            for w in r["warnings"]:
                print(f"{'':>22}warning: {w}")
    if a.csv and rows:
        write_rows(a.csv, rows)
    if a.plot and a.runs and rows:
        plot(rows, a.plot)


def plot(rows, path):
    """[eta'] and [eta''] against f_in: theory curves per (Ca0, lambda, law, C), the runs' 'seen' values."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    fs = [r["f_in"] for r in rows]
    grid = [min(fs) / 3 * (9 * max(fs) / min(fs)) ** (i / 200) for i in range(201)]
    for key in sorted({(r["Ca0"], r["lambda"], r["law"], r["C"]) for r in rows}):
        eta = [theory(f, *key)[0] for f in grid]
        tag = f"Ca0 = {key[0]:g}, lambda = {key[1]:g}"
        ax.semilogx(grid, [e.real for e in eta], "k-", lw=1, label=f"theory [eta'] ({tag})")
        ax.semilogx(grid, [-e.imag for e in eta], "k--", lw=1, label=f"theory [eta'']")
        sel = [r for r in rows if (r["Ca0"], r["lambda"], r["law"], r["C"]) == key]
        ax.semilogx([r["f_in"] for r in sel], [r["seen_eta_p"] for r in sel], "o", color="tab:blue", label="simulated [eta']")
        ax.semilogx([r["f_in"] for r in sel], [r["seen_eta_pp"] for r in sel], "s", color="tab:red", label="simulated [eta'']")
    ax.set_xlabel("f_in = f / gamma_dot0")
    ax.set_ylabel("intrinsic viscosity  eta / (mu0 phi)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Dilute capsule in SAOS against small-deformation theory", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
