// .pvd collection writer (see pvd_collection.hpp).

#include "io/pvd_collection.hpp"

#include <cstdio>

#include "io/atomic_file.hpp"
#include "io/xml_tags.hpp"

namespace frazil::io {

PvdCollection::PvdCollection(std::filesystem::path path) : path_(std::move(path)) {}

void PvdCollection::add(Real time, const std::filesystem::path& file, int part) {
  std::filesystem::path rel = file;
  if (file.is_absolute()) {
    const auto base = std::filesystem::absolute(path_).parent_path();
    rel = file.lexically_relative(base);
    if (rel.empty()) rel = file;
  }
  entries_.push_back({time, part, rel.generic_string()});
  write_file_atomically(path_, content());
}

std::string PvdCollection::content() const {
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  xml += "  <Collection>\n";
  char buf[64];
  for (const Entry& e : entries_) {
    std::snprintf(buf, sizeof buf, "%.17g", e.time);
    xml += std::string("    <DataSet timestep=\"") + std::string(buf) +
           std::string("\" group=\"\" part=\"") + std::to_string(e.part) + "\" file=\"" +
           xml_escape(e.file) + "\"/>\n";
  }
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  return xml;
}

}  // namespace frazil::io
