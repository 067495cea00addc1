// 3D box generator: [lo, hi] as nx x ny x nz hexahedra, or each hexahedron split into the six
// Kuhn (Freudenthal) tetrahedra around its main diagonal (0,0,0)-(1,1,1): one tetrahedron per
// ordering of the three axes. Every box face is then cut along the diagonal through its lowest
// corner, so neighbouring boxes share conforming triangles. Optional "filter" face zone of the
// internal faces on the grid plane nearest filter_x.
// Patches, in face order: inlet (x = lo.x), outlet (x = hi.x), walls (the four other sides).

#include <algorithm>
#include <array>
#include <string>

#include "core/error.hpp"
#include "mesh/cell_builder.hpp"
#include "mesh/generators/grid_lines.hpp"
#include "mesh/mesh.hpp"

namespace frazil::mesh {

Mesh make_box_3d(const BoxSpec& spec) {
  for (int d = 0; d < 3; ++d) {
    if (!(spec.hi[d] > spec.lo[d])) {
      throw InputError("box: hi must exceed lo in every direction (axis " + std::to_string(d) +
                       ": " + std::to_string(spec.lo[d]) + " .. " + std::to_string(spec.hi[d]) +
                       ")");
    }
  }
  if (spec.nx < 1 || spec.ny < 1 || spec.nz < 1) {
    throw InputError("box: nx, ny and nz must be >= 1");
  }
  const Index nx = spec.nx, ny = spec.ny, nz = spec.nz;
  Index filter_i = kInvalidIndex;
  if (spec.filter_x) {
    filter_i = detail::snap_to_interior_line(*spec.filter_x, spec.lo.x(), spec.hi.x(), nx,
                                             "box: filter_x");
  }
  const auto xs = detail::graded_line(spec.lo.x(), spec.hi.x(), nx, 1.0);
  const auto ys = detail::graded_line(spec.lo.y(), spec.hi.y(), ny, 1.0);
  const auto zs = detail::graded_line(spec.lo.z(), spec.hi.z(), nz, 1.0);
  const Index sx = nx + 1, sxy = (nx + 1) * (ny + 1);
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(sxy) * (nz + 1));
  for (Index k = 0; k <= nz; ++k) {
    for (Index j = 0; j <= ny; ++j) {
      for (Index i = 0; i <= nx; ++i) points.emplace_back(xs[i], ys[j], zs[k]);
    }
  }
  auto id = [sx, sxy](Index i, Index j, Index k) { return i + sx * j + sxy * k; };

  // Kuhn tetrahedra as corner bit patterns (bit 0: +x, bit 1: +y, bit 2: +z), oriented so the
  // (0,1,2) right-hand normal points towards corner 3 (VTK order).
  std::vector<std::array<int, 4>> kuhn;
  {
    std::array<int, 3> axes = {0, 1, 2};
    do {
      std::array<int, 4> t{};
      int corner = 0;
      t[0] = corner;
      for (int s = 0; s < 3; ++s) t[s + 1] = corner |= 1 << axes[s];
      auto pos = [](int b) { return Vec3(b & 1, (b >> 1) & 1, (b >> 2) & 1); };
      const Vec3 p0 = pos(t[0]);
      const Real v = (pos(t[1]) - p0).cross(pos(t[2]) - p0).dot(pos(t[3]) - p0);
      if (v < 0) std::swap(t[1], t[2]);
      kuhn.push_back(t);
    } while (std::next_permutation(axes.begin(), axes.end()));
  }

  CellList cells;
  cells.type.reserve(static_cast<std::size_t>(nx) * ny * nz * (spec.tetrahedra ? 6 : 1));
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        if (spec.tetrahedra) {
          auto corner = [&](int b) { return id(i + (b & 1), j + ((b >> 1) & 1), k + (b >> 2)); };
          for (const auto& t : kuhn) {
            cells.add(CellType::tetra, {corner(t[0]), corner(t[1]), corner(t[2]), corner(t[3])});
          }
        } else {
          cells.add(CellType::hexahedron, {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
                                           id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1),
                                           id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
        }
      }
    }
  }
  std::vector<Patch> patches = {
      {"inlet", PatchKind::inlet, ParticleInteraction::escape, 0, 0},
      {"outlet", PatchKind::outlet, ParticleInteraction::escape, 0, 0},
      {"walls", PatchKind::wall, ParticleInteraction::block, 0, 0},
  };
  auto all_i = [sx](std::span<const Index> fp, Index i) {
    return std::all_of(fp.begin(), fp.end(), [&](Index p) { return p % sx == i; });
  };
  auto boundary = [&all_i, nx](std::span<const Index> fp) -> Index {
    if (all_i(fp, 0)) return 0;
    if (all_i(fp, nx)) return 1;
    return 2;  // every other boundary face lies on y = lo/hi or z = lo/hi
  };
  std::vector<FaceZone> zones;
  ZoneClassifier zone;
  if (spec.filter_x) {
    zones.push_back({"filter", "filter", {}});
    zone = [&all_i, filter_i](std::span<const Index> fp) -> Index {
      return all_i(fp, filter_i) ? 0 : kInvalidIndex;
    };
  }
  return build_mesh_from_cells(3, std::move(points), cells, std::move(patches), boundary,
                               std::move(zones), zone);
}

}  // namespace frazil::mesh
