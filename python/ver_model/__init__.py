"""ver_model: the VER two-phase porous material model from Python.

Calls the library's C++ API (not the `ver` tool). Model units: g/cm3, kJ/g = (km/s)^2, K,
GPa, km/s; times in s. Functions return NumPy structured arrays with named fields (units in
each docstring):

    import ver_model as vm
    sand = vm.Material("data/VP_data", "SAND")          # or vm.material("SAND")
    sand.params()["PSI00"]                              # the row's values
    s = vm.eos_temperature(sand, [0.4, 0.5], [300.0, 300.0])
    s["p"], s["T1"], s["T2"]
    h = vm.hugoniot(sand, "pte", pmax=10.0)             # p, rho, Us, up, T, theta, e, rho2
    path = vm.uniaxial_strain(sand, rate=1e5, to_density=2.0)   # t, rho, p, sigma11, theta
    cell = vm.update_cell(sand, D=[-1e5, 0, 0, 0, 0, 0], dt=1e-8, rho_new=0.4 * (1 + 1e-3))
"""
import os

import numpy as np

from ._core import (Material, __version__, commit, hugoniot, uniaxial_strain, update_cell,  # noqa: F401,E501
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
