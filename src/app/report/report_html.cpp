// The clogging report as one self-contained HTML page (see report_document.hpp): inline CSS,
// tables with ids, and each figure an <img> whose source is a data URI of its PNG's bytes in
// base64 (RFC 2397), so the page needs no other file.

#include <fstream>
#include <sstream>

#include "app/report/report_document.hpp"
#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/xml_tags.hpp"

namespace frazil::app {

namespace {

std::string file_bytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw RunError("report: cannot read the figure " + f.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string report_html(const std::vector<ReportBlock>& blocks, const std::string& title,
                        const std::filesystem::path& results) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>" + io::xml_escape(title) + "</title>\n";
  h += "<style>\n"
       "body { font-family: 'DejaVu Sans', sans-serif; max-width: 1100px; margin: 2em auto;"
       " color: #222; background: #fff; }\n"
       "h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.6em;"
       " border-bottom: 1px solid #ccc; }\n"
       "table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.9em; }\n"
       "th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; }\n"
       "th { background: #eef2f7; }\n"
       "figure { margin: 1em 0; } figure img { max-width: 100%; display: block; }\n"
       "figcaption { font-size: 0.9em; color: #444; }\n"
       "</style>\n</head>\n<body>\n";
  h += "<h1>" + io::xml_escape(title) + "</h1>\n";
  for (const ReportBlock& b : blocks) {
    switch (b.kind) {
      case ReportBlock::Kind::heading:
        h += "<h2>" + io::xml_escape(b.text) + "</h2>\n";
        break;
      case ReportBlock::Kind::paragraph:
        h += "<p>" + io::xml_escape(b.text) + "</p>\n";
        break;
      case ReportBlock::Kind::table: {
        h += "<table id=\"" + io::xml_escape(b.id) + "\">\n<thead><tr>";
        for (const std::string& c : b.header) h += "<th>" + io::xml_escape(c) + "</th>";
        h += "</tr></thead>\n<tbody>\n";
        for (const auto& row : b.rows) {
          h += "<tr>";
          for (const std::string& c : row) h += "<td>" + io::xml_escape(c) + "</td>";
          h += "</tr>\n";
        }
        h += "</tbody>\n</table>\n";
        break;
      }
      case ReportBlock::Kind::figure: {
        const std::string png = file_bytes(results / b.file);
        h += "<figure id=\"" + io::xml_escape(b.id) + "\">\n<img alt=\"" + io::xml_escape(b.text) +
             "\" src=\"data:image/png;base64,";
        io::base64_append(std::as_bytes(std::span<const char>(png.data(), png.size())), h);
        h += "\">\n<figcaption>" + io::xml_escape(b.text) + "</figcaption>\n</figure>\n";
        break;
      }
    }
  }
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace frazil::app
