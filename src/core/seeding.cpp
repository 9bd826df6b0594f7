// Seeding along the curve (thesis 5.2.3).
//
// The thesis starts each proxy at the largest radius and shrinks it one pixel at a time,
// moving it toward the curve, until it no longer intersects anything. The discs it tries
// all touch the curve at the same point and each holds the smaller ones, so the radii that
// fit are an interval from zero and the pixel search stops at its end. flourish asks the
// grid for that end directly (OccupancyGrid::growth_limit, exact for analytic obstacles),
// confirms it with one clearance query, and falls back to jumps of half the violation
// (safe, since clearance is 1-Lipschitz) if rounding or the raster disagree.
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <optional>

#include "flourish/layout.hpp"
#include "grid.hpp"
#include "regions.hpp"
#include "symmetry.hpp"
#include "tolerance.hpp"

namespace flourish {
namespace {

constexpr double kMinStep = 1.0 / 16.0;  // smallest jump: the result is within this of exact
constexpr int kMaxIterations = 4096;

}  // namespace

std::vector<SampledCurve> sample_curves(const LayoutInput& input) {
  std::vector<SampledCurve> out;
  sample_curves(input, out);
  return out;
}

void sample_curves(const LayoutInput& input, std::vector<SampledCurve>& out) {
  detail::sample_curves(input, detail::Regions(input), out);
}

void detail::sample_curves(const LayoutInput& input, const Regions& regions,
                           std::vector<SampledCurve>& out) {
  SamplingOptions options{.spacing = input.seeding.sample_distance,
                          .interpolate = input.seeding.interpolate,
                          .max_polyline_spacing = 1.0};
  // A region with a sample distance of its own spaces the samples that lie in it.
  const bool varies = std::any_of(input.regions.begin(), input.regions.end(),
                                  [](const DensityRegion& g) { return g.sample_distance; });
  if (varies) {
    options.spacing_at = [&](Vec2 p) { return regions.sample_distance(regions.at(p)); };
    options.spacing_floor = least_sample_distance(input);
  }
  out.resize(input.curves.size());
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    const Curve curve(input.curves[i].shape);
    sample_curve(curve, options, out[i]);
    assign_sides(out[i], input.seeding.group_sizes, input.seeding.swap_sides);
  }
}

OccupancyGrid make_grid(const LayoutInput& input, const std::vector<SampledCurve>& sampled) {
  OccupancyGrid grid(input.width, input.height, detail::grid_bucket_size(input));
  make_grid(input, sampled, grid);
  return grid;
}

void make_grid(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
               OccupancyGrid& grid) {
  const detail::Symmetry symmetry(input);
  grid.reset(input.width, input.height, detail::grid_bucket_size(input), symmetry.open_edges());
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    if (input.curves[i].obstacle)
      grid.add_polyline(sampled[i].polyline, input.curves[i].half_width);
  }
  if (input.no_draw_active) {
    for (const auto& polygon : input.no_draw) grid.add_polygon(polygon);
  }
  for (const FocalElement& f : input.focal) grid.add_circle(f.center, f.radius);
  for (const auto& outline : symmetry.panel_outlines(input, sampled)) grid.add_boundary(outline);
  if (symmetry.active()) {
    symmetry.add_obstacles(input, sampled, grid);  // the raster too, made symmetric
  } else if (input.raster) {
    grid.set_raster(*input.raster);
  }
}

std::vector<Proxy> seed_along_curves(const LayoutInput& input,
                                     const std::vector<SampledCurve>& sampled,
                                     OccupancyGrid& grid) {
  std::vector<Proxy> proxies;
  seed_along_curves(input, sampled, grid, proxies);
  return proxies;
}

void seed_along_curves(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                       OccupancyGrid& grid, std::vector<Proxy>& proxies) {
  detail::seed_along_curves(input, sampled, grid, detail::Regions(input), proxies);
}

void detail::seed_along_curves(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                               OccupancyGrid& grid, const Regions& regions,
                               std::vector<Proxy>& proxies) {
  // The largest radius anywhere: how far a proxy reaches (a region may allow more than the
  // input does).
  const double max_r = detail::greatest_radius(input);
  const double gap = input.seeding.gap;
  const double tol = detail::touch_tolerance(std::max({input.width, input.height, max_r}));
  // Each proxy goes into the grid with its images under the symmetry (none without one).
  const detail::Symmetry symmetry(input);
  auto add = [&](const Proxy& p) { symmetry.add_disc(grid, p.center, p.radius); };
  proxies.clear();
  std::size_t samples = 0;
  for (const SampledCurve& s : sampled) samples += s.size();
  const bool both = input.seeding.both_sides;
  proxies.reserve(both ? 2 * samples : samples);
  // Where sample i of curve ci grows from: its foot, or with a repeat, for a sample past the
  // canvas's edge, its image on the canvas (the curve's image lies there, in the grid and
  // drawn).
  auto foot_of = [&](std::size_t ci, std::size_t i) {
    const Vec2 foot = sampled[ci].foot(i);
    return foot + symmetry.wrap(foot);
  };
  // The proxy of sample i of curve ci grows on `side`, at most `cap` in radius; none if not
  // even the smallest its region (that of its foot) allows fits.
  auto grow = [&](std::size_t ci, std::size_t i, Side side, double cap,
                  int region) -> std::optional<Proxy> {
    const double hw = input.curves[ci].obstacle ? input.curves[ci].half_width : 0.0;
    const SampledCurve& sc = sampled[ci];
    const Vec2 foot = foot_of(ci, i);
    const Vec2 n = side == Side::left ? sc.foot_normal(i) : -sc.foot_normal(i);
    Proxy proxy;
    proxy.side = side;
    proxy.curve = static_cast<int>(ci);
    proxy.foot = foot;
    proxy.region = region;
    const double min_r = regions.min_radius(region);
    if (input.seeding.hug_curve) {
      // The hugging discs are nested, so the radius that fits is an interval from zero:
      // the grid says exactly where it ends.
      const Vec2 base = foot + n * (hw + gap);
      double r = grid.growth_limit(base, n, gap, cap, min_r - tol);
      if (r < min_r - tol) return std::nullopt;
      r = std::max(r, min_r);
      // Confirm with a plain clearance query, and come down by safe jumps if rounding
      // (or the raster) disagrees.
      for (int iter = 0; iter < kMaxIterations && r >= min_r; ++iter) {
        const Vec2 c = base + n * r;
        const double violation = r + gap - grid.clearance(c, r + gap);
        if (violation <= tol) {
          proxy.center = c;
          proxy.radius = r;
          proxy.tangent = true;
          return proxy;
        }
        r -= std::max(0.5 * violation, kMinStep);
      }
      return std::nullopt;
    }
    // In place: where the largest it may be (cap) would touch the curve.
    const Vec2 c = foot + n * (cap + hw + gap);
    const double r = std::min(cap, grid.clearance(c, cap + gap) - gap);
    if (r < min_r - tol) return std::nullopt;
    proxy.center = c;
    proxy.radius = std::max(r, min_r);
    proxy.tangent = r >= cap;
    return proxy;
  };
  // The largest radius sample i of curve ci may grow to: its region's largest, or less near
  // the ends of an open curve that tapers.
  const double taper = input.seeding.taper;
  auto cap_at = [&](std::size_t ci, std::size_t i, int region) {
    const SampledCurve& sc = sampled[ci];
    const double lo = regions.min_radius(region), hi = regions.max_radius(region);
    if (!(taper > 0.0) || sc.closed || sc.size() == 0) return hi;
    const double from_end = std::min(sc.arc(i), sc.arc(sc.size() - 1) - sc.arc(i));
    return lo + (hi - lo) * std::clamp(from_end / taper, 0.0, 1.0);
  };
  // Corners (EndMotifs::corner): where the feet on either side of a sample, a sample
  // distance apart, face directions more than the corner angle apart. Only with a corner
  // motif; each corner grows on every side the curve's group sizes use.
  const bool corners = input.ends.corner.has_value();
  const double corner_cos = std::cos(input.ends.corner_angle * std::numbers::pi / 180.0);
  auto is_corner = [&](std::size_t ci, std::size_t i) {
    const SampledCurve& sc = sampled[ci];
    const std::size_t n = sc.size();
    if (!corners || n < 3 || (!sc.closed && (i == 0 || i + 1 >= n))) return false;
    return glm::dot(sc.foot_normal(i), sc.foot_normal((i + 1) % n)) < corner_cos;
  };
  // The side a corner turns towards: the one whose normal at the foot before it points at
  // the foot after it.
  auto inner_side = [&](std::size_t ci, std::size_t i) {
    const SampledCurve& sc = sampled[ci];
    const std::size_t next = (i + 1) % sc.size();
    return glm::dot(sc.foot_normal(i), sc.foot(next) - sc.foot(i)) > 0.0 ? Side::left : Side::right;
  };
  // A corner's tiles grow on its bisector, its foot the corner's apex, as large as what is
  // around lets them be: inside, touching both edges (a proxy at the foot would meet the
  // other edge at once); outside, touching the apex. The radii that fit inside are not
  // nested, so the largest is searched for and then confirmed.
  auto grow_at_corner = [&](std::size_t ci, std::size_t i, Side side) -> std::optional<Proxy> {
    const SampledCurve& sc = sampled[ci];
    const std::size_t next = (i + 1) % sc.size();
    const double hw = input.curves[ci].obstacle ? input.curves[ci].half_width : 0.0;
    const double sign = side == Side::left ? 1.0 : -1.0;
    const Vec2 shift = symmetry.wrap(sc.points[i]);  // onto the canvas, as grow() does
    const Vec2 a = sc.foot(i) + shift, b = sc.foot(next) + shift;
    const Vec2 na = sc.foot_normal(i) * sign, nb = sc.foot_normal(next) * sign;
    // The apex: where the edges through the two feet meet (their tangents are the normals
    // turned a quarter), else the sample itself.
    const Vec2 ta{-na.y, na.x}, tb{-nb.y, nb.x};
    const double det = ta.x * tb.y - ta.y * tb.x;
    Vec2 apex = sc.points[i] + shift;
    if (std::abs(det) > 1e-9) {
      const Vec2 d = b - a;
      const double t = (d.x * tb.y - d.y * tb.x) / det;
      const Vec2 q = a + ta * t;
      const double spacing = i + 1 < sc.size() ? sc.arc(i + 1) - sc.arc(i) : sc.step;
      if (glm::length(q - apex) <= 2.0 * std::max(sc.step, spacing)) apex = q;
    }
    const Vec2 sum = na + nb;
    if (glm::length(sum) < 1e-9) return std::nullopt;  // a turn right back: no inside
    const Vec2 bis = sum / glm::length(sum);
    const bool inside = side == inner_side(ci, i);
    // Inside, the sine of half the corner's opening: the edges are that far from the
    // bisector a unit along it.
    const double sine = inside ? glm::dot(bis, na) : 1.0;
    if (!(sine > 1e-6)) return std::nullopt;
    // Its foot is the apex: the region there gives its radii.
    const int region = regions.at(apex);
    const double min_r = regions.min_radius(region);
    const double cap = cap_at(ci, i, region);
    auto centre = [&](double r) { return apex + bis * ((r + hw + gap) / sine); };
    auto fits = [&](double r) { return r + gap - grid.clearance(centre(r), r + gap) <= tol; };
    if (!fits(min_r)) return std::nullopt;
    double lo = min_r, hi = cap;
    if (fits(cap)) lo = cap;
    for (int k = 0; k < 48 && hi - lo > kMinStep * 1e-3; ++k) {
      const double mid = 0.5 * (lo + hi);
      (fits(mid) ? lo : hi) = mid;
    }
    Proxy proxy;
    proxy.side = side;
    proxy.curve = static_cast<int>(ci);
    proxy.foot = apex;
    proxy.region = region;
    proxy.center = centre(lo);
    proxy.radius = lo;
    proxy.tangent = true;
    return proxy;
  };
  std::vector<std::array<bool, 2>> uses_side(input.curves.size(), {both, both});
  for (std::size_t ci = 0; ci < input.curves.size() && corners; ++ci) {
    for (const Side s : sampled[ci].sides) {
      uses_side[ci][s == Side::left ? 0 : 1] |= s != Side::none;
    }
  }
  // The corners grow first, as a pattern brush lays its corner tiles before the side tiles
  // between them: the run then fills in up to them.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<Proxy>> corner_proxies;
  for (std::size_t ci = 0; ci < input.curves.size() && corners; ++ci) {
    for (std::size_t i = 0; i < sampled[ci].size(); ++i) {
      if (!is_corner(ci, i)) continue;
      std::vector<Proxy>& here = corner_proxies[{ci, i}];
      for (const Side side : {Side::left, Side::right}) {
        if (!uses_side[ci][side == Side::left ? 0 : 1]) continue;
        std::optional<Proxy> p = grow_at_corner(ci, i, side);
        if (!p) continue;
        p->place = Place::corner;
        add(*p);
        here.push_back(*p);
      }
    }
  }
  // Sample i of curve ci seeded into `into` (and the grid).
  auto seed = [&](std::size_t ci, std::size_t i, std::vector<Proxy>& into) {
    const int region = regions.at(foot_of(ci, i));
    const double cap = cap_at(ci, i, region);
    const SampledCurve& sc = sampled[ci];
    Place where = Place::run;
    if (!sc.closed && i == 0) where = Place::first;
    if (!sc.closed && i + 1 == sc.size() && i > 0) where = Place::last;
    auto place = [&](Proxy proxy) {
      add(proxy);
      proxy.place = where;
      into.push_back(proxy);
    };
    // A corner's tiles are in the grid already (and again after the seam's rebuild).
    if (const auto c = corner_proxies.find({ci, i}); c != corner_proxies.end()) {
      into.insert(into.end(), c->second.begin(), c->second.end());
      return;
    }
    if (!both) {
      if (auto p = grow(ci, i, sampled[ci].sides[i], cap, region)) place(*p);
      return;
    }
    // Both sides: a pair of one size, the smaller of what each side has room for (a
    // smaller disc fits where a larger one at the same foot did); where only one side has
    // room, it grows alone. Left first, unless the sides are swapped.
    const Side first = input.seeding.swap_sides ? Side::right : Side::left;
    const Side second = first == Side::left ? Side::right : Side::left;
    std::optional<Proxy> a = grow(ci, i, first, cap, region), b = grow(ci, i, second, cap, region);
    if (a && b && a->radius != b->radius) {
      const double r = std::min(a->radius, b->radius);
      (a->radius > r ? a : b) = grow(ci, i, a->radius > r ? first : second, r, region);
    }
    if (a) place(*a);
    if (b) place(*b);
  };
  // A closed curve's first samples grew with nothing yet at the loop's end, and its last
  // ones then squeezed in beside them: once the loop is closed, both grow again, the chain
  // running on from the end across the start (the seam), over a grid holding the rest.
  struct Again {
    std::size_t curve;
    std::size_t first;  // samples [0, first) and [tail, size) grow again
    std::size_t tail;
    std::size_t first_end;  // their proxies: [begin, first_end) and [tail_begin, end)
    std::size_t begin, tail_begin, end;
  };
  std::vector<Again> again;
  for (std::size_t ci = 0; ci < input.curves.size(); ++ci) {
    const SampledCurve& sc = sampled[ci];
    const double hw = input.curves[ci].obstacle ? input.curves[ci].half_width : 0.0;
    // The samples the other end of the loop can reach: within two of the largest proxies.
    std::size_t first = 0, tail = sc.size();
    if (sc.closed && sc.size() > 2) {
      const double reach = 2.0 * (max_r + gap + hw);
      const double length = sc.arc(sc.size() - 1);
      if (length > 3.0 * reach) {
        while (first < sc.size() && sc.arc(first) < reach) ++first;
        while (tail > first && sc.arc(tail - 1) > length - reach) --tail;
      }
    }
    Again a{ci, first, tail, 0, proxies.size(), 0, 0};
    a.first_end = a.tail_begin = a.begin;
    for (std::size_t i = 0; i < sc.size(); ++i) {
      if (i == tail) a.tail_begin = proxies.size();
      seed(ci, i, proxies);
      if (i + 1 == first) a.first_end = proxies.size();
    }
    if (tail == sc.size()) a.tail_begin = proxies.size();
    a.end = proxies.size();
    if (first > 0) again.push_back(a);
  }
  if (again.empty()) return;
  make_grid(input, sampled, grid);
  // The corners' tiles stay where they are, the seam's proxies growing again around them.
  for (const auto& [where, here] : corner_proxies) {
    for (const Proxy& p : here) add(p);
  }
  std::vector<bool> redone(proxies.size(), false);
  for (const Again& a : again) {
    for (std::size_t k = a.begin; k < a.first_end; ++k) redone[k] = true;
    for (std::size_t k = a.tail_begin; k < a.end; ++k) redone[k] = true;
  }
  for (std::size_t k = 0; k < proxies.size(); ++k) {
    if (!redone[k]) add(proxies[k]);
  }
  std::vector<Proxy> out, head, tail;
  out.reserve(proxies.size());
  auto copy = [&](std::size_t from, std::size_t to) {
    out.insert(out.end(), proxies.begin() + static_cast<std::ptrdiff_t>(from),
               proxies.begin() + static_cast<std::ptrdiff_t>(to));
  };
  std::size_t next = 0;
  for (const Again& a : again) {
    head.clear();
    tail.clear();
    for (std::size_t i = a.tail; i < sampled[a.curve].size(); ++i) seed(a.curve, i, tail);
    for (std::size_t i = 0; i < a.first; ++i) seed(a.curve, i, head);
    copy(next, a.begin);
    out.insert(out.end(), head.begin(), head.end());
    copy(a.first_end, a.tail_begin);
    out.insert(out.end(), tail.begin(), tail.end());
    next = a.end;
  }
  copy(next, proxies.size());
  proxies = std::move(out);
}

}  // namespace flourish
