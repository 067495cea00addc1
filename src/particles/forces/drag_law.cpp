#include "particles/forces/drag_law.hpp"

#include "particles/parallel.hpp"

#include <array>
#include <string>

#include "core/error.hpp"
#include "particles/forces/drag_di_felice.hpp"
#include "particles/forces/drag_paper.hpp"
#include "particles/forces/drag_schiller_naumann.hpp"

namespace frazil::particles {

namespace {
constexpr std::array<std::pair<std::string_view, DragLaw>, 4> kDragLaws{{
    {"none", DragLaw::none},
    {"paper", DragLaw::paper},
    {"schiller_naumann", DragLaw::schiller_naumann},
    {"di_felice", DragLaw::di_felice},
}};

template <class Law>
void evaluate(Law law, std::span<const Real> radius, std::span<const Vec3> velocity,
              std::span<const FluidSample> fluid, Real rho_fluid, std::span<const Real> k_cap,
              std::span<Real> k) {
  const bool capped = k_cap.size() == radius.size();
  const auto n = static_cast<std::ptrdiff_t>(radius.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    DragInput in;
    in.diameter = 2 * radius[p];
    in.slip = (fluid[p].velocity - velocity[p]).norm();
    in.rho_fluid = rho_fluid;
    in.mu_fluid = fluid[p].viscosity;
    in.solid_fraction = fluid[p].solid_fraction;
    in.k_cap = capped ? k_cap[p] : 0;
    k[p] = law(in);
  }
}
}  // namespace

DragLaw drag_law_from_name(std::string_view name) {
  for (const auto& [n, law] : kDragLaws)
    if (n == name) return law;
  std::string valid;
  for (const auto& [n, law] : kDragLaws) valid += (valid.empty() ? "" : ", ") + std::string(n);
  throw InputError("unknown drag law '" + std::string(name) + "'; valid: " + valid);
}

std::string_view drag_law_name(DragLaw law) {
  for (const auto& [n, l] : kDragLaws)
    if (l == law) return n;
  return "?";
}

void drag_coefficients(DragLaw law, std::span<const Real> radius, std::span<const Vec3> velocity,
                       std::span<const FluidSample> fluid, Real rho_fluid,
                       std::span<const Real> k_cap, std::span<Real> k) {
  switch (law) {
    case DragLaw::none:
      for (auto& x : k) x = 0;
      return;
    case DragLaw::paper:
      return evaluate(drag_paper, radius, velocity, fluid, rho_fluid, k_cap, k);
    case DragLaw::schiller_naumann:
      return evaluate(drag_schiller_naumann, radius, velocity, fluid, rho_fluid, k_cap, k);
    case DragLaw::di_felice:
      return evaluate(drag_di_felice, radius, velocity, fluid, rho_fluid, k_cap, k);
  }
}

}  // namespace frazil::particles
