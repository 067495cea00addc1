#pragma once
// What the particles need from the fluid (method.md §4.3): velocity, pressure gradient,
// solid fraction and carrier viscosity at particle positions. The coupling implements this
// from the FV-MLS solution (host cell + Taylor expansion); AnalyticFluid implements it for
// tests. The velocity returned is the one the drag law must use (superficial U in paper
// mode, interstitial U/(1 - alpha) with Di Felice: the provider decides, §3.2).

#include <span>

#include "core/types.hpp"

namespace frazil::particles {

struct FluidSample {
  Vec3 velocity = Vec3::Zero();           // m/s
  Vec3 pressure_gradient = Vec3::Zero();  // Pa/m (includes the hydrostatic part)
  Real solid_fraction = 0;                // alpha (volume or area fraction, closure-mapped)
  Real viscosity = 0;                     // carrier dynamic viscosity mu_C, Pa s
};

class FluidProvider {
 public:
  virtual ~FluidProvider() = default;
  // Carrier density rho_C (kg/m^3), uniform (incompressible fluid).
  virtual Real density() const = 0;
  // Sample at one point; host_cell is the particle's cell or kInvalidIndex if unknown.
  virtual FluidSample at(const Vec3& x, Index host_cell) const = 0;
  // Batch sampling; host may be empty (no host cells known). Override for speed.
  virtual void sample(std::span<const Vec3> x, std::span<const Index> host,
                      std::span<FluidSample> out) const;
};

}  // namespace frazil::particles
