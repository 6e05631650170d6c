#!/usr/bin/python3
"""The extremes matrix (docs/robustness.md): decks generated from data/extremes/matrix.json, each
run through `ver run`, each checked from its summary.json and profiles.

    /usr/bin/python3 tools/extremes.py [--ver build/release/ver] [--out out/extremes]
                                       [--filter SUBSTRING] [--jobs 2] [--no-doc]

Checks of every run (a run passes when all hold, or when it stops with a clear error for a
state outside the model's range, which the table shows as such):
  finite     no NaN or Inf in any profile (the host writes "nan" for a non-finite value) or in
             the summary
  theta      0 < theta < 1 in every sand cell of every profile and over the run (summary)
  positive   rho > 0 and T > 0 of every material in every cell where it is present
  entropy    the sand's specific entropy ENT (erg/(g eV)) never falls below its initial value
             S0 (the sand starts uniform and nothing conducts heat between cells), to within
             ENTROPY_TOL * cv_ref; Lagrangian mode also: each sand cell's ENT never decreases
             from one profile to the next by more than that (a cell is a material element)
  mass       |mass balance| <= MASS_TOL (summary)
  energy     |energy balance| <= ENERGY_TOL (summary; definition in docs/host.md, section 6)
A case with "expect_error" is a state outside the model's range: it passes ("clear error") when
`ver run` refuses it with exit status 1 and a message naming the deck, the line and the key.
Exit status 0 when no run failed, 1 otherwise.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
CONFIG = ROOT / "data" / "extremes" / "matrix.json"
DOC = ROOT / "docs" / "robustness.md"

MASS_TOL = 1e-12
# The largest balance of the matrix is 2.1e-4 (docs/robustness.md): five times that, rounded up.
ENERGY_TOL = 1e-3
# The sand's specific heat scale: cvs = 7.5e-4 (km/s)^2/K = 7.5e6 erg/(g K) = 8.7e10 erg/(g eV).
CV_REF = 7.5e6 * 11604.51812
ENTROPY_TOL = 1e-6
RHOS = 2.65  # the SAND row's solid density, g/cm3
RHO0G = 0.00121107266  # g p0 / c0^2 of the SAND row, g/cm3 (the ve line's T0)
BASE_LGEP = (-2.0, 3.0)  # the SAND row's LGEP1, LGEP2
DX = 0.025  # cm, the cell size of every run


def cases(config):
    out = []
    d = config["defaults"]
    for sweep in config["sweeps"]:
        for value in sweep["values"]:
            for mode in sweep["modes"]:
                c = dict(d)
                c[sweep["key"]] = value
                c["mode"] = mode
                c["name"] = f"{sweep['key']}{value:g}_{mode[:3]}"
                out.append(c)
    for case in config["cases"]:
        c = dict(d)
        c.update(case)
        out.append(c)
    return out


def plate_tstop(c):
    """The shock (estimated Us = 1.3 v) crosses about 1.2 cm of sand, at most 10 us."""
    return min(1.2 / (1.3 * c["v"] * 1e5), 1e-5)


def plate_flyer(c, tstop):
    """The inflow boundary stands for a semi-infinite flyer, which holds only while the shock
    reflected into the copper has not reached it: the flyer is longer than that shock travels
    (lab speed below C0 + s v = 3.94 + 1.49 v km/s, copper) in tstop, with 10 % margin, in whole
    half centimetres. (A 1 cm flyer let the reflected shock reach the inflow face, where the
    remap then loses the kinetic energy of the velocity jump every cycle: -1.4 % energy balance
    at 120, 240 and 480 cells for 2.63 g/cm3 sand at 1 km/s, Eulerian.)"""
    travel = 1.1 * tstop * (3.94 + 1.49 * c["v"]) * 1e5
    return max(1.0, math.ceil(travel / 0.5) * 0.5)


def deck_text(c):
    rho, v = c["rho"], c["v"] * 1e5  # g/cm3, cm/s
    shift = -math.log10(c["tau0"])
    lgep = (BASE_LGEP[0] + shift, BASE_LGEP[1] + shift)
    strength = "" if c["tau0"] == 1.0 else f" LGEP1 = {lgep[0]:g} LGEP2 = {lgep[1]:g}"
    if c["geometry"] == "plate":
        tstop = c.get("tstop", plate_tstop(c))
        flyer = plate_flyer(c, tstop)
        x1 = flyer + 2.0
        left = f"left inflow material 1 density 8.93 velocity {v:g}"
    else:
        x1, flyer, tstop = 1.2, 0.2, c.get("tstop", 2e-5)
        left = "left free"
    cells = round(x1 / DX)
    return f"""* tools/extremes.py case {c['name']} (generated from data/extremes/matrix.json)
title extremes {c['name']}
control
  tstop = {tstop:.6g}  cfl = {c['cfl']:g}  mode = {c['mode']}  edit = {tstop / 8:.6g}  progress = 100000
endcontrol
mesh
  x0 = 0.0  x1 = {x1:g}  cells = {cells}
endmesh
eos
  mat1 mgrun copper
  mat2 ve pmma R0={rho:g} T0={RHO0G} CV={RHOS}
endeos
epdata
  vpdata {ROOT / 'data' / 'VP_data'}
  matep 1 sg copper
  matep 2 VER SAND RHO = {rho:g}{strength}
endepdata
diatom
  package flyer
    material 1  x 0.0 {flyer:g}  density 8.93  velocity {v:g}
  endpackage
  package sand
    material 2  x {flyer:g} {x1:g}  density {rho:g}
  endpackage
enddiatom
boundary
  {left}
  right free
endboundary
"""


def read_profiles(run_dir):
    profiles = []
    for path in sorted(run_dir.glob("profile_*.csv")):
        with open(path) as f:
            rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
        header, body = rows[0], rows[1:]
        profiles.append((path.name, header, body))
    return profiles


def check_profiles(profiles, mode):
    """Returns (failures, facts) from the profile checks."""
    fails, facts = [], {"p_sand_min": math.inf, "entropy_min": math.inf, "entropy_drop": 0.0}
    s0 = None
    previous = None
    for name, header, body in profiles:
        col = {h: i for i, h in enumerate(header)}
        ent = []
        for j, row in enumerate(body):
            if any(x.strip().lower() in ("nan", "inf", "-inf") for x in row):
                fails.append(f"{name}: non-finite value in cell {j + 1}")
                return fails, facts
            vals = [float(x) for x in row]
            for mat in ("copper", "sand"):
                if vals[col["vf_" + mat]] <= 0.0:
                    continue
                for q in ("rho", "T"):
                    if not vals[col[f"{q}_{mat}"]] > 0.0:
                        fails.append(f"{name}: cell {j + 1}: {q}_{mat} = {vals[col[q + '_' + mat]]}")
            if vals[col["vf_sand"]] > 0.0:
                theta = vals[col["TET_sand"]]
                if not 0.0 < theta < 1.0:
                    fails.append(f"{name}: cell {j + 1}: theta = {theta}")
                facts["p_sand_min"] = min(facts["p_sand_min"], vals[col["p_sand"]])
                ent.append((j, vals[col["ENT_sand"]]))
            else:
                ent.append((j, None))
        present = [s for _, s in ent if s is not None]
        if s0 is None:
            if present and max(present) - min(present) > ENTROPY_TOL * CV_REF:
                fails.append(f"{name}: initial sand entropy not uniform")
            s0 = min(present) if present else 0.0
        for j, s in ent:
            if s is None:
                continue
            facts["entropy_min"] = min(facts["entropy_min"], (s - s0) / CV_REF)
            if s - s0 < -ENTROPY_TOL * CV_REF:
                fails.append(f"{name}: cell {j + 1}: ENT - S0 = {(s - s0) / CV_REF:.3g} cv below S0")
            if mode == "lagrangian" and previous is not None and previous[j] is not None:
                facts["entropy_drop"] = max(facts["entropy_drop"], (previous[j] - s) / CV_REF)
                if s - previous[j] < -ENTROPY_TOL * CV_REF:
                    fails.append(f"{name}: cell {j + 1}: ENT fell by {(previous[j] - s) / CV_REF:.3g} cv")
        previous = [s for _, s in ent]
    return fails, facts


def run_case(c, ver, out):
    run_dir = out / c["name"]
    run_dir.mkdir(parents=True, exist_ok=True)
    for old in run_dir.glob("*"):
        old.unlink()
    deck = out / "decks" / f"{c['name']}.in"
    deck.write_text(deck_text(c))
    start = time.monotonic()
    if "expect_error" in c:
        return run_error_case(c, ver, deck, run_dir, start)
    proc = subprocess.run([ver, "run", str(deck), "--out", str(run_dir), "--quiet", "--no-bar"],
                          capture_output=True, text=True, timeout=900)
    wall = time.monotonic() - start
    result = {"case": c, "exit": proc.returncode, "wall_s": wall, "failures": []}
    summary_file = run_dir / "summary.json"
    if not summary_file.exists():
        result["failures"].append(f"no summary (exit {proc.returncode}): {proc.stderr.strip()[-300:]}")
        result["outcome"] = "error"
        return result
    text = summary_file.read_text()
    if re.search(r"\b(nan|inf)\b", text, re.IGNORECASE):
        result["failures"].append("non-finite value in summary.json")
    s = json.loads(text)
    result["summary"] = {k: s.get(k) for k in ("status", "cycles", "time_s", "tstop_s", "theta",
                                               "step_cuts", "message", "failure")}
    result["mass_error"] = s["mass_g_per_cm2"]["relative_error"]
    result["energy_error"] = s["energy_erg_per_cm2"]["relative_error"]
    result["stderr"] = proc.stderr.strip()[-600:]
    fails, facts = check_profiles(read_profiles(run_dir), c["mode"])
    result.update(facts)
    result["failures"] += fails
    th = s.get("theta", {})
    if not (0.0 < th.get("min", -1) and th.get("max", 2) < 1.0):
        result["failures"].append(f"theta range {th}")
    if abs(result["mass_error"]) > MASS_TOL:
        result["failures"].append(f"mass balance {result['mass_error']:.3g}")
    if abs(result["energy_error"]) > ENERGY_TOL:
        result["failures"].append(f"energy balance {result['energy_error']:.3g}")
    if s["status"] != "completed" or proc.returncode != 0:
        result["failures"].append(f"status {s['status']} (exit {proc.returncode}): "
                                  f"{proc.stderr.strip()[-400:]}")
    result["outcome"] = "pass" if not result["failures"] else "FAIL"
    return result


def run_error_case(c, ver, deck, run_dir, start):
    """A state outside the model's range: the run must stop before cycle 1 with exit status 1
    and a message naming the deck, the line and the key (and the given text)."""
    proc = subprocess.run([ver, "run", str(deck), "--out", str(run_dir), "--quiet", "--no-bar"],
                          capture_output=True, text=True, timeout=60)
    result = {"case": c, "exit": proc.returncode, "wall_s": time.monotonic() - start,
              "failures": [], "stderr": proc.stderr.strip()}
    message = proc.stderr.strip().splitlines()[0] if proc.stderr.strip() else ""
    if proc.returncode != 1:
        result["failures"].append(f"exit {proc.returncode}, expected 1 (deck error)")
    if f"{deck.name}:" not in message or c["expect_error"] not in proc.stderr:
        result["failures"].append(f"unclear message: {message[:200]}")
    result["outcome"] = "clear error" if not result["failures"] else "FAIL"
    result["message"] = message.replace(str(deck.parent) + "/", "")
    return result


def fmt_case(c):
    parts = [f"rho {c['rho']:g}", f"v {c['v']:g}", f"cfl {c['cfl']:g}"]
    if c["tau0"] != 1.0:
        parts.append(f"tau0 x {c['tau0']:g}")
    if c["geometry"] != "plate":
        parts.append(c["geometry"])
    return ", ".join(parts)


def num(x, spec):
    return "-" if math.isnan(x) else format(x, spec)


def table(results):
    lines = ["| run | mode | parameters | outcome | cycles | theta min .. max | min sand p (GPa) "
             "| min (S - S0)/cv | largest cell drop of S / cv | energy balance | mass balance "
             "| wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        c = r["case"]
        s = r.get("summary", {})
        th = s.get("theta") or {}
        theta = f"{th.get('min', float('nan')):.4g} .. {th.get('max', float('nan')):.4g}" if th else "-"
        drop = f"{r['entropy_drop']:.2g}" if c["mode"] == "lagrangian" and "entropy_drop" in r else "-"
        if r["outcome"] == "pass":
            outcome = "pass"
        elif r["outcome"] == "clear error":
            outcome = f"clear error: `{r['message'][:150]}`"
        else:
            outcome = f"{r['outcome']}: {'; '.join(r['failures'])[:160]}"
        lines.append(
            f"| {c['name']} | {c['mode'][:3]} | {fmt_case(c)} | {outcome} | {s.get('cycles', '-')} "
            f"| {theta} | {num(r.get('p_sand_min', math.nan) / 1e10, '.3g')} "
            f"| {num(r.get('entropy_min', math.nan), '.2g')} | {drop} "
            f"| {num(r.get('energy_error', math.nan), '.2e')} "
            f"| {num(r.get('mass_error', math.nan), '.1e')} | {r['wall_s']:.1f} |")
    return "\n".join(lines)


def write_doc(results, total_wall):
    begin, end = "<!-- extremes:begin -->", "<!-- extremes:end -->"
    passed = sum(r["outcome"] == "pass" for r in results)
    errors = sum(r["outcome"] == "clear error" for r in results)
    block = (f"{begin}\n{len(results)} runs: {passed} passed, {errors} stopped with a clear error "
             f"as expected, {len(results) - passed - errors} failed; "
             f"{total_wall:.0f} s wall in all (`/usr/bin/python3 tools/extremes.py`).\n\n"
             f"{table(results)}\n{end}")
    text = DOC.read_text() if DOC.exists() else f"# Robustness\n\n{begin}\n{end}\n"
    if begin not in text:
        text += f"\n{begin}\n{end}\n"
    text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: block, text, flags=re.S)
    DOC.write_text(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ver", default=str(ROOT / "build" / "release" / "ver"))
    ap.add_argument("--out", default=str(ROOT / "out" / "extremes"))
    ap.add_argument("--filter", default="")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-doc", action="store_true", help="do not rewrite the table in docs/")
    ap.add_argument("--table-only", action="store_true",
                    help="rewrite the table in docs/ from OUT/results.json without running")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    if args.table_only:
        saved = json.loads((out / "results.json").read_text())
        write_doc(saved["runs"], saved["wall_s"])
        return 0
    (out / "decks").mkdir(parents=True, exist_ok=True)
    todo = [c for c in cases(json.loads(CONFIG.read_text())) if args.filter in c["name"]]
    start = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda c: run_case(c, args.ver, out), todo))
    total = time.monotonic() - start
    for r in results:
        print(f"{r['case']['name']:24s} {r['outcome']:5s} cycles {r.get('summary', {}).get('cycles', '-')!s:>6} "
              f"E {r.get('energy_error', float('nan')):+.2e} dS {r.get('entropy_min', float('nan')):+.2e} "
              f"pmin {r.get('p_sand_min', float('nan')) / 1e10:+.3g} GPa {r['wall_s']:.1f} s"
              + ("" if r["outcome"] == "pass" else "  " + "; ".join(r["failures"])[:300]))
    (out / "results.json").write_text(json.dumps({"runs": results, "wall_s": total}, indent=1,
                                                 default=str))
    if not args.no_doc and not args.filter:
        write_doc(results, total)
    failed = sum(r["outcome"] == "FAIL" for r in results)
    print(f"{len(results)} runs, {failed} failed, {total:.0f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
