#pragma once
// Boundary conditions of the fluid solver per mesh patch (method.md §2.6).
//
//   velocity_inlet   u = u_b(x, t) (uniform, parabolic or any profile); p zero-gradient;
//                    fixed mass flux rho u_b . S
//   pressure_outlet  u zero-gradient; p = p_b; flux from momentum interpolation; p' = 0
//   pressure_inlet   fixed static pressure (fixed pressure drop: p_b = p_out + dp); as outlet
//   total_pressure_inlet
//                    fixed total pressure p0 (a reservoir): p_b = p0 - 1/2 rho |u_b|^2 for inflow,
//                    p_b = p0 for outflow; otherwise as outlet (total_pressure_inlet.hpp)
//   wall             u = u_wall (0: no-slip, else moving wall); p zero-gradient; flux 0
//   symmetry         u.n = 0, d(u_t)/dn = 0; p zero-gradient; flux 0
//
// BoundaryConditions holds one PatchBc per mesh patch (same order as mesh.patches()); the
// defaults come from the patch kinds (inlet -> velocity inlet at rest until set, outlet ->
// pressure outlet p = 0, wall -> no-slip, symmetry -> symmetry). BoundaryFaceData is the per
// boundary face evaluation of those conditions, refreshed at each time level.

#include <functional>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

enum class BcType {
  velocity_inlet,
  pressure_outlet,
  pressure_inlet,
  total_pressure_inlet,
  wall,
  symmetry
};

// u_b(x, t) [m/s].
using VelocityProfile = std::function<Vec3(const Vec3& x, Real t)>;
// p_b(x, t) [Pa].
using PressureProfile = std::function<Real(const Vec3& x, Real t)>;

struct PatchBc {
  BcType type = BcType::wall;
  VelocityProfile velocity;  // velocity_inlet; wall: optional (moving wall), empty = no-slip
  Real pressure = 0.0;       // pressure_outlet / pressure_inlet: p_b; total_pressure_inlet: p0 [Pa]
  PressureProfile pressure_profile;  // if set, replaces `pressure` (varies in space or time)

  static PatchBc velocity_inlet(VelocityProfile profile);
  static PatchBc uniform_inlet(const Vec3& velocity);
  static PatchBc pressure_outlet(Real p = 0.0);
  static PatchBc pressure_inlet(Real p);
  // Total pressure p0 [Pa]: the static pressure follows the face velocity, p_b = p0 - q_b
  // (total_pressure_inlet.hpp), updated by the solver once per SIMPLE iteration / PISO corrector.
  static PatchBc total_pressure_inlet(Real p0);
  // The same with p_b(x, t) (total_pressure_inlet: p0(x, t)) evaluated at each face centroid
  // and time level.
  static PatchBc pressure_outlet(PressureProfile p);
  static PatchBc pressure_inlet(PressureProfile p);
  static PatchBc total_pressure_inlet(PressureProfile p0);
  static PatchBc no_slip_wall();
  static PatchBc moving_wall(const Vec3& wall_velocity);
  static PatchBc symmetry();
};

// Parabolic inlet profile on a planar rectangular (3D) or straight (2D) patch with mean normal
// speed `mean_speed` into the domain: 2D u = 6 U s (1 - s), 3D u = 36 U s (1 - s) t (1 - t),
// s, t in [0, 1] across the patch's bounding box. Throws InputError if the patch is unknown.
// Kept for its callers: it needs an axis-aligned patch, and its 3D product is not the flow of
// any duct. fully_developed_inlet (inlet_profiles.hpp) is the general one: any orientation, the
// exact laminar profiles of a disk and a rectangle, and this function itself on 2D patches
// parallel to an axis.
PatchBc parabolic_inlet(const mesh::Mesh& mesh, std::string_view patch, Real mean_speed);

class BoundaryConditions {
 public:
  explicit BoundaryConditions(const mesh::Mesh& mesh);  // defaults from the patch kinds
  // Throws InputError for an unknown patch name (listing the valid ones).
  void set(std::string_view patch, PatchBc bc);
  const PatchBc& of_patch(Index patch) const { return by_patch_[static_cast<std::size_t>(patch)]; }
  Index n_patches() const { return static_cast<Index>(by_patch_.size()); }
  Index patch_index(std::string_view patch) const;  // throws InputError if unknown
  // True when no patch fixes the pressure (closed domain: p is defined up to a constant).
  bool pressure_is_floating() const;

 private:
  const mesh::Mesh* mesh_;
  std::vector<PatchBc> by_patch_;
};

// Velocity boundary condition of one face as the discretisation sees it.
enum class FaceVelocityBc : unsigned char { dirichlet, zero_gradient, symmetry };

// Per boundary face (index fb = f - n_internal_faces) evaluation of the conditions.
struct BoundaryFaceData {
  std::vector<FaceVelocityBc> velocity_kind;
  std::vector<unsigned char> pressure_fixed;  // 1 where p is Dirichlet
  std::vector<Vec3> velocity;                 // Dirichlet value (updated for symmetry faces)
  std::vector<Real> pressure;                 // Dirichlet value where pressure_fixed
  // Total-pressure inlet faces: 1 there, with their total pressure p0; `pressure` holds p0 as
  // evaluated, and the solver replaces it by the static p0 - q_b (total_pressure_inlet.hpp).
  std::vector<unsigned char> total_pressure_face;
  std::vector<Real> total_pressure;
};

BoundaryFaceData evaluate_boundary(const mesh::Mesh& mesh, const BoundaryConditions& bcs, Real t);

// The speed the boundary conditions impose or allow: the largest Dirichlet velocity and
// sqrt(2 dp / rho), dp the spread of the fixed static and total pressures. 0 when nothing drives
// the flow from the boundary (walls at rest only).
Real boundary_velocity_scale(const BoundaryFaceData& boundary, Real density);

// A closed domain (no face with a fixed pressure) admits an incompressible flow only if the
// Dirichlet velocities carry no net volume flux: sum_b u_b . S_b = 0. Throws InputError, naming
// the net flux, the inflow and t, when |net| > 1e-8 x the sum of |u_b . S_b| (else the p' system
// is inconsistent and the solver would lose the difference without a word).
void require_zero_net_flux_if_closed(const mesh::Mesh& mesh, const BoundaryFaceData& boundary,
                                     Real t);

}  // namespace frazil::fluid
