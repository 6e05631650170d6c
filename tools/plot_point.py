#!/usr/bin/python3
"""Plots material-point runs written by `ver point` (CSV with a '# name,...' header line):
compressive stress -sigma11 against density, theta against density and the phase temperatures
against density, one curve per CSV, into one PNG.

usage: plot_point.py OUT_PNG RUN.csv[=LABEL] [RUN.csv[=LABEL] ...]

Without a label, a run is labelled by its largest axial strain rate |D11| (1/s).
Example (docs/point.md):
  for r in 1e3 1e5 1e7; do
    build/release/ver point SAND --uniaxial-strain --rate $r --to-density 2.0 -q > out/point_$r.csv
  done
  /usr/bin/python3 tools/plot_point.py out/point_SAND.png out/point_1e3.csv out/point_1e5.csv \\
      out/point_1e7.csv
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        header = f.readline()
        if not header.startswith("#"):
            sys.exit(f"{path}: no '# name,...' header line (not a ver point CSV)")
        names = header.lstrip("#").strip().split(",")
        cols = {name: [] for name in names}
        for number, line in enumerate(f, start=2):
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.strip().split(",")
            if len(fields) != len(names):
                sys.exit(f"{path}:{number}: {len(fields)} fields, the header names {len(names)}")
            for name, value in zip(names, fields):
                cols[name].append(float(value))
    for needed in ("rho_g_cm3", "sigma11_GPa", "theta", "T1_K", "T2_K", "D11_1_s"):
        if needed not in cols:
            sys.exit(f"{path}: no column {needed}")
    return cols


def label_of(cols):
    rate = max(abs(d) for d in cols["D11_1_s"])
    return f"{rate:.0e} 1/s".replace("e+0", "e").replace("e+", "e")


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    runs = []
    for arg in argv[2:]:
        path, _, label = arg.partition("=")
        cols = read(path)
        runs.append((label or label_of(cols), cols))

    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(15, 4.6))
    for label, c in runs:
        stress = [-s for s in c["sigma11_GPa"]]
        ax1.plot(c["rho_g_cm3"], stress, label=label)
        ax2.plot(c["rho_g_cm3"], c["theta"], label=label)
        (line,) = ax3.semilogy(c["rho_g_cm3"], c["T1_K"], label=f"{label}: gas T1")
        ax3.semilogy(c["rho_g_cm3"], c["T2_K"], "--", color=line.get_color(),
                     label=f"{label}: solid T2")
    ax1.set_yscale("log")
    ax1.set_xlabel("density (g/cm$^3$)")
    ax1.set_ylabel("axial stress $-\\sigma_{11}$ (GPa)")
    ax1.set_title("stress-density curves (uniaxial strain)")
    ax2.set_xlabel("density (g/cm$^3$)")
    ax2.set_ylabel("gas volume fraction $\\theta$")
    ax2.set_title("porosity")
    ax3.set_xlabel("density (g/cm$^3$)")
    ax3.set_ylabel("phase temperature (K)")
    ax3.set_title("gas and solid temperatures")
    for ax in (ax1, ax2, ax3):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[1], dpi=120)


if __name__ == "__main__":
    main(sys.argv)
