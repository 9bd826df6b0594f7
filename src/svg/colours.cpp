// Colour inversion of an SVG document (a style's `invert`): every paint colour c becomes
// its complement (255 - c per channel, alpha kept), in presentation attributes, style
// attributes and <style> sheets, so that the result stays vector. Defaults that are
// colours are inverted too: the initial fill and `color` (black) are set to white on the
// root, a gradient stop without a colour gets a white one, a flood black, lighting white.
// Masks are left as they are (their colours are luminance). Not inverted: embedded raster
// images, var() and other values that are not colours.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "flourish/svg.hpp"
#include "svg_detail.hpp"
#include "svg_xml.hpp"

namespace flourish::svg {
namespace {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

// CSS Color Module Level 4's named colours.
constexpr std::pair<std::string_view, unsigned> kNamed[] = {
    {"aliceblue", 0xf0f8ff},
    {"antiquewhite", 0xfaebd7},
    {"aqua", 0x00ffff},
    {"aquamarine", 0x7fffd4},
    {"azure", 0xf0ffff},
    {"beige", 0xf5f5dc},
    {"bisque", 0xffe4c4},
    {"black", 0x000000},
    {"blanchedalmond", 0xffebcd},
    {"blue", 0x0000ff},
    {"blueviolet", 0x8a2be2},
    {"brown", 0xa52a2a},
    {"burlywood", 0xdeb887},
    {"cadetblue", 0x5f9ea0},
    {"chartreuse", 0x7fff00},
    {"chocolate", 0xd2691e},
    {"coral", 0xff7f50},
    {"cornflowerblue", 0x6495ed},
    {"cornsilk", 0xfff8dc},
    {"crimson", 0xdc143c},
    {"cyan", 0x00ffff},
    {"darkblue", 0x00008b},
    {"darkcyan", 0x008b8b},
    {"darkgoldenrod", 0xb8860b},
    {"darkgray", 0xa9a9a9},
    {"darkgreen", 0x006400},
    {"darkgrey", 0xa9a9a9},
    {"darkkhaki", 0xbdb76b},
    {"darkmagenta", 0x8b008b},
    {"darkolivegreen", 0x556b2f},
    {"darkorange", 0xff8c00},
    {"darkorchid", 0x9932cc},
    {"darkred", 0x8b0000},
    {"darksalmon", 0xe9967a},
    {"darkseagreen", 0x8fbc8f},
    {"darkslateblue", 0x483d8b},
    {"darkslategray", 0x2f4f4f},
    {"darkslategrey", 0x2f4f4f},
    {"darkturquoise", 0x00ced1},
    {"darkviolet", 0x9400d3},
    {"deeppink", 0xff1493},
    {"deepskyblue", 0x00bfff},
    {"dimgray", 0x696969},
    {"dimgrey", 0x696969},
    {"dodgerblue", 0x1e90ff},
    {"firebrick", 0xb22222},
    {"floralwhite", 0xfffaf0},
    {"forestgreen", 0x228b22},
    {"fuchsia", 0xff00ff},
    {"gainsboro", 0xdcdcdc},
    {"ghostwhite", 0xf8f8ff},
    {"gold", 0xffd700},
    {"goldenrod", 0xdaa520},
    {"gray", 0x808080},
    {"green", 0x008000},
    {"greenyellow", 0xadff2f},
    {"grey", 0x808080},
    {"honeydew", 0xf0fff0},
    {"hotpink", 0xff69b4},
    {"indianred", 0xcd5c5c},
    {"indigo", 0x4b0082},
    {"ivory", 0xfffff0},
    {"khaki", 0xf0e68c},
    {"lavender", 0xe6e6fa},
    {"lavenderblush", 0xfff0f5},
    {"lawngreen", 0x7cfc00},
    {"lemonchiffon", 0xfffacd},
    {"lightblue", 0xadd8e6},
    {"lightcoral", 0xf08080},
    {"lightcyan", 0xe0ffff},
    {"lightgoldenrodyellow", 0xfafad2},
    {"lightgray", 0xd3d3d3},
    {"lightgreen", 0x90ee90},
    {"lightgrey", 0xd3d3d3},
    {"lightpink", 0xffb6c1},
    {"lightsalmon", 0xffa07a},
    {"lightseagreen", 0x20b2aa},
    {"lightskyblue", 0x87cefa},
    {"lightslategray", 0x778899},
    {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xb0c4de},
    {"lightyellow", 0xffffe0},
    {"lime", 0x00ff00},
    {"limegreen", 0x32cd32},
    {"linen", 0xfaf0e6},
    {"magenta", 0xff00ff},
    {"maroon", 0x800000},
    {"mediumaquamarine", 0x66cdaa},
    {"mediumblue", 0x0000cd},
    {"mediumorchid", 0xba55d3},
    {"mediumpurple", 0x9370db},
    {"mediumseagreen", 0x3cb371},
    {"mediumslateblue", 0x7b68ee},
    {"mediumspringgreen", 0x00fa9a},
    {"mediumturquoise", 0x48d1cc},
    {"mediumvioletred", 0xc71585},
    {"midnightblue", 0x191970},
    {"mintcream", 0xf5fffa},
    {"mistyrose", 0xffe4e1},
    {"moccasin", 0xffe4b5},
    {"navajowhite", 0xffdead},
    {"navy", 0x000080},
    {"oldlace", 0xfdf5e6},
    {"olive", 0x808000},
    {"olivedrab", 0x6b8e23},
    {"orange", 0xffa500},
    {"orangered", 0xff4500},
    {"orchid", 0xda70d6},
    {"palegoldenrod", 0xeee8aa},
    {"palegreen", 0x98fb98},
    {"paleturquoise", 0xafeeee},
    {"palevioletred", 0xdb7093},
    {"papayawhip", 0xffefd5},
    {"peachpuff", 0xffdab9},
    {"peru", 0xcd853f},
    {"pink", 0xffc0cb},
    {"plum", 0xdda0dd},
    {"powderblue", 0xb0e0e6},
    {"purple", 0x800080},
    {"rebeccapurple", 0x663399},
    {"red", 0xff0000},
    {"rosybrown", 0xbc8f8f},
    {"royalblue", 0x4169e1},
    {"saddlebrown", 0x8b4513},
    {"salmon", 0xfa8072},
    {"sandybrown", 0xf4a460},
    {"seagreen", 0x2e8b57},
    {"seashell", 0xfff5ee},
    {"sienna", 0xa0522d},
    {"silver", 0xc0c0c0},
    {"skyblue", 0x87ceeb},
    {"slateblue", 0x6a5acd},
    {"slategray", 0x708090},
    {"slategrey", 0x708090},
    {"snow", 0xfffafa},
    {"springgreen", 0x00ff7f},
    {"steelblue", 0x4682b4},
    {"tan", 0xd2b48c},
    {"teal", 0x008080},
    {"thistle", 0xd8bfd8},
    {"tomato", 0xff6347},
    {"turquoise", 0x40e0d0},
    {"violet", 0xee82ee},
    {"wheat", 0xf5deb3},
    {"white", 0xffffff},
    {"whitesmoke", 0xf5f5f5},
    {"yellow", 0xffff00},
    {"yellowgreen", 0x9acd32},
};

constexpr std::array<std::string_view, 6> kColourProperties = {
    "fill", "stroke", "stop-color", "flood-color", "lighting-color", "color"};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A channel of rgb(): a number 0-255 or a percentage, clamped.
std::optional<int> channel(std::string_view s) {
  s = trim(s);
  const bool percent = !s.empty() && s.back() == '%';
  if (percent) s.remove_suffix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  if (percent) v = v * 255.0 / 100.0;
  return static_cast<int>(std::clamp(v, 0.0, 255.0) + 0.5);
}

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

Rgb complement(Rgb c) { return {255 - c.r, 255 - c.g, 255 - c.b}; }

// One colour token inverted; nullopt when it is not a colour (none, currentColor, url(), ...).
std::optional<std::string> invert_token(std::string_view token) {
  const std::string t = lower(trim(token));
  if (t.size() > 1 && t[0] == '#') {
    const std::string_view h = std::string_view(t).substr(1);
    if (!std::all_of(h.begin(), h.end(), [](char c) { return hex_digit(c) >= 0; })) {
      return std::nullopt;
    }
    auto pair = [&](std::size_t i) { return hex_digit(h[i]) * 16 + hex_digit(h[i + 1]); };
    auto single = [&](std::size_t i) { return hex_digit(h[i]) * 17; };
    if (h.size() == 3 || h.size() == 4) {
      std::string out = hex(complement({single(0), single(1), single(2)}));
      if (h.size() == 4) out += std::string(1, h[3]) + h[3];
      return out;
    }
    if (h.size() == 6 || h.size() == 8) {
      std::string out = hex(complement({pair(0), pair(2), pair(4)}));
      if (h.size() == 8) out += h.substr(6);
      return out;
    }
    return std::nullopt;
  }
  const bool rgba = t.starts_with("rgba(");
  if ((t.starts_with("rgb(") || rgba) && t.back() == ')') {
    std::string_view args = std::string_view(t).substr(rgba ? 5 : 4);
    args.remove_suffix(1);
    // Commas or spaces between the channels; an alpha after a comma or a slash.
    std::string a(args);
    std::replace(a.begin(), a.end(), ',', ' ');
    std::string alpha;
    if (const auto slash = a.find('/'); slash != std::string::npos) {
      alpha = std::string(trim(std::string_view(a).substr(slash + 1)));
      a.resize(slash);
    }
    std::array<std::string, 5> parts;
    std::size_t n = 0, i = 0;
    while (i < a.size() && n < 5) {
      while (i < a.size() && a[i] == ' ') ++i;
      std::size_t j = i;
      while (j < a.size() && a[j] != ' ') ++j;
      if (j > i) parts[n++] = a.substr(i, j - i);
      i = j;
    }
    if (n == 4 && alpha.empty()) alpha = parts[3];
    if (n < 3 || n > 4 || (n == 4 && alpha != parts[3])) return std::nullopt;
    const auto r = channel(parts[0]), g = channel(parts[1]), b = channel(parts[2]);
    if (!r || !g || !b) return std::nullopt;
    const Rgb c = complement({*r, *g, *b});
    if (alpha.empty()) return hex(c);
    return "rgba(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) +
           "," + alpha + ")";
  }
  const bool hsla = t.starts_with("hsla(");
  if ((t.starts_with("hsl(") || hsla) && t.back() == ')') {
    std::string a(std::string_view(t).substr(hsla ? 5 : 4));
    a.pop_back();
    std::replace(a.begin(), a.end(), ',', ' ');
    std::string alpha;
    if (const auto slash = a.find('/'); slash != std::string::npos) {
      alpha = std::string(trim(std::string_view(a).substr(slash + 1)));
      a.resize(slash);
    }
    std::istringstream in(a);
    std::vector<std::string> parts;
    for (std::string p; in >> p;) parts.push_back(p);
    if (parts.size() == 4 && alpha.empty()) alpha = parts[3];
    if (parts.size() < 3 || parts.size() > 4) return std::nullopt;
    auto number = [](std::string v, bool percent) -> std::optional<double> {
      if (percent && (v.empty() || v.back() != '%')) return std::nullopt;
      if (percent) v.pop_back();
      if (!percent && v.ends_with("deg")) v.resize(v.size() - 3);
      double x = 0.0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
      if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(x)) return std::nullopt;
      return x;
    };
    const auto h = number(parts[0], false), sat = number(parts[1], true),
               light = number(parts[2], true);
    if (!h || !sat || !light) return std::nullopt;
    const double hue = std::fmod(std::fmod(*h, 360.0) + 360.0, 360.0) / 60.0;
    const double sv = std::clamp(*sat / 100.0, 0.0, 1.0), lv = std::clamp(*light / 100.0, 0.0, 1.0);
    const double chroma = (1.0 - std::abs(2.0 * lv - 1.0)) * sv;
    const double x = chroma * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0));
    double r = 0, g = 0, b = 0;
    if (hue < 1)
      r = chroma, g = x;
    else if (hue < 2)
      r = x, g = chroma;
    else if (hue < 3)
      g = chroma, b = x;
    else if (hue < 4)
      g = x, b = chroma;
    else if (hue < 5)
      r = x, b = chroma;
    else
      r = chroma, b = x;
    const double m = lv - chroma / 2.0;
    auto byte = [&](double c) {
      return static_cast<int>(std::clamp((c + m) * 255.0, 0.0, 255.0) + 0.5);
    };
    const Rgb c = complement({byte(r), byte(g), byte(b)});
    if (alpha.empty()) return hex(c);
    return "rgba(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) +
           "," + alpha + ")";
  }
  for (const auto& [name, value] : kNamed) {
    if (t == name) {
      return hex(complement({static_cast<int>(value >> 16), static_cast<int>((value >> 8) & 255),
                             static_cast<int>(value & 255)}));
    }
  }
  return std::nullopt;
}

// A property's value inverted: a colour, or a paint "url(#id) fallback" with its fallback;
// "!important" kept. Anything else is returned as it was.
std::string invert_value(std::string_view value) {
  std::string_view v = trim(value);
  std::string important;
  if (const auto bang = v.find('!'); bang != std::string_view::npos) {
    important = " " + std::string(trim(v.substr(bang)));
    v = trim(v.substr(0, bang));
  }
  if (v.starts_with("url(")) {
    const auto close = v.find(')');
    if (close == std::string_view::npos) return std::string(value);
    const std::string_view fallback = trim(v.substr(close + 1));
    if (fallback.empty()) return std::string(value);
    const auto inv = invert_token(fallback);
    return inv ? std::string(v.substr(0, close + 1)) + " " + *inv + important : std::string(value);
  }
  // Inkscape's "#rrggbb icc-color(...)": the sRGB colour inverted, the ICC one kept.
  std::string suffix;
  if (const auto icc = v.find("icc-color("); icc != std::string_view::npos && icc > 0) {
    suffix = " " + std::string(trim(v.substr(icc)));
    v = trim(v.substr(0, icc));
  }
  const auto inv = invert_token(v);
  return inv ? *inv + suffix + important : std::string(value);
}

bool is_colour_property(std::string_view name) {
  const std::string n = lower(trim(name));
  return std::find(kColourProperties.begin(), kColourProperties.end(), n) !=
         kColourProperties.end();
}

// CSS declarations "a: b; c: d" with the colour properties' values inverted.
std::string invert_declarations(std::string_view text) {
  std::string out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view decl = text.substr(start, end - start);
    const auto colon = decl.find(':');
    if (colon != std::string_view::npos && is_colour_property(decl.substr(0, colon))) {
      out += std::string(decl.substr(0, colon + 1)) + invert_value(decl.substr(colon + 1));
    } else {
      out += decl;
    }
    if (end < text.size()) out += ';';
    start = end + 1;
  }
  return out;
}

// A style sheet (comments out) with every rule's declarations inverted, its blocks split as
// the reader splits them (css_block_end), so that it declares what it did in every property
// but colour. An at-rule's block (@media) is inverted inside; its head and anything outside
// a block are kept.
std::string invert_sheet_text(std::string_view text, int depth = 0) {
  // Sheets nest at-rules a level or two; one nested deeper than any real sheet is kept as it
  // is rather than followed (no stack depth grows with the input).
  if (depth > 16) return std::string(text);
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto open = text.find('{', i);
    if (open == std::string_view::npos) {
      out += text.substr(i);
      break;
    }
    const std::size_t close = css_block_end(text, open);
    const std::string_view head = text.substr(i, open - i);
    const std::string_view body = text.substr(open + 1, std::min(close, text.size()) - open - 1);
    out += head;
    out += '{';
    out += trim(head).starts_with("@") ? invert_sheet_text(body, depth + 1)
                                       : invert_declarations(body);
    if (close < text.size()) out += '}';
    i = close + 1;
  }
  return out;
}

std::string invert_sheet(std::string_view css) {
  return invert_sheet_text(without_css_comments(css));
}

bool declares(std::string_view style, std::string_view property) {
  std::size_t start = 0;
  while (start < style.size()) {
    std::size_t end = style.find(';', start);
    if (end == std::string_view::npos) end = style.size();
    const std::string_view decl = style.substr(start, end - start);
    const auto colon = decl.find(':');
    if (colon != std::string_view::npos && lower(trim(decl.substr(0, colon))) == property) {
      return true;
    }
    start = end + 1;
  }
  return false;
}

bool sets(const pugi::xml_node& e, const char* property) {
  return e.attribute(property) || declares(e.attribute("style").value(), property);
}

void invert_element(pugi::xml_node e) {
  for (pugi::xml_attribute a : e.attributes()) {
    if (is_colour_property(a.name())) {
      a.set_value(invert_value(a.value()).c_str());
    } else if (std::string_view(a.name()) == "style") {
      a.set_value(invert_declarations(a.value()).c_str());
    }
  }
  const std::string_view name = xml::local_name(e);
  if (name == "mask") {
    // A mask's colours are its luminance, not paint: kept, and kept from the inverted
    // defaults the root is given.
    if (!sets(e, "fill")) e.append_attribute("fill") = "#000000";
    if (!sets(e, "color")) e.append_attribute("color") = "#000000";
    return;
  }
  if ((name == "feFlood" || name == "feDropShadow") && !sets(e, "flood-color")) {
    e.append_attribute("flood-color") = "#ffffff";
  }
  if ((name == "feDiffuseLighting" || name == "feSpecularLighting") && !sets(e, "lighting-color")) {
    e.append_attribute("lighting-color") = "#000000";
  }
  if (name == "style") {
    // The sheet's text children become one CDATA section of the inverted sheet, where the
    // first of them was; any element inside stays as it was.
    const std::string inverted = invert_sheet(style_text(e));
    pugi::xml_node first;
    for (pugi::xml_node c = e.first_child(); c;) {
      const pugi::xml_node next = c.next_sibling();
      if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        if (!first) {
          first = e.insert_child_before(pugi::node_cdata, c);
          first.set_value(inverted.c_str());
        }
        e.remove_child(c);
      }
      c = next;
    }
    if (!first) e.append_child(pugi::node_cdata).set_value(inverted.c_str());
    return;
  }
  if (name == "stop" && !sets(e, "stop-color")) e.append_attribute("stop-color") = "#ffffff";
  for (pugi::xml_node c : e.children()) {
    if (c.type() == pugi::node_element) invert_element(c);
  }
}

}  // namespace

std::string invert_colours(std::string_view text, const std::string& name) {
  xml::Parsed parsed = xml::parse(text, name);
  pugi::xml_node root = parsed.doc.document_element();
  if (root) {
    invert_element(root);
    // The initial values that are colours: fill and color are black.
    if (!sets(root, "fill")) root.append_attribute("fill") = "#ffffff";
    if (!sets(root, "color")) root.append_attribute("color") = "#ffffff";
  }
  return xml::serialize(parsed.doc);
}

}  // namespace flourish::svg
