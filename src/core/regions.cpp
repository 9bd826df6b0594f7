// Density regions: the settings of each, and the polygon index that says where a point lies.
#include "regions.hpp"

#include "grid.hpp"

namespace flourish::detail {

Regions::Regions(const LayoutInput& input)
    : width_(input.width), height_(input.height), grid_(1.0, 1.0, 1.0) {
  input_ = {input.seeding.sample_distance, input.min_radius, input.max_radius,
            effective_ranges(input.motifs, input.smart_ranges, input.min_radius, input.max_radius)};
  if (input.regions.empty()) return;
  grid_.reset(input.width, input.height, grid_bucket_size(input));
  settings_.reserve(input.regions.size());
  for (const DensityRegion& g : input.regions) {
    Settings s;
    s.sample_distance = g.sample_distance.value_or(input.seeding.sample_distance);
    s.min_radius = g.min_radius.value_or(input.min_radius);
    s.max_radius = g.max_radius.value_or(input.max_radius);
    // Without a list of its own, a region keeps the input's: a radius shows the same motif
    // in it as outside, the first and last ranges stretched over radii only it allows.
    s.ranges = g.motifs.empty()
                   ? effective_ranges(input.motifs, input.smart_ranges,
                                      std::min(s.min_radius, input.min_radius),
                                      std::max(s.max_radius, input.max_radius))
                   : effective_ranges(g.motifs, input.smart_ranges, s.min_radius, s.max_radius);
    settings_.push_back(std::move(s));
    grid_.add_polygon(g.polygon);  // check_layout_input gave it three points or more
  }
}

int Regions::at(Vec2 p) const {
  if (settings_.empty() || !(p.x >= 0.0 && p.y >= 0.0 && p.x <= width_ && p.y <= height_)) {
    return -1;
  }
  thread_local std::vector<std::uint32_t> holding;
  grid_.polygons_at(p, holding);
  return holding.empty() ? -1 : static_cast<int>(holding.back());
}

}  // namespace flourish::detail
