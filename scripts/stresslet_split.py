#!/usr/bin/python3
"""The stresslet's two terms in SAOS, simulated and in small-deformation theory.

usage: scripts/stresslet_split.py DIR [DIR ...] [--csv OUT] [--exe PATH]

Each DIR is an oscillatory `rbcrheo run` of one spherical capsule with output.stresslet_split = true, so
that timeseries.csv has mu_sp_membrane and mu_sp_contrast (docs/run-directory.md). mu_sp is the sum of
the membranes' load, -int sym(r q) dA, and the viscosity contrast's -mu0 (1 - lambda) int (v n + n v) dA
(paper eq. stresslet). For each run the script prints, as [eta*] = [eta'] - i [eta''] shares over phi,

  - the theory's split at the run's f_in, Ca0, lambda and law (core/analytic/capsule_saos.hpp,
    capsule_stresslet_split: the contrast term is (2/5)(lambda - 1) iW (S + 3T));
  - the run's: the fundamental of each column over the last `rheology.periods_used` whole periods,
    against gamma_dot's, turned by delta_seen - delta (summary.json), so that like the 'seen' values of
    scripts/capsule_saos_theory.py it is against the shear rate the cells see;
  - the shape's phasor D sin(2 theta) (the shear-plane component of the deformation, which is D at
    theta = pi/4), theory Ca0 S/2 per unit shear rate, turned the same way.

The theory's formulas are duplicated from the C++ header to tabulate beside the runs; the header is
the implementation the tests check (CapsuleSaos.StressletSplitLimits). Keep the two in step.
"""
import argparse
import cmath
import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_saos_theory import ROOT, area_modulus, read_run, theory, write_rows  # noqa: E402


def theory_split(f_in, Ca0, lam, law, C=1.0):
    """(membrane, contrast, D): the [eta*] shares and the shape's phasor (core/analytic/capsule_saos.hpp)."""
    k = area_modulus(law, C)
    W = 2 * math.pi * f_in * Ca0
    s = 1j * W
    P, F1 = (2 * lam + 3) * (19 * lam + 16), 5 * (19 * lam + 16)
    F2 = 0.5 * F1
    a, b = P * s + 4 * k * (lam + 4), -12 * (k * (lam + 4) - (6 * lam + 4))
    c, d = -2 * k * (7 * lam + 8), P * s + 2 * ((26 * lam + 24) + k * (21 * lam + 24))
    det = a * d - b * c
    S, T = (d * F1 - b * F2) / det, (a * F2 - c * F1) / det
    total, _, _ = theory(f_in, Ca0, lam, law, C)
    contrast = 0.4 * (lam - 1) * s * (S + 3 * T)
    return total - contrast, contrast, 0.5 * S * Ca0


def read_columns(path, names):
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    missing = [n for n in names if not rows or n not in rows[0]]
    if missing:
        raise RuntimeError(f"{path}: no column {', '.join(missing)} (run it with --set output.stresslet_split=true)")
    return {n: [float(r[n]) for r in rows] for n in names}


def fundamental(t, x, f, t_from):
    """Least-squares c0 + Re(Z e^{2 pi i f t}) over t >= t_from: Z."""
    t, x = np.asarray(t), np.asarray(x)
    sel = t >= t_from
    if sel.sum() < 8:
        raise RuntimeError(f"{sel.sum()} rows in the analysis window; need at least 8")
    w = 2 * math.pi * f * t[sel]
    (_, c1, c2), *_ = np.linalg.lstsq(np.column_stack([np.ones_like(w), np.cos(w), np.sin(w)]), x[sel], rcond=None)
    return complex(c1, -c2)  # x = c0 + c1 cos + c2 sin = c0 + Re((c1 - i c2) e^{i w t})


def run_split(d, exe):
    """One run's row: the theory's and the run's shares, seen from the cells."""
    r = read_run(d, exe)
    cols = read_columns(os.path.join(d, "timeseries.csv"),
                       ["t", "gamma_dot", "mu_sp", "mu_sp_membrane", "mu_sp_contrast", "taylor_D", "theta"])
    f, t = r["f_in"], cols["t"]
    t_from = t[-1] - r["periods"] / f - 1e-9
    g = fundamental(t, cols["gamma_dot"], f, t_from)
    turn = cmath.exp(1j * (r["delta_seen"] - r["delta"])) if not math.isnan(r["delta_seen"]) else 1.0
    z = {n: fundamental(t, cols[n], f, t_from) / g * turn / r["phi"] for n in ("mu_sp", "mu_sp_membrane", "mu_sp_contrast")}
    shape = [D * math.sin(2 * th) for D, th in zip(cols["taylor_D"], cols["theta"])]
    zD = fundamental(t, shape, f, t_from) / g * turn
    th_m, th_c, th_D = theory_split(f, r["Ca0"], r["lambda"], r["law"], r["C"])
    return {"run": r["run"], "f_in": f, "Ca0": r["Ca0"], "lambda": r["lambda"], "phi": r["phi"],
            "th_membrane_eta_p": th_m.real, "th_membrane_eta_pp": -th_m.imag,
            "th_contrast_eta_p": th_c.real, "th_contrast_eta_pp": -th_c.imag,
            "th_D_amp": abs(th_D), "th_D_phase_over_pi": cmath.phase(th_D) / math.pi,
            "membrane_eta_p": z["mu_sp_membrane"].real, "membrane_eta_pp": -z["mu_sp_membrane"].imag,
            "contrast_eta_p": z["mu_sp_contrast"].real, "contrast_eta_pp": -z["mu_sp_contrast"].imag,
            "total_eta_p": z["mu_sp"].real, "total_eta_pp": -z["mu_sp"].imag,
            "D_amp": abs(zD), "D_phase_over_pi": cmath.phase(zD) / math.pi,
            "membrane_phase_over_pi": cmath.phase(z["mu_sp_membrane"]) / math.pi,
            "th_membrane_phase_over_pi": cmath.phase(th_m) / math.pi}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--csv", default=None)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    a = ap.parse_args()
    rows = [run_split(d, a.exe) for d in a.runs]
    print("# [eta'] / [eta''] of each term over phi, against the cells' shear rate; D: D sin 2theta's amplitude and phase/pi")
    print(f"{'run':>22} {'lam':>4} | {'membrane (theory)':>21} {'membrane (run)':>17} | {'contrast (theory)':>21} "
          f"{'contrast (run)':>17} | {'D (theory)':>16} {'D (run)':>16}")
    for r in rows:
        print(f"{r['run']:>22} {r['lambda']:4.3g} | {r['th_membrane_eta_p']:10.4f} {r['th_membrane_eta_pp']:10.4f} "
              f"{r['membrane_eta_p']:8.4f} {r['membrane_eta_pp']:8.4f} | {r['th_contrast_eta_p']:10.4f} "
              f"{r['th_contrast_eta_pp']:10.4f} {r['contrast_eta_p']:8.4f} {r['contrast_eta_pp']:8.4f} | "
              f"{r['th_D_amp']:7.4f} {r['th_D_phase_over_pi']:+8.4f} {r['D_amp']:7.4f} {r['D_phase_over_pi']:+8.4f}")
    if a.csv:
        write_rows(a.csv, rows)


if __name__ == "__main__":
    try:
        main()
    except (RuntimeError, OSError, KeyError, ValueError) as e:
        print(f"stresslet_split.py: {e}", file=sys.stderr)
        sys.exit(2)
