// The occupancy grid against brute force: exact analytic answers, conservative raster.
#include "flourish/occupancy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry_oracle.hpp"

namespace flourish {
namespace {

using testing::canvas_signed_distance;
using testing::polygon_signed_distance;
using testing::polyline_distance;

TEST(Occupancy, EmptyGridMeasuresTheCanvasEdge) {
  OccupancyGrid g(200, 100, 10);
  EXPECT_DOUBLE_EQ(g.clearance({50, 30}), 30.0);
  EXPECT_DOUBLE_EQ(g.clearance({190, 50}), 10.0);
  EXPECT_LT(g.clearance({-3, 50}), 0.0);
  EXPECT_NEAR(g.clearance({-3, -4}), -5.0, 1e-12);
  EXPECT_TRUE(g.is_free({100, 50}, 50));
  EXPECT_FALSE(g.is_free({100, 50}, 50.001));
}

TEST(Occupancy, CirclesStrokesAndPolygonsHaveExactSignedDistances) {
  OccupancyGrid g(1000, 1000, 16);
  g.add_circle({500, 500}, 40);
  EXPECT_NEAR(g.clearance({600, 500}), 60.0, 1e-12);
  EXPECT_NEAR(g.clearance({510, 500}), -30.0, 1e-12);
  const std::vector<Vec2> line{{100, 100}, {300, 100}};
  g.add_polyline(line, 1.5);
  EXPECT_NEAR(g.clearance({200, 110}), 8.5, 1e-12);
  EXPECT_NEAR(g.clearance({310, 100}), 8.5, 1e-12);  // round end cap
  EXPECT_NEAR(g.clearance({200, 100.5}), -1.0, 1e-12);
  const std::vector<Vec2> square{{700, 700}, {800, 700}, {800, 800}, {700, 800}};
  g.add_polygon(square);
  EXPECT_NEAR(g.clearance({750, 750}), -50.0, 1e-12);
  EXPECT_NEAR(g.clearance({750, 690}), 10.0, 1e-12);
}

TEST(Occupancy, ALimitOfZeroStillSeesWhatHoldsThePoint) {
  OccupancyGrid g(800, 800, 20);
  const std::vector<Vec2> line{{0, 400}, {800, 400}};
  g.add_polyline(line, 5);
  EXPECT_LT(g.clearance_of(kStrokes, {300, 402}, 0.0), 0.0);
  EXPECT_GE(g.clearance_of(kStrokes, {300, 420}, 0.0), 0.0);
}

TEST(Occupancy, PolygonsReachingPastTheCanvasInTheLastBucketsStillHoldTheirInside) {
  // 10 is not a multiple of the 4-unit buckets: the last column reaches to 12, and an edge
  // at x = 10.1 lies in that strip.
  OccupancyGrid g(10, 10, 4);
  const std::vector<Vec2> rect{{5, 1}, {10.1, 1}, {10.1, 3}, {5, 3}};
  g.add_polygon(rect);
  EXPECT_NEAR(g.clearance({9, 2}), -1.0, 1e-12);
  EXPECT_FALSE(g.is_free({9, 2}, 0.5));
  EXPECT_LT(g.growth_limit({9, 2}, {0, -1}, 0.1, 5), 0.0);
}

TEST(Occupancy, EvenOddPolygonsLeaveTheCentreOfAPentagramFree) {
  OccupancyGrid g(400, 400, 8);
  std::vector<Vec2> star;
  for (int i = 0; i < 5; ++i) {
    const double a = -M_PI / 2 + i * 4.0 * M_PI / 5.0;
    star.push_back({200 + 150 * std::cos(a), 200 + 150 * std::sin(a)});
  }
  g.add_polygon(star);
  EXPECT_GT(g.clearance({200, 200}), 0.0);  // the pentagon inside is outside (even-odd)
  EXPECT_NEAR(g.clearance({200, 200}), polygon_signed_distance({200, 200}, star), 1e-9);
  const Vec2 tip{200, 80};  // inside one point of the star
  EXPECT_LT(g.clearance(tip), 0.0);
}

struct Scene {
  double w, h;
  std::vector<std::pair<Vec2, double>> circles;
  std::vector<std::pair<std::vector<Vec2>, double>> strokes;
  std::vector<std::vector<Vec2>> polygons;
};

double brute(const Scene& s, Vec2 p) {
  double d = canvas_signed_distance(p, s.w, s.h);
  for (const auto& [c, r] : s.circles) d = std::min(d, std::hypot(p.x - c.x, p.y - c.y) - r);
  for (const auto& [pts, hw] : s.strokes) d = std::min(d, polyline_distance(p, pts) - hw);
  for (const auto& poly : s.polygons) d = std::min(d, polygon_signed_distance(p, poly));
  return d;
}

Scene random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Scene s{200 + 800 * U(rng), 200 + 800 * U(rng), {}, {}, {}};
  const int nc = static_cast<int>(U(rng) * 60);
  for (int i = 0; i < nc; ++i) s.circles.push_back({{U(rng) * s.w, U(rng) * s.h}, 1 + 40 * U(rng)});
  const int ns = static_cast<int>(U(rng) * 4);
  for (int i = 0; i < ns; ++i) {
    std::vector<Vec2> pts{{U(rng) * s.w, U(rng) * s.h}};
    const int n = 2 + static_cast<int>(U(rng) * 200);
    for (int k = 1; k < n; ++k) {
      pts.push_back(pts.back() + Vec2{U(rng) * 12 - 6, U(rng) * 12 - 6});
    }
    s.strokes.push_back({pts, U(rng) * 4});
  }
  const int np = static_cast<int>(U(rng) * 4);
  for (int i = 0; i < np; ++i) {
    std::vector<Vec2> poly;
    const int n = 3 + static_cast<int>(U(rng) * 12);
    for (int k = 0; k < n; ++k) poly.push_back({U(rng) * s.w, U(rng) * s.h});  // may self-intersect
    s.polygons.push_back(poly);
  }
  return s;
}

TEST(Occupancy, MatchesBruteForceOnRandomScenesForAnyBucketSize) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int scene = 0; scene < 60; ++scene) {
    const Scene s = random_scene(rng);
    for (double bucket : {3.0, 17.0, 120.0}) {
      OccupancyGrid g(s.w, s.h, bucket);
      for (const auto& [c, r] : s.circles) g.add_circle(c, r);
      for (const auto& [pts, hw] : s.strokes) g.add_polyline(pts, hw);
      for (const auto& poly : s.polygons) g.add_polygon(poly);
      for (int q = 0; q < 200; ++q) {
        const Vec2 p{U(rng) * s.w, U(rng) * s.h};
        const double want = brute(s, p);
        const double tol = 1e-9 * std::max(s.w, s.h);
        EXPECT_NEAR(g.clearance(p), want, tol) << "scene " << scene << " bucket " << bucket;
        const double limit = 30.0 * U(rng);
        const double limited = g.clearance(p, limit);
        if (want >= limit) {
          EXPECT_GE(limited, limit - tol);
        } else if (want > -limit) {
          EXPECT_NEAR(limited, want, tol);
        } else {  // deeper inside than the search reaches: negative, never below the truth
          EXPECT_LE(limited, -limit + tol);
          EXPECT_GE(limited, want - tol);
        }
      }
    }
  }
}

// Edges laid through the buckets' reference points (which then move) of polygons that
// overlap, nest and come in either order: the inside of each stays exact, where the points
// moved too.
TEST(Occupancy, PolygonsThroughTheReferencePointsKeepTheirInsides) {
  const double bucket = 10.0;
  auto ref_x = [&](int i) { return (i + 0.5731) * bucket; };
  auto ref_y = [&](int j) { return (j + 0.5419) * bucket; };
  Scene s{300, 200, {}, {}, {}};
  // A zigzag whose horizontal edges run along rows of reference points.
  std::vector<Vec2> zigzag;
  for (int j = 1; j < 18; ++j) {
    const bool right = j % 2 == 1;
    zigzag.push_back({right ? 2.0 : 298.0, ref_y(j)});
    zigzag.push_back({right ? 298.0 : 2.0, ref_y(j)});
  }
  // Rectangles with edges on reference rows and columns, one inside another.
  auto rect = [](double x0, double y0, double x1, double y1) {
    return std::vector<Vec2>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  };
  s.polygons.push_back(rect(ref_x(3), ref_y(2), ref_x(20), ref_y(15)));
  s.polygons.push_back(zigzag);
  s.polygons.push_back(rect(ref_x(5), ref_y(4), ref_x(9), ref_y(11)));
  s.polygons.push_back({{ref_x(1), ref_y(1)}, {ref_x(25), ref_y(17)}, {ref_x(25), ref_y(1)}});
  s.polygons.push_back(rect(ref_x(0), ref_y(6), ref_x(29), ref_y(9)));
  // Through the points where the first rectangle's top edge moved its row's reference points
  // (the first step of the grid's spiral), so that they move again, back across that edge.
  const double moved =
      0.5 + (0.05 + 0.4 * std::fmod(0.618033988749895, 1.0)) * std::sin(2.399963229728653);
  s.polygons.push_back(rect(ref_x(1), (2 + moved) * bucket, ref_x(24), ref_y(13)));
  OccupancyGrid g(s.w, s.h, bucket);
  for (const auto& poly : s.polygons) g.add_polygon(poly);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double tol = 1e-9 * s.w;
  for (int q = 0; q < 4000; ++q) {
    const Vec2 p{U(rng) * s.w, U(rng) * s.h};
    EXPECT_NEAR(g.clearance(p), brute(s, p), tol) << p.x << ", " << p.y;
  }
  for (int i = 0; i < 30; ++i) {  // beside each reference point, where they would have been
    for (int j = 0; j < 20; ++j) {
      const Vec2 p{ref_x(i) + 0.37, ref_y(j) - 0.29};
      EXPECT_NEAR(g.clearance(p), brute(s, p), tol) << i << ", " << j;
    }
  }
}

TEST(Occupancy, GrowthMatchesBisectionOnClearance) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int compared = 0;
  for (int scene = 0; scene < 40; ++scene) {
    const Scene s = random_scene(rng);
    OccupancyGrid g(s.w, s.h, 5 + 30 * U(rng));
    for (const auto& [c, r] : s.circles) g.add_circle(c, r);
    for (const auto& [pts, hw] : s.strokes) g.add_polyline(pts, hw);
    for (const auto& poly : s.polygons) g.add_polygon(poly);
    for (int q = 0; q < 100; ++q) {
      const Vec2 base{U(rng) * s.w, U(rng) * s.h};
      const double angle = 2 * M_PI * U(rng);
      const Vec2 n{std::cos(angle), std::sin(angle)};
      const double gap = U(rng) < 0.5 ? 0.0 : 3 * U(rng);
      const double limit = 60;
      auto fits = [&](double r) { return brute(s, base + n * r) >= r + gap - 1e-9; };
      const double got = g.growth_limit(base, n, gap, limit);
      if (!fits(0.0)) {
        EXPECT_LT(got, 1e-9);
        continue;
      }
      double lo = 0.0, hi = limit;  // nested discs: what fits is an interval from zero
      if (fits(hi)) {
        lo = hi;
      } else {
        for (int k = 0; k < 60; ++k) (fits(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
      }
      EXPECT_NEAR(got, lo, 1e-6) << "scene " << scene << " query " << q;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(Occupancy, QueryTouchesOnlyNearbyBucketsSoFarObstaclesDoNotMatter) {
  // A dense cluster far away must not change a local answer.
  OccupancyGrid a(2000, 2000, 10), b(2000, 2000, 10);
  for (int i = 0; i < 20000; ++i)
    b.add_circle({1500 + (i % 100) * 4.0, 1500 + (i / 100) * 2.0}, 1.0);
  a.add_circle({100, 100}, 10);
  b.add_circle({100, 100}, 10);
  EXPECT_DOUBLE_EQ(a.clearance({130, 100}, 50), b.clearance({130, 100}, 50));
}

// The true distance from p to the union of taken raster cells.
double raster_brute(const CoverageMask& m, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (int j = 0; j < m.height; ++j) {
    for (int i = 0; i < m.width; ++i) {
      if (!m.coverage[static_cast<std::size_t>(j * m.width + i)]) continue;
      const double x0 = m.origin.x + i * m.cell, y0 = m.origin.y + j * m.cell;
      const double dx = std::max({x0 - p.x, 0.0, p.x - (x0 + m.cell)});
      const double dy = std::max({y0 - p.y, 0.0, p.y - (y0 + m.cell)});
      if (dx == 0.0 && dy == 0.0) inside = true;
      d = std::min(d, std::hypot(dx, dy));
    }
  }
  return inside ? 0.0 : d;
}

TEST(Occupancy, RasterIsConservativeAndWithinOneCell) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 8; ++trial) {
    CoverageMask m;
    m.width = 40;
    m.height = 30;
    m.cell = 0.5 + 3.0 * U(rng);
    m.origin = {U(rng) * 20, U(rng) * 20};
    m.coverage.assign(static_cast<std::size_t>(m.width * m.height), 0);
    for (int k = 0; k < 25; ++k) {
      m.coverage[static_cast<std::size_t>(rng() % m.coverage.size())] =
          static_cast<std::uint8_t>(1 + rng() % 255);
    }
    OccupancyGrid g(400, 400, 16);
    g.set_raster(m);
    for (int q = 0; q < 300; ++q) {
      const Vec2 p{U(rng) * 200, U(rng) * 200};
      const double truth = std::min(raster_brute(m, p), canvas_signed_distance(p, 400, 400));
      const double got = g.clearance(p);
      EXPECT_LE(got, truth + 1e-9) << "never more room than there is";
      const bool on_mask = p.x >= m.origin.x && p.y >= m.origin.y &&
                           p.x <= m.origin.x + m.width * m.cell &&
                           p.y <= m.origin.y + m.height * m.cell;
      if (on_mask) {
        EXPECT_GE(got, truth - m.cell) << "at most one cell less on the mask";
      } else {
        EXPECT_GT(got, 0.0) << "off the mask nothing is taken";
      }
    }
  }
}

TEST(Occupancy, RasterInkIsNeverFree) {
  CoverageMask m{.width = 4,
                 .height = 4,
                 .cell = 10.0,
                 .origin = {100, 100},
                 .coverage = std::vector<std::uint8_t>(16, 0)};
  m.coverage[5] = 1;  // cell (1, 1): [110, 120) x [110, 120)
  OccupancyGrid g(400, 400, 16);
  g.set_raster(m);
  EXPECT_FALSE(g.is_free({115, 115}, 0.5));
  EXPECT_FALSE(g.is_free({125, 115}, 5.5));
  EXPECT_TRUE(g.is_free({135, 115}, 10.0));
}

}  // namespace
}  // namespace flourish
