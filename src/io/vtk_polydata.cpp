// .vtp writers (see vtk_polydata.hpp): <Verts> with one vertex per point for point sets,
// <Lines> with two-point cells for line sets, <Polys> for polygon sets.

#include "io/vtk_polydata.hpp"

#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/vtk_xml.hpp"

namespace frazil::io {

namespace {

enum class Topology { verts, lines, polys };

std::string polydata(std::span<const Vec3> points, Topology topology,
                     std::span<const Index> endpoints, const FieldSet& cell_data,
                     const FieldSet& point_data, const VtkOptions& options,
                     std::span<const Index> polygon_offsets = {}) {
  const std::size_t np = points.size();
  std::vector<double> xyz(3 * np);
  for (std::size_t p = 0; p < np; ++p) {
    for (int d = 0; d < 3; ++d) xyz[3 * p + d] = points[p][d];
  }
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  if (topology == Topology::verts) {
    connectivity.resize(np);
    offsets.resize(np);
    for (std::size_t p = 0; p < np; ++p) {
      connectivity[p] = static_cast<std::int64_t>(p);
      offsets[p] = static_cast<std::int64_t>(p + 1);
    }
  } else if (topology == Topology::polys) {
    connectivity.assign(endpoints.begin(), endpoints.end());
    Index previous = 0;
    for (const Index end : polygon_offsets) {
      if (end < previous + 3 || static_cast<std::size_t>(end) > endpoints.size()) {
        throw RunError("VTK output: polygon offsets must grow by 3 or more up to " +
                       std::to_string(endpoints.size()) + ", got " + std::to_string(end) +
                       " after " + std::to_string(previous));
      }
      previous = end;
      offsets.push_back(end);
    }
    if (static_cast<std::size_t>(previous) != endpoints.size()) {
      throw RunError("VTK output: polygon offsets end at " + std::to_string(previous) +
                     ", not at " + std::to_string(endpoints.size()));
    }
  } else {
    if (endpoints.size() % 2 != 0) {
      throw RunError(std::string("VTK output: line endpoints must come in pairs, got ") +
                     std::to_string(endpoints.size()) + " indices");
    }
    connectivity.assign(endpoints.begin(), endpoints.end());
    for (Index p : endpoints) {
      if (p < 0 || static_cast<std::size_t>(p) >= np) {
        throw RunError(std::string("VTK output: line endpoint ") + std::to_string(p) +
                       std::string(" outside [0, ") + std::to_string(np) + ")");
      }
    }
    offsets.resize(endpoints.size() / 2);
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      offsets[k] = static_cast<std::int64_t>(2 * k + 2);
    }
  }
  for (const std::int64_t p : connectivity) {
    if (p < 0 || static_cast<std::size_t>(p) >= np) {
      throw RunError("VTK output: cell point " + std::to_string(p) + " outside [0, " +
                     std::to_string(np) + ")");
    }
  }
  const std::size_t n_cells = offsets.size();
  const char* section = topology == Topology::verts   ? "Verts"
                        : topology == Topology::lines ? "Lines"
                                                      : "Polys";

  detail::XmlDataWriter data(options.encoding);
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml +=
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  xml += "  <PolyData>\n";
  xml += std::string("    <Piece NumberOfPoints=\"") + std::to_string(np) +
         std::string("\" NumberOfVerts=\"") +
         std::to_string(topology == Topology::verts ? n_cells : 0) +
         std::string("\" NumberOfLines=\"") +
         std::to_string(topology == Topology::lines ? n_cells : 0) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::to_string(topology == Topology::polys ? n_cells : 0) + "\">\n";
  xml += "      <Points>\n";
  data.array<double>(xml, 8, "Points", xyz, 3);
  xml += "      </Points>\n";
  xml += std::string("      <") + section + ">\n";
  data.array<std::int64_t>(xml, 8, "connectivity", connectivity, 1);
  data.array<std::int64_t>(xml, 8, "offsets", offsets, 1);
  xml += std::string("      </") + section + ">\n";
  if (!point_data.empty()) {
    xml += "      <PointData>\n";
    data.fields(xml, 8, point_data, np, "point");
    xml += "      </PointData>\n";
  }
  if (!cell_data.empty()) {
    xml += "      <CellData>\n";
    data.fields(xml, 8, cell_data, n_cells, "cell");
    xml += "      </CellData>\n";
  }
  xml += "    </Piece>\n";
  xml += "  </PolyData>\n";
  xml += data.appended_block();
  xml += "</VTKFile>\n";
  return xml;
}

}  // namespace

std::string vtp_points_content(std::span<const Vec3> positions, const FieldSet& point_data,
                               const VtkOptions& options) {
  return polydata(positions, Topology::verts, {}, {}, point_data, options);
}

void write_vtp_points(const std::filesystem::path& path, std::span<const Vec3> positions,
                      const FieldSet& point_data, const VtkOptions& options) {
  write_file_atomically(path, vtp_points_content(positions, point_data, options));
}

std::string vtp_lines_content(std::span<const Vec3> points, std::span<const Index> endpoints,
                              const FieldSet& cell_data, const FieldSet& point_data,
                              const VtkOptions& options) {
  return polydata(points, Topology::lines, endpoints, cell_data, point_data, options);
}

void write_vtp_lines(const std::filesystem::path& path, std::span<const Vec3> points,
                     std::span<const Index> endpoints, const FieldSet& cell_data,
                     const FieldSet& point_data, const VtkOptions& options) {
  write_file_atomically(path, vtp_lines_content(points, endpoints, cell_data, point_data, options));
}

std::string vtp_polygons_content(std::span<const Vec3> points, std::span<const Index> connectivity,
                                 std::span<const Index> offsets, const FieldSet& cell_data,
                                 const FieldSet& point_data, const VtkOptions& options) {
  return polydata(points, Topology::polys, connectivity, cell_data, point_data, options, offsets);
}

void write_vtp_polygons(const std::filesystem::path& path, std::span<const Vec3> points,
                        std::span<const Index> connectivity, std::span<const Index> offsets,
                        const FieldSet& cell_data, const FieldSet& point_data,
                        const VtkOptions& options) {
  write_file_atomically(
      path, vtp_polygons_content(points, connectivity, offsets, cell_data, point_data, options));
}

}  // namespace frazil::io
