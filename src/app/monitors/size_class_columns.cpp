#include "app/monitors/size_class_columns.hpp"

#include "render/monitor_figures.hpp"

namespace frazil::app {

void append_size_class_columns(std::vector<std::string>& columns, const std::string& count_prefix,
                               const std::string& mass_prefix, const std::vector<Real>& edges) {
  for (const std::string& prefix : {count_prefix, mass_prefix})
    for (std::size_t k = 0; k < n_size_classes(edges); ++k)
      columns.push_back(render::size_class_column(prefix, edges[k], edges[k + 1]));
}

void append_size_class_units(std::vector<std::string>& units, std::size_t n_classes,
                             const std::string& mass_unit) {
  units.insert(units.end(), n_classes, "-");
  units.insert(units.end(), n_classes, mass_unit);
}

void append_size_class_groups(std::vector<std::vector<std::size_t>>& groups, std::size_t first,
                              std::size_t n_classes) {
  if (n_classes == 0) return;
  std::vector<std::size_t> counts, masses;
  for (std::size_t k = 0; k < n_classes; ++k) {
    counts.push_back(first + k);
    masses.push_back(first + n_classes + k);
  }
  groups.push_back(counts);
  groups.push_back(masses);
}

}  // namespace frazil::app
