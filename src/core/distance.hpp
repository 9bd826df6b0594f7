// The distance tests the core shares: the occupancy grid's queries and the dense fill's bulk
// pass measure a segment the same way. Private to src/core/.
#pragma once

#include <algorithm>
#include <glm/geometric.hpp>

#include "flourish/geometry.hpp"

namespace flourish::detail {

// The distance from p to the segment a-b (to a when they coincide).
inline double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  double t = len2 > 0.0 ? glm::dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

// Whether the edge p-q crosses the horizontal line at y, half-open in y (a vertex on the line
// counts for the edge above it only), so that even-odd parity along a row is exact.
inline bool crosses_row(Vec2 p, Vec2 q, double y) { return (p.y > y) != (q.y > y); }

}  // namespace flourish::detail
