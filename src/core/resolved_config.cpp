#include "core/resolved_config.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace frazil::config {

ResolvedConfig::ResolvedConfig(const Schema& schema, std::string source_name)
    : schema_(&schema), source_name_(std::move(source_name)) {}

bool ResolvedConfig::has(std::string_view key) const {
  if (schema_->find_key(key) == nullptr) {
    throw std::logic_error(fmt::format("ResolvedConfig::has: '{}' is not a declared key", key));
  }
  return entries_.find(key) != entries_.end();
}

const ResolvedEntry& ResolvedConfig::entry(std::string_view key) const {
  const auto it = entries_.find(key);
  if (it != entries_.end()) return it->second;
  if (schema_->find_key(key) == nullptr) {
    throw std::logic_error(fmt::format("ResolvedConfig: '{}' is not a declared key", key));
  }
  throw std::logic_error(
      fmt::format("ResolvedConfig: optional key '{}' has no value; check has() first", key));
}

const ResolvedEntry& ResolvedConfig::typed_entry(std::string_view key, ValueType type,
                                                 std::string_view caller) const {
  const ResolvedEntry& found = entry(key);
  const bool string_like = type == ValueType::string && found.spec->type == ValueType::enumeration;
  if (found.spec->type != type && !string_like) {
    throw std::logic_error(fmt::format("ResolvedConfig::{}('{}'): the key is declared as {}",
                                       caller, key, found.spec->type_text()));
  }
  return found;
}

bool ResolvedConfig::get_bool(std::string_view key) const {
  return std::get<bool>(typed_entry(key, ValueType::boolean, "get_bool").value);
}

std::int64_t ResolvedConfig::get_int(std::string_view key) const {
  return std::get<std::int64_t>(typed_entry(key, ValueType::integer, "get_int").value);
}

Real ResolvedConfig::get_real(std::string_view key) const {
  return std::get<double>(typed_entry(key, ValueType::real, "get_real").value);
}

const std::string& ResolvedConfig::get_string(std::string_view key) const {
  return std::get<std::string>(typed_entry(key, ValueType::string, "get_string").value);
}

const std::vector<Real>& ResolvedConfig::get_real_array(std::string_view key) const {
  return std::get<std::vector<double>>(
      typed_entry(key, ValueType::real_array, "get_real_array").value);
}

Vec3 ResolvedConfig::get_vec3(std::string_view key) const {
  const std::vector<Real>& xs = get_real_array(key);
  if (xs.size() != 3) {
    throw std::logic_error(
        fmt::format("ResolvedConfig::get_vec3('{}'): {} elements, need 3 "
                    "(declare the key with .length(3))",
                    key, xs.size()));
  }
  return Vec3(xs[0], xs[1], xs[2]);
}

SourceLocation ResolvedConfig::where(std::string_view key) const {
  const ResolvedEntry& found = entry(key);
  if (found.origin == Origin::default_value) return SourceLocation{source_name_, 0, 0};
  return found.where;
}

InputError ResolvedConfig::error_at(std::string_view key, const std::string& message) const {
  return InputError(fmt::format("{}: {}", key, message), where(key));
}

std::vector<const ResolvedEntry*> ResolvedConfig::entries() const {
  std::vector<const ResolvedEntry*> ordered;
  for (const std::string& name : schema_->key_names()) {
    const auto it = entries_.find(name);
    if (it != entries_.end()) ordered.push_back(&it->second);
  }
  return ordered;
}

void ResolvedConfig::set(const KeySpec& spec, Value value, Origin origin, SourceLocation where) {
  entries_.insert_or_assign(spec.full_name(),
                            ResolvedEntry{&spec, std::move(value), origin, std::move(where)});
}

}  // namespace frazil::config
