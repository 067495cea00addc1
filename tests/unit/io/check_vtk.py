#!/usr/bin/python3
"""Reads a .vtu/.vtp file with VTK's own XML readers and checks it against expectations.

Usage: /usr/bin/python3 check_vtk.py FILE EXPECT.json
       /usr/bin/python3 check_vtk.py MANIFEST.json   (a list of {"file": .., "expect": {..}})

EXPECT.json keys (all optional but "kind"):
  kind: "vtu" | "vtp" | "pvd" (then "times": the expected timesteps; each file must load)
  n_points, n_cells: counts
  cell_types: list of VTK cell type ids, one per cell
  cell_arrays / point_arrays: {name: flat list of values (components interleaved)}
  n_components: {name: components}
  cell_volumes: list, compared with |volume| from vtkCellSizeFilter (3D) or area (2D)
  check_orientation: true -> every face (3D) or edge (2D) of every cell, in VTK's own
      face/edge ordering, must point away from the cell centre, i.e. the node order the file
      gives is the one VTK expects.
Exit status 0 if everything matches, 1 otherwise (reasons on stdout).
"""
import json
import sys

import xml.etree.ElementTree as ET
import os

# The vtkmodules packages load much faster than the all-in-one "import vtk".
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
from vtkmodules.util import numpy_support
import vtkmodules.vtkCommonDataModel  # noqa: F401  (cell classes used by GetCell)

CURRENT = ""


def fail(msg):
    print("check_vtk: %s: %s" % (CURRENT, msg))
    sys.exit(1)


def check_pvd(path, ex):
    """A .pvd collection: its timesteps in order, and every file readable by VTK."""
    root = ET.parse(path).getroot()
    if root.get("type") != "Collection":
        fail("pvd root type %r" % root.get("type"))
    sets = root.find("Collection").findall("DataSet")
    times = [float(d.get("timestep")) for d in sets]
    if times != ex["times"]:
        fail("pvd times %s != %s" % (times, ex["times"]))
    for d in sets:
        f = os.path.join(os.path.dirname(path), d.get("file"))
        reader = (vtkXMLUnstructuredGridReader() if f.endswith(".vtu")
                  else vtkXMLPolyDataReader())
        reader.SetFileName(f)
        reader.Update()
        if reader.GetErrorCode() != 0 or reader.GetOutput().GetNumberOfPoints() == 0:
            fail("pvd entry %s not readable" % f)
    print("check_vtk: ok (pvd with %d steps)" % len(sets))


def main():
    global CURRENT
    if len(sys.argv) == 2:
        with open(sys.argv[1]) as f:
            items = json.load(f)
    else:
        with open(sys.argv[2]) as f:
            items = [{"file": sys.argv[1], "expect": json.load(f)}]
    for item in items:
        CURRENT = item["file"]
        check_file(item["file"], item["expect"])


def check_file(path, ex):
    if ex["kind"] == "pvd":
        check_pvd(path, ex)
        return
    reader = (vtkXMLUnstructuredGridReader() if ex["kind"] == "vtu"
              else vtkXMLPolyDataReader())
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        fail("reader error code %d" % reader.GetErrorCode())
    data = reader.GetOutput()
    if "n_points" in ex and data.GetNumberOfPoints() != ex["n_points"]:
        fail("n_points %d != %d" % (data.GetNumberOfPoints(), ex["n_points"]))
    if "n_cells" in ex and data.GetNumberOfCells() != ex["n_cells"]:
        fail("n_cells %d != %d" % (data.GetNumberOfCells(), ex["n_cells"]))
    if "cell_types" in ex:
        got = [data.GetCellType(i) for i in range(data.GetNumberOfCells())]
        if got != ex["cell_types"]:
            fail("cell types %s != %s" % (got[:20], ex["cell_types"][:20]))
    for where, attr in (("cell_arrays", data.GetCellData()), ("point_arrays", data.GetPointData())):
        for name, values in ex.get(where, {}).items():
            arr = attr.GetArray(name)
            if arr is None:
                fail("%s: no array '%s' (have %s)" % (where, name,
                     [attr.GetArrayName(i) for i in range(attr.GetNumberOfArrays())]))
            nc = ex.get("n_components", {}).get(name, 1)
            if arr.GetNumberOfComponents() != nc:
                fail("array '%s' has %d components, expected %d" %
                     (name, arr.GetNumberOfComponents(), nc))
            got = numpy_support.vtk_to_numpy(arr).reshape(-1).tolist()
            if len(got) != len(values):
                fail("array '%s' has %d values, expected %d" % (name, len(got), len(values)))
            for i, (a, b) in enumerate(zip(got, values)):
                if abs(a - b) > 1e-12 * (1 + abs(b)):
                    fail("array '%s'[%d] = %r, expected %r" % (name, i, a, b))
    if "cell_volumes" in ex:
        sizes = vtkCellSizeFilter()
        sizes.SetInputData(data)
        sizes.Update()
        out = sizes.GetOutput().GetCellData()
        for i, v in enumerate(ex["cell_volumes"]):
            cell = data.GetCell(i)
            name = "Volume" if cell.GetCellDimension() == 3 else "Area"
            got = abs(out.GetArray(name).GetValue(i))
            if abs(got - v) > 1e-9 * abs(v):
                fail("cell %d: VTK %s %r, expected %r" % (i, name, got, v))
    if ex.get("check_orientation"):
        pts = data.GetPoints()
        for i in range(data.GetNumberOfCells()):
            cell = data.GetCell(i)
            ids = cell.GetPointIds()
            n = ids.GetNumberOfIds()
            centre = [sum(pts.GetPoint(ids.GetId(k))[d] for k in range(n)) / n for d in range(3)]
            if cell.GetCellDimension() == 3:
                for j in range(cell.GetNumberOfFaces()):
                    face = cell.GetFace(j)
                    fid = face.GetPointIds()
                    fp = [pts.GetPoint(fid.GetId(k)) for k in range(fid.GetNumberOfIds())]
                    normal = [0.0, 0.0, 0.0]  # Newell's method
                    for k in range(len(fp)):
                        p, q = fp[k], fp[(k + 1) % len(fp)]
                        normal[0] += (p[1] - q[1]) * (p[2] + q[2])
                        normal[1] += (p[2] - q[2]) * (p[0] + q[0])
                        normal[2] += (p[0] - q[0]) * (p[1] + q[1])
                    fc = [sum(p[d] for p in fp) / len(fp) for d in range(3)]
                    if sum((fc[d] - centre[d]) * normal[d] for d in range(3)) <= 0:
                        fail("cell %d (type %d): face %d points inwards in VTK's ordering" %
                             (i, cell.GetCellType(), j))
            else:
                # 2D: counter-clockwise polygon (positive signed area about z).
                area2 = 0.0
                p = [pts.GetPoint(ids.GetId(k)) for k in range(n)]
                for k in range(n):
                    a, b = p[k], p[(k + 1) % n]
                    area2 += a[0] * b[1] - b[0] * a[1]
                if area2 <= 0:
                    fail("cell %d: vertices are not counter-clockwise" % i)
    print("check_vtk: %s ok (%d points, %d cells)" %
          (path, data.GetNumberOfPoints(), data.GetNumberOfCells()))


if __name__ == "__main__":
    main()
