// Helpers shared by the SVG sources; not part of the public API.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

#include "flourish/svg.hpp"

namespace flourish::svg {

// A straight segment as a cubic (controls at a third and two thirds).
Segment line_segment(Vec2 from, Vec2 to);

// Reads an SVG number at `pos` (sign, digits, fraction, exponent; "1e-3", ".5", "-.5"),
// moving `pos` past it; none (and `pos` unmoved) when there is none or it is not finite.
std::optional<double> scan_number(std::string_view text, std::size_t& pos);

}  // namespace flourish::svg
