#pragma once
// The validated case: every declared key with its value (from the file, a --set override or
// the default), typed, with where it came from.
//
// app/ reads it to fill each module's plain parameter struct:
//
//   FluidParams p;
//   p.density = cfg.get_real("fluid.density");
//   p.scheme = cfg.get_string("fluid.coupling");           // enums read as their name
//   if (cfg.has("time.steps")) steps = cfg.get_int("time.steps");
//   if (!exists(mesh_file)) throw cfg.error_at("mesh.file", "no such file");
//
// Asking for a key that is not declared, or with the wrong type, is a programming error
// (std::logic_error), not a user error.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/config_schema.hpp"
#include "core/config_value.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

namespace frazil::config {

enum class Origin { default_value, file, override };

struct ResolvedEntry {
  const KeySpec* spec = nullptr;
  Value value;
  Origin origin = Origin::default_value;
  SourceLocation where;  // file:line:col of the value, or "--set ..." for overrides
};

class ResolvedConfig {
 public:
  ResolvedConfig(const Schema& schema, std::string source_name);

  // Whether the key has a value (always true for required and defaulted keys).
  bool has(std::string_view key) const;

  bool get_bool(std::string_view key) const;
  std::int64_t get_int(std::string_view key) const;
  Real get_real(std::string_view key) const;
  // Strings and enumerations.
  const std::string& get_string(std::string_view key) const;
  const std::vector<Real>& get_real_array(std::string_view key) const;
  // An array of 3 reals as a vector (gravity, a box corner, ...).
  Vec3 get_vec3(std::string_view key) const;

  const ResolvedEntry& entry(std::string_view key) const;
  // Where the key's value came from, for errors found after validation.
  SourceLocation where(std::string_view key) const;
  // An InputError at the key's value: `throw cfg.error_at("mesh.file", "no such file: ...")`.
  // The message is prefixed with the key's full name.
  InputError error_at(std::string_view key, const std::string& message) const;

  const Schema& schema() const { return *schema_; }
  // The case file name (or "<string>" for in-memory cases).
  const std::string& source_name() const { return source_name_; }
  // Entries in schema order (those with a value).
  std::vector<const ResolvedEntry*> entries() const;

  // Used by the reader.
  void set(const KeySpec& spec, Value value, Origin origin, SourceLocation where);

 private:
  const ResolvedEntry& typed_entry(std::string_view key, ValueType type,
                                   std::string_view caller) const;

  const Schema* schema_;
  std::string source_name_;
  std::map<std::string, ResolvedEntry, std::less<>> entries_;
};

}  // namespace frazil::config
