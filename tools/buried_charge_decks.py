#!/usr/bin/python3
"""Writes the buried-charge decks of the report's section 6 (issue 18, docs/buried_charge.md).

    /usr/bin/python3 tools/buried_charge_decks.py [--cell 0.5] [--out data/decks2d]
        [--runs 1,2,3,4,6,7,8,9] [--case auto|on|off] [--tstop S] [--vpdata FILE] [--quick]

Run1-3 (depth 8 cm) and Run6-8 (depth 3 cm) are the VER sand of the VP_data rows
SAND157_RUN1..3 (the yield sets of Table 1); Run4 and Run9 are the P-alpha comparator (von
Mises, Y = 10 MPa) standing in for the report's DRY SAND runs. The mesh is uniform (the 2D
host's only kind), dz = --cell cm and dr = 0.8 dz, so that with --cell 1 / k every length of
the set-up is a whole number of cells; otherwise every interface is snapped to the nearest cell
face and the deck says where it is. --quick writes a small, short deck for CI
(buried_charge_quick.in: the Run7 set in a 12 x 16 cm domain, 20 us; with --cell 1).
"""
import argparse
import math
import os
import sys

D_C4 = 8.193e5  # cm/s
RHO_C4 = 1.601
RHO_NYLON = 1.14
RHO_AIR, P_AIR = 1.18917e-3, 1.0e6  # 1 bar, 293 K (data/materials/README.md)
RHO_SAND, RHO0G, RHOS = 1.57, 0.00121107266, 2.2
MFMIN = 1e-9  # the remap's mass-fraction discard (docs/host2d.md, "A trace by its mass fraction")

# The report's Table 2 (Bergeron, Walker and Coffey 1998): shot, time us, DOB cm.
TABLE2 = {8: [("12-1", 230.9), ("12-2", 301.1), ("13-1", 351.0), ("13-2", 401.1),
              ("14-1", 451.0), ("14-2", 526.1)],
          3: [("16-1", 100.8), ("15-1", 100.9), ("17-1", 125.9), ("16-2", 201.1),
              ("17-2", 201.1), ("15-2", 201.9)]}

# run: (depth of burial cm, sand kind, VP_data row, what)
RUNS = {1: (8, "ver", "SAND157_RUN1", "high strength: 37.5 / 150 MPa in compression and tension"),
        2: (8, "ver", "SAND157_RUN2", "low strength: 10 / 40 MPa in compression and tension"),
        3: (8, "ver", "SAND157_RUN3", "37.5 / 150 MPa in compression, 10 / 40 MPa in tension"),
        4: (8, "palpha", "SAND157_RUN2", "P-alpha sand, von Mises Y = 10 MPa (for Run4)"),
        6: (3, "ver", "SAND157_RUN1", "high strength: 37.5 / 150 MPa in compression and tension"),
        7: (3, "ver", "SAND157_RUN2", "low strength: 10 / 40 MPa in compression and tension"),
        8: (3, "ver", "SAND157_RUN3", "37.5 / 150 MPa in compression, 10 / 40 MPa in tension"),
        9: (3, "palpha", "SAND157_RUN2", "P-alpha sand, von Mises Y = 10 MPa (for Run9)")}


def snap(x, h):
    return round(x / h) * h


def fmt(x):
    return f"{x:.6g}"


def deck(run, cell, case, tstop=None, quick=False, vpdata="../VP_data", mfmin=MFMIN):
    dob, kind, row, what = RUNS[run]
    # dz = cell, dr = 0.8 cell: with a cell of 1 cm / k every length of the set-up is a whole
    # number of cells (3.2 and 44 cm in r; 2, 3, 8, 20 and 70 cm in z)
    hz, hr = cell, 0.8 * cell
    h = min(hr, hz)
    # the geometry (cm), snapped to the faces of the uniform mesh
    sand_r, sand_h, air_h = (12.0, 10.0, 6.0) if quick else (44.0, 70.0, 20.0)
    nr = max(1, round(sand_r / hr))
    n_sand = max(1, round(sand_h / hz))
    n_air = max(1, round(air_h / hz))
    r1 = nr * hr
    surface = n_sand * hz
    z1 = surface + n_air * hz
    c_r = max(hr, snap(3.2, hr))
    c_h = max(hz, snap(2.0, hz))
    top = surface - max(hz, snap(dob, hz))
    bottom = top - c_h
    mass = math.pi * c_r ** 2 * c_h * RHO_C4
    with_case = case == "on" or (case == "auto" and h <= 0.1 + 1e-12)
    t_case_r, t_case_z = max(hr, snap(0.1, hr)), max(hz, snap(0.1, hz))
    times = sorted({t for _, t in TABLE2[dob]})
    if tstop is None:
        tstop = 20e-6 if quick else times[-1] * 1e-6
    edit_times = [t * 1e-6 for t in times if t * 1e-6 < tstop]
    out = []
    w = out.append
    name = "buried_charge_quick" if quick else f"buried_charge_run{run}"
    if kind == "palpha" and not quick:
        name += "_palpha"
    w(f"* {name}: the report's buried-charge scene (section 6.1, Table 1 Run{run}), issue 18;")
    w("* written by tools/buried_charge_decks.py (mesh and depth are its parameters; rerun it,")
    w("* do not edit by hand). docs/buried_charge.md describes the set-up and its choices.")
    w(f"* Sand: {what};")
    if kind == "ver":
        w(f"*   the VER model, VP_data row {row} (rho0 = 1.57 g/cm3 on fused quartz 2.2 g/cm3).")
    else:
        w(f"*   Herrmann's P-alpha over the solid of VP_data row {row} (fused quartz), R0 = 1.57;")
        w("*   crush curve PE = 1 MPa, PS = 1.25 GPa, N = 2, CE = 2 km/s (docs/palpha.md's")
        w("*   choices: the report gives no constants for its DRY SAND runs); G0 the row's.")
    w(f"* Depth of burial {dob} cm: from the sand surface to the TOP of the charge (report: DOB).")
    w(f"* Mesh: uniform, dr = {fmt(hr)} cm, dz = {fmt(hz)} cm, r in [0, {fmt(r1)}], z in"
      f" [0, {fmt(z1)}] ({nr} x {n_sand + n_air} cells);")
    w(f"*   the sand {fmt(r1)} cm radius x {fmt(surface)} cm (the report: 44 x 70), its surface at"
      f" z = {fmt(surface)};")
    w(f"*   air above it to z = {fmt(z1)} ({fmt(z1 - surface)} cm; the report: 20 cm).")
    w(f"* Charge: C-4, radius {fmt(c_r)} cm (report 3.2) x {fmt(c_h)} cm (report 2), z in"
      f" [{fmt(bottom)}, {fmt(top)}],")
    w(f"*   {mass:.1f} g on the mesh (report: 103 g); every interface snapped to the nearest cell"
      " face (the")
    w("*   2D host fills whole cells by their centres: no mixed cells at set-up).")
    w(f"* Detonation: one point on the axis at the charge's bottom (r, z) = (0, {fmt(bottom)}),"
      " t = 0;")
    w("*   the 5 x 10 mm booster is not modelled apart (it is C-4 in the charge's cells).")
    w("*   Programmed burn: lighting time = distance / D, spread over BW = 1.5 cells, volume burn.")
    if with_case:
        w(f"* Case: Nylon (the PMMA stand-in fit, Y = 500 MPa), {fmt(t_case_r)} cm (side) and"
          f" {fmt(t_case_z)} cm (ends) thick.")
    else:
        w(f"* Case: the 1 mm Nylon case is LEFT OUT: one {fmt(h)} cm cell is {h / 0.1:.0f} times"
          " its thickness")
        w("*   (about 12 g against 103 g of C-4; tools/buried_charge_decks.py --case on puts one")
        w("*   cell of it in).")
    w("* Sides: the axis, a rigid wall at r = r1 (sand and air), a rigid bottom, the top")
    w("*   transmissive (outflow). Air: the ideal gas at 1 bar, 293 K.")
    w("* vfmin = 1e-4 (default 1e-10): with the default the remap keeps air slivers of 1e-9 in the")
    w("*   surface cells whose predictor volume goes negative; the steps are cut again and again")
    w("*   and dt falls to 5e-9 s by 19 us (docs/buried_charge.md section 5).")
    if mfmin > 0.0:
        w(f"* mfmin = {mfmin:.6g} (default 0): a material below this mass fraction of a cell is")
        w("*   discarded by the remap into the cell's other materials (docs/host2d.md, \"A trace")
        w("*   by its mass fraction\"): zero-mass air traces kept by vfmin set no step.")
    w("* Eulerian (the sand and the air mix). Edit times: the Table 2 times of this depth (us): "
      + ", ".join(fmt(t) for t in times) + ".")
    w(f"title Buried charge Run{run}: C-4 at a depth of {dob} cm in sand ({kind})")
    w("control")
    mf = f"  mfmin = {mfmin:.6g}" if mfmin > 0.0 else ""
    w(f"  tstop = {tstop:.6g}  cfl = 0.5  mode = eulerian  vfmin = 1e-4{mf}  progress = 200")
    w("endcontrol")
    w("mesh")
    w(f"  geometry = rz  r1 = {fmt(r1)}  z1 = {fmt(z1)}  nr = {nr}  nz = {n_sand + n_air}")
    w("  rlow = axis  rhigh = wall  zlow = wall  zhigh = transmissive")
    w("endmesh")
    w("eos")
    w(f"  mat1 jwl c4 X1 = 0.0 Y1 = {fmt(bottom)}")
    if kind == "ver":
        w(f"  mat2 ve pmma R0={RHO_SAND} T0={RHO0G} CV={RHOS}")
    else:
        w(f"  mat2 palpha {row}  PE = 1.0e7  PS = 1.25e10  N = 2  CE = 2.0e5")
    w("  mat3 ideal air")
    if with_case:
        w("  mat4 mgrun nylon")
    w("endeos")
    w("epdata")
    w(f"  vpdata {vpdata}")
    if kind == "ver":
        w(f"  matep 2 VER {row}")
    else:
        w(f"  matep 2 VM {row.lower()}  Y0 = 1.0e8")
    if with_case:
        w("  matep 4 sg nylon")
    w("endepdata")
    w("diatom")
    w("  package air")
    w(f"    material 3  box 0.0 {fmt(r1)} {fmt(surface)} {fmt(z1)}  density {RHO_AIR}"
      f"  pressure {P_AIR:.6g}")
    w("  endpackage")
    w("  package sand")
    w(f"    material 2  box 0.0 {fmt(r1)} 0.0 {fmt(surface)}  density {RHO_SAND}")
    w("  endpackage")
    if with_case:
        w("  package case")
        w(f"    material 4  box 0.0 {fmt(c_r + t_case_r)} {fmt(bottom - t_case_z)}"
          f" {fmt(top + t_case_z)}  density {RHO_NYLON}")
        w("  endpackage")
    w("  package charge")
    w(f"    material 1  box 0.0 {fmt(c_r)} {fmt(bottom)} {fmt(top)}  density {RHO_C4}")
    w("  endpackage")
    w("enddiatom")
    if edit_times:
        w("edit")
        w("  times " + " ".join(f"{t:.6g}" for t in edit_times))
        w("endedit")
    return name, "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cell", type=float, default=0.5, help="dz, cm (dr = 0.8 dz; default 0.5)")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "data",
                                                  "decks2d"))
    ap.add_argument("--runs", default="1,2,3,4,6,7,8,9")
    ap.add_argument("--case", choices=["auto", "on", "off"], default="auto")
    ap.add_argument("--tstop", type=float, default=None, help="s (default: the last Table 2 time)")
    ap.add_argument("--vpdata", default="../VP_data",
                    help="the VP_data file as the decks name it (default ../VP_data: data/decks2d)")
    ap.add_argument("--quick", action="store_true", help="the CI deck (the Run7 set, small, 20 us)")
    ap.add_argument("--mfmin", type=float, default=MFMIN,
                    help=f"the remap's mass-fraction discard (default {MFMIN:g}; 0: off)")
    a = ap.parse_args()
    if not a.cell > 0.0:
        sys.exit("--cell: must be > 0")
    if not 0.0 <= a.mfmin <= 1e-3:
        sys.exit("--mfmin: must be in [0, 1e-3]")
    os.makedirs(a.out, exist_ok=True)
    runs = [7] if a.quick else [int(r) for r in a.runs.split(",")]
    for run in runs:
        if run not in RUNS:
            sys.exit(f"--runs: no run {run} (allowed: {sorted(RUNS)})")
        name, text = deck(run, a.cell, a.case, a.tstop, a.quick, a.vpdata, a.mfmin)
        path = os.path.join(a.out, name + ".in")
        with open(path, "w") as f:
            f.write(text)
        print(path)


if __name__ == "__main__":
    main()
