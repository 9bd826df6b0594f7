// Seeding without the curve: the thesis's random scattering (5.2.3) and best-candidate blue
// noise here; the dense fill that always places the largest free circle next is fill.cpp.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <limits>
#include <numbers>
#include <span>

#include "fill.hpp"
#include "flourish/layout.hpp"
#include "random.hpp"
#include "regions.hpp"
#include "symmetry.hpp"
#include "tolerance.hpp"

namespace flourish {
namespace {

constexpr int kScatterRetries = 50;  // thesis: fifty chances per seed

Vec2 random_point(detail::Random& rng, const LayoutInput& in) {
  const double x = rng.uniform(0.0, in.width);
  return {x, rng.uniform(0.0, in.height)};
}

Proxy scattered(Vec2 c, double r, int region) {
  Proxy p;
  p.center = c;
  p.radius = r;
  p.region = region;
  return p;
}

// Thesis scattering: a seed on the curve is drawn again (up to fifty times); a seed whose
// minimum-radius proxy does not fit is not drawn; otherwise it grows until it touches.
std::vector<Proxy> scatter_thesis(const LayoutInput& in, OccupancyGrid& grid, detail::Random& rng,
                                  const detail::Symmetry& symmetry,
                                  const detail::Regions& regions) {
  const double gap = in.seeding.gap;
  std::vector<Proxy> out;
  for (int k = 0; k < in.seeding.count(); ++k) {
    Vec2 p{};
    bool found = false;
    for (int attempt = 0; attempt <= kScatterRetries && !found; ++attempt) {
      p = random_point(rng, in);
      found = grid.clearance_of(kStrokes, p, 0.0) >= 0.0;
    }
    if (!found) continue;
    const int region = regions.at(p);
    const double room = grid.clearance(p, regions.max_radius(region) + gap) - gap;
    if (room < regions.min_radius(region)) continue;
    const Proxy proxy = scattered(p, std::min(regions.max_radius(region), room), region);
    symmetry.add_disc(grid, proxy.center, proxy.radius);
    out.push_back(proxy);
  }
  return out;
}

// Mitchell's best candidate: of `candidates` random points, keep the one farthest from
// everything placed so far.
std::vector<Proxy> scatter_blue_noise(const LayoutInput& in, OccupancyGrid& grid,
                                      detail::Random& rng, const detail::Symmetry& symmetry,
                                      const detail::Regions& regions) {
  const double gap = in.seeding.gap;
  // Far enough to tell candidates apart.
  const double reach = 4.0 * detail::greatest_radius(in) + gap;
  std::vector<Proxy> out;
  for (int k = 0; k < in.seeding.count(); ++k) {
    Vec2 best{};
    double best_room = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < in.seeding.candidates; ++j) {
      const Vec2 p = random_point(rng, in);
      const double room = grid.clearance(p, reach);
      if (room > best_room) {
        best_room = room;
        best = p;
      }
    }
    const int region = regions.at(best);
    const double r = std::min(regions.max_radius(region), best_room - gap);
    if (r < regions.min_radius(region)) continue;
    const Proxy proxy = scattered(best, r, region);
    symmetry.add_disc(grid, proxy.center, proxy.radius);
    out.push_back(proxy);
  }
  return out;
}

}  // namespace

std::vector<Proxy> scatter(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                           OccupancyGrid& grid, Warnings& warnings) {
  return detail::scatter(input, sampled, grid, detail::Regions(input), warnings);
}

std::vector<Proxy> detail::scatter(const LayoutInput& input,
                                   const std::vector<SampledCurve>& sampled, OccupancyGrid& grid,
                                   const Regions& regions, Warnings& warnings) {
  detail::Random rng(input.seed ^ detail::kScatterStream);
  const detail::Symmetry symmetry(input);
  switch (input.seeding.mode) {
    case SeedingMode::scatter:
      return scatter_thesis(input, grid, rng, symmetry, regions);
    case SeedingMode::blue_noise:
      return scatter_blue_noise(input, grid, rng, symmetry, regions);
    case SeedingMode::fill:
      return detail::fill(input, sampled, grid, regions, warnings);
    case SeedingMode::curve:
      break;
  }
  return {};
}

}  // namespace flourish
