#!/usr/bin/python3
"""The paper's cases beside rbcrheo's (docs/paper.md), regenerated from the stored analysis outputs.

usage: scripts/paper_table.py [--data data/paper] [--write docs/paper.md]

Each run kept under DATA/<case>/a<a0>/ holds summary.json (the run's), analysis.json
(`rbcrheo analyze DIR --json`) and run_info.json (backend, card, date, commit, wall seconds).
<case> is a scene of data/scenes/paper/ (height_H7.5, height_H10, height_H12.5,
physiological_f0.5, ...). The table gives, per case and resolution, the paper's
delta/pi, |mu_sp|^amp, eta'/mu0, eta''/mu0 (app. A, table of the domain height) beside ours,
the error eps(chi) = |chi / chi(H = 10 a0) - 1| at the same resolution (the paper's definition),
the inertial part of delta (chapter 4.6) and the run time. --write replaces the block between
<!-- paper-table:begin --> and <!-- paper-table:end --> in the given file; without it, the
table goes to stdout.
"""
import argparse
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Paper, app. A, table of the domain height (phi = 0.21, Ca0 = 0.4, lambda = 5, f_in = 1):
# (cells, delta/pi, |mu_sp|amp, eta'/mu0, eta''/mu0).
PAPER = {
    "height_H7.5": (258, -0.19032, 0.59599, 0.49259, 0.33550),
    "height_H10": (344, -0.19069, 0.53463, 0.44153, 0.30146),
    "height_H12.5": (442, -0.18874, 0.54107, 0.44871, 0.30235),
}
KEYS = ("delta_over_pi", "amplitude", "eta_prime", "eta_double_prime")
NAMES = ("δ/π", "\\|μ_sp\\|^amp", "η′/μ0", "η″/μ0")


def load(path):
    with open(path) as f:
        return json.load(f)


def runs(data):
    """(case, a0, analysis, summary, info) for every stored run, in case then a0 order."""
    out = []
    if not os.path.isdir(data):
        return out
    for case in sorted(os.listdir(data)):
        cdir = os.path.join(data, case)
        if not os.path.isdir(cdir):
            continue
        for res in sorted(os.listdir(cdir)):
            m = re.fullmatch(r"a(\d+)", res)
            d = os.path.join(cdir, res)
            if not m or not os.path.exists(os.path.join(d, "analysis.json")):
                continue
            info = load(os.path.join(d, "run_info.json")) if os.path.exists(os.path.join(d, "run_info.json")) else {}
            summ = load(os.path.join(d, "summary.json")) if os.path.exists(os.path.join(d, "summary.json")) else {}
            out.append((case, int(m.group(1)), load(os.path.join(d, "analysis.json")), summ, info))
    return out


def fmt(v, p=5):
    return "–" if v is None else f"{v:.{p}f}"


def table(data):
    rs = runs(data)
    ref = {(c, a): an for c, a, an, _, _ in rs if c == "height_H10"}
    lines = ["| case | a0 | cells | source | " + " | ".join(NAMES) + " | ε(δ/π) | ε(\\|μ_sp\\|) | ε(η′) | ε(η″) "
             "| θ_c/π | δ_c/π | periods | run time |",
             "|---|---|---|---|" + "---|" * 8 + "---|---|---|---|"]
    cases = sorted({c for c, *_ in rs} | set(PAPER), key=lambda c: (not c.startswith("height"), c))
    for case in cases:
        if case in PAPER:
            p = PAPER[case]
            pref = PAPER["height_H10"]
            eps = ["–" if case == "height_H10" else fmt(abs(p[1 + k] / pref[1 + k] - 1)) for k in range(4)]
            lines.append(f"| {case} | 16 | {p[0]} | paper | " + " | ".join(fmt(v) for v in p[1:]) + " | "
                         + " | ".join(eps) + " | – | – | ≥ 10 | GPU (paper) |")
        for c, a0, an, summ, info in rs:
            if c != case:
                continue
            vals = [an.get(k) for k in KEYS]
            r = ref.get(("height_H10", a0)) if case.startswith("height") else None
            eps = ["–"] * 4
            if r and case != "height_H10":
                eps = [fmt(abs(v / r[k] - 1)) for v, k in zip(vals, KEYS)]
            th = an.get("seen_shear_rate_phase_over_pi")
            dc = an.get("delta_seen_over_pi")
            secs = info.get("wall_seconds", summ.get("wall_seconds"))
            where = info.get("card") or info.get("backend") or summ.get("backend", "?")
            cells = info.get("cells", "?")
            lines.append(f"| {case} | {a0} | {cells} | rbcrheo | " + " | ".join(fmt(v) for v in vals) + " | "
                         + " | ".join(eps) + f" | {fmt(th, 4)} | {fmt(dc, 4)} | {an.get('periods_used', '?')} | "
                         + (f"{secs / 60:.1f} min, {where}" if secs else where) + shared(info) + " |")
    return "\n".join(lines) + "\n"


def shared(info):
    """The cases that ran at the same time on the same card (run_info.json `side_by_side`), which
    share its time: a run alone takes less."""
    others = info.get("side_by_side") or []
    return f" (side by side with {', '.join(others)})" if others else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=os.path.join(ROOT, "data/paper"))
    ap.add_argument("--write", default=None)
    a = ap.parse_args()
    t = table(a.data)
    if not a.write:
        sys.stdout.write(t)
        return 0
    text = open(a.write).read()
    b, e = "<!-- paper-table:begin -->", "<!-- paper-table:end -->"
    if b not in text or e not in text:
        print(f"paper_table: {a.write} has no {b} ... {e} block", file=sys.stderr)
        return 2
    text = text[: text.index(b) + len(b)] + "\n" + t + text[text.index(e):]
    with open(a.write, "w") as f:
        f.write(text)
    print(f"wrote the table into {a.write}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
