// Density regions: the settings of each, and the polygon index that says where a point lies.
#include "regions.hpp"

#include <cmath>

#include "grid.hpp"
#include "symmetry.hpp"

namespace flourish::detail {

Regions::Regions(const LayoutInput& input)
    : width_(input.width),
      height_(input.height),
      wrap_x_(input.symmetry.repeat != Repeat::none),
      wrap_y_(input.symmetry.repeat == Repeat::plane) {
  input_ = {input.seeding.sample_distance, input.min_radius, input.max_radius,
            effective_ranges(input.motifs, input.smart_ranges, input.min_radius, input.max_radius)};
  if (input.regions.empty()) return;
  grid_.emplace(input.width, input.height, grid_bucket_size(input));
  const Symmetry symmetry(input);
  settings_.reserve(input.regions.size());
  for (std::size_t k = 0; k < input.regions.size(); ++k) {
    const DensityRegion& g = input.regions[k];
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
    // check_layout_input gave it three points or more, and so each image.
    grid_->add_polygon(g.polygon);
    owner_.push_back(static_cast<int>(k));
    if (!symmetry.active()) continue;
    for (const std::vector<Vec2>& image : symmetry.polygon_images({g.polygon})) {
      grid_->add_polygon(image);
      owner_.push_back(static_cast<int>(k));
    }
  }
}

int Regions::at(Vec2 p) const {
  if (!grid_) return -1;
  if (wrap_x_ && std::isfinite(p.x)) p.x -= std::floor(p.x / width_) * width_;
  if (wrap_y_ && std::isfinite(p.y)) p.y -= std::floor(p.y / height_) * height_;
  if (!(p.x >= 0.0 && p.y >= 0.0 && p.x <= width_ && p.y <= height_)) return -1;
  thread_local std::vector<std::uint32_t> holding;
  grid_->polygons_at(p, holding);
  int region = -1;
  for (const std::uint32_t k : holding) region = std::max(region, owner_[k]);
  return region;
}

}  // namespace flourish::detail
