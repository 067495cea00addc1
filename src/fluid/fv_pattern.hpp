#pragma once
// Sparsity pattern of the compact cell-centred operators (momentum and pressure correction):
// the diagonal plus one entry per internal face and side. Built once per mesh.

#include <vector>

#include "linalg/csr_matrix.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

struct FvPattern {
  linalg::CsrMatrix matrix;          // values zero
  std::vector<Index> owner_row;      // per internal face: position of (P, N)
  std::vector<Index> neighbour_row;  // per internal face: position of (N, P)
};

FvPattern build_fv_pattern(const mesh::Mesh& mesh);

}  // namespace frazil::fluid
