"""pytest of the Python module ver_model (through CTest: python_module). Checks against the
model's own relations (round trips, Rankine-Hugoniot jumps) and against the `ver` tool."""
import csv
import io
import os
import subprocess
import sys

import numpy as np
import pytest

import ver_model as vm

VP = os.environ.get("VER_VP_DATA", "data/VP_data")
SRC = os.environ.get("VER_SOURCE_DIR", ".")
CLI = os.environ.get("VER_CLI")


@pytest.fixture(scope="module")
def sand():
    return vm.material("SAND", VP)


def test_params_and_values(sand):
    p = sand.params()
    assert p["RHO"] == 0.4 and p["RHOS"] == 2.65 and p["PSI00"] == 150.0
    assert vm.material("SAND", VP, {"PSI00": 300.0}).params()["PSI00"] == 300.0
    with pytest.raises(ValueError, match="not a VP_data key"):
        vm.material("SAND", VP, {"PSI0": 1.0})
    with pytest.raises(ValueError, match="no material"):
        vm.material("NOSUCH", VP)
    assert vm.__version__.count(".") == 2


def test_eos_forms_round_trip(sand):
    rho = np.array([[0.4, 0.45], [0.5, 0.6]])
    t = vm.eos_temperature(sand, rho, 300.0)
    assert t.shape == (2, 2) and set(t.dtype.names) >= {"p", "T", "T1", "T2", "e", "status"}
    assert (t["status"] == 0).all()
    np.testing.assert_allclose(t["T"], 300.0, rtol=1e-12)
    e = vm.eos_energy(sand, rho, t["e"])
    assert (e["status"] == 0).all()
    np.testing.assert_allclose(e["T"], 300.0, rtol=1e-9)
    np.testing.assert_allclose(e["p"], t["p"], rtol=1e-9)


def test_hugoniot_obeys_the_jump_conditions(sand):
    h = vm.hugoniot(sand, "pte", pmin=0.1, pmax=30.0, points=20)
    assert (h["status"] == 0).all()
    rho0, p0 = 0.4, sand.params()["PRS0"]
    np.testing.assert_allclose(h["p"] - p0, rho0 * h["Us"] * h["up"], rtol=1e-8)  # momentum
    np.testing.assert_allclose(rho0 * h["Us"], h["rho"] * (h["Us"] - h["up"]), rtol=1e-8)  # mass
    with pytest.raises(ValueError):
        vm.hugoniot(sand, "gas")


def test_uniaxial_strain_matches_the_tool(sand):
    p = vm.uniaxial_strain(sand, rate=1e5, to_density=1.0)
    assert p["rho"][0] == pytest.approx(0.4) and p["rho"][-1] == pytest.approx(1.0, rel=1e-12)
    assert (np.diff(p["t"]) > 0).all() and (p["sigma11"][1:] < 0).all()
    if not CLI:
        pytest.skip("VER_CLI not set")
    out = subprocess.run([CLI, "--vp-data", VP, "point", "SAND", "--uniaxial-strain", "--rate",
                          "1e5", "--to-density", "1.0", "-q"], capture_output=True, text=True,
                         check=True).stdout
    lines = [line for line in out.splitlines() if line]
    names = lines[0].lstrip("#").strip().split(",")  # the header: "# step,segment,..."
    rows = list(csv.DictReader(io.StringIO("\n".join(lines[1:])), fieldnames=names))
    assert len(rows) == len(p)
    assert float(rows[-1]["sigma11_GPa"]) == pytest.approx(p["sigma11"][-1], rel=1e-12)
    assert float(rows[-1]["theta"]) == pytest.approx(p["theta"][-1], rel=1e-12)


def test_update_cell_compresses_and_produces_entropy(sand):
    rate, dt = 1e5, 1e-8  # 1/s, s: a uniaxial compression step of strain 1e-3
    rho_new = 0.4 * np.exp(rate * dt)
    r = vm.update_cell(sand, D=[-rate, 0, 0, 0, 0, 0], dt=dt, rho_new=rho_new)
    assert r["status"] == 0, r["message"]
    assert r["s"].shape == (6,) and r["s"][0] < 0  # compressive deviator along x
    assert r["s"][1] == pytest.approx(r["s"][2]) and r["s"][0] == pytest.approx(-2 * r["s"][1])
    assert r["entropy_production"] >= 0.0
    assert 0 < r["theta"] < sand_theta0(sand)  # compaction closes pores
    bad = vm.update_cell(sand, D=[0, 0, 0, 0, 0, 0], dt=-1.0, rho_new=0.4)
    assert bad["status"] == 1  # kBadInput


def sand_theta0(m):
    return vm.eos_temperature(m, [0.4], [293.0])["theta"][0]


def test_example_fit_recovers_psi00():
    r = subprocess.run([sys.executable, os.path.join(SRC, "python", "examples", "fit_psi00.py"),
                        "--vp-data", VP], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    fitted = float(r.stdout.split("PSI00 = ")[1].split()[0])
    assert fitted == pytest.approx(150.0, rel=1e-2), r.stdout
