#include "mesh/zone_sides.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace frazil::mesh {

std::vector<Index> zone_sides(const Mesh& mesh, std::span<const Index> zone_faces) {
  const Index ni = mesh.n_internal_faces();
  std::vector<char> in_zone(static_cast<std::size_t>(ni), 0);
  for (const Index f : zone_faces) {
    if (f < 0 || f >= ni) {
      throw InputError("face zone: face " + std::to_string(f) +
                       " is not an internal face (0 <= f < " + std::to_string(ni) + ")");
    }
    in_zone[static_cast<std::size_t>(f)] = 1;
  }
  std::vector<Index> root(static_cast<std::size_t>(mesh.n_cells()));
  std::iota(root.begin(), root.end(), Index{0});
  auto find = [&](Index c) {
    while (root[c] != c) c = root[c] = root[root[c]];  // path halving
    return c;
  };
  for (Index f = 0; f < ni; ++f) {
    if (in_zone[static_cast<std::size_t>(f)] != 0) continue;
    const Index a = find(mesh.owner(f)), b = find(mesh.neighbour(f));
    // The smaller root wins, so each label is the smallest cell id of its component.
    if (a != b) root[std::max(a, b)] = std::min(a, b);
  }
  for (Index c = 0; c < mesh.n_cells(); ++c) root[c] = find(c);
  return root;
}

bool zone_separates(const Mesh& mesh, std::span<const Index> zone_faces,
                    std::span<const Index> side) {
  return std::all_of(zone_faces.begin(), zone_faces.end(),
                     [&](Index f) { return side[mesh.owner(f)] != side[mesh.neighbour(f)]; });
}

}  // namespace frazil::mesh
