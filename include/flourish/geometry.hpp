// Plain geometric values shared by every layer of flourish.
// Canvas units throughout, origin top left, y down (as in SVG). No I/O, GLM only.
#pragma once

#include <cstdint>
#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>

namespace flourish {

using Vec2 = glm::dvec2;  // canvas units, y down

// Which side of its curve a proxy grew on. `none` is for scattered proxies.
// Left is on your left hand as you walk the curve from its first point, as seen on
// screen: for a unit tangent (tx, ty) the left normal is (ty, -tx).
enum class Side : std::uint8_t { left, right, none };

inline Vec2 left_normal(Vec2 unit_tangent) { return {unit_tangent.y, -unit_tangent.x}; }

// A rigid motion of the canvas, p -> linear * p + offset: a shift, a half turn, a mirror or
// a glide reflection. The symmetries a layout keeps are these (Layout::symmetry).
struct Isometry {
  glm::dmat2 linear{1.0};  // column-major, as GLM: linear[column][row]
  Vec2 offset{};

  Vec2 operator()(Vec2 p) const { return linear * p + offset; }
  // This map after `inner`.
  Isometry operator*(const Isometry& inner) const {
    return {linear * inner.linear, linear * inner.offset + offset};
  }
  // Whether it reverses the plane's orientation (a mirror or a glide): an element it maps is
  // drawn flipped.
  bool mirrors() const { return linear[0][0] * linear[1][1] - linear[1][0] * linear[0][1] < 0.0; }
};

}  // namespace flourish
