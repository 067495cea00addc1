#pragma once
// A table of ice mass flow m(t) (kg/s; per unit depth in 2D) against time, linear between its
// points and 0 before the first and after the last, and its exact integral over an interval:
// the ice mass an injector owes for one step. Integrating exactly, rather than sampling m at
// the step's start, keeps a pulse shorter than a step and the corners of a ramp: the injected
// mass over any run is the table's integral to within one particle.

#include <span>
#include <string>

#include "core/types.hpp"

namespace frazil::coupling {

// m(t): the linear interpolant of (time, flow), 0 outside [time.front(), time.back()].
Real mass_flow_at(std::span<const Real> time, std::span<const Real> flow, Real t);

// Integral of m over [a, b] (kg; per unit depth in 2D), a <= b: the sum over the table's
// segments of the trapezoid of m over their part inside [a, b] (exact for a piecewise linear m).
Real mass_flow_integral(std::span<const Real> time, std::span<const Real> flow, Real a, Real b);

// InputError "<what>: ..." naming the field (mass_flow_time, mass_flow) unless both have the same
// length >= 2, the times increase strictly and the flows are finite and >= 0.
void validate_mass_flow_table(std::span<const Real> time, std::span<const Real> flow,
                              const std::string& what);

}  // namespace frazil::coupling
