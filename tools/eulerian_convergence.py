#!/usr/bin/python3
"""Eulerian against Lagrangian mode on the finite-flyer decks (docs/host.md section 9.3).

usage: eulerian_convergence.py [--ver VER] [--out DIR] [--speeds 9,7,...] [--factors 1,2,4]
                               [--set KEY=VALUE ...] [--tag NAME] [--runs-only | --table-only]
                               [--doc docs/host.md] [--plot PNG]

For every speed U of data/decks/flyer_<U>kms.in: the Lagrangian deck (flyer_<U>kms_lagrangian.in,
0.005 cm cells) is the reference; the Eulerian deck runs with --cells N x factor (0.005, 0.0025,
0.00125 cm). Runs one `ver run` at a time and skips a run whose summary.json says completed (so
a background job can run them and a later call makes the table). --set KEY=VALUE adds control
keys to the Eulerian decks (e.g. debar=off), written to OUT/decks/; --tag names that variant's
folder (OUT/eulerian_<tag>/); the plot adds the first run of OUT/eulerian_off/ where it exists.

Measures on the LAST profile of each run, the sand (material `sand`) only:
  jump    the reference's mean sand density over its shocked layer (cells above rho0 + 10 % of
          the rise) minus rho0 = 0.4 g/cm3
  front   the rightmost point where the sand density crosses rho0 + jump / 2 (interpolated)
  contact where vf_sand crosses 0.5 (Eulerian), the first sand cell's left node (Lagrangian)
  drho    mean |rho_E - rho_L| over 4000 points from the later contact to the later front plus
          5 % of the layer, in % of the jump (Eulerian cells with vf_sand >= 0.5 only)
  dfront  front_E - front_L, cm and % of the distance the reference front travelled in the sand
  dpxx    the normal stress pxx = -sigma_xx, median over the middle half of the reference layer,
          (E - L) / L in %
  energy  summary.json energy relative_error
  order   log2(drho(h) / drho(h/2)) against the reference, and from the Eulerian runs alone
          log2(|E_h - E_h/2| / |E_h/2 - E_h/4|) (the same mean over the same interval)
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPEEDS = ["0p5", "1", "3", "5", "7", "9"]
RHO0 = 0.4
BEGIN, END = "<!-- eulerian-convergence:begin -->", "<!-- eulerian-convergence:end -->"


def deck_cells(deck):
    for line in open(deck):
        w = line.replace("=", " ").split()
        if "cells" in w and not line.startswith("*"):
            return int(w[w.index("cells") + 1])
    raise SystemExit(f"{deck}: no cells")


def variant_deck(deck, sets, out):
    """A copy of deck with control keys added and vpdata made absolute."""
    os.makedirs(out, exist_ok=True)
    text = []
    for line in open(deck):
        if line.strip().lower().startswith("vpdata"):
            line = f"  vpdata {os.path.join(ROOT, 'data', 'VP_data')}\n"
        if line.strip().lower() == "endcontrol":
            text.extend(f"  {s.replace('=', ' = ')}\n" for s in sets)
        text.append(line)
    path = os.path.join(out, os.path.basename(deck))
    open(path, "w").write("".join(text))
    return path


def completed(run_dir):
    try:
        return json.load(open(os.path.join(run_dir, "summary.json")))["status"] == "completed"
    except (OSError, ValueError, KeyError):
        return False


def run(ver, deck, run_dir, cells=None):
    if completed(run_dir):
        return
    cmd = [ver, "run", deck, "--out", run_dir, "--quiet", "--no-bar"]
    if cells:
        cmd += ["--cells", str(cells)]
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=False)


def last_profile(run_dir):
    files = sorted(glob.glob(os.path.join(run_dir, "profile_*.csv")))
    with open(files[-1]) as f:  # a head of '#' lines (time, provenance), then the names
        head = 0
        line = f.readline()
        while line.startswith("#"):
            head += 1
            line = f.readline()
        names = line.strip().split(",")
    data = np.loadtxt(files[-1], delimiter=",", skiprows=head + 1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


class Sand:
    """The sand of one profile: centres, densities, normal stress, contact."""

    def __init__(self, prof, lagrangian):
        vf = prof["vf_sand"]
        x = prof["x"]
        keep = vf >= 0.5
        self.x, self.rho, self.pxx = x[keep], prof["rho_sand"][keep], -prof["sigma_xx"][keep]
        i = int(np.argmax(keep))
        if lagrangian or i == 0:
            self.contact = x[i] - 0.5 * (x[i + 1] - x[i]) if i == 0 else 0.5 * (x[i - 1] + x[i])
        else:  # vf_sand crosses 0.5 between cells i-1 and i
            a, b = vf[i - 1], vf[i]
            self.contact = x[i - 1] + (0.5 - a) / (b - a) * (x[i] - x[i - 1])

    def front(self, level):
        above = np.nonzero(self.rho > level)[0]
        if len(above) == 0:
            return float("nan")
        k = above[-1]
        if k + 1 >= len(self.rho):
            return self.x[k]
        a, b = self.rho[k], self.rho[k + 1]
        return self.x[k] + (a - level) / (a - b) * (self.x[k + 1] - self.x[k])

    def at(self, xs):
        return np.interp(xs, self.x, self.rho, left=self.rho[0], right=RHO0)


def metrics(ref, eul, x_sand0):
    rise = ref.rho.max() - RHO0
    layer = ref.rho > RHO0 + 0.1 * rise
    jump = ref.rho[layer].mean() - RHO0
    level = RHO0 + 0.5 * jump
    f_ref, f_eul = ref.front(level), eul.front(level)
    lo = max(ref.contact, eul.contact)
    length = f_ref - ref.contact
    hi = max(f_ref, f_eul) + 0.05 * length
    xs = np.linspace(lo, hi, 4000)
    drho = np.mean(np.abs(eul.at(xs) - ref.at(xs))) / jump * 100.0
    mid_lo, mid_hi = ref.contact + 0.25 * length, ref.contact + 0.75 * length
    p_ref = np.median(ref.pxx[(ref.x > mid_lo) & (ref.x < mid_hi)])
    p_eul = np.median(eul.pxx[(eul.x > mid_lo) & (eul.x < mid_hi)])
    return {
        "jump": jump,
        "front_ref": f_ref,
        "front": f_eul,
        "dfront_cm": f_eul - f_ref,
        "dfront_pct": (f_eul - f_ref) / (f_ref - x_sand0) * 100.0,
        "drho_pct": drho,
        "dpxx_pct": (p_eul - p_ref) / p_ref * 100.0,
        "interval": (lo, hi),
    }


def energy_error(run_dir):
    return json.load(open(os.path.join(run_dir, "summary.json")))["energy_erg_per_cm2"][
        "relative_error"
    ]


def flyer_length(speed):
    return 2.5 if speed in ("0p5", "1") else 1.5


def order(a, b):
    return math.log2(a / b) if a > 0 and b > 0 else float("nan")


def fmt(x, spec):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def table(args, results):
    rows = [
        "| U0 km/s | run | cells (cm) | sand rho: mean abs diff (% of jump) | front diff "
        "cm (%) | pxx diff % | energy balance | order vs ref. | order, Eulerian alone |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for speed, res in results.items():
        u = speed.replace("p", ".")
        ref = res["reference"]
        rows.append(
            f"| {u} | Lagrangian (reference) | {ref['cells']} (0.005) | – | – | – | "
            f"{ref['energy']:.1e} | – | – |"
        )
        runs = res["eulerian"]
        for i, r in enumerate(runs):
            m = r["m"]
            o_ref = order(runs[i - 1]["m"]["drho_pct"], m["drho_pct"]) if i > 0 else None
            o_self = res["self_order"] if i == len(runs) - 1 else None
            rows.append(
                f"| {u} | Eulerian | {r['cells']} ({r['dx']:.5g}) | {m['drho_pct']:.2f} | "
                f"{m['dfront_cm']:+.4f} ({m['dfront_pct']:+.2f}) | {m['dpxx_pct']:+.2f} | "
                f"{r['energy']:.1e} | {fmt(o_ref, '.2f')} | {fmt(o_self, '.2f')} |"
            )
    return "\n".join(rows)


def plot(results, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    for ax, (speed, res) in zip(axes.flat, results.items()):
        ref = res["reference"]["sand"]
        ax.plot(ref.x, ref.rho, "k-", lw=2.0, label="Lagrangian 0.005 cm")
        for r, c in zip(res["eulerian"], ["tab:red", "tab:orange", "tab:blue"]):
            s = r["sand"]
            ax.plot(s.x, s.rho, "-", color=c, lw=1.0, label=f"Eulerian {r['dx']:.5g} cm")
        if res.get("off") is not None:
            s = res["off"]
            ax.plot(s.x, s.rho, "--", color="grey", lw=1.0, label="Eulerian 0.005 cm, debar off")
        lo, hi = res["eulerian"][0]["m"]["interval"]
        ax.set_xlim(lo - 0.05 * (hi - lo), hi + 0.4 * (hi - lo))
        ax.set_title(f"{speed.replace('p', '.')} km/s, t = {res['t'] * 1e6:.3g} us")
        ax.set_xlabel("x (cm)")
        ax.set_ylabel("sand density (g/cm3)")
        ax.legend(fontsize=8)
    for ax in list(axes.flat)[len(results):]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


def put_in_doc(doc, text):
    body = open(doc).read()
    if BEGIN not in body:
        raise SystemExit(f"{doc}: no {BEGIN} marker")
    head, rest = body.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    open(doc, "w").write(f"{head}{BEGIN}\n{text}\n{END}{tail}")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ver", default=os.path.join(ROOT, "build", "release", "ver"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "eulerian_convergence"))
    ap.add_argument("--speeds", default=",".join(SPEEDS))
    ap.add_argument("--factors", default="1,2,4")
    ap.add_argument("--set", action="append", default=[], help="control KEY=VALUE (Eulerian)")
    ap.add_argument("--tag", default="")
    ap.add_argument("--runs-only", action="store_true")
    ap.add_argument("--table-only", action="store_true")
    ap.add_argument("--doc", default=None)
    ap.add_argument("--plot", default=None)
    args = ap.parse_args(argv)
    speeds = args.speeds.split(",")
    factors = [int(f) for f in args.factors.split(",")]
    decks = os.path.join(ROOT, "data", "decks")
    eul_dir = os.path.join(args.out, "eulerian" + (f"_{args.tag}" if args.tag else ""))
    plan = []
    for speed in speeds:
        lag_deck = os.path.join(decks, f"flyer_{speed}kms_lagrangian.in")
        eul_deck = os.path.join(decks, f"flyer_{speed}kms.in")
        if args.set:
            eul_deck = variant_deck(eul_deck, args.set, os.path.join(eul_dir, "decks"))
        n = deck_cells(eul_deck)
        lag_run = os.path.join(args.out, "lagrangian", f"flyer_{speed}kms")
        eul_runs = [(os.path.join(eul_dir, f"flyer_{speed}kms_c{n * f}"), n * f) for f in factors]
        plan.append((speed, lag_deck, lag_run, eul_deck, eul_runs))
    if not args.table_only:
        for factor_index in range(len(factors)):  # the cheap runs of every speed first
            for speed, lag_deck, lag_run, eul_deck, eul_runs in plan:
                if factor_index == 0:
                    run(args.ver, lag_deck, lag_run)
                run(args.ver, eul_deck, *eul_runs[factor_index])
    if args.runs_only:
        return 0
    results = {}
    for speed, lag_deck, lag_run, eul_deck, eul_runs in plan:
        missing = [d for d, _ in eul_runs if not completed(d)]
        for d in missing:
            print(f"{speed} km/s: {os.path.basename(d)} missing or failed, left out")
        eul_runs = [r for r in eul_runs if r[0] not in missing]
        if not completed(lag_run) or not eul_runs:
            print(f"{speed} km/s: runs missing or failed, skipped")
            continue
        x_sand0 = flyer_length(speed)
        ref = Sand(last_profile(lag_run), True)
        res = {
            "reference": {"sand": ref, "cells": deck_cells(lag_deck), "energy": energy_error(lag_run)},
            "eulerian": [],
            "t": json.load(open(os.path.join(lag_run, "summary.json")))["time_s"],
        }
        length = 4.0 if x_sand0 == 1.5 else 6.0
        for d, cells in eul_runs:
            s = Sand(last_profile(d), False)
            res["eulerian"].append(
                {"sand": s, "cells": cells, "dx": length / cells, "m": metrics(ref, s, x_sand0),
                 "energy": energy_error(d)}
            )
        if len(eul_runs) >= 3 and len(factors) >= 3:
            e1, e2, e3 = (r["sand"] for r in res["eulerian"][-3:])
            lo, hi = res["eulerian"][-1]["m"]["interval"]
            xs = np.linspace(lo, hi, 4000)
            res["self_order"] = order(
                np.mean(np.abs(e1.at(xs) - e2.at(xs))), np.mean(np.abs(e2.at(xs) - e3.at(xs)))
            )
        else:
            res["self_order"] = float("nan")
        off = os.path.join(args.out, "eulerian_off", f"flyer_{speed}kms_c{eul_runs[0][1]}")
        res["off"] = Sand(last_profile(off), False) if completed(off) and not args.tag else None
        results[speed] = res
    text = table(args, results)
    print(text)
    summary = {
        s: [dict(r["m"], cells=r["cells"], energy=r["energy"]) for r in res["eulerian"]]
        for s, res in results.items()
    }
    with open(os.path.join(eul_dir, "convergence.json"), "w") as f:
        json.dump(summary, f, indent=1, default=float)
    if args.doc:
        put_in_doc(args.doc, text)
    if args.plot:
        plot(results, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
