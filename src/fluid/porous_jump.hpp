#pragma once
// Porous jump face zone: a thin permeable medium (the filter cloth's own resistance) on a set of
// internal faces, across which the pressure jumps by the Darcy law with an
// optional inertial (Forchheimer) part, as in Fluent's porous-jump condition:
//
//   J_f = p_owner side - p_neighbour side = R_f(u_n) u_n,
//   R_f(u_n) = mu t / K + 1/2 C2 rho t |u_n|,   u_n = F_f / (rho |S_f|)
//
// (t medium thickness [m], K permeability [m^2], C2 inertial resistance [1/m], mu the fluid's
// viscosity FluidParams::viscosity; u_n > 0 from owner to neighbour). The velocity is continuous
// across the zone: only the pressure jumps, so the zone faces stay ordinary faces for the
// momentum equation, and two places of the pressure-velocity coupling change:
//
// 1. Momentum interpolation (method.md §2.3). The face momentum balance drives u_f with the
//    *continuous* part of the pressure difference, (p_N - p_P) + J_f. With rhie_chow.hpp's
//    prediction F^RC (which uses the raw p_N - p_P) this gives
//      F_f = F^RC_f - rho D_f c_f J_f,   c_f = |S|^2/(d.S),
//    and with J_f = R_f F_f/(rho |S_f|) for Darcy,
//      F_f = F^RC_f / (1 + D_f c_f R_f / |S_f|),
//    the p' coefficient likewise: F'_f = -a_f (p'_N - p'_P + J'_f) gives
//      a_f -> a_f / (1 + a_f R_f / (rho |S_f|))     (SIMPLE and SIMPLEC a_f alike).
//    The inertial part is linearised by Newton about the previous iterate u0:
//    J ~ J(u0) + R_t (u - u0), R_t = mu t/K + C2 rho t |u0|, i.e. R_f -> R_t above and
//    F^RC_f -> F^RC_f + rho D_f c_f b |u0| u0 (b = C2 rho t/2). Newton, because a Picard (secant)
//    R_f diverges in the plug-flow test (docs/validation/fluid.md, "Porous jump face zone").
//    D_f = V_f/a~_f carries the relaxation and the time step as in rhie_chow.hpp, and
//    D_f/(1 + D_f c_f R_f/|S|) = 1/(a~_f/V_f + c_f R_f/|S|): the converged flux is free of
//    alpha_u and dt as before (R_f adds a face "sink" next to a~_f/V_f). For R_f -> 0 the
//    prediction is unchanged; for R_f -> inf the face flux is the Darcy flux of the medium,
//    (p_P - p_N)/R_f |S_f|, whatever the momentum imbalance.
//    Applied to the FaceFluxPrediction after predict_face_fluxes returns (order 1: F_f is one
//    flux per face; the MLS Gauss-point fluxes of order >= 2 are not modified, so
//    FluidSolver::set_porous_jump refuses fluid.order >= 2 with an InputError).
//
// 2. Cell pressure gradients. The least-squares gradient (gradient.hpp) of a cell next to the
//    zone has stencil cells on the other side; with the raw values it sees the jump as a
//    gradient ~ J/h (a spurious force on the cells next to the medium, and a wrong u_P).
//    The gradient is linear in the stencil values, so the fix is a correction added after the
//    plain operator: every stencil entry j of cell c across the zone carries p_j + J (c on the
//    upstream side) or p_j - J (downstream):  grad_c += coeff_cj (+-J(x_j)). J(x_j) is the jump
//    at the foot of x_j on the zone, by a weighted linear least-squares fit of the nearby zone
//    faces' jumps in the zone's tangent plane: exact for p linear on each side with a jump
//    linear along the zone, as the gradient is for linear fields. (The nearest face's jump alone
//    leaves an O(dJ/dy) gradient error, ~ R: docs/validation/fluid.md, "Porous jump face zone".)
//    Which side a cell is on comes from the connected components of the cell graph without the zone
//    faces, so the zone must separate the domain (a filter spanning the channel; an InputError
//    names a zone face whose two cells are connected around it). J is the jump the field p actually
//    holds, a state of the solver (FluidSolver::jump_), not J(F) of the current flux: the corrected
//    flux makes p + p' jump by J_lin(F) (linearised_jumps), so p' jumps by J_lin - J, grad p' gets
//    that correction (u = HbyA - V/a~ (grad p + grad p') sees J_lin), and p + alpha_p p' holds J +
//    alpha_p (J_lin - J). Using J(F) for grad p while p lags by (1 - alpha_p) would leave a
//    step of that size in the corrected field: spurious gradients next to the zone and, with the
//    inertial part, divergence. The non-orthogonal deferred term inside the p' solve
//    (pressure_corrector.cpp) takes grad p' with the same correction, from the flux of that
//    corrector pass (PressureInputs::complete_gradient): with the plain grad p', the plug flow
//    through a Darcy jump on split triangles diverges (docs/validation/fluid.md, "Porous jump
//    face zone").
//
// Several zones: one PorousJump holds every zone's faces (zone after zone, disjoint), each face
// with the index of its zone's parameters, which may change during a run (set_params: a valve,
// valve.hpp). The sides are those of the union of the zones, so it is the union that must
// separate the domain: a filter and a by-pass valve in parallel branches separate it only
// together. A jump J(x_j) is fitted from the faces of one zone only (the nearest candidate's),
// since J is discontinuous where two zones meet.
//
// Verification: tests/verification/fluid/test_porous_jump.cpp (plug flow on quads and
// triangles: dp = R U and with the inertial part, flat pressure on both sides; Poiseuille
// channel: far-field parabola and dp = the Poiseuille drop + R U in the high-resistance limit),
// tests/verification/fluid/test_porous_jump_zones.cpp (two zones in series: dp = R1 U + R2 U
// (+ the Poiseuille drop); two half zones in parallel).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "fluid/fv_geometry.hpp"
#include "fluid/gradient.hpp"
#include "fluid/rhie_chow.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

struct PorousJumpParams {
  Real permeability = 0.0;         // K [m^2], finite > 0
  Real thickness = 0.0;            // t [m], finite > 0
  Real inertial_resistance = 0.0;  // C2 [1/m], finite >= 0 (0: Darcy only)
  // A preload J_0 [Pa], finite >= 0, added as J_0 u_n / sqrt(u_n^2 + u_s^2): a relief valve's
  // spring, which holds the open valve's pressure difference near J_0 whatever the flow
  // (valve.hpp); u_s [m/s] > 0 when J_0 > 0 smooths the sign of u_n for the Newton linearisation.
  Real preload = 0.0;
  Real preload_speed = 0.0;
};

// Throws InputError naming `key_prefix` + the member and its allowed range.
void validate(const PorousJumpParams& params, const char* key_prefix = "porous_jump.");

// One zone of a PorousJump: its name (the mesh's face zone; messages and look-ups), its
// internal faces and its parameters.
struct PorousJumpZone {
  std::string name;
  std::vector<Index> faces;
  PorousJumpParams params;
};

class PorousJump {
 public:
  // zones: non-empty, each with faces that are internal, non-empty, listed once and in no other
  // zone. Throws InputError naming the zone on bad faces or params, or when the zones together
  // do not separate the domain into sides.
  PorousJump(const mesh::Mesh& mesh, std::vector<PorousJumpZone> zones, Real viscosity,
             Real density);
  // One unnamed zone.
  PorousJump(const mesh::Mesh& mesh, std::span<const Index> faces, const PorousJumpParams& params,
             Real viscosity, Real density);

  // Every zone's faces, zone after zone: the slots of jumps(), linearised_jumps() and
  // add_to_gradient(). Zone k holds the slots [zone_begin(k), zone_begin(k + 1)).
  const std::vector<Index>& faces() const { return faces_; }
  std::size_t n_zones() const { return names_.size(); }
  Index zone_begin(std::size_t zone) const { return zone_begin_[zone]; }
  const std::string& zone_name(std::size_t zone) const { return names_[zone]; }
  std::optional<std::size_t> find_zone(std::string_view name) const;
  std::vector<PorousJumpZone> zones() const;
  const PorousJumpParams& params(std::size_t zone = 0) const { return params_[zone]; }
  // New parameters for a zone from the next prediction on (validated; throws InputError).
  void set_params(std::size_t zone, const PorousJumpParams& params);

  // R(u_n) = mu t/K + 1/2 C2 rho t |u_n| [Pa s/m] and J(u_n) = R(u_n) u_n [Pa] of a zone.
  Real resistance(std::size_t zone, Real u_n) const;
  Real jump(std::size_t zone, Real u_n) const {
    return resistance(zone, u_n) * u_n + preload_jump(zone, u_n);
  }
  // Jumps J_f of the zone faces (in faces() order) for a face mass flux field.
  void jumps(std::span<const Real> flux, std::vector<Real>& out) const;
  // The Newton linearisation about `flux0` that apply_to_prediction uses, at `flux`:
  // J(u0) + R_t(u0) (u - u0), R_t = dJ/du = mu t/K + C2 rho t |u0|. It is the jump the corrected
  // flux implies for p + p' (= J(u) at convergence, = J(u) exactly in the Darcy case).
  void linearised_jumps(std::span<const Real> flux0, std::span<const Real> flux,
                        std::vector<Real>& out) const;

  // Step 1 above: R_f from `flux` (the previous iterate), pred.flux and pred.p_coeff divided.
  void apply_to_prediction(const FvGeometry& geom, std::span<const Real> flux,
                           FaceFluxPrediction& pred) const;

  // Step 2 above: the stencil entries of `op` that cross the zone (call again whenever the
  // operator is rebuilt); then grad[c] += theta coeff (+-J) for jumps in faces() order, theta the
  // operator's entry factor (1 unless it carries sink-jump factors, sink_consistent_gradient.hpp).
  void bind_gradient(const LeastSquaresGradient& op);
  void add_to_gradient(std::span<const Real> jumps, std::span<Vec3> grad) const;

 private:
  struct Crossing {
    Index cell;
    Index entry;       // the stencil entry of op (its coefficient and factor theta)
    Index begin, end;  // J(x_k) (signed for this cell's side) = sum weight_[q] J[slot_[q]]
    bool alternate;    // an entry of the cell's alternate (one-ring) fit (gradient.hpp)
  };
  void fit_jump_at(const Vec3& x, const std::vector<Index>& candidates, Index side_of_cell);
  void keep_nearest_zone(const Vec3& x, std::vector<Index>& candidates) const;

  // The zone's name in messages ("porous jump zone 'name'").
  std::string label(std::size_t zone) const;
  // 1/2 C2 rho t of a zone [Pa s^2/m^2].
  Real inertial_factor(std::size_t zone) const;
  // J_0 u / sqrt(u^2 + u_s^2) and its slope d/du [Pa s/m] (0 without a preload).
  Real preload_jump(std::size_t zone, Real u_n) const;
  Real preload_slope(std::size_t zone, Real u_n) const;
  // Newton about u0: J(u) ~ J(u0) + R_t (u - u0) = c0 + R_t u; returns R_t, sets c0.
  Real linearise(std::size_t zone, Real u0, Real& c0) const;

  const mesh::Mesh* mesh_;
  std::vector<Index> faces_;
  std::vector<Index> zone_of_;      // the zone of each slot
  std::vector<Index> zone_begin_;   // n_zones + 1 slot offsets
  std::vector<std::string> names_;  // per zone
  std::vector<PorousJumpParams> params_;
  Real viscosity_, density_;
  std::vector<Index> side_;  // connected component of each cell without the zone faces
  std::vector<Crossing> crossings_;
  const LeastSquaresGradient* op_ = nullptr;  // the bound operator
  std::vector<Index> slot_;
  std::vector<Real> weight_;
};

}  // namespace frazil::fluid
