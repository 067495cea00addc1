#pragma once
// A small reader for the numeric CSV files a run writes (series.csv: one row per step, a header
// of column names first; docs/architecture.md, "Outputs of a run").
//
// Format: comma-separated; the first non-comment line is the header (names trimmed of spaces
// and optional double quotes); every further line has exactly as many fields; fields are
// decimal numbers as std::from_chars reads them ("1e-3", "nan", "inf"); an empty field is a
// missing value (NaN). Blank lines and lines starting with '#' are skipped. Any other content is
// an InputError "FILE:LINE:COL: ..." naming the column. A last line with too few fields and no
// line break (a row a running case is still writing) is left out.

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace frazil::render {

class CsvTable {
 public:
  // Reads and parses a file; InputError if it cannot be read or is malformed.
  static CsvTable read(const std::filesystem::path& path);
  // Parses text; `source` names it in error messages.
  static CsvTable parse(std::string_view text, const std::string& source);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t n_rows() const { return n_rows_; }
  bool has(std::string_view name) const;
  // The column's values; InputError listing the available columns if there is none so named.
  std::span<const double> column(std::string_view name) const;

 private:
  std::string source_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::size_t n_rows_ = 0;
};

}  // namespace frazil::render
