#!/usr/bin/python3
"""Plots the plate-impact series of `ver run` (report 5.2 / 5.3, Fig 4, 5 and 6 style).

usage: plot_series.py SERIES_DIR [--pte HUGONIOT_PTE_CSV]

SERIES_DIR holds MODE/plate_<U>kms[_free]/ run folders (profile_NNNN.csv, summary.json) for
MODE in eulerian, lagrangian. Writes into SERIES_DIR:
  profiles_<mode>.png   density and pressure profiles at the edit times, one column per velocity
  hugoniot.png          behind-shock density against pressure, all velocities and both modes
  comparison_1kms.png   1 km/s: Eulerian inflow, Eulerian free surface, Lagrangian (Fig 4)
  behind_shock.csv      the numbers of hugoniot.png for every edit time
Behind-shock state (docs/host.md): the shocked sand layer runs from the copper/sand interface to
the front where the sand pressure falls through half the layer's maximum; its mean density
(sand mass / thickness, = rho0 Us / (Us - up) of a steady shock), its peak density (pure sand
cells, without the two cells next to the interface and the 15 % of the layer next to the front)
and its median pressure.
"""
import csv
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GPA = 1e10  # dyn/cm2
RHO0 = 0.4


def read_profile(path):
    with open(path) as f:
        head = f.readline()
        t = float(re.search(r"t = ([^ ]+) s", head).group(1))
        rows = list(csv.DictReader(f))
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
    return t, cols


def velocity_of(name):
    m = re.match(r"plate_(\d+)(?:p(\d+))?kms", name)
    return float(m.group(1) + ("." + m.group(2) if m.group(2) else ""))


def behind_shock(cols):
    x, vf, rho, p = cols["x"], cols["vf_sand"], cols["rho_sand"], cols["p_sand"]
    n = len(x)
    sand = [j for j in range(n) if vf[j] > 0.0]
    if not sand:
        return None
    pmax = max(p[j] for j in sand)
    if pmax < 1e8:  # below 0.01 GPa: not shocked yet
        return None
    j0 = sand[0]
    front = max(j for j in sand if p[j] > 0.5 * pmax)
    if front + 1 >= n:
        return None
    # interface: the left end of the sand (its volume fraction in the first sand cell); the edge
    # of a cell at half the distance to its neighbours' centres (Lagrangian cells differ in size)
    left_edge = x[j0] - 0.5 * (x[j0 + 1] - x[j0]) if j0 + 1 < n else x[j0]
    width0 = x[j0 + 1] - x[j0] if j0 + 1 < n else 1.0
    x_iface = left_edge + (1.0 - vf[j0]) * width0
    frac = (p[front] - 0.5 * pmax) / (p[front] - p[front + 1])
    x_front = x[front] + frac * (x[front + 1] - x[front])
    mass = 0.0
    for j in range(j0, front + 1):
        lo = x[j] - 0.5 * (x[j] - x[j - 1]) if j > 0 else x[j]
        hi = x[j] + 0.5 * (x[j + 1] - x[j])
        mass += rho[j] * vf[j] * (min(hi, x_front) - max(lo, x_iface if j == j0 else lo))
    thickness = x_front - x_iface
    core = [j for j in range(j0, front + 1)
            if vf[j] > 0.999 and j >= j0 + 2 and x[j] < x_front - 0.15 * thickness]
    peak = max((rho[j] for j in core), default=float("nan"))
    pressures = sorted(p[j] for j in range(j0, front + 1))
    return {
        "mean_density": mass / thickness if thickness > 0 else float("nan"),
        "peak_density": peak,
        "pressure_GPa": pressures[len(pressures) // 2] / GPA,
        "interface_cm": x_iface,
        "front_cm": x_front,
    }


def runs(series, mode):
    out = []
    for d in sorted(glob.glob(os.path.join(series, mode, "plate_*kms"))):
        profiles = sorted(glob.glob(os.path.join(d, "profile_*.csv")))
        if profiles:
            out.append((velocity_of(os.path.basename(d)), d, profiles))
    return sorted(out)


def plot_profiles(series, mode, table):
    rs = runs(series, mode)
    if not rs:
        return None
    fig, axes = plt.subplots(2, len(rs), figsize=(3.0 * len(rs), 6.0), squeeze=False)
    for c, (u0, d, profiles) in enumerate(rs):
        cmap = plt.get_cmap("viridis")
        for k, path in enumerate(profiles[1:]):
            t, cols = read_profile(path)
            colour = cmap(k / max(len(profiles) - 2, 1))
            label = f"{t * 1e6:.2f} us"
            axes[0][c].plot(cols["x"], cols["rho"], color=colour, lw=1.0, label=label)
            axes[1][c].plot(cols["x"], [v / GPA for v in cols["p"]], color=colour, lw=1.0)
            b = behind_shock(cols)
            if b:
                table.append({"mode": mode, "U0_kms": u0, "t_us": t * 1e6, **b})
        axes[0][c].set_title(f"U0 = {u0:g} km/s")
        axes[0][c].set_ylim(0.0, 3.0)
        axes[0][c].legend(fontsize=6, loc="upper right")
        axes[1][c].set_xlabel("x (cm)")
    axes[0][0].set_ylabel("density (g/cm3; copper off scale)")
    axes[1][0].set_ylabel("pressure (GPa)")
    fig.suptitle(f"Copper flyer on 0.4 g/cm3 sand, {mode} (report Fig 5 style)")
    fig.tight_layout()
    out = os.path.join(series, f"profiles_{mode}.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_hugoniot(series, table, pte):
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    if pte and os.path.exists(pte):
        with open(pte) as f:
            header = f.readline().lstrip("#").strip().split(",")
            rows = [r.split(",") for r in f if r.strip() and not r.startswith("#")]
        ip, ir, ist = header.index("p_GPa"), header.index("rho_g_cm3"), header.index("status")
        pts = [(float(r[ip]), float(r[ir])) for r in rows if r[ist].strip() == "ok"]
        ax.plot([q[0] for q in pts], [q[1] for q in pts], "k-", lw=0.8, label="PTE Hugoniot (EOS)")
    for mode, marker in (("eulerian", "o"), ("lagrangian", "s")):
        last = {}
        for r in table:
            if r["mode"] == mode:
                last[r["U0_kms"]] = r  # the table is in time order: keeps the last edit
        if not last:
            continue
        us = sorted(last)
        for key, style, what in (("mean_density", "-", "layer mean"), ("peak_density", "--", "peak")):
            ax.plot([last[u]["pressure_GPa"] for u in us], [last[u][key] for u in us], style,
                    marker=marker, label=f"{mode}, {what}")
        for u in us if mode == "eulerian" else []:
            ax.annotate(f"{u:g}", (last[u]["pressure_GPa"], last[u]["peak_density"]),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlim(0.003, 100.0)
    ax.set_ylim(0.8, 2.8)
    ax.set_xlabel("pressure behind the shock (GPa)")
    ax.set_ylabel("density behind the shock (g/cm3)")
    ax.set_title("Sand behind the shock at the last edit (labels: U0, km/s)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    out = os.path.join(series, "hugoniot.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_comparison(series):
    cases = [("eulerian", "plate_1kms", "Eulerian, inflow"),
             ("eulerian", "plate_1kms_free", "Eulerian, free surface"),
             ("lagrangian", "plate_1kms", "Lagrangian, inflow")]
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 6.0), sharex=True)
    found = False
    for mode, name, label in cases:
        profiles = sorted(glob.glob(os.path.join(series, mode, name, "profile_*.csv")))
        if not profiles:
            continue
        found = True
        t, cols = read_profile(profiles[-1])
        axes[0].plot(cols["x"], cols["rho"], lw=1.0, label=f"{label}, t = {t * 1e6:.1f} us")
        axes[1].plot(cols["x"], [v / GPA for v in cols["p"]], lw=1.0)
    if not found:
        plt.close(fig)
        return None
    axes[0].set_ylim(0.0, 2.5)
    axes[0].set_ylabel("density (g/cm3)")
    axes[1].set_ylabel("pressure (GPa)")
    axes[1].set_xlabel("x (cm)")
    axes[0].legend(fontsize=7)
    axes[0].set_title("1 km/s: set-ups and modes compared (report Fig 4 style)")
    fig.tight_layout()
    out = os.path.join(series, "comparison_1kms.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    series = argv[1]
    pte = argv[argv.index("--pte") + 1] if "--pte" in argv else None
    table = []
    written = [plot_profiles(series, m, table) for m in ("eulerian", "lagrangian")]
    written.append(plot_hugoniot(series, table, pte))
    written.append(plot_comparison(series))
    csv_out = os.path.join(series, "behind_shock.csv")
    with open(csv_out, "w") as f:
        keys = ["mode", "U0_kms", "t_us", "mean_density", "peak_density", "pressure_GPa",
                "interface_cm", "front_cm"]
        f.write(",".join(keys) + "\n")
        for r in table:
            f.write(",".join(str(r[k]) if isinstance(r[k], str) else f"{r[k]:.6g}" for k in keys) + "\n")
    written.append(csv_out)
    print("plot_series: wrote " + ", ".join(w for w in written if w))
    for mode in ("eulerian", "lagrangian"):
        last = {}
        for r in table:
            if r["mode"] == mode:
                last[r["U0_kms"]] = r
        if last:
            print(f"  {mode}: behind-shock density at the last edit (mean / peak, g/cm3; p GPa): " +
                  "; ".join(f"{u:g} km/s: {last[u]['mean_density']:.3f} / {last[u]['peak_density']:.3f}"
                            f" @ {last[u]['pressure_GPa']:.3g}" for u in sorted(last)))


if __name__ == "__main__":
    main(sys.argv)
