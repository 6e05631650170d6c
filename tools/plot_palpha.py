#!/usr/bin/python3
"""Plots the two-phase (VER) against the P-alpha comparator (report 5.4, Fig 7, 8, 9 style).

usage: plot_palpha.py COMPARE_DIR --ver VER_BINARY   (or VER=VER_BINARY in the environment)

COMPARE_DIR holds ver/plate_<U>kms/ and palpha/plate_<U>kms/ run folders of `ver run`
(tools/palpha-compare.sh). Writes into COMPARE_DIR:
  palpha_profiles_1kms.png   1 km/s: density and pressure at the common edit times, both models
  palpha_hugoniot.png        behind-shock density against normal stress, both series
  profiles_ver.png, profiles_palpha.png   the series' profiles (plot_series.py's layout)
  palpha_behind_shock.csv    behind-shock state of every run (its last profile)
The behind-shock state is `ver shock RUN_DIR --material sand` (docs/performance.md section 1,
through plot_series.shock_state): normal stress pxx = p - s_xx and mean pressure p, layer-mean
and core-peak density, up, Us with uncertainties, on the last profile of each run.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_series as ps  # noqa: E402

plt = ps.plt
MODELS = (("ver", "two-phase (VER)"), ("palpha", "P-alpha"))

# The P-alpha decks' constants (palpha_plate_*.in) and the VP_data row SAND, model units
# (g/cm3, km/s, GPa, (km/s)^2): an independent re-statement of the direct Hugoniot
# (driver_stub/hydro/materials/p_alpha_hugoniot.cpp) for the plot.
SAND = dict(rho0s=2.65, a0=4.057, alf=0.1, gam=0.55, p0=1e-4, rho00=0.4)
PALPHA = dict(pe=1e-3, ps=1.25, n=2.0, ce=2.0)


def solid_pressure(rs, e):
    """eq. 11 without strain: p_r on the isentrope S = 0 plus gamma0 rho (e - e_r)."""
    k = SAND
    d = (rs / k["rho0s"]) ** k["alf"]
    e_r = k["a0"] ** 2 / (2 * k["alf"] ** 2) * (d - 1) ** 2 + k["p0"] * (1 / k["rho0s"] - 1 / rs)
    p_r = rs * k["a0"] ** 2 / k["alf"] * (d - 1) * d + k["p0"]
    return p_r + k["gam"] * rs * (e - e_r)


def alpha_e():
    """The elastic path from (p0/alpha0, alpha0) to Pe (Jutzi et al. 2008), RK4 in p."""
    k, q = SAND, PALPHA
    a0s = k["rho0s"] / k["rho00"]
    c0 = k["a0"]  # the solid's sound speed at the reference (p0 is negligible)
    k0 = k["rho0s"] * c0 * c0
    hs = (q["ce"] - c0) / (c0 * (a0s - 1))

    def slope(a):
        h = 1 + (a - 1) * hs
        return a * a / k0 * (1 - 1 / (h * h))

    a, p, n = a0s, k["p0"] / a0s, 4000
    dp = (q["pe"] - p) / n
    for _ in range(n):
        k1 = slope(a)
        k2 = slope(a + 0.5 * dp * k1)
        k3 = slope(a + 0.5 * dp * k2)
        k4 = slope(a + dp * k3)
        a += dp / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return a


def direct_hugoniot():
    """(p GPa, rho) of single shocks from the initial state to p on the crush curve."""
    k, q = SAND, PALPHA
    ae = alpha_e()
    p00 = k["p0"] * k["rho00"] / k["rho0s"]
    pts = []
    for i in range(121):
        p = 10 ** (-1.3 + 3.0 * i / 120)  # 0.05 .. 50 GPa
        x = min(max((q["ps"] - p) / (q["ps"] - q["pe"]), 0.0), 1.0)
        a = 1 + (ae - 1) * x ** q["n"]
        lo, hi = a * k["rho00"], 3 * k["rho0s"]
        for _ in range(200):
            rs = 0.5 * (lo + hi)
            e = 0.5 * (p + p00) * (1 / k["rho00"] - a / rs)
            if solid_pressure(rs, e) > a * p:
                hi = rs
            else:
                lo = rs
        pts.append((p, 0.5 * (lo + hi) / a))
    return pts


def plot_1kms(base):
    fig, axes = plt.subplots(2, 2, figsize=(10.0, 6.5), sharex=True, sharey="row")
    found = False
    for c, (model, label) in enumerate(MODELS):
        run_dir = os.path.join(base, model, "plate_1kms")
        profiles = ps.checked_profiles(run_dir) if os.path.isdir(run_dir) else []
        cmap = plt.get_cmap("viridis")
        for k, path in enumerate(profiles[1:]):
            found = True
            t, cols = ps.read_profile(path)
            colour = cmap(k / max(len(profiles) - 2, 1))
            axes[0][c].plot(cols["x"], cols["rho"], color=colour, lw=1.0, label=f"{t * 1e6:.1f} us")
            axes[1][c].plot(cols["x"], [v / ps.GPA for v in cols["p"]], color=colour, lw=1.0)
        axes[0][c].set_title(f"{label}, copper at 1 km/s on 0.4 g/cm3 sand")
        axes[0][c].legend(fontsize=7, loc="upper right")
        axes[1][c].set_xlabel("x (cm)")
    if not found:
        plt.close(fig)
        return None
    axes[0][0].set_ylim(0.0, 3.0)
    axes[0][0].set_ylabel("density (g/cm3; copper off scale)")
    axes[1][0].set_ylabel("pressure (GPa)")
    fig.suptitle("Report Fig 7 style: the two models at the same times (Eulerian, 0.005 cm)")
    fig.tight_layout()
    out = os.path.join(base, "palpha_profiles_1kms.png")
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def plot_hugoniot(base, table):
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    hug = direct_hugoniot()
    ax.plot([h[0] for h in hug], [h[1] for h in hug], "-", color="tab:red", lw=0.6, alpha=0.6,
            label="P-alpha, direct Hugoniot (Herrmann's construction; its p, no strength)")
    for (model, label), colour in zip(MODELS, ("tab:blue", "tab:red")):
        ps.plot_states(ax, [r for r in table if r["mode"] == model], colour, "o", label)
    ax.set_xscale("log")
    ax.set_xlim(0.1, 100.0)
    ax.set_ylim(0.4, 3.0)
    ax.set_xlabel("normal stress behind the shock (GPa)")
    ax.set_ylabel("density behind the shock (g/cm3)")
    ax.set_title("Behind-shock sand, last profile, `ver shock` "
                 "(labels: U0, km/s; Fig 6, 8, 9 style)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    out = os.path.join(base, "palpha_hugoniot.png")
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    base = argv[1]
    ver = ps.ver_binary(argv)
    written = [ps.plot_profiles(base, model) for model, _ in MODELS]
    table = []
    for model, _ in MODELS:
        table += ps.behind_shock_table(ver, base, model, model, material="sand")
    written += [plot_1kms(base), plot_hugoniot(base, table)]
    csv_out = os.path.join(base, "palpha_behind_shock.csv")
    ps.write_table(csv_out, table, first="model")
    written.append(csv_out)
    print("plot_palpha: wrote " + ", ".join(w for w in written if w))
    for model, label in MODELS:
        rows = [r for r in table if r["mode"] == model]
        if rows:
            print(ps.summary_line(label, rows))


if __name__ == "__main__":
    main(sys.argv)
