// .vtu writer for frazil::mesh::Mesh (see vtk_unstructured.hpp). Cell connectivity is the
// mesh's cell_points(c): VTK node order for standard 3D shapes, counter-clockwise in 2D; general
// polyhedra list their points and, in the "faces" stream, [n_faces, (n_pts, ids...)...] with
// each face oriented outwards; "faceoffsets" is the end of each cell's record, -1 for the other
// cells.

#include "io/vtk_unstructured.hpp"

#include <cstdint>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/vtk_xml.hpp"

namespace frazil::io {

std::string vtu_content(const mesh::Mesh& m, const FieldSet& cell_data, const FieldSet& point_data,
                        const VtkOptions& options) {
  const Index nc = m.n_cells();
  const Index np = m.n_points();
  std::vector<double> xyz(3 * static_cast<std::size_t>(np));
  for (Index p = 0; p < np; ++p) {
    for (int d = 0; d < 3; ++d) xyz[3 * p + d] = m.points()[p][d];
  }
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets(static_cast<std::size_t>(nc));
  std::vector<std::uint8_t> types(static_cast<std::size_t>(nc));
  std::vector<std::int64_t> faces;
  std::vector<std::int64_t> face_offsets;
  bool any_polyhedron = false;
  for (Index c = 0; c < nc; ++c) {
    any_polyhedron = any_polyhedron || m.cell_type(c) == mesh::CellType::polyhedron;
  }
  if (any_polyhedron) face_offsets.assign(static_cast<std::size_t>(nc), -1);
  for (Index c = 0; c < nc; ++c) {
    for (Index p : m.cell_points(c)) connectivity.push_back(p);
    offsets[c] = static_cast<std::int64_t>(connectivity.size());
    types[c] = static_cast<std::uint8_t>(m.cell_type(c));
    if (m.cell_type(c) == mesh::CellType::polyhedron) {
      const auto cf = m.cell_faces(c);
      faces.push_back(static_cast<std::int64_t>(cf.size()));
      for (Index f : cf) {
        const auto fp = m.face_points(f);
        faces.push_back(static_cast<std::int64_t>(fp.size()));
        if (m.owner(f) == c) {
          for (Index p : fp) faces.push_back(p);
        } else {
          for (auto it = fp.rbegin(); it != fp.rend(); ++it) faces.push_back(*it);
        }
      }
      face_offsets[c] = static_cast<std::int64_t>(faces.size());
    }
  }

  detail::XmlDataWriter data(options.encoding);
  std::string xml;
  xml.reserve(1024 + (options.encoding == VtkEncoding::ascii ? 24 : 0) * xyz.size());
  xml += "<?xml version=\"1.0\"?>\n";
  xml +=
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  xml += "  <UnstructuredGrid>\n";
  xml += std::string("    <Piece NumberOfPoints=\"") + std::to_string(np) +
         std::string("\" NumberOfCells=\"") + std::to_string(nc) + "\">\n";
  xml += "      <Points>\n";
  data.array<double>(xml, 8, "Points", xyz, 3);
  xml += "      </Points>\n";
  xml += "      <Cells>\n";
  data.array<std::int64_t>(xml, 8, "connectivity", connectivity, 1);
  data.array<std::int64_t>(xml, 8, "offsets", offsets, 1);
  data.array<std::uint8_t>(xml, 8, "types", types, 1);
  if (any_polyhedron) {
    data.array<std::int64_t>(xml, 8, "faces", faces, 1);
    data.array<std::int64_t>(xml, 8, "faceoffsets", face_offsets, 1);
  }
  xml += "      </Cells>\n";
  if (!cell_data.empty()) {
    xml += "      <CellData>\n";
    data.fields(xml, 8, cell_data, static_cast<std::size_t>(nc), "cell");
    xml += "      </CellData>\n";
  }
  if (!point_data.empty()) {
    xml += "      <PointData>\n";
    data.fields(xml, 8, point_data, static_cast<std::size_t>(np), "point");
    xml += "      </PointData>\n";
  }
  xml += "    </Piece>\n";
  xml += "  </UnstructuredGrid>\n";
  xml += data.appended_block();
  xml += "</VTKFile>\n";
  return xml;
}

void write_vtu(const std::filesystem::path& path, const mesh::Mesh& mesh, const FieldSet& cell_data,
               const FieldSet& point_data, const VtkOptions& options) {
  write_file_atomically(path, vtu_content(mesh, cell_data, point_data, options));
}

}  // namespace frazil::io
