// Structure check of a .msh file before Gmsh reads it (msh_precheck.hpp). The layouts are those
// of the Gmsh reference manual, "MSH file format" (4.1) and "Legacy formats" (2.2); in binary
// files an "int" is 4 bytes, a "size_t" 8 and a "double" 8, little-endian.

#include "mesh_gmsh/msh_precheck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/error.hpp"

namespace frazil::mesh_gmsh {

namespace {

// The number of nodes of a Gmsh element type (the manual's list), or 0 for another type.
int nodes_per_element(std::int64_t type) {
  static constexpr std::array<int, 32> kNodes = {0,  2,  3,  4,  4, 8, 6,  5,  3,  6, 9,
                                                 10, 27, 18, 14, 1, 8, 20, 15, 13, 9, 10,
                                                 12, 15, 15, 21, 4, 5, 6,  20, 35, 56};
  if (type >= 1 && type <= 31) return kNodes[static_cast<std::size_t>(type)];
  if (type == 92) return 64;
  if (type == 93) return 125;
  return 0;
}

// What a value is, for messages; formatted only when an error is reported, so that reading a
// large mesh does not format a string per number.
struct What {
  const char* noun;
  std::int64_t index = 0;  // 1-based; 0 = a single item
  std::int64_t count = 0;
  std::string text() const {
    if (index == 0) return noun;
    return fmt::format("{} {} of {}", noun, index, count);
  }
};

class MshChecker {
 public:
  MshChecker(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  void check() {
    read_format();
    while (skip_space()) {
      section_.clear();
      const std::size_t start = pos_;
      const std::string line = read_line();
      if (line.empty() || line.front() != '$' || line.compare(0, 4, "$End") == 0) {
        fail(fmt::format("expected a section header ($Name), found '{}'", shorten(line)), start);
      }
      section_ = line.substr(1);
      section_start_ = start;
      if (section_ == "PhysicalNames") {
        read_physical_names();
      } else if (section_ == "Entities" && version_ == 4) {
        read_entities();
      } else if (section_ == "Nodes") {
        read_nodes();
      } else if (section_ == "Elements") {
        read_elements();
      } else {
        skip_section();
        continue;
      }
      expect_end();
    }
    section_.clear();
    if (!seen_nodes_) throw InputError("the file has no $Nodes section", SourceLocation{source_});
    if (!seen_elements_) {
      throw InputError("the file has no $Elements section", SourceLocation{source_});
    }
  }

 private:
  // --- errors -------------------------------------------------------------------------------

  // `message` at offset `at`, after the name of the section being read.
  [[noreturn]] void fail(const std::string& message, std::size_t at) const {
    fail_at(section_.empty() ? message : "$" + section_ + ": " + message, at);
  }

  [[noreturn]] void fail_at(const std::string& message, std::size_t at) const {
    if (binary_) {
      throw InputError(fmt::format("{} (byte {})", message, at), SourceLocation{source_});
    }
    // An offset taken before a token's leading blanks points at the token.
    std::size_t end = std::min(at, bytes_.size());
    while (end < bytes_.size() && is_space(bytes_[end])) ++end;
    if (end == bytes_.size()) end = std::min(at, bytes_.size());
    const auto line = 1 + std::count(bytes_.begin(), bytes_.begin() + end, '\n');
    const std::size_t line_start = bytes_.rfind('\n', end == 0 ? 0 : end - 1);
    const std::size_t column =
        end == 0 || line_start == std::string_view::npos ? end + 1 : end - line_start;
    throw InputError(message,
                     SourceLocation{source_, static_cast<int>(line), static_cast<int>(column)});
  }

  [[noreturn]] void truncated(const What& what) const {
    fail_at(fmt::format("truncated file: it ends inside ${}, before {}", section_, what.text()),
            bytes_.size());
  }

  // In a binary section, the data ends early if its end marker comes where data should.
  void refuse_early_end(const std::string& message) const {
    const std::string marker = "\n$End" + section_;
    if (binary_ && bytes_.compare(pos_, marker.size(), marker) == 0) fail(message, pos_);
  }

  static std::string shorten(std::string_view text) {
    std::string out(text.substr(0, 40));
    for (char& c : out) {
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
    }
    return text.size() > 40 ? out + "..." : out;
  }

  // --- ASCII --------------------------------------------------------------------------------

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

  // Skips blanks and line ends; false at the end of the data.
  bool skip_space() {
    while (pos_ < bytes_.size() && is_space(bytes_[pos_])) ++pos_;
    return pos_ < bytes_.size();
  }

  // The rest of the line without its line end (and trailing blanks); moves past the line end.
  std::string read_line() {
    const std::size_t end = std::min(bytes_.find('\n', pos_), bytes_.size());
    std::string_view line = bytes_.substr(pos_, end - pos_);
    while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
    pos_ = std::min(end + 1, bytes_.size());
    return std::string(line);
  }

  std::string_view token(const What& what) {
    if (!skip_space()) truncated(what);
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !is_space(bytes_[pos_])) ++pos_;
    const std::string_view text = bytes_.substr(start, pos_ - start);
    if (text.front() == '$') {
      fail(fmt::format("expected {}, found '{}' (the section holds less than it declares)",
                       what.text(), shorten(text)),
           start);
    }
    return text;
  }

  std::int64_t ascii_integer(const What& what) {
    const std::string_view text = token(what);
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
      fail(fmt::format("expected {} (an integer), found '{}'", what.text(), shorten(text)),
           pos_ - text.size());
    }
    return value;
  }

  double ascii_real(const What& what) {
    const std::string_view text = token(what);
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
      fail(fmt::format("expected {} (a finite number), found '{}'", what.text(), shorten(text)),
           pos_ - text.size());
    }
    return value;
  }

  // --- binary -------------------------------------------------------------------------------

  template <class T>
  T binary_value(const What& what) {
    if (bytes_.size() - pos_ < sizeof(T)) truncated(what);
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }

  // --- fields of the current file's kind ----------------------------------------------------

  // A Gmsh "int" (tags, dimensions, types).
  std::int64_t int_field(const What& what) {
    return binary_ ? binary_value<std::int32_t>(what) : ascii_integer(what);
  }

  // A count or, in 4.1, a node or element tag ("size_t"); never negative.
  std::int64_t size_field(const What& what) {
    const std::size_t start = pos_;
    std::int64_t value = 0;
    if (!binary_) {
      value = ascii_integer(what);
    } else if (version_ == 4) {
      const std::uint64_t raw = binary_value<std::uint64_t>(what);
      if (raw > static_cast<std::uint64_t>(INT64_MAX))
        value = -1;
      else
        value = static_cast<std::int64_t>(raw);
    } else {
      value = binary_value<std::int32_t>(what);
    }
    if (value < 0) fail(fmt::format("{} is negative", what.text()), start);
    return value;
  }

  double real_field(const What& what) {
    if (!binary_) return ascii_real(what);
    const std::size_t start = pos_;
    const double value = binary_value<double>(what);
    if (!std::isfinite(value)) fail(fmt::format("{} is not a finite number", what.text()), start);
    return value;
  }

  // A count at the start of a 2.2 section: ASCII on its own line even in binary files.
  std::int64_t legacy_count(const What& what) {
    const bool binary = binary_;
    binary_ = false;
    const std::size_t start = pos_;
    const std::int64_t n = ascii_integer(what);
    binary_ = binary;
    if (n < 0) fail(fmt::format("{} is negative", what.text()), start);
    if (binary_) {  // the binary data starts after the line end
      while (pos_ < bytes_.size() && bytes_[pos_] != '\n') {
        if (!is_space(bytes_[pos_])) fail("expected a line end after the count", pos_);
        ++pos_;
      }
      if (pos_ == bytes_.size()) truncated(What{"the section's data"});
      ++pos_;
    }
    return n;
  }

  // --- sections -----------------------------------------------------------------------------

  void read_format() {
    const std::string first = read_line();
    if (first != "$MeshFormat") {
      throw InputError("not a Gmsh .msh file: the first line is not '$MeshFormat'",
                       SourceLocation{source_, 1});
    }
    if (pos_ == bytes_.size()) {
      throw InputError("truncated file: it ends inside $MeshFormat, before the version line",
                       SourceLocation{source_});
    }
    const std::string line = read_line();
    std::string version;
    int file_type = -1, data_size = 0;
    {
      char extra = 0;
      char v[16] = {};
      if (std::sscanf(line.c_str(), "%15s %d %d %c", v, &file_type, &data_size, &extra) != 3 ||
          (file_type != 0 && file_type != 1)) {
        throw InputError("malformed $MeshFormat line '" + shorten(line) +
                             "' (expected: version, 0 for ASCII or 1 for binary, data size)",
                         SourceLocation{source_, 2});
      }
      version = v;
    }
    if (version != "4.1" && version != "2.2") {
      throw InputError("unsupported .msh format version " + version +
                           " (frazil reads versions 4.1 and 2.2, ASCII or binary)",
                       SourceLocation{source_, 2});
    }
    if (data_size != 8) {
      throw InputError(
          fmt::format("$MeshFormat: data size {}; frazil reads files of data size 8", data_size),
          SourceLocation{source_, 2});
    }
    version_ = version == "4.1" ? 4 : 2;
    binary_ = file_type == 1;
    section_ = "MeshFormat";
    if (binary_) {
      const std::size_t at = pos_;
      if (binary_value<std::int32_t>(What{"the integer 1 of a binary file"}) != 1) {
        fail(
            "the integer after the version line is not 1: the file was written on a machine "
            "of another byte order, or is damaged",
            at);
      }
    }
    expect_end();
  }

  // "$End<section>" after optional blanks; anything else says the section holds more than it
  // declared, or the file was cut inside the marker.
  void expect_end() {
    const std::string marker = "$End" + section_;
    if (!skip_space()) truncated(What{marker.c_str()});
    const std::size_t start = pos_;
    const std::string line = read_line();
    if (line == marker) return;
    if (pos_ == bytes_.size() && marker.compare(0, line.size(), line) == 0) {
      truncated(What{marker.c_str()});
    }
    fail(fmt::format("expected '{}', found '{}'{}", marker, shorten(line),
                     line.front() == '$' ? ""
                                         : " (the section holds more than it declares, or its "
                                           "counts are wrong)"),
         start);
  }

  void skip_section() {
    const std::string marker = "\n$End" + section_;
    std::size_t at = pos_ == 0 ? 0 : pos_ - 1;
    for (;;) {
      at = bytes_.find(marker, at);
      if (at == std::string_view::npos) {
        fail(fmt::format("truncated file: the ${} section has no '$End{}'", section_, section_),
             bytes_.size());
      }
      const std::size_t after = at + marker.size();
      if (after == bytes_.size() || is_space(bytes_[after])) break;
      at = after;
    }
    pos_ = at + 1;
    read_line();
  }

  void read_physical_names() {
    const bool binary = binary_;  // the section is ASCII in binary files too
    binary_ = false;
    const std::int64_t n = size_field(What{"the number of physical names"});
    for (std::int64_t i = 1; i <= n; ++i) {
      const std::size_t at = pos_;
      const std::int64_t dim = ascii_integer(What{"the dimension of physical name", i, n});
      if (dim < 0 || dim > 3) {
        fail(fmt::format("physical name {} of {}: dimension {} is not 0, 1, 2 or 3", i, n, dim),
             at);
      }
      ascii_integer(What{"the tag of physical name", i, n});
      if (!skip_space() || bytes_[pos_] != '"') {
        fail(fmt::format("physical name {} of {}: expected a quoted name", i, n), pos_);
      }
      const std::size_t close = bytes_.find_first_of("\"\n", pos_ + 1);
      if (close == std::string_view::npos || bytes_[close] != '"') {
        fail(fmt::format("physical name {} of {}: the name has no closing quote", i, n), pos_);
      }
      pos_ = close + 1;
    }
    binary_ = binary;
  }

  void read_entities() {
    std::array<std::int64_t, 4> counts{};
    static constexpr std::array<const char*, 4> kKinds = {"point", "curve", "surface", "volume"};
    for (std::size_t dim = 0; dim < 4; ++dim) {
      counts[dim] = size_field(What{"the number of entities of each dimension"});
    }
    for (std::size_t dim = 0; dim < 4; ++dim) {
      const std::int64_t n = counts[dim];
      for (std::int64_t i = 1; i <= n; ++i) {
        int_field(What{kKinds[dim], i, n});
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) real_field(What{"a bounding box coordinate"});
        const std::int64_t n_physical = size_field(What{"a number of physical tags"});
        for (std::int64_t k = 0; k < n_physical; ++k) int_field(What{"a physical tag"});
        if (dim == 0) continue;
        const std::int64_t n_bounding = size_field(What{"a number of bounding entities"});
        for (std::int64_t k = 0; k < n_bounding; ++k) int_field(What{"a bounding entity tag"});
      }
    }
  }

  void check_entity_dimension(std::int64_t dim, std::size_t at) const {
    if (dim < 0 || dim > 3) fail(fmt::format("entity dimension {} is not 0-3", dim), at);
  }

  void add_node_tag(std::int64_t tag, std::int64_t min_tag, std::int64_t max_tag, std::size_t at) {
    if (tag < 1) fail(fmt::format("node tag {} is not >= 1", tag), at);
    if (version_ == 4 && (tag < min_tag || tag > max_tag)) {
      fail(fmt::format("node tag {} is outside the range {}-{} of the section's header", tag,
                       min_tag, max_tag),
           at);
    }
    node_tags_.push_back(tag);
  }

  void read_nodes() {
    if (seen_nodes_) fail("a second $Nodes section", section_start_);
    seen_nodes_ = true;
    if (version_ == 2) {
      read_legacy_nodes();
    } else {
      read_nodes_41();
    }
    std::sort(node_tags_.begin(), node_tags_.end());
    const auto twice = std::adjacent_find(node_tags_.begin(), node_tags_.end());
    if (twice != node_tags_.end()) {
      fail(fmt::format("node tag {} is used by two nodes", *twice), section_start_);
    }
  }

  void read_legacy_nodes() {
    const std::int64_t n = legacy_count(What{"the number of nodes"});
    for (std::int64_t i = 1; i <= n; ++i) {
      refuse_early_end(fmt::format("the section declares {} nodes and ends after {}", n, i - 1));
      const std::size_t at = pos_;
      add_node_tag(int_field(What{"the tag of node", i, n}), 0, 0, at);
      for (int k = 0; k < 3; ++k) real_field(What{"the coordinates of node", i, n});
    }
  }

  void read_nodes_41() {
    const std::int64_t n_blocks = size_field(What{"the number of node blocks"});
    const std::size_t count_at = pos_;
    const std::int64_t n = size_field(What{"the number of nodes"});
    const std::int64_t min_tag = size_field(What{"the smallest node tag"});
    const std::int64_t max_tag = size_field(What{"the largest node tag"});
    std::int64_t read = 0;
    for (std::int64_t b = 1; b <= n_blocks; ++b) {
      refuse_early_end(fmt::format("the header declares {} node blocks, the section ends after {}",
                                   n_blocks, b - 1));
      const std::size_t at = pos_;
      const std::int64_t dim = int_field(What{"the entity dimension of node block", b, n_blocks});
      check_entity_dimension(dim, at);
      int_field(What{"the entity tag of node block", b, n_blocks});
      const std::size_t parametric_at = pos_;
      const std::int64_t parametric =
          int_field(What{"the parametric flag of node block", b, n_blocks});
      if (parametric != 0 && parametric != 1) {
        fail(fmt::format("node block {} of {}: parametric flag {} is not 0 or 1", b, n_blocks,
                         parametric),
             parametric_at);
      }
      const std::size_t block_count_at = pos_;
      const std::int64_t in_block =
          size_field(What{"the number of nodes of node block", b, n_blocks});
      if (in_block > n - read) {
        fail(fmt::format("node block {} of {} holds {} nodes, more than are left of the {} "
                         "the header declares",
                         b, n_blocks, in_block, n),
             block_count_at);
      }
      for (std::int64_t i = 1; i <= in_block; ++i) {
        const std::size_t tag_at = pos_;
        add_node_tag(size_field(What{"the tag of node", read + i, n}), min_tag, max_tag, tag_at);
      }
      const int per_node = 3 + (parametric != 0 ? static_cast<int>(dim) : 0);
      for (std::int64_t i = 1; i <= in_block; ++i) {
        for (int k = 0; k < per_node; ++k) real_field(What{"the coordinates of node", read + i, n});
      }
      read += in_block;
    }
    if (read != n) {
      fail(fmt::format("the header declares {} nodes, its blocks hold {}", n, read), count_at);
    }
  }

  void check_element_nodes(std::int64_t type, std::int64_t element, std::size_t type_at) {
    const int n_nodes = nodes_per_element(type);
    if (n_nodes == 0) {
      fail(fmt::format("element {}: unknown Gmsh element type {} (the .msh format's types are "
                       "1-31, 92 and 93)",
                       element, type),
           type_at);
    }
  }

  void check_node_exists(std::int64_t tag, std::int64_t element, std::size_t at) const {
    if (!std::binary_search(node_tags_.begin(), node_tags_.end(), tag)) {
      fail(fmt::format("element {} refers to node {}, which is not in $Nodes", element, tag), at);
    }
  }

  void read_elements() {
    if (seen_elements_) fail("a second $Elements section", section_start_);
    if (!seen_nodes_) fail("the $Elements section comes before $Nodes", section_start_);
    seen_elements_ = true;
    if (version_ == 4) {
      read_elements_41();
    } else if (binary_) {
      read_legacy_binary_elements();
    } else {
      read_legacy_ascii_elements();
    }
  }

  void read_elements_41() {
    const std::int64_t n_blocks = size_field(What{"the number of element blocks"});
    const std::size_t count_at = pos_;
    const std::int64_t n = size_field(What{"the number of elements"});
    size_field(What{"the smallest element tag"});
    size_field(What{"the largest element tag"});
    std::int64_t read = 0;
    for (std::int64_t b = 1; b <= n_blocks; ++b) {
      refuse_early_end(fmt::format(
          "the header declares {} element blocks, the section ends after {}", n_blocks, b - 1));
      const std::size_t at = pos_;
      check_entity_dimension(int_field(What{"the entity dimension of element block", b, n_blocks}),
                             at);
      int_field(What{"the entity tag of element block", b, n_blocks});
      const std::size_t type_at = pos_;
      const std::int64_t type = int_field(What{"the element type of element block", b, n_blocks});
      const std::size_t block_count_at = pos_;
      const std::int64_t in_block =
          size_field(What{"the number of elements of element block", b, n_blocks});
      if (in_block > n - read) {
        fail(fmt::format("element block {} of {} holds {} elements, more than are left of the "
                         "{} the header declares",
                         b, n_blocks, in_block, n),
             block_count_at);
      }
      if (in_block > 0) check_element_nodes(type, read + 1, type_at);
      const int n_nodes = nodes_per_element(type);
      for (std::int64_t i = 1; i <= in_block; ++i) {
        const std::size_t tag_at = pos_;
        const std::int64_t tag = size_field(What{"the tag of element", read + i, n});
        if (tag < 1) fail(fmt::format("element tag {} is not >= 1", tag), tag_at);
        for (int k = 0; k < n_nodes; ++k) {
          const std::size_t node_at = pos_;
          check_node_exists(size_field(What{"a node of element", read + i, n}), tag, node_at);
        }
      }
      read += in_block;
    }
    if (read != n) {
      fail(fmt::format("the header declares {} elements, its blocks hold {}", n, read), count_at);
    }
  }

  // tag type n_tags tag... node...
  void read_legacy_ascii_elements() {
    const std::int64_t n = legacy_count(What{"the number of elements"});
    for (std::int64_t i = 1; i <= n; ++i) {
      const std::int64_t tag = ascii_integer(What{"the tag of element", i, n});
      const std::size_t type_at = pos_;
      const std::int64_t type = ascii_integer(What{"the type of element", i, n});
      check_element_nodes(type, tag, type_at);
      const std::size_t tags_at = pos_;
      const std::int64_t n_tags = ascii_integer(What{"the number of tags of element", i, n});
      if (n_tags < 0) fail(fmt::format("element {}: negative number of tags", tag), tags_at);
      for (std::int64_t k = 0; k < n_tags; ++k) ascii_integer(What{"a tag of element", i, n});
      for (int k = 0; k < nodes_per_element(type); ++k) {
        const std::size_t node_at = pos_;
        check_node_exists(ascii_integer(What{"a node of element", i, n}), tag, node_at);
      }
    }
  }

  // Blocks of (type, count, n_tags) then count x (tag, tag..., node...), all 4-byte ints.
  void read_legacy_binary_elements() {
    const std::int64_t n = legacy_count(What{"the number of elements"});
    std::int64_t read = 0;
    while (read < n) {
      refuse_early_end(fmt::format("the section declares {} elements and ends after {}", n, read));
      const std::size_t type_at = pos_;
      const std::int64_t type = int_field(What{"the type of element", read + 1, n});
      check_element_nodes(type, read + 1, type_at);
      const std::size_t count_at = pos_;
      const std::int64_t count = int_field(What{"the block size at element", read + 1, n});
      if (count < 1 || count > n - read) {
        fail(fmt::format("element block of {} elements at element {} of {}", count, read + 1, n),
             count_at);
      }
      const std::size_t tags_at = pos_;
      const std::int64_t n_tags = int_field(What{"the number of tags at element", read + 1, n});
      if (n_tags < 0) fail("negative number of tags", tags_at);
      for (std::int64_t i = 1; i <= count; ++i) {
        const std::int64_t tag = int_field(What{"the tag of element", read + i, n});
        for (std::int64_t k = 0; k < n_tags; ++k) int_field(What{"a tag of element", read + i, n});
        for (int k = 0; k < nodes_per_element(type); ++k) {
          const std::size_t node_at = pos_;
          check_node_exists(int_field(What{"a node of element", read + i, n}), tag, node_at);
        }
      }
      read += count;
    }
  }

  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int version_ = 0;  // 4 (4.1) or 2 (2.2)
  bool binary_ = false;
  std::string section_;  // the section being read, without '$'
  std::size_t section_start_ = 0;
  bool seen_nodes_ = false, seen_elements_ = false;
  std::vector<std::int64_t> node_tags_;  // sorted once $Nodes is read
};

}  // namespace

void precheck_msh(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) throw InputError("the mesh file is empty", SourceLocation{source});
  MshChecker(bytes, source).check();
}

void precheck_msh_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot open the mesh file", SourceLocation{file.string()});
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError("cannot read the mesh file", SourceLocation{file.string()});
  precheck_msh(bytes, file.string());
}

}  // namespace frazil::mesh_gmsh
