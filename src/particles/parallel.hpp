#pragma once
// Threading threshold: loops shorter than this run serially. On a loaded machine a parallel
// region costs up to a scheduler time slice per barrier, which dominates small problems
// (tests, 2-particle collisions); dense packs of 1e4+ particles are well above it.

#include <cstddef>

namespace frazil::particles {
inline constexpr std::ptrdiff_t kParallelMin = 4096;
}  // namespace frazil::particles
