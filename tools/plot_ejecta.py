#!/usr/bin/python3
"""Draws the buried-charge ejecta in the report's 40 x 40 cm observation window (its Figs.
11-13, 18-20 and 21): the materials and the sand's partial density vf * rho_sand, mirrored about
the axis, with the two contours of `ver ejecta` (docs/buried_charge.md section 3) drawn over
them and the X-ray shots' numbers of Table 2 at the same time marked.

    /usr/bin/python3 tools/plot_ejecta.py RUN_DIR [--times 100.8,125.9] [--out-dir DIR]
        [--prefix NAME] [--half 20] [--dpi 80] [--own]

RUN_DIR is a 2D Eulerian `ver run` folder (run.pvd, its .vtr files) on which `ver ejecta` has
written ejecta.csv (the surface, the mass level per time). One PNG per chosen output time,
DIR/NAME_TTTus.png. The outer contour: the sand's volume fraction at 0.5 (white line); the
mass-bearing contour: the partial density at the level holding 90 % of the ejected sand mass
(ejecta.csv's mass_level_g_cm3; red line); the Table 2 shots of that time (a run's depth from
its run number in the folder name, Run1-4: 8 cm, Run6-9: 3 cm): their bubble height on the axis
(a cross) and base width at the surface (bars) on the right half. --own: the right panel shows the
sand's own density rho_sand (linear, 1 to 1.8 g/cm3; blank where vf < 0.05) instead of the
partial density: where the sand is distended (below its initial 1.57) or compacted.
"""
import argparse
import csv
import importlib.util
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(HERE, name + ".py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def ejecta_rows(run_dir):
    path = os.path.join(run_dir, "ejecta.csv")
    if not os.path.exists(path):
        sys.exit(f"plot_ejecta.py: {path}: absent (run `ver ejecta {run_dir}` first)")
    with open(path) as f:
        lines = f.readlines()
    head = lines[0]
    surface = float(head.split("surface z = ")[1].split()[0]) if "surface z = " in head else None
    material = head.split("material ")[1].split(",")[0] if "material " in head else None
    rows = list(csv.DictReader([x for x in lines if not x.startswith("#")]))
    return surface, material, rows


def shots_at(run_dir, t_us):
    report = load("buried_charge_report")
    n = report.run_number(os.path.basename(os.path.normpath(run_dir)))
    dob = report.DOB.get(n)
    return [(s, v) for s, v in report.TABLE2.items() if v[1] == dob and abs(v[0] - t_us) < 0.05]


def draw(edit, row, surface, material, shots, half, out, dpi, title, own=False):
    r = edit.R[0, :]
    z = edit.Z[:, 0]
    rc, zc = 0.5 * (r[:-1] + r[1:]), 0.5 * (z[:-1] + z[1:])
    rgb, names = load("plot_run2d").material_colours(edit)
    vf = edit.fields["vf_" + material]
    rho_bar = vf * edit.fields["rho_" + material]
    level = float(row["mass_level_g_cm3"])
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 4.3), constrained_layout=True)
    if own:
        norm = mcolors.Normalize(vmin=1.0, vmax=1.8)
        dens = np.ma.masked_where(vf < 0.05, edit.fields["rho_" + material])
    else:
        norm = mcolors.LogNorm(vmin=1e-3, vmax=2.5)
        dens = np.clip(rho_bar, 1e-3, None)
    for side in (1.0, -1.0):
        ext = [side * r[0], side * r[-1], z[0], z[-1]]  # the uniform mesh: one image per half
        axes[0].imshow(rgb, origin="lower", extent=ext, interpolation="nearest", aspect="auto")
        pm = axes[1].imshow(dens, origin="lower", extent=ext, interpolation="nearest",
                            norm=norm, cmap="viridis", aspect="auto")
        for ax in axes:
            ax.contour(side * rc, zc, vf, levels=[0.5], colors="white", linewidths=1.0)
            if level > 0.0:
                ax.contour(side * rc, zc, rho_bar, levels=[level], colors="red",
                           linewidths=0.9)
    for ax in axes:
        ax.set_xlim(-half, half)
        ax.set_ylim(surface - half, surface + half)
        ax.set_aspect("equal")
        ax.axhline(surface, color="k", lw=0.4, ls=":")
        ax.set_xlabel("r, cm (mirrored)")
        for k, (shot, (ts, dob, base, w1, w2, height)) in enumerate(shots):
            col = ("black", "magenta", "cyan")[k % 3]
            ax.plot([0.0], [surface + height], marker="x", color=col, ms=7)
            ax.plot([0.0, base / 2.0], [surface + 0.3 * (k + 1)] * 2, color=col, lw=1.5,
                    label=f"shot {shot}")
    axes[0].set_ylabel("z, cm")
    axes[0].set_title("materials (white: sand vf 0.5, red: 90 % mass)", fontsize=9)
    axes[1].set_title("sand's own density, g/cm3 (vf >= 0.05)" if own else
                      f"sand partial density, g/cm3 (90 % mass level {level:.3g})", fontsize=9)
    if shots:
        axes[1].legend(loc="upper right", fontsize=7)
    fig.colorbar(pm, ax=axes[1], shrink=0.8)
    fig.suptitle(f"{title}: t = {1e6 * edit.t:.1f} us"
                 f"  ({', '.join(names)})", fontsize=9)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--times", default="", help="us, comma separated (default: every edit > 0)")
    ap.add_argument("--out-dir", default=None)
    ap.add_argument("--prefix", default=None, help="file name prefix (default: the folder's)")
    ap.add_argument("--half", type=float, default=20.0, help="half the window, cm (20)")
    ap.add_argument("--dpi", type=int, default=80)
    ap.add_argument("--own", action="store_true", help="the sand's own density, not vf * rho")
    a = ap.parse_args()
    surface, material, rows = ejecta_rows(a.run_dir)
    edits = load("plot_run2d").read_vtk_edits(a.run_dir, "run")
    wanted = [float(t) for t in a.times.split(",") if t] if a.times else None
    out_dir = a.out_dir or a.run_dir
    prefix = a.prefix or os.path.basename(os.path.normpath(a.run_dir))
    os.makedirs(out_dir, exist_ok=True)
    for edit in edits:
        t_us = 1e6 * edit.t
        if t_us <= 0.0 or (wanted and not any(abs(t_us - w) < 0.05 for w in wanted)):
            continue
        row = min(rows, key=lambda x: abs(float(x["t_us"]) - t_us))
        if abs(float(row["t_us"]) - t_us) > 0.05 or math.isnan(float(row["mass_level_g_cm3"])):
            continue
        out = os.path.join(out_dir, f"{prefix}_{t_us:.1f}us.png")
        draw(edit, row, surface, material, shots_at(a.run_dir, t_us), a.half, out, a.dpi, prefix,
             a.own)
        print(out, os.path.getsize(out))


if __name__ == "__main__":
    main()
