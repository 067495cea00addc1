#pragma once
// A scanner over the tags of a simple XML text, enough for the VTK XML files and .pvd
// collections frazil writes and reads back (vtk_reader.hpp, pvd_reader.hpp): elements with
// double-quoted or single-quoted attributes, text between tags, the prolog "<?...?>" and
// comments "<!--...-->" skipped. No DTDs, CDATA or entities beyond &amp; &lt; &gt; &quot; &apos;
// (decoded in attribute values). The caller walks the tags in order and takes the text
// between two positions itself (VTK's appended data is not XML and must not be scanned).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace frazil::io {

struct XmlTag {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  bool closing = false;       // </name>
  bool self_closing = false;  // <name ... />
  std::size_t begin = 0;      // position of '<'
  std::size_t end = 0;        // position after '>'

  // The attribute's value, or nullopt.
  std::optional<std::string> attribute(std::string_view key) const;
};

// The next tag at or after `pos`, or nullopt at the end of the text. Throws InputError naming
// `source` and the line for a tag that does not close or a malformed attribute.
std::optional<XmlTag> next_xml_tag(std::string_view text, std::size_t pos,
                                   const std::string& source);

// `s` with & < > " written as entities: text and double-quoted attribute values of the XML and
// HTML frazil writes (pvd_collection.hpp, the clogging report).
std::string xml_escape(std::string_view s);

// The 1-based line of a position, for messages.
int line_of(std::string_view text, std::size_t pos);

}  // namespace frazil::io
