#include "app/monitors/monitor.hpp"

#include "render/csv_table.hpp"
#include "render/monitor_figures.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

std::vector<std::string> SeriesMonitor::header() const {
  std::vector<std::string> header{"time"};
  for (const std::string& column : columns()) header.push_back(column);
  return header;
}

void SeriesMonitor::open(const fs::path& directory) {
  file_ = directory / (name() + ".csv");
  series_ = std::make_unique<SeriesWriter>(file_, header());
}

void SeriesMonitor::reopen(const fs::path& directory, std::size_t recordings) {
  file_ = directory / (name() + ".csv");
  series_ = std::make_unique<SeriesWriter>(file_, header(), recordings);
}

void SeriesMonitor::record(const fluid::FluidSolver& fluid, Real time) {
  const std::vector<double> row = values(fluid);
  series_->set(std::size_t{0}, time);
  for (std::size_t k = 0; k < row.size(); ++k) series_->set(k + 1, row[k]);
  series_->end_row();
}

std::vector<std::vector<std::size_t>> SeriesMonitor::figure_groups() const {
  return render::groups_by_unit(units());
}

std::vector<fs::path> SeriesMonitor::draw(const fs::path& directory,
                                          const render::FigureOptions& options, bool steady) const {
  if (!series_ || series_->rows_written() == 0) return {};
  const render::CsvTable table = render::CsvTable::read(file_);
  return render::draw_monitor_figures(table, name(), {columns(), units(), figure_groups()},
                                      directory, options, steady);
}

}  // namespace frazil::app
