// 2D channel generator: [0, L] x [0, H] as nx x ny quads (or each quad split into two
// counter-clockwise triangles along its (i,j)-(i+1,j+1) diagonal), optional geometric grading in
// y, and an optional "filter" face zone of the internal edges on the grid line nearest filter_x.
// Patches, in face order: inlet (x = 0), outlet (x = L), bottom (y = 0), top (y = H).

#include <string>

#include "core/error.hpp"
#include "mesh/cell_builder.hpp"
#include "mesh/generators/grid_lines.hpp"
#include "mesh/mesh.hpp"

namespace frazil::mesh {

Mesh make_channel_2d(const ChannelSpec& spec) {
  if (!(spec.length > 0.0) || !(spec.height > 0.0)) {
    throw InputError("channel: length and height must be > 0, got " + std::to_string(spec.length) +
                     " and " + std::to_string(spec.height));
  }
  if (spec.nx < 1 || spec.ny < 1) {
    throw InputError("channel: nx and ny must be >= 1, got " + std::to_string(spec.nx) + " and " +
                     std::to_string(spec.ny));
  }
  if (!(spec.grading_y > 0.0)) {
    throw InputError("channel: grading_y must be > 0, got " + std::to_string(spec.grading_y));
  }
  const Index nx = spec.nx;
  const Index ny = spec.ny;
  Index filter_i = kInvalidIndex;
  if (spec.filter_x) {
    filter_i =
        detail::snap_to_interior_line(*spec.filter_x, 0.0, spec.length, nx, "channel: filter_x");
  }
  const std::vector<Real> xs = detail::graded_line(0.0, spec.length, nx, 1.0);
  const std::vector<Real> ys = detail::graded_line(0.0, spec.height, ny, spec.grading_y);
  const Index row = nx + 1;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(row) * (ny + 1));
  for (Index j = 0; j <= ny; ++j) {
    for (Index i = 0; i <= nx; ++i) points.emplace_back(xs[i], ys[j], 0.0);
  }
  auto id = [row](Index i, Index j) { return i + row * j; };
  CellList cells;
  cells.type.reserve(static_cast<std::size_t>(nx) * ny * (spec.triangles ? 2 : 1));
  for (Index j = 0; j < ny; ++j) {
    for (Index i = 0; i < nx; ++i) {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (spec.triangles) {
        cells.add(CellType::triangle, {a, b, c});
        cells.add(CellType::triangle, {a, c, d});
      } else {
        cells.add(CellType::quad, {a, b, c, d});
      }
    }
  }
  std::vector<Patch> patches = {
      {"inlet", PatchKind::inlet, ParticleInteraction::escape, 0, 0},
      {"outlet", PatchKind::outlet, ParticleInteraction::escape, 0, 0},
      {"bottom", PatchKind::wall, ParticleInteraction::block, 0, 0},
      {"top", PatchKind::wall, ParticleInteraction::block, 0, 0},
  };
  auto boundary = [row, nx, ny](std::span<const Index> fp) -> Index {
    const Index i0 = fp[0] % row, j0 = fp[0] / row, i1 = fp[1] % row, j1 = fp[1] / row;
    if (i0 == 0 && i1 == 0) return 0;
    if (i0 == nx && i1 == nx) return 1;
    if (j0 == 0 && j1 == 0) return 2;
    if (j0 == ny && j1 == ny) return 3;
    return kInvalidIndex;
  };
  std::vector<FaceZone> zones;
  ZoneClassifier zone;
  if (spec.filter_x) {
    zones.push_back({"filter", "filter", {}});
    zone = [row, filter_i](std::span<const Index> fp) -> Index {
      return fp[0] % row == filter_i && fp[1] % row == filter_i ? 0 : kInvalidIndex;
    };
  }
  return build_mesh_from_cells(2, std::move(points), cells, std::move(patches), boundary,
                               std::move(zones), zone);
}

}  // namespace frazil::mesh
