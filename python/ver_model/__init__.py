"""ver_model: the VER two-phase porous material model from Python.

Calls the library's public C++ API (api/ver.hpp) and the material-point driver (not the `ver`
tool). Model units: g/cm3, kJ/g = (km/s)^2, K,
GPa, km/s; times in s. Functions return NumPy structured arrays with named fields (units in
each docstring):

    import ver_model as vm
    sand = vm.Material("data/VP_data", "SAND")          # or vm.material("SAND")
    sand.params()["PSI00"]                              # the row's values
    s = vm.eos_temperature(sand, [0.4, 0.5], [300.0, 300.0])
    s["p"], s["T1"], s["T2"]
    h = vm.hugoniot(sand, "pte", pmax=10.0)             # p, rho, Us, up, T, theta, e, rho2
    path = vm.uniaxial_strain(sand, rate=1e5, to_density=2.0)   # t, rho, p, sigma11, theta
    hyd = vm.point_segment(sand, "hydrostatic", rate=1e5, to_density=1.0)
    cp = vm.point_segment(sand, "constant_pressure", pressure=0.1, duration=1e-5, ramp=1e-6)
    many = vm.point_path(sand, text="uniaxial_strain rate = 1e5 density = 1.0\n"
                                    "uniaxial_strain rate = 1e5 density = 0.8\n")
    cell = vm.update_cell(sand, D=[-1e5, 0, 0, 0, 0, 0], dt=1e-8, rho_new=0.4 * (1 + 1e-3))
    nxt = vm.update_cell(sand, D=[-1e5, 0, 0, 0, 0, 0], dt=1e-8, rho_new=0.4 * (1 + 2e-3),
                         state=cell["state"], p_old=P_N)  # P_N: the pressure at n (GPa)
"""
import os

import numpy as np

from ._core import (Material, __version__, commit, hugoniot, initial_state,  # noqa: F401
                    point_path, point_segment, update_cell, update_cell_steps,
                    eos_energy as _eos_energy, eos_temperature as _eos_temperature)


def material(name, vp_data=None, values=None):
    """Row `name` of VP_data (default: $VER_VP_DATA, else ./data/VP_data); `values` replaces
    keys of the row ({"PSI00": 300.0})."""
    path = vp_data or os.environ.get("VER_VP_DATA") or os.path.join("data", "VP_data")
    return Material(path, name, values or {})


def eos_energy(material, rho, e, theta=None, chi=None, c=None):
    """EOS in the energy form at densities rho (g/cm3) and energies e (kJ/g), broadcast to one
    shape; fields rho, e, p (GPa), T (K), cs (km/s), T1, T2 (K), p1, p2 (GPa), rho1, rho2
    (g/cm3), theta, status (0 ok)."""
    r, x = np.broadcast_arrays(np.asarray(rho, float), np.asarray(e, float))
    out = _eos_energy(material, r.ravel(), x.ravel(), theta, chi, c)
    return out.reshape(r.shape)


def eos_temperature(material, rho, T, theta=None, chi=None, c=None):
    """EOS in the temperature form at densities rho (g/cm3) and mixture temperatures T (K);
    the fields of eos_energy."""
    r, x = np.broadcast_arrays(np.asarray(rho, float), np.asarray(T, float))
    out = _eos_temperature(material, r.ravel(), x.ravel(), theta, chi, c)
    return out.reshape(r.shape)


def uniaxial_strain(material, rate, to_density, tolerance=1e-4):
    """The material point under uniaxial strain at `rate` (1/s, > 0) to `to_density` (g/cm3),
    as `ver point --uniaxial-strain` (docs/point.md); the rows of point_segment: t s, rho
    g/cm3, e kJ/g, p GPa, sigma11 GPa (tension positive), theta, T1 T2 K, ..."""
    return point_segment(material, "uniaxial_strain", rate=rate, to_density=to_density,
                         settings={"tolerance": repr(float(tolerance))})
