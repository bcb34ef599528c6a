#!/usr/bin/python3
"""Why a stable capsule's Taylor D swings: run variants of one capsule case, measure the swing.

usage: scripts/capsule_swing.py CASES OUT.csv [--exe PATH] [--runs DIR] [--backend cpu|reference]
                                [--analyse-only] [--missing] [--only TAG ...] [--from STRAIN]
                                [--figure PNG] [--plot TAG ...]

CASES has the format of scripts/capsule_sweep.py (a tag, then `section.key=value` overrides of
data/scenes/capsule_shear.toml); its FIRST case is the base, every other case should change one
thing from it. The cases run one after the other, each on one thread (`--threads 1`), into
DIR/<tag> (default runs/swing/<tag>). `--analyse-only` runs nothing and re-analyses the run
directories that exist; `--missing` runs only the cases without a finished run (summary.json).

Per case, over strain t >= --from (default 3) to the end of the run (docs/stability.md, "Why a stable capsule's D swings"):
  D_mean, mu_sp_mean     means of taylor_D and mu_sp
  *_swing_pct            (max - min) / 2 / mean, in percent
  D_std_pct              the standard deviation over the mean (the quality block's measure, but
                         over this window)
  D_swing_half_pct       the swing of D over the second half of the run (the quality block's window)
  period_strain          the period of the largest peak of the periodogram of D - mean (periods
                         0.5 to 8 strain units, direct DFT on a fine grid of periods)
  period_zc_strain       2 x the mean spacing of the zero crossings of D - mean (3-point smoothed)
  T_iso_slope            the growth per unit strain of the mean isotropic tension / Gs (least
                         squares): elastic strain the membrane accumulates while tank-treading
  omega_tt               with VTK snapshots (output.vtk = true): the tank-treading rate of the
                         membrane, d(angle about x)/d(strain) of its 12 five-valent nodes, t >= 2
  lag_vs_base            the shift L [strain] that best correlates D_case(t + L) with D_base(t) over
                         4 <= t <= t_end - 3 (a turned mesh shows up as L = -turn / omega_tt)
  sigma, h_dx            the membrane stability number and the mesh spacing h [dx] that
                         `rbcrheo info` prints (docs/stability.md)
  status                 stable, or where the solver stopped the run (no summary.json)
  key, value             what the case changes from the base (the overrides that differ)
The CSV's last column, `overrides`, holds the exact --set overrides of the case.
Two tokens of a case line are not overrides: `exe=PATH` runs that case with another rbcrheo binary
(a prototype build; the case is skipped when PATH does not exist) and `env=NAME=VALUE` sets an
environment variable for it; both are recorded in `key`/`value`.
With --figure, D(strain) of the base and of the --plot cases (default: all), and the swing of
every case against h/dx and against Sigma, are drawn into PNG.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_sweep import ROOT, case_command, parse_cases, write_rows  # noqa: E402

FIELDS = ["variant", "key", "value", "sigma", "h_dx", "status", "D_mean", "D_swing_pct", "D_std_pct",
          "D_swing_half_pct", "period_strain", "period_zc_strain", "mu_sp_mean", "mu_sp_swing_pct", "theta_over_pi",
          "T_iso_slope", "omega_tt", "lag_vs_base", "t_from", "t_end", "wall_s", "overrides"]


def small_deformation_D(C, Ca0):
    """Taylor D of a Skalak capsule to first order in Ca0 (Gs-based Ca0; C = 1 gives 25/12 Ca0)."""
    return 1.25 * (2.0 + 3.0 * C) / (1.0 + 2.0 * C) * Ca0


def split_tokens(sets):
    """(overrides, exe or None, env dict) of a case line's tokens (exe= and env= are not --set)."""
    ov, exe, env = [], None, {}
    for t in sets:
        if t.startswith("exe="):
            exe = t[4:] if os.path.isabs(t[4:]) else os.path.join(ROOT, t[4:])
        elif t.startswith("env="):
            k, v = t[4:].split("=", 1)
            env[k] = v
        else:
            ov.append(t)
    return ov, exe, env


def overrides(sets):
    """{section.key: value} of a case's overrides (scene= is kept as a key too)."""
    return dict(s.split("=", 1) for s in sets)


def changed(base, sets):
    """What a case changes from the base: 'key', 'value' (several joined with '; ')."""
    o = overrides(sets)
    diff = [(k, v) for k, v in o.items() if base.get(k) != v and not k.startswith("output.")] + \
           [(k, "(scene default)") for k in base if k not in o and not k.startswith("output.")]
    if not diff:
        return "", ""
    return "; ".join(k for k, _ in diff), "; ".join(v for _, v in diff)


def info_numbers(exe, sets):
    """The membrane stability number and the mesh spacing h [dx] that `rbcrheo info` prints."""
    cmd, _ = case_command(exe, "info", sets, "/nonexistent")
    sets_args = [x for i, a in enumerate(cmd) if a == "--set" for x in ("--set", cmd[i + 1])]
    p = subprocess.run([exe, "info", cmd[2], *sets_args], capture_output=True, text=True)
    out = {"sigma": float("nan"), "h_dx": float("nan")}
    for line in p.stdout.splitlines():
        if line.strip().startswith("membrane stability number"):
            out["sigma"] = float(line.split()[3])
        elif line.strip().startswith("mesh spacing h [dx]"):
            out["h_dx"] = float(line.split()[4])
    return out


def periodogram_period(t, x, lo=0.5, hi=8.0, n=3001):
    """The period of the largest |DFT|^2 of x (mean removed) on a grid of periods [lo, hi]."""
    x = x - x.mean()
    hi = min(hi, t[-1] - t[0])
    periods = np.linspace(lo, hi, n)
    power = np.abs(np.exp(-2j * np.pi * np.outer(1.0 / periods, t)) @ x) ** 2
    return float(periods[np.argmax(power)])


def zero_crossing_period(t, x):
    x = x - x.mean()
    if len(x) >= 3:
        x = np.convolve(x, np.ones(3) / 3, mode="same")[1:-1]
        t = t[1:-1]
    s = np.signbit(x)
    idx = np.nonzero(s[1:] != s[:-1])[0]
    if len(idx) < 3:
        return float("nan")
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])  # linear interpolation
    return float(2.0 * np.mean(np.diff(tc)))


def read_series(out):
    rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
    if not rows:
        return {"t": np.array([])}
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def analyse(out, t_from):
    s = read_series(out)
    j = json.load(open(os.path.join(out, "summary.json")))
    m = s["t"] >= t_from
    t, D, mu = s["t"][m], s["taylor_D"][m], s["mu_sp"][m]

    def swing(x):
        return 100.0 * (x.max() - x.min()) / 2.0 / abs(x.mean())

    return {
        "D_mean": f"{D.mean():.6f}", "D_swing_pct": f"{swing(D):.2f}", "D_std_pct": f"{100 * D.std() / D.mean():.2f}",
        "D_swing_half_pct": f"{swing(s['taylor_D'][s['t'] >= s['t'][-1] / 2]):.2f}",
        "period_strain": f"{periodogram_period(t, D):.2f}", "period_zc_strain": f"{zero_crossing_period(t, D):.2f}",
        "mu_sp_mean": f"{mu.mean():.6f}", "mu_sp_swing_pct": f"{swing(mu):.2f}",
        "theta_over_pi": f"{s['theta'][m].mean() / math.pi:.4f}",
        "T_iso_slope": f"{np.polyfit(t, s['T_iso'][m], 1)[0]:.2e}",
        "t_from": t_from, "t_end": f"{s['t'][-1]:.2f}", "wall_s": f"{j['wall_seconds']:.0f}",
    }


def tank_treading_rate(out):
    """d(angle about x)/d(strain) of the five-valent nodes from the cells_N.vtp snapshots (or '')."""
    import re
    from membrane_vtp import read_vtp
    pvd = os.path.join(out, "fields.pvd")
    if not os.path.exists(pvd):
        return ""
    snaps = sorted((float(m.group(1)), m.group(2)) for m in
                   re.finditer(r'timestep="([^"]+)" part="1" file="(cells_\d+\.vtp)"', open(pvd).read()))
    snaps = [(t, f) for t, f in snaps if t >= 2.0]
    if len(snaps) < 4:
        return ""
    tri = read_vtp(os.path.join(out, snaps[0][1]))["triangles"]
    five = np.nonzero(np.bincount(tri.ravel()) == 5)[0]
    ang = []
    for _, f in snaps:
        x = read_vtp(os.path.join(out, f))["points"].astype(float)
        r = x[five] - x.mean(axis=0)
        ang.append(np.arctan2(r[:, 2], r[:, 1]))
    ang = np.unwrap(np.array(ang), axis=0)
    t = np.array([t for t, _ in snaps])
    return f"{np.mean([np.polyfit(t, ang[:, k], 1)[0] for k in range(len(five))]):.4f}"


def lag_against(base_out, out):
    """The shift L [strain] maximising the correlation of D(t + L) with the base's D(t)."""
    a, b = read_series(base_out), read_series(out)
    m = (a["t"] >= 4.0) & (a["t"] <= min(a["t"][-1], b["t"][-1]) - 3.0)
    if m.sum() < 20:  # too short a run to compare
        return ""
    lags = np.arange(-3.0, 3.0001, 0.05)
    c = [np.corrcoef(a["taylor_D"][m], np.interp(a["t"][m] + L, b["t"], b["taylor_D"]))[0, 1] for L in lags]
    return f"{lags[int(np.argmax(c))]:+.2f} (r = {max(c):.2f})"


def figure(path, cases, results, runs, t_from, plot_tags):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    base_tag = cases[0][0]
    stable = [t for t, _ in cases if t in results and results[t]["status"] == "stable"]
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(16, 5), gridspec_kw={"width_ratios": [1.6, 1, 1]})
    tags = [base_tag] + [t for t in stable[1:] if not plot_tags or t in plot_tags]
    for tag in tags:
        s = read_series(os.path.join(runs, tag))
        a1.plot(s["t"], s["taylor_D"], lw=2.2 if tag == base_tag else 1.2, color="k" if tag == base_tag else None,
                label=f"{tag} (±{results[tag]['D_swing_pct']}%)")
    o = overrides(cases[0][1])
    D0 = small_deformation_D(float(o.get("cells.C", 100)), float(o.get("cells.Ca0", 0.05)))
    a1.axhline(D0, color="grey", ls="--", lw=1, label=f"small-deformation theory {D0:.4f}")
    a1.axvline(t_from, color="grey", ls=":", lw=1)
    a1.set_xlabel("strain γ̇0 t")
    a1.set_ylabel("Taylor D")
    a1.set_ylim(0.85 * D0, 1.4 * D0)
    a1.legend(fontsize=7, loc="lower right", ncol=2)
    a1.set_title("D(strain); swing = (max − min)/2/mean over strain ≥ %g" % t_from, fontsize=9)
    for ax, col, label in ((a2, "h_dx", "membrane mesh spacing h / Δx"),
                           (a3, "sigma", "membrane stability number Σ = K dt/(μ0 h)")):
        for i, tag in enumerate(stable):
            r = results[tag]
            x, y = float(r[col]), float(r["D_swing_pct"])
            proto = "binary" in r["key"]  # a prototype build (exe= token)
            ax.plot(x, y, "s" if tag == base_tag else "D" if proto else "o",
                    color="k" if tag == base_tag else "C1" if proto else "C0", ms=6)
            offset = ((4, 3), (4, -9), (-8 - 5 * len(tag), 3))[i % 3]
            ax.annotate(tag, (x, y), textcoords="offset points", xytext=offset, fontsize=7)
        for tag in results:
            if results[tag]["status"] != "stable":
                x = float(results[tag][col])
                ax.plot(x, 15.0, "x", color="C3", ms=8)
                ax.annotate(f"{tag}: {results[tag]['status'].split(' (')[0]}", (x, 15.0), textcoords="offset points",
                            xytext=(-60, 6), fontsize=7, color="C3")
        ax.axhline(1.0, color="C2", ls="--", lw=1)
        ax.set_yscale("log")
        ax.set_ylim(0.3, 25)
        ax.set_xlabel(label)
        ax.set_ylabel("swing of D [% of its mean]")
    a2.set_title("swing against the mesh spacing (green: 1% target)", fontsize=9)
    a3.set_title("swing against Σ (red ×: stopped by the solver)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases")
    ap.add_argument("out")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    ap.add_argument("--runs", default=os.path.join(ROOT, "runs/swing"), help="run directories go under DIR")
    ap.add_argument("--backend", default="cpu", choices=["cpu", "reference"])
    ap.add_argument("--analyse-only", action="store_true", help="run nothing; analyse the run directories there are")
    ap.add_argument("--missing", action="store_true", help="run only the cases without a finished run directory")
    ap.add_argument("--only", nargs="+", default=None, help="run only these tags (all are analysed)")
    ap.add_argument("--from", dest="t_from", type=float, default=3.0, help="start of the analysis window [strain]")
    ap.add_argument("--figure", default=None, help="write the figure to this PNG")
    ap.add_argument("--plot", nargs="+", default=None, help="cases drawn in D(strain) beside the base")
    a = ap.parse_args()
    cases = parse_cases(a.cases)
    base = overrides(split_tokens(cases[0][1])[0])
    results = {}
    for tag, tokens in cases:
        sets, exe, env = split_tokens(tokens)
        out = os.path.join(a.runs, tag)
        done = os.path.exists(os.path.join(out, "summary.json"))
        run = not a.analyse_only and (a.only is None or tag in a.only) and not (a.missing and done)
        if run and exe and not os.path.exists(exe):
            print(f"{tag}: skipped, no {exe} (a prototype build, docs/stability.md, section on the swing)", flush=True)
            run = False
        if run:
            cmd, out = case_command(exe or a.exe, tag, sets, a.runs, a.backend)
            print(f"{tag}: running", flush=True)
            p = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, **env})
            if p.returncode != 0:
                print(f"FAILED {tag}: exit {p.returncode}: {p.stderr.strip()[-400:]}", file=sys.stderr, flush=True)
            done = p.returncode == 0
        if not done and not os.path.exists(os.path.join(out, "timeseries.csv")):
            continue
        key, value = changed(base, sets) if tag != cases[0][0] else ("(base)", "")
        if exe or env:
            extra = ([f"exe={os.path.relpath(exe, ROOT) if exe.startswith(ROOT) else exe}"] if exe else []) + \
                    [f"env={k}={v}" for k, v in env.items()]
            key = "; ".join(([key] if key else []) + ["binary"])
            value = "; ".join(([value] if value else []) + [" ".join(extra)])
        nums = info_numbers(exe if exe and os.path.exists(exe) else a.exe, sets)
        r = {"variant": tag, "key": key, "value": value, "sigma": f"{nums['sigma']:.1f}",
             "h_dx": f"{nums['h_dx']:.2f}", "overrides": " ".join(tokens)}
        if done:
            r.update(status="stable", **analyse(out, a.t_from), omega_tt=tank_treading_rate(out))
            base_out = os.path.join(a.runs, cases[0][0])
            if tag != cases[0][0] and os.path.exists(os.path.join(base_out, "summary.json")):
                r["lag_vs_base"] = lag_against(base_out, out)
        else:  # stopped by the solver (docs/stability.md, section 4): the strain it reached
            s = read_series(out)
            r.update(status=f"stopped at t = {s['t'][-1]:.2f} (no summary.json)" if len(s["t"]) else "stopped")
        results[tag] = r
        print(f"{tag}: {r['status']} D {r.get('D_mean')} ±{r.get('D_swing_pct')}% (std {r.get('D_std_pct')}%) "
              f"period {r.get('period_strain')} mu_sp {r.get('mu_sp_mean')} ±{r.get('mu_sp_swing_pct')}%  "
              f"Sigma {r['sigma']}  {r.get('wall_s')} s", flush=True)
    write_rows(a.out, FIELDS, cases, results)
    print(f"wrote {a.out} ({len(results)} of {len(cases)} cases)")
    if a.figure and cases[0][0] in results:
        figure(a.figure, cases, results, a.runs, a.t_from, a.plot)


if __name__ == "__main__":
    main()
