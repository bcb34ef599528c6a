#!/usr/bin/python3
"""Draw the accuracy map (docs/stability.md, "A map of accuracy, not only of divergence") from the
CSV of scripts/stability_map.py alone; nothing is rerun.

usage: scripts/plot_accuracy_map.py [CSV] [PNG]
       (defaults data/validation/accuracy_map.csv, docs/figures/accuracy_map.png)

The first row is the base case. Every other row is put on the panel of the first key of AXES
whose value its overrides change against the base (cells.shape = rbc puts it on the phi panel);
cells.law and cells.delta_kernel changes, and a Ca0 change on another panel than Ca0's, make a
separate series on that panel. Each panel shows
the error of Taylor's D against its reference (where the CSV has one), and the fluctuation of D
and mu_sp from the run's `quality` block; stopped and not-packable cases are marked at the
panel's foot. The last row of panels is the cost: wall seconds of the time loop per unit strain.
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# (override key, panel title, x scale); the order is the priority of the axis assignment
AXES = [("cells.phi", "volume fraction $\\phi$ (random RBCs, box 6$^3$ a0)", "linear"),
        ("shear.f_in", "$f_{in}$ (oscillatory)", "log"),
        ("fluid.tau0", "$\\tau_0$", "log"),
        ("cells.lambda", "viscosity ratio $\\lambda$", "log"),
        ("cells.C", "Skalak C", "log"),
        ("domain.a0_nodes", "$a_0$ [nodes] (level 3)", "linear"),
        ("cells.Ca0", "Ca$_0$", "log")]
SERIES_KEYS = ("cells.law", "cells.delta_kernel")
STEADY_ONLY = {"cells.phi", "shear.f_in"}  # the base (one steady capsule) is not a point of these
ERR_BANDS = (5, 10)      # % of D: the thresholds the doc section discusses
FLUCT_BOUND = 2          # %: rbcrheo run's quality warning bound (docs/stability.md, "Quality")


def overrides(row):
    return dict(s.split("=", 1) for s in row["overrides"].split() if "=" in s)


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def assign(rows):
    """(axis key, series label, x) for each row against the first (the base)."""
    base = overrides(rows[0])
    out = []
    for r in rows:
        o = overrides(r)
        diff = {k: v for k, v in o.items() if base.get(k) != v}
        key = next((k for k, _, _ in AXES if k in diff), None)
        if key is None and o.get("cells.shape") == "rbc":
            key = "cells.phi"
        if key is None:
            key = "cells.Ca0"  # the base, or a kernel/law change at the base's Ca0
        skeys = SERIES_KEYS + (("cells.Ca0",) if key != "cells.Ca0" else ())
        series = " ".join(f"{k.split('.')[1]}={diff[k]}" for k in skeys if k in diff) or "base set"
        x = num(o.get(key, base.get(key, "0")))
        out.append((key, series, x))
    return out


def draw(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    where = assign(rows)
    fig = plt.figure(figsize=(17, 12))
    gs = fig.add_gridspec(3, 4, height_ratios=[1, 1, 0.9], hspace=0.45, wspace=0.28)
    panels = {key: fig.add_subplot(gs[i // 4, i % 4]) for i, (key, _, _) in enumerate(AXES)}
    styles = {"base set": "C0", "law=neo-hookean": "C2", "delta_kernel=peskin4": "C3"}
    for key, title, scale in AXES:
        ax = panels[key]
        pts = [(r, s, x) for r, (k, s, x) in zip(rows, where) if k == key]
        if key not in STEADY_ONLY and rows[0]["status"] == "stable":
            pts.append((rows[0], "base set", num(overrides(rows[0]).get(key))))
            # a "Ca0=v" series on this panel also gets the Ca0 panel's run at v (this key at the base value)
            for lab in {s for _, s, _ in pts if s.startswith("Ca0=")}:
                pts += [(r, lab, num(overrides(rows[0]).get(key))) for r, (k, s, x) in zip(rows, where)
                        if k == "cells.Ca0" and s == "base set" and overrides(r).get("cells.Ca0") == lab[4:]]
        extra = iter(["C4", "C5", "C6", "C8", "C9"])
        for series in sorted({s for _, s, _ in pts}):
            sp = sorted([(x, r) for r, s, x in pts if s == series and r["status"] == "stable"], key=lambda t: t[0])
            short = [(x, r) for x, r in sp if r["mode"] == "steady" and (num(r["t_end"]) or 0) < 4]
            sp = [t for t in sp if t not in short]  # a run shorter than 4 strain: a transient, drawn apart
            c = styles.get(series) or next(extra, "k")
            label = series  # one legend entry per series: the colour; the markers are in the text panel
            for col, mk, ls in (("D_err_pct", "o", "-"), ("fluct_D_pct", "^", "--"), ("fluct_mu_sp_pct", "s", ":")):
                xy = [(x, num(r[col])) for x, r in sp if num(r[col]) is not None]
                if xy:
                    ax.plot(*zip(*xy), marker=mk, ls=ls, color=c, ms=5, label=label)
                    label = None
            for x, r in sp:  # an oscillatory run of less than one period: its quality window is not a period
                if r["mode"] == "oscillatory" and (num(r["t_end"]) or 0) * (num(r["f_in"]) or 0) < 1:
                    ax.annotate(f"{num(r['t_end']) * num(r['f_in']):g} period", (x, num(r["fluct_D_pct"]) or 1),
                                fontsize=7, xytext=(5, 5), textcoords="offset points")
            for x, r in short:
                for col, mk in (("D_err_pct", "o"), ("fluct_D_pct", "^"), ("fluct_mu_sp_pct", "s")):
                    if num(r[col]) is not None:
                        ax.plot([x], [num(r[col])], mk, mfc="none", color=c, ms=6)
                ax.annotate(f"{r['t_end']} strain only:\na transient", (x, num(r["fluct_D_pct"]) or 1),
                            fontsize=7, xytext=(5, -14), textcoords="offset points")
        for r, s, x in pts:
            if r["status"] in ("stopped", "diverged"):
                ax.plot([x], [0.03], "X", color="red", ms=11, transform=ax.get_xaxis_transform(), clip_on=False)
                ax.annotate(f"{r['status']} t={r['t_reached'] or '?'}", (x, 0.08), xycoords=("data", "axes fraction"),
                            fontsize=7, color="red", ha="center")
            elif r["status"] == "not packable":
                ax.plot([x], [0.03], "D", mfc="none", color="gray", ms=9, transform=ax.get_xaxis_transform(),
                        clip_on=False)
                ax.annotate("not packable", (x, 0.08), xycoords=("data", "axes fraction"), fontsize=7,
                            color="gray", ha="center", rotation=90, va="bottom")
        ax.set_xscale(scale)
        xv = sorted({x for _, _, x in pts if x is not None})
        ax.set_xticks(xv)
        ax.set_xticklabels([f"{v:g}" for v in xv], fontsize=7, rotation=45 if len(xv) > 6 else 0)
        ax.minorticks_off()
        if key == "cells.Ca0":  # where the O(Ca) reference ends (stability_map.py, SMALL_CA0_LIMIT)
            ax.axvline(0.1, color="gray", lw=0.8, ls=":")
            ax.annotate("O(Ca) reference\nup to Ca0 = 0.1", (0.1, 0.3), xycoords=("data", "axes fraction"),
                        fontsize=7, color="gray", ha="left", xytext=(3, 0), textcoords="offset points")
        ax.set_yscale("symlog", linthresh=1)
        ax.set_ylim(-100, 100)
        for b in ERR_BANDS:
            for sgn in (1, -1):
                ax.axhline(sgn * b, color="k", lw=0.6, ls="--" if b == 5 else "-.", alpha=0.5)
        ax.axhline(FLUCT_BOUND, color="orange", lw=0.8, ls=":")
        ax.axhline(0, color="k", lw=0.4)
        ax.set_title(title, fontsize=10)
        ax.set_ylabel("%")
        ax.grid(alpha=0.25, which="both")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best")
    # legend panel: what the lines mean
    lg = fig.add_subplot(gs[1, 3])
    lg.axis("off")
    lg.text(0, 1, "Each panel: one-at-a-time changes of the base\n(Skalak C = 10, Ca0 = 0.05, $\\lambda$ = 1, a0 = 6,\n"
            "level 3, $\\tau_0$ = 1, steady shear, 6 strain, box 6x8x8 a0).\n\n"
            "o  D error = 100 (D - D_ref)/D_ref; D = mean over t >= t_end/2,\n"
            "   D_ref: BB&R81 small deformation (Ca0 <= 0.1)\n   or RP98 boundary integral (NH, Ca0 0.15-0.6)\n"
            "^  fluctuation of D, summary.json quality block\n"
            "s  fluctuation of mu_sp, same block\n\n"
            "dashed / dash-dot: +-5% / +-10%;  dotted orange: 2%\n(the run's quality warning)\n"
            "red X: stopped by the solver;  grey diamond: not packable\n"
            "y axis: symlog, linear within +-1%\ncolour: the series (legend of each panel)", va="top", fontsize=8.5, family="monospace",
            transform=lg.transAxes)
    # cost panel: seconds of the time loop per unit strain, every case
    cax = fig.add_subplot(gs[2, :])
    colors = {"stable": "C0"}
    xs = range(len(rows))
    cost = [num(r["s_per_strain"]) or 0 for r in rows]  # empty for a run that did not finish
    cax.bar(xs, cost, color=[colors.get(r["status"], "k") for r in rows])
    for i, r in enumerate(rows):
        lab = f"{cost[i]:.0f}" if cost[i] >= 10 else f"{cost[i]:.1f}"
        if r["status"] != "stable":
            lab = f"{r['status']}" + (f" at t={num(r['t_reached']):.2g}" if num(r["t_reached"]) is not None else "") \
                + f", {r['wall_seconds']} s"
        cax.annotate(lab, (i, max(cost[i], 0.5)), ha="center", va="bottom", fontsize=6, rotation=90,
                     xytext=(0, 2), textcoords="offset points")
    cax.set_yscale("log")
    cax.set_ylim(0.5, max(cost) * 8 if any(cost) else 10)
    cax.set_xticks(list(xs))
    cax.set_xticklabels([r["tag"] for r in rows], rotation=90, fontsize=7)
    cax.set_xlim(-0.7, len(rows) - 0.3)
    cax.set_ylabel("wall s per unit strain\n(cpu backend, 1 thread)")
    cax.set_title("cost: time loop per unit strain, cpu backend, 1 thread (cases that did not finish: "
                  "the process wall time)", fontsize=10)
    cax.grid(alpha=0.25, axis="y", which="both")
    fig.suptitle("Accuracy map: error of Taylor's D, fluctuation and cost, one axis at a time "
                 "(data/validation/accuracy_map.csv)", fontsize=12)
    fig.savefig(png_path, dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    a = sys.argv[1:]
    draw(a[0] if a else os.path.join(ROOT, "data/validation/accuracy_map.csv"),
         a[1] if len(a) > 1 else os.path.join(ROOT, "docs/figures/accuracy_map.png"))
