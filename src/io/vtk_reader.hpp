#pragma once
// Reading back VTK XML UnstructuredGrid (.vtu) and PolyData (.vtp) files, the subset frazil
// writes (vtk_unstructured.hpp, vtk_polydata.hpp) and what VTK's own writers produce for the
// same data when uncompressed: one <Piece>; <Points>, <Cells> (connectivity, offsets, types,
// faces, faceoffsets) or <Verts>/<Lines>/<Polys>/<Strips> (connectivity, offsets), <PointData>
// and <CellData>; DataArray format "ascii", "binary" (base64 of a byte-count header and the
// values, encoded as one stream) or "appended" (<AppendedData encoding="raw"> or "base64",
// offsets after the '_'); header_type UInt32 or UInt64; little-endian; element types Int8 ...
// UInt64, Float32, Float64. Every value is returned as a double (integers up to 2^53 exactly).
// A compressed file (a `compressor` attribute), big-endian data or a second piece is an
// InputError naming the file, as is any inconsistency (an array shorter than its count says,
// an offset past the end).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace frazil::io {

struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // components interleaved
  std::size_t n_tuples() const { return values.size() / static_cast<std::size_t>(components); }
};

// A set of cells in compressed-row form: cell c has points connectivity[offsets[c-1] ...
// offsets[c]) (offsets[-1] = 0), as VTK stores them.
struct VtkCells {
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  std::vector<int> types;  // .vtu only: vtkCellType ids
  std::size_t size() const { return offsets.size(); }
  // The points of cell c.
  std::vector<std::int64_t> points_of(std::size_t c) const;
};

struct VtkDataSet {
  std::string type;  // "UnstructuredGrid" or "PolyData"
  std::vector<Vec3> points;
  VtkCells cells;                // .vtu
  VtkCells verts, lines, polys;  // .vtp
  std::vector<VtkArray> point_data, cell_data;

  // The array of that name, or nullptr.
  const VtkArray* find_point_array(std::string_view name) const;
  const VtkArray* find_cell_array(std::string_view name) const;
  // The number of cells: cells.size() for a grid, the sum of the polydata sections otherwise.
  std::size_t n_cells() const;
};

// Parses the bytes of a file; `source` names it in messages.
VtkDataSet parse_vtk_xml(std::string_view bytes, const std::string& source);
// Reads a file; InputError if it cannot be read or is not such a file.
VtkDataSet read_vtk_xml(const std::filesystem::path& file);

}  // namespace frazil::io
