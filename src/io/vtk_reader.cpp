// VTK XML reader for the subset described in vtk_reader.hpp: the tags are walked in order up to
// <AppendedData>; each <DataArray> is decoded from its inline text or from the appended block.

#include "io/vtk_reader.hpp"

#include <charconv>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "io/base64.hpp"
#include "io/xml_tags.hpp"

namespace frazil::io {

namespace {

// Bytes per value of a VTK element type, 0 for an unknown one.
int type_size(std::string_view type) {
  if (type == "Int8" || type == "UInt8") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
  return 0;
}

template <class T>
double load(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

double value_at(std::string_view type, const std::byte* p) {
  if (type == "Float64") return load<double>(p);
  if (type == "Float32") return load<float>(p);
  if (type == "Int64") return load<std::int64_t>(p);
  if (type == "UInt64") return load<std::uint64_t>(p);
  if (type == "Int32") return load<std::int32_t>(p);
  if (type == "UInt32") return load<std::uint32_t>(p);
  if (type == "Int16") return load<std::int16_t>(p);
  if (type == "UInt16") return load<std::uint16_t>(p);
  if (type == "Int8") return load<std::int8_t>(p);
  return load<std::uint8_t>(p);
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  VtkDataSet read() {
    locate_appended_block();
    std::size_t pos = 0;
    std::string section;  // the element holding the current DataArrays
    int pieces = 0;
    bool seen_file = false;
    while (auto tag = next_xml_tag(xml_, pos, source_)) {
      pos = tag->end;
      const std::string& name = tag->name;
      if (tag->closing) {
        if (name == section) section.clear();
        continue;
      }
      if (name == "VTKFile") {
        seen_file = true;
        read_file_attributes(*tag);
      } else if (name == "UnstructuredGrid" || name == "PolyData") {
        if (!out_.type.empty() && out_.type != name) fail(*tag, "two data set elements");
        out_.type = name;
      } else if (name == "Piece") {
        if (++pieces > 1) fail(*tag, "more than one <Piece> (frazil writes one)");
        n_points_ = count_attribute(*tag, "NumberOfPoints");
        n_grid_cells_ = count_attribute(*tag, "NumberOfCells");
      } else if (name == "Points" || name == "Cells" || name == "Verts" || name == "Lines" ||
                 name == "Polys" || name == "Strips" || name == "PointData" || name == "CellData" ||
                 name == "FieldData") {
        section = tag->self_closing ? std::string() : name;
      } else if (name == "DataArray") {
        VtkArray array = read_array(*tag, pos);
        store(section, std::move(array), *tag);
      }
    }
    if (!seen_file) fail_at(0, "not a VTK XML file (no <VTKFile>)");
    if (out_.type.empty()) fail_at(0, "no <UnstructuredGrid> or <PolyData> element");
    if (out_.points.size() != n_points_) {
      fail_at(0, "Points has " + std::to_string(out_.points.size()) + " points, the piece says " +
                     std::to_string(n_points_));
    }
    if (out_.type == "UnstructuredGrid" && out_.cells.size() != n_grid_cells_) {
      fail_at(0, "Cells has " + std::to_string(out_.cells.size()) + " cells, the piece says " +
                     std::to_string(n_grid_cells_));
    }
    if (out_.type == "UnstructuredGrid" && out_.cells.types.size() != out_.cells.size()) {
      fail_at(0, "Cells has " + std::to_string(out_.cells.types.size()) + " types for " +
                     std::to_string(out_.cells.size()) + " cells");
    }
    for (const VtkCells* cells : {&out_.cells, &out_.verts, &out_.lines, &out_.polys}) {
      check_topology(*cells);
    }
    for (const VtkArray& a : out_.point_data) check_tuples(a, n_points_, "point");
    for (const VtkArray& a : out_.cell_data) check_tuples(a, out_.n_cells(), "cell");
    return std::move(out_);
  }

 private:
  void locate_appended_block() {
    const std::size_t at = text_.find("<AppendedData");
    xml_ = text_.substr(0, at);
    if (at == std::string_view::npos) return;
    const auto tag = next_xml_tag(text_, at, source_);
    appended_encoding_ = tag->attribute("encoding").value_or("raw");
    if (appended_encoding_ != "raw" && appended_encoding_ != "base64") {
      fail(*tag, "AppendedData encoding '" + appended_encoding_ + "' (expected raw or base64)");
    }
    const std::size_t underscore = text_.find('_', tag->end);
    if (underscore == std::string_view::npos) fail(*tag, "AppendedData without its '_' marker");
    appended_ = text_.substr(underscore + 1);
  }

  void read_file_attributes(const XmlTag& tag) {
    if (tag.attribute("compressor")) {
      fail(tag, "compressed data (compressor " + *tag.attribute("compressor") +
                    ") is not read: write it uncompressed");
    }
    if (tag.attribute("byte_order").value_or("LittleEndian") != "LittleEndian") {
      fail(tag, "big-endian data is not read");
    }
    const std::string header = tag.attribute("header_type").value_or("UInt32");
    if (header == "UInt64") {
      header_bytes_ = 8;
    } else if (header == "UInt32") {
      header_bytes_ = 4;
    } else {
      fail(tag, "header_type " + header + " (expected UInt32 or UInt64)");
    }
  }

  std::size_t count_attribute(const XmlTag& tag, std::string_view key) {
    const auto v = tag.attribute(key);
    if (!v) return 0;
    std::size_t n = 0;
    const auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
    if (ec != std::errc() || p != v->data() + v->size()) {
      fail(tag, std::string(key) + " = '" + *v + "' is not a count");
    }
    return n;
  }

  VtkArray read_array(const XmlTag& tag, std::size_t& pos) {
    VtkArray a;
    a.name = tag.attribute("Name").value_or("");
    const std::string type = tag.attribute("type").value_or("");
    const int size = type_size(type);
    if (size == 0) fail(tag, "DataArray '" + a.name + "' of type '" + type + "' is not read");
    a.components = static_cast<int>(count_attribute(tag, "NumberOfComponents"));
    if (a.components == 0) a.components = 1;
    const std::string format = tag.attribute("format").value_or("ascii");
    std::string_view inline_text;
    if (!tag.self_closing) {
      const std::size_t end = xml_.find('<', tag.end);
      inline_text = xml_.substr(tag.end, end == std::string_view::npos ? end : end - tag.end);
      // Skip to </DataArray> (VTK may put <InformationKey> elements inside).
      while (auto inner = next_xml_tag(xml_, pos, source_)) {
        pos = inner->end;
        if (inner->closing && inner->name == "DataArray") break;
      }
    }
    if (format == "ascii") {
      parse_ascii(inline_text, a, tag);
    } else if (format == "binary") {
      const auto bytes = base64_decode(inline_text);
      if (!bytes) fail(tag, "DataArray '" + a.name + "': invalid base64");
      decode_block(*bytes, 0, type, size, a, tag);
    } else if (format == "appended") {
      read_appended(tag, type, size, a);
    } else {
      fail(tag, "DataArray '" + a.name + "' format '" + format + "'");
    }
    if (a.values.size() % static_cast<std::size_t>(a.components) != 0) {
      fail(tag, "DataArray '" + a.name + "' has " + std::to_string(a.values.size()) +
                    " values, not a multiple of its " + std::to_string(a.components) +
                    " components");
    }
    return a;
  }

  void parse_ascii(std::string_view s, VtkArray& a, const XmlTag& tag) {
    std::size_t i = 0;
    while (true) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\r' || s[i] == '\t')) ++i;
      if (i >= s.size()) break;
      std::size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\n' && s[j] != '\r' && s[j] != '\t') ++j;
      double v = 0.0;
      const auto [p, ec] = std::from_chars(s.data() + i, s.data() + j, v);
      if (ec != std::errc() || p != s.data() + j) {
        fail(tag, "DataArray '" + a.name + "': '" + std::string(s.substr(i, j - i)) +
                      "' is not a number");
      }
      a.values.push_back(v);
      i = j;
    }
  }

  // The header (byte count) at `at` in `bytes`, then that many bytes of values.
  void decode_block(std::span<const std::byte> bytes, std::size_t at, const std::string& type,
                    int size, VtkArray& a, const XmlTag& tag) {
    if (at + header_bytes_ > bytes.size()) fail(tag, "DataArray '" + a.name + "' is truncated");
    const std::uint64_t n =
        header_bytes_ == 8 ? static_cast<std::uint64_t>(load<std::uint64_t>(bytes.data() + at))
                           : static_cast<std::uint64_t>(load<std::uint32_t>(bytes.data() + at));
    const std::size_t begin = at + header_bytes_;
    if (n % static_cast<std::uint64_t>(size) != 0 || n > bytes.size() - begin) {
      fail(tag, "DataArray '" + a.name + "' says " + std::to_string(n) + " bytes, " +
                    std::to_string(bytes.size() - begin) + " are there");
    }
    const std::size_t count = static_cast<std::size_t>(n) / static_cast<std::size_t>(size);
    a.values.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      a.values[k] = value_at(type, bytes.data() + begin + k * static_cast<std::size_t>(size));
    }
  }

  void read_appended(const XmlTag& tag, const std::string& type, int size, VtkArray& a) {
    if (appended_encoding_.empty()) fail(tag, "appended DataArray but no <AppendedData>");
    const std::size_t offset = count_attribute(tag, "offset");
    if (offset > appended_.size()) fail(tag, "DataArray '" + a.name + "' offset past the end");
    if (appended_encoding_ == "raw") {
      const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(appended_.data()),
                                             appended_.size());
      decode_block(bytes, offset, type, size, a, tag);
      return;
    }
    // base64: the header and the values are one stream from `offset`; decode the header's
    // characters first to learn how many follow.
    const std::string_view rest = appended_.substr(offset);
    const std::size_t header_chars = (header_bytes_ + 2) / 3 * 4;
    const auto head = base64_decode(rest.substr(0, header_chars));
    if (!head || head->size() < header_bytes_) fail(tag, "DataArray '" + a.name + "': bad header");
    const std::uint64_t n = header_bytes_ == 8
                                ? static_cast<std::uint64_t>(load<std::uint64_t>(head->data()))
                                : static_cast<std::uint64_t>(load<std::uint32_t>(head->data()));
    if (n > appended_.size()) fail(tag, "DataArray '" + a.name + "' is truncated");
    const std::size_t chars = (header_bytes_ + static_cast<std::size_t>(n) + 2) / 3 * 4;
    const auto bytes = base64_decode(rest.substr(0, chars));
    if (!bytes) fail(tag, "DataArray '" + a.name + "': invalid base64");
    decode_block(*bytes, 0, type, size, a, tag);
  }

  static std::vector<std::int64_t> as_indices(const VtkArray& a) {
    std::vector<std::int64_t> out(a.values.size());
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = static_cast<std::int64_t>(a.values[k]);
    return out;
  }

  void store(const std::string& section, VtkArray a, const XmlTag& tag) {
    if (section == "Points") {
      if (a.components != 3) fail(tag, "Points must have 3 components");
      out_.points.resize(a.n_tuples());
      for (std::size_t p = 0; p < out_.points.size(); ++p) {
        out_.points[p] = Vec3(a.values[3 * p], a.values[3 * p + 1], a.values[3 * p + 2]);
      }
    } else if (section == "PointData") {
      out_.point_data.push_back(std::move(a));
    } else if (section == "CellData") {
      out_.cell_data.push_back(std::move(a));
    } else if (section == "Cells" || section == "Verts" || section == "Lines" ||
               section == "Polys" || section == "Strips") {
      VtkCells& cells = section == "Cells"   ? out_.cells
                        : section == "Verts" ? out_.verts
                        : section == "Lines" ? out_.lines
                                             : out_.polys;
      if (section == "Strips" && !a.values.empty()) fail(tag, "triangle strips are not read");
      if (a.name == "connectivity") {
        cells.connectivity = as_indices(a);
      } else if (a.name == "offsets") {
        cells.offsets = as_indices(a);
      } else if (a.name == "types") {
        cells.types.assign(a.values.begin(), a.values.end());
      }
      check_cells(cells, tag);
    }
  }

  void check_cells(const VtkCells& cells, const XmlTag& tag) {
    if (cells.connectivity.empty() && cells.offsets.empty()) return;
    std::int64_t prev = 0;
    for (const std::int64_t o : cells.offsets) {
      if (o < prev) fail(tag, "cell offsets decrease");
      prev = o;
    }
    if (!cells.connectivity.empty() &&
        prev > static_cast<std::int64_t>(cells.connectivity.size())) {
      fail(tag, "cell offsets point past the connectivity");
    }
  }

  // Offsets end at the connectivity's end; every point index names a point.
  void check_topology(const VtkCells& cells) const {
    const std::int64_t end = cells.offsets.empty() ? 0 : cells.offsets.back();
    if (end != static_cast<std::int64_t>(cells.connectivity.size())) {
      fail_at(0, "cell offsets end at " + std::to_string(end) + ", the connectivity has " +
                     std::to_string(cells.connectivity.size()) + " entries");
    }
    for (const std::int64_t p : cells.connectivity) {
      if (p < 0 || p >= static_cast<std::int64_t>(n_points_)) {
        fail_at(0, "cell point " + std::to_string(p) + " outside [0, " + std::to_string(n_points_) +
                       ")");
      }
    }
  }

  void check_tuples(const VtkArray& a, std::size_t n, const char* where) {
    if (a.n_tuples() != n) {
      fail_at(0, std::string(where) + " array '" + a.name + "' has " +
                     std::to_string(a.n_tuples()) + " tuples for " + std::to_string(n) + " " +
                     where + "s");
    }
  }

  [[noreturn]] void fail(const XmlTag& tag, const std::string& message) const {
    fail_at(tag.begin, message);
  }
  [[noreturn]] void fail_at(std::size_t pos, const std::string& message) const {
    throw InputError(message, SourceLocation{source_, pos > 0 ? line_of(text_, pos) : 0, 0});
  }

  std::string_view text_;
  std::string_view xml_;
  std::string_view appended_;
  std::string appended_encoding_;
  std::string source_;
  std::size_t header_bytes_ = 4;
  std::size_t n_points_ = 0;
  std::size_t n_grid_cells_ = 0;
  VtkDataSet out_;
};

const VtkArray* find(const std::vector<VtkArray>& arrays, std::string_view name) {
  for (const VtkArray& a : arrays) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

}  // namespace

std::vector<std::int64_t> VtkCells::points_of(std::size_t c) const {
  const std::int64_t a = c == 0 ? 0 : offsets[c - 1];
  return {connectivity.begin() + a, connectivity.begin() + offsets[c]};
}

const VtkArray* VtkDataSet::find_point_array(std::string_view name) const {
  return find(point_data, name);
}
const VtkArray* VtkDataSet::find_cell_array(std::string_view name) const {
  return find(cell_data, name);
}

std::size_t VtkDataSet::n_cells() const {
  if (type == "UnstructuredGrid") return cells.size();
  return verts.size() + lines.size() + polys.size();
}

VtkDataSet parse_vtk_xml(std::string_view bytes, const std::string& source) {
  return Reader(bytes, source).read();
}

VtkDataSet read_vtk_xml(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot open VTK file", SourceLocation{file.string(), 0, 0});
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_vtk_xml(ss.str(), file.string());
}

}  // namespace frazil::io
