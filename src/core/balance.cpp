// Balancing (thesis 5.2.5, figure 5.8): the heavier side's proxies shrink in turn, one unit
// of radius at a time and never below the minimum, until the next step would take its
// total below the other side's; that proxy then gets the exact radius that makes the totals
// equal. A proxy that shrinks stays tangent at its foot (or, if it was shrunk in place,
// keeps its centre), so it can never run into anything new.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>

#include "flourish/layout.hpp"

namespace flourish {
namespace {

double weight(double r, Balance by) { return by == Balance::area ? std::numbers::pi * r * r : r; }
double radius_for(double w, Balance by) {
  return by == Balance::area ? std::sqrt(std::max(0.0, w) / std::numbers::pi) : w;
}

std::string format_total(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

Totals balance_proxies(std::vector<Proxy>& proxies, Balance by, double min_radius, double gap,
                       const std::vector<LayoutCurve>& curves, std::vector<std::string>& warnings) {
  Totals totals{.by = by};
  bool any_scattered = false;
  for (const Proxy& p : proxies) {
    if (p.side == Side::left) totals.left += weight(p.radius, by);
    if (p.side == Side::right) totals.right += weight(p.radius, by);
    any_scattered = any_scattered || p.side == Side::none;
  }
  totals.before_left = totals.left;
  totals.before_right = totals.right;
  if (by == Balance::none) {
    totals.balanced = totals.left == totals.right;
    return totals;
  }
  if (any_scattered) {
    warnings.push_back("scattered proxies have no side of the curve and are not balanced");
    totals.balanced = false;
    return totals;
  }

  const bool left_heavy = totals.left > totals.right;
  const Side heavy_side = left_heavy ? Side::left : Side::right;
  double heavy = left_heavy ? totals.left : totals.right;
  const double light = left_heavy ? totals.right : totals.left;
  std::vector<std::size_t> heavy_proxies;
  double heavy_floor = 0.0;
  for (std::size_t i = 0; i < proxies.size(); ++i) {
    if (proxies[i].side != heavy_side) continue;
    heavy_proxies.push_back(i);
    heavy_floor += weight(min_radius, by);
  }

  auto resize = [&](Proxy& p, double r) {
    if (p.tangent && p.foot) {
      const Vec2 away = glm::normalize(p.center - *p.foot);
      const double hw = curves[static_cast<std::size_t>(p.curve)].obstacle
                            ? curves[static_cast<std::size_t>(p.curve)].half_width
                            : 0.0;
      p.center = *p.foot + away * (r + hw + gap);
    }
    p.radius = r;
  };

  if (heavy_floor > light) {
    for (std::size_t i : heavy_proxies) resize(proxies[i], std::min(proxies[i].radius, min_radius));
    heavy = heavy_floor;
    warnings.push_back("cannot be fully balanced (balanced as much as possible): left " +
                       format_total(left_heavy ? heavy : light) + ", right " +
                       format_total(left_heavy ? light : heavy) + " by " +
                       (by == Balance::area ? "area" : "radius"));
  } else if (heavy > light) {
    bool done = false;
    while (!done) {
      bool shrunk = false;
      for (std::size_t i : heavy_proxies) {
        Proxy& p = proxies[i];
        const double next = std::max(min_radius, p.radius - 1.0);
        if (next >= p.radius) continue;
        const double lost = weight(p.radius, by) - weight(next, by);
        if (heavy - lost <= light) {
          const double r = radius_for(light - (heavy - weight(p.radius, by)), by);
          resize(p, std::clamp(r, min_radius, p.radius));
          done = true;
          break;
        }
        heavy -= lost;
        resize(p, next);
        shrunk = true;
      }
      if (!shrunk) break;
    }
    heavy = 0.0;
    for (std::size_t i : heavy_proxies) heavy += weight(proxies[i].radius, by);
  }
  (left_heavy ? totals.left : totals.right) = heavy;
  totals.balanced = std::abs(totals.left - totals.right) <=
                    1e-9 * std::max({1.0, std::abs(totals.left), std::abs(totals.right)});
  return totals;
}

}  // namespace flourish
