#pragma once
// VTK XML UnstructuredGrid (.vtu) output of a mesh with cell and point data (VTK file formats,
// "XML File Formats", and vtkCellType.h). Cells keep the mesh's shapes: triangle (5), polygon
// (7), quad (9) in 2D; tetra (10), hexahedron (12), wedge (13), pyramid (14) and
// VTK_POLYHEDRON (42, with the "faces"/"faceoffsets" arrays) in 3D. Points are written with
// z = 0 in 2D. The file is written atomically (io/atomic_file.hpp).

#include <filesystem>
#include <string>

#include "io/vtk_fields.hpp"
#include "mesh/mesh.hpp"

namespace frazil::io {

// cell_data entries have one value per cell, point_data one per mesh point.
// Throws frazil::RunError if a field has the wrong length or the file cannot be written.
void write_vtu(const std::filesystem::path& path, const mesh::Mesh& mesh,
               const FieldSet& cell_data = {}, const FieldSet& point_data = {},
               const VtkOptions& options = {});

// The file content, without writing it (for tests and for callers that bundle output).
std::string vtu_content(const mesh::Mesh& mesh, const FieldSet& cell_data,
                        const FieldSet& point_data, const VtkOptions& options);

}  // namespace frazil::io
