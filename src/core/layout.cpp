// The whole layout: sampling, grid, seeding, balancing, mapping, element transforms.
#include "flourish/layout.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "random.hpp"

namespace flourish {
namespace {

// Degrees clockwise on screen (y down) that turn an upright motif to point along `up`.
double upright_angle(Vec2 up) {
  double a = std::atan2(up.x, -up.y) * 180.0 / std::numbers::pi;
  if (a < 0.0) a += 360.0;
  if (a >= 360.0) a -= 360.0;
  return a;
}

}  // namespace

Layout layout(const LayoutInput& input) {
  Layout out;
  out.sampled = sample_curves(input);
  OccupancyGrid grid = make_grid(input, out.sampled);

  if (input.seeding.mode == SeedingMode::curve) {
    out.proxies = seed_along_curves(input, out.sampled, grid);
  } else {
    out.proxies = scatter(input, out.sampled, grid, out.warnings);
  }
  out.totals = balance_proxies(out.proxies, input.balance, input.min_radius, input.seeding.gap,
                               input.curves, out.warnings);
  map_motifs(out.proxies, input.motifs, input.smart_ranges, input.min_radius, input.max_radius,
             out.warnings);

  detail::Random rng(input.seed ^ detail::kElementStream);
  for (Proxy& p : out.proxies) {
    if (input.orient && p.foot && glm::length(p.center - *p.foot) > 0.0) {
      p.angle = upright_angle(p.center - *p.foot);
      p.flip = false;
    } else {
      p.angle = rng.uniform(0.0, 360.0);
      p.flip = rng.coin();
    }
  }
  return out;
}

}  // namespace flourish
