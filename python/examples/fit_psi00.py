#!/usr/bin/env python3
"""Fits the compaction viscosity PSI00 of a VP_data row to a stress-density curve of the
material point under uniaxial strain (the calibration a user does against a measured curve).

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/fit_psi00.py \
        [--vp-data data/VP_data] [--material SAND] [--data CURVE.csv]

CURVE.csv holds rho (g/cm3) and sigma11 (GPa) columns; without it the "measured" curve is the
model's own at the row's PSI00, so the fit must recover that value (a self-check). The misfit
is the RMS difference of sigma11 on a common density grid; PSI00 is searched in log10 by
SciPy's bounded scalar minimiser.
"""
import argparse
import os
import sys

import numpy as np
from scipy.optimize import minimize_scalar

import ver_model as vm

RATE = 1e5        # 1/s
TO_DENSITY = 1.0  # g/cm3


def curve(vp_data, name, psi00):
    """sigma11 (GPa) against rho (g/cm3) at PSI00 = psi00."""
    m = vm.material(name, vp_data, {"PSI00": psi00})
    p = vm.uniaxial_strain(m, rate=RATE, to_density=TO_DENSITY, tolerance=1e-3)
    return p["rho"], p["sigma11"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vp-data", default=os.environ.get("VER_VP_DATA", "data/VP_data"))
    ap.add_argument("--material", default="SAND")
    ap.add_argument("--data", help="CSV with rho,sigma11 columns (default: the model's own)")
    a = ap.parse_args()
    true_psi = vm.material(a.material, a.vp_data).params()["PSI00"]
    if a.data:
        d = np.genfromtxt(a.data, delimiter=",", names=True)
        rho_d, sig_d = d["rho"], d["sigma11"]
    else:
        rho_d, sig_d = curve(a.vp_data, a.material, true_psi)
    grid = np.linspace(max(rho_d.min(), 0.42), min(rho_d.max(), TO_DENSITY), 40)
    measured = np.interp(grid, rho_d, sig_d)

    def misfit(log_psi):
        rho, sig = curve(a.vp_data, a.material, 10.0 ** log_psi)
        return float(np.sqrt(np.mean((np.interp(grid, rho, sig) - measured) ** 2)))

    res = minimize_scalar(misfit, bounds=(np.log10(10.0), np.log10(3000.0)), method="bounded",
                          options={"xatol": 1e-4})
    fitted = 10.0 ** res.x
    print(f"fit_psi00: PSI00 = {fitted:.6g} (1e-5 s)/cm^2 after {res.nfev} evaluations, "
          f"RMS misfit {res.fun:.3g} GPa" +
          ("" if a.data else f"; the row's value {true_psi:g}"))
    return 0 if res.success else 1


if __name__ == "__main__":
    sys.exit(main())
