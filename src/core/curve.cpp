// Catmull-Rom segments in power basis, with a per-segment arc-length table built by
// adaptive Gauss-Legendre quadrature so that arc length is known to ~1e-10 relative.
#include "flourish/curve.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "flourish/error.hpp"

namespace flourish {
namespace {

// Five-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kGaussNodes{0.0, -0.5384693101056831, 0.5384693101056831,
                                            -0.9061798459386640, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights{0.5688888888888889, 0.4786286704993665,
                                              0.4786286704993665, 0.2369268850561891,
                                              0.2369268850561891};

constexpr int kTableIntervals = 16;  // table subdivisions per segment, at least
constexpr double kTableArc = 4.0;    // ... and about this much arc length each
constexpr double kLengthTolerance = 1e-11;
constexpr int kMaxDepth = 12;

// Hermite tangents (scaled to u in [0, 1]) at p1 and p2 for the segment p1 -> p2.
std::pair<Vec2, Vec2> tangents(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3,
                               double tension, Parameterization param) {
  if (param == Parameterization::uniform) {
    return {tension * (p2 - p0), tension * (p3 - p1)};
  }
  // Centripetal: knot spacing |p_{i+1} - p_i|^(1/2); tension 1/2 gives the standard curve.
  const double d0 = std::sqrt(glm::length(p1 - p0));
  const double d1 = std::sqrt(glm::length(p2 - p1));
  const double d2 = std::sqrt(glm::length(p3 - p2));
  const Vec2 m1 = ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1) * d1;
  const Vec2 m2 = ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2) * d1;
  return {2.0 * tension * m1, 2.0 * tension * m2};
}

}  // namespace

std::array<double, 4> catmull_rom_basis(double t, double u) {
  const double u2 = u * u;
  const double u3 = u2 * u;
  return {-t * u + 2.0 * t * u2 - t * u3, 1.0 + (t - 3.0) * u2 + (2.0 - t) * u3,
          t * u + (3.0 - 2.0 * t) * u2 + (t - 2.0) * u3, -t * u2 + t * u3};
}

std::vector<Vec2> usable_points(const std::vector<Vec2>& points, bool closed) {
  std::vector<Vec2> out;
  if (points.empty()) return out;
  Vec2 lo = points.front(), hi = lo;
  for (const Vec2& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double eps = 1e-9 * std::max(1.0, glm::length(hi - lo));
  for (const Vec2& p : points) {
    if (out.empty() || glm::length(p - out.back()) > eps) out.push_back(p);
  }
  if (closed && out.size() > 1 && glm::length(out.front() - out.back()) <= eps) out.pop_back();
  return out;
}

std::vector<Bezier> usable_beziers(const std::vector<Bezier>& beziers) {
  std::vector<Bezier> out;
  for (const Bezier& b : beziers) {
    if (b[0] != b[1] || b[0] != b[2] || b[0] != b[3]) out.push_back(b);
  }
  return out;
}

Curve::Curve(const CurveShape& shape) : closed_(shape.closed) {
  if (!shape.beziers.empty()) {
    // Power basis of each Bezier: p0 + 3(p1 - p0) u + 3(p0 - 2p1 + p2) u^2 + ...
    for (const Bezier& b : shape.beziers) {
      for (Vec2 p : b) {
        if (!(std::isfinite(p.x) && std::isfinite(p.y))) {
          throw InputError("curve", "/beziers", "a control point is not a finite number");
        }
      }
    }
    for (const Bezier& b : usable_beziers(shape.beziers)) {
      if (points_.empty()) points_.push_back(b[0]);
      points_.push_back(b[3]);
      segments_.push_back({{b[0], 3.0 * (b[1] - b[0]), 3.0 * (b[0] - 2.0 * b[1] + b[2]),
                            -b[0] + 3.0 * b[1] - 3.0 * b[2] + b[3]}});
    }
    if (segments_.empty()) {
      throw InputError("curve", "/beziers", "the curve's segments have no length");
    }
  } else {
    for (Vec2 p : shape.points) {
      if (!(std::isfinite(p.x) && std::isfinite(p.y))) {
        throw InputError("curve", "/points", "a control point is not a finite number");
      }
    }
    points_ = usable_points(shape.points, shape.closed);
    if (points_.size() < (closed_ ? 3u : 2u)) {
      throw InputError("curve", "/points",
                       closed_ ? "a closed curve needs at least 3 distinct control points"
                               : "a curve needs at least 2 distinct control points");
    }
    if (!(shape.tension >= 0.0 && shape.tension <= 1.0)) {
      throw InputError("curve", "/tension", "expected a number from 0 to 1");
    }
    build_catmull_rom(shape);
  }
  build_tables();
}

void Curve::build_catmull_rom(const CurveShape& shape) {
  const std::size_t n = points_.size();
  const std::size_t count = closed_ ? n : n - 1;
  auto at = [&](std::ptrdiff_t i) -> Vec2 {
    const auto sn = static_cast<std::ptrdiff_t>(n);
    if (closed_) return points_[static_cast<std::size_t>(((i % sn) + sn) % sn)];
    if (i < 0) return 2.0 * points_[0] - points_[1];  // phantom end points
    if (i >= sn) return 2.0 * points_[n - 1] - points_[n - 2];
    return points_[static_cast<std::size_t>(i)];
  };
  segments_.reserve(count);
  for (std::size_t s = 0; s < count; ++s) {
    const auto i = static_cast<std::ptrdiff_t>(s);
    const Vec2 p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    const auto [m1, m2] = tangents(p0, p1, p2, p3, shape.tension, shape.parameterization);
    segments_.push_back(
        {{p1, m1, -3.0 * p1 - 2.0 * m1 + 3.0 * p2 - m2, 2.0 * p1 + m1 - 2.0 * p2 + m2}});
  }
}

void Curve::build_tables() {
  const std::size_t count = segments_.size();
  tables_.resize(count);
  segment_start_.resize(count);
  for (std::size_t s = 0; s < count; ++s) {
    LengthTable& t = tables_[s];
    t.u.push_back(0.0);
    t.s.push_back(0.0);
    t.v.push_back(glm::length(derivative(s, 0.0)));
    // Intervals of a few units of arc (estimated from the control polygon), so that u(s)
    // is nearly cubic within each.
    const double estimate = glm::length(point(s, 1.0) - point(s, 0.0)) +
                            0.5 * glm::length(derivative(s, 0.0)) +
                            0.5 * glm::length(derivative(s, 1.0));
    const int intervals = static_cast<int>(
        std::clamp(std::ceil(estimate / kTableArc), double(kTableIntervals), double(1 << 16)));
    for (int k = 1; k <= intervals; ++k) {
      const double u = static_cast<double>(k) / intervals;
      t.s.push_back(t.s.back() + segment_length_between(s, t.u.back(), u));
      t.u.push_back(u);
      t.v.push_back(glm::length(derivative(s, u)));
    }
    segment_start_[s] = total_length_;
    total_length_ += t.s.back();
    // Where u(s) is smooth, the Hermite guess is within a ten-millionth of the interval at
    // its middle (where a cubic's error peaks); there the inversion skips Newton.
    t.smooth.assign(t.u.size() - 1, 0);
    for (std::size_t k = 0; k + 1 < t.u.size(); ++k) {
      const double span = t.s[k + 1] - t.s[k];
      bool ok = t.v[k] > 0.0 && t.v[k + 1] > 0.0 && span > 0.0;
      if (ok) {
        const double target = 0.5 * span;
        const double guess = hermite_guess(t, k, target);
        ok = std::abs(gauss_length(s, t.u[k], guess) - target) <= 1e-7 * (1.0 + span);
      }
      t.smooth[k] = ok;
    }
  }
}

Vec2 Curve::point(std::size_t segment, double u) const {
  const auto& c = segments_[segment].c;
  return c[0] + u * (c[1] + u * (c[2] + u * c[3]));
}

Bezier Curve::bezier(std::size_t segment) const {
  const auto& c = segments_[segment].c;
  // The inverse of the power basis above: p1 = c0 + c1/3, p2 = c0 + 2 c1/3 + c2/3.
  return {c[0], c[0] + c[1] / 3.0, c[0] + (2.0 * c[1] + c[2]) / 3.0, c[0] + c[1] + c[2] + c[3]};
}

Vec2 Curve::derivative(std::size_t segment, double u) const {
  const auto& c = segments_[segment].c;
  return c[1] + u * (2.0 * c[2] + u * 3.0 * c[3]);
}

double Curve::gauss_length(std::size_t segment, double u0, double u1) const {
  const double h = 0.5 * (u1 - u0), m = 0.5 * (u0 + u1);
  double sum = 0.0;
  for (std::size_t k = 0; k < kGaussNodes.size(); ++k) {
    sum += kGaussWeights[k] * glm::length(derivative(segment, m + h * kGaussNodes[k]));
  }
  return sum * h;
}

double Curve::segment_length_between(std::size_t segment, double u0, double u1) const {
  // Adaptive: split until halves agree with the whole (cusps make the speed non-smooth).
  auto adapt = [&](auto&& self, double a, double b, double whole, int depth) -> double {
    const double m = 0.5 * (a + b);
    const double left = gauss_length(segment, a, m), right = gauss_length(segment, m, b);
    if (depth >= kMaxDepth || std::abs(left + right - whole) <= kLengthTolerance * (1.0 + whole)) {
      return left + right;
    }
    return self(self, a, m, left, depth + 1) + self(self, m, b, right, depth + 1);
  };
  if (u1 <= u0) return 0.0;
  return adapt(adapt, u0, u1, gauss_length(segment, u0, u1), 0);
}

double Curve::hermite_guess(const LengthTable& t, std::size_t k, double target) const {
  const double span = t.s[k + 1] - t.s[k], du = t.u[k + 1] - t.u[k];
  const double x = span > 0.0 ? target / span : 0.0;
  if (!(t.v[k] > 0.0 && t.v[k + 1] > 0.0)) return t.u[k] + du * x;
  const double m0 = span / (t.v[k] * du), m1 = span / (t.v[k + 1] * du);
  const double x2 = x * x, x3 = x2 * x;
  const double y = (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) + (x3 - x2) * m1;
  return t.u[k] + du * std::clamp(y, 0.0, 1.0);
}

std::pair<std::size_t, double> Curve::locate(double s) const {
  s = std::clamp(s, 0.0, total_length_);
  auto it = std::upper_bound(segment_start_.begin(), segment_start_.end(), s);
  const std::size_t seg = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::distance(segment_start_.begin(), it) - 1));
  const LengthTable& t = tables_[seg];
  const double local = std::clamp(s - segment_start_[seg], 0.0, t.s.back());
  auto jt = std::upper_bound(t.s.begin(), t.s.end(), local);
  const std::size_t k = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
      std::distance(t.s.begin(), jt) - 1, 0, static_cast<std::ptrdiff_t>(t.s.size()) - 2));
  return {seg, invert(seg, k, local)};
}

std::pair<std::size_t, double> Curve::locate(double s, Cursor& cursor) const {
  s = std::clamp(s, 0.0, total_length_);
  std::size_t seg = cursor.segment;
  // Forward from the cursor to the last segment starting at or before s, as the search in
  // locate(s) finds it; behind the cursor, that search.
  if (seg >= segments_.size() || segment_start_[seg] > s) {
    auto it = std::upper_bound(segment_start_.begin(), segment_start_.end(), s);
    seg = static_cast<std::size_t>(
        std::max<std::ptrdiff_t>(0, std::distance(segment_start_.begin(), it) - 1));
    cursor.interval = 0;
  } else {
    const std::size_t before = seg;
    while (seg + 1 < segments_.size() && segment_start_[seg + 1] <= s) ++seg;
    if (seg != before) cursor.interval = 0;
  }
  const LengthTable& t = tables_[seg];
  const double local = std::clamp(s - segment_start_[seg], 0.0, t.s.back());
  // The interval: a few steps forward from the cursor, else the search locate(s) does
  // (the last interval starting at or before `local`).
  std::size_t k = cursor.interval;
  if (k + 1 >= t.s.size() || t.s[k] > local) k = 0;
  for (int steps = 0; steps < 8 && k + 2 < t.s.size() && t.s[k + 1] <= local; ++steps) ++k;
  if (k + 2 < t.s.size() && t.s[k + 1] <= local) {
    auto jt = std::upper_bound(t.s.begin() + static_cast<std::ptrdiff_t>(k), t.s.end(), local);
    k = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
        std::distance(t.s.begin(), jt) - 1, 0, static_cast<std::ptrdiff_t>(t.s.size()) - 2));
  }
  cursor.segment = seg;
  cursor.interval = k;
  return {seg, invert(seg, k, local)};
}

double Curve::invert(std::size_t seg, std::size_t k, double local) const {
  const LengthTable& t = tables_[seg];
  double lo = t.u[k], hi = t.u[k + 1];
  const double target = local - t.s[k];
  const double span = t.s[k + 1] - t.s[k];
  if (span <= 0.0) return lo;
  // First guess: u(s) as a cubic Hermite between the nodes (du/ds = 1 / speed there), which
  // is enough where the table found it so; elsewhere Newton on the arc length from the node,
  // safeguarded by bisection. Within one table interval a single five-point rule is
  // accurate (the table itself is adaptive).
  double u = hermite_guess(t, k, target);
  if (t.smooth[k]) return u;
  for (int iter = 0; iter < 50; ++iter) {
    const double f = gauss_length(seg, t.u[k], u) - target;
    if (std::abs(f) <= 1e-12 * (1.0 + total_length_)) break;
    if (f > 0)
      hi = u;
    else
      lo = u;
    const double speed = glm::length(derivative(seg, u));
    double next = speed > 0.0 ? u - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo < 1e-15) break;
    u = next;
  }
  return u;
}

Vec2 Curve::point_at_length(double s) const {
  const auto [seg, u] = locate(s);
  return point(seg, u);
}

Vec2 Curve::point_at_length(double s, Cursor& cursor) const {
  const auto [seg, u] = locate(s, cursor);
  return point(seg, u);
}

Vec2 Curve::tangent_at_length(double s) const {
  const auto [seg, u] = locate(s);
  Vec2 d = derivative(seg, u);
  if (glm::length(d) == 0.0) {  // a cusp: use a nearby chord
    const double e = 1e-6;
    d = point(seg, std::min(1.0, u + e)) - point(seg, std::max(0.0, u - e));
  }
  return glm::normalize(d);
}

}  // namespace flourish
