// .pvd reader (see pvd_reader.hpp).

#include "io/pvd_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/xml_tags.hpp"

namespace frazil::io {

std::vector<PvdEntry> read_pvd(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot open the collection", SourceLocation{file.string(), 0, 0});
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string source = file.string();
  std::vector<PvdEntry> entries;
  bool collection = false;
  std::size_t pos = 0;
  while (auto tag = next_xml_tag(text, pos, source)) {
    pos = tag->end;
    if (tag->closing) continue;
    const SourceLocation where{source, line_of(text, tag->begin), 0};
    if (tag->name == "VTKFile") {
      collection = tag->attribute("type").value_or("") == "Collection";
      if (!collection) throw InputError("not a VTK collection (type is not Collection)", where);
    } else if (tag->name == "DataSet") {
      const auto time = tag->attribute("timestep");
      const auto name = tag->attribute("file");
      if (!time || !name || name->empty()) {
        throw InputError("DataSet without its timestep or file", where);
      }
      char* end = nullptr;
      const double t = std::strtod(time->c_str(), &end);
      if (end == time->c_str() || *end != '\0' || !std::isfinite(t)) {
        throw InputError("DataSet timestep '" + *time + "' is not a number", where);
      }
      PvdEntry e;
      e.time = t;
      e.part = std::atoi(tag->attribute("part").value_or("0").c_str());
      const std::filesystem::path p(*name);
      e.file = p.is_absolute() ? p : file.parent_path() / p;
      entries.push_back(std::move(e));
    }
  }
  if (!collection) throw InputError("not a VTK collection (no <VTKFile>)", {source, 0, 0});
  return entries;
}

std::optional<PvdEntry> nearest_entry(const std::vector<PvdEntry>& entries, Real time) {
  std::optional<PvdEntry> best;
  for (const PvdEntry& e : entries) {
    if (!best || std::abs(e.time - time) < std::abs(best->time - time)) best = e;
  }
  return best;
}

}  // namespace frazil::io
