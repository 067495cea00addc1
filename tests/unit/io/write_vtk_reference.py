#!/usr/bin/python3
"""Writes reference .vtu and .vtp files with VTK's own XML writers, for frazil's VTK reader test.

Usage: /usr/bin/python3 write_vtk_reference.py OUT_DIR

Writes, for each data mode (ascii, binary, appended raw, appended base64) and header type
(UInt32, UInt64), uncompressed:
  grid_<mode>_<header>.vtu   two tetrahedra and a hexahedron, 12 points at (i, i^2 / 10, -i);
                             cell data "alpha" (Float64) = 0.5 c + 0.125, "velocity"
                             (Float32, 3 components) = (c, -c, 2c), "state" (Int32) = c - 1;
                             point data "phi" (Float64) = 1.5 i
  cloud_<mode>_<header>.vtp  5 vertices at (0.1 i, 0.2 i, 0.3 i), point data "radius"
                             (Float64) = 1e-4 (i + 1), "state" (Int32) = i % 3; and 2 lines
                             (0-1, 2-4) with cell data "force" = 2.5, 7.5
The test compares what frazil reads with these formulas.
"""
import os
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, VTK_TETRA, vtkCellArray,
                                           vtkPolyData, vtkUnstructuredGrid)
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter


def array(kind, name, values, components=1):
    a = kind()
    a.SetName(name)
    a.SetNumberOfComponents(components)
    for v in values:
        if components == 1:
            a.InsertNextValue(v)
        else:
            a.InsertNextTuple(v)
    return a


def grid():
    g = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for i in range(12):
        pts.InsertNextPoint(i, i * i / 10.0, -i)
    g.SetPoints(pts)
    g.InsertNextCell(VTK_TETRA, 4, [0, 1, 2, 3])
    g.InsertNextCell(VTK_TETRA, 4, [1, 2, 3, 4])
    g.InsertNextCell(VTK_HEXAHEDRON, 8, [4, 5, 6, 7, 8, 9, 10, 11])
    cd = g.GetCellData()
    cd.AddArray(array(vtkDoubleArray, "alpha", [0.5 * c + 0.125 for c in range(3)]))
    cd.AddArray(array(vtkFloatArray, "velocity", [(c, -c, 2 * c) for c in range(3)], 3))
    cd.AddArray(array(vtkIntArray, "state", [c - 1 for c in range(3)]))
    g.GetPointData().AddArray(array(vtkDoubleArray, "phi", [1.5 * i for i in range(12)]))
    return g


def cloud():
    p = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    verts = vtkCellArray()
    for i in range(5):
        pts.InsertNextPoint(0.1 * i, 0.2 * i, 0.3 * i)
        verts.InsertNextCell(1, [i])
    lines = vtkCellArray()
    lines.InsertNextCell(2, [0, 1])
    lines.InsertNextCell(2, [2, 4])
    p.SetPoints(pts)
    p.SetVerts(verts)
    p.SetLines(lines)
    p.GetPointData().AddArray(array(vtkDoubleArray, "radius", [1e-4 * (i + 1) for i in range(5)]))
    p.GetPointData().AddArray(array(vtkIntArray, "state", [i % 3 for i in range(5)]))
    # Cell data runs over verts then lines: the 5 vertices get 0.
    p.GetCellData().AddArray(array(vtkDoubleArray, "force", [0, 0, 0, 0, 0, 2.5, 7.5]))
    return p


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    modes = {
        "ascii": lambda w: w.SetDataModeToAscii(),
        "binary": lambda w: w.SetDataModeToBinary(),
        "raw": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff()),
        "appended64": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOn()),
    }
    for mode, set_mode in modes.items():
        for header in ("UInt32", "UInt64"):
            for writer, data, name in ((vtkXMLUnstructuredGridWriter(), grid(), "grid"),
                                       (vtkXMLPolyDataWriter(), cloud(), "cloud")):
                writer.SetInputData(data)
                writer.SetCompressorTypeToNone()
                set_mode(writer)
                if header == "UInt32":
                    writer.SetHeaderTypeToUInt32()
                else:
                    writer.SetHeaderTypeToUInt64()
                ext = "vtu" if name == "grid" else "vtp"
                writer.SetFileName(os.path.join(out, "%s_%s_%s.%s" % (name, mode, header, ext)))
                if writer.Write() != 1:
                    print("write failed: %s %s %s" % (name, mode, header))
                    sys.exit(1)


if __name__ == "__main__":
    main()
