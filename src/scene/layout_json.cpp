// The layout output of SCENE.md ("Layout output"): written for machines, laid out for people
// too. Each top-level key is on its own line and each curve, region, proxy and warning on one
// line of its own, so that the output greps and diffs well. Numbers are nlohmann's shortest
// round-trip form of each double. Proxies, which may number a million, are written directly
// (std::to_chars, also the shortest round-trip form) rather than built as JSON values first.
#include <charconv>
#include <string>
#include <vector>

#include "flourish/scene.hpp"
#include "json_reader.hpp"

namespace flourish {
namespace {

using detail::Json;

Json point(Vec2 p) { return Json::array({p.x, p.y}); }

Json points(const std::vector<Vec2>& pts) {
  Json a = Json::array();
  for (Vec2 p : pts) a.push_back(point(p));
  return a;
}

const char* side_name(Side s) {
  switch (s) {
    case Side::left:
      return "left";
    case Side::right:
      return "right";
    default:
      return "none";
  }
}

void append_number(std::string& s, double v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  s.append(buf, end);
}

// One proxy as one compact JSON object, keys in SCENE.md's order.
void append_proxy(std::string& s, const Proxy& p) {
  s += "{\"x\":";
  append_number(s, p.center.x);
  s += ",\"y\":";
  append_number(s, p.center.y);
  s += ",\"r\":";
  append_number(s, p.radius);
  s += ",\"side\":\"";
  s += side_name(p.side);
  s += '"';
  if (p.curve >= 0) s += ",\"curve\":" + std::to_string(p.curve);
  if (p.foot) {
    s += ",\"foot\":[";
    append_number(s, p.foot->x);
    s += ',';
    append_number(s, p.foot->y);
    s += ']';
  }
  s += ",\"motif\":";
  s += p.motif ? std::to_string(*p.motif) : "null";
  s += ",\"angle\":";
  append_number(s, p.angle);
  s += ",\"flip\":";
  s += p.flip ? "true" : "false";
  if (p.place == Place::image) s += ",\"image\":true";
  if (p.region >= 0) s += ",\"region\":" + std::to_string(p.region);
  s += '}';
}

std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

// An array with one compact element per line, indented under a top-level key.
std::string lines(const std::vector<Json>& elements) {
  if (elements.empty()) return "[]";
  std::string s = "[\n";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    s += "    " + dump(elements[i]) + (i + 1 < elements.size() ? ",\n" : "\n");
  }
  return s + "  ]";
}

}  // namespace

std::string layout_to_json(const Layout& layout, const LayoutInput& input) {
  std::vector<Json> curves;
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    Json c;
    c["polyline"] = i < layout.sampled.size() ? points(layout.sampled[i].polyline) : Json::array();
    c["half_width"] = input.curves[i].half_width;
    c["obstacle"] = input.curves[i].obstacle;
    curves.push_back(std::move(c));
  }

  std::vector<Json> no_draw;
  for (const auto& polygon : input.no_draw) {
    no_draw.push_back({{"polygon", points(polygon)}, {"active", input.no_draw_active}});
  }

  const Totals& t = layout.totals;
  Json totals;
  totals["by"] = balance_name(t.by);
  totals["left"] = t.left;
  totals["right"] = t.right;
  totals["before"] = {{"left", t.before_left}, {"right", t.before_right}};
  totals["balanced"] = t.balanced;

  std::vector<Json> warnings, codes;
  for (const Warning& w : layout.warnings) {
    warnings.emplace_back(w.message);
    codes.emplace_back(w.code);
  }

  Json canvas;
  canvas["width"] = input.width;
  canvas["height"] = input.height;

  std::string s = "{\n";
  s += "  \"flourish\": 1,\n";
  s += "  \"canvas\": " + dump(canvas) + ",\n";
  s += "  \"curves\": " + lines(curves) + ",\n";
  s += "  \"no_draw\": " + lines(no_draw) + ",\n";
  if (!layout.symmetry.empty()) {
    // Each map as SVG's matrix(a b c d e f), the curves drawn under each too.
    std::vector<Json> maps;
    for (const Isometry& g : layout.symmetry) {
      maps.push_back(Json::array({g.linear[0][0], g.linear[0][1], g.linear[1][0], g.linear[1][1],
                                  g.offset.x, g.offset.y}));
    }
    s += "  \"symmetry\": " + lines(maps) + ",\n";
  }
  // The proxies, the bulk of the text, are written in place: no copy of megabytes.
  s.reserve(s.size() + layout.proxies.size() * 160 + 1024);
  s += "  \"proxies\": ";
  s += layout.proxies.empty() ? "[]" : "[\n";
  for (std::size_t i = 0; i < layout.proxies.size(); ++i) {
    s += "    ";
    append_proxy(s, layout.proxies[i]);
    s += i + 1 < layout.proxies.size() ? ",\n" : "\n";
  }
  if (!layout.proxies.empty()) s += "  ]";
  s += ",\n";
  s += "  \"totals\": " + dump(totals) + ",\n";
  s += "  \"warnings\": " + lines(warnings) + ",\n";
  s += "  \"warning_codes\": " + lines(codes) + "\n";
  s += "}\n";
  return s;
}

}  // namespace flourish
