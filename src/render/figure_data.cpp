#include "render/figure_data.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace frazil::render {

const CellField* Snapshot::find_field(std::string_view name) const {
  for (const auto& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string snapshot_file_name(double time) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshot_%012.6f.txt", time);
  return buf;
}

namespace {

void check_token(const std::string& s, const std::string& what) {
  if (s.empty() || s.find_first_of(" \t\r\n") != std::string::npos) {
    throw InputError("figure data: " + what + " '" + s + "' must be one word (no spaces)");
  }
}

// Tokens of a text file with their line and column, for messages.
class Tokens {
 public:
  Tokens(std::string text, std::string source)
      : text_(std::move(text)), source_(std::move(source)) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string_view word(const char* what) {
    skip_space();
    if (pos_ >= text_.size()) fail(std::string("unexpected end of file, expected ") + what);
    const std::size_t a = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      ++pos_;
      ++col_;
    }
    start_col_ = col_ - static_cast<int>(pos_ - a);
    return std::string_view(text_).substr(a, pos_ - a);
  }
  double number(const char* what) {
    const std::string_view w = word(what);
    double v = 0.0;
    const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size()) {
      fail(std::string("expected ") + what + ", got '" + std::string(w) + "'");
    }
    return v;
  }
  long count(const char* what, long max = 2000000000L) {
    const double v = number(what);
    if (v < 0 || v != static_cast<double>(static_cast<long>(v)) || v > static_cast<double>(max)) {
      fail(std::string(what) + " must be a whole number in [0, " + std::to_string(max) + "]");
    }
    return static_cast<long>(v);
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(message, SourceLocation{source_, line_, start_col_});
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
      ++pos_;
    }
  }
  std::string text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
  int start_col_ = 1;
};

}  // namespace

void write_snapshot(const std::filesystem::path& path, const Snapshot& s) {
  s.mesh.validate();
  s.particles.validate();
  s.contacts.validate();
  for (const auto& f : s.fields) {
    check_token(f.name, "field name");
    check_token(f.unit, "unit of field " + f.name);
    if (f.values.size() != static_cast<std::size_t>(s.mesh.n_cells())) {
      throw InputError("figure data: field " + f.name + " has " + std::to_string(f.values.size()) +
                       " values for " + std::to_string(s.mesh.n_cells()) + " cells");
    }
  }
  check_token(s.particle_quantity, "particle quantity");
  check_token(s.particle_unit, "particle unit");
  check_token(s.force_unit, "force unit");
  const bool has_value = s.particle_quantity != "-";
  if (has_value && s.particles.value.size() != s.particles.size()) {
    throw InputError("figure data: particle quantity " + s.particle_quantity +
                     " given but the particles have no values");
  }

  std::ostringstream out;
  out.precision(9);
  out << "frazil-figure-data 1\ntime " << s.time << "\n";
  out << "points " << s.mesh.points.size() << "\n";
  for (const auto& p : s.mesh.points) out << p[0] << ' ' << p[1] << '\n';
  out << "cells " << s.mesh.n_cells() << "\n";
  for (Index c = 0; c < s.mesh.n_cells(); ++c) {
    const Index a = s.mesh.offsets[static_cast<std::size_t>(c)];
    const Index b = s.mesh.offsets[static_cast<std::size_t>(c) + 1];
    out << (b - a);
    for (Index k = a; k < b; ++k) {
      out << ' ' << (s.mesh.vertices.empty() ? k : s.mesh.vertices[static_cast<std::size_t>(k)]);
    }
    out << '\n';
  }
  for (const auto& f : s.fields) {
    out << "field " << f.name << ' ' << f.unit << '\n';
    for (double v : f.values) out << v << '\n';
  }
  out << "particles " << s.particles.size() << ' ' << s.particle_quantity << ' ' << s.particle_unit
      << '\n';
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    out << s.particles.centre[i][0] << ' ' << s.particles.centre[i][1] << ' '
        << s.particles.radius[i];
    if (has_value) out << ' ' << s.particles.value[i];
    out << '\n';
  }
  out << "contacts " << s.contacts.size() << ' ' << s.force_unit << '\n';
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    out << s.contacts.a[i][0] << ' ' << s.contacts.a[i][1] << ' ' << s.contacts.b[i][0] << ' '
        << s.contacts.b[i][1] << ' ' << s.contacts.force[i] << '\n';
  }
  out << "end\n";

  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw RunError("cannot write figure data " + tmp.string());
    const std::string text = out.str();
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!f) throw RunError("cannot write figure data " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw RunError("cannot rename figure data to " + path.string() + ": " + ec.message());
}

Snapshot read_snapshot(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open figure data file", SourceLocation{path.string(), 0, 0});
  std::ostringstream ss;
  ss << in.rdbuf();
  Tokens t(ss.str(), path.string());
  if (t.word("header") != "frazil-figure-data") t.fail("not a frazil figure data file");
  if (t.count("format version") != 1) t.fail("unsupported figure data version (expected 1)");
  Snapshot s;
  if (t.word("'time'") != "time") t.fail("expected 'time'");
  s.time = t.number("time");
  s.mesh.offsets = {0};
  while (true) {
    const std::string key(t.word("a block name or 'end'"));
    if (key == "end") break;
    if (key == "points") {
      const long n = t.count("number of points");
      s.mesh.points.resize(static_cast<std::size_t>(n));
      for (auto& p : s.mesh.points) p = {t.number("x"), t.number("y")};
    } else if (key == "cells") {
      const long m = t.count("number of cells");
      for (long c = 0; c < m; ++c) {
        const long k = t.count("polygon size", 1000000);
        for (long j = 0; j < k; ++j) {
          const long v = t.count("point index");
          if (static_cast<std::size_t>(v) >= s.mesh.points.size()) {
            t.fail("point index " + std::to_string(v) + " outside [0, " +
                   std::to_string(s.mesh.points.size()) + ")");
          }
          s.mesh.vertices.push_back(static_cast<Index>(v));
        }
        s.mesh.offsets.push_back(static_cast<Index>(s.mesh.vertices.size()));
      }
    } else if (key == "field") {
      CellField f;
      f.name = t.word("field name");
      f.unit = t.word("field unit");
      f.values.resize(static_cast<std::size_t>(s.mesh.n_cells()));
      for (auto& v : f.values) v = t.number("a cell value");
      s.fields.push_back(std::move(f));
    } else if (key == "particles") {
      const long n = t.count("number of particles");
      s.particle_quantity = t.word("particle quantity");
      s.particle_unit = t.word("particle unit");
      const bool has_value = s.particle_quantity != "-";
      for (long i = 0; i < n; ++i) {
        const double x = t.number("x");
        const double y = t.number("y");
        s.particles.centre.push_back({x, y});
        s.particles.radius.push_back(t.number("radius"));
        if (has_value) s.particles.value.push_back(t.number("particle value"));
      }
    } else if (key == "contacts") {
      const long n = t.count("number of contacts");
      s.force_unit = t.word("force unit");
      for (long i = 0; i < n; ++i) {
        const double x0 = t.number("x0");
        const double y0 = t.number("y0");
        const double x1 = t.number("x1");
        const double y1 = t.number("y1");
        s.contacts.a.push_back({x0, y0});
        s.contacts.b.push_back({x1, y1});
        s.contacts.force.push_back(t.number("force"));
      }
    } else {
      t.fail("unknown block '" + key + "' (valid: points, cells, field, particles, contacts, end)");
    }
  }
  s.mesh.validate();
  s.particles.validate();
  s.contacts.validate();
  return s;
}

}  // namespace frazil::render
