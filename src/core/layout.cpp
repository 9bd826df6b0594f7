// The whole layout: sampling, grid, seeding, balancing, mapping, element transforms.
#include "flourish/layout.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "flourish/error.hpp"
#include "random.hpp"
#include "regions.hpp"
#include "symmetry.hpp"

namespace flourish {
namespace {

// Degrees clockwise on screen (y down) that turn an upright motif to point along `up`.
double upright_angle(Vec2 up) {
  double a = std::atan2(up.x, -up.y) * 180.0 / std::numbers::pi;
  if (a < 0.0) a += 360.0;
  if (a >= 360.0) a -= 360.0;
  return a;
}

// The pipeline into `out` and `grid`, reusing what memory they hold.
void lay_out(const LayoutInput& input, Layout& out, OccupancyGrid& grid) {
  if (auto problem = check_layout_input(input)) {
    throw InputError("layout input", problem->pointer, problem->reason);
  }
  out.warnings.clear();
  const detail::Regions regions(input);
  detail::sample_curves(input, regions, out.sampled);
  make_grid(input, out.sampled, grid);

  if (input.seeding.mode == SeedingMode::curve) {
    detail::seed_along_curves(input, out.sampled, grid, regions, out.proxies);
  } else {
    out.proxies = detail::scatter(input, out.sampled, grid, regions, out.warnings);
  }
  // The focal elements first, as placed.
  out.proxies.insert(out.proxies.begin(), input.focal.size(), Proxy{});
  for (std::size_t k = 0; k < input.focal.size(); ++k) {
    const FocalElement& f = input.focal[k];
    Proxy& p = out.proxies[k];
    p.center = f.center;
    p.radius = f.radius;
    p.motif = f.motif;
    p.angle = f.angle;
    p.flip = f.flip;
    p.place = Place::focal;
  }
  out.totals = detail::balance_proxies(out.proxies, input, regions, out.warnings);
  detail::map_motifs(out.proxies, input, regions, out.warnings);

  detail::Random rng(input.seed ^ detail::kElementStream);
  for (Proxy& p : out.proxies) {
    if (p.place == Place::focal) continue;  // turned as placed
    if (input.orient && p.foot && glm::length(p.center - *p.foot) > 0.0) {
      p.angle = upright_angle(p.center - *p.foot);
      p.flip = false;
    } else {
      p.angle = rng.uniform(0.0, 360.0);
      p.flip = rng.coin();
    }
  }
  const detail::Symmetry symmetry(input);
  symmetry.expand(out.proxies);
  out.symmetry = symmetry.drawn_maps();
}

}  // namespace

Layout layout(const LayoutInput& input) {
  // The grid is working memory, not part of the result: each thread keeps its own from call
  // to call (the grid's thousands of small bucket lists are most of a layout's allocations).
  thread_local OccupancyGrid grid(1.0, 1.0, 1.0);  // lay_out gives it the canvas
  Layout out;
  lay_out(input, out, grid);
  return out;
}

Layouter::Layouter() : grid_(1.0, 1.0, 1.0) {}

const Layout& Layouter::run(const LayoutInput& input) {
  lay_out(input, layout_, grid_);
  return layout_;
}

}  // namespace flourish
