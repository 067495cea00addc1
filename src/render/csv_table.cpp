#include "render/csv_table.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace frazil::render {

namespace {

std::string_view trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open CSV file", SourceLocation{path.string(), 0, 0});
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path.string());
}

CsvTable CsvTable::parse(std::string_view text, const std::string& source) {
  CsvTable t;
  t.source_ = source;
  int line_no = 0;
  bool have_header = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') {
      if (end == text.size()) break;
      continue;
    }
    // Split on commas, remembering each field's column (1-based) for messages.
    std::vector<std::pair<std::string_view, int>> fields;
    std::size_t a = 0;
    while (true) {
      const std::size_t b = std::min(line.find(',', a), line.size());
      fields.emplace_back(line.substr(a, b - a), static_cast<int>(a) + 1);
      if (b == line.size()) break;
      a = b + 1;
    }
    if (!have_header) {
      for (const auto& [f, col] : fields) {
        std::string_view name = trim(f);
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
          name = name.substr(1, name.size() - 2);
        }
        if (name.empty()) {
          throw InputError("empty column name in CSV header", SourceLocation{source, line_no, col});
        }
        for (const auto& n : t.names_) {
          if (n == name) {
            throw InputError("duplicate column '" + n + "' in CSV header",
                             SourceLocation{source, line_no, col});
          }
        }
        t.names_.emplace_back(name);
      }
      t.columns_.resize(t.names_.size());
      have_header = true;
    } else {
      // A last line without its line break and with too few fields is a row still being
      // written by a running case (series.csv is flushed row by row): leave it out.
      if (end == text.size() && fields.size() < t.names_.size()) break;
      if (fields.size() != t.names_.size()) {
        throw InputError("row has " + std::to_string(fields.size()) + " fields, the header has " +
                             std::to_string(t.names_.size()),
                         SourceLocation{source, line_no, 1});
      }
      for (std::size_t k = 0; k < fields.size(); ++k) {
        const std::string_view f = trim(fields[k].first);
        double v = std::numeric_limits<double>::quiet_NaN();
        if (!f.empty()) {
          std::string_view g = f;
          if (g.front() == '+') g.remove_prefix(1);
          const auto [ptr, ec] = std::from_chars(g.data(), g.data() + g.size(), v);
          if (ec != std::errc() || ptr != g.data() + g.size()) {
            throw InputError(
                "column '" + t.names_[k] + "': '" + std::string(f) + "' is not a number",
                SourceLocation{source, line_no, fields[k].second});
          }
        }
        t.columns_[k].push_back(v);
      }
      ++t.n_rows_;
    }
    if (end == text.size()) break;
  }
  if (!have_header) throw InputError("CSV file has no header line", SourceLocation{source, 0, 0});
  return t;
}

bool CsvTable::has(std::string_view name) const {
  for (const auto& n : names_) {
    if (n == name) return true;
  }
  return false;
}

std::span<const double> CsvTable::column(std::string_view name) const {
  for (std::size_t k = 0; k < names_.size(); ++k) {
    if (names_[k] == name) return columns_[k];
  }
  std::string valid;
  for (const auto& n : names_) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("no column '" + std::string(name) + "' (columns: " + valid + ")",
                   SourceLocation{source_, 0, 0});
}

}  // namespace frazil::render
