// The files librsvg may open while drawing a document: what its references name, at any
// depth, checked before librsvg is given the document.
#include <algorithm>
#include <cctype>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "../io/read_file.hpp"
#include "flourish/error.hpp"
#include "flourish/svg.hpp"
#include "svg_xml.hpp"

namespace flourish::svg {
namespace {

namespace fs = std::filesystem;

// Documents read to look for their own references, and files named in all: beyond these a
// drawing is refused rather than half checked.
constexpr std::size_t kMaxReferencedDocuments = 100;
constexpr std::size_t kMaxReferencedFiles = 10000;

bool within(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(dir.empty() ? "." : dir, ec), ec);
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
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
  if (const auto cut = u.find_first_of("#?"); cut != std::string::npos) u.erase(cut);
  if (u.empty()) return {};
  if (u.rfind("file://", 0) == 0) {
    u.erase(0, 7);
  } else {
    const auto colon = u.find(':');
    const auto slash = u.find('/');
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash)) return {};
  }
  std::string decoded;  // %20 and the like, as a URL resolver reads them
  for (std::size_t i = 0; i < u.size(); ++i) {
    auto hex = [](char c) {
      return c >= '0' && c <= '9'   ? c - '0'
             : c >= 'a' && c <= 'f' ? c - 'a' + 10
             : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                    : -1;
    };
    if (u[i] == '%' && i + 2 < u.size() && hex(u[i + 1]) >= 0 && hex(u[i + 2]) >= 0) {
      decoded += static_cast<char>(hex(u[i + 1]) * 16 + hex(u[i + 2]));
      i += 2;
    } else {
      decoded += u[i];
    }
  }
  return decoded;
}

// The URLs of CSS text: url(...) and @import "..." / @import url(...).
void css_urls(std::string_view css, std::vector<std::string>& out) {
  for (std::size_t at = css.find("url("); at != std::string_view::npos;
       at = css.find("url(", at + 4)) {
    const std::size_t end = css.find(')', at + 4);
    if (end == std::string_view::npos) break;
    out.emplace_back(css.substr(at + 4, end - at - 4));
  }
  for (std::size_t at = css.find("@import"); at != std::string_view::npos;
       at = css.find("@import", at + 7)) {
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
  explicit Scanner(fs::path base) : base_(std::move(base)) {}

  // Checks every file that `text` (a document or a style sheet, `name` in messages, in folder
  // `dir`) names, and looks into those that are documents or style sheets.
  void scan(std::string_view text, const std::string& name, const fs::path& dir, bool css) {
    std::vector<std::string> urls;
    if (css) {
      css_urls(text, urls);
    } else {
      std::string plain;
      try {
        plain = svg_text(std::string(text), name);
      } catch (const InputError&) {
        return;  // not readable as SVG: librsvg will not draw from it either
      }
      xml::Parsed parsed;
      try {
        parsed = xml::parse(plain, name);
      } catch (const InputError&) {
        return;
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
    for (pugi::xml_node node = root.first_child(); node;) {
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
        if (xml::local_name(node) == "style") css_urls(node.child_value(), urls);
      }
      // Document order, without recursion (a deep document is no deep stack).
      if (node.first_child()) {
        node = node.first_child();
        continue;
      }
      while (node && !node.next_sibling() && node != root) node = node.parent();
      if (!node || node == root) break;
      node = node.next_sibling();
    }
  }

  void check(const fs::path& path, const std::string& name, const std::string& shown) {
    if (!within(path, base_)) return;  // librsvg opens nothing outside the base folder
    if (!seen_.insert(path.string()).second) return;
    if (seen_.size() > kMaxReferencedFiles) {
      throw InputError(name, "",
                       "names more than " + std::to_string(kMaxReferencedFiles) +
                           " files (images, style sheets, documents)");
    }
    if (std::string why = io::not_a_regular_file(path); !why.empty()) {
      throw InputError(name, "", "it names \"" + printable(shown, 200) + "\", which " + why);
    }
    std::error_code ec;
    if (!fs::exists(path, ec)) return;  // librsvg draws without it
    files_.push_back(path);
    const std::string ext = [&] {
      std::string e = path.extension().string();
      std::transform(e.begin(), e.end(), e.begin(),
                     [](unsigned char c) { return std::tolower(c); });
      return e;
    }();
    static const std::set<std::string> kImages{".png", ".jpg", ".jpeg", ".gif", ".webp",
                                               ".bmp", ".tif", ".tiff", ".ico"};
    if (kImages.count(ext) != 0) return;  // an image: nothing in it names a file
    const bool css = ext == ".css";
    std::string head =
        io::read_regular_file(path, path.string(), kMaxSvgBytes, "the file is larger than 64 MB");
    const bool document = is_gzip(head) || trim(head.substr(0, 512)).starts_with('<');
    if (!css && !document) return;  // an image: nothing in it names a file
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
  scanner.scan(text, name, base_dir.empty() ? fs::path(".") : base_dir, false);
  return std::move(scanner).files();
}

}  // namespace flourish::svg
