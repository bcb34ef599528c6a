#!/usr/bin/env python3
"""GPU-minutes per scene, extrapolated from measured step times (docs/gpu-performance.md, "Time to solution").

The step time of a coupled run is a per-step part, a lattice part and a membrane part,
    t_step = t_0 + t_node N + t_marker M,
with N lattice nodes and M membrane nodes. The coefficients come from data/perf/gpu_step_model.csv
(measured on an H100): t_node from bench_gpu_coupled's fluid step with its force, tau and u
fields, t_marker from the rest of its coupled step (a large scene, where launches do not count),
and t_0 from a whole run of a small scene (a paper case at a0 = 8): what its wall time per step
holds beyond t_node N + t_marker M (kernel launches, host synchronisation, the sampled
observables and outputs). FP32 storage (gpu.precision = "fp32") takes t_node from the FP32 fluid
step measured the same way (fluid_step_fp32), and FP32 arithmetic ("fp32-arithmetic") from
fluid_step_fp32_arithmetic where the model file has it; both leave t_marker alone (the cell
stages are FP64 either way) and store 152 B per node less. The steps, N and M of each scene come from `rbcrheo info --json`, so the table
follows the scene files.

    scripts/gpu_time_to_solution.py                      # the paper's cases at a0 = 8, 12, 16
    scripts/gpu_time_to_solution.py --csv out.csv --markdown out.md
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

# The largest scene of the same phi and resolution on a card: the device estimate per lattice node
# (membrane nodes included, in proportion) into 95% of 80 GB (docs/memory.md keeps 5% for the
# CUDA context and fragmentation).
CARD_BYTES = 0.95 * 80e9
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The membrane mesh near one lattice spacing, as the paper's (data/scenes/paper/*.toml header).
MESH_LEVEL = {4: 2, 6: 3, 8: 3, 12: 4, 16: 4}


def load_model(path):
    with open(path) as f:
        rows = {r["quantity"]: r for r in csv.DictReader(f)}
    need = ["fluid_step_fp64", "fluid_nodes", "coupled_step_fp64", "coupled_markers", "fluid_step_fp32",
            "run_step_fp64", "run_nodes", "run_markers"]
    missing = [k for k in need if k not in rows]
    if missing:
        sys.exit(f"gpu_time_to_solution: {path} lacks {', '.join(missing)}")
    v = {k: float(rows[k]["value"]) for k in need}
    t_node = v["fluid_step_fp64"] / v["fluid_nodes"]  # ms per lattice node and step
    t_marker = (v["coupled_step_fp64"] - v["fluid_step_fp64"]) / v["coupled_markers"]
    t_0 = v["run_step_fp64"] - t_node * v["run_nodes"] - t_marker * v["run_markers"]
    if t_0 < 0:
        sys.exit(f"gpu_time_to_solution: {path}: the measured run ({v['run_step_fp64']} ms a step) is faster than "
                 "its lattice and membrane parts; the coefficients do not belong together")
    t_nodes = {"fp64": t_node, "fp32": v["fluid_step_fp32"] / v["fluid_nodes"]}
    if "fluid_step_fp32_arithmetic" in rows:  # optional: models before decision 56 lack it
        t_nodes["fp32-arithmetic"] = float(rows["fluid_step_fp32_arithmetic"]["value"]) / v["fluid_nodes"]
    return {"t_node": t_nodes, "t_marker": t_marker,
            "t_0": t_0, "card": rows["coupled_step_fp64"]["card"], "commit": rows["coupled_step_fp64"]["commit"]}


def step_ms(model, precision, nodes, markers):
    """t_step = t_0 + t_node N + t_marker M [ms] (the module's model)."""
    return model["t_0"] + model["t_node"][precision] * nodes + model["t_marker"] * markers


def scene_counts(exe, scene, a0, extra=()):
    """steps, N, M and the FP64 device estimate of a scene at a0, or the reason it cannot run there."""
    sets = ["domain.a0_nodes=%d" % a0]
    if a0 in MESH_LEVEL:
        sets.append("cells.mesh_level=%d" % MESH_LEVEL[a0])
    sets += list(extra)
    cmd = [exe, "info", scene, "--json"] + [x for s in sets for x in ("--set", s)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode == 2:  # the scene refused at this resolution (e.g. too dense to pack): say why
        return {"refused": r.stderr.strip().split("\n")[-1].replace("rbcrheo: error: ", "")}
    if r.returncode != 0:
        sys.exit(f"gpu_time_to_solution: {' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()}")
    j = json.loads(r.stdout)
    return {"steps": j["total_steps"], "nodes": j["lattice"]["nodes"], "markers": j["cells"] * j["nodes_per_cell"],
            "cells": j["cells"], "gpu_memory_gb": j["gpu_memory_gb"]}


# FP32 storage saves 2 lattices x 19 populations x (8 - 4) B per node of the device estimate
# (core/memory/memory_model.cpp, device_memory_estimate).
FP32_SAVING_B_PER_NODE = 2 * 19 * (8 - 4)


def table(exe, scenes, a0s, model, budget_min, extra=()):
    rows = []
    for scene in scenes:
        name = os.path.splitext(os.path.basename(scene))[0]
        for a0 in a0s:
            c = scene_counts(exe, scene, a0, extra)
            for precision in model["t_node"]:
                row = {"case": name, "a0": a0, "precision": precision}
                if "refused" in c:
                    row["refused"] = c["refused"]
                    rows.append(row)
                    continue
                ms = step_ms(model, precision, c["nodes"], c["markers"])
                minutes = c["steps"] * ms / 6e4
                gb = c["gpu_memory_gb"] - (FP32_SAVING_B_PER_NODE * c["nodes"] * 1e-9 if precision != "fp64" else 0)
                row.update({"steps": c["steps"], "nodes": c["nodes"], "cells": c["cells"], "markers": c["markers"],
                            "ms_per_step": ms, "gpu_minutes": minutes, "gpu_memory_gb": gb,
                            "largest_nodes_80gb": CARD_BYTES / (gb * 1e9 / c["nodes"]),
                            "fits_budget": minutes <= budget_min})
                rows.append(row)
    return rows


def markdown(rows, model, budget_min):
    out = ["| case | a0 | precision | steps | cells | ms/step | GPU-minutes | GB | within %g min | largest on 80 GB |"
           % budget_min, "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "refused" in r:
            if r["precision"] == "fp64":
                out.append("| %s | %d | either | – | – | – | cannot run at this a0: %s | – | – | – |" % (
                    r["case"], r["a0"], r["refused"].split(": allowed")[-1].strip().lstrip(":").strip()))
            continue
        out.append("| %s | %d | %s | %s | %d | %.2f | %s | %.2f | %s | %.0f M nodes (%.0f³) |" % (
            r["case"], r["a0"], r["precision"], format(r["steps"], ","), r["cells"], r["ms_per_step"],
            format(round(r["gpu_minutes"]), ","), r["gpu_memory_gb"], "yes" if r["fits_budget"] else "no",
            r["largest_nodes_80gb"] * 1e-6, r["largest_nodes_80gb"] ** (1 / 3)))
    out.append("")
    t_nodes = ", ".join("%.4g ns (%s)" % (t * 1e6, p) for p, t in model["t_node"].items())
    out.append("(t_0 = %.3g ms per step, t_node = %s per lattice node, t_marker = %.4g ns per membrane node, "
               "from %s at commit %s: data/perf/gpu_step_model.csv.)" % (
                   model["t_0"], t_nodes, model["t_marker"] * 1e6, model["card"], model["commit"]))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenes", nargs="*", help="scene files (default: data/scenes/paper/*.toml)")
    ap.add_argument("--a0", type=int, nargs="+", default=[8, 12, 16], help="domain.a0_nodes values")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build/release/apps/rbcrheo"))
    ap.add_argument("--model", default=os.path.join(ROOT, "data/perf/gpu_step_model.csv"))
    ap.add_argument("--set", action="append", default=[], help="scene override for every case, as rbcrheo --set")
    ap.add_argument("--budget-minutes", type=float, default=60.0, help="the 'within' column (default 60)")
    ap.add_argument("--csv", help="write the rows here")
    ap.add_argument("--markdown", help="write the table here (default: print it)")
    a = ap.parse_args()
    if any(x < 2 for x in a.a0):
        ap.error("--a0: allowed 2 or more")
    scenes = a.scenes or sorted(glob.glob(os.path.join(ROOT, "data/scenes/paper/*.toml")))
    model = load_model(a.model)
    rows = table(a.exe, scenes, a.a0, model, a.budget_minutes, a.set)
    if a.csv:
        fields = ["case", "a0", "precision", "steps", "nodes", "cells", "markers", "ms_per_step", "gpu_minutes",
                  "gpu_memory_gb", "largest_nodes_80gb", "fits_budget", "refused"]
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)
    md = markdown(rows, model, a.budget_minutes)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(md)
    else:
        sys.stdout.write(md)


if __name__ == "__main__":
    main()
