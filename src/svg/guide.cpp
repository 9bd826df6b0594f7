// Guide drawings: the structural curves, no-draw regions and artwork of an SVG.
#include "flourish/guide.hpp"

#include <algorithm>
#include <cctype>

#include "flourish/error.hpp"
#include "svg_detail.hpp"
#include "svg_xml.hpp"

namespace flourish::svg {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool is_curve_layer(std::string_view label) {
  const std::string l = lower(label);
  return l == "curve" || l == "curves";
}

bool is_no_draw_layer(std::string_view label) {
  const std::string l = lower(label);
  return l == "no-draw" || l == "no_draw" || l == "nodraw" || l == "no draw";
}

bool is_curve_id(std::string_view id) { return id.starts_with("curve"); }

// Layers nest: an item belongs to a curves or no-draw layer when any layer holding it is one
// (the same subtree strip_geometry removes). Illustrator writes layers as groups with the
// layer's name as id: those count too.
bool in_layer(const Item& item, bool (*is)(std::string_view)) {
  auto named = [&](const std::string& l) { return is(l); };
  return std::any_of(item.layers.begin(), item.layers.end(), named) ||
         std::any_of(item.group_ids.begin(), item.group_ids.end(), named);
}

bool is_curve_group(std::string_view id) { return is_curve_layer(id) || is_curve_id(id); }

std::string describe(const Item& item) {
  std::string s = "<" + item.tag;
  if (!item.id.empty()) s += " id=\"" + item.id + "\"";
  return s + "> on line " + std::to_string(item.line);
}

// Removes what the guide uses as geometry, leaving its artwork: layers labelled as curves or
// no-draw, and elements whose id marks them as curves.
void strip_geometry(pugi::xml_node node, const std::string& inkscape) {
  for (pugi::xml_node child = node.first_child(); child;) {
    pugi::xml_node next = child.next_sibling();
    if (child.type() == pugi::node_element) {
      const bool layer =
          std::string_view(child.attribute((inkscape + ":groupmode").c_str()).value()) == "layer";
      const std::string_view label = child.attribute((inkscape + ":label").c_str()).value();
      const std::string_view id = child.attribute("id").value();
      const bool group = xml::local_name(child) == "g";
      if ((layer && (is_curve_layer(label) || is_no_draw_layer(label))) || is_curve_id(id) ||
          (group && is_no_draw_layer(id))) {
        node.remove_child(child);
      } else {
        strip_geometry(child, inkscape);
      }
    }
    child = next;
  }
}

}  // namespace

bool looks_like_svg(std::string_view text) {
  pugi::xml_document doc;
  const auto r = doc.load_buffer(text.data(), std::min<std::size_t>(text.size(), kMaxSvgBytes),
                                 pugi::parse_default, pugi::encoding_utf8);
  return r && xml::local_name(doc.document_element()) == "svg";
}

Guide read_guide(std::string_view text, const std::string& name, const ReadOptions& options) {
  Guide g;
  g.document = read_svg(text, name, options);
  for (const Item& item : g.document.items) {
    if (in_layer(item, is_curve_group) || is_curve_id(item.id)) {
      if (item.path.empty()) {
        // Text or an image in the curve layer has no geometry to follow.
        const std::string msg =
            name + ": " + describe(item) + " is in the curves layer but is not a path: skipped";
        if (options.strict) throw InputError(name, "line " + std::to_string(item.line), msg);
        g.document.warnings.push_back(msg);
        continue;
      }
      for (const Subpath& sub : item.path) {
        GuideCurve c;
        c.id = item.id;
        c.line = item.line;
        c.stroke = item.stroke;
        c.stroke_width = item.stroked() ? item.stroke_width : 0.0;
        Vec2 at = sub.start;
        for (const Segment& s : sub.segments) {
          c.beziers.push_back({at, s.c1, s.c2, s.to});
          at = s.to;
        }
        if (sub.closed && at != sub.start) {
          const Segment back = line_segment(at, sub.start);
          c.beziers.push_back({at, back.c1, back.c2, back.to});
        }
        c.closed = sub.closed;
        if (usable_beziers(c.beziers).empty()) {
          const std::string msg =
              name + ": " + describe(item) + " holds a curve of no length (a lone point): skipped";
          if (options.strict) throw InputError(name, "line " + std::to_string(item.line), msg);
          g.document.warnings.push_back(msg);
          continue;
        }
        g.curves.push_back(std::move(c));
      }
    } else if (in_layer(item, is_no_draw_layer)) {
      if (!item.filled() || item.path.empty()) {
        const std::string msg = name + ": " + describe(item) +
                                " is in the no-draw layer but has no fill: skipped (give it a "
                                "fill to make it a no-draw region)";
        if (options.strict) throw InputError(name, "line " + std::to_string(item.line), msg);
        g.document.warnings.push_back(msg);
        continue;
      }
      if (flattened_size(item.path, kGuideTolerance) > kMaxGuidePolygonPoints) {
        throw InputError(name, "line " + std::to_string(item.line),
                         describe(item) + " in the no-draw layer would take more than " +
                             std::to_string(kMaxGuidePolygonPoints) +
                             " points to outline (is it drawn at a huge size?)");
      }
      for (auto& ring : flatten(item.path, kGuideTolerance)) {
        if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
        if (ring.size() < 3) continue;
        g.no_draw.push_back({item.id, item.line, std::move(ring)});
      }
    } else {
      ++g.artwork_items;
    }
  }
  if (g.artwork_items > 0) {
    xml::Parsed parsed = xml::parse(text, name);
    pugi::xml_node root = parsed.doc.document_element();
    strip_geometry(root, xml::prefix_for(root, xml::kInkscapeNs, "inkscape"));
    g.artwork_svg = xml::serialize(parsed.doc);
  }
  return g;
}

Guide load_guide(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  return read_guide(xml::read_file(path, name), name, options);
}

}  // namespace flourish::svg
