#!/usr/bin/python3
"""The buried-charge campaign's tables (docs/buried_charge.md section 5) from the folders of
tools/buried-charge.sh (their runs.csv and every run's ejecta.csv).

    /usr/bin/python3 tools/buried_charge_report.py runs OUT [OUT ...]
    /usr/bin/python3 tools/buried_charge_report.py table2 OUT [OUT ...]
    /usr/bin/python3 tools/buried_charge_report.py converge RUN_DIR_COARSE RUN_DIR_MID RUN_DIR_FINE
        --cells 1,0.5,0.3333
    /usr/bin/python3 tools/buried_charge_report.py csv OUT [OUT ...] > table.csv
    /usr/bin/python3 tools/buried_charge_report.py silhouette RUN_DIR [--level 0.05]
    /usr/bin/python3 tools/buried_charge_report.py dome RUN_DIR [RUN_DIR ...] > dome.csv

`runs`: one markdown row per run of runs.csv. `table2`: the report's Table 2 (Bergeron, Walker
and Coffey 1998) side by side with each run's numbers at the shot's time, both contours (the
sand's 0.5 volume-fraction outer contour and the 90 % mass-bearing one), relative differences
(ours - Table 2) / Table 2. `converge`: the four numbers of both contours of one run on three
meshes at every common output time, the observed order p from (f1 - f2) / (f2 - f3) =
(h1^p - h2^p) / (h2^p - h3^p) (bisection in [0.05, 8]; `-` when the differences change sign,
i.e. no monotone convergence) and the spread (max - min) / mean. `csv`: every run's every
output time, both contours, one table. `silhouette`: the four numbers of the sand's volume
fraction contour at --level (the rules of `ver ejecta`'s outer contour, driver_stub/cli/
cmd_ejecta_shape.cpp, repeated here: the highest crossing per column scanning down, linear
between cell centres, the base at half a cell above the surface), a low level standing for
what an X-ray shadow sees where the dome has broken into fragments whose cells hold less than
half sand; it checks itself first: at level 0.5 it must give ejecta.csv's outer numbers.
`dome`: where the ejected sand's mass is and how dense it is (the report's Fig 21 reading of its
Run6), from each edit's cells_NNNN.csv: the sand in the cells whose centres are above the initial
surface, its mass, its mass-weighted own density and gas fraction theta (TET), the mass fractions
below the initial density rho0 (distended) and below 1.4 g/cm3, the share of the mass in the lower
half of the outer contour's height (ejecta.csv) and the sand's partial density (vf rho) averaged by
volume over the lower and the upper half, and the sand's lowest pressure there.
"""
import argparse
import csv
import math
import os
import sys

# Table 2 of the report: shot -> (time us, DOB cm, base, 1/3, 2/3 width, bubble height cm)
TABLE2 = {"12-1": (230.9, 8, 19.9, 13.0, 9.4, 2.9), "12-2": (301.1, 8, 22.9, 14.5, 9.8, 4.3),
          "13-1": (351.0, 8, 27.9, 16.1, 11.1, 5.2), "13-2": (401.1, 8, 29.1, 16.7, 11.9, 6.2),
          "14-1": (451.0, 8, 32.8, 17.7, 11.8, 6.9), "14-2": (526.1, 8, 31.1, 17.6, 12.4, 8.2),
          "16-1": (100.8, 3, 17.3, 11.5, 7.8, 6.5), "15-1": (100.9, 3, 17.7, 12.3, 9.8, 8.4),
          "17-1": (125.9, 3, 19.9, 13.1, 10.1, 8.8), "16-2": (201.1, 3, 22.0, 17.3, 13.8, 16.4),
          "17-2": (201.1, 3, 24.6, 17.3, 14.3, 16.5), "15-2": (201.9, 3, 24.2, 20.7, 18.5, 19.2)}
DOB = {1: 8, 2: 8, 3: 8, 4: 8, 6: 3, 7: 3, 8: 3, 9: 3}
OUTER = ("base_width_cm", "width_third_cm", "width_two_thirds_cm", "height_cm")
MASS = ("mass_base_width_cm", "mass_width_third_cm", "mass_width_two_thirds_cm", "mass_height_cm")
NAMES = ("base", "1/3 width", "2/3 width", "height")


def run_number(name):
    digits = "".join(c for c in name.split("run", 1)[1] if c.isdigit()) if "run" in name else ""
    return int(digits[0]) if digits else None


def run_dirs(outs):
    """(name, folder) of every run folder holding an ejecta.csv in the OUT folders."""
    found = []
    for out in outs:
        for name in sorted(os.listdir(out)):
            d = os.path.join(out, name)
            if os.path.isfile(os.path.join(d, "ejecta.csv")):
                found.append((name, d))
    return found


def read_ejecta(run_dir):
    with open(os.path.join(run_dir, "ejecta.csv")) as f:
        rows = [line for line in f if not line.startswith("#")]
    return [r for r in csv.DictReader(rows) if float(r["t_us"]) > 0.0]


def num(x):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(v) else v


def cell(ours, theirs):
    v = num(ours)
    if v is None:
        return "-"
    return f"{v:.1f} ({round(100.0 * (v - theirs) / theirs):+d} %)"


def cmd_runs(outs):
    print("| run | status | t reached us | cells | cycles | wall s | CPU s | cell updates / CPU s |"
          " energy error | mass change | steps cut | smallest dt s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for out in outs:
        path = os.path.join(out, "runs.csv")
        if not os.path.exists(path):
            continue
        for r in csv.DictReader(open(path)):
            print(f"| {r['run']} | {r['status']} | {r['t_us']} | {r['cells']} | {r['cycles']} |"
                  f" {r['wall_s']} | {r['cpu_s']} | {r['cell_updates_per_cpu_s']} |"
                  f" {r['energy_error']} | {r['mass_change']} | {r['steps_cut']} |"
                  f" {r['dt_min_s']} |")


def cmd_table2(outs):
    print("| run | shot (t us) | contour | base cm | 1/3 width cm | 2/3 width cm | height cm |")
    print("|---|---|---|---|---|---|---|")
    for name, d in run_dirs(outs):
        n = run_number(name)
        if n not in DOB:
            continue
        rows = read_ejecta(d)
        for shot, (ts, dob, *ref) in TABLE2.items():
            if dob != DOB[n]:
                continue
            match = [r for r in rows if abs(float(r["t_us"]) - ts) < 0.05]
            if not match:
                print(f"| {name} | {shot} ({ts}) | Table 2: {', '.join(map(str, ref))} |"
                      " not reached | | | |")
                continue
            r = match[0]
            print(f"| {name} | {shot} ({ts}) | outer 0.5 vf | "
                  + " | ".join(cell(r[k], v) for k, v in zip(OUTER, ref)) + " |")
            print(f"| | (Table 2: {', '.join(map(str, ref))}) | 90 % mass | "
                  + " | ".join(cell(r[k], v) for k, v in zip(MASS, ref)) + " |")


def observed_order(f, h):
    """p with (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p); None when not monotone."""
    d12, d23 = f[0] - f[1], f[1] - f[2]
    if d12 == 0.0 or d23 == 0.0 or (d12 > 0) != (d23 > 0):
        return None
    ratio = d12 / d23

    def g(p):
        return (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p) - ratio

    lo, hi = 0.05, 8.0
    if g(lo) * g(hi) > 0.0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0.0:
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-10:
            break
    return 0.5 * (lo + hi)


def cmd_converge(dirs, cells):
    data = [{round(float(r["t_us"]), 1): r for r in read_ejecta(d)} for d in dirs]
    times = sorted(set(data[0]).intersection(*data[1:]))
    h = [float(c) for c in cells.split(",")]
    label = " / ".join(f"{c:.3g}" for c in h)
    print(f"| t us | contour | number | dz = {label} cm | observed order | spread |")
    print("|---|---|---|---|---|---|")
    for t in times:
        for contour, keys in (("outer 0.5 vf", OUTER), ("90 % mass", MASS)):
            for k, nm in zip(keys, NAMES):
                f = [num(data[m][t][k]) for m in range(len(dirs))]
                vals = " / ".join("-" if v is None else f"{v:.2f}" for v in f)
                if any(v is None for v in f):
                    print(f"| {t} | {contour} | {nm} | {vals} | | |")
                    continue
                p = observed_order(f, h) if len(f) == 3 else None
                mean = sum(f) / len(f)
                spread = (max(f) - min(f)) / mean if mean else float("nan")
                print(f"| {t} | {contour} | {nm} | {vals} | {'-' if p is None else f'{p:.2f}'}"
                      f" | {100 * spread:.0f} % |")


def cmd_csv(outs):
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(["run", "t_us"] + list(OUTER) + ["mass_level_g_cm3", "ejected_mass_g"] + list(MASS))
    for name, d in run_dirs(outs):
        for r in read_ejecta(d):
            w.writerow([name, r["t_us"]] + [r[k] for k in OUTER]
                       + [r["mass_level_g_cm3"], r["ejected_mass_g"]] + [r[k] for k in MASS])


def top_crossing(vf, zc, z_top, level, i):
    nz = vf.shape[0]
    for j in range(nz - 1, -1, -1):
        f = vf[j, i]
        if not f >= level:
            continue
        if j == nz - 1:
            return z_top
        above = vf[j + 1, i]
        return zc[j] + (f - level) / (f - above) * (zc[j + 1] - zc[j])
    return None


def radius_at(h, rc, r_edge, y):
    for i in range(len(h) - 1, -1, -1):
        if h[i] is None or not h[i] >= y:
            continue
        if i == len(h) - 1:
            return r_edge
        if h[i + 1] is None:
            return rc[i]
        return rc[i] + (h[i] - y) / (h[i] - h[i + 1]) * (rc[i + 1] - rc[i])
    return 0.0


def shape(vf, r, z, level, surface):
    """(height, base, 1/3, 2/3 width) of the vf contour at level, or None (cf. shape_of)."""
    rc, zc = 0.5 * (r[:-1] + r[1:]), 0.5 * (z[:-1] + z[1:])
    h = []
    for i in range(vf.shape[1]):
        zz = top_crossing(vf, zc, z[-1], level, i)
        h.append(None if zz is None else zz - surface)
    base = 0.5 * min(z[1:] - z[:-1])
    if h[0] is None or not h[0] > base:
        return None
    return (h[0], 2 * radius_at(h, rc, r[-1], base), 2 * radius_at(h, rc, r[-1], h[0] / 3),
            2 * radius_at(h, rc, r[-1], 2 * h[0] / 3))


def cmd_silhouette(run_dir, level):
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "plot_run2d", os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_run2d.py"))
    plot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plot)
    with open(os.path.join(run_dir, "ejecta.csv")) as f:
        head = f.readline()
    surface = float(head.split("surface z = ")[1].split()[0])
    material = head.split("material ")[1].split(",")[0]
    rows = {round(float(r["t_us"]), 1): r for r in read_ejecta(run_dir)}
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(["t_us", "level", "height_cm", "base_width_cm", "width_third_cm",
                "width_two_thirds_cm"])
    for e in plot.read_vtk_edits(run_dir, "run"):
        t = round(1e6 * e.t, 1)
        if t not in rows:
            continue
        vf = e.fields["vf_" + material]
        r, z = e.R[0, :], e.Z[:, 0]
        check = shape(vf, r, z, 0.5, surface)
        ref = [num(rows[t][k]) for k in ("height_cm",) + OUTER[:3]]
        if (check is None) != (ref[0] is None) or (
                check is not None and max(abs(a - b) for a, b in zip(check, ref)) > 1e-3):
            sys.exit(f"buried_charge_report.py silhouette: {run_dir} t = {t} us: level 0.5 gives"
                     f" {check}, ejecta.csv {ref}: the rules differ")
        s_ = shape(vf, r, z, level, surface)
        w.writerow([t, level] + (["nan"] * 4 if s_ is None else [f"{v:.4g}" for v in s_]))


def read_cells(path):
    """(t s, column name -> list of floats) of one cells_NNNN.csv."""
    with open(path) as f:
        t = float(f.readline().split("t = ")[1].split()[0])
        rows = [line for line in f if not line.startswith("#")]
    cols = {}
    for r in csv.DictReader(rows):
        for k, v in r.items():
            cols.setdefault(k, []).append(float(v))
    return t, cols


def cmd_dome(run_dirs_, rho0=1.57):
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(["run", "t_us", "height_cm", "sand_mass_g", "rho_mean_g_cm3", "theta_mean",
                "mass_below_rho0", "mass_below_1.4", "mass_lower_half", "partial_rho_lower_g_cm3",
                "partial_rho_upper_g_cm3", "p_min_dyn_cm2"])
    for run_dir in run_dirs_:
        with open(os.path.join(run_dir, "ejecta.csv")) as f:
            head = f.readline()
        surface = float(head.split("surface z = ")[1].split()[0])
        material = head.split("material ")[1].split(",")[0]
        heights = {round(float(r["t_us"]), 1): num(r["height_cm"]) for r in read_ejecta(run_dir)}
        files = sorted(n for n in os.listdir(run_dir) if n.startswith("cells_"))
        for name in files:
            t, c = read_cells(os.path.join(run_dir, name))
            t_us = round(1e6 * t, 1)
            if t_us not in heights:
                continue
            rs, zs = sorted(set(c["r"])), sorted(set(c["z"]))
            dr, dz = rs[1] - rs[0], zs[1] - zs[0]
            hgt = heights[t_us]
            m_tot = m_rho = m_th = m_lo = m_1p4 = m_low = 0.0
            v_low = v_up = pm_low = pm_up = 0.0
            p_min = math.inf
            for k in range(len(c["r"])):
                vf, zz = c["vf_" + material][k], c["z"][k]
                if zz <= surface or vf <= 0.0:
                    continue
                vol = 2.0 * math.pi * c["r"][k] * dr * dz
                rho = c["rho_" + material][k]
                m = vf * rho * vol
                m_tot += m
                m_rho += m * rho
                m_th += m * c["TET_" + material][k]
                m_lo += m if rho < rho0 else 0.0
                m_1p4 += m if rho < 1.4 else 0.0
                p_min = min(p_min, c["p_" + material][k])
                if hgt is None:
                    continue
                if zz - surface < 0.5 * hgt:
                    m_low += m
                    v_low += vol
                    pm_low += m
                elif zz - surface < hgt:
                    v_up += vol
                    pm_up += m
            if m_tot == 0.0:
                continue
            f = lambda x: f"{x:.4g}"
            w.writerow([os.path.basename(run_dir.rstrip("/")), t_us, "nan" if hgt is None else hgt,
                        f(m_tot), f(m_rho / m_tot), f(m_th / m_tot), f(m_lo / m_tot),
                        f(m_1p4 / m_tot), "nan" if hgt is None else f(m_low / m_tot),
                        f(pm_low / v_low) if v_low else "nan", f(pm_up / v_up) if v_up else "nan",
                        f(p_min)])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("what", choices=["runs", "table2", "converge", "csv", "silhouette", "dome"])
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--cells", default="1,0.5,0.3333333333", help="converge: dz of the meshes")
    ap.add_argument("--level", type=float, default=0.05, help="silhouette: the vf level")
    a = ap.parse_args()
    for f in a.folders:
        if not os.path.isdir(f):
            sys.exit(f"buried_charge_report.py: {f}: not a folder")
    if a.what == "runs":
        cmd_runs(a.folders)
    elif a.what == "table2":
        cmd_table2(a.folders)
    elif a.what == "converge":
        if len(a.folders) != len(a.cells.split(",")):
            sys.exit("buried_charge_report.py converge: one RUN_DIR per --cells entry")
        cmd_converge(a.folders, a.cells)
    elif a.what == "dome":
        cmd_dome(a.folders)
    elif a.what == "silhouette":
        for f in a.folders:
            cmd_silhouette(f, a.level)
    else:
        cmd_csv(a.folders)


if __name__ == "__main__":
    main()
