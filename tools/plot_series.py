#!/usr/bin/python3
"""Plots the plate-impact series of `ver run` (report 5.2 / 5.3, Fig 4, 5 and 6 style).

usage: plot_series.py SERIES_DIR --ver VER_BINARY [--pte HUGONIOT_PTE_CSV]

SERIES_DIR holds MODE/plate_<U>kms[_free]/ run folders (profile_NNNN.csv, summary.json) for
MODE in eulerian, lagrangian. Writes into SERIES_DIR:
  profiles_<mode>.png   density and pressure profiles at the edit times, one column per velocity
  hugoniot.png          behind-shock density against normal stress, all velocities, both modes
  comparison_1kms.png   1 km/s: Eulerian inflow, Eulerian free surface, Lagrangian (Fig 4)
  behind_shock.csv      the numbers of hugoniot.png (the last profile of each run)
Behind-shock state: `ver shock RUN_DIR` (VER_BINARY; also the environment variable VER), the
extractor of docs/performance.md section 1, on the LAST profile of each run: the normal stress
pxx = p - s_xx (the quantity of the momentum jump) and the mean pressure p (core medians), the
layer-mean density, the core's peak density, up and Us, each with its uncertainty, and the
Rankine-Hugoniot density and stress. A run without a state is skipped with the extractor's reason.
"""
import glob
import json
import os
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_folder import checked_profiles, read_profile  # noqa: E402

GPA = 1e10  # dyn/cm2


def velocity_of(name):
    m = re.match(r"plate_(\d+)(?:p(\d+))?kms", name)
    return float(m.group(1) + ("." + m.group(2) if m.group(2) else ""))


def shock_state(ver, run_dir, material=None):
    """The behind-shock state of a run from `ver shock RUN_DIR` (driver_stub/hydro/output/shock_state.cpp,
    docs/performance.md section 1): the last profile's layer, as the CLI's JSON dict, or None
    (with a printed note giving the extractor's reason) when the run has no shock state."""
    cmd = [ver, "shock", run_dir] + (["--material", material] if material else [])
    res = subprocess.run(cmd, capture_output=True, text=True, check=False)
    try:
        state = json.loads(res.stdout)
    except ValueError:
        print(f"  note: {run_dir}: skipped, `ver shock` gave no state ({res.stderr.strip()})")
        return None
    if state.get("status") != "ok":
        print(f"  note: {run_dir}: skipped, {state.get('status')}")
        return None
    return state


CSV_KEYS = ["U0_kms", "t_us", "pxx_GPa", "pxx_err", "p_GPa", "p_err", "rho", "rho_err",
            "rho_peak", "up_kms", "up_err", "us_kms", "us_err", "rho_rh", "rho_rh_err",
            "pxx_rh_GPa", "pxx_rh_err", "rho0", "interface_cm", "front_cm", "front_width_cm"]


def table_row(u0, s):
    """One CSV row of a `ver shock` state (GPa, g/cm3, km/s, cm, us)."""
    v = {k: (s[k]["value"], s[k]["uncertainty"]) for k in
         ("pxx", "p", "rho", "up", "us", "rho_rankine_hugoniot", "pxx_rankine_hugoniot")}
    return {"U0_kms": u0, "t_us": s["t_s"] * 1e6, "pxx_GPa": v["pxx"][0], "pxx_err": v["pxx"][1],
            "p_GPa": v["p"][0], "p_err": v["p"][1], "rho": v["rho"][0], "rho_err": v["rho"][1],
            "rho_peak": s["layer"]["rho_peak"], "up_kms": v["up"][0], "up_err": v["up"][1],
            "us_kms": v["us"][0], "us_err": v["us"][1],
            "rho_rh": v["rho_rankine_hugoniot"][0], "rho_rh_err": v["rho_rankine_hugoniot"][1],
            "pxx_rh_GPa": v["pxx_rankine_hugoniot"][0],
            "pxx_rh_err": v["pxx_rankine_hugoniot"][1], "rho0": s["rho0"]["value"],
            "interface_cm": s["layer"]["interface_cm"], "front_cm": s["layer"]["front_cm"],
            "front_width_cm": s["layer"]["front_width_cm"]}


def behind_shock_table(ver, series, mode, label, material=None):
    """The `ver shock` state of every run of SERIES/MODE/, rows tagged `label` (runs without a
    state are skipped with a note)."""
    rows = []
    for u0, d, _ in runs(series, mode):
        s = shock_state(ver, d, material)
        if s:
            rows.append({"mode": label, **table_row(u0, s)})
    return rows


def write_table(path, rows, first="mode"):
    with open(path, "w") as f:
        f.write(",".join([first] + CSV_KEYS) + "\n")
        for r in rows:
            f.write(",".join([r["mode"]] + [f"{r[k]:.6g}" for k in CSV_KEYS]) + "\n")


def plot_states(ax, rows, colour, marker, label, show_p=True):
    """Layer-mean density against the normal stress pxx with the extractor's error bars, the
    core's peak density, and (hollow) the layer mean at the mean pressure p."""
    if not rows:
        return
    x = [r["pxx_GPa"] for r in rows]
    ax.errorbar(x, [r["rho"] for r in rows], xerr=[r["pxx_err"] for r in rows],
                yerr=[r["rho_err"] for r in rows], fmt="-" + marker, color=colour, ms=5,
                capsize=2, lw=1.0, label=f"{label}, layer mean")
    ax.plot(x, [r["rho_peak"] for r in rows], "--" + marker, color=colour, ms=3, lw=0.7,
            alpha=0.7, label=f"{label}, core peak")
    if show_p:
        ax.plot([r["p_GPa"] for r in rows], [r["rho"] for r in rows], marker, color=colour,
                mfc="none", ms=5, lw=0, alpha=0.6, label=f"{label}, layer mean at mean pressure p")
    for r in rows:
        ax.annotate(f"{r['U0_kms']:g}", (r["pxx_GPa"], r["rho"]), textcoords="offset points",
                    xytext=(4, -10), fontsize=7, color=colour)


def summary_line(label, rows):
    return (f"  {label}: behind-shock state, last profile (pxx GPa, rho g/cm3, core peak): " +
            "; ".join(f"{r['U0_kms']:g} km/s: pxx {r['pxx_GPa']:.3g} +- {r['pxx_err']:.2g}, "
                      f"rho {r['rho']:.3f} +- {r['rho_err']:.3f}, peak {r['rho_peak']:.3f}"
                      for r in rows))


def runs(series, mode):
    out = []
    for d in sorted(glob.glob(os.path.join(series, mode, "plate_*kms"))):
        profiles = checked_profiles(d) if glob.glob(os.path.join(d, "profile_*.csv")) else []
        if profiles:
            out.append((velocity_of(os.path.basename(d)), d, profiles))
    return sorted(out)


def plot_profiles(series, mode):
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
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    if pte and os.path.exists(pte):
        with open(pte) as f:
            header = f.readline().lstrip("#").strip().split(",")
            rows = [r.split(",") for r in f if r.strip() and not r.startswith("#")]
        ip, ir, ist = header.index("p_GPa"), header.index("rho_g_cm3"), header.index("status")
        pts = [(float(r[ip]), float(r[ir])) for r in rows if r[ist].strip() == "ok"]
        ax.plot([q[0] for q in pts], [q[1] for q in pts], "k-", lw=0.8,
                label="PTE Hugoniot (EOS, no strength: p = pxx)")
    for mode, colour, marker in (("eulerian", "tab:blue", "o"), ("lagrangian", "tab:orange", "s")):
        plot_states(ax, [r for r in table if r["mode"] == mode], colour, marker, mode)
    ax.set_xscale("log")
    ax.set_xlim(0.1, 100.0)
    ax.set_ylim(0.8, 2.8)
    ax.set_xlabel("normal stress behind the shock (GPa)")
    ax.set_ylabel("density behind the shock (g/cm3)")
    ax.set_title("Sand behind the shock, last profile, `ver shock` (labels: U0, km/s)", fontsize=10)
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
        run_dir = os.path.join(series, mode, name)
        profiles = checked_profiles(run_dir) if os.path.isdir(run_dir) else []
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


def ver_binary(argv):
    """The `ver` CLI: --ver PATH, else the environment variable VER."""
    ver = argv[argv.index("--ver") + 1] if "--ver" in argv else os.environ.get("VER")
    if not ver or not os.access(ver, os.X_OK):
        sys.exit(f"plot: the `ver` binary is needed (--ver PATH or VER=PATH; got {ver!r})")
    return ver


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    series = argv[1]
    ver = ver_binary(argv)
    pte = argv[argv.index("--pte") + 1] if "--pte" in argv else None
    written = [plot_profiles(series, m) for m in ("eulerian", "lagrangian")]
    table = []
    for mode in ("eulerian", "lagrangian"):
        table += behind_shock_table(ver, series, mode, mode)
    written.append(plot_hugoniot(series, table, pte))
    written.append(plot_comparison(series))
    csv_out = os.path.join(series, "behind_shock.csv")
    write_table(csv_out, table)
    written.append(csv_out)
    print("plot_series: wrote " + ", ".join(w for w in written if w))
    for mode in ("eulerian", "lagrangian"):
        rows = [r for r in table if r["mode"] == mode]
        if rows:
            print(summary_line(mode, rows))


if __name__ == "__main__":
    main(sys.argv)
