#!/usr/bin/python3
"""Plots of one run directory: time series (wall stress and shear rate) and, for oscillatory
runs, the Lissajous-Bowditch curve of the last periods; with cells, the phi_y profile and the
cell-depleted layer, and the membranes of the last VTK snapshot coloured by T_iso, seen along
x and along z. Writes RUN_DIR/timeseries.png, lissajous.png, profile.png, phi_y.png,
snapshot.png (those that apply).   usage: /usr/bin/python3 scripts/plot_run.py RUN_DIR
"""
import csv
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError:
    print("plot_run: matplotlib missing (apt-get install python3-matplotlib); no plots", file=sys.stderr)
    sys.exit(0)


def main(run_dir):
    with open(os.path.join(run_dir, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    summary = {}
    sp = os.path.join(run_dir, "summary.json")
    if os.path.exists(sp):
        with open(sp) as f:
            summary = json.load(f)
    if rows:
        written = plot_series(run_dir, rows, summary)
    else:  # a run shorter than one sample interval: its snapshot and profiles are still drawn
        print("plot_run: no rows in timeseries.csv: no timeseries.png or lissajous.png", file=sys.stderr)
        written = []
    written += plot_profiles(run_dir, summary)
    if plot_snapshot(run_dir):
        written.append("snapshot.png")
    if not written:
        print("plot_run: nothing to plot in " + run_dir, file=sys.stderr)
        return 1
    print("plot_run: wrote " + ", ".join(os.path.join(run_dir, w) for w in written))
    return 0


def plot_series(run_dir, rows, summary):
    """timeseries.png, and lissajous.png where the run fitted the wall stress."""
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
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
    return written


def plot_profiles(run_dir, summary):
    """profile.png and phi_y.png from profile.csv and phi_y.csv, where the run wrote them."""
    written = []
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
    return written


MAX_TRIANGLES = 200000  # drawn per panel (about 6 s each); beyond it, the cells nearest the viewer


def box_of(run_dir):
    """Lx, H, Lz [a0] from scene.toml (docs/scenes.md, [domain])."""
    box = {"Lx": None, "H": None, "Lz": None}
    section = None
    with open(os.path.join(run_dir, "scene.toml")) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line.startswith("["):
                section = line.strip("[]")
            elif section == "domain" and "=" in line:
                k, v = (p.strip() for p in line.split("=", 1))
                if k in box:
                    box[k] = float(v)
    return box["Lx"], box["H"], box["Lz"]


def snapshot_time(run_dir, name):
    """The strain fields.pvd gives the file, or None."""
    try:
        for d in ET.parse(os.path.join(run_dir, "fields.pvd")).getroot().iter("DataSet"):
            if d.get("file") == name:
                return float(d.get("timestep"))
    except (OSError, ET.ParseError):
        pass
    return None


def front_cells(centre, per_cell, depth_sign):
    """The cells nearest the viewer (largest depth_sign * centre) whose triangles fit the budget."""
    order = np.argsort(-depth_sign * centre, kind="stable")
    return np.sort(order[:max(1, MAX_TRIANGLES // per_cell)])


def plot_snapshot(run_dir):
    """RUN_DIR/snapshot.png from the last cells_NNNNNN.vtp: the membranes coloured by T_iso/Gs, seen
    along x (the shear plane z-y) and along z (x-y), the walls y = -H/2, H/2 as lines. Over
    MAX_TRIANGLES, a panel shows the whole cells nearest its viewer and says so."""
    files = sorted(glob.glob(os.path.join(run_dir, "cells_*.vtp")))
    if not files:
        return False
    from matplotlib.colors import TwoSlopeNorm
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from membrane_vtp import read_vtp

    d = read_vtp(files[-1])
    tri, T, cid = d["triangles"], d["T_iso"].astype(float), d["cell_id"]
    P = d["points"].astype(float)[:, [0, 2, 1]]  # plot axes (x, z, y): y, the gradient, up
    ncells = int(cid.max()) + 1
    per_cell = len(tri) // ncells  # every cell has the same mesh, its nodes and triangles contiguous
    centre = P.reshape(ncells, len(P) // ncells, 3).mean(axis=1)
    lim = float(np.percentile(np.abs(T), 99)) or 1.0
    norm = TwoSlopeNorm(vcenter=0.0, vmin=-lim, vmax=lim)
    cmap = plt.get_cmap("coolwarm")
    Lx, H, Lz = box_of(run_dir)
    lo, hi = P.min(axis=0), P.max(axis=0)
    Lx, Lz, H = Lx or hi[0] - lo[0], Lz or hi[1] - lo[1], H or hi[2] - lo[2]
    fig = plt.figure(figsize=(12, 5.5))
    # (title, elevation, azimuth, depth axis, sign toward the viewer, label of that axis)
    views = [("seen along x (the shear plane)", 0, 0, 0, 1, "x"), ("seen along z", 0, -90, 1, -1, "z")]
    for k, (title, elev, azim, axis, sign, name) in enumerate(views):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        cells = np.arange(ncells)
        if len(tri) > MAX_TRIANGLES:
            cells = front_cells(centre[:, axis], per_cell, sign)
            edge = centre[cells, axis].min() if sign > 0 else centre[cells, axis].max()
            title += "\n%d of %d cells, those nearest the viewer (centre %s %s %.2f $a_0$)" % (
                len(cells), ncells, name, ">" if sign > 0 else "<", edge)
        shown = (cells[:, None] * per_cell + np.arange(per_cell)[None, :]).ravel()
        ax.add_collection3d(Poly3DCollection(P[tri[shown]], facecolors=cmap(norm(T[shown])), edgecolors="none"))
        for y in (-H / 2, H / 2):  # each wall's edges: a line in these views
            for x0, z0, x1, z1 in ((0, 0, Lx, 0), (Lx, 0, Lx, Lz), (Lx, Lz, 0, Lz), (0, Lz, 0, 0)):
                ax.plot([x0, x1], [z0, z1], [y, y], color="k", lw=1.5)
        ax.set_xlim(min(0, lo[0]), max(Lx, hi[0]))
        ax.set_ylim(min(0, lo[1]), max(Lz, hi[1]))
        ax.set_zlim(-H / 2, H / 2)
        spans = [ax.get_xlim()[1] - ax.get_xlim()[0], ax.get_ylim()[1] - ax.get_ylim()[0], H]
        ax.set_box_aspect(spans, zoom=1.25)
        ax.set_proj_type("ortho")
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel(r"$x/a_0$" if k == 1 else "")
        ax.set_ylabel(r"$z/a_0$" if k == 0 else "")
        ax.set_zlabel(r"$y/a_0$")
        (ax.set_xticks if k == 0 else ax.set_yticks)([])  # the axis along the view
        ax.set_title(title, fontsize=9)
    fig.subplots_adjust(left=0.02, right=0.86, bottom=0.07, top=0.84, wspace=0.05)
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, cax=fig.add_axes([0.89, 0.2, 0.015, 0.6]), label=r"$T_{iso}/G_s$ (element values)")
    t = snapshot_time(run_dir, os.path.basename(files[-1]))
    fig.suptitle("%s: %d cell%s%s; walls at y = $\\pm$%g $a_0$" % (
        os.path.basename(files[-1]), ncells, "s" if ncells > 1 else "",
        "" if t is None else r", $\dot\gamma_0 t$ = %g" % t, H / 2), fontsize=10)
    fig.savefig(os.path.join(run_dir, "snapshot.png"), dpi=110)
    plt.close(fig)
    return True


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
