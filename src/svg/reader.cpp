// The SVG geometry reader: pugixml's tree walked with SVG's rules for the viewport, use,
// symbols, transforms, units and the style cascade, producing svg::Document.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "flourish/error.hpp"
#include "flourish/limits.hpp"
#include "flourish/svg.hpp"
#include "svg_detail.hpp"
#include "svg_xml.hpp"

namespace flourish::svg {
namespace {

constexpr double kCssDpi = 96.0;
constexpr double kKappa = 0.5522847498307936;  // cubic control distance of a quarter circle
constexpr std::size_t kMaxVisits = 5000000;    // elements drawn, counting each use
constexpr std::size_t kMaxUses = 500000;       // use instances, as librsvg allows
constexpr std::size_t kMaxDocumentBytes = std::size_t{512} << 20;
constexpr std::size_t kMaxWork = 200000000;          // attribute bytes and style rules looked at
constexpr std::size_t kMaxCrossingWork = 256000000;  // pieces filed, pairs tested (crossings)

constexpr double kClipCrossingWeight = 1.0 / 20.0;  // see Reader::Drawn::add
// librsvg matches every style rule against every element, each class of a rule's selector
// against each of the element's classes: at about 3.5 ns a comparison, 1,000 rules of 1,000
// classes against ten elements of those 1,000 classes (10^10) took 35 s. At most this many.
constexpr double kMaxStyleMatching = 1e9;
const std::set<std::string_view> kShapes{"path", "rect",     "circle", "ellipse",
                                         "line", "polyline", "polygon"};
constexpr double kMaxFontSize = 1000000.0;  // px: text librsvg can lay out

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n\f");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n\f");
  return std::string(s.substr(b, e - b + 1));
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// What a length is relative to when it is a percentage.
enum class Axis { x, y, other };

// The style properties flourish reads, as they cascade.
struct Style {
  std::string fill = "black";
  std::string stroke = "none";
  std::string stroke_width = "1";
  FillRule fill_rule = FillRule::nonzero;
  LineJoin line_join = LineJoin::miter;
  LineCap line_cap = LineCap::butt;
  double miter_limit = 4.0;
  double fill_opacity = 1.0;
  bool visible = true;
  double font_size = 12.0;                           // computed, in px (librsvg's medium)
  std::string marker_start, marker_mid, marker_end;  // "url(#id)", or empty
  // Not inherited:
  double opacity = 1.0;  // product through the ancestors, applied to items
  std::string mask, clip_path;
};

struct CssRule {
  // A compound selector: an optional tag and id, and classes, all of which must match.
  std::string tag, id;
  std::vector<std::string> classes;
  int specificity = 0;
  std::size_t order = 0;
  // Shared by every selector of its rule: a block is stored once however many list it.
  std::shared_ptr<const std::vector<std::pair<std::string, std::string>>> declarations;
};

std::vector<std::pair<std::string, std::string>> parse_declarations(std::string_view text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t end = text.find(';', i);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view decl = text.substr(i, end - i);
    const auto colon = decl.find(':');
    if (colon != std::string_view::npos) {
      std::string name = lower(trim(decl.substr(0, colon)));
      std::string value = trim(decl.substr(colon + 1));
      const auto bang = value.find("!important");
      if (bang != std::string::npos) value = trim(value.substr(0, bang));
      if (!name.empty()) out.emplace_back(std::move(name), std::move(value));
    }
    i = end + 1;
  }
  return out;
}

// The rules of <style> sheets that flourish can match: compound selectors of a tag, an id
// and classes. Selectors with combinators, attributes or pseudo-classes are left out (they
// say nothing about geometry, only paint). @-rules are skipped whole.
}  // namespace

std::string style_text(const pugi::xml_node& style) {
  std::string text;
  for (pugi::xml_node t = style.first_child(); t; t = t.next_sibling()) {
    if (t.type() == pugi::node_pcdata || t.type() == pugi::node_cdata) text += t.value();
  }
  return text;
}

std::string without_css_comments(std::string_view css) {
  std::string text;
  for (std::size_t i = 0; i < css.size();) {
    if (css.compare(i, 2, "/*") == 0) {
      const auto end = css.find("*/", i + 2);
      i = end == std::string_view::npos ? css.size() : end + 2;
    } else {
      text += css[i++];
    }
  }
  return text;
}

std::size_t css_block_end(std::string_view text, std::size_t open) {
  int depth = 0;
  std::size_t close = open;
  for (; close < text.size(); ++close) {
    if (text[close] == '{') ++depth;
    if (text[close] == '}' && --depth == 0) break;
  }
  return close;
}

namespace {

void parse_stylesheet(std::string_view css, std::vector<CssRule>& rules) {
  const std::string text = without_css_comments(css);
  std::size_t i = 0;
  while (i < text.size()) {
    const auto open = text.find('{', i);
    if (open == std::string::npos) break;
    const std::string prelude = trim(std::string_view(text).substr(i, open - i));
    // The matching close brace (an @-rule's block may nest).
    const std::size_t close = css_block_end(text, open);
    const std::string body = text.substr(open + 1, std::min(close, text.size()) - open - 1);
    i = close + 1;
    if (prelude.empty() || prelude[0] == '@') continue;
    const auto decls = std::make_shared<const std::vector<std::pair<std::string, std::string>>>(
        parse_declarations(body));
    std::stringstream selectors(prelude);
    std::string sel;
    while (std::getline(selectors, sel, ',')) {
      sel = trim(sel);
      if (sel.empty() || sel.find_first_of(" >+~[:") != std::string::npos) continue;
      CssRule rule;
      std::size_t k = 0;
      bool ok = true;
      auto ident = [&]() {
        const std::size_t s = k;
        while (k < sel.size() && sel[k] != '.' && sel[k] != '#') ++k;
        return sel.substr(s, k - s);
      };
      if (sel[0] != '.' && sel[0] != '#') rule.tag = ident();
      while (k < sel.size()) {
        const char kind = sel[k++];
        const std::string name = ident();
        if (name.empty()) ok = false;
        if (kind == '.') rule.classes.push_back(name);
        if (kind == '#') rule.id = name;
      }
      if (!ok) continue;
      if (rule.tag == "*") rule.tag.clear();
      rule.specificity = (rule.id.empty() ? 0 : 10000) +
                         100 * static_cast<int>(rule.classes.size()) + (rule.tag.empty() ? 0 : 1);
      rule.order = rules.size();
      rule.declarations = decls;
      rules.push_back(std::move(rule));
    }
  }
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& name, const ReadOptions& options)
      : text_(text),
        name_(name),
        options_(options),
        languages_(xml::languages(options.language)),
        lines_(text) {}

  Document read() {
    if (text_.size() > kMaxSvgBytes) {
      throw LimitError(name_, "", "the file is larger than 64 MB");
    }
    xml::Parsed parsed = xml::parse(text_, name_);
    doc_ = std::move(parsed.doc);
    const pugi::xml_node root = doc_.document_element();
    if (xml::local_name(root) != "svg") {
      throw InputError(
          name_, lines_.where(root),
          "the root element is <" + std::string(root.name()) + ">, not <svg>: not an SVG file");
    }
    inkscape_ = xml::prefix_for(root, xml::kInkscapeNs, "inkscape");
    if (const pugi::xml_attribute id = root.attribute("id")) ids_.emplace(id.value(), root);
    index(root, 0);
    check_style_matching(root);
    walking_.insert(root.internal_object());

    Document out;
    // The viewport: width and height (CSS px), the viewBox (user units).
    const std::optional<double> w = root_length(root, "width");
    const std::optional<double> h = root_length(root, "height");
    const pugi::xml_attribute vb = root.attribute("viewBox");
    if (vb) {
      const auto box = view_box(root);
      out.origin = {box[0], box[1]};
      out.width = box[2];
      out.height = box[3];
      // A missing width or height follows the viewBox's aspect ratio.
      out.width_px = w ? *w : (h ? *h * box[2] / box[3] : box[2]);
      out.height_px = h ? *h : (w ? *w * box[3] / box[2] : box[3]);
    } else {
      out.width = w.value_or(0.0);
      out.height = h.value_or(0.0);
      out.width_px = out.width;
      out.height_px = out.height;
    }
    viewport_ = {out.width, out.height};
    doc_out_ = &out;

    // The root's own presentation attributes and style are the first in the cascade.
    Style style;
    if (!cascade(root, style)) return out;
    if (has_text_) check_all_text(root, style.font_size, 1);
    charge_reference(root, style.mask, 1.0);
    charge_reference(root, style.clip_path, 1.0, true);
    const Affine to_canvas{1, 0, 0, 1, -out.origin.x, -out.origin.y};
    walk_children(root, to_canvas, style, kNoGroup, 1);
    out.crossings = crossings_;
    out.referenced = static_cast<std::size_t>(referenced_work_);
    return out;
  }

 private:
  // Whether an element is SVG's: unprefixed, or its prefix bound to SVG's namespace (looked
  // up once per prefix).
  bool in_svg_namespace(const pugi::xml_node& node) {
    const std::string_view n = node.name();
    const auto colon = n.find(':');
    if (colon == std::string_view::npos) return true;
    const std::string prefix(n.substr(0, colon));
    if (const auto it = svg_prefixes_.find(prefix); it != svg_prefixes_.end()) return it->second;
    const bool svg = xml::in_svg_namespace(node);
    svg_prefixes_.emplace(prefix, svg);
    return svg;
  }

  // The number of words (whitespace-separated) in `text`.
  static std::size_t words(std::string_view text) {
    std::size_t n = 0;
    bool in_word = false;
    for (const char c : text) {
      const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
      if (!space && !in_word) ++n;
      in_word = !space;
    }
    return n;
  }

  // librsvg's work in matching the style sheets to the elements, as kMaxStyleMatching counts
  // it: each rule's classes (at least one) times each element's (at least one).
  void check_style_matching(const pugi::xml_node& root) const {
    double rule_classes = 0.0;
    for (const CssRule& r : rules_)
      rule_classes += static_cast<double>(std::max<std::size_t>(1, r.classes.size()));
    if (rule_classes * element_classes_ <= kMaxStyleMatching) return;
    fail_limit(
        root,
        "its style sheets would take librsvg too long to apply: " + std::to_string(rules_.size()) +
            " selectors of " + format_number(rule_classes) + " classes in all against " +
            std::to_string(indexed_elements_) + " elements of " + format_number(element_classes_) +
            " class names, more than 1,000,000,000 comparisons");  // kMaxStyleMatching
  }

  // Ids to elements, and the style sheets, before the walk.
  void index(const pugi::xml_node& node, int depth) {
    if (depth > kMaxSvgDepth) {
      fail_limit(node, "elements nested more than 256 deep");
    }
    for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
      if (child.type() != pugi::node_element) continue;
      if (const pugi::xml_attribute id = child.attribute("id")) ids_.emplace(id.value(), child);
      has_text_ = has_text_ || xml::local_name(child) == "text";
      ++indexed_elements_;
      element_classes_ +=
          static_cast<double>(std::max<std::size_t>(1, words(child.attribute("class").value())));
      if (xml::local_name(child) == "style") {
        const std::string sheet = style_text(child);
        parse_stylesheet(sheet, rules_);
        sheet_font_sizes(sheet);
      }
      index(child, depth + 1);
    }
  }

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& reason) const {
    throw InputError(name_, lines_.where(node) + element_label(node), reason);
  }
  // The same for a limit passed (LimitError).
  [[noreturn]] void fail_limit(const pugi::xml_node& node, const std::string& reason) const {
    throw LimitError(name_, lines_.where(node) + element_label(node), reason);
  }

  std::string element_label(const pugi::xml_node& node) const {
    std::string s = " <" + std::string(node.name());
    if (const auto id = node.attribute("id")) s += " id=\"" + std::string(id.value()) + "\"";
    return s + ">";
  }

  void warn(const pugi::xml_node& node, const char* code, const std::string& message) {
    const std::string text =
        name_ + ": " + lines_.where(node) + element_label(node) + ": " + message;
    if (options_.strict) {
      throw InputError(name_, lines_.where(node) + element_label(node),
                       message + " (--strict makes this an error)");
    }
    doc_out_->warnings.push_back({code, text});
  }

  // CSS px a unit of an absolute length holds (none, px, mm, cm, in, pt, pc); none for others.
  static std::optional<double> absolute_unit(std::string_view unit) {
    if (unit.empty() || unit == "px") return 1.0;
    if (unit == "mm") return kCssDpi / 25.4;
    if (unit == "cm") return kCssDpi / 2.54;
    if (unit == "in") return kCssDpi;
    if (unit == "pt") return kCssDpi / 72.0;
    if (unit == "pc") return kCssDpi / 6.0;
    return std::nullopt;
  }

  // A length in user units: a number and an optional unit.
  double length(const pugi::xml_node& node, const char* attr, std::string_view text, Axis axis) {
    std::size_t pos = 0;
    const std::string t = trim(text);
    const auto n = scan_number(t, pos);
    if (!n) fail(node, std::string("attribute ") + attr + ": expected a length, got \"" + t + "\"");
    const std::string unit = lower(trim(std::string_view(t).substr(pos)));
    double scale = 1.0;
    if (const auto absolute = absolute_unit(unit)) {
      scale = *absolute;
    } else if (unit == "em") {  // librsvg's default font size, so that both agree
      scale = 12.0;
    } else if (unit == "ex") {
      scale = 6.0;
    } else if (unit == "%") {
      const double ref = axis == Axis::x   ? viewport_.x
                         : axis == Axis::y ? viewport_.y
                                           : std::hypot(viewport_.x, viewport_.y) / std::sqrt(2.0);
      scale = ref / 100.0;
    } else {
      fail(node, std::string("attribute ") + attr + ": unknown unit \"" + unit +
                     "\" (px, mm, cm, in, pt, pc, em, ex or %)");
    }
    const double v = *n * scale;
    if (!std::isfinite(v)) {
      fail(node, std::string("attribute ") + attr + ": the length \"" + t + "\" is too large");
    }
    return v;
  }

  double attr_length(const pugi::xml_node& node, const char* attr, Axis axis, double fallback) {
    const pugi::xml_attribute a = node.attribute(attr);
    if (!a) return fallback;
    return length(node, attr, a.value(), axis);
  }

  // The root's width or height in CSS px; none when absent or a percentage.
  std::optional<double> root_length(const pugi::xml_node& root, const char* attr) {
    const pugi::xml_attribute a = root.attribute(attr);
    if (!a) return std::nullopt;
    const std::string t = trim(a.value());
    if (t.empty() || t.back() == '%' || t == "auto") return std::nullopt;
    const double v = length(root, attr, t, Axis::other);
    if (!(v > 0.0)) fail(root, std::string("attribute ") + attr + ": must be above zero");
    return v;
  }

  std::array<double, 4> view_box(const pugi::xml_node& node) {
    const std::string t = node.attribute("viewBox").value();
    std::array<double, 4> v{};
    std::size_t pos = 0;
    for (int k = 0; k < 4; ++k) {
      while (pos < t.size() && (std::isspace(static_cast<unsigned char>(t[pos])) || t[pos] == ','))
        ++pos;
      const auto n = scan_number(t, pos);
      if (!n) fail(node, "attribute viewBox: expected four numbers, got \"" + t + "\"");
      v[static_cast<std::size_t>(k)] = *n;
    }
    while (pos < t.size() && std::isspace(static_cast<unsigned char>(t[pos]))) ++pos;
    if (pos != t.size()) fail(node, "attribute viewBox: expected four numbers, got \"" + t + "\"");
    if (!(v[2] > 0.0 && v[3] > 0.0)) {
      fail(node, "attribute viewBox: width and height must be above zero, got \"" + t + "\"");
    }
    return v;
  }

  // The map from a viewBox into a viewport at (x, y) of size w x h (SVG 1.1 7.8).
  Affine view_box_map(const pugi::xml_node& node, std::array<double, 4> box, double x, double y,
                      double w, double h) {
    std::string par = trim(node.attribute("preserveAspectRatio").as_string("xMidYMid meet"));
    if (par.rfind("defer", 0) == 0) par = trim(par.substr(5));
    std::string align = par, mode = "meet";
    if (const auto sp = par.find_first_of(" \t"); sp != std::string::npos) {
      align = par.substr(0, sp);
      mode = trim(par.substr(sp));
    }
    double sx = w / box[2], sy = h / box[3];
    if (align == "none") {
      return Affine{sx, 0, 0, sy, x - box[0] * sx, y - box[1] * sy};
    }
    static const std::set<std::string> aligns{"xMinYMin", "xMidYMin", "xMaxYMin",
                                              "xMinYMid", "xMidYMid", "xMaxYMid",
                                              "xMinYMax", "xMidYMax", "xMaxYMax"};
    if (!aligns.contains(align) || (mode != "meet" && mode != "slice")) {
      fail(node, "attribute preserveAspectRatio: cannot read \"" + par + "\"");
    }
    const double s = mode == "slice" ? std::max(sx, sy) : std::min(sx, sy);
    double tx = x - box[0] * s, ty = y - box[1] * s;
    const double free_x = w - box[2] * s, free_y = h - box[3] * s;
    if (align.compare(0, 4, "xMid") == 0) tx += free_x / 2;
    if (align.compare(0, 4, "xMax") == 0) tx += free_x;
    if (align.compare(4, 4, "YMid") == 0) ty += free_y / 2;
    if (align.compare(4, 4, "YMax") == 0) ty += free_y;
    return Affine{s, 0, 0, s, tx, ty};
  }

  Affine own_transform(const pugi::xml_node& node) {
    const pugi::xml_attribute t = node.attribute("transform");
    if (!t) return {};
    try {
      return parse_transform(t.value());
    } catch (const TransformError& e) {
      fail(node, "attribute transform, character " + std::to_string(e.index) + ": " + e.reason);
    }
  }

  // The element's properties, in cascade order: presentation attributes, then matching
  // style-sheet rules by specificity and order, then its style attribute.
  std::vector<std::pair<std::string, std::string>> declarations(const pugi::xml_node& node) {
    std::vector<std::pair<std::string, std::string>> out;
    static const char* const kProps[] = {"fill",
                                         "stroke",
                                         "stroke-width",
                                         "fill-rule",
                                         "stroke-linejoin",
                                         "stroke-linecap",
                                         "stroke-miterlimit",
                                         "fill-opacity",
                                         "opacity",
                                         "display",
                                         "visibility",
                                         "font-size",
                                         "font",
                                         "marker-start",
                                         "marker-mid",
                                         "marker-end",
                                         "mask",
                                         "clip-path"};
    for (const char* p : kProps) {
      if (const auto a = node.attribute(p)) out.emplace_back(p, trim(a.value()));
    }
    if (!rules_.empty()) {
      const std::string tag(xml::local_name(node));
      const std::string id = node.attribute("id").value();
      std::vector<std::string> classes;
      std::stringstream cs(node.attribute("class").value());
      for (std::string c; cs >> c;) classes.push_back(c);
      std::sort(classes.begin(), classes.end());  // each rule's classes found by halving
      classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
      // Only the rules filed under the element's id, one of its classes or its tag, or
      // under none, can match it.
      if (rule_index_.empty()) index_rules();
      std::vector<std::size_t> candidates = rule_index_[""];
      auto add = [&](const std::string& key) {
        if (const auto it = rule_index_.find(key); it != rule_index_.end()) {
          candidates.insert(candidates.end(), it->second.begin(), it->second.end());
        }
      };
      if (!id.empty()) add("#" + id);
      for (const std::string& c : classes) add("." + c);
      add(tag);
      std::vector<const CssRule*> hits;
      for (const std::size_t index : candidates) {
        const CssRule& r = rules_[index];
        work_ += 1 + r.classes.size();
        if (work_ > kMaxWork) {
          fail_limit(node, "the file takes too long to read (a style-sheet fan-out?)");
        }
        if (!r.tag.empty() && r.tag != tag) continue;
        if (!r.id.empty() && r.id != id) continue;
        bool all = true;
        for (const std::string& c : r.classes) {
          all = all && std::binary_search(classes.begin(), classes.end(), c);
          if (!all) break;
        }
        if (all) hits.push_back(&r);
      }
      std::stable_sort(hits.begin(), hits.end(), [](const CssRule* a, const CssRule* b) {
        return a->specificity != b->specificity ? a->specificity < b->specificity
                                                : a->order < b->order;
      });
      for (const CssRule* r : hits) {
        work_ += r->declarations->size();
        if (work_ > kMaxWork)
          fail_limit(node, "the file takes too long to read (a style-sheet fan-out?)");
        out.insert(out.end(), r->declarations->begin(), r->declarations->end());
      }
    }
    if (const auto s = node.attribute("style")) {
      const auto d = parse_declarations(s.value());
      out.insert(out.end(), d.begin(), d.end());
    }
    return out;
  }

  static double unit_interval(const std::string& v, double fallback) {
    std::size_t pos = 0;
    const auto n = scan_number(v, pos);
    if (!n) return fallback;
    double x = *n;
    if (pos < v.size() && v[pos] == '%') x /= 100.0;
    return std::clamp(x, 0.0, 1.0);
  }

  // The style of `node` given its parent's; false when display is none.
  bool cascade(const pugi::xml_node& node, Style& style) {
    const double parent_font_size = style.font_size;
    style.opacity = 1.0;  // not inherited: the parent's is already in `inherited_opacity`
    style.mask.clear();
    style.clip_path.clear();
    bool displayed = true;
    for (const auto& [name, value] : declarations(node)) {
      if (value == "inherit") continue;
      if (name == "fill") {
        style.fill = value;
      } else if (name == "stroke") {
        style.stroke = value;
      } else if (name == "stroke-width") {
        style.stroke_width = value;
      } else if (name == "fill-rule") {
        style.fill_rule = value == "evenodd" ? FillRule::evenodd : FillRule::nonzero;
      } else if (name == "stroke-linejoin") {
        // SVG 2's miter-clip and arcs are drawn by librsvg as miter: so are they here.
        style.line_join = value == "round"   ? LineJoin::round
                          : value == "bevel" ? LineJoin::bevel
                                             : LineJoin::miter;
      } else if (name == "stroke-linecap") {
        style.line_cap = value == "round"    ? LineCap::round
                         : value == "square" ? LineCap::square
                                             : LineCap::butt;
      } else if (name == "stroke-miterlimit") {
        std::size_t pos = 0;
        if (const auto n = scan_number(value, pos); n && *n >= 1.0) style.miter_limit = *n;
      } else if (name == "fill-opacity") {
        style.fill_opacity = unit_interval(value, 1.0);
      } else if (name == "opacity") {
        style.opacity = unit_interval(value, 1.0);
      } else if (name == "display") {
        displayed = value != "none";
      } else if (name == "visibility") {
        style.visible = value != "hidden" && value != "collapse";
      } else if (name == "font-size" || name == "font") {
        if (const auto size = font_size_value(name, value, parent_font_size)) {
          style.font_size = *size;
        }
      } else if (name == "marker") {  // the shorthand for all three
        style.marker_start = style.marker_mid = style.marker_end = value;
      } else if (name == "marker-start") {
        style.marker_start = value;
      } else if (name == "marker-mid") {
        style.marker_mid = value;
      } else if (name == "marker-end") {
        style.marker_end = value;
      } else if (name == "mask") {
        style.mask = value;
      } else if (name == "clip-path") {
        style.clip_path = value;
      }
    }
    return displayed;
  }

  // A font-size declaration's size in px (or the size in a font shorthand), given the
  // parent's; none when it gives none that librsvg would take.
  static std::optional<double> font_size_value(std::string_view property, std::string_view value,
                                               double parent) {
    std::string v = lower(trim(value));
    if (const auto bang = v.find('!'); bang != std::string::npos) v = trim(v.substr(0, bang));
    if (property == "font") {  // "italic 700 12px/1.2 serif": the first length (700 a weight)
      std::stringstream tokens(v);
      std::string size;
      for (std::string t; tokens >> t;) {
        std::size_t end = 0;
        if (!scan_number(t, end)) continue;
        const std::string rest = t.substr(end);
        if (!rest.empty() && rest[0] != '/') {
          size = t.substr(0, t.find('/'));
          break;
        }
      }
      if (size.empty()) return std::nullopt;
      v = size;
    }
    static const std::pair<std::string_view, double> kKeywords[] = {
        {"xx-small", 12.0 / 1.728}, {"x-small", 12.0 / 1.44}, {"small", 12.0 / 1.2},
        {"medium", 12.0},           {"large", 12.0 * 1.2},    {"x-large", 12.0 * 1.44},
        {"xx-large", 12.0 * 1.728}, {"larger", parent * 1.2}, {"smaller", parent / 1.2}};
    for (const auto& [word, size] : kKeywords) {
      if (v == word) return size;
    }
    std::size_t pos = 0;
    const auto n = scan_number(v, pos);
    if (!n || *n < 0.0) return std::nullopt;
    const std::string unit = trim(std::string_view(v).substr(pos));
    double scale = 0.0;
    if (const auto absolute = absolute_unit(unit)) {
      scale = *absolute;
    } else if (unit == "em") {
      scale = parent;
    } else if (unit == "ex") {
      scale = parent / 2.0;
    } else if (unit == "%") {
      scale = parent / 100.0;
    } else {
      return std::nullopt;
    }
    return *n * scale;
  }

  // The computed font size of `node` given its parent's.
  double font_size(const pugi::xml_node& node, double parent) {
    double size = parent;
    for (const auto& [name, value] : declarations(node)) {
      if (name != "font-size" && name != "font") continue;
      if (const auto v = font_size_value(name, value, parent)) size = *v;
    }
    return size;
  }

  // The font sizes a drawing's style sheets give, whatever their selectors (the reader
  // models only some, and !important): the largest absolute one, and the product of the
  // relative ones that enlarge, so that text is judged by the largest size it could get.
  bool has_text_ = false;  // any <text> in the document (else nothing to check)
  double sheet_largest_ = 0.0, sheet_growth_ = 1.0;
  int sheet_depth_ = 0;
  void sheet_font_sizes(std::string_view css) {
    const std::string text = without_css_comments(css);
    for (std::size_t i = 0; i < text.size();) {
      const auto open = text.find('{', i);
      if (open == std::string::npos) break;
      const std::size_t close = css_block_end(text, open);
      const std::string body = text.substr(open + 1, std::min(close, text.size()) - open - 1);
      i = close + 1;
      if (body.find('{') != std::string::npos) {  // an @media or @supports block: its rules
        if (++sheet_depth_ <= 16) sheet_font_sizes(body);
        --sheet_depth_;
        continue;
      }
      for (const auto& [name, value] : parse_declarations(body)) {
        if (name != "font-size" && name != "font") continue;
        const auto at1 = font_size_value(name, value, 1.0);
        const auto at2 = font_size_value(name, value, 2.0);
        if (!at1 || !at2) continue;
        if (*at1 == *at2) {
          sheet_largest_ = std::max(sheet_largest_, *at1);
        } else if (*at1 > 1.0) {
          sheet_growth_ = std::min(1e30, sheet_growth_ * *at1);
        }
      }
    }
  }

  // librsvg (2.54) ends the process, a Rust panic, when it lays out text larger than Pango
  // can hold (about 2,097,152 px): such text is refused before librsvg sees it. `size` is
  // the computed font size of `node`, a text element or one inside one.
  void check_text(const pugi::xml_node& node, double size, int depth) {
    if (depth > kMaxSvgDepth) fail_limit(node, "elements nested more than 256 deep");
    if (!(size <= kMaxFontSize)) {
      fail_limit(node, "font-size of " + format_number(size, 6) +
                           " px: librsvg cannot draw text larger than 1,000,000 px");
    }
    const double could = std::max(size, sheet_largest_) * sheet_growth_;
    if (!(could <= kMaxFontSize)) {
      fail_limit(node, "its style sheets could make this text's font-size " +
                           format_number(could, 6) +
                           " px: librsvg cannot draw text larger than 1,000,000 px");
    }
    for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
      if (child.type() == pugi::node_element) {
        check_text(child, font_size(child, size), depth + 1);
      }
    }
  }

  // Every text element of the document, wherever it is (in defs, a pattern, a marker), at
  // the font size its ancestors give it: those drawn through a use are checked as drawn.
  void check_all_text(const pugi::xml_node& node, double size, int depth) {
    if (depth > kMaxSvgDepth) fail_limit(node, "elements nested more than 256 deep");
    for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
      if (child.type() != pugi::node_element) continue;
      const double child_size = font_size(child, size);
      if (xml::local_name(child) == "text") {
        check_text(child, child_size, depth + 1);
      } else {
        check_all_text(child, child_size, depth + 1);
      }
    }
  }

  void walk_children(const pugi::xml_node& parent, const Affine& m, const Style& style,
                     std::size_t group, int depth) {
    for (pugi::xml_node child = parent.first_child(); child; child = child.next_sibling()) {
      if (child.type() != pugi::node_element) continue;
      if (!options_.lenient) {
        walk(child, m, style, group, depth);
        continue;
      }
      try {
        walk(child, m, style, group, depth);
      } catch (const LimitError&) {
        throw;
      } catch (const InputError&) {
        // librsvg skips what it cannot read; what was read of it stays counted.
      }
    }
  }

  // The group node for `node` (a layer, or a g, svg or use with an id) inside `parent`: one
  // per pair, however often a use draws it.
  std::size_t enter_group(const pugi::xml_node& node, std::size_t parent, bool layer,
                          std::string name) {
    const auto key = std::pair{parent, static_cast<const void*>(node.internal_object())};
    if (const auto it = group_nodes_.find(key); it != group_nodes_.end()) return it->second;
    account(name.size() + std::strlen(node.attribute("id").value()) + sizeof(Group), node);
    // A use's own group is its clone, not a copy: only what it draws is cloned.
    const bool cloned =
        active_uses_.size() > (active_uses_.contains(node.internal_object()) ? 1u : 0u);
    doc_out_->groups.push_back(
        {parent, std::move(name), layer, node.attribute("id").value(), cloned});
    group_nodes_.emplace(key, doc_out_->groups.size() - 1);
    return doc_out_->groups.size() - 1;
  }

  // Memory the document takes, and work done reading it: both bounded, so that no small
  // file (a use fan-out) can take gigabytes or hours.
  void account(std::size_t bytes, const pugi::xml_node& node) {
    bytes_ += bytes;
    if (bytes_ > kMaxDocumentBytes) {
      fail_limit(node, "the file expands to more than 512 MB of geometry (through <use>?)");
    }
  }
  void work(const pugi::xml_node& node) {
    std::size_t units = 1 + rules_.size();
    for (const pugi::xml_attribute a : node.attributes()) units += std::strlen(a.value());
    work_ += units;
    if (work_ > kMaxWork) fail_limit(node, "the file takes too long to read (a <use> fan-out?)");
  }

  // A path's crossings with itself, counted once (and kept).
  std::size_t crossings_of(const pugi::xml_node& node, const Path& shape) {
    const void* key = node.internal_object();
    auto it = crossings_of_.find(key);
    if (it == crossings_of_.end()) {
      it =
          crossings_of_.emplace(key, crossings(shape, kMaxPathCrossings + 1, crossing_work_)).first;
      if (crossing_work_ == 0) {
        fail_limit(node,
                   "the file's paths crowd on one another so that librsvg's tessellator would "
                   "take too long to draw them (counting their crossings took more than "
                   "256,000,000 steps)");  // kMaxCrossingWork
      }
    }
    return it->second;
  }

  // Crossings drawn, against kMaxPathCrossings for the file.
  void add_crossings(const pugi::xml_node& node, double n) {
    crossings_ = static_cast<std::size_t>(
        std::min(static_cast<double>(crossings_) + n, 2.0 * kMaxPathCrossings));
    if (crossings_ > kMaxPathCrossings) {
      fail_limit(node,
                 "the file's paths cross themselves more than 250,000 times (librsvg's "
                 "tessellator takes about a microsecond a crossing to draw them)");
    }
  }

  // What librsvg draws each time it draws an element that a property names (a marker, mask,
  // pattern, gradient or clip path) with what it holds: elements and path segments (units)
  // and crossings.
  struct Drawn {
    double units = 0.0, crossings = 0.0;
    // `o` drawn `times` over; as a clip, its crossings count a twentieth (Cairo rasterises
    // a clip without tessellating it: 10,000 random strokes, 11 million crossings, took
    // 0.5 s as a clip, 11 s as a mask).
    void add(const Drawn& o, double times, bool clip = false) {
      units += times * o.units;
      crossings += times * o.crossings * (clip ? kClipCrossingWeight : 1.0);
    }
  };

  // The element a reference names: CSS url(#id) in any case, with spaces or quotes inside
  // ("url( '#id' ) red" too), or an href's "#id".
  pugi::xml_node referenced(std::string_view value) const {
    std::string v = trim(value);
    if (v.size() > 4 && lower(v.substr(0, 4)) == "url(") {
      const std::size_t close = v.find(')');
      if (close == std::string::npos) return {};
      v = trim(std::string_view(v).substr(4, close - 4));
      if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) {
        v = trim(std::string_view(v).substr(1, v.size() - 2));
      }
    }
    if (!v.starts_with("#")) return {};
    const auto it = ids_.find(v.substr(1));
    return it == ids_.end() ? pugi::xml_node{} : it->second;
  }

  // How many elements `node` holds, at any depth.
  static std::size_t elements_under(const pugi::xml_node& node) {
    std::size_t n = 0;
    for (pugi::xml_node c = node.first_child(); c; c = xml::next_under(c, node)) {
      n += c.type() == pugi::node_element ? 1 : 0;
    }
    return n;
  }

  // An element's href: SVG 2's own, or xlink's under whatever prefix the file declares.
  static pugi::xml_attribute href_of(const pugi::xml_node& node) {
    if (const pugi::xml_attribute h = node.attribute("href")) return h;
    for (const pugi::xml_attribute a : node.attributes()) {
      if (std::string_view(a.name()).ends_with(":href")) return a;
    }
    return {};
  }

  // What in a style changes what referenced content costs (its markers and paints), as a
  // key for cost_of's counts.
  static std::string cost_key(const Style& s) {
    return s.marker_start + '\n' + s.marker_mid + '\n' + s.marker_end + '\n' + s.fill + '\n' +
           s.stroke;
  }

  // How often librsvg draws each marker of `shape`: a start and an end marker at every
  // subpath (again after a lone point), a middle one at every vertex but the path's first
  // and last.
  struct MarkerTimes {
    double start = 0.0, mid = 0.0, end = 0.0;
  };
  static MarkerTimes marker_times(const Path& shape) {
    double vertices = 0.0;
    for (const Subpath& sp : shape) vertices += static_cast<double>(sp.segments.size() + 1);
    const auto subpaths = static_cast<double>(shape.size());
    return {subpaths, std::max(0.0, vertices - 2.0), subpaths};
  }
  static bool takes_markers(std::string_view tag) {
    return tag == "path" || tag == "line" || tag == "polyline" || tag == "polygon";
  }

  // The cost of drawing `target` once, from where it is defined.
  Drawn cost_of_referenced(const pugi::xml_node& target) {
    const void* key = target.internal_object();
    if (const auto it = referenced_costs_.find(key); it != referenced_costs_.end()) {
      return it->second;
    }
    const std::size_t cut_before = cycles_cut_;
    // Referenced content takes its style from where it is defined, as librsvg cascades it.
    std::vector<pugi::xml_node> ancestors;
    for (pugi::xml_node up = target.parent(); up && up.type() == pugi::node_element;
         up = up.parent()) {
      ancestors.push_back(up);
    }
    Style context;
    for (auto it = ancestors.rbegin(); it != ancestors.rend(); ++it) cascade(*it, context);
    const Drawn d = cost_of(target, context, 1);
    if (cycles_cut_ == cut_before) referenced_costs_.emplace(key, d);
    return d;
  }

  // The cost of drawing `node` once with `context` (its parent's), counted once for each
  // element and context. A reference back to an element being counted (a cycle, which
  // librsvg refuses to draw) counts nothing, and what was counted while one was cut short
  // is not kept, so that no count depends on where the cycle was entered.
  Drawn cost_of(const pugi::xml_node& node, const Style& parent, int depth) {
    const std::pair<const void*, std::string> key{node.internal_object(), cost_key(parent)};
    if (const auto it = costs_.find(key); it != costs_.end()) return it->second;
    if (depth > kMaxSvgDepth) fail_limit(node, "references nested more than 256 deep");
    if (!costing_.insert(node.internal_object()).second) {
      ++cycles_cut_;
      return {};
    }
    const std::size_t cut_before = cycles_cut_;
    work(node);
    Drawn d{1.0, 0.0};
    const bool svg = in_svg_namespace(node);
    const std::string tag(svg ? xml::local_name(node) : std::string_view{});
    Style here = parent;
    if (svg && !cascade(node, here)) {  // display: none draws nothing of it
      costing_.erase(node.internal_object());
      costs_.emplace(key, Drawn{});
      return {};
    }
    // What this element's marker and paint properties name, drawn `times` over.
    auto charge = [&](std::string_view value, double times, bool clip = false) {
      if (times <= 0.0) return;
      if (const pugi::xml_node target = referenced(value)) {
        d.add(cost_of_referenced(target), times, clip);
      }
    };
    if (svg && kShapes.contains(tag)) {
      std::optional<Path> shape;
      try {
        shape = parse_geometry(node, tag);
      } catch (const LimitError&) {
        throw;
      } catch (const InputError&) {
        // librsvg draws path data up to its first error: so much is counted.
        if (tag == "path") shape = parse_path_prefix(node.attribute("d").value());
      }
      if (shape) {
        for (const Subpath& sp : *shape) d.units += static_cast<double>(sp.segments.size() + 1);
        d.crossings += static_cast<double>(crossings_of(node, *shape));
        charge(here.fill, 1.0);
        charge(here.stroke, 1.0);
        if (takes_markers(tag)) {
          const MarkerTimes times = marker_times(*shape);
          charge(here.marker_start, times.start);
          charge(here.marker_mid, times.mid);
          charge(here.marker_end, times.end);
        }
      }
    }
    if (svg && (tag == "text" || tag == "tspan" || tag == "textPath")) {
      charge(here.fill, 1.0);
      charge(here.stroke, 1.0);
    }
    if (svg) {
      const bool server = tag == "pattern" || tag == "linearGradient" || tag == "radialGradient";
      if (tag == "use" || (server && !node.find_child([](const pugi::xml_node& c) {
            return c.type() == pugi::node_element;
          }))) {
        if (const pugi::xml_node target = referenced(trim(href_of(node).value()))) {
          d.add(cost_of(target, here, depth + 1), 1.0);
        }
      }
      charge(here.mask, 1.0);
      charge(here.clip_path, 1.0, true);
    }
    for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_element) d.add(cost_of(c, here, depth + 1), 1.0);
    }
    costing_.erase(node.internal_object());
    if (cycles_cut_ == cut_before) costs_.emplace(key, d);
    return d;
  }

  // Drawing what `value` names (a property of `node`) `times` over, against the file's limits;
  // `clip` when it is a clip path (whose crossings count less, see Drawn::add).
  void charge_reference(const pugi::xml_node& node, std::string_view value, double times,
                        bool clip = false) {
    if (value.empty() || times <= 0.0) return;
    const pugi::xml_node target = referenced(value);
    if (!target) return;
    const Drawn d = cost_of_referenced(target);
    referenced_work_ += times * d.units;
    if (referenced_work_ > static_cast<double>(kMaxReferencedWork)) {
      fail_limit(node,
                 "the file's markers, masks, patterns and clip paths draw more than 1,000,000 "
                 "elements and path segments (librsvg draws one each time it is named: a "
                 "marker at every vertex)");  // kMaxReferencedWork
    }
    add_crossings(node, times * d.crossings * (clip ? kClipCrossingWeight : 1.0));
  }

  void walk(const pugi::xml_node& node, const Affine& parent_m, const Style& parent_style,
            std::size_t parent_group, int depth) {
    if (depth > kMaxSvgDepth) fail_limit(node, "elements nested more than 256 deep");
    if (++visits_ > kMaxVisits) {
      fail_limit(node, "the file draws more than 5,000,000 elements (through <use>)");
    }
    work(node);
    // Elements of other vocabularies (sodipodi:namedview, inkscape:..., metadata content).
    if (!in_svg_namespace(node)) return;
    // The elements being drawn, to catch a use of one of them.
    walking_.insert(node.internal_object());
    struct Leave {
      std::unordered_set<const void*>& set;
      const void* key;
      ~Leave() { set.erase(key); }
    } leave{walking_, node.internal_object()};
    const std::string tag(xml::local_name(node));
    static const std::set<std::string> kNotDrawn{"defs",
                                                 "symbol",
                                                 "clipPath",
                                                 "mask",
                                                 "marker",
                                                 "pattern",
                                                 "linearGradient",
                                                 "radialGradient",
                                                 "style",
                                                 "title",
                                                 "desc",
                                                 "metadata",
                                                 "filter",
                                                 "script",
                                                 "font",
                                                 "font-face",
                                                 "cursor",
                                                 "view",
                                                 "animate",
                                                 "set",
                                                 "animateTransform",
                                                 "animateMotion",
                                                 "animateColor",
                                                 "color-profile"};
    if (kNotDrawn.contains(tag)) return;

    Style style = parent_style;
    const double inherited_opacity = parent_style.opacity;
    if (!cascade(node, style)) return;
    style.opacity *= inherited_opacity;
    charge_reference(node, style.mask, 1.0);
    charge_reference(node, style.clip_path, 1.0, true);
    Affine m = parent_m * own_transform(node);

    std::size_t group = parent_group;
    const std::string id = node.attribute("id").value();
    if (tag == "g" &&
        std::string_view(node.attribute((inkscape_ + ":groupmode").c_str()).value()) == "layer") {
      const auto label = node.attribute((inkscape_ + ":label").c_str());
      group = enter_group(node, parent_group, true, label ? label.value() : id);
    } else if ((tag == "g" || tag == "svg" || tag == "a" || tag == "switch") && !id.empty()) {
      group = enter_group(node, parent_group, false, id);
    }

    if (tag == "g" || tag == "a") {
      walk_children(node, m, style, group, depth + 1);
      return;
    }
    if (tag == "switch") {
      if (const pugi::xml_node choice = xml::switch_choice(node, languages_))
        walk(choice, m, style, group, depth + 1);
      return;
    }
    if (tag == "svg") {  // a nested viewport
      const double x = attr_length(node, "x", Axis::x, 0.0),
                   y = attr_length(node, "y", Axis::y, 0.0);
      const double w = attr_length(node, "width", Axis::x, viewport_.x);
      const double h = attr_length(node, "height", Axis::y, viewport_.y);
      viewport(node, m * Affine{1, 0, 0, 1, x, y}, style, group, w, h, depth);
      return;
    }
    if (tag == "use") {
      use(node, m, style, group, depth);
      return;
    }
    Item item;
    item.tag = tag;
    item.id = id;
    item.source_id = id;
    item.cloned = !active_uses_.empty();
    item.group = group;
    item.line = lines_.line(node);
    item.fill = style.fill;
    item.stroke = style.stroke;
    item.stroke_width = length(node, "stroke-width", style.stroke_width, Axis::other) * m.scale();
    item.fill_rule = style.fill_rule;
    item.line_join = style.line_join;
    item.line_cap = style.line_cap;
    item.miter_limit = style.miter_limit;
    item.opacity = style.opacity * style.fill_opacity;
    const std::size_t item_bytes =
        sizeof(Item) + item.id.size() + item.tag.size() + item.fill.size() + item.stroke.size();
    if (tag == "text") {
      check_text(node, style.font_size, depth);
      // librsvg paints each span with the text's paint.
      const double spans = 1.0 + static_cast<double>(elements_under(node));
      charge_reference(node, style.fill, spans);
      charge_reference(node, style.stroke, spans);
    }
    if (tag == "text" || tag == "image") {
      if (style.visible) {
        account(item_bytes, node);
        doc_out_->items.push_back(std::move(item));
      }
      return;
    }
    const Path* shape = geometry(node, tag);
    if (!shape) {
      warn(node, "svg-unsupported-element", "<" + tag + "> is not supported here and is skipped");
      return;
    }
    if (shape->empty() || !style.visible) return;  // a shape of zero size draws nothing
    std::size_t segs = 0;
    for (const Subpath& sp : *shape) segs += sp.segments.size() + 1;
    segments_ += segs;
    if (segments_ > kMaxPathSegments)
      fail_limit(node, "more than 5,000,000 path segments in the file");
    account(item_bytes + segs * sizeof(Segment), node);
    add_crossings(node, static_cast<double>(crossings_of(node, *shape)));
    charge_reference(node, style.fill, 1.0);
    charge_reference(node, style.stroke, 1.0);
    if (takes_markers(tag)) {
      const MarkerTimes times = marker_times(*shape);
      charge_reference(node, style.marker_start, times.start);
      charge_reference(node, style.marker_mid, times.mid);
      charge_reference(node, style.marker_end, times.end);
    }
    if (shape == &scratch_) {  // this item's own: transformed where it lies, not copied
      item.path = std::move(scratch_);
      scratch_.clear();
      transform(item.path, m);
    } else {
      item.path = transformed(*shape, m);
    }
    doc_out_->items.push_back(std::move(item));
  }

  // A new viewport of w x h at the origin of `m` (a nested svg, or a symbol or svg drawn by
  // a use), its viewBox fitted into it.
  void viewport(const pugi::xml_node& node, Affine m, const Style& style, std::size_t group,
                double w, double h, int depth) {
    if (w <= 0.0 || h <= 0.0) return;
    const Vec2 saved = viewport_;
    if (node.attribute("viewBox")) {
      const auto box = view_box(node);
      m = m * view_box_map(node, box, 0.0, 0.0, w, h);
      viewport_ = {box[2], box[3]};
    } else {
      viewport_ = {w, h};
    }
    walk_children(node, m, style, group, depth + 1);
    viewport_ = saved;
  }

  void use(const pugi::xml_node& node, const Affine& m, const Style& style, std::size_t group,
           int depth) {
    const std::string ref = trim(href_of(node).value());
    if (ref.empty()) return;
    if (ref[0] != '#') {
      warn(node, "svg-external-reference",
           "refers to another file (\"" + ref +
               "\"): not read as geometry (librsvg draws it with the artwork)");
      return;
    }
    const auto it = ids_.find(ref.substr(1));
    if (it == ids_.end()) {
      warn(node, "svg-missing-reference",
           "refers to \"" + ref + "\", which is not in this file; skipped");
      return;
    }
    const pugi::xml_node target = it->second;
    if (active_uses_.contains(node.internal_object())) {
      fail(node, "<use> refers back to itself (a cycle through \"" + ref + "\")");
    }
    if (walking_.contains(target.internal_object())) {
      fail(node, "<use> refers to an element holding it (\"" + ref + "\"): a cycle");
    }
    if (++uses_ > kMaxUses) {
      fail_limit(node, "the file draws more than 500,000 elements through <use> (librsvg's limit)");
    }
    active_uses_.insert(node.internal_object());
    const double x = attr_length(node, "x", Axis::x, 0.0), y = attr_length(node, "y", Axis::y, 0.0);
    const Affine placed = m * Affine{1, 0, 0, 1, x, y};
    // What a use draws belongs to it as a group's content to the group: its id counts.
    const std::string use_id = node.attribute("id").value();
    const std::size_t inner_group =
        use_id.empty() ? group : enter_group(node, group, false, use_id);
    const std::string target_tag(xml::local_name(target));
    if (target_tag == "symbol" || target_tag == "svg") {
      // The use's width and height replace the target's; an svg keeps its own x and y.
      const double w =
          attr_length(node, "width", Axis::x, attr_length(target, "width", Axis::x, viewport_.x));
      const double h =
          attr_length(node, "height", Axis::y, attr_length(target, "height", Axis::y, viewport_.y));
      // Its transform applies outside its own x and y, as when it is drawn where it stands.
      Affine at = placed * own_transform(target);
      if (target_tag == "svg") {
        at = at * Affine{1,
                         0,
                         0,
                         1,
                         attr_length(target, "x", Axis::x, 0.0),
                         attr_length(target, "y", Axis::y, 0.0)};
      }
      Style inner = style;
      const double inherited = style.opacity;
      const std::string target_id = target.attribute("id").value();
      if (cascade(target, inner)) {
        inner.opacity *= inherited;
        // The symbol's (or svg's) id names its content wherever it is drawn.
        const std::size_t content =
            target_id.empty() ? inner_group : enter_group(target, inner_group, false, target_id);
        viewport(target, at, inner, content, w, h, depth + 1);
      }
    } else {
      const std::size_t before = doc_out_->items.size();
      walk(target, placed, style, inner_group, depth + 1);
      // A clone of one shape takes the use element's id when it has one.
      const std::string target_id = target.attribute("id").value();
      if (!use_id.empty() && doc_out_->items.size() == before + 1 &&
          doc_out_->items.back().id == target_id) {
        doc_out_->items.back().id = use_id;
      }
    }
    active_uses_.erase(node.internal_object());
  }

  std::vector<Vec2> number_pairs(const pugi::xml_node& node) {
    const std::string t = node.attribute("points").value();
    std::vector<Vec2> pts;
    std::size_t pos = 0;
    std::vector<double> nums;
    for (;;) {
      while (pos < t.size() && (std::isspace(static_cast<unsigned char>(t[pos])) || t[pos] == ','))
        ++pos;
      if (pos >= t.size()) break;
      const auto n = scan_number(t, pos);
      if (!n)
        fail(node, "attribute points, character " + std::to_string(pos) + ": expected a number");
      nums.push_back(*n);
    }
    if (nums.size() % 2 != 0)
      fail(node, "attribute points: an odd count of numbers (" + std::to_string(nums.size()) + ")");
    for (std::size_t k = 0; k + 1 < nums.size(); k += 2) pts.push_back({nums[k], nums[k + 1]});
    return pts;
  }

  // Four quarter arcs from (cx + rx, cy), turning toward +y as SVG draws circles.
  static Path ellipse(Vec2 c, double rx, double ry) {
    auto at = [&](int k) {
      const double t = k * std::numbers::pi / 2.0;
      return std::pair{c + Vec2{rx * std::cos(t), ry * std::sin(t)},
                       Vec2{-rx * std::sin(t), ry * std::cos(t)}};  // point, tangent
    };
    Subpath s;
    s.start = at(0).first;
    for (int k = 0; k < 4; ++k) {
      const auto [p0, d0] = at(k);
      const auto [p1, d1] = at(k + 1);
      s.segments.push_back({p0 + kKappa * d0, p1 - kKappa * d1, k == 3 ? s.start : p1, false});
    }
    s.closed = true;
    return {s};
  }

  // The element's own geometry in its user units (parsed once however often a use draws
  // it); null for an element flourish does not draw; an empty path when it has no area or
  // length (zero size). Percentages make a shape depend on its viewport: those are not kept.
  // The shape of `node` in its own units. A shape drawn once is parsed into scratch_ (its
  // item takes it, transformed in place: a path of millions of segments is held once, not
  // twice); one drawn again (through a use) is parsed a second time and kept for every
  // further use. Shapes with percentages depend on the viewport: never kept.
  const Path* geometry(const pugi::xml_node& node, const std::string& tag) {
    const void* key = node.internal_object();
    if (const auto it = shapes_.find(key); it != shapes_.end()) return &it->second;
    std::optional<Path> shape = parse_geometry(node, tag);
    if (!shape) return nullptr;
    bool relative = false;
    for (const pugi::xml_attribute a : node.attributes()) {
      relative = relative || std::string_view(a.value()).find('%') != std::string_view::npos;
    }
    if (relative || drawn_once_.insert(key).second) {
      scratch_ = std::move(*shape);
      return &scratch_;
    }
    return &shapes_.emplace(key, std::move(*shape)).first->second;
  }

  std::optional<Path> parse_geometry(const pugi::xml_node& node, const std::string& tag) {
    if (tag == "path") {
      const std::string_view d = node.attribute("d").value();
      try {
        return parse_path_data(d);
      } catch (const PathDataError& e) {
        const std::string reason =
            "attribute d, character " + std::to_string(e.index) + ": " + e.reason;
        if (e.limit) fail_limit(node, reason);
        if (options_.lenient) return parse_path_prefix(d);
        fail(node, reason);
      }
    }
    if (tag == "rect") {
      const double x = attr_length(node, "x", Axis::x, 0), y = attr_length(node, "y", Axis::y, 0);
      const double w = attr_length(node, "width", Axis::x, 0),
                   h = attr_length(node, "height", Axis::y, 0);
      if (w <= 0.0 || h <= 0.0) return Path{};
      const bool has_rx = node.attribute("rx"), has_ry = node.attribute("ry");
      double rx = has_rx ? attr_length(node, "rx", Axis::x, 0) : 0.0;
      double ry = has_ry ? attr_length(node, "ry", Axis::y, 0) : 0.0;
      if (has_rx && !has_ry) ry = rx;
      if (has_ry && !has_rx) rx = ry;
      rx = std::clamp(rx, 0.0, w / 2);
      ry = std::clamp(ry, 0.0, h / 2);
      Subpath s;
      if (rx <= 0.0 || ry <= 0.0) {
        s.start = {x, y};
        Vec2 at = s.start;
        for (Vec2 p : {Vec2{x + w, y}, Vec2{x + w, y + h}, Vec2{x, y + h}}) {
          s.segments.push_back(line_segment(at, p));
          at = p;
        }
      } else {
        const double kx = kKappa * rx, ky = kKappa * ry;
        s.start = {x + rx, y};
        auto line = [&](Vec2 to) {
          s.segments.push_back(
              line_segment(s.segments.empty() ? s.start : s.segments.back().to, to));
        };
        auto curve = [&](Vec2 c1, Vec2 c2, Vec2 to) { s.segments.push_back({c1, c2, to, false}); };
        line({x + w - rx, y});
        curve({x + w - rx + kx, y}, {x + w, y + ry - ky}, {x + w, y + ry});
        line({x + w, y + h - ry});
        curve({x + w, y + h - ry + ky}, {x + w - rx + kx, y + h}, {x + w - rx, y + h});
        line({x + rx, y + h});
        curve({x + rx - kx, y + h}, {x, y + h - ry + ky}, {x, y + h - ry});
        line({x, y + ry});
        curve({x, y + ry - ky}, {x + rx - kx, y}, {x + rx, y});
      }
      s.closed = true;
      return Path{s};
    }
    if (tag == "circle" || tag == "ellipse") {
      const Vec2 c{attr_length(node, "cx", Axis::x, 0), attr_length(node, "cy", Axis::y, 0)};
      double rx, ry;
      if (tag == "circle") {
        rx = ry = attr_length(node, "r", Axis::other, 0);
      } else {
        const bool has_rx = node.attribute("rx"), has_ry = node.attribute("ry");
        rx = attr_length(node, "rx", Axis::x, 0);
        ry = attr_length(node, "ry", Axis::y, 0);
        if (has_rx && !has_ry) ry = rx;  // SVG 2: auto
        if (has_ry && !has_rx) rx = ry;
      }
      if (rx <= 0.0 || ry <= 0.0) return Path{};
      return ellipse(c, rx, ry);
    }
    if (tag == "line") {
      const Vec2 a{attr_length(node, "x1", Axis::x, 0), attr_length(node, "y1", Axis::y, 0)};
      const Vec2 b{attr_length(node, "x2", Axis::x, 0), attr_length(node, "y2", Axis::y, 0)};
      return Path{Subpath{a, {line_segment(a, b)}, false}};
    }
    if (tag == "polyline" || tag == "polygon") {
      const std::vector<Vec2> pts = number_pairs(node);
      if (pts.empty()) return Path{};
      Subpath s{pts[0], {}, tag == "polygon"};
      for (std::size_t k = 1; k < pts.size(); ++k)
        s.segments.push_back(line_segment(pts[k - 1], pts[k]));
      return Path{s};
    }
    return std::nullopt;
  }

  std::string_view text_;
  std::string name_;
  ReadOptions options_;
  std::vector<std::string> languages_;
  pugi::xml_document doc_;
  std::string inkscape_;
  std::unordered_map<std::string, pugi::xml_node> ids_;
  std::vector<CssRule> rules_;
  // Each rule filed once: under "#id" when it names one, else ".class" (its first), else its
  // tag, else "" (every element).
  std::unordered_map<std::string, std::vector<std::size_t>> rule_index_;
  void index_rules() {
    rule_index_[""];
    for (std::size_t i = 0; i < rules_.size(); ++i) {
      const CssRule& r = rules_[i];
      const std::string key = !r.id.empty()        ? "#" + r.id
                              : !r.classes.empty() ? "." + r.classes.front()
                                                   : r.tag;
      rule_index_[key].push_back(i);
    }
  }
  std::map<std::pair<std::size_t, const void*>, std::size_t> group_nodes_;
  std::unordered_map<const void*, Path> shapes_;
  std::unordered_set<const void*> drawn_once_;
  Path scratch_;
  xml::Lines lines_;
  std::set<const void*> active_uses_;
  std::unordered_set<const void*> walking_;
  std::unordered_map<std::string, bool> svg_prefixes_;
  Vec2 viewport_{};
  std::size_t segments_ = 0;
  std::size_t crossings_ = 0;
  std::size_t crossing_work_ = kMaxCrossingWork;
  std::unordered_map<const void*, std::size_t> crossings_of_;
  std::map<std::pair<const void*, std::string>, Drawn> costs_;  // cost_of's, kept
  std::unordered_set<const void*> costing_;                     // the elements being counted
  std::size_t cycles_cut_ = 0;                                  // references back to one of them
  std::size_t indexed_elements_ = 0;                            // the document's elements
  double element_classes_ = 0.0;  // their class names (at least one each)
  std::unordered_map<const void*, Drawn> referenced_costs_;  // cost_of_referenced's
  double referenced_work_ = 0.0;                             // against kMaxReferencedWork
  std::size_t visits_ = 0;
  std::size_t uses_ = 0;
  std::size_t bytes_ = 0;
  std::size_t work_ = 0;
  Document* doc_out_ = nullptr;
};

}  // namespace

Document read_svg(std::string_view text, const std::string& name, const ReadOptions& options) {
  if (is_gzip(text)) return read_svg(svg_text(std::string(text), name), name, options);
  return Reader(text, name, options).read();
}

std::string Document::layer_of(const Item& item) const {
  for (std::size_t g = item.group; g != kNoGroup; g = groups[g].parent) {
    if (groups[g].layer) return groups[g].name;
  }
  return {};
}

std::string read_svg_text(const std::filesystem::path& path) {
  return xml::read_file(path, path.string());
}

Document load_svg(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  return read_svg(xml::read_file(path, name), name, options);
}

}  // namespace flourish::svg
