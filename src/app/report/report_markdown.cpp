// The clogging report as Markdown (see report_document.hpp): GitHub-style pipe tables, and the
// figures as images by their path relative to the results folder, where report.md lives.

#include "app/report/report_document.hpp"

#include <fmt/format.h>

namespace frazil::app {

namespace {

// A table cell: pipes escaped, no line breaks.
std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string report_markdown(const std::vector<ReportBlock>& blocks, const std::string& title) {
  // fmt::format rather than chains of std::string + (GCC 12 warns falsely of -Wrestrict there).
  std::string m = fmt::format("# {}\n\n", title);
  for (const ReportBlock& b : blocks) {
    switch (b.kind) {
      case ReportBlock::Kind::heading:
        m += fmt::format("## {}\n\n", b.text);
        break;
      case ReportBlock::Kind::paragraph:
        m += fmt::format("{}\n\n", b.text);
        break;
      case ReportBlock::Kind::table: {
        m += "|";
        for (const std::string& c : b.header) m += fmt::format(" {} |", cell(c));
        m += "\n|";
        for (std::size_t k = 0; k < b.header.size(); ++k) m += "---|";
        m += "\n";
        for (const auto& row : b.rows) {
          m += "|";
          for (const std::string& c : row) m += fmt::format(" {} |", cell(c));
          m += "\n";
        }
        m += "\n";
        break;
      }
      case ReportBlock::Kind::figure:
        m += fmt::format("![{0}]({1})\n\n*{0}*\n\n", b.text, b.file.generic_string());
        break;
    }
  }
  return m;
}

}  // namespace frazil::app
