// A layout's density regions (LayoutInput::regions) as the stages ask them: which region a
// point lies in, and each region's sample distance, radii and motif ranges. Private to
// src/core/.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "flourish/layout.hpp"
#include "flourish/occupancy.hpp"

namespace flourish::detail {

// The least and the greatest radius a proxy may have anywhere: the input's, widened by the
// regions'. What bounds reach (a query's, a symmetry's margin, a closed curve's seam) takes
// the greatest; the fill's lattice the least.
inline double least_radius(const LayoutInput& in) {
  double r = in.min_radius;
  for (const DensityRegion& g : in.regions) r = std::min(r, g.min_radius.value_or(in.min_radius));
  return r;
}
inline double greatest_radius(const LayoutInput& in) {
  double r = in.max_radius;
  for (const DensityRegion& g : in.regions) r = std::max(r, g.max_radius.value_or(in.max_radius));
  return r;
}
// The least sample distance along any curve.
inline double least_sample_distance(const LayoutInput& in) {
  double d = in.seeding.sample_distance;
  for (const DensityRegion& g : in.regions) {
    d = std::min(d, g.sample_distance.value_or(in.seeding.sample_distance));
  }
  return d;
}

// Region -1 stands for "in none": the input's own settings. Under a symmetry each region
// holds its images too (those that come near the canvas), so that an element and its images,
// which share their radius and motif, are all in one region: a region drawn on one half of a
// mirror acts on both, one drawn across a band's seam on both sides of it.
class Regions {
 public:
  explicit Regions(const LayoutInput& input);

  bool any() const { return !settings_.empty(); }
  // The region holding p (the last listed of those that do), or -1. With a repeat, p is
  // first shifted onto the canvas; -1 for a point off it still.
  int at(Vec2 p) const;
  double min_radius(int region) const { return of(region).min_radius; }
  double max_radius(int region) const { return of(region).max_radius; }
  double sample_distance(int region) const { return of(region).sample_distance; }
  // The effective motif ranges (effective_ranges) proxies in the region are mapped by.
  const std::vector<MotifRange>& ranges(int region) const { return of(region).ranges; }

 private:
  struct Settings {
    double sample_distance = 0.0;
    double min_radius = 0.0;
    double max_radius = 0.0;
    std::vector<MotifRange> ranges;
  };
  const Settings& of(int region) const {
    return region < 0 ? input_ : settings_[static_cast<std::size_t>(region)];
  }

  double width_ = 0.0, height_ = 0.0;
  bool wrap_x_ = false, wrap_y_ = false;  // the axes a repeat runs along
  Settings input_;
  std::vector<Settings> settings_;
  // The regions' polygons and their images (none without regions), and the region each of
  // its polygons outlines, in the order added.
  std::optional<OccupancyGrid> grid_;
  std::vector<int> owner_;
};

// The stages that ask the regions, given them built once (the public ones build their own).
void sample_curves(const LayoutInput& input, const Regions& regions,
                   std::vector<SampledCurve>& out);
void seed_along_curves(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                       OccupancyGrid& grid, const Regions& regions, std::vector<Proxy>& out);
std::vector<Proxy> scatter(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                           OccupancyGrid& grid, const Regions& regions, Warnings& warnings);
// Balancing and mapping with each proxy's region's radii and ranges (Proxy::region).
Totals balance_proxies(std::vector<Proxy>& proxies, const LayoutInput& input,
                       const Regions& regions, Warnings& warnings);
void map_motifs(std::vector<Proxy>& proxies, const LayoutInput& input, const Regions& regions,
                Warnings& warnings);

}  // namespace flourish::detail
