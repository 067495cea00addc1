#include "fluid/fv_pattern.hpp"

namespace frazil::fluid {

FvPattern build_fv_pattern(const mesh::Mesh& mesh) {
  const Index ni = mesh.n_internal_faces();
  std::vector<std::pair<Index, Index>> entries;
  entries.reserve(static_cast<std::size_t>(mesh.n_cells() + 2 * ni));
  for (Index c = 0; c < mesh.n_cells(); ++c) entries.emplace_back(c, c);
  for (Index f = 0; f < ni; ++f) {
    entries.emplace_back(mesh.owner(f), mesh.neighbour(f));
    entries.emplace_back(mesh.neighbour(f), mesh.owner(f));
  }
  FvPattern p;
  p.matrix = linalg::CsrMatrix::from_pattern(mesh.n_cells(), mesh.n_cells(), std::move(entries));
  p.owner_row.resize(static_cast<std::size_t>(ni));
  p.neighbour_row.resize(static_cast<std::size_t>(ni));
  for (Index f = 0; f < ni; ++f) {
    p.owner_row[f] = p.matrix.find(mesh.owner(f), mesh.neighbour(f));
    p.neighbour_row[f] = p.matrix.find(mesh.neighbour(f), mesh.owner(f));
  }
  return p;
}

}  // namespace frazil::fluid
