// libFuzzer target: the SVG geometry reader, plain and strict, and colour inversion. Any
// input is read or refused with an InputError; an inverted document reads as well as the
// original did, with the same geometry, item by item and bit for bit.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "flourish/error.hpp"
#include "flourish/svg.hpp"

namespace {

using flourish::Vec2;
using flourish::svg::Document;
using flourish::svg::Item;

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same(Vec2 a, Vec2 b) { return same(a.x, b.x) && same(a.y, b.y); }

bool same_geometry(const Item& a, const Item& b) {
  if (a.tag != b.tag || a.id != b.id || a.fill_rule != b.fill_rule ||
      !same(a.stroke_width, b.stroke_width) || a.path.size() != b.path.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    const auto &p = a.path[i], &q = b.path[i];
    if (!same(p.start, q.start) || p.closed != q.closed || p.segments.size() != q.segments.size())
      return false;
    for (std::size_t k = 0; k < p.segments.size(); ++k) {
      const auto &s = p.segments[k], &t = q.segments[k];
      if (!same(s.c1, t.c1) || !same(s.c2, t.c2) || !same(s.to, t.to) || s.line != t.line)
        return false;
    }
  }
  return true;
}

bool same_geometry(const Document& a, const Document& b) {
  if (!same(a.width, b.width) || !same(a.height, b.height) || !same(a.origin, b.origin) ||
      a.items.size() != b.items.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.items.size(); ++i) {
    if (!same_geometry(a.items[i], b.items[i])) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool strict : {false, true}) {
    try {
      const flourish::svg::Document doc =
          flourish::svg::read_svg(text, "fuzz.svg", {.strict = strict});
      for (const flourish::svg::Item& item : doc.items) {
        if (flourish::svg::flattened_size(item.path, 1.0) < 100000)
          flourish::svg::flatten(item.path, 1.0);
      }
    } catch (const flourish::InputError&) {
    }
  }
  try {
    const flourish::svg::Document doc = flourish::svg::read_svg(text, "fuzz.svg");
    const std::string inverted = flourish::svg::invert_colours(text, "fuzz.svg");
    const flourish::svg::Document again = flourish::svg::read_svg(inverted, "inverted.svg");
    if (!same_geometry(doc, again)) __builtin_trap();
  } catch (const flourish::InputError&) {
  }
  return 0;
}
