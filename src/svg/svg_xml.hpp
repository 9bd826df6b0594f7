// pugixml helpers for the SVG sources: parsing with positions for messages, names and
// namespaces. Private to src/svg/.
#pragma once

#include <filesystem>
#include <pugixml.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace flourish::svg::xml {

inline constexpr const char* kSvgNs = "http://www.w3.org/2000/svg";
inline constexpr const char* kInkscapeNs = "http://www.inkscape.org/namespaces/inkscape";
// What a guide's artwork document appends to the style of what the guide takes as geometry
// (its curves and no-draw regions), which must not draw as artwork.
inline constexpr const char* kHiddenGeometry = ";opacity:0 !important";
inline constexpr const char* kXlinkNs = "http://www.w3.org/1999/xlink";

struct Parsed {
  pugi::xml_document doc;
};

// Parses XML text (not expanding any entity but XML's five and character references; a
// DOCTYPE is skipped). Throws InputError naming `name` and line:column on malformed XML.
Parsed parse(std::string_view text, const std::string& name);

// Line numbers of offsets in a text, found by binary search over its line starts.
class Lines {
 public:
  explicit Lines(std::string_view text);
  // "line L:C" of a node parsed from the text (or "" when unknown).
  std::string where(const pugi::xml_node& node) const;
  int line(const pugi::xml_node& node) const;  // 0 when unknown

 private:
  std::vector<std::size_t> starts_;
};

// "line L:C" of a byte offset in `text`.
std::string line_column(std::string_view text, std::size_t offset);

// The node after `node` in document order among what `root` holds (its first child first),
// or none past the last: a walk without recursion, so a deep document is no deep stack.
pugi::xml_node next_under(const pugi::xml_node& node, const pugi::xml_node& root);

// The element name without its prefix.
std::string_view local_name(const pugi::xml_node& node);
// Whether an element is SVG's: no prefix (SVG files often omit xmlns), or a prefix bound to
// the SVG namespace.
bool in_svg_namespace(const pugi::xml_node& node);
// The prefix the root binds to namespace `uri`, or `fallback` when it binds none.
std::string prefix_for(const pugi::xml_node& root, const char* uri, const char* fallback);

// The user's languages from a ReadOptions::language list ("fr-CA, en"): lower case, as given
// ("fr-ca", "en"; a POSIX "fr_FR.UTF-8" as "fr"); "en" when the list names none. As SVG says,
// "fr" matches systemLanguage "fr" and "fr-CA", but "fr-CA" matches only "fr-CA".
std::vector<std::string> languages(std::string_view list);
// The first element child of a switch whose conditions hold for `languages`, as librsvg
// chooses (requiredExtensions and requiredFeatures never hold; systemLanguage holds when one
// of its tags is a user language or starts with one and '-'), or none.
pugi::xml_node switch_choice(const pugi::xml_node& node, const std::vector<std::string>& languages);
// Every switch under `root` reduced to its choice, whose conditions are dropped, so that
// librsvg draws what the reader chose whatever the process's locale.
void resolve_switches(pugi::xml_node root, const std::vector<std::string>& languages);

// The document as text: no XML declaration, no DOCTYPE, no indentation added.
std::string serialize(const pugi::xml_document& doc);

// Reads a whole file of at most 64 MB; InputError when missing, unreadable or larger.
std::string read_file(const std::filesystem::path& path, const std::string& name);

}  // namespace flourish::svg::xml
