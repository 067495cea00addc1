// Non-template part of the VTK XML DataArray writer (see vtk_xml.hpp).

#include "io/vtk_xml.hpp"

#include <cstdio>
#include <vector>

#include "core/error.hpp"

namespace frazil::io::detail {

void XmlDataWriter::append_real(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

void XmlDataWriter::open_tag(std::string& xml, int indent, std::string_view type,
                             std::string_view name, int components, std::string_view format) {
  xml.append(static_cast<std::size_t>(indent), ' ');
  xml += "<DataArray type=\"";
  xml += type;
  xml += "\" Name=\"";
  xml += name;
  xml += "\"";
  if (components > 1)
    xml += std::string(" NumberOfComponents=\"") + std::to_string(components) + "\"";
  xml += " format=\"";
  xml += format;
  xml += "\"";
}

void XmlDataWriter::fields(std::string& xml, int indent, const FieldSet& fields, std::size_t count,
                           std::string_view where) {
  auto check = [&](const std::string& name, std::size_t n) {
    if (n != count) {
      throw RunError(std::string("VTK output: ") + std::string(where) + " field '" + name +
                     std::string("' has ") + std::to_string(n) + std::string(" values, expected ") +
                     std::to_string(count));
    }
  };
  for (const ScalarField& f : fields.scalars) {
    check(f.name, f.values.size());
    array<double>(xml, indent, f.name, f.values, 1);
  }
  for (const VectorField& f : fields.vectors) {
    check(f.name, f.values.size());
    // Eigen::Vector3d is three contiguous doubles without padding.
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    const std::span<const double> flat(f.values.empty() ? nullptr : f.values.data()->data(),
                                       3 * f.values.size());
    array<double>(xml, indent, f.name, flat, 3);
  }
  for (const IntField& f : fields.ints) {
    check(f.name, f.values.size());
    array<std::int32_t>(xml, indent, f.name, f.values, 1);
  }
}

std::string XmlDataWriter::appended_block() const {
  if (encoding_ != VtkEncoding::appended) return {};
  std::string out = "  <AppendedData encoding=\"raw\">\n   _";
  out += appended_;
  out += "\n  </AppendedData>\n";
  return out;
}

}  // namespace frazil::io::detail
