// Arc-length sampling (thesis 5.2.3, 6.1) and the obstacle polyline.
// Each proxy grows from a foot at the middle of one polyline segment, along that segment's
// normal: so a proxy that touches the curve there touches it exactly, without crossing,
// whenever its radius is within the local radius of curvature.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/geometric.hpp>

#include "flourish/curve.hpp"

namespace flourish {
namespace {

Vec2 unit_or(Vec2 v, Vec2 fallback) {
  const double len = glm::length(v);
  return len > 0.0 ? v / len : fallback;
}

}  // namespace

SampledCurve sample_curve(const Curve& curve, const SamplingOptions& options) {
  assert(options.spacing > 0.0 && options.max_polyline_spacing > 0.0);
  SampledCurve out;
  const double length = curve.length();
  out.length = length;
  const bool closed = curve.closed();

  // Sample positions: every `spacing` from the start; interpolation adds the midpoints
  // (n samples become 2n-1 on an open curve).
  std::vector<double> arcs;
  const double eps = 1e-9 * (1.0 + length);
  const auto whole = static_cast<std::size_t>(std::floor((length + eps) / options.spacing));
  std::size_t n =
      closed ? std::max<std::size_t>(
                   1, static_cast<std::size_t>(std::ceil((length - eps) / options.spacing)))
             : whole + 1;
  const double step = options.interpolate ? options.spacing / 2.0 : options.spacing;
  const std::size_t count = options.interpolate ? (closed ? 2 * n : 2 * n - 1) : n;
  arcs.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    double a = static_cast<double>(i) * step;
    if (closed && a >= length - eps) break;
    arcs.push_back(std::min(a, length));
  }

  // Foot positions in arc length: midway to the preceding sample; the start for the
  // first sample of an open curve; across the wrap gap for a closed curve.
  const std::size_t m = arcs.size();
  std::vector<double> feet(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (i > 0) {
      feet[i] = 0.5 * (arcs[i - 1] + arcs[i]);
    } else if (closed) {
      feet[i] = m > 1 ? 0.5 * (arcs[m - 1] + length) : 0.5 * length;
    } else {
      feet[i] = 0.0;
    }
  }
  // Half-length of each foot's own polyline segment: small enough that neighbouring
  // feet's segments never overlap.
  double min_gap = length;
  for (std::size_t i = 1; i < m; ++i) min_gap = std::min(min_gap, arcs[i] - arcs[i - 1]);
  if (closed && m > 0) min_gap = std::min(min_gap, length - arcs[m - 1]);
  // Chords are never longer than their arcs; the margin covers arc-length rounding.
  const double spacing = options.max_polyline_spacing * (1.0 - 1e-6);
  const double half = std::min(0.5 * spacing, 0.25 * min_gap);

  // Break positions of the polyline: a short segment centred on each foot, uniform fill
  // (at most max_polyline_spacing apart) between them.
  // Feet in order along the curve: the samples' own order, except that a closed curve's
  // first foot lies across the wrap, after all the others.
  std::vector<std::pair<double, std::size_t>> foot_order;  // (position, sample)
  foot_order.reserve(m);
  for (std::size_t i = 1; i < m; ++i) foot_order.emplace_back(feet[i], i);
  if (closed && m > 0) foot_order.emplace_back(feet[0], 0);
  const double start =
      closed ? (foot_order.empty() ? 0.0 : foot_order.back().first + half - length) : 0.0;
  const double end = closed ? start + length : length;
  std::vector<double> breaks;
  // Fill pieces: at most length / spacing plus one per gap; each foot adds two breaks.
  breaks.reserve(static_cast<std::size_t>(length / spacing) + 3 * m + 4);
  breaks.push_back(start);
  std::vector<std::ptrdiff_t> foot_segment(m, -1);
  auto fill_to = [&](double to) {
    const double from = breaks.back();
    const double span = to - from;
    if (span <= 0.0) return;
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(span / spacing)));
    for (std::size_t k = 1; k <= pieces; ++k) {
      breaks.push_back(k == pieces ? to : from + span * static_cast<double>(k) / pieces);
    }
  };
  for (const auto& [pos, sample] : foot_order) {
    fill_to(pos - half);
    foot_segment[sample] = static_cast<std::ptrdiff_t>(breaks.size()) - 1;
    breaks.push_back(pos + half);
  }
  fill_to(end);

  out.polyline.reserve(breaks.size());
  for (double b : breaks) {
    double s = b;
    if (closed) s = std::fmod(s + 2.0 * length, length);
    out.polyline.push_back(curve.point_at_length(s));
  }
  if (closed) out.polyline.back() = out.polyline.front();

  // Samples.
  out.samples.resize(m);
  for (std::size_t i = 0; i < m; ++i) out.samples[i].point = curve.point_at_length(arcs[i]);
  auto point = [&](std::size_t i) { return out.samples[i].point; };
  for (std::size_t i = 0; i < m; ++i) {
    Sample& s = out.samples[i];
    s.arc = arcs[i];
    Vec2 chord;
    if (i > 0) {
      chord = point(i) - point(i - 1);
    } else if (closed && m > 1) {
      chord = point(0) - point(m - 1);
    } else if (m > 1) {
      chord = point(1) - point(0);
    } else {
      chord = curve.tangent_at_length(0.0);
    }
    s.tangent = glm::length(chord) > 0.0 ? glm::normalize(chord) : curve.tangent_at_length(arcs[i]);
    s.normal = left_normal(s.tangent);
    if (foot_segment[i] >= 0) {
      const auto k = static_cast<std::size_t>(foot_segment[i]);
      const Vec2 a = out.polyline[k], b = out.polyline[k + 1];
      s.foot = 0.5 * (a + b);
      s.foot_normal = left_normal(unit_or(b - a, s.tangent));
    } else {  // the start of an open curve: the round end of its first segment
      s.foot = out.polyline.front();
      s.foot_normal = left_normal(unit_or(out.polyline[1] - out.polyline[0], s.tangent));
    }
  }
  return out;
}

void assign_sides(std::vector<Sample>& samples, std::array<int, 2> group_sizes, bool swap) {
  assert(group_sizes[0] >= 0 && group_sizes[1] >= 0 && group_sizes[0] + group_sizes[1] > 0);
  const int period = group_sizes[0] + group_sizes[1];
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int k = static_cast<int>(i % static_cast<std::size_t>(period));
    bool left = k < group_sizes[0];
    if (swap) left = !left;
    samples[i].side = left ? Side::left : Side::right;
  }
}

}  // namespace flourish
