#include "fluid/gradient.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace frazil::fluid {

LeastSquaresGradient::LeastSquaresGradient(const mesh::Mesh& mesh,
                                           const std::vector<unsigned char>& dirichlet) {
  const Index nc = mesh.n_cells();
  const Index ni = mesh.n_internal_faces();
  // point -> cells
  std::vector<Index> pc_offset(static_cast<std::size_t>(mesh.n_points()) + 1, 0);
  for (Index c = 0; c < nc; ++c) {
    for (const Index q : mesh.cell_points(c)) ++pc_offset[static_cast<std::size_t>(q) + 1];
  }
  for (Index q = 0; q < mesh.n_points(); ++q) pc_offset[q + 1] += pc_offset[q];
  std::vector<Index> pc(static_cast<std::size_t>(pc_offset.back()));
  {
    std::vector<Index> fill(pc_offset.begin(), pc_offset.end() - 1);
    for (Index c = 0; c < nc; ++c) {
      for (const Index q : mesh.cell_points(c)) pc[static_cast<std::size_t>(fill[q]++)] = c;
    }
  }
  offset_.assign(1, 0);
  std::vector<Index> cells;
  std::vector<Vec3> r;
  for (Index c = 0; c < nc; ++c) {
    cells.clear();
    for (const Index q : mesh.cell_points(c)) {
      for (Index k = pc_offset[q]; k < pc_offset[q + 1]; ++k) {
        if (pc[k] != c) cells.push_back(pc[k]);
      }
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    const Vec3& xc = mesh.cell_centroid(c);
    const std::size_t first = source_.size();
    r.clear();
    for (const Index n : cells) {
      source_.push_back(n);
      r.push_back(mesh.cell_centroid(n) - xc);
    }
    for (const Index f : mesh.cell_faces(c)) {
      if (f < ni || dirichlet[static_cast<std::size_t>(f - ni)] == 0) continue;
      source_.push_back(-(f - ni) - 1);
      r.push_back(mesh.face_centroid(f) - xc);
    }
    Mat3 g = Mat3::Zero();
    for (const Vec3& rj : r) g += (rj * rj.transpose()) / rj.squaredNorm();
    if (mesh.dim() == 2) g(2, 2) = 1.0;
    Eigen::FullPivLU<Mat3> lu(g);
    if (lu.rank() < 3) {
      throw InputError("fluid gradient: least-squares stencil of cell " + std::to_string(c) +
                       " is degenerate (" + std::to_string(r.size()) + " points)");
    }
    const Mat3 ginv = lu.inverse();
    for (const Vec3& rj : r) coeff_.push_back(ginv * rj / rj.squaredNorm());
    offset_.push_back(static_cast<Index>(source_.size()));
    (void)first;
  }
}

void LeastSquaresGradient::apply(std::span<const Real> cell_values,
                                 std::span<const Real> boundary_values,
                                 std::span<Vec3> grad) const {
  const auto nc = static_cast<Index>(offset_.size()) - 1;
#pragma omp parallel for schedule(static) if (nc > 50000)
  for (Index c = 0; c < nc; ++c) {
    const Real phi = cell_values[c];
    Vec3 g = Vec3::Zero();
    for (Index k = offset_[c]; k < offset_[c + 1]; ++k) {
      const Index s = source_[k];
      const Real other =
          s >= 0 ? cell_values[s] : boundary_values[static_cast<std::size_t>(-s - 1)];
      g += coeff_[k] * (other - phi);
    }
    grad[c] = g;
  }
}

}  // namespace frazil::fluid
