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
    with pytest.raises(ValueError, match="'NOSUCH' is not in the file"):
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


def tool_rows(*args):
    """The CSV rows of `ver point SAND ARGS -q` as dicts of floats."""
    out = subprocess.run([CLI, "--vp-data", VP, "point", "SAND", *args, "-q"],
                         capture_output=True, text=True, check=True).stdout
    lines = [line for line in out.splitlines() if line]
    names = lines[0].lstrip("#").strip().split(",")  # the header: "# step,segment,..."
    data = [line for line in lines[1:] if not line.startswith("#")]
    return [{k: float(v) for k, v in row.items()}
            for row in csv.DictReader(io.StringIO("\n".join(data)), fieldnames=names)]


def assert_rows_match(p, rows):
    """Every row of the module's path equals the tool's, to the CSV's printed digits."""
    assert len(rows) == len(p)
    for field, column in (("t", "t_s"), ("rho", "rho_g_cm3"), ("e", "e_kJ_g"), ("p", "p_GPa"),
                          ("sigma11", "sigma11_GPa"), ("sigma22", "sigma22_GPa"),
                          ("sigma33", "sigma33_GPa"), ("theta", "theta"), ("T1", "T1_K"),
                          ("T2", "T2_K"), ("eps11", "eps11"), ("D11", "D11_1_s"),
                          ("segment", "segment")):
        np.testing.assert_allclose(p[field], [r[column] for r in rows], rtol=1e-12, atol=1e-300,
                                   err_msg=field)


@pytest.mark.parametrize("kind,args,tool", [
    ("hydrostatic", dict(rate=1e4, to_density=0.6), ["--hydrostatic", "--rate", "1e4",
                                                     "--to-density", "0.6"]),
    ("uniaxial_stress", dict(rate=1e3, to_strain=-0.01), ["--uniaxial-stress", "--rate", "1e3",
                                                         "--to-strain", "-0.01"]),
    ("constant_pressure", dict(pressure=0.2, ramp=1e-6, duration=5e-6),
     ["--constant-pressure", "--pressure", "0.2", "--ramp", "1e-6", "--duration", "5e-6"]),
    ("uniaxial_strain", dict(rate=-1e5, duration=2e-6), ["--uniaxial-strain", "--rate", "-1e5",
                                                         "--duration", "2e-6"]),
])
def test_every_segment_kind_matches_the_tool(sand, kind, args, tool):
    p = vm.point_segment(sand, kind, **args)
    assert p["segment"][0] == 0 and (p["segment"][1:] == 1).all() and (np.diff(p["t"]) > 0).all()
    if kind == "hydrostatic":  # D = diag(d, d, d): no deviator
        np.testing.assert_allclose(p["sigma22"], p["sigma11"], rtol=1e-10)
    if kind == "uniaxial_stress":  # the lateral stress solved to zero
        assert np.abs(p["sigma22"][1:]).max() <= 1e-8 * np.abs(p["sigma11"]).max()
    if kind == "constant_pressure":
        assert p["p"][-1] == pytest.approx(0.2, rel=1e-8)
    if not CLI:
        pytest.skip("VER_CLI not set")
    assert_rows_match(p, tool_rows(*tool))


def test_path_text_file_and_settings_match_the_tool(sand):
    path = os.path.join(SRC, "data", "paths", "hydrostatic.path")
    from_file = vm.point_path(sand, file=path, settings={"dt": "1e-7", "heat": "adiabatic"})
    with open(path) as f:
        from_text = vm.point_path(sand, text=f.read(), settings={"dt": "1e-7", "heat": "adiabatic"})
    assert set(from_file["segment"]) == {0, 1, 2}
    np.testing.assert_array_equal(from_file, from_text)
    with pytest.raises(ValueError, match="not a path setting"):
        vm.point_path(sand, file=path, settings={"tolerence": "1e-3"})
    with pytest.raises(ValueError, match="<text>:1"):
        vm.point_path(sand, text="hydrostatic rate = 1e4\n")
    with pytest.raises(ValueError, match="not a path kind"):
        vm.point_segment(sand, "biaxial", rate=1.0, duration=1.0)
    if not CLI:
        pytest.skip("VER_CLI not set")
    assert_rows_match(from_file, tool_rows("--path", path, "--dt", "1e-7", "--heat", "adiabatic"))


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


def test_update_cell_chains_from_a_state(sand):
    # N single updates, each from the state the previous one returned (with the host's density
    # store rho_old = rho_new), equal the library's own N-step loop bit for bit.
    n, rate, dt = 40, 1e5, 1e-8
    D = [-rate, 0, 0, 0, 0, 0]
    rho = 0.4 * np.exp(rate * dt * np.arange(1, n + 1))
    start = vm.initial_state(sand)
    p_old = start["p"] + 0.05 * np.arange(n) / n  # a rising pressure at n, GPa
    state, s, production = start, [], []
    for i in range(n):
        r = vm.update_cell(sand, D, dt, rho[i], state=state, p_old=p_old[i])
        assert r["status"] == 0, r["message"]
        state = dict(r["state"], rho_old=rho[i])
        s.append(r["s"])
        production.append(r["entropy_production"])
    steps = vm.update_cell_steps(sand, D, dt, rho, p_old)
    assert steps["failed"] == -1
    np.testing.assert_array_equal(np.array(s), steps["s"])
    np.testing.assert_array_equal(production, steps["entropy_production"])
    for key, value in steps["state"].items():
        np.testing.assert_array_equal(state[key], value, err_msg=key)
    assert state["theta"] < start["theta"]  # the chain moved the state (compaction)
    # The first call without a state starts from the reference state at its pressure.
    first = vm.update_cell(sand, D, dt, rho[0])
    again = vm.update_cell(sand, D, dt, rho[0], state=start, p_old=start["p"])
    np.testing.assert_array_equal(first["s"], again["s"])
    with pytest.raises(ValueError, match="p_old"):
        vm.update_cell(sand, D, dt, rho[0], state=start)
    with pytest.raises(ValueError, match="state needs 'c'"):
        vm.update_cell(sand, D, dt, rho[0], state={"e": [0] * 5}, p_old=0.0)


def sand_theta0(m):
    return vm.eos_temperature(m, [0.4], [293.0])["theta"][0]


def test_example_fit_recovers_psi00():
    r = subprocess.run([sys.executable, os.path.join(SRC, "python", "examples", "fit_psi00.py"),
                        "--vp-data", VP], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    fitted = float(r.stdout.split("PSI00 = ")[1].split()[0])
    assert fitted == pytest.approx(150.0, rel=1e-2), r.stdout
