#pragma once
// VTK XML PolyData (.vtp) output for particles (points with point data, one vertex cell each)
// for line sets such as the contact force network (line cells with cell data, e.g.
// "force") and for polygon sets such as the faces of a zone. Plain arrays in, so particles and
// coupling can write without depending on each other. Files are written atomically
// (io/atomic_file.hpp).

#include <filesystem>
#include <span>
#include <string>

#include "io/vtk_fields.hpp"

namespace frazil::io {

// Points (e.g. particle centres) with point data (e.g. radius, velocity, contact_force, state).
void write_vtp_points(const std::filesystem::path& path, std::span<const Vec3> positions,
                      const FieldSet& point_data = {}, const VtkOptions& options = {});
std::string vtp_points_content(std::span<const Vec3> positions, const FieldSet& point_data,
                               const VtkOptions& options);

// Line cells between points: line k joins points[endpoints[2k]] and points[endpoints[2k+1]].
// cell_data has one value per line, point_data one per point.
void write_vtp_lines(const std::filesystem::path& path, std::span<const Vec3> points,
                     std::span<const Index> endpoints, const FieldSet& cell_data = {},
                     const FieldSet& point_data = {}, const VtkOptions& options = {});
std::string vtp_lines_content(std::span<const Vec3> points, std::span<const Index> endpoints,
                              const FieldSet& cell_data, const FieldSet& point_data,
                              const VtkOptions& options);

// Polygon cells (e.g. the faces of a filter zone): polygon c has the points
// points[connectivity[k]] for k in [offsets[c - 1], offsets[c]) (offsets[-1] = 0; VTK's own
// layout), at least 3 each; cell_data has one value per polygon.
void write_vtp_polygons(const std::filesystem::path& path, std::span<const Vec3> points,
                        std::span<const Index> connectivity, std::span<const Index> offsets,
                        const FieldSet& cell_data = {}, const FieldSet& point_data = {},
                        const VtkOptions& options = {});
std::string vtp_polygons_content(std::span<const Vec3> points, std::span<const Index> connectivity,
                                 std::span<const Index> offsets, const FieldSet& cell_data,
                                 const FieldSet& point_data, const VtkOptions& options);

}  // namespace frazil::io
