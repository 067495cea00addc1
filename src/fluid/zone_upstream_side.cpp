// The upstream side of porous jump zone faces (zone_upstream_side.hpp): breadth-first over the
// sides that the zones' faces join.
#include "fluid/zone_upstream_side.hpp"

#include <deque>
#include <string>

#include "core/error.hpp"
#include "mesh/zone_sides.hpp"

namespace frazil::fluid {

std::vector<int> upstream_signs(const mesh::Mesh& mesh, std::span<const Index> all_zone_faces,
                                const mesh::Patch& upstream_patch, std::span<const Index> faces) {
  const std::vector<Index> side = mesh::zone_sides(mesh, all_zone_faces);
  const auto n = static_cast<std::size_t>(mesh.n_cells());
  // Neighbouring sides through the zones' faces (labels are cell ids: one list per cell id).
  std::vector<std::vector<Index>> next(n);
  for (const Index f : all_zone_faces) {
    const Index a = side[mesh.owner(f)], b = side[mesh.neighbour(f)];
    if (a == b) continue;
    next[a].push_back(b);
    next[b].push_back(a);
  }
  std::vector<Index> depth(n, -1);
  std::deque<Index> queue;
  for (Index f = upstream_patch.start; f < upstream_patch.start + upstream_patch.size; ++f) {
    const Index s = side[mesh.owner(f)];
    if (depth[s] < 0) {
      depth[s] = 0;
      queue.push_back(s);
    }
  }
  while (!queue.empty()) {
    const Index s = queue.front();
    queue.pop_front();
    for (const Index t : next[s]) {
      if (depth[t] >= 0) continue;
      depth[t] = depth[s] + 1;
      queue.push_back(t);
    }
  }
  std::vector<int> sign;
  sign.reserve(faces.size());
  for (const Index f : faces) {
    const Index a = side[mesh.owner(f)], b = side[mesh.neighbour(f)];
    const std::string where = "zone face " + std::to_string(f) + " (cells " +
                              std::to_string(mesh.owner(f)) + " and " +
                              std::to_string(mesh.neighbour(f)) + ")";
    if (a == b) {
      throw InputError(where +
                       ": its cells are connected around the porous jump zones, so it "
                       "has no upstream side");
    }
    if (depth[a] < 0 && depth[b] < 0) {
      throw InputError(where + ": neither side is reached from patch '" + upstream_patch.name +
                       "'");
    }
    const Index da = depth[a] < 0 ? depth[b] + 1 : depth[a];
    const Index db = depth[b] < 0 ? depth[a] + 1 : depth[b];
    if (da == db) {
      throw InputError(where + ": both sides are " + std::to_string(da) + " zones from patch '" +
                       upstream_patch.name + "', so neither is upstream (a loop of zones)");
    }
    sign.push_back(da < db ? 1 : -1);
  }
  return sign;
}

}  // namespace frazil::fluid
