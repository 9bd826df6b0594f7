#include "svg_xml.hpp"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <system_error>

#include "../io/read_file.hpp"
#include "../io/utf8.hpp"
#include "flourish/error.hpp"
#include "flourish/svg.hpp"

namespace flourish::svg::xml {

Parsed parse(std::string_view text, const std::string& name) {
  if (text.find('\0') != std::string_view::npos) {
    throw InputError(name, line_column(text, text.find('\0')),
                     "the file holds a NUL byte: not an SVG file");
  }
  Parsed out;
  // parse_default less nothing: no DOCTYPE node, so no entity is ever declared or expanded.
  const pugi::xml_parse_result result =
      out.doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw InputError(name, line_column(text, static_cast<std::size_t>(result.offset)),
                     std::string("malformed XML: ") + result.description());
  }
  if (!out.doc.document_element()) {
    throw InputError(name, "", "no root element: not an SVG file");
  }
  // What pugixml lets pass and an XML reader (librsvg's) refuses, said here at its place.
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = io::utf8_sequence(text, i);
    if (n == 0) {
      throw InputError(name, line_column(text, i),
                       "bytes that are not UTF-8: declare the file's encoding (UTF-8, UTF-16 or "
                       "ISO-8859-1) in its first line");
    }
    i += n;
  }
  for (pugi::xml_node node = out.doc.document_element(); node;) {
    const pugi::xml_attribute first = node.first_attribute();
    if (first && first.next_attribute()) {
      std::set<std::string_view> names;
      for (const pugi::xml_attribute& a : node.attributes()) {
        if (!names.insert(a.name()).second) {
          throw InputError(
              name, line_column(text, static_cast<std::size_t>(node.offset_debug())),
              "<" + std::string(node.name()) + ">: attribute " + a.name() + " given twice");
        }
      }
    }
    if (pugi::xml_node child = node.first_child(); child) {
      node = child;
      continue;
    }
    while (node && !node.next_sibling()) node = node.parent();
    if (node) node = node.next_sibling();
  }
  return out;
}

std::string line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return "line " + std::to_string(line) + ":" + std::to_string(offset - line_start + 1);
}

Lines::Lines(std::string_view text) {
  starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts_.push_back(i + 1);
  }
}

int Lines::line(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return 0;
  const auto it =
      std::upper_bound(starts_.begin(), starts_.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(it - starts_.begin());
}

std::string Lines::where(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return "";
  const int l = line(node);
  const std::size_t column =
      static_cast<std::size_t>(offset) - starts_[static_cast<std::size_t>(l - 1)] + 1;
  return "line " + std::to_string(l) + ":" + std::to_string(column);
}

pugi::xml_node next_under(const pugi::xml_node& node, const pugi::xml_node& root) {
  if (node.first_child()) return node.first_child();
  pugi::xml_node at = node;
  while (at && at != root && !at.next_sibling()) at = at.parent();
  return at && at != root ? at.next_sibling() : pugi::xml_node{};
}

std::string_view local_name(const pugi::xml_node& node) {
  const std::string_view n = node.name();
  const auto colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

bool in_svg_namespace(const pugi::xml_node& node) {
  const std::string_view n = node.name();
  const auto colon = n.find(':');
  if (colon == std::string_view::npos) return true;
  const std::string attr = "xmlns:" + std::string(n.substr(0, colon));
  for (pugi::xml_node up = node; up; up = up.parent()) {
    if (const pugi::xml_attribute a = up.attribute(attr.c_str())) {
      return std::string_view(a.value()) == kSvgNs;
    }
  }
  return false;
}

std::string prefix_for(const pugi::xml_node& root, const char* uri, const char* fallback) {
  for (const pugi::xml_attribute a : root.attributes()) {
    const std::string_view n = a.name();
    if (n.starts_with("xmlns:") && std::string_view(a.value()) == uri) {
      return std::string(n.substr(6));
    }
  }
  return fallback;
}

namespace {

std::string lower_trimmed(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

std::vector<std::string> split(std::string_view list, char by) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t end = std::min(list.find(by, start), list.size());
    out.push_back(lower_trimmed(list.substr(start, end - start)));
    start = end + 1;
  }
  return out;
}

}  // namespace

std::vector<std::string> languages(std::string_view list) {
  std::vector<std::string> out;
  for (std::string l : split(list, ',')) {
    l = l.substr(0, l.find_first_of("_.@"));
    if (!l.empty() && std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
  }
  if (out.empty()) out.push_back("en");
  return out;
}

pugi::xml_node switch_choice(const pugi::xml_node& node, const std::vector<std::string>& langs) {
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    if (!lower_trimmed(child.attribute("requiredExtensions").value()).empty()) continue;
    if (!lower_trimmed(child.attribute("requiredFeatures").value()).empty()) continue;
    if (const pugi::xml_attribute lang = child.attribute("systemLanguage")) {
      bool ok = false;
      for (const std::string& l : split(lang.value(), ',')) {
        for (const std::string& user : langs) {
          ok = ok || l == user || l.rfind(user + "-", 0) == 0;
        }
      }
      if (!ok) continue;
    }
    return child;
  }
  return {};
}

void resolve_switches(pugi::xml_node root, const std::vector<std::string>& langs) {
  // Top down, without recursion: a switch is reduced before anything inside it is looked at,
  // and the walk goes on only into what stays drawn. The children not chosen move into a
  // <defs> after the choice, undrawn but still there for a <use> or a paint that names one
  // of them (as the reader finds them).
  std::vector<pugi::xml_node> todo{root};
  while (!todo.empty()) {
    pugi::xml_node n = todo.back();
    todo.pop_back();
    if (n.type() != pugi::node_element) continue;
    if (local_name(n) == "switch" && in_svg_namespace(n)) {
      pugi::xml_node choice = switch_choice(n, langs);
      std::vector<pugi::xml_node> others;
      for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
        if (c.type() == pugi::node_element && c != choice) others.push_back(c);
      }
      if (!others.empty()) {
        const std::string prefix(n.name(), n.name() + (std::string_view(n.name()).size() - 6));
        pugi::xml_node defs = n.append_child((prefix + "defs").c_str());
        for (pugi::xml_node c : others) defs.append_move(c);
      }
      if (choice) {
        for (const char* a : {"systemLanguage", "requiredExtensions", "requiredFeatures"}) {
          choice.remove_attribute(a);
        }
        todo.push_back(choice);
      }
      continue;
    }
    for (pugi::xml_node c = n.last_child(); c; c = c.previous_sibling()) todo.push_back(c);
  }
}

std::string serialize(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "", pugi::format_raw | pugi::format_no_declaration);
  return out.str();
}

std::string read_file(const std::filesystem::path& path, const std::string& name) {
  return svg_text(io::read_regular_file(path, name, kMaxSvgBytes, "the file is larger than 64 MB"),
                  name);
}

}  // namespace flourish::svg::xml

namespace flourish::svg {

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

namespace {

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// UTF-16 text (after its byte-order mark) as UTF-8.
std::string from_utf16(std::string_view bytes, bool big_endian, const std::string& name) {
  std::string out;
  out.reserve(bytes.size());
  auto unit = [&](std::size_t i) -> std::uint32_t {
    const auto a = static_cast<unsigned char>(bytes[i]),
               b = static_cast<unsigned char>(bytes[i + 1]);
    return big_endian ? (a << 8) | b : (b << 8) | a;
  };
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) {
    std::uint32_t cp = unit(i);
    if (cp >= 0xD800 && cp <= 0xDBFF && i + 3 < bytes.size()) {
      const std::uint32_t low = unit(i + 2);
      if (low >= 0xDC00 && low <= 0xDFFF) {
        cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
        i += 2;
      }
    }
    if (cp >= 0xD800 && cp <= 0xDFFF) {
      throw InputError(name, "byte " + std::to_string(i), "broken UTF-16 (a lone surrogate)");
    }
    append_utf8(out, cp);
  }
  return out;
}

// The encoding an XML declaration at the start names, in lower case; empty when none.
std::string declared_encoding(std::string_view text) {
  if (!text.starts_with("<?xml")) return {};
  const std::size_t end = text.find("?>");
  const std::string_view decl = text.substr(0, end == std::string_view::npos ? 200 : end);
  const std::size_t at = decl.find("encoding");
  if (at == std::string_view::npos) return {};
  const std::size_t open = decl.find_first_of("\"'", at);
  if (open == std::string_view::npos) return {};
  const std::size_t close = decl.find(decl[open], open + 1);
  if (close == std::string_view::npos) return {};
  std::string e(decl.substr(open + 1, close - open - 1));
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Text in UTF-8, as the readers and librsvg (given flourish's rewritten document, which
// declares nothing) take it: UTF-16 by its byte-order mark and ISO-8859-1 (or ASCII) by its
// declaration are converted; another declared encoding is refused.
std::string as_utf8(std::string text, const std::string& name) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  if (text.size() >= 2 &&
      ((byte(0) == 0xFF && byte(1) == 0xFE) || (byte(0) == 0xFE && byte(1) == 0xFF))) {
    return from_utf16(std::string_view(text).substr(2), byte(0) == 0xFE, name);
  }
  const std::string encoding = declared_encoding(text);
  if (encoding.empty() || encoding == "utf-8" || encoding == "utf8") return text;
  if (encoding == "iso-8859-1" || encoding == "latin1" || encoding == "latin-1" ||
      encoding == "iso_8859-1" || encoding == "us-ascii" || encoding == "ascii") {
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (char c : text) append_utf8(out, static_cast<unsigned char>(c));
    return out;
  }
  // Bytes all below 0x80 read the same in any encoding that is a superset of ASCII (as
  // windows-1252 and the ISO-8859 family are): nothing to convert.
  if (std::all_of(text.begin(), text.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x80; })) {
    return text;
  }
  throw InputError(name, "line 1",
                   "the file is in the encoding \"" + printable(encoding, 40) +
                       "\", which flourish does not read (UTF-8, UTF-16 or ISO-8859-1)");
}

}  // namespace

std::string svg_text(std::string bytes, const std::string& name) {
  if (!is_gzip(bytes)) return as_utf8(std::move(bytes), name);
  // zlib's inflate with gzip framing (windowBits 15 + 16), output bounded as a plain file's
  // size is: a small file that inflates past the limit (a gzip bomb) stops at the limit.
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK) {
    throw InputError(name, "", "cannot decompress: zlib could not start");
  }
  std::string out;
  std::string chunk(std::size_t{1} << 16, '\0');
  z.next_in = reinterpret_cast<Bytef*>(bytes.data());
  z.avail_in = static_cast<uInt>(bytes.size());
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(chunk.size());
    status = inflate(&z, Z_NO_FLUSH);
    if (status != Z_OK && status != Z_STREAM_END) {
      const std::string why = status == Z_BUF_ERROR ? "it ends early (a truncated file?)"
                              : z.msg != nullptr    ? z.msg
                                                    : "corrupt data";
      const std::string at = std::to_string(z.total_in);
      inflateEnd(&z);
      throw InputError(name, "byte " + at, "cannot decompress the gzip data: " + why);
    }
    out.append(chunk.data(), chunk.size() - z.avail_out);
    if (out.size() > kMaxSvgBytes) {
      inflateEnd(&z);
      throw LimitError(name, "",
                       "the compressed file inflates to more than 64 MB, the limit of an SVG "
                       "file (a gzip bomb?)");
    }
    if (status == Z_OK && z.avail_in == 0 && z.avail_out != 0) {
      inflateEnd(&z);
      throw InputError(name, "byte " + std::to_string(z.total_in),
                       "cannot decompress the gzip data: it ends early (a truncated file?)");
    }
    // Members concatenated (as `cat a.gz b.gz` makes) are one file, as gzip -d reads them;
    // bytes after the last member that are not one are ignored, as gzip -d ignores them.
    if (status == Z_STREAM_END && z.avail_in >= 2 &&
        is_gzip(std::string_view(reinterpret_cast<const char*>(z.next_in), z.avail_in))) {
      if (inflateReset(&z) != Z_OK) break;
      status = Z_OK;
    }
  }
  inflateEnd(&z);
  // Once is what Inkscape writes; data still compressed after it would make each layer a new
  // 64 MB, so it is refused rather than inflated again.
  if (is_gzip(out)) {
    throw InputError(name, "", "the file is compressed twice (gzip inside gzip): not an SVG file");
  }
  return as_utf8(std::move(out), name);
}

std::string normalized_svg(std::string_view text, const std::string& name,
                           const ReadOptions& options) {
  if (is_gzip(text)) return normalized_svg(svg_text(std::string(text), name), name, options);
  xml::Parsed parsed = xml::parse(text, name);
  xml::resolve_switches(parsed.doc.document_element(), xml::languages(options.language));
  return xml::serialize(parsed.doc);
}

}  // namespace flourish::svg
