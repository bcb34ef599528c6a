#!/usr/bin/python3
"""Plots of one run directory: time series (wall stress and shear rate) and, for oscillatory
runs, the Lissajous-Bowditch curve of the last periods; with cells, the phi_y profile and the
cell-depleted layer. Writes RUN_DIR/timeseries.png, lissajous.png, profile.png, phi_y.png
(those that apply).   usage: /usr/bin/python3 scripts/plot_run.py RUN_DIR
"""
import csv
import json
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("plot_run: matplotlib missing (apt-get install python3-matplotlib); no plots", file=sys.stderr)
    sys.exit(0)


def main(run_dir):
    with open(os.path.join(run_dir, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("plot_run: empty time series", file=sys.stderr)
        return 1
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
    summary = {}
    sp = os.path.join(run_dir, "summary.json")
    if os.path.exists(sp):
        with open(sp) as f:
            summary = json.load(f)
    t = cols["t"]
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t, cols["gamma_dot"], label=r"$\dot\gamma/\dot\gamma_0$", lw=1)
    ax.plot(t, cols["wall_stress"], label=r"wall stress $/(\mu_0\dot\gamma_0)$", lw=1)
    for k in ("mu_sp",):
        if k in cols:
            ax.plot(t, cols[k], label=k, lw=1)
    ax.set_xlabel(r"strain $\dot\gamma_0 t$")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(summary.get("scene", run_dir))
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "timeseries.png"), dpi=120)
    written = ["timeseries.png"]

    fit = summary.get("wall_stress_fit")
    if fit:
        periods = fit["periods"]
        f_in = 1.0 / (summary["lattice"]["steps_per_period"] * summary["lattice"]["gamma_dot0"])
        t0 = t[-1] - periods / f_in
        sel = [i for i, v in enumerate(t) if v >= t0]
        fig, ax = plt.subplots(figsize=(4.5, 4))
        ax.plot([cols["gamma_dot"][i] for i in sel], [cols["wall_stress"][i] for i in sel], lw=1)
        ax.set_xlabel(r"$\dot\gamma/\dot\gamma_0$")
        ax.set_ylabel(r"wall stress $/(\mu_0\dot\gamma_0)$")
        ax.set_title(r"last %d periods: $\delta/\pi$ = %.4f (theory %.4f)"
                     % (periods, fit["delta"] / 3.141592653589793, fit["delta_stokes_theory"] / 3.141592653589793),
                     fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "lissajous.png"), dpi=120)
        written.append("lissajous.png")
    pp = os.path.join(run_dir, "profile.csv")
    if os.path.exists(pp):
        with open(pp) as f:
            prow = list(csv.DictReader(f))
        y = [float(r["y"]) for r in prow]
        fig, axs = plt.subplots(1, 2, figsize=(8, 3.5), sharey=True)
        axs[0].plot([float(r["amplitude_theory"]) for r in prow], y, "k-", lw=1, label="exact (Stokes layer)")
        axs[0].plot([float(r["amplitude"]) for r in prow], y, "o", ms=3, label="LBM")
        axs[0].set_xlabel(r"$|u_z|/U_{wall}$")
        axs[0].set_ylabel(r"$y/a_0$")
        axs[0].legend(fontsize=8)
        import math
        # phase relative to the nearer wall's own motion (the bottom wall moves in antiphase)
        rel = lambda ph, yy: math.remainder(ph - (0.0 if yy > 0 else math.pi), 2 * math.pi) / math.pi
        axs[1].plot([rel(float(r["phase_theory"]), v) for r, v in zip(prow, y)], y, "k.", ms=2)
        axs[1].plot([rel(float(r["phase"]), v) for r, v in zip(prow, y)], y, "o", ms=3, mfc="none")
        axs[1].set_xlabel(r"phase lag behind the nearer wall $[\pi]$")
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "profile.png"), dpi=120)
        written.append("profile.png")
    qp = os.path.join(run_dir, "phi_y.csv")
    if os.path.exists(qp):
        with open(qp) as f:
            qrow = list(csv.DictReader(f))
        y = [float(r["y"]) for r in qrow]
        phi = [float(r["phi_y"]) for r in qrow]
        sd = [float(r["phi_y_std"]) for r in qrow]
        wl = summary.get("wall_layer", {})
        fig, ax = plt.subplots(figsize=(4.5, 4))
        ax.fill_betweenx(y, [p - s for p, s in zip(phi, sd)], [p + s for p, s in zip(phi, sd)], color="C0",
                         alpha=0.25, lw=0, label="$\\pm$ std over time")
        ax.plot(phi, y, "o-", ms=3, lw=1, label=r"$\phi_y$ (time mean)")
        if "phi_mean" in wl:
            ax.axvline(wl["phi_mean"], color="k", ls="--", lw=1, label=r"$\phi$ over the gap = %.3f" % wl["phi_mean"])
        if "cdpl" in wl:
            h = max(abs(v) for v in y) + 0.5 * (y[1] - y[0])
            for sgn in (-1, 1):
                ax.axhline(sgn * (h - wl["cdpl"]), color="C3", ls=":", lw=1)
            ax.plot([], [], color="C3", ls=":", lw=1, label="CDPL edge (%.3f $a_0$)" % wl["cdpl"])
        ax.set_xlabel(r"$\phi_y$")
        ax.set_ylabel(r"$y/a_0$")
        ax.set_title("t >= %g, %d rows" % (wl.get("t_start", 0), wl.get("samples", 0)), fontsize=9)
        ax.legend(fontsize=7, loc="best", framealpha=0.9)
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "phi_y.png"), dpi=120)
        written.append("phi_y.png")
    print("plot_run: wrote " + ", ".join(os.path.join(run_dir, w) for w in written))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
