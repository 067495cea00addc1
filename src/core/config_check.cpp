#include "core/config_check.hpp"

#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "core/suggest.hpp"

namespace frazil::config {
namespace {

bool satisfies(const std::optional<Bound>& min, const std::optional<Bound>& max, double x) {
  if (min && (min->inclusive ? x < min->value : x <= min->value)) return false;
  if (max && (max->inclusive ? x > max->value : x >= max->value)) return false;
  return true;
}

std::string unit_suffix(const KeySpec& key) {
  return key.unit.empty() ? std::string() : fmt::format(" ({})", key.unit);
}

bool is_file_name(const std::string& text) {
  if (text.empty() || text.front() == '.') return false;
  for (const char c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') {
      return false;
    }
  }
  return true;
}

std::string check_number(const KeySpec& key, const std::string& what, double x) {
  if (!std::isfinite(x)) {
    return fmt::format("{} = {} is not a finite number{}", what, format_real(x), unit_suffix(key));
  }
  if (!satisfies(key.min, key.max, x)) {
    return fmt::format("{} = {} is out of range: must be {}{}", what,
                       key.type == ValueType::integer ? fmt::format("{}", x) : format_real(x),
                       key.range_text(), unit_suffix(key));
  }
  return {};
}

std::string check_array(const KeySpec& key, const std::vector<double>& xs) {
  const std::string name = key.full_name();
  if (key.length && xs.size() != *key.length) {
    return fmt::format("{} has {} element{}, expected exactly {}{}", name, xs.size(),
                       xs.size() == 1 ? "" : "s", *key.length, unit_suffix(key));
  }
  if (xs.size() < key.min_length) {
    return fmt::format("{} has {} element{}, expected at least {}", name, xs.size(),
                       xs.size() == 1 ? "" : "s", key.min_length);
  }
  for (std::size_t i = 0; i < xs.size(); ++i) {
    std::string problem = check_number(key, fmt::format("{}[{}]", name, i), xs[i]);
    if (!problem.empty()) return problem;
    if (key.increasing && i > 0 && !(xs[i] > xs[i - 1])) {
      return fmt::format("{} must be strictly increasing, but element [{}] = {} follows {}", name,
                         i, format_real(xs[i]), format_real(xs[i - 1]));
    }
  }
  return {};
}

}  // namespace

std::string check_value(const KeySpec& key, const Value& value) {
  const std::string name = key.full_name();
  const auto wrong_alternative = [&] {
    return fmt::format("{} holds {}, but the key is declared as {}", name, format_value(value),
                       key.type_text());
  };
  switch (key.type) {
    case ValueType::boolean:
      return std::holds_alternative<bool>(value) ? std::string() : wrong_alternative();
    case ValueType::integer: {
      const auto* i = std::get_if<std::int64_t>(&value);
      if (i == nullptr) return wrong_alternative();
      return check_number(key, name, static_cast<double>(*i));
    }
    case ValueType::real: {
      const auto* x = std::get_if<double>(&value);
      if (x == nullptr) return wrong_alternative();
      return check_number(key, name, *x);
    }
    case ValueType::string: {
      const auto* s = std::get_if<std::string>(&value);
      if (s == nullptr) return wrong_alternative();
      if (key.string_rule == StringRule::non_empty && s->empty()) {
        return fmt::format("{} must not be empty", name);
      }
      if (key.string_rule == StringRule::file_name && !is_file_name(*s)) {
        return fmt::format(
            "{} = {} is not usable as a file name: use letters, digits, '-', '_' and '.', "
            "not starting with '.'",
            name, quote_string(*s));
      }
      return {};
    }
    case ValueType::enumeration: {
      const auto* s = std::get_if<std::string>(&value);
      if (s == nullptr) return wrong_alternative();
      for (const std::string& choice : key.choices) {
        if (choice == *s) return {};
      }
      std::string message = fmt::format("{} = {} is not one of: {}", name, quote_string(*s),
                                        fmt::join(key.choices, ", "));
      if (auto guess = closest_match(*s, key.choices)) {
        message += fmt::format(" (did you mean {}?)", quote_string(*guess));
      }
      return message;
    }
    case ValueType::real_array: {
      const auto* xs = std::get_if<std::vector<double>>(&value);
      if (xs == nullptr) return wrong_alternative();
      return check_array(key, *xs);
    }
  }
  return {};
}

}  // namespace frazil::config
