#include "coupling/particle_measure.hpp"

#include <cmath>

#include "core/error.hpp"

namespace frazil::coupling {

std::vector<Vec3> unit_particle_quadrature(int dim, int n_points) {
  if (n_points < 1) throw InputError("coupling: quadrature points per particle must be >= 1");
  const Real golden = kPi * (3 - std::sqrt(5.0));
  std::vector<Vec3> q;
  q.reserve(static_cast<std::size_t>(n_points));
  if (n_points == 1) {
    q.emplace_back(0, 0, 0);
    return q;
  }
  if (dim == 2) {
    for (int k = 0; k < n_points; ++k) {
      const Real rho = std::sqrt((k + 0.5) / n_points);
      const Real th = k * golden;
      q.emplace_back(rho * std::cos(th), rho * std::sin(th), 0);
    }
    return q;
  }
  // 3D: shells x directions, n_points rounded to a multiple of the shell count.
  const int n_shells = n_points >= 32 ? 4 : (n_points >= 8 ? 2 : 1);
  const int n_dir = n_points / n_shells;
  for (int s = 0; s < n_shells; ++s) {
    const Real rho = std::cbrt((s + 0.5) / n_shells);
    for (int k = 0; k < n_dir; ++k) {
      const Real z = 1 - (2 * k + 1.0) / n_dir;
      const Real rr = std::sqrt(std::max(Real(0), 1 - z * z));
      const Real th = k * golden + s * golden;
      q.emplace_back(rho * rr * std::cos(th), rho * rr * std::sin(th), rho * z);
    }
  }
  return q;
}

}  // namespace frazil::coupling
