// The ice mass-flow table of an injector (mass_flow_table.hpp).

#include "coupling/mass_flow_table.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace frazil::coupling {

Real mass_flow_at(std::span<const Real> time, std::span<const Real> flow, Real t) {
  if (time.empty() || t < time.front() || t > time.back()) return 0;
  const auto k = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) -
                                          time.begin());  // time[k - 1] <= t
  if (k >= time.size()) return flow.back();
  const Real s = (t - time[k - 1]) / (time[k] - time[k - 1]);
  return flow[k - 1] + s * (flow[k] - flow[k - 1]);
}

Real mass_flow_integral(std::span<const Real> time, std::span<const Real> flow, Real a, Real b) {
  Real sum = 0;
  for (std::size_t k = 0; k + 1 < time.size(); ++k) {
    const Real lo = std::max(a, time[k]), hi = std::min(b, time[k + 1]);
    if (!(hi > lo)) continue;
    // m is linear on [time[k], time[k+1]]: its mean over [lo, hi] is its value at the middle.
    const Real slope = (flow[k + 1] - flow[k]) / (time[k + 1] - time[k]);
    const Real mid = 0.5 * (lo + hi);
    sum += (hi - lo) * (flow[k] + slope * (mid - time[k]));
  }
  return sum;
}

void validate_mass_flow_table(std::span<const Real> time, std::span<const Real> flow,
                              const std::string& what) {
  const auto fail = [&](const std::string& m) { throw InputError(what + ": " + m); };
  if (time.size() != flow.size())
    fail("mass_flow_time and mass_flow must have the same length (" + std::to_string(time.size()) +
         " and " + std::to_string(flow.size()) + " values)");
  if (time.size() < 2)
    fail("mass_flow_time must have at least 2 points, got " + std::to_string(time.size()));
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (!std::isfinite(time[k])) fail("mass_flow_time[" + std::to_string(k) + "] is not finite");
    if (k > 0 && !(time[k] > time[k - 1]))
      fail("mass_flow_time must increase: point " + std::to_string(k) + " (" +
           std::to_string(time[k]) + " s) is not after point " + std::to_string(k - 1) + " (" +
           std::to_string(time[k - 1]) + " s)");
    if (!(std::isfinite(flow[k]) && flow[k] >= 0))
      fail("mass_flow[" + std::to_string(k) + "] = " + std::to_string(flow[k]) +
           " kg/s must be >= 0");
  }
}

}  // namespace frazil::coupling
