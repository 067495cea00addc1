#include "app/runner_registry.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace frazil::app {

void RunnerRegistry::add(std::string kind, std::string description, Runner run) {
  if (find(kind) != nullptr) {
    throw std::logic_error(fmt::format("runner kind '{}' registered twice", kind));
  }
  entries_.push_back(RunnerEntry{std::move(kind), std::move(description), std::move(run)});
}

const RunnerEntry* RunnerRegistry::find(std::string_view kind) const {
  for (const RunnerEntry& entry : entries_) {
    if (entry.kind == kind) return &entry;
  }
  return nullptr;
}

std::string RunnerRegistry::kinds_text() const {
  if (entries_.empty()) return "none (no runner is registered in this build yet)";
  std::vector<std::string> kinds;
  for (const RunnerEntry& entry : entries_) kinds.push_back(entry.kind);
  return fmt::format("{}", fmt::join(kinds, ", "));
}

}  // namespace frazil::app
