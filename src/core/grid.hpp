// The occupancy grid's bucket size for a layout, shared by the layout and the input check
// that bounds the work of its polygon index. Private to src/core/.
#pragma once

#include <algorithm>
#include <cmath>

#include "flourish/layout.hpp"
#include "regions.hpp"

namespace flourish::detail {

// Buckets near half the farthest a query looks (the largest radius, a density region's too,
// plus the gap), never so small that tiny proxies crowd the index nor so many that an empty
// canvas costs memory.
inline double grid_bucket_size(const LayoutInput& input) {
  return std::max({(greatest_radius(input) + input.seeding.gap) / 2.0, input.min_radius * 4.0,
                   std::hypot(input.width, input.height) / 1024.0});
}

// The grid holds at most this many buckets (OccupancyGrid doubles its bucket size until so).
inline constexpr double kMaxGridBuckets = 4194304.0;

// Where a bucket's reference point sits in it: off the centre by odd fractions, so that round
// coordinates typed by a person do not land on one.
inline constexpr double kReferenceOffset[2] = {0.0731, 0.0419};

}  // namespace flourish::detail
