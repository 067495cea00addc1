#pragma once
// The clogging report as a document: headings, paragraphs, tables and figures in reading order,
// built once from the report's content (clogging_report.hpp) and written two ways, as one
// self-contained HTML page (the figures inlined as base64 PNG data URIs, report_html.cpp) and as
// its Markdown twin (the figures by relative path, report_markdown.cpp), so both say the same.

#include <filesystem>
#include <string>
#include <vector>

#include "app/report/clogging_report.hpp"
#include "render/figure_options.hpp"

namespace frazil::app {

struct ReportBlock {
  enum class Kind { heading, paragraph, table, figure };
  Kind kind = Kind::paragraph;
  std::string text;                            // heading, paragraph, figure caption
  std::vector<std::string> header;             // table
  std::vector<std::vector<std::string>> rows;  // table
  std::string id;                              // table or figure: an id for readers and tests
  std::filesystem::path file;                  // figure: the PNG, relative to the results folder
};

// The report's figures, drawn into RESULTS/report/ (PNG): Δp(t), Q(t), the flow split between
// filter and by-pass of each valve, the maps and contact network at the last snapshot and the
// deposit thickness maps (render/results_figures.hpp). The blocks of those that could be
// drawn, with their files relative to the results folder.
std::vector<ReportBlock> draw_report_figures(const CloggingReport& report,
                                             const render::FigureOptions& options);

// The whole document: the run, the case, pressure drop and flow rate, the by-pass (its openings
// and re-seatings), the ice through the by-pass and the filters, the captured ice by size class,
// the deposit (with its size classes), then the figures.
std::vector<ReportBlock> report_document(const CloggingReport& report,
                                         const std::vector<ReportBlock>& figures);

// The HTML page; the figure files are read from `results` and inlined.
std::string report_html(const std::vector<ReportBlock>& blocks, const std::string& title,
                        const std::filesystem::path& results);
// The Markdown page, figures referenced by their relative paths.
std::string report_markdown(const std::vector<ReportBlock>& blocks, const std::string& title);

}  // namespace frazil::app
