// libFuzzer target: guide drawings (curves, no-draw polygons, the artwork document), and the
// curves they give measured and sampled as a layout would.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "flourish/curve.hpp"
#include "flourish/error.hpp"
#include "flourish/guide.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const flourish::svg::Guide guide = flourish::svg::read_guide(text, "fuzz.svg");
    for (const flourish::svg::GuideCurve& c : guide.curves) {
      bool finite = true;
      double extent = 0.0;
      for (const flourish::Bezier& b : c.beziers) {
        for (const flourish::Vec2& p : b) {
          finite = finite && std::isfinite(p.x) && std::isfinite(p.y);
          extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
        }
      }
      // What the scene check lets through: coordinates within a million units.
      if (!finite || extent > 1e6) continue;
      const flourish::Curve curve({.closed = c.closed, .beziers = c.beziers});
      if (!(curve.length() >= 0.0)) __builtin_trap();
      if (curve.length() / 50.0 < 20000) {
        const flourish::SampledCurve s = flourish::sample_curve(curve, {.spacing = 50.0});
        if (s.points.empty()) __builtin_trap();
      }
    }
  } catch (const flourish::InputError&) {
  }
  return 0;
}
