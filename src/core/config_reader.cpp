#include "core/config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/config_check.hpp"
#include "core/suggest.hpp"
#include "core/toml_text_guard.hpp"

namespace frazil::config {

std::string Diagnostic::to_string() const {
  return format_location(where) + "error: " + message;
}

CaseError::CaseError(std::vector<Diagnostic> diagnostics)
    : InputError(diagnostics.empty() ? std::string("invalid case") : diagnostics.front().message,
                 diagnostics.empty() ? SourceLocation{} : diagnostics.front().where),
      diagnostics_(std::move(diagnostics)) {}

namespace {

SourceLocation location_of(const toml::source_region& region, const std::string& file) {
  return SourceLocation{file, static_cast<int>(region.begin.line),
                        static_cast<int>(region.begin.column)};
}

std::string quoted_names(const std::vector<std::string>& names, std::string_view sep = ", ") {
  return fmt::format("{}", fmt::join(names, sep));
}

// "string \"abc\"", "floating-point number 2.5", "table", ... for "found ..." in messages.
std::string describe(const toml::node& node) {
  std::ostringstream text;
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array: {
      text << *node.as_array();
      std::string shown = text.str();
      if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
      return "an array " + shown;
    }
    case toml::node_type::string: {
      std::string shown = node.as_string()->get();
      if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
      return "the string " + quote_string(shown);
    }
    case toml::node_type::integer:
      return fmt::format("the integer {}", node.as_integer()->get());
    case toml::node_type::floating_point:
      return "the real number " + format_real(node.as_floating_point()->get());
    case toml::node_type::boolean:
      return node.as_boolean()->get() ? "true" : "false";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string expected_text(const KeySpec& key) {
  std::string text;
  switch (key.type) {
    case ValueType::boolean:
      text = "true or false";
      break;
    case ValueType::integer:
      text = "an integer";
      break;
    case ValueType::real:
      text = "a real number";
      break;
    case ValueType::string:
      text = "a string";
      break;
    case ValueType::enumeration:
      text = fmt::format("one of the strings {}", fmt::join(key.choices, ", "));
      break;
    case ValueType::real_array:
      text = key.length ? fmt::format("an array of {} reals", *key.length) : "an array of reals";
      break;
    case ValueType::string_array:
      text = "an array of strings";
      break;
    case ValueType::vector_array:
      text = key.length ? fmt::format("an array of arrays of {} reals", *key.length)
                        : "an array of arrays of reals";
      break;
    case ValueType::expression:
      text = "a real number or a formula in a string";
      break;
    case ValueType::expression_array:
      text = key.length
                 ? fmt::format("an array of {} real numbers or formulas in strings", *key.length)
                 : "an array of real numbers or formulas in strings";
      break;
  }
  if (!key.unit.empty()) text += fmt::format(" ({})", key.unit);
  return text;
}

std::optional<double> as_number(const toml::node& node) {
  if (const auto* x = node.as_floating_point()) return x->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

// toml++ reports a string that runs to the end of its line as an unescaped control character
// (the line break), at the line break.
bool string_left_open(std::string_view text, const SourceLocation& where) {
  if (where.line <= 0 || where.column <= 0) return false;
  std::size_t at = 0;
  for (int line = 1; line < where.line && at != std::string_view::npos; ++line) {
    at = text.find('\n', at);
    if (at != std::string_view::npos) ++at;
  }
  if (at == std::string_view::npos) return false;
  at += static_cast<std::size_t>(where.column - 1);
  return at >= text.size() || text[at] == '\n' || text[at] == '\r';
}

class Reader {
 public:
  Reader(const Schema& schema, const std::string& source_name)
      : schema_(schema), source_name_(source_name), config_(schema, source_name) {}

  void read_document(std::string_view text) {
    if (!text_is_safe_for_parser(text, source_name_)) {
      syntax_error_ = true;
      return;
    }
    toml::table root;
    try {
      root = toml::parse(text, std::string_view(source_name_));
    } catch (const toml::parse_error& error) {
      const std::string_view description = error.description();
      const bool redefinition = description.find("redefine") != std::string_view::npos;
      const SourceLocation where = location_of(error.source(), source_name_);
      report(where, fmt::format("TOML syntax error: {}{}", description,
                                redefinition ? " (a key or table may be defined only once)"
                                : description.find("parsing string") != std::string_view::npos &&
                                        string_left_open(text, where)
                                    ? " (a quoted string must be closed on its own line)"
                                    : ""));
      syntax_error_ = true;
      return;
    }
    walk_table(root, "");
    root_ = std::move(root);
  }

  void apply_override(const std::string& argument) {
    if (!is_utf8(argument)) {
      report(SourceLocation{"--set", 0, 0}, "the argument is not valid UTF-8 text");
      return;
    }
    const SourceLocation where{"--set " + argument, 0, 0};
    const std::size_t equals = argument.find('=');
    if (equals == std::string::npos || equals == 0) {
      report(where, fmt::format("'{}' is not of the form section.key=value (for example "
                                "--set time.dt=1e-3)",
                                argument));
      return;
    }
    const std::string path = trim(argument.substr(0, equals));
    const std::string text = trim(argument.substr(equals + 1));
    ValueTable* target = &config_;
    const KeySpec* key = schema_.find_key(path);
    if (key == nullptr && !find_table_key(path, where, target, key)) return;
    if (key == nullptr) {
      report(where, unknown_override_message(path));
      return;
    }
    const bool bare_string =
        (key->type == ValueType::string || key->type == ValueType::enumeration) &&
        (text.empty() || (text.front() != '"' && text.front() != '\''));
    if (bare_string) {
      ResolvedEntry entry;
      entry.origin = Origin::override;
      entry.where = where;
      accept(*key, Value(text), entry, *target);
      return;
    }
    const std::string document = "value = " + text;
    if (!text_is_safe_for_parser(document, where.file)) return;
    toml::table parsed;
    try {
      parsed = toml::parse(std::string_view(document), std::string_view("--set"));
    } catch (const toml::parse_error& error) {
      report(where, fmt::format("{}: cannot read '{}' as a TOML value ({}); expected {}", path,
                                text, error.description(), expected_text(*key)));
      return;
    }
    const toml::node* value = parsed.get("value");
    if (parsed.size() != 1 || value == nullptr) {
      report(where, fmt::format("{}: '{}' is more than one TOML value; expected {}", path, text,
                                expected_text(*key)));
      return;
    }
    convert_and_accept(*key, *value, Origin::override, where, target);
  }

  // `--set family.table.key=...`: the table must be in the file. False if reported; `key`
  // stays null when `path` is not a family path.
  bool find_table_key(const std::string& path, const SourceLocation& where, ValueTable*& target,
                      const KeySpec*& key) {
    const std::size_t first = path.find('.'), last = path.rfind('.');
    if (first == std::string::npos || first == last) return true;
    const FamilySpec* family = schema_.find_family(path.substr(0, first));
    if (family == nullptr) return true;
    const std::string name = path.substr(first + 1, last - first - 1);
    ResolvedTable* table = config_.find_table(family->name, name);
    if (table == nullptr) {
      report(where, fmt::format("--set {}: the case has no table [{}.{}]", path, family->name,
                                toml_key(name)));
      return false;
    }
    key = family->find_key(table->type(), path.substr(last + 1));
    if (key == nullptr) {
      report(where, fmt::format("--set {}: tables of type {} have no key {}", path,
                                quote_string(table->type()), path.substr(last + 1)));
      return false;
    }
    target = table;
    return true;
  }

  void finish() {
    if (syntax_error_) return;  // the file was not read: do not add "missing key" noise
    for (const FamilySpec& family : schema_.families()) {
      for (const ResolvedTable& table : config_.tables(family.name)) {
        ResolvedTable& t = *config_.find_table(family.name, table.name());
        const SectionSpec* type = family.find_type(t.type());
        for (const SectionSpec* keys : {type, &family.common}) {
          for (const KeySpec& key : keys->keys) {
            const std::string name = t.display_name(key.name);
            if (given_.count(name) > 0 || suggested_.count(name) > 0) continue;
            if (key.presence == Presence::defaulted) {
              ResolvedEntry entry;
              entry.value = *key.default_value;
              t.set(key, std::move(entry));
            } else if (key.presence == Presence::required) {
              report(t.header(), fmt::format("missing required key {} ({}: {}); add it to {}", name,
                                             key.type_text(), key.doc, t.title()));
            }
          }
          for (const auto& group : keys->exactly_one_of) check_exactly_one_in(t, group);
        }
      }
    }
    for (const SectionSpec& section : schema_.sections()) {
      const SourceLocation section_where = section_location(section.name);
      for (const KeySpec& key : section.keys) {
        if (given_.count(key.full_name()) > 0 || suggested_.count(key.full_name()) > 0) continue;
        if (key.presence == Presence::defaulted) {
          ResolvedEntry entry;
          entry.value = *key.default_value;
          config_.set(key, std::move(entry));
        } else if (key.presence == Presence::required) {
          report(section_where,
                 fmt::format("missing required key {} ({}: {}); add it to [{}]", key.full_name(),
                             key.type_text(), key.doc, section.name));
        }
      }
      for (const auto& group : section.exactly_one_of) {
        check_exactly_one(section, group, section_where);
      }
    }
  }

  ResolvedConfig result() {
    if (!diagnostics_.empty()) {
      std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                       [](const Ordered& a, const Ordered& b) { return a.key < b.key; });
      std::vector<Diagnostic> sorted;
      for (Ordered& d : diagnostics_) sorted.push_back(std::move(d.diagnostic));
      throw CaseError(std::move(sorted));
    }
    return std::move(config_);
  }

 private:
  struct Ordered {
    std::tuple<int, int, int> key;  // (0 file / 1 --set, line, column); unknown lines last
    Diagnostic diagnostic;
  };

  static std::string trim(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
  }

  // Reports text that toml++ must not see (see toml_text_guard.hpp).
  bool text_is_safe_for_parser(std::string_view text, const std::string& file) {
    const std::optional<MisplacedCharacter> bad = find_non_ascii_outside_strings(text);
    if (!bad) return true;
    const bool in_file = file == source_name_;
    report(SourceLocation{file, in_file ? bad->line : 0, in_file ? bad->column : 0},
           fmt::format("TOML syntax error: the character U+{:04X}{} is allowed only inside a "
                       "quoted string or a comment (keys without quotes are ASCII letters, "
                       "digits, '_' and '-')",
                       bad->code_point, in_file ? "" : " in the value"));
    return false;
  }

  void report(SourceLocation where, std::string message) {
    const bool from_command_line = where.file != source_name_;
    const int line = where.line > 0 ? where.line : std::numeric_limits<int>::max();
    diagnostics_.push_back(Ordered{{from_command_line ? 1 : 0, line, where.column},
                                   Diagnostic{std::move(where), std::move(message)}});
  }

  SourceLocation section_location(const std::string& section) const {
    if (!root_) return SourceLocation{source_name_, 0, 0};
    const toml::node* node = root_->at_path(section).node();
    if (node == nullptr) return SourceLocation{source_name_, 0, 0};
    return location_of(node->source(), source_name_);
  }

  void walk_table(const toml::table& table, const std::string& prefix) {
    const SectionSpec* section = prefix.empty() ? nullptr : schema_.find_section(prefix);
    for (auto&& [name, node] : table) {
      const std::string key_name(name.str());
      const std::string path = prefix.empty() ? key_name : prefix + "." + key_name;
      const SourceLocation key_where = location_of(name.source(), source_name_);
      if (prefix.empty()) {
        if (const FamilySpec* family = schema_.find_family(key_name)) {
          walk_family(*family, node);
          continue;
        }
        if (schema_.find_named_reals(key_name) != nullptr) {
          read_named_reals(key_name, node);
          continue;
        }
      }
      if (section != nullptr) {
        if (const KeySpec* key = section->find_key(key_name)) {
          convert_and_accept(*key, node, Origin::file, location_of(node.source(), source_name_));
          continue;
        }
      }
      if (schema_.is_table(path)) {
        if (node.is_table()) {
          walk_table(*node.as_table(), path);
        } else {
          report(location_of(node.source(), source_name_),
                 fmt::format("{} must be a table (a [{}] section), found {}", path, path,
                             describe(node)));
        }
        continue;
      }
      report(key_where, unknown_name_message(prefix, key_name, node.is_table()));
    }
  }

  // [constants] U = 0.3: any key, each a real number.
  void read_named_reals(const std::string& section, const toml::node& node) {
    const toml::table* table = node.as_table();
    if (table == nullptr) {
      report(location_of(node.source(), source_name_),
             fmt::format("{} must be a table [{}] of named numbers, found {}", section, section,
                         describe(node)));
      return;
    }
    std::vector<ResolvedConfig::NamedReal> values;
    for (auto&& [name, value] : *table) {
      const SourceLocation where = location_of(value.source(), source_name_);
      const auto x = as_number(value);
      const std::string path = fmt::format("{}.{}", section, toml_key(name.str()));
      if (!x) {
        report(where, fmt::format("{}: expected a real number, found {}", path, describe(value)));
        continue;
      }
      if (!std::isfinite(*x)) {
        report(where, fmt::format("{} = {} is not a finite number", path, format_real(*x)));
        continue;
      }
      values.push_back({std::string(name.str()), *x, where});
    }
    std::stable_sort(values.begin(), values.end(), [](const auto& a, const auto& b) {
      return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
    });
    for (auto& v : values) config_.add_named_real(section, std::move(v));
  }

  // [family.<name>] tables, in file order.
  void walk_family(const FamilySpec& family, const toml::node& node) {
    const toml::table* tables = node.as_table();
    if (tables == nullptr) {
      report(location_of(node.source(), source_name_),
             fmt::format("{} must hold tables [{}.<name>], found {}", family.name, family.name,
                         describe(node)));
      return;
    }
    std::vector<std::pair<std::string, const toml::node*>> ordered;
    for (auto&& [name, child] : *tables) ordered.emplace_back(std::string(name.str()), &child);
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
      const auto& x = a.second->source().begin;
      const auto& y = b.second->source().begin;
      return std::tie(x.line, x.column) < std::tie(y.line, y.column);
    });
    for (const auto& [name, child] : ordered) read_table(family, name, *child);
  }

  void read_table(const FamilySpec& family, const std::string& name, const toml::node& node) {
    const SourceLocation header = location_of(node.source(), source_name_);
    const std::string title = fmt::format("[{}.{}]", family.name, toml_key(name));
    const toml::table* table = node.as_table();
    if (table == nullptr) {
      report(header, fmt::format("{}.{} must be a table {}, found {}", family.name, toml_key(name),
                                 title, describe(node)));
      return;
    }
    const std::vector<std::string> types = family.type_names();
    const toml::node* type_node = table->get("type");
    if (type_node == nullptr) {
      report(header, fmt::format("{} needs a type: one of {}", title, quoted_names(types)));
      return;
    }
    const auto* type_text = type_node->as_string();
    const SourceLocation type_where = location_of(type_node->source(), source_name_);
    if (type_text == nullptr) {
      report(type_where, fmt::format("{}.type: expected one of the strings {}, found {}", title,
                                     quoted_names(types), describe(*type_node)));
      return;
    }
    const std::string type = type_text->get();
    const SectionSpec* spec = family.find_type(type);
    if (spec == nullptr) {
      std::string message = fmt::format("{}.type = {} is not one of: {}", title, quote_string(type),
                                        quoted_names(types));
      if (auto guess = closest_match(type, types))
        message += fmt::format(" (did you mean {}?)", quote_string(*guess));
      report(type_where, std::move(message));
      return;
    }
    ResolvedTable& resolved = config_.add_table(ResolvedTable(family, name, type, header));
    for (auto&& [key_name_view, value] : *table) {
      const std::string key_name(key_name_view.str());
      if (key_name == "type") continue;
      const KeySpec* key = family.find_key(type, key_name);
      if (key == nullptr) {
        std::vector<std::string> keys{"type"};
        for (const KeySpec& k : spec->keys) keys.push_back(k.name);
        for (const KeySpec& k : family.common.keys) keys.push_back(k.name);
        std::string message = fmt::format("unknown key {} in a table of type {}",
                                          resolved.display_name(key_name), quote_string(type));
        if (auto guess = closest_match(key_name, keys)) {
          message += fmt::format("; did you mean {}?", *guess);
          suggested_.insert(resolved.display_name(*guess));
        }
        message += fmt::format(" (keys of type {}: {})", type, quoted_names(keys));
        report(location_of(key_name_view.source(), source_name_), std::move(message));
        continue;
      }
      convert_and_accept(*key, value, Origin::file, location_of(value.source(), source_name_),
                         &resolved);
    }
  }

  std::vector<std::string> child_sections(const std::string& prefix) const {
    std::vector<std::string> names;
    for (const SectionSpec& section : schema_.sections()) {
      const std::string_view name = section.name;
      if (prefix.empty()) {
        const std::string top(name.substr(0, name.find('.')));
        if (std::find(names.begin(), names.end(), top) == names.end()) names.push_back(top);
      } else if (name.size() > prefix.size() && name.starts_with(prefix) &&
                 name[prefix.size()] == '.') {
        const std::string_view rest = name.substr(prefix.size() + 1);
        const std::string child(rest.substr(0, rest.find('.')));
        if (std::find(names.begin(), names.end(), child) == names.end()) names.push_back(child);
      }
    }
    return names;
  }

  std::vector<std::string> top_level_names() const {
    std::vector<std::string> names = child_sections("");
    for (const FamilySpec& family : schema_.families()) names.push_back(family.name);
    for (const auto& [section, doc] : schema_.named_reals_sections()) names.push_back(section);
    return names;
  }

  // Where else a key of this name is declared: "[time]" for "dt".
  std::vector<std::string> sections_declaring(const std::string& key_name) const {
    std::vector<std::string> found;
    for (const SectionSpec& section : schema_.sections()) {
      if (section.find_key(key_name) != nullptr) found.push_back("[" + section.name + "]");
    }
    return found;
  }

  // Also remembers the suggested key: a misspelt required key is not reported missing too.
  std::string unknown_name_message(const std::string& prefix, const std::string& name,
                                   bool is_table) {
    const std::string path = prefix.empty() ? name : prefix + "." + name;
    const SectionSpec* section = prefix.empty() ? nullptr : schema_.find_section(prefix);
    std::vector<std::string> keys;
    if (section != nullptr) {
      for (const KeySpec& key : section->keys) keys.push_back(key.name);
    }
    const std::vector<std::string> tables =
        prefix.empty() ? top_level_names() : child_sections(prefix);
    std::vector<std::string> candidates = keys;
    candidates.insert(candidates.end(), tables.begin(), tables.end());

    std::string message =
        is_table ? fmt::format("unknown section [{}]", path) : fmt::format("unknown key {}", path);
    if (auto guess = closest_match(name, candidates)) {
      const bool guess_is_key = std::find(keys.begin(), keys.end(), *guess) != keys.end();
      const std::string guessed_path = prefix.empty() ? *guess : prefix + "." + *guess;
      message += guess_is_key ? fmt::format("; did you mean {}?", guessed_path)
                              : fmt::format("; did you mean [{}]?", guessed_path);
      if (guess_is_key) suggested_.insert(guessed_path);
    } else if (const auto elsewhere = sections_declaring(name); !elsewhere.empty()) {
      message += fmt::format("; '{}' is a key of {}", name, quoted_names(elsewhere, " and "));
    }
    if (section != nullptr) {
      message += fmt::format(" (keys of [{}]: {}", prefix, quoted_names(keys));
      if (!tables.empty()) message += fmt::format("; tables: {}", quoted_names(tables));
      message += ")";
    } else if (!tables.empty()) {
      message += prefix.empty()
                     ? fmt::format(" (sections: {})", quoted_names(tables))
                     : fmt::format(" (tables of [{}]: {})", prefix, quoted_names(tables));
    }
    return message;
  }

  std::string unknown_override_message(const std::string& path) {
    std::string message = fmt::format("unknown key {}", path);
    if (auto guess = closest_match(path, schema_.key_names())) {
      message += fmt::format("; did you mean {}?", *guess);
      suggested_.insert(*guess);
    } else {
      message += "; `frazil schema` lists every key";
    }
    return message;
  }

  // Converts a TOML value to the key's type and stores it in `target` (the global sections by
  // default, or a family table).
  void convert_and_accept(const KeySpec& key, const toml::node& node, Origin origin,
                          const SourceLocation& where, ValueTable* target = nullptr) {
    if (target == nullptr) target = &config_;
    const std::string name = target->display_name(target == &config_ ? key.full_name() : key.name);
    given_.insert(name);  // even if invalid: do not also report it as missing
    const auto wrong_type = [&](const toml::node& culprit, const std::string& what) {
      SourceLocation at = where;
      if (origin == Origin::file) at = location_of(culprit.source(), source_name_);
      report(at,
             fmt::format("{}: expected {}, found {}", what, expected_text(key), describe(culprit)));
    };
    ResolvedEntry entry;
    entry.origin = origin;
    entry.where = where;
    // The elements of an array, each checked by `element` (false: reported, give up).
    const auto elements = [&](auto&& element) {
      const auto* array = node.as_array();
      if (array == nullptr) {
        wrong_type(node, name);
        return false;
      }
      for (std::size_t i = 0; i < array->size(); ++i) {
        const toml::node& item = *array->get(i);
        if (origin == Origin::file)
          entry.element_where.push_back(location_of(item.source(), source_name_));
        if (!element(item, fmt::format("{}[{}]", name, i))) return false;
      }
      return true;
    };
    switch (key.type) {
      case ValueType::boolean:
        if (const auto* b = node.as_boolean()) return accept(key, Value(b->get()), entry, *target);
        return wrong_type(node, name);
      case ValueType::integer:
        if (const auto* i = node.as_integer()) {
          return accept(key, Value(static_cast<std::int64_t>(i->get())), entry, *target);
        }
        return wrong_type(node, name);
      case ValueType::real:
        if (auto x = as_number(node)) return accept(key, Value(*x), entry, *target);
        return wrong_type(node, name);
      case ValueType::string:
      case ValueType::enumeration:
        if (const auto* s = node.as_string()) return accept(key, Value(s->get()), entry, *target);
        return wrong_type(node, name);
      case ValueType::expression:
        if (auto x = as_number(node)) return accept(key, Value(*x), entry, *target);
        if (const auto* s = node.as_string()) return accept(key, Value(s->get()), entry, *target);
        return wrong_type(node, name);
      case ValueType::real_array: {
        std::vector<double> values;
        const bool ok = elements([&](const toml::node& item, const std::string& what) {
          const auto x = as_number(item);
          if (!x) wrong_type(item, what);
          if (x) values.push_back(*x);
          return x.has_value();
        });
        if (ok) accept(key, Value(std::move(values)), entry, *target);
        return;
      }
      case ValueType::string_array: {
        std::vector<std::string> values;
        const bool ok = elements([&](const toml::node& item, const std::string& what) {
          const auto* text = item.as_string();
          if (text == nullptr) wrong_type(item, what);
          if (text != nullptr) values.push_back(text->get());
          return text != nullptr;
        });
        if (ok) accept(key, Value(std::move(values)), entry, *target);
        return;
      }
      case ValueType::vector_array: {
        std::vector<std::vector<double>> values;
        const bool ok = elements([&](const toml::node& item, const std::string& what) {
          const auto* inner = item.as_array();
          if (inner == nullptr) {
            wrong_type(item, what);
            return false;
          }
          std::vector<double> v;
          for (std::size_t j = 0; j < inner->size(); ++j) {
            const auto x = as_number(*inner->get(j));
            if (!x) {
              wrong_type(*inner->get(j), fmt::format("{}[{}]", what, j));
              return false;
            }
            v.push_back(*x);
          }
          values.push_back(std::move(v));
          return true;
        });
        if (ok) accept(key, Value(std::move(values)), entry, *target);
        return;
      }
      case ValueType::expression_array: {
        std::vector<NumberOrExpression> values;
        const bool ok = elements([&](const toml::node& item, const std::string& what) {
          if (auto x = as_number(item)) {
            values.emplace_back(*x);
            return true;
          }
          if (const auto* text = item.as_string()) {
            values.emplace_back(text->get());
            return true;
          }
          wrong_type(item, what);
          return false;
        });
        if (ok) accept(key, Value(std::move(values)), entry, *target);
        return;
      }
    }
  }

  void accept(const KeySpec& key, Value value, ResolvedEntry entry, ValueTable& target) {
    const std::string name = target.display_name(&target == &config_ ? key.full_name() : key.name);
    given_.insert(name);
    if (std::string problem = check_value(key, value, name); !problem.empty()) {
      report(entry.where, std::move(problem));
      return;
    }
    entry.value = std::move(value);
    target.set(key, std::move(entry));
  }

  void check_exactly_one_in(const ResolvedTable& table, const std::vector<std::string>& group) {
    std::vector<std::string> given;
    for (const std::string& member : group) {
      if (given_.count(table.display_name(member)) > 0) given.push_back(member);
    }
    if (given.size() == 1) return;
    for (const std::string& member : group) {
      if (given.empty() && suggested_.count(table.display_name(member)) > 0) return;
    }
    for (const std::string& member : given) {
      if (!table.has(member)) return;  // already reported as invalid
    }
    const std::string options = quoted_names(group, " or ");
    if (given.empty()) {
      report(table.header(),
             fmt::format("{} needs exactly one of {}; none is given", table.title(), options));
    } else {
      report(table.where(given[1]),
             fmt::format("{} needs exactly one of {}, but {} are given", table.title(), options,
                         quoted_names(given, " and ")));
    }
  }

  void check_exactly_one(const SectionSpec& section, const std::vector<std::string>& group,
                         const SourceLocation& section_where) {
    std::vector<std::string> given;
    for (const std::string& member : group) {
      if (given_.count(section.name + "." + member) > 0) given.push_back(member);
    }
    if (given.size() == 1) return;
    if (given.empty()) {
      for (const std::string& member : group) {
        if (suggested_.count(section.name + "." + member) > 0) return;  // a typo explains it
      }
    }
    for (const std::string& member : given) {
      if (!config_.has(section.name + "." + member)) return;  // already reported as invalid
    }
    std::vector<std::string> full;
    for (const std::string& member : group) full.push_back(section.name + "." + member);
    const std::string options = quoted_names(full, " or ");
    if (given.empty()) {
      report(section_where,
             fmt::format("[{}] needs exactly one of {}; none is given", section.name, options));
    } else {
      const std::string& second = section.name + "." + given[1];
      report(config_.where(second),
             fmt::format("[{}] needs exactly one of {}, but {} are given", section.name, options,
                         quoted_names(given, " and ")));
    }
  }

  const Schema& schema_;
  const std::string& source_name_;
  ResolvedConfig config_;
  std::optional<toml::table> root_;
  bool syntax_error_ = false;
  std::set<std::string> given_;      // keys the file or --set gave, valid or not
  std::set<std::string> suggested_;  // keys offered as "did you mean" for a misspelt one
  std::vector<Ordered> diagnostics_;
};

}  // namespace

ResolvedConfig read_case_text(const Schema& schema, std::string_view text,
                              const std::string& source_name,
                              const std::vector<std::string>& overrides) {
  Reader reader(schema, source_name);
  reader.read_document(text);
  for (const std::string& override_text : overrides) reader.apply_override(override_text);
  reader.finish();
  return reader.result();
}

ResolvedConfig read_case_file(const Schema& schema, const std::filesystem::path& file,
                              const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec)) {
    throw InputError(
        std::filesystem::exists(file, ec) ? "cannot read the case file" : "no such case file",
        SourceLocation{file.string(), 0, 0});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_case_text(schema, text.str(), file.string(), overrides);
}

}  // namespace frazil::config
