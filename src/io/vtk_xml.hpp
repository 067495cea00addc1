#pragma once
// Internal helper of the VTK XML writers (VTK file formats, "XML File Formats": DataArray
// elements with format ascii | binary | appended; header_type="UInt64"; binary data is the byte
// count as a UInt64 followed by the raw little-endian values, base64-encoded as a whole;
// appended data sits after '_' in <AppendedData encoding="raw">, with offset = position after
// the '_').

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "io/vtk_fields.hpp"

namespace frazil::io::detail {

template <class T>
constexpr std::string_view vtk_type_name() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  if constexpr (std::is_same_v<T, float>) return "Float32";
  if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
}

class XmlDataWriter {
 public:
  explicit XmlDataWriter(VtkEncoding encoding) : encoding_(encoding) {}

  // Appends one <DataArray> element (with its data inline, or its offset into the appended
  // block) to `xml`, indented by `indent` spaces.
  template <class T>
  void array(std::string& xml, int indent, std::string_view name, std::span<const T> values,
             int components) {
    write(xml, indent, vtk_type_name<T>(), name, components, values.data(),
          values.size() * sizeof(T), values.size(), [&](std::string& out, std::size_t i) {
            if constexpr (std::is_floating_point_v<T>) {
              append_real(out, static_cast<double>(values[i]));
            } else {
              out += std::to_string(static_cast<long long>(values[i]));
            }
          });
  }
  // Every field of `fields` (scalars, vectors, ints), checking each has `count` entries.
  void fields(std::string& xml, int indent, const FieldSet& fields, std::size_t count,
              std::string_view where);
  // The <AppendedData> block (empty string unless the encoding is appended).
  std::string appended_block() const;
  VtkEncoding encoding() const { return encoding_; }

 private:
  template <class F>
  void write(std::string& xml, int indent, std::string_view type, std::string_view name,
             int components, const void* data, std::size_t bytes, std::size_t count,
             F&& ascii_value);
  static void append_real(std::string& out, double v);
  void open_tag(std::string& xml, int indent, std::string_view type, std::string_view name,
                int components, std::string_view format);

  VtkEncoding encoding_;
  std::string appended_;
};

}  // namespace frazil::io::detail

#include "io/vtk_xml_impl.hpp"
