#pragma once
// Solid fraction per cell from the particles (method.md §4.1), conservative:
//   sum_c alpha_c V_c = sum_p M_p  (M_p: disk area in 2D, ball volume in 3D; §4.2)
// to round-off, for alpha before the cap.
//
// Method "divided_volume" (default): each particle is sampled by n_q equal-weight quadrature
// points over its disk/ball (particle_measure.hpp); each point is located by the mesh point
// locator walking from the particle's host cell, and its weight goes to that cell. A point
// that falls outside the mesh (a particle touching a wall within the contact tolerance) gives
// its weight to the host cell, so nothing is lost. Method "centroid": all of M_p to the host
// cell (reference only: jumps by M_p/V_c when a particle crosses a face).
// Optional smoothing (smoothing.hpp) is applied to alpha and, through distribute(), to every
// quantity spread with the same weights, so force density and alpha stay consistent.
//
// The weights w_pc (fractions of particle p in cell c, summing to 1 per particle, CSR by
// particle) are kept for the drag reaction (§4.4). alpha is then capped at alpha_cap (2D 0.90,
// 3D 0.70 by default) for the closures, and the number of capped cells is reported (the
// caller logs a warning: never silent). Envelope measure throughout; porosity is the
// closures' and the reporting's business (§4.7).

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"

namespace frazil::coupling {

class DiffusionSmoother;

enum class DepositionMethod { divided_volume, centroid };
DepositionMethod deposition_method_from_name(std::string_view name);  // InputError if unknown

struct DepositionParams {
  DepositionMethod method = DepositionMethod::divided_volume;
  int quadrature_points = 32;    // per particle (divided_volume); 2D default 32, 3D use 64
  Real alpha_cap = 0;            // 0: 0.90 in 2D, 0.70 in 3D
  Real smoothing_bandwidth = 0;  // b [m] of the diffusion smoothing (0 = off); ~2-3 d
};

struct DepositionReport {
  Index capped_cells = 0;     // cells with alpha > alpha_cap this call
  Real max_alpha = 0;         // before the cap
  Real particle_measure = 0;  // sum_p M_p
  Real deposited = 0;         // sum_c alpha_c V_c (before the cap)
  Index outside_points = 0;   // quadrature points given to the host cell
};

class SolidFraction {
 public:
  // The mesh and locator must outlive this object.
  SolidFraction(const mesh::Mesh& mesh, const mesh::PointLocator& locator, DepositionParams params);
  ~SolidFraction();

  // Deposits particles (x, r); host[p] is the particle's cell (updated here if invalid or
  // stale). Throws RunError if a particle centre is outside the mesh.
  DepositionReport deposit(std::span<const Vec3> x, std::span<const Real> radius,
                           std::span<Index> host);

  const std::vector<Real>& alpha() const { return alpha_; }          // capped
  const std::vector<Real>& alpha_raw() const { return alpha_raw_; }  // conservative
  Real alpha_cap() const { return cap_; }
  int dim() const { return mesh_->dim(); }

  // Weights of particle p: cells and fractions (sum 1).
  std::span<const Index> cells_of(Index p) const {
    return {cell_.data() + offset_[p], static_cast<std::size_t>(offset_[p + 1] - offset_[p])};
  }
  std::span<const Real> weights_of(Index p) const {
    return {weight_.data() + offset_[p], static_cast<std::size_t>(offset_[p + 1] - offset_[p])};
  }
  Index n_particles() const { return static_cast<Index>(offset_.size()) - 1; }

  // out[c] = sum_p w_pc q[p] (an extensive quantity per cell, e.g. an impulse), smoothed like
  // alpha when smoothing is on. out is resized to n_cells.
  void distribute(std::span<const Vec3> q, std::vector<Vec3>& out) const;
  void distribute(std::span<const Real> q, std::vector<Real>& out) const;
  // Weighted mean of a cell field over particle p: sum_c w_pc f_c.
  Real average(Index p, std::span<const Real> f) const;

 private:
  const mesh::Mesh* mesh_;
  const mesh::PointLocator* locator_;
  DepositionParams params_;
  Real cap_ = 0;
  std::vector<Vec3> unit_q_;
  std::vector<Index> offset_{0}, cell_;
  std::vector<Real> weight_;
  std::vector<Real> alpha_, alpha_raw_;
  std::unique_ptr<DiffusionSmoother> smoother_;
};

}  // namespace frazil::coupling
