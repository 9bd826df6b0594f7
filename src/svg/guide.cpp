// Guide drawings: the structural curves, no-draw regions and artwork of an SVG.
//
// What is a curve, a no-draw region or artwork is decided twice, the same way: once on the
// items the reader gives (by the groups holding them as they are drawn, through use too),
// once on the XML when the artwork document is made. Both follow these rules:
// - a group names what it holds: a layer by its label (its id when unlabelled), another
//   container (g, a, switch, svg, symbol, use) by its id;
// - a name beginning with "curve" (any case) marks curves; "no-draw" (also no_draw, nodraw,
//   "no draw", any case) marks no-draw regions; one beginning with "region" or "density"
//   marks density regions (by these names alone, with a selection by id too);
// - an element whose own id begins with "curve" is a curve, and so is every clone of it.
// The artwork document keeps every element (so that clones of geometry drawn elsewhere, and
// switches, still draw as the reader saw them) and makes the marked ones transparent: an
// element's own opacity reaches its content and every clone of it, and nothing else.
// A selection by id (GuideSelection) replaces these rules: the curves and no-draw regions are
// what it names, and the artwork is what it names as no-draw, the rest made invisible.
#include "flourish/guide.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include "flourish/error.hpp"
#include "flourish/limits.hpp"
#include "svg_detail.hpp"
#include "svg_xml.hpp"

namespace flourish::svg {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool marks_curves(std::string_view name) { return lower(name).starts_with("curve"); }

bool marks_no_draw(std::string_view name) {
  const std::string l = lower(name);
  return l == "no-draw" || l == "no_draw" || l == "nodraw" || l == "no draw";
}

bool marks_regions(std::string_view name) {
  const std::string l = lower(name);
  return l.starts_with("region") || l.starts_with("density");
}

bool is_group_tag(std::string_view tag) {
  return tag == "g" || tag == "a" || tag == "switch" || tag == "svg" || tag == "symbol" ||
         tag == "use";
}

std::string describe(const Item& item) {
  std::string s = "<" + item.tag;
  if (!item.id.empty()) s += " id=\"" + item.id + "\"";
  return s + "> on line " + std::to_string(item.line);
}

// Makes what the guide uses as geometry transparent, leaving its artwork (the rules at the
// top).
void hide_geometry(pugi::xml_node node, const std::string& inkscape,
                   const std::set<std::string, std::less<>>& regions) {
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    const std::string_view id = child.attribute("id").value();
    const std::string_view tag = xml::local_name(child);
    bool geometry;
    if (tag == "g" &&
        std::string_view(child.attribute((inkscape + ":groupmode").c_str()).value()) == "layer") {
      const pugi::xml_attribute label = child.attribute((inkscape + ":label").c_str());
      const std::string_view name = label ? std::string_view(label.value()) : id;
      geometry = marks_curves(name) || marks_no_draw(name) || marks_regions(name);
    } else {
      geometry =
          marks_curves(id) || (is_group_tag(tag) && (marks_no_draw(id) || marks_regions(id)));
    }
    geometry = geometry || regions.contains(id);
    if (geometry) {
      child.remove_attribute("opacity");
      pugi::xml_attribute style = child.attribute("style");
      if (!style) style = child.append_attribute("style");
      style.set_value((std::string(style.value()) + xml::kHiddenGeometry).c_str());
    }
    hide_geometry(child, inkscape, regions);
  }
}

// The ids that the <use> elements among the shown ones (or inside them) refer to: what shown
// clones draw. One step only: a clone inside the original of a shown clone is not followed.
void referenced_by_uses(pugi::xml_node node, const std::set<std::string, std::less<>>& shown,
                        std::set<std::string, std::less<>>& out, bool inside_shown = false) {
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    const bool in = inside_shown || shown.contains(std::string_view(child.attribute("id").value()));
    if (in && xml::local_name(child) == "use") {
      std::string_view href = child.attribute("xlink:href").value();
      if (href.empty()) href = child.attribute("href").value();
      if (href.starts_with("#")) out.emplace(href.substr(1));
    }
    referenced_by_uses(child, shown, out, in);
  }
}

// What a selection's artwork document shows: the elements named in `shown` (with what they
// hold), every other drawn element made invisible. Visibility, unlike display and opacity, a
// child may turn back on, so the ancestors of a shown element can stay in the tree. What
// only draws through a reference (defs, symbols, clips, masks, patterns, markers) is left as
// it is, and so is an element a shown clone draws (`cloned`): it inherits the hidden
// visibility of its parents where it stands, and the clone's where the clone draws it.
void show_only(pugi::xml_node node, const std::set<std::string, std::less<>>& shown,
               const std::set<std::string, std::less<>>& cloned) {
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    const std::string_view tag = xml::local_name(child);
    if (tag == "defs" || tag == "symbol" || tag == "clipPath" || tag == "mask" ||
        tag == "pattern" || tag == "marker" || tag == "style" || tag == "title" || tag == "desc" ||
        tag == "metadata" || tag.ends_with("Gradient") || tag == "filter") {
      continue;
    }
    const std::string_view id = child.attribute("id").value();
    const bool chosen = shown.contains(id);
    if (!chosen && cloned.contains(id)) continue;
    pugi::xml_attribute style = child.attribute("style");
    if (!style) style = child.append_attribute("style");
    style.set_value(
        (std::string(style.value()) + (chosen ? ";visibility:visible" : ";visibility:hidden"))
            .c_str());
    if (!chosen) show_only(child, shown, cloned);
  }
}

// Hides the elements named in `ids` wherever they stand (density regions' outlines inside a
// group shown as artwork).
void hide_named(pugi::xml_node node, const std::set<std::string, std::less<>>& ids) {
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_element) continue;
    if (ids.contains(std::string_view(child.attribute("id").value()))) {
      pugi::xml_attribute style = child.attribute("style");
      if (!style) style = child.append_attribute("style");
      style.set_value((std::string(style.value()) + ";visibility:hidden").c_str());
    }
    hide_named(child, ids);
  }
}

// What a selection names, each id once, for quick tests; throws for an id in both lists.
struct Chosen {
  std::set<std::string, std::less<>> curves, no_draw, regions;
};

Chosen chosen_ids(const GuideSelection& selection, const std::string& name) {
  Chosen c;
  c.curves.insert(selection.curves.begin(), selection.curves.end());
  c.no_draw.insert(selection.no_draw.begin(), selection.no_draw.end());
  c.regions.insert(selection.regions.begin(), selection.regions.end());
  for (const std::string& id : c.curves) {
    if (c.no_draw.contains(id)) {
      throw InputError(name, "id \"" + id + "\"",
                       "selected both as a curve and as a no-draw region; choose one");
    }
  }
  for (const std::string& id : c.regions) {
    if (c.curves.contains(id) || c.no_draw.contains(id)) {
      throw InputError(name, "id \"" + id + "\"",
                       std::string("selected both as a density region and as ") +
                           (c.curves.contains(id) ? "a curve" : "a no-draw region") +
                           "; choose one");
    }
  }
  return c;
}

// Every id of the selection names an element of the drawing (one that draws nothing, hidden
// or empty, then adds nothing).
void check_found(const pugi::xml_document& doc, const GuideSelection& selection,
                 const std::string& name) {
  std::set<std::string, std::less<>> found;
  for (const pugi::xpath_node& n : doc.select_nodes("//*[@id]")) {
    found.emplace(n.node().attribute("id").value());
  }
  auto check = [&](const std::vector<std::string>& ids, const char* as) {
    for (const std::string& id : ids) {
      if (id.empty() || !found.contains(id)) {
        throw InputError(
            name, "id \"" + id + "\"",
            std::string("selected as ") + as + ", but no element of the drawing has this id");
      }
    }
  };
  check(selection.curves, "a curve");
  check(selection.no_draw, "a no-draw region");
  check(selection.regions, "a density region");
}

}  // namespace

Guide read_guide(std::string_view text, const std::string& name, const ReadOptions& options,
                 const GuideSelection& selection) {
  if (is_gzip(text)) {
    return read_guide(svg_text(std::string(text), name), name, options, selection);
  }
  Guide g;
  g.document = read_svg(text, name, options);
  const Document& doc = g.document;
  const bool by_id = !selection.empty();
  const Chosen chosen = chosen_ids(selection, name);
  // Chosen by id, the tree is read once, for the ids and then for the artwork document.
  std::optional<xml::Parsed> tree;
  if (by_id || !selection.regions.empty()) {
    tree = xml::parse(text, name);
    check_found(tree->doc, selection, name);
  }
  auto skip = [&](const Item& item, const std::string& why) {
    const std::string msg = describe(item) + " " + why;
    if (options.strict) {
      throw InputError(name, "line " + std::to_string(item.line),
                       msg + " (--strict makes this an error)");
    }
    g.document.warnings.push_back({"guide-element-skipped", name + ": " + msg});
  };
  // What each group marks, itself or through the groups holding it (a group comes after
  // the group holding it). Chosen by id, the nearest group named decides, and a clone's copy
  // of a group is not the group.
  std::vector<std::uint8_t> marks(doc.groups.size(), 0);
  // Density regions by their groups' names in either case (a clone's copy included).
  std::vector<std::uint8_t> in_regions(doc.groups.size(), 0);
  constexpr std::uint8_t kCurves = 1, kNoDraw = 2;
  for (std::size_t i = 0; i < doc.groups.size(); ++i) {
    const Group& gr = doc.groups[i];
    const std::uint8_t inherited = gr.parent == kNoGroup ? 0 : marks[gr.parent];
    in_regions[i] = (gr.parent != kNoGroup && in_regions[gr.parent]) || marks_regions(gr.name) ||
                    (!gr.cloned && !gr.id.empty() && chosen.regions.contains(gr.id));
    if (by_id) {
      const bool own = !gr.cloned && !gr.id.empty();
      marks[i] = own && chosen.curves.contains(gr.id)    ? kCurves
                 : own && chosen.no_draw.contains(gr.id) ? kNoDraw
                                                         : inherited;
    } else {
      marks[i] = inherited | (marks_curves(gr.name) ? kCurves : 0) |
                 (marks_no_draw(gr.name) ? kNoDraw : 0);
    }
  }
  std::size_t outline_points = 0;
  // Flattens `item`'s outline within the polygon budget shared by no-draw and regions.
  auto outline = [&](const Item& item, const char* as) {
    // Bounded before flattening: a shape drawn huge, or many of them, cannot take memory
    // beyond the scene's polygon limits.
    outline_points += flattened_size(item.path, kGuideTolerance);
    if (outline_points > kMaxGuidePolygons * kMaxGuidePolygonPoints ||
        g.no_draw.size() + g.regions.size() + item.path.size() > kMaxGuidePolygons) {
      throw InputError(name, "line " + std::to_string(item.line),
                       describe(item) + ": the no-draw and density regions would be more than " +
                           std::to_string(kMaxGuidePolygons) + " polygons of at most " +
                           std::to_string(kMaxGuidePolygonPoints) + " points");
    }
    std::vector<std::vector<Vec2>> rings;
    for (auto& ring : flatten(item.path, kGuideTolerance)) {
      if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
      if (ring.size() < 3) continue;
      if (ring.size() > kMaxGuidePolygonPoints) {
        throw InputError(name, "line " + std::to_string(item.line),
                         describe(item) + " as " + as + " takes " + std::to_string(ring.size()) +
                             " points to outline; at most " +
                             std::to_string(kMaxGuidePolygonPoints));
      }
      rings.push_back(std::move(ring));
    }
    return rings;
  };
  for (const Item& item : doc.items) {
    const bool own_id = !item.cloned || item.id != item.source_id;
    if ((item.group != kNoGroup && in_regions[item.group]) ||
        (own_id && chosen.regions.contains(item.id))) {
      if (item.path.empty()) {
        skip(item, "is a density region's outline but is not a shape: skipped");
        continue;
      }
      // One region a shape: its rings joined into one even-odd ring, each closed and the
      // first point again after it, so that the joins, walked both ways, cross nothing.
      std::vector<Vec2> joined;
      for (const std::vector<Vec2>& ring : outline(item, "a density region")) {
        joined.insert(joined.end(), ring.begin(), ring.end());
        joined.push_back(ring.front());
      }
      if (joined.size() > kMaxGuidePolygonPoints) {
        throw InputError(name, "line " + std::to_string(item.line),
                         describe(item) + " as a density region takes " +
                             std::to_string(joined.size()) + " points to outline; at most " +
                             std::to_string(kMaxGuidePolygonPoints));
      }
      if (joined.size() < 4) {
        skip(item, "is a density region's outline but encloses no area: skipped");
        continue;
      }
      g.regions.push_back({item.id, item.line, std::move(joined)});
      continue;
    }
    const std::uint8_t m = item.group == kNoGroup ? 0 : marks[item.group];
    bool curve = marks_curves(item.source_id) || (m & kCurves) != 0;
    bool no_draw = !curve && (m & kNoDraw) != 0;
    if (by_id) {
      // The element's own id first (a clone's copy of an element is not the element, unless
      // the clone is of it alone and so carries the clone's id), then the nearest group
      // named; the rest takes no part.
      const bool own = !item.cloned || item.id != item.source_id;
      curve = own && chosen.curves.contains(item.id);
      no_draw = own && chosen.no_draw.contains(item.id);
      if (!curve && !no_draw) {
        curve = m == kCurves;
        no_draw = m == kNoDraw;
      }
      if (!curve && !no_draw) continue;
      if (no_draw) {
        // Drawn as artwork: its ink (a stroke, text, an image, a clone) keeps clear, and a
        // filled shape's area besides, as a polygon.
        ++g.artwork_items;
        g.artwork_texts += item.tag == "text" ? 1 : 0;
        if (item.path.empty() || !item.filled()) continue;
      }
    }
    if (curve) {
      if (item.path.empty()) {
        skip(item, "is among the curves but is not a path: skipped");
        continue;
      }
      for (const Subpath& sub : item.path) {
        // The scene's limit for one curve, said here before the curve is copied.
        if (sub.segments.size() > kMaxCurvePoints * 100) {
          throw InputError(name, "line " + std::to_string(item.line),
                           "a curve of more than " + std::to_string(kMaxCurvePoints * 100) +
                               " segments (the scene's limit for one curve)");
        }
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
          skip(item, "holds a curve of no length (a lone point): skipped");
          continue;
        }
        g.curves.push_back(std::move(c));
      }
    } else if (no_draw) {
      if (item.path.empty()) {
        skip(item,
             "is in the no-draw layer but is not a shape: skipped (draw the region as a "
             "filled shape)");
        continue;
      }
      if (!item.filled()) {
        skip(item,
             "is in the no-draw layer but has no fill: skipped (give it a fill to make it "
             "a no-draw region)");
        continue;
      }
      for (auto& ring : outline(item, "a no-draw region")) {
        g.no_draw.push_back({item.id, item.line, std::move(ring)});
      }
    } else {
      ++g.artwork_items;
      g.artwork_texts += item.tag == "text" ? 1 : 0;
    }
  }
  if (g.artwork_items > 0) {
    if (!tree) tree = xml::parse(text, name);
    xml::Parsed& parsed = *tree;
    pugi::xml_node root = parsed.doc.document_element();
    if (by_id) {
      std::set<std::string, std::less<>> cloned;
      referenced_by_uses(root, chosen.no_draw, cloned);
      // The root too: an original a clone draws, left unstyled, inherits it.
      pugi::xml_attribute style = root.attribute("style");
      if (!style) style = root.append_attribute("style");
      style.set_value((std::string(style.value()) + ";visibility:hidden").c_str());
      show_only(root, chosen.no_draw, cloned);
      hide_named(root, chosen.regions);
    } else {
      hide_geometry(root, xml::prefix_for(root, xml::kInkscapeNs, "inkscape"), chosen.regions);
    }
    xml::resolve_switches(root, xml::languages(options.language));
    g.artwork_svg = xml::serialize(parsed.doc);
  }
  return g;
}

Guide load_guide(const std::filesystem::path& path, const ReadOptions& options,
                 const GuideSelection& selection) {
  const std::string name = path.string();
  return read_guide(xml::read_file(path, name), name, options, selection);
}

}  // namespace flourish::svg
