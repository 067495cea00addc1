#pragma once
// Diffusion smoothing of deposited fields (method.md §4.1 option 3; Sun & Xiao 2015,
// Capecelatro & Desjardins 2013): one implicit step of d(a)/d(tau) = div(D grad a) with
// D tau = b^2/4, equivalent to a Gaussian kernel of bandwidth b:
//   V_c a'_c + sum_f T_f (a'_c - a'_n) = V_c a_c,   T_f = (b^2/4) |S_f| / |x_n - x_c|
// over internal faces; zero flux on every boundary face and across the filter face zone
// (faces of zones with role "filter"), so the deposit's solid fraction does not leak through
// the ideal filter. The matrix is symmetric positive definite with column sums V_c, so
// sum_c V_c a'_c = sum_c V_c a_c (conservative to round-off: direct LDL^T factorisation,
// computed once per mesh).

#include <memory>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace frazil::coupling {

class DiffusionSmoother {
 public:
  DiffusionSmoother(const mesh::Mesh& mesh, Real bandwidth);
  ~DiffusionSmoother();
  // Intensive field a (per unit volume), in place.
  void smooth(std::vector<Real>& a) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const mesh::Mesh* mesh_;
};

}  // namespace frazil::coupling
