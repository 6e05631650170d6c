"""Reads the 2D host's VTK files with the real VTK reader (python3-vtk9) and compares them with
the host's own values (tests/test_hydro2d_vtk.cpp writes both): the .pvd's files and times,
every file's type, cell count, point count, field names and components, and every field's
value at the probe cell. Exit code 0 when all agree; the first disagreement is printed."""
import json
import os
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(message):
    print("hydro2d_vtk_check:", message)
    sys.exit(1)


def main():
    pvd_path, json_path = sys.argv[1], sys.argv[2]
    expected = json.load(open(json_path))
    folder = os.path.dirname(pvd_path)
    datasets = ET.parse(pvd_path).getroot().find("Collection").findall("DataSet")
    if len(datasets) != len(expected["files"]):
        fail(f"{len(datasets)} data sets in the .pvd, {len(expected['files'])} expected")
    for ds, exp in zip(datasets, expected["files"]):
        if ds.get("file") != exp["file"] or abs(float(ds.get("timestep")) - exp["time"]) > 0:
            fail(f"pvd entry {ds.attrib} against {exp['file']} at {exp['time']}")
        path = os.path.join(folder, exp["file"])
        reader = (vtk.vtkXMLRectilinearGridReader() if path.endswith(".vtr")
                  else vtk.vtkXMLStructuredGridReader())
        reader.SetFileName(path)
        reader.Update()
        grid = reader.GetOutput()
        if grid.GetNumberOfCells() != exp["cells"] or grid.GetNumberOfPoints() != exp["points"]:
            fail(f"{path}: {grid.GetNumberOfCells()} cells, {grid.GetNumberOfPoints()} points")
        time = vtk_to_numpy(grid.GetFieldData().GetArray("TIME"))[0]
        if time != exp["time"]:
            fail(f"{path}: TIME {time} against {exp['time']}")
        cd = grid.GetCellData()
        names = [cd.GetArrayName(k) for k in range(cd.GetNumberOfArrays())]
        if names != list(exp["fields"].keys()):
            fail(f"{path}: fields {names} against {list(exp['fields'].keys())}")
        probe = exp["probe"]
        for name, values in exp["fields"].items():
            array = cd.GetArray(name)
            if array.GetNumberOfComponents() != len(values):
                fail(f"{path}: {name} has {array.GetNumberOfComponents()} components")
            got = array.GetTuple(probe)
            for g, e in zip(got, values):
                if abs(g - e) > 1e-15 * max(abs(e), 1e-300):
                    fail(f"{path}: {name} at cell {probe}: {got} against {values}")
        if path.endswith(".vts"):
            point = grid.GetPoint(exp["probe_node"])
            if list(point[:2]) != exp["node_position"]:
                fail(f"{path}: node {exp['probe_node']} at {point} against {exp['node_position']}")
        print(f"{path}: {len(names)} fields, {grid.GetNumberOfCells()} cells agree at cell {probe}")


if __name__ == "__main__":
    main()
