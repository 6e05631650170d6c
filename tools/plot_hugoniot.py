#!/usr/bin/python3
"""Plots Hugoniots written by `ver hugoniot` (CSV with a '# name,...' header line).

usage: plot_hugoniot.py PTE_CSV SOLID_CSV OUT_PNG
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        header = f.readline().lstrip("#").strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip() and not line.startswith("#")]
    cols = {name: [] for name in header}
    for row in rows:
        if row[header.index("status")] != "ok":
            continue
        for name, value in zip(header, row):
            cols[name].append(value if name == "status" else float(value))
    return cols


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    pte, solid = read(argv[1]), read(argv[2])
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    ax1.semilogx(pte["p_GPa"], pte["rho_g_cm3"], label="porous sand, PTE (rho0 = 0.4)")
    ax1.semilogx(solid["p_GPa"], solid["rho_g_cm3"], "--", label="solid quartz (rho0s = 2.65)")
    ax1.set_xlabel("shock pressure p (GPa)")
    ax1.set_ylabel("density behind the shock (g/cm$^3$)")
    ax1.set_title("Hugoniots of the VER sand (report 5.2, Fig. 2)")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend()
    ax2.plot(pte["up_km_s"], pte["Us_km_s"], label="porous sand, PTE")
    ax2.plot(solid["up_km_s"], solid["Us_km_s"], "--", label="solid quartz")
    ax2.set_xlabel("particle velocity up (km/s)")
    ax2.set_ylabel("shock velocity Us (km/s)")
    ax2.grid(True, alpha=0.3)
    ax2.legend()
    fig.tight_layout()
    fig.savefig(argv[3], dpi=120)


if __name__ == "__main__":
    main(sys.argv)
