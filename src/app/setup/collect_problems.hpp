#pragma once
// Runs one part of a set-up and adds what it finds wrong to `problems` instead of stopping, so
// that `frazil check` lists every problem of a case at once (config::CaseError holds them all).
#include <vector>

#include "core/config_reader.hpp"
#include "core/error.hpp"

namespace frazil::app {

template <class Build>
void collect_problems(std::vector<config::Diagnostic>& problems, Build&& build) {
  try {
    build();
  } catch (const config::CaseError& e) {
    problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
  } catch (const InputError& e) {
    problems.push_back({e.where(), e.message()});
  }
}

}  // namespace frazil::app
