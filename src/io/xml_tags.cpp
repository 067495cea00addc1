// Tag scanner for simple XML (see xml_tags.hpp).

#include "io/xml_tags.hpp"

#include <algorithm>
#include <cctype>

#include "core/error.hpp"

namespace frazil::io {

namespace {

bool is_space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

std::string decode_entities(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static constexpr std::pair<std::string_view, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool matched = false;
    for (const auto& [entity, c] : kEntities) {
      if (s.substr(i, entity.size()) == entity) {
        out += c;
        i += entity.size() - 1;
        matched = true;
        break;
      }
    }
    if (!matched) out += '&';
  }
  return out;
}

}  // namespace

std::optional<std::string> XmlTag::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes) {
    if (k == key) return v;
  }
  return std::nullopt;
}

std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

int line_of(std::string_view text, std::size_t pos) {
  pos = std::min(pos, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::optional<XmlTag> next_xml_tag(std::string_view text, std::size_t pos,
                                   const std::string& source) {
  const auto fail = [&](std::size_t at, const std::string& message) {
    throw InputError(message, SourceLocation{source, line_of(text, at), 0});
  };
  while (true) {
    pos = text.find('<', pos);
    if (pos == std::string_view::npos) return std::nullopt;
    if (text.substr(pos, 4) == "<!--") {
      const std::size_t e = text.find("-->", pos + 4);
      if (e == std::string_view::npos) fail(pos, "XML comment does not end");
      pos = e + 3;
      continue;
    }
    if (text.substr(pos, 2) == "<?") {
      const std::size_t e = text.find("?>", pos + 2);
      if (e == std::string_view::npos) fail(pos, "XML declaration does not end");
      pos = e + 2;
      continue;
    }
    break;
  }
  XmlTag tag;
  tag.begin = pos;
  std::size_t i = pos + 1;
  if (i < text.size() && text[i] == '/') {
    tag.closing = true;
    ++i;
  }
  const std::size_t name_start = i;
  while (i < text.size() && !is_space(text[i]) && text[i] != '>' && text[i] != '/') ++i;
  tag.name = std::string(text.substr(name_start, i - name_start));
  if (tag.name.empty()) fail(pos, "XML tag without a name");
  while (true) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size()) fail(pos, "XML tag <" + tag.name + " does not close");
    if (text[i] == '>') {
      tag.end = i + 1;
      return tag;
    }
    if (text[i] == '/') {
      if (i + 1 >= text.size() || text[i + 1] != '>') fail(i, "expected '/>' in <" + tag.name);
      tag.self_closing = true;
      tag.end = i + 2;
      return tag;
    }
    const std::size_t key_start = i;
    while (i < text.size() && !is_space(text[i]) && text[i] != '=' && text[i] != '>') ++i;
    const std::string key(text.substr(key_start, i - key_start));
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size() || text[i] != '=')
      fail(i, "attribute " + key + " of <" + tag.name + "> has no value");
    ++i;
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size() || (text[i] != '"' && text[i] != '\'')) {
      fail(i, "attribute " + key + " of <" + tag.name + "> is not quoted");
    }
    const char quote = text[i];
    const std::size_t value_end = text.find(quote, i + 1);
    if (value_end == std::string_view::npos) fail(i, "attribute " + key + " does not end");
    tag.attributes.emplace_back(key, decode_entities(text.substr(i + 1, value_end - i - 1)));
    i = value_end + 1;
  }
}

}  // namespace frazil::io
