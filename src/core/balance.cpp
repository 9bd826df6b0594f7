// Balancing (thesis 5.2.5, figure 5.8): the heavier side's proxies shrink in turn, one unit
// of radius at a time and never below the minimum, until the next step would take its
// total below the other side's; that proxy then gets the exact radius that makes the totals
// equal. A proxy that shrinks stays tangent at its foot (or, if it was shrunk in place,
// keeps its centre), so it can never run into anything new.
//
// By ink (the thesis's "balancing by texture map density", its future work) a proxy weighs
// the ink its element covers: ink(motif(r)) * r^2. The weight jumps where the mapping
// changes motif, so shrinking may even add weight, and an exact radius may not exist for
// the last proxy: then it takes the nearest weight above and the next proxy goes on.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "flourish/layout.hpp"
#include "regions.hpp"

namespace flourish {
namespace {

std::string format_total(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A proxy's weight by its radius, and radii for weights.
class Weigher {
 public:
  Weigher(Balance by, const std::vector<MotifRange>& ranges) : by_(by), ranges_(ranges) {}

  double operator()(double r) const {
    switch (by_) {
      case Balance::area:
        return std::numbers::pi * r * r;
      case Balance::ink: {
        const MotifRange* m = motif_of(r);
        return m ? m->ink * r * r : 0.0;
      }
      default:
        return r;
    }
  }

  // The radius that weighs `w`, by radius or area.
  double radius_for(double w) const {
    return by_ == Balance::area ? std::sqrt(std::max(0.0, w) / std::numbers::pi) : w;
  }

  // By ink: the largest radius in [lo, hi] that weighs exactly `w`, if there is one.
  std::optional<double> exact_radius(double w, double lo, double hi) const {
    w = std::max(0.0, w);
    auto within = [&](double r) { return r >= lo && r <= hi; };
    std::optional<double> best;
    for (const MotifRange& m : ranges_) {
      if (!m.enabled || !(m.ink > 0.0)) continue;
      const double r = std::sqrt(w / m.ink);
      if (within(r) && motif_of(r) == &m && (!best || r > *best)) best = r;
    }
    return best;
  }

  // The radius in [lo, hi] of the least weight that is at least `w` (hi weighs at least w).
  double lightest_above(double w, double lo, double hi) const {
    double best = hi, best_w = (*this)(hi);
    each_turning_point(lo, hi, [&](double r) {
      const double rw = (*this)(r);
      if (rw >= w && rw < best_w) {
        best = r;
        best_w = rw;
      }
    });
    return best;
  }

  // The radius in [lo, hi] that weighs least (the smallest such).
  double lightest(double lo, double hi) const {
    double best = hi, best_w = (*this)(hi);
    each_turning_point(lo, hi, [&](double r) {
      const double rw = (*this)(r);
      if (rw < best_w || (rw == best_w && r < best)) {
        best = r;
        best_w = rw;
      }
    });
    return best;
  }

 private:
  // Where the least weight of a stretch of radii [lo, hi] can be, besides hi (where the
  // callers start): lo and, by ink, each range's ends and the radius just past them (where
  // the next motif takes over); within one motif the weight grows with r.
  template <class Visit>
  void each_turning_point(double lo, double hi, Visit&& visit) const {
    visit(lo);
    if (by_ != Balance::ink) return;  // the weight grows with r: lo is the least
    for (const MotifRange& m : ranges_) {
      for (double b : {m.min, m.max}) {
        for (double r : {b, std::nextafter(b, hi + 1.0)}) {
          if (r >= lo && r <= hi) visit(r);
        }
      }
    }
  }

  // The range radius r maps to (motif_for_radius, the mapping's own rule).
  const MotifRange* motif_of(double r) const {
    const std::optional<std::size_t> i = motif_for_radius(ranges_, r);
    return i ? &ranges_[*i] : nullptr;
  }

  Balance by_;
  const std::vector<MotifRange>& ranges_;
};

// Balancing with each proxy's own weigher (its region's ranges, by ink) and least radius:
// weigh(p) and floor(p).
template <class Weigh, class Floor>
Totals balance_each(std::vector<Proxy>& proxies, Balance by, double gap,
                    const std::vector<LayoutCurve>& curves, Warnings& warnings, Weigh&& weigh,
                    Floor&& floor) {
  Totals totals{.by = by};
  bool any_scattered = false;
  for (const Proxy& p : proxies) {
    if (p.side == Side::left) totals.left += weigh(p)(p.radius);
    if (p.side == Side::right) totals.right += weigh(p)(p.radius);
    any_scattered = any_scattered || (p.side == Side::none && p.place != Place::focal);
  }
  totals.before_left = totals.left;
  totals.before_right = totals.right;
  if (by == Balance::none) {
    totals.balanced = totals.left == totals.right;
    return totals;
  }
  if (any_scattered) {
    warnings.push_back(
        {"balance-scattered", "scattered proxies have no side of the curve and are not balanced"});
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
    // A corner's tile keeps its size (it counts on its side): shrunk towards its foot, the
    // apex, one inside a corner would cross the edges.
    const Proxy& p = proxies[i];
    if (p.side != heavy_side || p.place == Place::corner) continue;
    heavy_proxies.push_back(i);
    heavy_floor += weigh(p)(weigh(p).lightest(floor(p), p.radius));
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
  auto total = [&] {
    double sum = 0.0;
    for (std::size_t i : heavy_proxies) sum += weigh(proxies[i])(proxies[i].radius);
    return sum;
  };
  auto totals_text = [&](double h) {
    return "left " + format_total(left_heavy ? h : light) + ", right " +
           format_total(left_heavy ? light : h) + " by " + balance_name(by);
  };

  bool warned = false;
  if (heavy_floor > light) {
    for (std::size_t i : heavy_proxies) {
      Proxy& p = proxies[i];
      if (p.radius > floor(p)) resize(p, weigh(p).lightest(floor(p), p.radius));
    }
    heavy = total();
    warnings.push_back(
        Warning{"balance-partial",
                "cannot be fully balanced (balanced as much as possible): " + totals_text(heavy)});
    warned = true;
  } else if (heavy > light) {
    bool done = false;
    while (!done) {
      bool shrunk = false;
      for (std::size_t i : heavy_proxies) {
        Proxy& p = proxies[i];
        const Weigher& weight = weigh(p);
        const double least = floor(p);
        const double next = std::max(least, p.radius - 1.0);
        if (next >= p.radius) continue;
        const double lost = weight(p.radius) - weight(next);
        // By ink the least weight on the way to `next` may lie between (a sparser motif).
        const double most_lost =
            by == Balance::ink ? weight(p.radius) - weight(weight.lightest(next, p.radius)) : lost;
        if (heavy - std::max(lost, most_lost) <= light) {
          const double target = light - (heavy - weight(p.radius));
          if (by != Balance::ink) {
            resize(p, std::clamp(weight.radius_for(target), least, p.radius));
            done = true;
            break;
          }
          if (const auto r = weight.exact_radius(target, next, p.radius)) {
            resize(p, *r);
            done = true;
            break;
          }
          // No radius weighs exactly that: the nearest weight above, and on to the next.
          const double r = weight.lightest_above(target, next, p.radius);
          if (r < p.radius) {
            heavy += weight(r) - weight(p.radius);
            resize(p, r);
            shrunk = true;
          }
          continue;
        }
        heavy -= lost;
        resize(p, next);
        shrunk = true;
      }
      if (!shrunk) break;
    }
    heavy = total();
  }
  (left_heavy ? totals.left : totals.right) = heavy;
  totals.balanced = std::abs(totals.left - totals.right) <=
                    1e-9 * std::max({1.0, std::abs(totals.left), std::abs(totals.right)});
  if (!totals.balanced && !warned) {
    warnings.push_back(
        Warning{"balance-partial",
                "cannot be fully balanced (balanced as much as possible): " + totals_text(heavy)});
  }
  return totals;
}

}  // namespace

const char* balance_name(Balance by) {
  switch (by) {
    case Balance::radius:
      return "radius";
    case Balance::area:
      return "area";
    case Balance::ink:
      return "ink";
    default:
      return "none";
  }
}

Totals balance_proxies(std::vector<Proxy>& proxies, Balance by, double min_radius, double gap,
                       const std::vector<LayoutCurve>& curves, Warnings& warnings,
                       const std::vector<MotifRange>& ranges) {
  const Weigher weight(by, ranges);
  return balance_each(
      proxies, by, gap, curves, warnings, [&](const Proxy&) -> const Weigher& { return weight; },
      [&](const Proxy&) { return min_radius; });
}

Totals detail::balance_proxies(std::vector<Proxy>& proxies, const LayoutInput& input,
                               const Regions& regions, Warnings& warnings) {
  // One weigher a region (by ink each weighs by its own ranges), the input's first.
  std::vector<Weigher> weighers;
  weighers.reserve(input.regions.size() + 1);
  for (int k = -1; k < static_cast<int>(input.regions.size()); ++k) {
    weighers.emplace_back(input.balance, regions.ranges(k));
  }
  return balance_each(
      proxies, input.balance, input.seeding.gap, input.curves, warnings,
      [&](const Proxy& p) -> const Weigher& {
        return weighers[static_cast<std::size_t>(p.region + 1)];
      },
      [&](const Proxy& p) { return regions.min_radius(p.region); });
}

}  // namespace flourish
