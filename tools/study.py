#!/usr/bin/env python3
"""The speed/accuracy study (docs/performance.md): runs the plate-impact set-up of
data/study/*.json through `ver run` over grid resolution, model levels, Newton tolerances, CFL
numbers and thread counts, extracts the behind-shock state of each run with `ver shock`, and
writes results.csv, results.json and a Markdown table (results.md) into --out; with --doc it
also puts the table between the study markers of docs/performance.md.

    python3 tools/study.py [--config data/study/study.json] [--quick] [--ver build/release/ver]
                           [--out out/study] [--doc docs/performance.md]

Errors: |x - x_ref| / x_ref of the behind-shock density (layer mean) and pressure (core
median) against the finest full-model run of the same velocity. Cost: the run's wall time,
the VER hooks' time per cell and cycle (timing.json) and copper's. No run is timed twice;
the figures are single measurements on whatever the machine was doing.
"""
import argparse
import datetime
import json
import math
import os
import platform
import resource
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def machine():
    model, cores = platform.processor() or platform.machine(), os.cpu_count()
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return f"{model}, {cores} cores"


def load_average():
    try:
        return os.getloadavg()[0]
    except OSError:
        return float("nan")


def variants(cfg):
    """Every run: (velocity entry, label, group, cells, overrides, cfl, threads)."""
    out = []
    cfl0 = cfg["default_cfl"]
    for v in cfg["velocities"]:
        for n in cfg["grid"]:
            out.append((v, f"grid {n}", "grid", n, "", cfl0, 1))
        n = cfg["level_cells"]
        for name, ov in cfg["levels"].items():
            if name != "full":
                out.append((v, name, "level", n, ov, cfl0, 1))
        for tol in cfg["ntol"]:
            if tol != 1e-13:
                out.append((v, f"NTOL {tol:g}", "ntol", n, f"NTOL = {tol:g}", cfl0, 1))
        for c in cfg["cfl"]:
            if c != cfl0:
                out.append((v, f"CFL {c:g}", "cfl", n, "", c, 1))
        for t in cfg["threads"]:
            out.append((v, f"grid {cfg['grid'][-1]}, {t} threads", "threads", cfg["grid"][-1],
                        "", cfl0, t))
    return out


def write_deck(cfg, cfg_dir, out_dir, run):
    v, label, group, cells, ov, cfl, threads = run
    with open(os.path.join(cfg_dir, cfg["template"])) as f:
        text = f.read()
    name = f"v{v['kms']:g}_{group}_{label}".replace(" ", "_").replace(",", "")
    deck = os.path.join(out_dir, "decks", name + ".in")
    os.makedirs(os.path.dirname(deck), exist_ok=True)
    fill = {
        "velocity_kms": f"{v['kms']:g}", "velocity": f"{v['kms'] * 1e5:g}",
        "cells": str(cells), "label": label, "tstop": f"{v['tstop']:g}",
        "edit": f"{v['tstop'] / cfg['edits']:.6g}", "cfl": f"{cfl:g}", "threads": str(threads),
        "x1": f"{v['x1']:g}", "x_sand": f"{v['x_sand']:g}",
        "vpdata": os.path.join(ROOT, "data", "VP_data"), "overrides": ov,
    }
    for k, val in fill.items():
        text = text.replace("{" + k + "}", val)
    with open(deck, "w") as f:
        f.write(text)
    return name, deck


def timed_run(ver, deck, run_dir):
    """One `ver run`; its wall time (timing.json) and the child's CPU time (user + sys)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([ver, "run", deck, "--out", run_dir, "--quiet", "--force"],
                       capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"study: ver run {deck} failed ({p.returncode}): {p.stderr.strip()}")
    with open(os.path.join(run_dir, "timing.json")) as f:
        wall = json.load(f)["wall_time_s"]
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def run_one(ver, cfg, cfg_dir, out_dir, run):
    name, deck = write_deck(cfg, cfg_dir, out_dir, run)
    run_dir = os.path.join(out_dir, "runs", name)
    load = load_average()
    # repeated runs give identical results; the fastest repetition's clocks are kept (the
    # least disturbed by other jobs), its timing.json copied aside
    best = None
    for rep in range(max(1, cfg.get("repeat", 1))):
        wall, cpu = timed_run(ver, deck, run_dir)
        if best is None or wall < best[0]:
            best = (wall, cpu)
            shutil.copy(os.path.join(run_dir, "timing.json"),
                        os.path.join(run_dir, "timing_best.json"))
    s = subprocess.run([ver, "shock", run_dir], capture_output=True, text=True)
    shock = json.loads(s.stdout) if s.stdout.strip() else {"status": s.stderr.strip()}
    with open(os.path.join(run_dir, "timing_best.json")) as f:
        timing = json.load(f)
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    v, label, group, cells, ov, cfl, threads = run
    ver_m = next(m for m in timing["materials"] if m["kind"] == "VER hooks")
    cu = next(m for m in timing["materials"] if m["kind"] == "host")
    row = {
        "velocity_kms": v["kms"], "label": label, "group": group, "cells": cells,
        "overrides": ov, "cfl": cfl, "threads": threads, "status": summary["status"],
        "cycles": summary["cycles"], "wall_s": timing["wall_time_s"], "cpu_s": best[1],
        "repeats": max(1, cfg.get("repeat", 1)),
        "cell_updates_per_s": timing["cell_updates_per_second"],
        "ver_ns_per_cell_cycle": ver_m["ns_per_cell_cycle"],
        "ver_cpu_ns_per_cell_cycle": ver_m["cpu_ns_per_cell_cycle"],
        "copper_cpu_ns_per_cell_cycle": cu["cpu_ns_per_cell_cycle"],
        "verdrv_ns_per_cell": ver_m["VERDRV"]["ns_per_cell"],
        "eosvev_ns_per_cell": ver_m["EOSVEV"]["ns_per_cell"],
        "copper_ns_per_cell_cycle": cu["ns_per_cell_cycle"],
        "newton_per_cell_cycle": summary["ver_hooks"]["newton_iterations"] /
        max(ver_m["cell_cycles"], 1),
        "load_before": load, "shock_status": shock.get("status", "?"),
    }
    if shock.get("status") == "ok":
        for k in ("p", "pxx", "rho", "up", "us"):
            row[k] = shock[k]["value"]
            row[k + "_err"] = shock[k]["uncertainty"]
        row["rho_rh"] = shock["rho_rankine_hugoniot"]["value"]
        row["pxx_rh"] = shock["pxx_rankine_hugoniot"]["value"]
    return row


def add_errors(rows, cfg):
    finest = cfg["grid"][-1]
    for v in {r["velocity_kms"] for r in rows}:
        ref = next(r for r in rows if r["velocity_kms"] == v and r["group"] == "grid" and
                   r["cells"] == finest)
        for r in rows:
            if r["velocity_kms"] != v:
                continue
            for k in ("rho", "p"):
                ok = k in r and k in ref
                r["err_" + k] = abs(r[k] - ref[k]) / ref[k] if ok else float("nan")


def convergence(rows, cfg):
    """Per velocity: the density on each grid, its error against the finest, the observed
    order between consecutive grids, and the reference-free order from three grids."""
    out = []
    for v in sorted({r["velocity_kms"] for r in rows}):
        g = sorted((r for r in rows if r["velocity_kms"] == v and r["group"] == "grid"),
                   key=lambda r: r["cells"])
        rho = [r.get("rho", float("nan")) for r in g]
        err = [r["err_rho"] for r in g]
        orders = []
        for i in range(len(g) - 2):
            e0, e1 = err[i], err[i + 1]
            orders.append(math.log2(e0 / e1) if e0 > 0 and e1 > 0 else float("nan"))
        self_orders = []
        for i in range(len(g) - 2):
            d0, d1 = abs(rho[i] - rho[i + 1]), abs(rho[i + 1] - rho[i + 2])
            self_orders.append(math.log2(d0 / d1) if d0 > 0 and d1 > 0 else float("nan"))
        out.append({"velocity_kms": v, "cells": [r["cells"] for r in g], "rho": rho,
                    "err_rho": err, "order_vs_reference": orders,
                    "order_three_grids": self_orders})
    return out


def level_summary(rows, cfg):
    """Per velocity and variant run at level_cells: its cost and its deviation against the full
    model on the same grid (the level's own error, without the grid's)."""
    out = []
    n = cfg["level_cells"]
    for v in sorted({r["velocity_kms"] for r in rows}):
        full = next(r for r in rows if r["velocity_kms"] == v and r["group"] == "grid" and
                    r["cells"] == n)
        for r in rows:
            if r["velocity_kms"] != v or r["group"] not in ("level", "ntol", "cfl"):
                continue
            dev = {}
            for k in ("rho", "p"):
                ok = k in r and k in full
                dev[k] = (r[k] - full[k]) / full[k] if ok else float("nan")
            out.append({"velocity_kms": v, "label": r["label"],
                        "cpu_ratio": r["cpu_s"] / full["cpu_s"],
                        "ver_cost_ratio": r["ver_cpu_ns_per_cell_cycle"] /
                        full["ver_cpu_ns_per_cell_cycle"],
                        "cycles_ratio": r["cycles"] / full["cycles"],
                        "d_rho": dev["rho"], "d_p": dev["p"],
                        "err_rho": r["err_rho"], "err_p": r["err_p"]})
    return out


def fmt(x, spec):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def table(rows, conv, levels, meta):
    lines = [f"Measured {meta['date']} on {meta['machine']}; load average {meta['load']:.1f} "
             f"at the start ({meta['note']}); `{meta['command']}`, {meta['total_s']:.0f} s in all; "
             f"each run {meta['repeat']} times, the fastest kept (wall and CPU time of that run).",
             "",
             "| U0 km/s | run | cells | CFL | threads | wall s | CPU s | cell-updates/s |"
             " VER ns/cell-cycle wall / CPU | copper ns/cell-cycle wall / CPU |"
             " Newton its/cell-cycle | rho g/cm3 | p GPa | err rho | err p |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| {r['velocity_kms']:g} | {r['label']} | {r['cells']} | {r['cfl']:g} | "
            f"{r['threads']} | {r['wall_s']:.2f} | {r['cpu_s']:.2f} | {r['cell_updates_per_s']:.3g} | "
            f"{r['ver_ns_per_cell_cycle']:.0f} / {r['ver_cpu_ns_per_cell_cycle']:.0f} | "
            f"{fmt(r['copper_ns_per_cell_cycle'], '.0f')} / "
            f"{fmt(r['copper_cpu_ns_per_cell_cycle'], '.0f')} | "
            f"{r['newton_per_cell_cycle']:.1f} | {fmt(r.get('rho'), '.4f')} ± "
            f"{fmt(r.get('rho_err'), '.3f')} | {fmt(r.get('p', float('nan')), '.3f')} ± "
            f"{fmt(r.get('p_err'), '.3f')} | "
            f"{fmt(r['err_rho'], '.2%')} | {fmt(r['err_p'], '.2%')} |")
    lines += ["", "Grid convergence of the behind-shock density (layer mean):", "",
              "| U0 km/s | cells | rho g/cm3 | error vs finest | observed order | order from three grids |",
              "|---|---|---|---|---|---|"]
    for c in conv:
        for i, n in enumerate(c["cells"]):
            o = c["order_vs_reference"][i - 1] if 0 < i <= len(c["order_vs_reference"]) else None
            s = c["order_three_grids"][i - 2] if 2 <= i < len(c["order_three_grids"]) + 2 else None
            lines.append(f"| {c['velocity_kms']:g} | {n} | {fmt(c['rho'][i], '.4f')} | "
                         f"{fmt(c['err_rho'][i], '.2%')} | {fmt(o, '.2f')} | {fmt(s, '.2f')} |")
    lines += ["", f"Each variant against the full model on the same grid ({meta['level_cells']} cells; "
              "cost ratios < 1 are savings; deviations signed):", "",
              "| U0 km/s | variant | run CPU time ratio | VER CPU per cell-cycle ratio | cycles ratio |"
              " rho deviation | p deviation | err rho vs finest | err p vs finest |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in levels:
        lines.append(f"| {r['velocity_kms']:g} | {r['label']} | {r['cpu_ratio']:.2f} | "
                     f"{r['ver_cost_ratio']:.2f} | {r['cycles_ratio']:.2f} | "
                     f"{fmt(r['d_rho'], '+.2%')} | {fmt(r['d_p'], '+.2%')} | "
                     f"{fmt(r['err_rho'], '.2%')} | {fmt(r['err_p'], '.2%')} |")
    return "\n".join(lines) + "\n"


def put_in_doc(doc, text):
    begin, end = "<!-- study:begin -->", "<!-- study:end -->"
    with open(doc) as f:
        old = f.read()
    a, b = old.find(begin), old.find(end)
    if a < 0 or b < a:
        raise SystemExit(f"study: {doc} has no {begin} ... {end} markers")
    with open(doc, "w") as f:
        f.write(old[:a + len(begin)] + "\n" + text + old[b:])


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=None)
    ap.add_argument("--quick", action="store_true", help="data/study/quick.json, a few seconds")
    ap.add_argument("--ver", default=os.path.join(ROOT, "build", "release", "ver"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "study"))
    ap.add_argument("--doc", default=None, help="put the table into this Markdown file")
    ap.add_argument("--note", default="other jobs may have shared the machine")
    a = ap.parse_args(argv)
    cfg_file = a.config or os.path.join(ROOT, "data", "study",
                                        "quick.json" if a.quick else "study.json")
    with open(cfg_file) as f:
        cfg = json.load(f)
    os.makedirs(a.out, exist_ok=True)
    start, load = time.time(), load_average()
    rows = []
    runs = variants(cfg)
    for i, run in enumerate(runs):
        rows.append(run_one(a.ver, cfg, os.path.dirname(cfg_file), a.out, run))
        r = rows[-1]
        print(f"study: {i + 1}/{len(runs)} {r['velocity_kms']:g} km/s {r['label']}: "
              f"{r['wall_s']:.2f} s, rho {fmt(r.get('rho'), '.4f')}, {r['shock_status']}",
              flush=True)
    add_errors(rows, cfg)
    conv = convergence(rows, cfg)
    levels = level_summary(rows, cfg)
    meta = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "machine": machine(), "load": load, "note": a.note,
            "command": "python3 tools/study.py" + (" --quick" if a.quick else ""),
            "total_s": time.time() - start, "config": os.path.relpath(cfg_file, ROOT),
            "level_cells": cfg["level_cells"], "repeat": max(1, cfg.get("repeat", 1))}
    with open(os.path.join(a.out, "results.json"), "w") as f:
        json.dump({"meta": meta, "runs": rows, "convergence": conv, "levels": levels}, f,
                  indent=1)
    keys = list(rows[0].keys())
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(os.path.join(a.out, "results.csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(str(r.get(k, "")).replace(",", ";") for k in keys) + "\n")
    text = table(rows, conv, levels, meta)
    with open(os.path.join(a.out, "results.md"), "w") as f:
        f.write(text)
    if a.doc:
        put_in_doc(a.doc, text)
    print(f"study: {len(rows)} runs in {meta['total_s']:.0f} s; {a.out}/results.csv, results.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
