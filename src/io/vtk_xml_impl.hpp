#pragma once
// Template part of XmlDataWriter (vtk_xml.hpp).

#include <cstring>

#include "io/base64.hpp"

namespace frazil::io::detail {

template <class F>
void XmlDataWriter::write(std::string& xml, int indent, std::string_view type,
                          std::string_view name, int components, const void* data,
                          std::size_t bytes, std::size_t count, F&& ascii_value) {
  const std::uint64_t header = bytes;
  const auto* raw = static_cast<const std::byte*>(data);
  switch (encoding_) {
    case VtkEncoding::ascii: {
      open_tag(xml, indent, type, name, components, "ascii");
      xml += ">\n";
      xml.append(static_cast<std::size_t>(indent + 2), ' ');
      for (std::size_t i = 0; i < count; ++i) {
        if (i > 0) xml += (i % 9 == 0) ? std::string("\n") + std::string(indent + 2, ' ') : " ";
        ascii_value(xml, i);
      }
      xml += "\n";
      xml.append(static_cast<std::size_t>(indent), ' ');
      xml += "</DataArray>\n";
      break;
    }
    case VtkEncoding::base64: {
      open_tag(xml, indent, type, name, components, "binary");
      xml += ">\n";
      xml.append(static_cast<std::size_t>(indent + 2), ' ');
      // One base64 stream over header + data (what vtkXMLDataParser expects uncompressed).
      std::string block(sizeof header + bytes, '\0');
      std::memcpy(block.data(), &header, sizeof header);
      if (bytes > 0) std::memcpy(block.data() + sizeof header, raw, bytes);
      base64_append(std::as_bytes(std::span<const char>(block.data(), block.size())), xml);
      xml += "\n";
      xml.append(static_cast<std::size_t>(indent), ' ');
      xml += "</DataArray>\n";
      break;
    }
    case VtkEncoding::appended: {
      open_tag(xml, indent, type, name, components, "appended");
      xml += std::string(" offset=\"") + std::to_string(appended_.size()) + "\"/>\n";
      appended_.append(reinterpret_cast<const char*>(&header), sizeof header);
      if (bytes > 0) appended_.append(reinterpret_cast<const char*>(raw), bytes);
      break;
    }
  }
}

}  // namespace frazil::io::detail
