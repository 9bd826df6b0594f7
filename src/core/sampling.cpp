// Arc-length sampling (thesis 5.2.3, 6.1) and the obstacle polyline.
// Each proxy grows from a foot at the middle of one polyline segment, along that segment's
// normal: so a proxy that touches the curve there touches it exactly, without crossing,
// whenever its radius is within the local radius of curvature.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/geometric.hpp>

#include "flourish/curve.hpp"
#include "flourish/error.hpp"

namespace flourish {
namespace {

Vec2 unit_or(Vec2 v, Vec2 fallback) {
  const double len = glm::length(v);
  return len > 0.0 ? v / len : fallback;
}

}  // namespace

SampledCurve sample_curve(const Curve& curve, const SamplingOptions& options) {
  SampledCurve out;
  sample_curve(curve, options, out);
  return out;
}

void sample_curve(const Curve& curve, const SamplingOptions& options, SampledCurve& out) {
  const bool varies = static_cast<bool>(options.spacing_at);
  const double least = varies ? std::min(options.spacing, options.spacing_floor) : options.spacing;
  if (!(least > 0.0 && options.max_polyline_spacing > 0.0 && std::isfinite(options.spacing) &&
        std::isfinite(least) && std::isfinite(options.max_polyline_spacing) &&
        curve.length() / std::min(least, options.max_polyline_spacing) <= 1e8)) {
    throw InputError("sampling", "",
                     "expected spacings above 0 that give at most 100000000 points on the curve");
  }
  out.points.clear();
  out.polyline.clear();
  out.path.clear();
  out.arcs.clear();
  for (std::size_t s = 0; s < curve.segment_count(); ++s) out.path.push_back(curve.bezier(s));
  const double length = curve.length();
  out.length = length;
  out.closed = curve.closed();
  const bool closed = out.closed;

  // Sample positions: every `spacing` from the start; interpolation adds the midpoints
  // (n samples become 2n-1 on an open curve). A closed curve stops short of its start.
  const double eps = 1e-9 * (1.0 + length);
  std::size_t m = 0;
  if (!varies) {
    const auto whole = static_cast<std::size_t>(std::floor((length + eps) / options.spacing));
    const std::size_t n =
        closed ? std::max<std::size_t>(
                     1, static_cast<std::size_t>(std::ceil((length - eps) / options.spacing)))
               : whole + 1;
    out.step = options.interpolate ? options.spacing / 2.0 : options.spacing;
    m = options.interpolate ? (closed ? 2 * n : 2 * n - 1) : n;
  } else {
    // Each sample's own spacing to the next, from where it lies; the midpoints between.
    Curve::Cursor walk;
    double longest = 0.0;
    for (double s = 0.0; closed ? (s < length - eps || out.arcs.empty()) : s <= length + eps;) {
      if (options.interpolate && !out.arcs.empty()) out.arcs.push_back(0.5 * (out.arcs.back() + s));
      out.arcs.push_back(std::min(s, length));
      const double d = options.spacing_at(curve.point_at_length(s, walk));
      if (!(d >= least && std::isfinite(d))) {
        throw InputError("sampling", "",
                         "a spacing from spacing_at is below spacing_floor or not a number");
      }
      longest = std::max(longest, d);
      s += d;
    }
    if (options.interpolate && closed) out.arcs.push_back(0.5 * (out.arcs.back() + length));
    out.step = options.interpolate ? longest / 2.0 : longest;
    m = out.arcs.size();
  }
  if (closed) {
    while (m > 1 && out.arc(m - 1) >= length - eps) --m;
    if (varies) out.arcs.resize(m);
  }

  // Foot positions in arc length: midway to the preceding sample; the start for the
  // first sample of an open curve; across the wrap gap for a closed curve.
  auto foot_at = [&](std::size_t i) {
    if (i > 0) return 0.5 * (out.arc(i - 1) + out.arc(i));
    return closed ? (m > 1 ? 0.5 * (out.arc(m - 1) + length) : 0.5 * length) : 0.0;
  };
  // Half-length of each foot's own polyline segment: small enough that neighbouring
  // feet's segments never overlap.
  double min_gap = length;
  for (std::size_t i = 1; i < m; ++i) min_gap = std::min(min_gap, out.arc(i) - out.arc(i - 1));
  if (closed) min_gap = std::min(min_gap, length - out.arc(m - 1));
  // Chords are never longer than their arcs; the margin covers arc-length rounding.
  const double spacing = options.max_polyline_spacing * (1.0 - 1e-6);
  const double half = std::min(0.5 * spacing, 0.25 * min_gap);

  // The polyline: a short segment centred on each foot, uniform fill (at most
  // max_polyline_spacing apart) between them. Feet in order along the curve are the
  // samples' own order, except that a closed curve's first foot lies across the wrap,
  // after all the others; its polyline starts just past that foot, at a negative position.
  const double start = closed ? foot_at(0) + half - length : 0.0;
  const double end = closed ? start + length : length;
  out.polyline.reserve(static_cast<std::size_t>(length / spacing) + 3 * m + 4);
  out.foot_segments.assign(m, SampledCurve::kStartFoot);
  Curve::Cursor cursor;
  double last = start;
  auto add_break = [&](double b) {
    last = b;
    const double s = closed ? std::fmod(b + 2.0 * length, length) : b;
    out.polyline.push_back(curve.point_at_length(s, cursor));
  };
  auto fill_to = [&](double to) {
    const double from = last;
    const double span = to - from;
    if (span <= 0.0) return;
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(span / spacing)));
    for (std::size_t k = 1; k <= pieces; ++k) {
      add_break(k == pieces ? to : from + span * static_cast<double>(k) / pieces);
    }
  };
  auto add_foot = [&](std::size_t i) {
    const double pos = foot_at(i);
    fill_to(pos - half);
    out.foot_segments[i] = static_cast<std::uint32_t>(out.polyline.size() - 1);
    add_break(pos + half);
  };
  add_break(start);
  for (std::size_t i = 1; i < m; ++i) add_foot(i);
  if (closed) add_foot(0);
  fill_to(end);
  if (closed) out.polyline.back() = out.polyline.front();

  out.points.reserve(m);
  cursor = {};
  for (std::size_t i = 0; i < m; ++i)
    out.points.push_back(curve.point_at_length(out.arc(i), cursor));
  out.sides.assign(m, Side::none);
}

double SampledCurve::arc(std::size_t i) const {
  if (!arcs.empty()) return arcs[i];
  return std::min(static_cast<double>(i) * step, length);
}

Vec2 SampledCurve::foot(std::size_t i) const {
  const std::uint32_t k = foot_segments[i];
  if (k == kStartFoot) return polyline.front();
  return 0.5 * (polyline[k] + polyline[k + 1]);
}

Vec2 SampledCurve::foot_normal(std::size_t i) const {
  const std::uint32_t k = foot_segments[i] == kStartFoot ? 0 : foot_segments[i];
  const Vec2 along = polyline.size() > k + 1 ? polyline[k + 1] - polyline[k] : Vec2{};
  // A polyline of one point (a curve of zero length has none): any direction will do.
  return left_normal(unit_or(along, Vec2{1.0, 0.0}));
}

Sample SampledCurve::sample(std::size_t i) const {
  const std::size_t m = size();
  Sample s;
  s.point = points[i];
  s.arc = arc(i);
  s.side = sides[i];
  s.foot = foot(i);
  s.foot_normal = foot_normal(i);
  Vec2 chord{};
  if (i > 0) {
    chord = points[i] - points[i - 1];
  } else if (closed && m > 1) {
    chord = points[0] - points[m - 1];
  } else if (m > 1) {
    chord = points[1] - points[0];
  }
  // No chord (a single sample, or two at one place): along the polyline at the foot.
  const Vec2 along{-s.foot_normal.y, s.foot_normal.x};
  s.tangent = unit_or(chord, along);
  s.normal = left_normal(s.tangent);
  return s;
}

void assign_sides(SampledCurve& samples, std::array<int, 2> group_sizes, bool swap) {
  if (!(group_sizes[0] >= 0 && group_sizes[1] >= 0 && group_sizes[0] <= 1000000 &&
        group_sizes[1] <= 1000000 && (group_sizes[0] > 0 || group_sizes[1] > 0))) {
    throw InputError("sampling", "/seeding/group_sizes",
                     "expected group sizes of 0 or more, not both 0");
  }
  const int period = group_sizes[0] + group_sizes[1];
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int k = static_cast<int>(i % static_cast<std::size_t>(period));
    bool left = k < group_sizes[0];
    if (swap) left = !left;
    samples.sides[i] = left ? Side::left : Side::right;
  }
}

}  // namespace flourish
