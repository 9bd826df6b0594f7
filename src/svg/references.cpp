// The files librsvg may open while drawing a document: what its references name, at any
// depth, checked before librsvg is given the document.
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "../io/read_file.hpp"
#include "flourish/error.hpp"
#include "flourish/svg.hpp"
#include "svg_detail.hpp"
#include "svg_xml.hpp"

namespace flourish::svg {
namespace {

namespace fs = std::filesystem;

// Documents read to look for their own references, and files named in all: beyond these a
// drawing is refused rather than half checked.
constexpr std::size_t kMaxReferencedDocuments = 100;
constexpr std::size_t kMaxReferencedFiles = 10000;

// The value of a hexadecimal digit, or -1.
int hex_digit(char c) {
  return c >= '0' && c <= '9'   ? c - '0'
         : c >= 'a' && c <= 'f' ? c - 'a' + 10
         : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                : -1;
}

// `s` in lower case (ASCII: URL schemes and CSS names are).
std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return std::string(s);
}

// The file path a URL names, relative paths as given; empty for a fragment of this document,
// data: and any scheme but file:.
std::string file_of(std::string_view url) {
  std::string u = trim(url);
  if (u.size() >= 2 && (u.front() == '"' || u.front() == '\'') && u.back() == u.front()) {
    u = u.substr(1, u.size() - 2);
  }
  // As a URL parser reads it (WHATWG, librsvg's): tabs and line breaks dropped, a backslash
  // a slash, the scheme in any case, "file:", "file://" and "file://localhost/" alike.
  std::erase_if(u, [](char c) { return c == '\t' || c == '\n' || c == '\r'; });
  std::replace(u.begin(), u.end(), '\\', '/');
  if (const auto cut = u.find_first_of("#?"); cut != std::string::npos) u.erase(cut);
  if (u.empty()) return {};
  std::string lower = lowered(u);
  if (lower.starts_with("file:")) {
    u.erase(0, 5);
    lower.erase(0, 5);
    if (lower.starts_with("//localhost/")) {
      u.erase(0, 11);
    } else if (lower.starts_with("//")) {
      u.erase(0, 2);
    }
  } else {
    const auto colon = u.find(':');
    const auto slash = u.find('/');
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash)) return {};
  }
  std::string decoded;  // %20 and the like, as a URL resolver reads them
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (u[i] == '%' && i + 2 < u.size() && hex_digit(u[i + 1]) >= 0 && hex_digit(u[i + 2]) >= 0) {
      decoded += static_cast<char>(hex_digit(u[i + 1]) * 16 + hex_digit(u[i + 2]));
      i += 2;
    } else {
      decoded += u[i];
    }
  }
  return decoded;
}

}  // namespace

std::string url_file(std::string_view url) { return file_of(url); }

namespace {

// CSS text with its escapes decoded ("\\2e " a '.', "\\x" an x), as a search for "url(" and
// "@import" needs it.
std::string css_plain(std::string_view css) {
  std::string out;
  out.reserve(css.size());
  for (std::size_t i = 0; i < css.size(); ++i) {
    if (css[i] != '\\' || i + 1 >= css.size()) {
      out += css[i];
      continue;
    }
    std::size_t j = i + 1, digits = 0;
    std::uint32_t cp = 0;
    while (j < css.size() && digits < 6 && hex_digit(css[j]) >= 0) {
      cp = cp * 16 + static_cast<std::uint32_t>(hex_digit(css[j]));
      ++j, ++digits;
    }
    if (digits == 0) {
      out += css[j];
      i = j;
      continue;
    }
    if (j < css.size() && (css[j] == ' ' || css[j] == '\t' || css[j] == '\n')) ++j;
    out += cp < 0x80 ? static_cast<char>(cp) : '?';
    i = j - 1;
  }
  return out;
}

// The URLs of CSS text: url(...) and @import "..." / @import url(...), in any case, escapes
// decoded.
void css_urls(std::string_view raw, std::vector<std::string>& out) {
  const std::string plain = css_plain(raw);
  const std::string folded = lowered(plain);
  const std::string_view css = plain;
  const std::string_view find_in = folded;
  auto find = [&](std::string_view what, std::size_t from) { return find_in.find(what, from); };
  for (std::size_t at = find("url(", 0); at != std::string_view::npos; at = find("url(", at + 4)) {
    const std::size_t end = css.find(')', at + 4);
    if (end == std::string_view::npos) break;
    out.emplace_back(css.substr(at + 4, end - at - 4));
  }
  for (std::size_t at = find("@import", 0); at != std::string_view::npos;
       at = find("@import", at + 7)) {
    std::size_t i = at + 7;
    while (i < css.size() && (css[i] == ' ' || css[i] == '\t' || css[i] == '\n')) ++i;
    if (i < css.size() && (css[i] == '"' || css[i] == '\'')) {
      const std::size_t end = css.find(css[i], i + 1);
      if (end != std::string_view::npos) out.emplace_back(css.substr(i + 1, end - i - 1));
    }
  }
}

class Scanner {
 public:
  explicit Scanner(const fs::path& base) {
    std::error_code ec;
    base_ = fs::weakly_canonical(fs::absolute(base, ec), ec);
  }

  // Checks every file that `text` (a document or a style sheet, `name` in messages, in folder
  // `dir`) names, and looks into those that are documents or style sheets; `top` for the
  // document the caller has read itself.
  void scan(std::string_view text, const std::string& name, const fs::path& dir, bool css,
            bool top = false) {
    std::vector<std::string> urls;
    if (css) {
      css_urls(text, urls);
    } else {
      std::string plain;
      try {
        plain = svg_text(std::string(text), name);
      } catch (const LimitError&) {
        throw;  // librsvg would inflate a gzip bomb
      } catch (const InputError&) {
        return;  // not readable as SVG: librsvg will not draw from it either
      }
      xml::Parsed parsed;
      try {
        parsed = xml::parse(plain, name);
      } catch (const InputError&) {
        return;
      }
      // A document the drawing shows (an <image> of an SVG) is drawn by librsvg as the
      // drawing is: held to the reader's limits (crossings, fan-out, text size), read as
      // librsvg draws it (what is only malformed in it is librsvg's to meet).
      if (!top) {
        try {
          read_svg(plain, name, {.lenient = true});
        } catch (const LimitError&) {
          throw;
        } catch (const InputError&) {
        }
      }
      collect(parsed.doc, urls);
    }
    for (const std::string& url : urls) {
      const std::string file = file_of(url);
      if (file.empty()) continue;
      const fs::path path = (fs::path(file).is_absolute() ? fs::path(file) : dir / file);
      check(path.lexically_normal(), name, file);
    }
  }

  std::vector<fs::path> files() && { return std::move(files_); }

 private:
  static void collect(const pugi::xml_node& root, std::vector<std::string>& urls) {
    for (pugi::xml_node node = root.first_child(); node; node = xml::next_under(node, root)) {
      if (node.type() == pugi::node_element) {
        for (const pugi::xml_attribute& a : node.attributes()) {
          const std::string_view n = a.name();
          const std::string_view v = a.value();
          if (n == "href" || n.ends_with(":href")) {
            urls.emplace_back(v);
          } else if (v.find("url(") != std::string_view::npos) {
            css_urls(v, urls);
          }
        }
        if (xml::local_name(node) == "style") {
          std::string sheet;  // every text and CDATA child, as a style sheet is read
          for (pugi::xml_node t = node.first_child(); t; t = t.next_sibling()) {
            if (t.type() == pugi::node_pcdata || t.type() == pugi::node_cdata) sheet += t.value();
          }
          css_urls(sheet, urls);
        }
      }
    }
  }

  void check(const fs::path& path, const std::string& name, const std::string& shown) {
    if (!seen_.insert(path.string()).second) return;
    if (seen_.size() > kMaxReferencedFiles) {
      throw InputError(name, "",
                       "names more than " + std::to_string(kMaxReferencedFiles) +
                           " files (images, style sheets, documents)");
    }
    if (!io::within_canonical(path, base_))
      return;  // librsvg opens nothing outside the base folder
    // Only what would stall a reader is refused: a folder, a missing or unreadable file is
    // one librsvg fails to load and draws without.
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0 || S_ISDIR(status.st_mode)) return;
    if (std::string why = io::not_regular(status); !why.empty()) {
      throw InputError(name, "", "it names \"" + printable(shown, 200) + "\", which " + why);
    }
    files_.push_back(path);
    const std::string ext = lowered(path.extension().string());
    static const std::set<std::string> kImages{".png", ".jpg", ".jpeg", ".gif", ".webp",
                                               ".bmp", ".tif", ".tiff", ".ico"};
    if (kImages.count(ext) != 0) return;  // an image: nothing in it names a file
    const bool css = ext == ".css";
    std::string head;
    try {
      head = io::read_regular_file(path, path.string(), kMaxSvgBytes, "too large");
    } catch (const InputError&) {
      return;  // unreadable or too large to be a document librsvg would load
    }
    const bool document = is_gzip(head) || trim(head.substr(0, 512)).starts_with('<');
    if (!css && !document) return;
    if (++documents_ > kMaxReferencedDocuments) {
      throw InputError(name, "",
                       "names more than " + std::to_string(kMaxReferencedDocuments) +
                           " documents and style sheets in all");
    }
    scan(head, path.string(), path.parent_path(), css);
  }

  fs::path base_;
  std::set<std::string> seen_;
  std::vector<fs::path> files_;
  std::size_t documents_ = 0;
};

}  // namespace

std::vector<fs::path> referenced_files(std::string_view text, const std::string& name,
                                       const fs::path& base_dir) {
  Scanner scanner(base_dir.empty() ? fs::path(".") : base_dir);
  scanner.scan(text, name, base_dir.empty() ? fs::path(".") : base_dir, false, true);
  return std::move(scanner).files();
}

}  // namespace flourish::svg
