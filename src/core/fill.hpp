// Dense fill, seeding mode "fill": the largest free circle next. Private to src/core/.
#pragma once

#include <vector>

#include "flourish/layout.hpp"
#include "regions.hpp"

namespace flourish::detail {

// Places circles of radius min_radius to max_radius (less the gap; a density region's own
// where one's centre lies in it), the largest free one each time, until none of the minimum
// fits or scatter_count are placed; adds each to `grid`. Says in `warnings` when a large
// canvas made the candidates coarser.
std::vector<Proxy> fill(const LayoutInput& in, const std::vector<SampledCurve>& sampled,
                        OccupancyGrid& grid, const Regions& regions, Warnings& warnings);

}  // namespace flourish::detail
