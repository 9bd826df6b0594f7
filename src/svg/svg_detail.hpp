// Helpers shared by the SVG sources; not part of the public API.
#pragma once

#include <cstddef>
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <string_view>

#include "flourish/svg.hpp"

namespace flourish::svg {

// The file path a URL names (relative as given, %-escapes decoded, "file:" taken off); empty
// for a fragment of the same document, data: and any other scheme (references.cpp).
std::string url_file(std::string_view url);

// A straight segment as a cubic (controls at a third and two thirds).
Segment line_segment(Vec2 from, Vec2 to);

// Style sheets, read one way by the reader (which matches rules) and the colour inverter
// (which rewrites them), so that an inverted sheet declares what the original did.
// The text of a <style> element: its direct text and CDATA children, in order.
std::string style_text(const pugi::xml_node& style);
// The sheet without its /* comments */.
std::string without_css_comments(std::string_view css);
// Where the block opened at `open` (a '{') closes: its matching '}', counting nested
// blocks, or text.size() for a block that never closes.
std::size_t css_block_end(std::string_view text, std::size_t open);

// Reads an SVG number at `pos` (sign, digits, fraction, exponent; "1e-3", ".5", "-.5"),
// moving `pos` past it; none (and `pos` unmoved) when there is none or it is not finite.
std::optional<double> scan_number(std::string_view text, std::size_t& pos);

// The path that `d` draws up to its first error, as SVG renderers draw it (librsvg too):
// all of it when it has none. Never throws.
Path parse_path_prefix(std::string_view d);

// How often the pieces of `path` cross one another (its subpaths together, each closed as a
// fill closes it, a curve by its control polygon), counted up to `limit`. The work done
// (pieces filed, pairs tested) is taken from `work`; when it runs out (pieces crowded into a
// few places), `limit` and `work` 0. Affine maps keep the count. It bounds the work of a
// sweep-line tessellator such as Cairo's, which librsvg runs on every path it draws (for
// its extents): a path of n pieces crossing k times costs about (n + k) log n.
std::size_t crossings(const Path& path, std::size_t limit, std::size_t& work);

}  // namespace flourish::svg
