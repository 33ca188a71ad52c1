"""Reads an iksph run's PVD series and VTU files with VTK's own XML readers (python3-vtk9) and
checks the point count (summary.json's particle count) and every point-data array's name,
component count and size.

    python3 read_vtu.py <results folder>
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

import vtk

EXPECTED = {  # name -> components
    "velocity": 3,
    "stress": 9,
    "max_principal_stress": 1,
    "damage": 1,
    "state": 1,
    "pressure": 1,
}


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def check_grid(grid, n, where):
    if grid is None:
        fail(f"{where}: VTK read no grid")
    if grid.GetNumberOfPoints() != n:
        fail(f"{where}: {grid.GetNumberOfPoints()} points, expected {n}")
    if grid.GetNumberOfCells() != n:
        fail(f"{where}: {grid.GetNumberOfCells()} cells, expected {n} (one vertex per particle)")
    if n and grid.GetCellType(0) != vtk.VTK_VERTEX:
        fail(f"{where}: cell type {grid.GetCellType(0)}, expected VTK_VERTEX")
    pd = grid.GetPointData()
    names = sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays()))
    if names != sorted(EXPECTED):
        fail(f"{where}: arrays {names}, expected {sorted(EXPECTED)}")
    for name, comps in EXPECTED.items():
        a = pd.GetArray(name)
        if a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != n:
            fail(f"{where}: '{name}' has {a.GetNumberOfTuples()} x {a.GetNumberOfComponents()}, "
                 f"expected {n} x {comps}")
    state = pd.GetArray("state")
    lo, hi = state.GetRange()
    if lo < 0 or hi > 2:
        fail(f"{where}: 'state' spans [{lo}, {hi}], expected values in {{0, 1, 2}}")
    damage = pd.GetArray("damage")
    for i in range(n):
        if (state.GetValue(i) != 0) != (damage.GetValue(i) != 0):
            fail(f"{where}: damage and state disagree at point {i}")
    # The stress tensor is symmetric and sigma_xz = sigma_yz = 0 (plane strain).
    stress = pd.GetArray("stress")
    for i in range(0, n, max(1, n // 50)):
        t = stress.GetTuple9(i)
        if abs(t[1] - t[3]) > 1e-6 * (abs(t[1]) + 1) or any(t[k] != 0 for k in (2, 5, 6, 7)):
            fail(f"{where}: stress tensor at point {i} is not a plane-strain symmetric tensor: {t}")


def main():
    folder = sys.argv[1]
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    n = summary["particles"]
    pvd = os.path.join(folder, "particles.pvd")
    datasets = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    if len(datasets) < 2:
        fail(f"{pvd}: {len(datasets)} data sets, expected a time series (>= 2)")
    times = [float(d.get("timestep")) for d in datasets]
    if times != sorted(times):
        fail(f"{pvd}: time steps are not increasing: {times}")
    for d in datasets:
        path = os.path.join(folder, d.get("file"))
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(path)
        r.Update()
        if r.GetErrorCode() != 0:
            fail(f"{path}: VTK reader error code {r.GetErrorCode()}")
        check_grid(r.GetOutput(), n, path)
    # The last frame is the final state: its points and states match particles_final.csv.
    csv_path = os.path.join(folder, "particles_final.csv")
    if os.path.exists(csv_path):
        grid = r.GetOutput()
        pts, state = grid.GetPoints(), grid.GetPointData().GetArray("state")
        with open(csv_path) as f:
            rows = [line.split(",") for line in f.read().splitlines()[1:]]
        if len(rows) != n:
            fail(f"{csv_path}: {len(rows)} rows, expected {n}")
        for i, row in enumerate(rows):
            x, y, _ = pts.GetPoint(i)
            if abs(x - float(row[0])) > 1e-8 or abs(y - float(row[1])) > 1e-8:
                fail(f"point {i}: VTU ({x}, {y}) differs from particles_final.csv ({row[0]}, {row[1]})")
            if int(row[2]) != state.GetValue(i):
                fail(f"point {i}: VTU state {state.GetValue(i)} differs from the CSV's {row[2]}")
    leftovers = [f for f in os.listdir(folder) if f.endswith(".tmp")]
    if leftovers:
        fail(f"temporary files left behind: {leftovers}")
    print(f"OK: {len(datasets)} VTU files of {n} points with arrays {sorted(EXPECTED)} "
          f"read by vtkXMLUnstructuredGridReader (VTK {vtk.vtkVersion.GetVTKVersion()})")


if __name__ == "__main__":
    main()
