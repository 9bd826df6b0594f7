// Catmull-Rom structural curves (thesis 5.2.1) and their arc-length sampling (5.2.3, 6.1).
// Guarantees: the curve passes through every control point; n points give n-1 segments
// (n for closed curves); two points give a straight line. No I/O; preconditions are asserts.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "flourish/geometry.hpp"

namespace flourish {

enum class Parameterization { uniform, centripetal };

// A cubic Bezier segment: from p[0] with controls p[1], p[2] to p[3].
using Bezier = std::array<Vec2, 4>;

struct CurveShape {
  std::vector<Vec2> points{};  // control points, canvas units
  double tension = 0.5;        // Catmull-Rom tau in [0, 1]
  Parameterization parameterization = Parameterization::uniform;
  bool closed = false;
  // When not empty, the curve is these Bezier segments, each starting where the one before
  // ends, instead of a Catmull-Rom through `points` (a path drawn in a guide, kept as
  // drawn); `closed` says that the last ends where the first starts.
  std::vector<Bezier> beziers{};
  bool operator==(const CurveShape&) const = default;
};

// The segments of `beziers` that have length (not all four points equal). A Bezier curve
// needs one.
std::vector<Bezier> usable_beziers(const std::vector<Bezier>& beziers);

// The control points a Curve is built from: consecutive points closer than a billionth of
// the points' extent (at least 1e-9 units) merged, and on a closed curve a last point equal
// to the first dropped. A curve needs two of them (three if closed).
std::vector<Vec2> usable_points(const std::vector<Vec2>& points, bool closed);

// The weights of p[i-1], p[i], p[i+1], p[i+2] at u in [0, 1] for the thesis's
// tension matrix: [1 u u^2 u^3] * M(tau).
std::array<double, 4> catmull_rom_basis(double tension, double u);

// A Catmull-Rom spline (or a chain of Beziers) with its arc length tabulated, so that points
// can be found by arc length to well under 0.1 % of the length. Throws InputError (file
// "curve") unless usable_points() gives at least two finite points (three for a closed
// curve) with a tension in [0, 1], or usable_beziers() at least one finite segment.
class Curve {
 public:
  explicit Curve(const CurveShape& shape);

  std::size_t segment_count() const { return segments_.size(); }
  bool closed() const { return closed_; }
  const std::vector<Vec2>& control_points() const { return points_; }

  // Position and derivative on segment `segment` at local parameter u in [0, 1].
  Vec2 point(std::size_t segment, double u) const;
  Vec2 derivative(std::size_t segment, double u) const;
  // Segment `segment` as a cubic Bezier (a Catmull-Rom segment is one too).
  Bezier bezier(std::size_t segment) const;

  double length() const { return total_length_; }
  // The point at arc length s from the start, s clamped to [0, length()].
  Vec2 point_at_length(double s) const;
  // Where the last point_at_length(s, cursor) was found. Asking in increasing s then costs
  // no search; asking out of order costs one. Same answer as point_at_length(s).
  struct Cursor {
    std::size_t segment = 0;
    std::size_t interval = 0;
  };
  Vec2 point_at_length(double s, Cursor& cursor) const;
  // Unit tangent at arc length s (direction of travel).
  Vec2 tangent_at_length(double s) const;

 private:
  struct Segment {
    std::array<Vec2, 4> c;  // power-basis coefficients: c0 + c1 u + c2 u^2 + c3 u^3
  };
  struct LengthTable {
    std::vector<double> u;     // increasing parameters in [0, 1]
    std::vector<double> s;     // cumulative arc length at each u, from the segment start
    std::vector<double> v;     // speed |dp/du| at each u
    std::vector<char> smooth;  // per interval: the Hermite guess alone is accurate enough
  };
  void build_catmull_rom(const CurveShape& shape);
  void build_tables();
  double hermite_guess(const LengthTable& t, std::size_t k, double target) const;
  double segment_length_between(std::size_t segment, double u0, double u1) const;
  double gauss_length(std::size_t segment, double u0, double u1) const;
  std::pair<std::size_t, double> locate(double s) const;
  std::pair<std::size_t, double> locate(double s, Cursor& cursor) const;
  double invert(std::size_t segment, std::size_t k, double local) const;

  std::vector<Vec2> points_;
  bool closed_ = false;
  std::vector<Segment> segments_;
  std::vector<LengthTable> tables_;
  std::vector<double> segment_start_;  // cumulative arc length at each segment start
  double total_length_ = 0.0;
};

// One seed point on a curve, as SampledCurve::sample() spells it out. `tangent` and
// `normal` come from the chord between this sample and the preceding one (the following one
// for the first sample of an open curve); `normal` is the left normal. `foot` is the point
// of the obstacle polyline a proxy grows from: the curve point midway in arc length between
// this sample and the preceding one (the thesis computes the normal "from the midpoint"),
// and `foot_normal` is the exact left normal of the polyline there, so that a proxy along it
// touches the curve without crossing.
struct Sample {
  Vec2 point{};
  Vec2 tangent{};
  Vec2 normal{};
  Vec2 foot{};
  Vec2 foot_normal{};
  double arc = 0.0;  // arc length of `point` from the curve start
  Side side = Side::none;
};

struct SamplingOptions {
  double spacing = 10.0;              // arc length between samples, > 0
  bool interpolate = false;           // halve the spacing: n samples become 2n-1
  double max_polyline_spacing = 1.0;  // obstacle polyline vertex spacing bound, > 0
  // The spacing from a sample at a point to the next (a density region's sample distance);
  // none: `spacing` everywhere. Interpolation halves each. It may give no less than
  // min(spacing, spacing_floor) (an InputError otherwise), which bounds the samples' count.
  std::function<double(Vec2)> spacing_at{};
  double spacing_floor = 1.0;  // > 0
};

// A curve's samples and its obstacle polyline. A layout may hold a hundred thousand
// samples, so each keeps only its point, the polyline segment its foot is on and its side
// (21 bytes); sample(i) derives the rest.
struct SampledCurve {
  // foot_segments value of the first sample of an open curve: its foot is the polyline's
  // first vertex (the round end of the stroke), its normal that of the first segment.
  static constexpr std::uint32_t kStartFoot = UINT32_MAX;

  std::vector<Vec2> points;                  // sample i at arc length arc(i)
  std::vector<std::uint32_t> foot_segments;  // sample i's foot: middle of polyline segment k
  std::vector<Side> sides;                   // Side::none until assign_sides()
  // The obstacle polyline: vertices on the curve at most max_polyline_spacing apart, each
  // sample's foot at the middle of one of its segments. A closed curve repeats its first
  // vertex at the end.
  std::vector<Vec2> polyline;
  std::vector<Bezier> path;  // the curve itself, segment by segment, to draw it exactly
  double length = 0.0;
  // Arc length between consecutive samples (halved by interpolation); with `arcs`, the
  // longest spacing spacing_at gave (halved by interpolation too).
  double step = 0.0;
  // Sample i's arc length when the spacing varies (SamplingOptions::spacing_at); empty:
  // min(i * step, length).
  std::vector<double> arcs;
  bool closed = false;

  std::size_t size() const { return points.size(); }
  double arc(std::size_t i) const;
  Vec2 foot(std::size_t i) const;
  Vec2 foot_normal(std::size_t i) const;
  Sample sample(std::size_t i) const;
};

// Throws InputError for a spacing that is not above 0 or that would give over 100 million points.
SampledCurve sample_curve(const Curve& curve, const SamplingOptions& options);
// The same into `out`, reusing its memory.
void sample_curve(const Curve& curve, const SamplingOptions& options, SampledCurve& out);

// Assigns sides by group sizes: [2, 1] gives left, left, right, left, left, right, ...;
// [1, 0] left only. `swap` exchanges the sides. Throws InputError for a negative size or both 0.
void assign_sides(SampledCurve& samples, std::array<int, 2> group_sizes, bool swap);

}  // namespace flourish
