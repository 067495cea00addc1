#pragma once
// Analytic flows for particle tests before the coupling exists: quiescent fluid (with its
// hydrostatic pressure gradient rho_C g), uniform flow U0, linear shear u = (gamma y, 0, 0).
// Solid fraction and viscosity are constants.

#include "particles/fluid_provider.hpp"

namespace frazil::particles {

enum class AnalyticFlow { quiescent, uniform, linear_shear };

struct AnalyticFluidParams {
  AnalyticFlow flow = AnalyticFlow::quiescent;
  Real density = 850;                           // rho_C, kg/m^3 (jet fuel)
  Real viscosity = 1e-3;                        // mu_C, Pa s
  Real solid_fraction = 0;                      // alpha
  Vec3 velocity = Vec3::Zero();                 // U0 for `uniform`
  Real shear_rate = 0;                          // gamma (1/s) for `linear_shear`
  Vec3 gravity{0, -9.81, 0};                    // for the hydrostatic gradient grad p = rho_C g
  Vec3 extra_pressure_gradient = Vec3::Zero();  // added to the hydrostatic part
};

class AnalyticFluid final : public FluidProvider {
 public:
  explicit AnalyticFluid(const AnalyticFluidParams& p) : p_(p) {}
  Real density() const override { return p_.density; }
  FluidSample at(const Vec3& x, Index host_cell) const override;

 private:
  AnalyticFluidParams p_;
};

}  // namespace frazil::particles
