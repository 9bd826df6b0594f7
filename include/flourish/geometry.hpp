// Plain geometric values shared by every layer of flourish.
// Canvas units throughout, origin top left, y down (as in SVG). No I/O, GLM only.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>

namespace flourish {

using Vec2 = glm::dvec2;  // canvas units, y down

// Which side of its curve a proxy grew on. `none` is for scattered proxies.
// Left is on your left hand as you walk the curve from its first point, as seen on
// screen: for a unit tangent (tx, ty) the left normal is (ty, -tx).
enum class Side : std::uint8_t { left, right, none };

inline Vec2 left_normal(Vec2 unit_tangent) { return {unit_tangent.y, -unit_tangent.x}; }

}  // namespace flourish
