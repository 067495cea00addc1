// The resolved case read back as text (see resolved_case.hpp).

#include "app/report/resolved_case.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace frazil::app {

namespace {

std::string trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const std::size_t b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

// The position of a '#' outside quotes, or npos.
std::size_t comment_start(std::string_view line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"' && (i == 0 || line[i - 1] != '\\')) quoted = !quoted;
    if (line[i] == '#' && !quoted) return i;
  }
  return std::string_view::npos;
}

}  // namespace

std::optional<std::string> ResolvedSection::value(std::string_view key) const {
  for (const ResolvedKey& k : keys) {
    if (k.key == key) return k.value;
  }
  return std::nullopt;
}

const ResolvedSection* ResolvedCase::find(std::string_view name) const {
  for (const ResolvedSection& s : sections) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<const ResolvedSection*> ResolvedCase::family(std::string_view family) const {
  std::vector<const ResolvedSection*> out;
  const std::string prefix = std::string(family) + ".";
  for (const ResolvedSection& s : sections) {
    if (s.name.rfind(prefix, 0) == 0) out.push_back(&s);
  }
  return out;
}

std::string ResolvedCase::text(std::string_view section, std::string_view key,
                               const std::string& fallback) const {
  const ResolvedSection* s = find(section);
  const auto v = s ? s->value(key) : std::nullopt;
  if (!v) return fallback;
  if (v->size() >= 2 && v->front() == '"' && v->back() == '"') return v->substr(1, v->size() - 2);
  return *v;
}

std::vector<double> ResolvedCase::numbers(std::string_view section, std::string_view key) const {
  const std::string v = text(section, key);
  std::vector<double> out;
  if (v.size() < 2 || v.front() != '[') return out;
  std::string body = v.substr(1, v.size() - 2);
  for (char& c : body) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(body);
  double x = 0.0;
  while (in >> x) out.push_back(x);
  return out;
}

ResolvedCase parse_resolved_case(std::string_view text) {
  ResolvedCase out;
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) {
    std::string t = trim(line);
    bool is_default = false;
    // A default: "# key = value  # unit, default" (other comments have no " = ").
    if (!t.empty() && t.front() == '#' && t.find(" = ") != std::string::npos && t.size() >= 7 &&
        t.compare(t.size() - 7, 7, "default") == 0) {
      t = trim(t.substr(1));
      is_default = true;
    } else if (t.rfind("# [", 0) == 0) {
      t = trim(t.substr(1));  // a section of defaults only: its header is a comment too
    }
    if (t.empty() || t.front() == '#') continue;
    if (t.front() == '[') {
      const std::size_t close = t.find(']');
      ResolvedSection s;
      s.name = trim(t.substr(1, close == std::string::npos ? std::string::npos : close - 1));
      out.sections.push_back(std::move(s));
      continue;
    }
    const std::size_t eq = t.find('=');
    if (eq == std::string::npos || out.sections.empty()) continue;
    const std::size_t hash = comment_start(t);
    ResolvedKey k;
    k.is_default = is_default;
    k.key = trim(t.substr(0, eq));
    k.value = trim(t.substr(eq + 1, hash == std::string::npos ? std::string::npos : hash - eq - 1));
    if (hash != std::string::npos) {
      const std::string comment = trim(t.substr(hash + 1));
      // "s" or "m/s, default"; other comments are not units.
      const std::string unit = trim(comment.substr(0, comment.find(',')));
      if (!unit.empty() && unit.find(' ') == std::string::npos) k.unit = unit;
    }
    out.sections.back().keys.push_back(std::move(k));
  }
  return out;
}

std::optional<ResolvedCase> read_resolved_case(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_resolved_case(ss.str());
}

}  // namespace frazil::app
