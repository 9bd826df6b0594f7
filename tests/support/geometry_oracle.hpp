// Brute-force geometry for tests: the slow, obviously right answers that the fast core
// is checked against. Also the tolerances every test uses, scaled to the scene.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "flourish/geometry.hpp"

namespace flourish::testing {

// Two shapes "overlap" only beyond this, relative to the scene's size.
inline double overlap_tolerance(double scale) { return 1e-9 * std::max(1.0, scale); }

inline double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  double t = len2 > 0.0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ab.x), p.y - (a.y + t * ab.y));
}

inline double polyline_distance(Vec2 p, std::span<const Vec2> pts) {
  double d = std::numeric_limits<double>::infinity();
  if (pts.size() == 1) return std::hypot(p.x - pts[0].x, p.y - pts[0].y);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    d = std::min(d, segment_distance(p, pts[i], pts[i + 1]));
  return d;
}

// Even-odd point in polygon by a ray to +x.
inline bool inside_even_odd(Vec2 p, std::span<const Vec2> poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (x > p.x) in = !in;
    }
  }
  return in;
}

inline double polygon_signed_distance(Vec2 p, std::span<const Vec2> poly) {
  std::vector<Vec2> ring(poly.begin(), poly.end());
  ring.push_back(poly.front());
  const double d = polyline_distance(p, ring);
  return inside_even_odd(p, poly) ? -d : d;
}

inline double canvas_signed_distance(Vec2 p, double w, double h) {
  const double dx = std::max(-p.x, p.x - w), dy = std::max(-p.y, p.y - h);
  if (dx <= 0 && dy <= 0) return std::min({p.x, w - p.x, p.y, h - p.y});
  return -std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

}  // namespace flourish::testing
