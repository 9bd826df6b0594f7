// Catmull-Rom curves and arc-length sampling: hand-checked values.
#include "flourish/curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry_oracle.hpp"

namespace flourish {
namespace {

// Arc length by brute force: a very fine polyline through the curve's parameter space.
double dense_length(const Curve& c, double s0, double s1, int steps = 20000) {
  double len = 0.0;
  Vec2 prev = c.point_at_length(s0);
  for (int i = 1; i <= steps; ++i) {
    const Vec2 p = c.point_at_length(s0 + (s1 - s0) * i / steps);
    len += std::hypot(p.x - prev.x, p.y - prev.y);
    prev = p;
  }
  return len;
}

double dense_parameter_length(const Curve& c) {
  double len = 0.0;
  for (std::size_t s = 0; s < c.segment_count(); ++s) {
    Vec2 prev = c.point(s, 0.0);
    for (int i = 1; i <= 20000; ++i) {
      const Vec2 p = c.point(s, i / 20000.0);
      len += std::hypot(p.x - prev.x, p.y - prev.y);
      prev = p;
    }
  }
  return len;
}

TEST(CatmullRomBasis, MatchesTheThesisMatrixAtHandCheckedPoints) {
  const auto at0 = catmull_rom_basis(0.5, 0.0);
  EXPECT_DOUBLE_EQ(at0[0], 0.0);
  EXPECT_DOUBLE_EQ(at0[1], 1.0);
  EXPECT_DOUBLE_EQ(at0[2], 0.0);
  EXPECT_DOUBLE_EQ(at0[3], 0.0);
  const auto at1 = catmull_rom_basis(0.5, 1.0);
  EXPECT_NEAR(at1[0], 0.0, 1e-15);
  EXPECT_NEAR(at1[1], 0.0, 1e-15);
  EXPECT_NEAR(at1[2], 1.0, 1e-15);
  EXPECT_NEAR(at1[3], 0.0, 1e-15);
  // Thesis: X = P0(-.5u^3 + u^2 - .5u) + P1(1.5u^3 - 2.5u^2 + 1) + ... at u = 1/2.
  const auto half = catmull_rom_basis(0.5, 0.5);
  EXPECT_NEAR(half[0], -0.0625, 1e-15);
  EXPECT_NEAR(half[1], 0.5625, 1e-15);
  EXPECT_NEAR(half[2], 0.5625, 1e-15);
  EXPECT_NEAR(half[3], -0.0625, 1e-15);
}

TEST(CatmullRomBasis, IsAPartitionOfUnityForAnyTension) {
  for (double t : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    for (double u = 0.0; u <= 1.0; u += 0.125) {
      const auto w = catmull_rom_basis(t, u);
      EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-14) << t << " " << u;
    }
  }
}

TEST(Curve, PassesThroughEveryControlPoint) {
  const std::vector<Vec2> pts{{10, 10}, {100, 40}, {60, 200}, {300, 120}, {250, 20}};
  for (auto param : {Parameterization::uniform, Parameterization::centripetal}) {
    Curve c({.points = pts, .tension = 0.5, .parameterization = param});
    ASSERT_EQ(c.segment_count(), pts.size() - 1);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      EXPECT_NEAR(c.point(i, 0.0).x, pts[i].x, 1e-12);
      EXPECT_NEAR(c.point(i, 0.0).y, pts[i].y, 1e-12);
      EXPECT_NEAR(c.point(i, 1.0).x, pts[i + 1].x, 1e-9);
      EXPECT_NEAR(c.point(i, 1.0).y, pts[i + 1].y, 1e-9);
    }
  }
}

// What a render draws (SampledCurve::path) is the curve the layout followed: each segment's
// Bezier, Catmull-Rom or as a guide drew it, is the same cubic.
TEST(Curve, EachSegmentIsTheBezierItIsDrawnAs) {
  const Bezier drawn{Vec2{0, 0}, Vec2{30, 90}, Vec2{70, -40}, Vec2{100, 10}};
  for (const CurveShape& shape :
       {CurveShape{.points = {{10, 10}, {100, 40}, {60, 200}, {300, 120}}},
        CurveShape{.beziers = {drawn}}}) {
    const Curve c(shape);
    const SampledCurve s = sample_curve(c, {.spacing = 5.0});
    ASSERT_EQ(s.path.size(), c.segment_count());
    for (std::size_t k = 0; k < c.segment_count(); ++k) {
      const Bezier b = s.path[k];
      for (double u = 0.0; u <= 1.0; u += 0.125) {
        const double v = 1.0 - u;
        const Vec2 p =
            v * v * v * b[0] + 3.0 * v * v * u * b[1] + 3.0 * v * u * u * b[2] + u * u * u * b[3];
        EXPECT_NEAR(p.x, c.point(k, u).x, 1e-9) << k << " " << u;
        EXPECT_NEAR(p.y, c.point(k, u).y, 1e-9) << k << " " << u;
      }
    }
  }
  const Bezier b = Curve(CurveShape{.beziers = {drawn}}).bezier(0);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(b[i].x, drawn[i].x, 1e-12);
    EXPECT_NEAR(b[i].y, drawn[i].y, 1e-12);
  }
}

TEST(Curve, ClosedCurveHasOneSegmentPerPointAndJoinsUp) {
  const std::vector<Vec2> pts{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  Curve c({.points = pts, .closed = true});
  EXPECT_EQ(c.segment_count(), 4u);
  EXPECT_NEAR(c.point(3, 1.0).x, 0.0, 1e-12);
  EXPECT_NEAR(c.point(3, 1.0).y, 0.0, 1e-12);
  // Smooth at the join: the derivative is continuous.
  EXPECT_NEAR(c.derivative(3, 1.0).x, c.derivative(0, 0.0).x, 1e-9);
  EXPECT_NEAR(c.derivative(3, 1.0).y, c.derivative(0, 0.0).y, 1e-9);
}

TEST(Curve, TwoPointsGiveAStraightLineWithUniformSpeed) {
  Curve c({.points = {{10, 20}, {110, 20}}});
  EXPECT_EQ(c.segment_count(), 1u);
  EXPECT_NEAR(c.length(), 100.0, 1e-9);
  for (double s : {0.0, 12.5, 50.0, 99.0, 100.0}) {
    const Vec2 p = c.point_at_length(s);
    EXPECT_NEAR(p.x, 10.0 + s, 1e-9);
    EXPECT_NEAR(p.y, 20.0, 1e-12);
  }
}

TEST(Curve, ArcLengthIsAccurate) {
  const std::vector<Vec2> pts{{50, 400}, {120, 80}, {300, 350}, {420, 40}, {600, 500}, {700, 100}};
  for (auto param : {Parameterization::uniform, Parameterization::centripetal}) {
    Curve c({.points = pts, .parameterization = param});
    const double dense = dense_parameter_length(c);
    EXPECT_NEAR(c.length(), dense, 1e-6 * dense);
    // point_at_length inverts arc length: the dense length up to s is s (0.1 % is the bar).
    for (double f : {0.1, 0.37, 0.5, 0.81}) {
      const double s = f * c.length();
      EXPECT_NEAR(dense_length(c, 0.0, s), s, 1e-3 * s * 0.01);
    }
  }
}

// The cursor only saves the search: its points are the plain lookup's, bit for bit, in
// increasing order (as sampling asks), backwards, and jumping about.
TEST(Curve, CursorGivesTheSamePointsAsThePlainLookup) {
  for (bool closed : {false, true}) {
    Curve c({.points = {{20, 300}, {150, 40}, {150, 41}, {290, 280}, {420, 60}, {560, 320}},
             .closed = closed});
    const double len = c.length();
    Curve::Cursor forward, backward, jumping;
    for (int i = -3; i <= 4003; ++i) {
      const double s = len * i / 4000.0;
      EXPECT_EQ(c.point_at_length(s, forward), c.point_at_length(s)) << s;
      EXPECT_EQ(c.point_at_length(len - s, backward), c.point_at_length(len - s)) << s;
      const double t = std::fmod(s * 7.31, len);
      EXPECT_EQ(c.point_at_length(t, jumping), c.point_at_length(t)) << t;
    }
  }
}

// A guide's path is kept as drawn: Bezier segments, measured by arc length like any curve.
TEST(Curve, BezierChainsAreMeasuredByArcLength) {
  // A straight segment whose controls sit on its ends runs slowly at both ends and fast in
  // the middle: arc length, not the parameter, places the points.
  Curve line({.beziers = {{Vec2{0, 0}, Vec2{0, 0}, Vec2{30, 0}, Vec2{30, 0}},
                          {Vec2{30, 0}, Vec2{30, 0}, Vec2{30, 0}, Vec2{30, 0}},  // no length
                          {Vec2{30, 0}, Vec2{30, 10}, Vec2{30, 20}, Vec2{30, 30}}}});
  EXPECT_EQ(line.segment_count(), 2u);
  EXPECT_NEAR(line.length(), 60.0, 1e-9);
  for (double s : {0.0, 7.5, 15.0, 29.0, 30.0, 45.0, 60.0}) {
    const Vec2 p = line.point_at_length(s);
    const Vec2 want = s <= 30.0 ? Vec2{s, 0} : Vec2{30, s - 30};
    EXPECT_NEAR(p.x, want.x, 1e-6) << s;
    EXPECT_NEAR(p.y, want.y, 1e-6) << s;
  }
  // Four Beziers approximating a circle of radius 100 (kappa 0.5523): length 2 pi r within
  // the approximation's 0.03 %, sampled evenly all round and closed.
  const double k = 0.5522847498307936 * 100;
  const Vec2 c{200, 200};
  Curve circle(
      {.closed = true,
       .beziers = {{c + Vec2{100, 0}, c + Vec2{100, k}, c + Vec2{k, 100}, c + Vec2{0, 100}},
                   {c + Vec2{0, 100}, c + Vec2{-k, 100}, c + Vec2{-100, k}, c + Vec2{-100, 0}},
                   {c + Vec2{-100, 0}, c + Vec2{-100, -k}, c + Vec2{-k, -100}, c + Vec2{0, -100}},
                   {c + Vec2{0, -100}, c + Vec2{k, -100}, c + Vec2{100, -k}, c + Vec2{100, 0}}}});
  EXPECT_NEAR(circle.length(), 2 * std::numbers::pi * 100, 3e-4 * 2 * std::numbers::pi * 100);
  const SampledCurve s = sample_curve(circle, {.spacing = 10.0});
  EXPECT_EQ(s.size(), static_cast<std::size_t>(std::ceil(circle.length() / 10.0)));
  EXPECT_EQ(s.polyline.front(), s.polyline.back());
  for (Vec2 p : s.points) EXPECT_NEAR(std::hypot(p.x - 200, p.y - 200), 100.0, 0.03);
}

TEST(Curve, ConsecutiveDuplicatePointsAreMerged) {
  Curve c({.points = {{0, 0}, {0, 0}, {50, 0}, {50, 0}, {100, 30}}});
  EXPECT_EQ(c.segment_count(), 2u);
  EXPECT_TRUE(std::isfinite(c.length()));
}

TEST(Sampling, StraightLineSamplesAreEvenAndNormalsPointLeft) {
  Curve c({.points = {{0, 50}, {100, 50}}});
  const SampledCurve s = sample_curve(c, {.spacing = 10.0});
  ASSERT_EQ(s.size(), 11u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Sample smp = s.sample(i);
    EXPECT_NEAR(smp.point.x, 10.0 * i, 1e-9);
    EXPECT_NEAR(smp.point.y, 50.0, 1e-12);
    EXPECT_NEAR(smp.arc, 10.0 * i, 1e-12);
    EXPECT_NEAR(smp.tangent.x, 1.0, 1e-12);
    // Walking +x on screen (y down), the left hand points up: (0, -1).
    EXPECT_NEAR(smp.normal.x, 0.0, 1e-12);
    EXPECT_NEAR(smp.normal.y, -1.0, 1e-12);
    EXPECT_NEAR(smp.foot_normal.y, -1.0, 1e-12);
  }
  // Feet are midway to the preceding sample; the first is the curve's start.
  EXPECT_NEAR(s.foot(0).x, 0.0, 1e-12);
  EXPECT_NEAR(s.foot(3).x, 25.0, 1e-9);
}

TEST(Sampling, InterpolateGivesTwoNMinusOneSamples) {
  Curve c({.points = {{0, 0}, {80, 30}, {200, 10}, {260, 90}}});
  for (double d : {1.0, 7.0, 10.0, 33.0}) {
    const auto plain = sample_curve(c, {.spacing = d});
    const auto halved = sample_curve(c, {.spacing = d, .interpolate = true});
    EXPECT_EQ(halved.size(), 2 * plain.size() - 1) << d;
    for (std::size_t i = 0; i < plain.size(); ++i) {
      EXPECT_NEAR(halved.points[2 * i].x, plain.points[i].x, 1e-9);
      EXPECT_NEAR(halved.points[2 * i].y, plain.points[i].y, 1e-9);
    }
  }
}

TEST(Sampling, ClosedCircleLikeCurveIsSampledEvenlyAllRound) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 12.0;
    pts.push_back({400 + 200 * std::cos(a), 400 + 200 * std::sin(a)});
  }
  Curve c({.points = pts, .closed = true});
  // A Catmull-Rom through 12 points of a circle is within a fraction of a percent of it.
  EXPECT_NEAR(c.length(), 2.0 * std::numbers::pi * 200.0, 0.005 * 2.0 * std::numbers::pi * 200.0);
  const SampledCurve s = sample_curve(c, {.spacing = 10.0});
  EXPECT_EQ(s.size(), static_cast<std::size_t>(std::ceil(c.length() / 10.0)));
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double arc = dense_length(c, s.arc(i - 1), s.arc(i), 200);
    EXPECT_NEAR(arc, 10.0, 0.001 * 10.0);
    const Vec2 p = s.points[i];
    EXPECT_NEAR(std::hypot(p.x - 400, p.y - 400), 200.0, 1.0);
  }
  // The polyline closes on itself.
  EXPECT_EQ(s.polyline.front(), s.polyline.back());
}

TEST(Sampling, PolylineIsFineAndHoldsEachFootAtTheMiddleOfASegment) {
  Curve c({.points = {{20, 300}, {150, 40}, {290, 280}, {420, 60}, {560, 320}}});
  for (double d : {1.0, 3.5, 10.0, 100.0}) {
    for (bool closed : {false, true}) {
      Curve cc({.points = c.control_points(), .closed = closed});
      const SampledCurve s = sample_curve(cc, {.spacing = d});
      for (std::size_t i = 0; i + 1 < s.polyline.size(); ++i) {
        const Vec2 a = s.polyline[i], b = s.polyline[i + 1];
        EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), 1.0 + 1e-9);
      }
      for (std::size_t i = 0; i < s.size(); ++i) {
        const Sample smp = s.sample(i);
        // The foot is on the polyline and its normal is perpendicular to the segment there.
        EXPECT_LT(testing::polyline_distance(smp.foot, s.polyline), 1e-9);
        EXPECT_NEAR(std::hypot(smp.foot_normal.x, smp.foot_normal.y), 1.0, 1e-12);
      }
    }
  }
}

TEST(Sampling, SidesFollowGroupSizes) {
  Curve c({.points = {{0, 0}, {200, 0}}});
  SampledCurve s = sample_curve(c, {.spacing = 10.0});
  assign_sides(s, {2, 1}, false);
  const Side L = Side::left, R = Side::right;
  const std::vector<Side> want{L, L, R, L, L, R, L, L, R};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(s.sample(i).side, want[i]) << i;
  assign_sides(s, {1, 0}, false);
  for (Side x : s.sides) EXPECT_EQ(x, L);
  assign_sides(s, {1, 0}, true);
  for (Side x : s.sides) EXPECT_EQ(x, R);
  assign_sides(s, {0, 3}, false);
  for (Side x : s.sides) EXPECT_EQ(x, R);
}

}  // namespace
}  // namespace flourish
