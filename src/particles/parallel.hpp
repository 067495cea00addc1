#pragma once
// Threaded loops of the particle module. Loops shorter than kParallelMin run as plain loops: on
// a loaded machine a parallel region costs up to a scheduler time slice per barrier, which
// dominates small problems (tests, 2-particle collisions); dense packs of 1e4+ particles are
// well above it. parallel_for and parallel_reduce, for the contact solvers' loops that run
// thousands of times per step, test outside the parallel region: an OpenMP `if` clause that is
// false still builds a team of one thread on every entry, a few microseconds each
// (docs/performance/particles.md).
// Reductions combine the threads' partial results in thread order, so a result depends only on
// the thread count.

#include <omp.h>

#include <cstddef>
#include <vector>

namespace frazil::particles {

inline constexpr std::ptrdiff_t kParallelMin = 4096;

// body(i) for i in [0, n).
template <class Body>
void parallel_for(std::ptrdiff_t n, Body&& body) {
  if (n <= kParallelMin) {
    for (std::ptrdiff_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) body(i);
}

// combine(... combine(combine(init, term(0)), term(1)) ..., term(n - 1)) within each thread's
// static block, the blocks' results combined in thread order.
template <class Acc, class Term, class Combine>
Acc parallel_reduce(std::ptrdiff_t n, Acc init, Term&& term, Combine&& combine) {
  if (n <= kParallelMin) {
    Acc acc = init;
    for (std::ptrdiff_t i = 0; i < n; ++i) acc = combine(acc, term(i));
    return acc;
  }
  std::vector<Acc> partial(static_cast<std::size_t>(omp_get_max_threads()), init);
#pragma omp parallel
  {
    Acc acc = init;
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) acc = combine(acc, term(i));
    partial[static_cast<std::size_t>(omp_get_thread_num())] = acc;
  }
  Acc acc = init;
  for (const Acc& p : partial) acc = combine(acc, p);
  return acc;
}

}  // namespace frazil::particles
