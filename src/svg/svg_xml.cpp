#include "svg_xml.hpp"

#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "../io/read_file.hpp"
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

std::string svg_text(std::string bytes, const std::string& name) {
  if (!is_gzip(bytes)) return bytes;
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
      throw InputError(name, "",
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
  return out;
}

std::string normalized_svg(std::string_view text, const std::string& name,
                           const ReadOptions& options) {
  if (is_gzip(text)) return normalized_svg(svg_text(std::string(text), name), name, options);
  xml::Parsed parsed = xml::parse(text, name);
  xml::resolve_switches(parsed.doc.document_element(), xml::languages(options.language));
  return xml::serialize(parsed.doc);
}

}  // namespace flourish::svg
