// Contact tolerance: two shapes whose distance is within rounding of zero touch.
#pragma once

#include <algorithm>

namespace flourish::detail {

// Relative to the scene's size: distances are computed from coordinates of that magnitude.
inline double touch_tolerance(double scale) { return 1e-11 * std::max(1.0, scale); }

}  // namespace flourish::detail
