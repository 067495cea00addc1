#pragma once
// The size-class columns that deposit and passage monitors append after their own: a count
// column per class of radius edges, then a mass column per class (names by
// render::size_class_column), with their units and figure groups.

#include <string>
#include <vector>

#include "core/types.hpp"

namespace frazil::app {

inline std::size_t n_size_classes(const std::vector<Real>& edges) {
  return edges.empty() ? 0 : edges.size() - 1;
}

// <count_prefix>_r<lo>_<hi>um for every class, then <mass_prefix>_r<lo>_<hi>um.
void append_size_class_columns(std::vector<std::string>& columns, const std::string& count_prefix,
                               const std::string& mass_prefix, const std::vector<Real>& edges);
// "-" for every count column, `mass_unit` for every mass column.
void append_size_class_units(std::vector<std::string>& units, std::size_t n_classes,
                             const std::string& mass_unit);
// One figure of the counts and one of the masses, the classes' columns starting at `first`.
void append_size_class_groups(std::vector<std::vector<std::size_t>>& groups, std::size_t first,
                              std::size_t n_classes);

}  // namespace frazil::app
