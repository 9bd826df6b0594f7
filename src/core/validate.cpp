// The core's own check of a LayoutInput against limits.hpp, so that a layout given any values
// through the C++ API either runs in bounded time and memory or is refused, never asserts,
// hangs or crashes. The number formatter of every message lives here too.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "flourish/layout.hpp"
#include "flourish/limits.hpp"
#include "grid.hpp"
#include "regions.hpp"
#include "symmetry.hpp"

namespace flourish {

int SeedingOptions::count() const {
  // Scatter's 50 would fill one corner of a fill: its default is every circle that fits.
  if (scatter_count) return *scatter_count;
  return mode == SeedingMode::fill ? static_cast<int>(limits::kScatterCount.hi) : 50;
}

std::string format_number(double value) {
  // Fixed notation where people expect it ("1000000", not "1e+06"), shortest round trip.
  char buffer[64];
  const double magnitude = std::abs(value);
  const bool fixed = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
  auto result = fixed
                    ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
                    : std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_number(double value, int significant) {
  if (!std::isfinite(value)) return format_number(value);
  char buffer[64];
  auto rounded = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific,
                               std::max(0, significant - 1));
  double r = value;
  std::from_chars(buffer, rounded.ptr, r);
  return format_number(r);
}

std::string format_fixed(double value, int decimals) {
  char buffer[400];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed,
                              std::max(0, decimals));
  return std::string(buffer, result.ptr);
}

std::string expectation(const Range& r) {
  // Bounds to six significant digits: a computed bound (the canvas diagonal) reads 1131.37;
  // a whole bound as it is (1000000).
  auto bound = [](double v) {
    return v == std::floor(v) && std::abs(v) < 1e15 ? format_number(v) : format_number(v, 6);
  };
  std::string s = r.whole ? "a whole number" : "a number";
  const bool has_lo = std::isfinite(r.lo), has_hi = std::isfinite(r.hi);
  if (has_lo && has_hi && !r.lo_open) {
    return s + " from " + bound(r.lo) + " to " + bound(r.hi) + r.note;
  }
  if (has_lo) s += (r.lo_open ? " > " : " \u2265 ") + bound(r.lo);
  if (has_hi) s += (has_lo ? ", at most " : " at most ") + bound(r.hi) + r.note;
  return s;
}

Range limits::up_to_diagonal(double width, double height, double lo, bool lo_open) {
  return {.lo = lo,
          .hi = std::hypot(width, height),
          .lo_open = lo_open,
          .note = " (the canvas diagonal)"};
}

namespace {

using Problem = std::optional<InputProblem>;

std::string at(const std::string& pointer, std::size_t i) {
  return pointer + "/" + std::to_string(i);
}

Problem count(std::size_t n, std::size_t lo, std::size_t hi, const std::string& pointer,
              const std::string& what) {
  if (n >= lo && n <= hi) return std::nullopt;
  return InputProblem{pointer, "expected an array of " +
                                   (lo == 0 ? "at most " + std::to_string(hi)
                                            : std::to_string(lo) + " to " + std::to_string(hi)) +
                                   " " + what + ", got " + std::to_string(n)};
}

Problem points(const std::vector<Vec2>& pts, const std::string& pointer) {
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (auto p = range_problem(limits::kCoordinate, pts[k].x, at(at(pointer, k), 0))) return p;
    if (auto p = range_problem(limits::kCoordinate, pts[k].y, at(at(pointer, k), 1))) return p;
  }
  return std::nullopt;
}

double control_length(const CurveShape& c) {
  double length = 0.0;
  if (!c.beziers.empty()) {
    for (const Bezier& b : c.beziers) {
      length += glm::length(b[1] - b[0]) + glm::length(b[2] - b[1]) + glm::length(b[3] - b[2]);
    }
    return length;
  }
  for (std::size_t k = 1; k < c.points.size(); ++k) {
    length += glm::length(c.points[k] - c.points[k - 1]);
  }
  if (c.closed && c.points.size() > 1) length += glm::length(c.points.front() - c.points.back());
  return length;
}

Problem curve(const LayoutCurve& lc, const std::string& p) {
  const CurveShape& c = lc.shape;
  if (c.beziers.empty()) {
    if (auto e = count(c.points.size(), 2, kMaxCurvePoints, p + "/points", "control points [x, y]"))
      return e;
  } else if (c.beziers.size() > kMaxCurvePoints * 100) {
    return InputProblem{p, "more than " + std::to_string(kMaxCurvePoints * 100) + " segments"};
  }
  if (auto e = points(c.points, p + "/points")) return e;
  for (const Bezier& b : c.beziers) {
    for (Vec2 v : b) {
      if (!(limits::kCoordinate.holds(v.x) && limits::kCoordinate.holds(v.y))) {
        return InputProblem{p, "a coordinate beyond " + format_number(kMaxCoordinate) +
                                   " canvas units from the origin"};
      }
    }
  }
  if (auto e = range_problem(limits::kTension, c.tension, p + "/tension")) return e;
  if (!(lc.half_width >= 0.0 && lc.half_width <= 1.5 * kMaxStrokeWidth)) {
    return InputProblem{p + "/width", "expected an obstacle half-width from 0 to " +
                                          format_number(1.5 * kMaxStrokeWidth) + ", got " +
                                          format_number(lc.half_width)};
  }
  if (!c.beziers.empty()) {
    if (usable_beziers(c.beziers).empty()) {
      return InputProblem{p, "the curve's segments have no length"};
    }
    return std::nullopt;
  }
  const std::size_t distinct = usable_points(c.points, c.closed).size();
  if (distinct < 2) {
    return InputProblem{p + "/points",
                        "all control points are the same point (or nearly), so the curve has "
                        "no length"};
  }
  if (c.closed && distinct < 3) {
    return InputProblem{
        p + "/points",
        "a closed curve needs at least 3 distinct control points, got " + std::to_string(distinct)};
  }
  return std::nullopt;
}

Problem seeding(const SeedingOptions& o, double width, double height) {
  const std::string p = "/seeding";
  if (static_cast<int>(o.mode) < 0 || static_cast<int>(o.mode) > 3) {
    return InputProblem{p + "/mode", "not a seeding mode"};
  }
  if (auto e = range_problem(limits::kSampleDistance, o.sample_distance, p + "/sample_distance"))
    return e;
  for (std::size_t side = 0; side < 2; ++side) {
    if (auto e =
            range_problem(limits::kGroupSize, o.group_sizes[side], at(p + "/group_sizes", side)))
      return e;
  }
  if (o.group_sizes[0] == 0 && o.group_sizes[1] == 0) {
    return InputProblem{p + "/group_sizes",
                        "expected at least one side's group size above 0, got [0, 0]"};
  }
  if (auto e = range_problem(limits::up_to_diagonal(width, height, 0, false), o.gap, p + "/gap"))
    return e;
  if (auto e = range_problem(limits::kTaper, o.taper, p + "/taper")) return e;
  if (o.scatter_count) {
    if (auto e = range_problem(limits::kScatterCount, *o.scatter_count, p + "/scatter_count"))
      return e;
  }
  if (auto e = range_problem(limits::kCandidates, o.candidates, p + "/candidates")) return e;
  return std::nullopt;
}

// Calls f(lo, hi, length) for each span of a curve: a box that holds it and a length at
// least its own. A drawn curve's Bezier lies in its control points' box, no longer than its
// control polygon; a Catmull-Rom span from P[k] to P[k+1] lies within its four points' box
// grown by half the longer chord across them (its tangents' reach), and is no longer than its
// chord and those two chords' halves.
template <class F>
void each_span(const CurveShape& c, F&& f) {
  if (!c.beziers.empty()) {
    for (const Bezier& b : c.beziers) {
      Vec2 lo = b[0], hi = b[0];
      for (Vec2 v : b) lo = glm::min(lo, v), hi = glm::max(hi, v);
      f(lo, hi, glm::length(b[1] - b[0]) + glm::length(b[2] - b[1]) + glm::length(b[3] - b[2]));
    }
    return;
  }
  const std::size_t n = c.points.size();
  if (n < 2) return;
  const std::size_t spans = c.closed ? n : n - 1;
  auto at = [&](std::ptrdiff_t k) {
    const auto m = static_cast<std::ptrdiff_t>(n);
    if (c.closed) return c.points[static_cast<std::size_t>(((k % m) + m) % m)];
    return c.points[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, m - 1))];
  };
  for (std::size_t s = 0; s < spans; ++s) {
    const auto k = static_cast<std::ptrdiff_t>(s);
    const Vec2 p0 = at(k - 1), p1 = at(k), p2 = at(k + 1), p3 = at(k + 2);
    const double a = glm::length(p2 - p0), b = glm::length(p3 - p1);
    const double grow = 0.5 * std::max(a, b);
    const Vec2 lo = glm::min(glm::min(p0, p1), glm::min(p2, p3)) - Vec2{grow};
    const Vec2 hi = glm::max(glm::max(p0, p1), glm::max(p2, p3)) + Vec2{grow};
    f(lo, hi, glm::length(p2 - p1) + 0.5 * (a + b));
  }
}

// The work budgets: samples along curves whose control polygons are `curve_length` long (at
// the sample distance, and each density region's share at its own: the length of the spans
// whose boxes meet its bounding box (each_span), or the whole length where that is too long to
// work out or a symmetry may bring the curve into it elsewhere; never more than the whole length at
// the finest distance), blue-noise candidates.
std::optional<InputProblem> check_work(const LayoutInput& in, double curve_length) {
  const SeedingOptions& o = in.seeding;
  const double per = o.interpolate ? 2.0 : 1.0;
  double samples = curve_length / o.sample_distance * per;
  double segments = 0.0;
  for (const LayoutCurve& c : in.curves) {
    segments +=
        double(c.shape.beziers.empty() ? c.shape.points.size() : 3 * c.shape.beziers.size());
  }
  const bool clip = !in.symmetry.any() && segments * double(in.regions.size()) <= 1e7;
  double most = 0.0;
  std::size_t finest = 0;
  for (std::size_t k = 0; k < in.regions.size(); ++k) {
    const DensityRegion& g = in.regions[k];
    if (!g.sample_distance) continue;
    double inside = curve_length;
    if (clip) {
      Vec2 lo = g.polygon.front(), hi = lo;
      for (Vec2 v : g.polygon) lo = glm::min(lo, v), hi = glm::max(hi, v);
      inside = 0.0;
      for (const LayoutCurve& c : in.curves) {
        each_span(c.shape, [&](Vec2 slo, Vec2 shi, double length) {
          if (slo.x <= hi.x && shi.x >= lo.x && slo.y <= hi.y && shi.y >= lo.y) inside += length;
        });
      }
    }
    const double share = inside / *g.sample_distance * per;
    samples += share;
    if (share > most) most = share, finest = k;
  }
  // Nowhere are samples closer than the finest distance (overlapping regions overcount).
  samples = std::min(samples, curve_length / detail::least_sample_distance(in) * per);
  if (o.mode == SeedingMode::curve && samples > kMaxSamples) {
    const bool region = most > curve_length / o.sample_distance * per;
    return InputProblem{
        region ? at("/regions", finest) + "/sample_distance" : "/seeding/sample_distance",
        "the curves would need about " + format_number(std::round(samples)) +
            " samples at sample distance " + format_number(o.sample_distance) +
            (in.regions.empty() ? "" : " and the density regions' own") + "; at most " +
            format_number(kMaxSamples) + " are allowed (raise " +
            (region ? "this region's" : "the") + " sample distance or shorten the curves)"};
  }
  const double trials = double(o.count()) * double(o.candidates);
  if (o.mode == SeedingMode::blue_noise && trials > kMaxCandidateTrials) {
    return InputProblem{"/seeding/candidates",
                        "blue-noise seeding would try " + format_number(trials) +
                            " candidates (scatter_count x candidates); at most " +
                            format_number(kMaxCandidateTrials) + " are allowed"};
  }
  return std::nullopt;
}

// The work of the occupancy grid's polygon index: each edge is entered in every row of the
// grid it spans, and each polygon in every bucket whose reference point it holds. Both are
// counted (the second row by row, from the edges' crossings, never bucket by bucket) and held
// to kMaxPolygonWork, so that overlapping regions at a fine grid are refused, not hours.
std::optional<InputProblem> polygon_work(const LayoutInput& in,
                                         const std::vector<std::vector<Vec2>>& polygons,
                                         const char* pointer = "/no_draw",
                                         const char* what = "no-draw regions") {
  if (polygons.empty()) return std::nullopt;
  double bucket = detail::grid_bucket_size(in);
  while (std::ceil(in.width / bucket) * std::ceil(in.height / bucket) > detail::kMaxGridBuckets) {
    bucket *= 2.0;
  }
  const int nx = std::max(1, static_cast<int>(std::ceil(in.width / bucket)));
  const int ny = std::max(1, static_cast<int>(std::ceil(in.height / bucket)));
  const double row_offset = 0.5 + detail::kReferenceOffset[1];
  const double column_offset = 0.5 + detail::kReferenceOffset[0];
  auto row_of = [&](double y) {
    return std::clamp(std::floor(y / bucket - row_offset), -1.0, double(ny));
  };
  auto refuse = [&](double work) {
    return InputProblem{
        pointer, std::string("the ") + what + " would take " + format_number(std::round(work)) +
                     " cells of the layout's grid (their edges' rows, and the cells each holds, "
                     "counted once a region); at most " +
                     format_number(kMaxPolygonWork) +
                     ": use fewer or smaller overlapping regions, or larger radii (the grid's "
                     "cells are " +
                     format_number(bucket, 3) + " units)"};
  };
  double work = 0.0;
  for (const std::vector<Vec2>& poly : polygons) {
    for (std::size_t e = 0; e < poly.size(); ++e) {
      const Vec2 a = poly[e], b = poly[(e + 1) % poly.size()];
      work += 1.0 + std::abs(row_of(a.y) - row_of(b.y));
    }
  }
  if (work > kMaxPolygonWork) return refuse(work);
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(ny));
  for (const std::vector<Vec2>& poly : polygons) {
    for (auto& r : rows) r.clear();
    for (std::size_t e = 0; e < poly.size(); ++e) {
      const Vec2 a = poly[e], b = poly[(e + 1) % poly.size()];
      const int j0 =
          static_cast<int>(std::max(0.0, std::ceil(std::min(a.y, b.y) / bucket - row_offset)));
      const int j1 = static_cast<int>(
          std::min(double(ny - 1), std::floor(std::max(a.y, b.y) / bucket - row_offset)));
      for (int j = j0; j <= j1; ++j) {
        const double yc = (j + row_offset) * bucket;
        if ((a.y > yc) == (b.y > yc)) continue;
        rows[static_cast<std::size_t>(j)].push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    }
    for (auto& xs : rows) {
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        const double i0 = std::max(0.0, std::ceil(xs[k] / bucket - column_offset));
        const double i1 = std::min(double(nx - 1), std::floor(xs[k + 1] / bucket - column_offset));
        if (i1 >= i0) work += i1 - i0 + 1.0;
      }
    }
    if (work > kMaxPolygonWork) return refuse(work);
  }
  return std::nullopt;
}

// One motif's range and ink, at `p`.
std::optional<InputProblem> motif_range_problem(const MotifRange& m, const std::string& p) {
  if (auto e = range_problem(limits::kMotifRadius, m.min, p + "/min")) return e;
  if (auto e = range_problem(limits::kMotifRadius, m.max, p + "/max")) return e;
  if (m.min > m.max) {
    return InputProblem{p, "expected min \u2264 max, got min " + format_number(m.min) +
                               " and max " + format_number(m.max)};
  }
  if (!(m.ink >= 0.0 && m.ink <= 1e6)) {
    return InputProblem{p,
                        "expected an ink coverage from 0 to 1000000, got " + format_number(m.ink)};
  }
  return std::nullopt;
}

// The density regions: their outlines, and each setting in the range the input's own has.
std::optional<InputProblem> regions_problem(const LayoutInput& in, const Range& radius) {
  if (auto e = count(in.regions.size(), 0, kMaxPolygons, "/regions", "density regions")) return e;
  for (std::size_t i = 0; i < in.regions.size(); ++i) {
    const DensityRegion& g = in.regions[i];
    const std::string p = at("/regions", i);
    if (auto e = count(g.polygon.size(), 3, kMaxPolygonPoints, p + "/polygon", "points [x, y]")) {
      return e;
    }
    if (auto e = points(g.polygon, p + "/polygon")) return e;
    if (g.sample_distance) {
      if (auto e =
              range_problem(limits::kSampleDistance, *g.sample_distance, p + "/sample_distance"))
        return e;
    }
    if (g.min_radius) {
      if (auto e = range_problem(radius, *g.min_radius, p + "/radius/min")) return e;
    }
    if (g.max_radius) {
      if (auto e = range_problem(radius, *g.max_radius, p + "/radius/max")) return e;
    }
    const double lo = g.min_radius.value_or(in.min_radius);
    const double hi = g.max_radius.value_or(in.max_radius);
    if (lo > hi) {
      return InputProblem{p + "/radius",
                          "expected min \u2264 max (the scene's where not given), got min " +
                              format_number(lo) + " and max " + format_number(hi)};
    }
    if (!g.motifs.empty() && g.motifs.size() != in.motifs.size()) {
      return InputProblem{p + "/motifs",
                          "expected a range for each of the " + std::to_string(in.motifs.size()) +
                              " motifs of the list, got " + std::to_string(g.motifs.size())};
    }
    for (std::size_t k = 0; k < g.motifs.size(); ++k) {
      if (auto e = motif_range_problem(g.motifs[k], at(p + "/motifs", k))) return e;
    }
  }
  return std::nullopt;
}

const char* const kFriezeGroups = "p1, p11g, p1m1, p2, p2mg, p11m, p2mm";
const char* const kWallpaperGroups = "p1, p2, pm, pg, cm, pmm, pmg, pgg, cmm";

std::optional<InputProblem> symmetry_problem(const LayoutInput& in) {
  const SymmetryOptions& s = in.symmetry;
  if (static_cast<int>(s.repeat) > 2 || static_cast<int>(s.mirror) > 3 ||
      static_cast<int>(s.group) > static_cast<int>(SymmetryGroup::p2mm)) {
    return InputProblem{"/template", "not a repeat, mirror or symmetry group"};
  }
  const std::string group = symmetry_group_name(s.group);
  if (s.repeat == Repeat::none && s.group != SymmetryGroup::p1) {
    return InputProblem{"/template/group",
                        "a symmetry group (" + group + ") needs a band or a plane template"};
  }
  if (s.repeat == Repeat::band && !is_frieze_group(s.group)) {
    return InputProblem{"/template/group", std::string("a band takes a frieze group (") +
                                               kFriezeGroups + "), got " + group};
  }
  if (s.repeat == Repeat::plane && !is_wallpaper_group(s.group)) {
    return InputProblem{"/template/group", std::string("a plane takes a wallpaper group (") +
                                               kWallpaperGroups + "), got " + group};
  }
  if (in.panel) {
    if (*in.panel >= in.curves.size() || !in.curves[*in.panel].shape.closed) {
      return InputProblem{"/template/curve",
                          "a panel is the inside of a closed curve: expected the index of one of "
                          "the " +
                              std::to_string(in.curves.size()) + " curves that is closed, got " +
                              std::to_string(*in.panel)};
    }
    if (s.repeat != Repeat::none) {
      return InputProblem{"/template", "a panel does not repeat: a band or a plane has no panel"};
    }
  }
  if (s.repeat != Repeat::none && s.mirror != Mirror::none) {
    return InputProblem{"/mirror",
                        "a band or a plane takes its mirrors from its group (p1m1, p11m, p2mm; "
                        "pm, pmm, cm, cmm), not from mirror"};
  }
  if (s.repeat != Repeat::none) {
    // A period shorter than this would let a proxy meet its own shifted or glided image.
    const double largest = detail::greatest_radius(in);
    const double least = 4.0 * (largest + in.seeding.gap);
    const std::string term = largest > in.max_radius
                                 ? "(the largest density region's radius.max + gap)"
                                 : "(radius.max + gap)";
    const char* what = s.repeat == Repeat::band ? "a band" : "a plane";
    if (in.width < least) {
      return InputProblem{"/canvas/width",
                          std::string(what) +
                              " repeats every canvas width: expected at least 4 × " + term + " = " +
                              format_number(least, 6) + ", got " + format_number(in.width)};
    }
    if (s.repeat == Repeat::plane && in.height < least) {
      return InputProblem{"/canvas/height",
                          "a plane repeats every canvas height: expected at least 4 × " + term +
                              " = " + format_number(least, 6) + ", got " +
                              format_number(in.height)};
    }
  }
  if (s.mirror != Mirror::none && s.center) {
    // Strictly inside on each axis a mirror uses: on the edge its image would only touch the
    // canvas, and near it nearly all would be kept clear.
    const Vec2 c = *s.center;
    const bool across = s.mirror != Mirror::horizontal, down = s.mirror != Mirror::vertical;
    if ((across && !(c.x > 0.0 && c.x < in.width)) || (down && !(c.y > 0.0 && c.y < in.height)) ||
        !std::isfinite(c.x) || !std::isfinite(c.y)) {
      return InputProblem{"/mirror/center",
                          "expected a point inside the canvas (0 to " + format_number(in.width) +
                              ", 0 to " + format_number(in.height) + ", not on its edge), got [" +
                              format_number(c.x) + ", " + format_number(c.y) + "]"};
    }
  }
  if (s.repeat != Repeat::none) {
    // A focal element wider than half the period would meet its own shifted copy.
    for (std::size_t k = 0; k < in.focal.size(); ++k) {
      const double most =
          std::min(in.width, s.repeat == Repeat::plane ? in.height : in.width) / 4.0;
      if (in.focal[k].radius > most) {
        return InputProblem{
            at("/focal", k) + "/radius",
            "a repeating tile takes focal elements up to a quarter of its period (" +
                format_number(most, 6) + "), got " + format_number(in.focal[k].radius)};
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<InputProblem> range_problem(const Range& range, double value,
                                          const std::string& pointer) {
  if (range.holds(value)) return std::nullopt;
  return InputProblem{pointer, "expected " + expectation(range) + ", got " + format_number(value)};
}

std::optional<InputProblem> check_layout_input(const LayoutInput& in) {
  if (auto e = range_problem(limits::kCanvasSide, in.width, "/canvas/width")) return e;
  if (auto e = range_problem(limits::kCanvasSide, in.height, "/canvas/height")) return e;
  if (auto e = count(in.curves.size(), 0, kMaxCurves, "/curves", "curves")) return e;
  double length = 0.0;
  for (std::size_t i = 0; i < in.curves.size(); ++i) {
    const std::string p = at("/curves", i);
    if (auto e = curve(in.curves[i], p)) return e;
    length += control_length(in.curves[i].shape);
    if (!(length <= kMaxCurveLength)) {
      return InputProblem{p, "the curves' control polygons are longer than " +
                                 format_number(kMaxCurveLength) + " canvas units in all"};
    }
  }
  if (in.seeding.mode == SeedingMode::curve && in.curves.empty()) {
    return InputProblem{"/curves", "seeding mode \"curve\" needs at least one curve"};
  }
  if (auto e = count(in.no_draw.size(), 0, kMaxPolygons, "/no_draw", "no-draw regions")) return e;
  for (std::size_t i = 0; i < in.no_draw.size(); ++i) {
    const std::string p = at("/no_draw", i) + "/polygon";
    if (auto e = count(in.no_draw[i].size(), 3, kMaxPolygonPoints, p, "points [x, y]")) return e;
    if (auto e = points(in.no_draw[i], p)) return e;
  }
  if (in.raster) {
    const CoverageMask& m = *in.raster;
    const double cells = double(m.width) * double(m.height);
    if (m.width < 0 || m.height < 0 || !(m.cell > 0.0 && std::isfinite(m.cell)) ||
        cells > kMaxRasterCells || m.coverage.size() != static_cast<std::size_t>(cells) ||
        !(limits::kCoordinate.holds(m.origin.x) && limits::kCoordinate.holds(m.origin.y))) {
      return InputProblem{"/imports",
                          "the artwork raster is malformed (its size, cell, origin or coverage "
                          "do not agree, or it has more than " +
                              format_number(kMaxRasterCells) + " cells)"};
    }
  }
  if (auto e = seeding(in.seeding, in.width, in.height)) return e;
  const Range radius = limits::up_to_diagonal(in.width, in.height, 0, true);
  if (auto e = range_problem(radius, in.min_radius, "/radius/min")) return e;
  if (auto e = range_problem(radius, in.max_radius, "/radius/max")) return e;
  if (in.min_radius > in.max_radius) {
    return InputProblem{"/radius", "expected min \u2264 max, got min " +
                                       format_number(in.min_radius) + " and max " +
                                       format_number(in.max_radius)};
  }
  if (static_cast<int>(in.balance) < 0 || static_cast<int>(in.balance) > 3) {
    return InputProblem{"/balance", "not a balance"};
  }
  if (auto e = count(in.motifs.size(), 0, kMaxMotifs, "/motifs/list", "motifs")) return e;
  for (std::size_t i = 0; i < in.motifs.size(); ++i) {
    if (auto e = motif_range_problem(in.motifs[i], at("/motifs/list", i))) return e;
  }
  const std::pair<const std::optional<std::size_t>*, const char*> ends[] = {
      {&in.ends.first, "/ends/first"},
      {&in.ends.last, "/ends/last"},
      {&in.ends.corner, "/ends/corner"}};
  for (const auto& [motif, pointer] : ends) {
    if (*motif && **motif >= in.motifs.size()) {
      return InputProblem{pointer, "names motif " + std::to_string(**motif) + " of a list of " +
                                       std::to_string(in.motifs.size())};
    }
  }
  if (auto e = range_problem(limits::kCornerAngle, in.ends.corner_angle, "/ends/corner_angle")) {
    return e;
  }
  if (auto e = count(in.focal.size(), 0, limits::kMaxFocal, "/focal", "focal elements")) return e;
  for (std::size_t i = 0; i < in.focal.size(); ++i) {
    const FocalElement& f = in.focal[i];
    const std::string p = at("/focal", i);
    if (auto e = range_problem(limits::kCoordinate, f.center.x, p + "/at/0")) return e;
    if (auto e = range_problem(limits::kCoordinate, f.center.y, p + "/at/1")) return e;
    if (auto e = range_problem(radius, f.radius, p + "/radius")) return e;
    if (auto e = range_problem(limits::kRotation, f.angle, p + "/rotate")) return e;
    if (f.motif >= in.motifs.size()) {
      return InputProblem{p + "/motif", "names motif " + std::to_string(f.motif) +
                                            " of a list of " + std::to_string(in.motifs.size())};
    }
  }
  if (auto e = regions_problem(in, radius)) return e;
  if (auto e = check_work(in, length)) return e;
  if (auto e = symmetry_problem(in)) return e;
  std::optional<detail::Symmetry> symmetry;
  if (in.symmetry.any() || in.panel || !in.regions.empty()) symmetry.emplace(in);
  if (!in.regions.empty()) {
    // The regions' own index, a grid of the layout's cells, holds their images too.
    std::vector<std::vector<Vec2>> outlines;
    outlines.reserve(in.regions.size());
    for (const DensityRegion& g : in.regions) outlines.push_back(g.polygon);
    for (auto& image : symmetry->polygon_images(outlines)) outlines.push_back(std::move(image));
    if (auto e = polygon_work(in, outlines, "/regions", "density regions")) return e;
  }
  if (!in.symmetry.any() && !in.panel) return polygon_work(in, in.no_draw);
  // The grid holds the no-draw regions' images too, the parts a mirror keeps clear, and a
  // panel (each image of it: its control polygon stands for it, as long as its sampled
  // outline within a bucket row or two).
  std::vector<std::vector<Vec2>> polygons = symmetry->blocked();
  if (in.panel) {
    const std::vector<Vec2>& outline = in.curves[*in.panel].shape.points;
    polygons.push_back(outline);
    for (auto& image : symmetry->polygon_images({outline})) polygons.push_back(std::move(image));
  }
  if (in.no_draw_active) {
    polygons.insert(polygons.end(), in.no_draw.begin(), in.no_draw.end());
    for (auto& image : symmetry->polygon_images(in.no_draw)) polygons.push_back(std::move(image));
  }
  return polygon_work(in, polygons);
}

}  // namespace flourish
