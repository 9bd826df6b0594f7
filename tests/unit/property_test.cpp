// Invariants over many random scenes: every mode, random curves, random (also
// self-intersecting) no-draw polygons, artwork rasters, every balance (ink too), random
// parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/common.hpp>
#include <random>
#include <thread>

#include "flourish/layout.hpp"
#include "geometry_oracle.hpp"

namespace flourish {
namespace {

using testing::inside_even_odd;
using testing::polyline_distance;

LayoutInput random_input(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto uniform_int = [&](int lo, int hi) {
    return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
  };
  LayoutInput in;
  in.seed = rng();
  in.width = 150 + 450 * U(rng);
  in.height = 150 + 450 * U(rng);
  const int curves = uniform_int(1, 2);
  for (int c = 0; c < curves; ++c) {
    LayoutCurve curve;
    const int n = uniform_int(2, 50);
    Vec2 p{U(rng) * in.width, U(rng) * in.height};
    const double step = 10 + 60 * U(rng);
    for (int i = 0; i < n; ++i) {
      curve.shape.points.push_back(p);
      p += Vec2{(U(rng) - 0.5) * 2 * step, (U(rng) - 0.5) * 2 * step};
      p = glm::clamp(p, Vec2{-20, -20}, Vec2{in.width + 20, in.height + 20});
    }
    curve.shape.tension = U(rng);
    curve.shape.parameterization =
        U(rng) < 0.5 ? Parameterization::uniform : Parameterization::centripetal;
    curve.shape.closed = n >= 3 && U(rng) < 0.15;
    curve.half_width = U(rng) * 3;
    curve.obstacle = U(rng) < 0.85;
    in.curves.push_back(curve);
  }
  const int polygons = uniform_int(0, 3);
  for (int k = 0; k < polygons; ++k) {
    std::vector<Vec2> poly;
    const Vec2 c{U(rng) * in.width, U(rng) * in.height};
    const double size = 20 + 100 * U(rng);
    const int n = uniform_int(3, 9);
    for (int i = 0; i < n; ++i)
      poly.push_back(c + Vec2{(U(rng) - 0.5) * size, (U(rng) - 0.5) * size});
    in.no_draw.push_back(poly);
  }
  in.no_draw_active = U(rng) < 0.8;
  const double modes = U(rng);
  in.seeding.mode = modes < 0.55   ? SeedingMode::curve
                    : modes < 0.7  ? SeedingMode::scatter
                    : modes < 0.85 ? SeedingMode::blue_noise
                                   : SeedingMode::fill;
  in.seeding.sample_distance = 2 + 30 * U(rng);
  in.seeding.interpolate = U(rng) < 0.3;
  do {
    in.seeding.group_sizes = {uniform_int(0, 4), uniform_int(0, 4)};
  } while (in.seeding.group_sizes[0] + in.seeding.group_sizes[1] == 0);
  in.seeding.swap_sides = U(rng) < 0.3;
  in.seeding.hug_curve = U(rng) < 0.8;
  in.seeding.gap = U(rng) < 0.5 ? 0.0 : 4 * U(rng);
  in.seeding.scatter_count = uniform_int(1, 150);
  in.seeding.candidates = uniform_int(1, 20);
  in.min_radius = 1.5 + 6 * U(rng);
  in.max_radius = in.min_radius + 40 * U(rng);
  const double b = U(rng);
  in.balance = b < 0.35  ? Balance::none
               : b < 0.6 ? Balance::radius
               : b < 0.8 ? Balance::area
                         : Balance::ink;
  in.orient = U(rng) < 0.7;
  in.smart_ranges = U(rng) < 0.7;
  const int motifs = uniform_int(1, 5);
  for (int m = 0; m < motifs; ++m) {
    const double lo = in.min_radius + (in.max_radius - in.min_radius) * U(rng);
    MotifRange range{lo, lo + 10 * U(rng), U(rng) < 0.9};
    range.ink = U(rng) < 0.15 ? 0.0 : 0.2 + 2.5 * U(rng);  // ink per r^2; 0 draws nothing
    in.motifs.push_back(range);
  }
  // Imported artwork now and then: a raster of a few filled blobs.
  if (U(rng) < 0.25) {
    CoverageMask m;
    m.cell = 2.0 + 6.0 * U(rng);
    m.origin = Vec2{-20.0 * U(rng), -20.0 * U(rng)};
    m.width = static_cast<int>(std::ceil((in.width + 40.0) / m.cell));
    m.height = static_cast<int>(std::ceil((in.height + 40.0) / m.cell));
    m.coverage.assign(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height), 0);
    for (int blob = uniform_int(1, 4); blob > 0; --blob) {
      const double cx = U(rng) * m.width, cy = U(rng) * m.height, r = 1.0 + 8.0 * U(rng);
      for (int j = 0; j < m.height; ++j) {
        for (int i = 0; i < m.width; ++i) {
          if (std::hypot(i - cx, j - cy) <= r) {
            m.coverage[static_cast<std::size_t>(j) * static_cast<std::size_t>(m.width) +
                       static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(1 + rng() % 255);
          }
        }
      }
    }
    in.raster = std::move(m);
  }
  return in;
}

// The distance from p to the cell (i, j) of a mask, a square taken whole.
double cell_distance(Vec2 p, const CoverageMask& m, int i, int j) {
  const double x0 = m.origin.x + i * m.cell, y0 = m.origin.y + j * m.cell;
  const double dx = std::max({x0 - p.x, 0.0, p.x - (x0 + m.cell)});
  const double dy = std::max({y0 - p.y, 0.0, p.y - (y0 + m.cell)});
  return std::hypot(dx, dy);
}

TEST(Property, InvariantsHoldOnAThousandRandomScenes) {
  std::mt19937_64 rng(20070);
  int total_proxies = 0, balanced_checked = 0, tangent_checked = 0, raster_checked = 0,
      ink_checked = 0;
  for (int scene = 0; scene < 1000; ++scene) {
    const LayoutInput in = random_input(rng);
    const Layout l = layout(in);
    const double tol = testing::overlap_tolerance(std::max({in.width, in.height}));
    const double gap = in.seeding.gap;
    total_proxies += static_cast<int>(l.proxies.size());
    SCOPED_TRACE("scene " + std::to_string(scene));
    for (std::size_t i = 0; i < l.proxies.size(); ++i) {
      const Proxy& p = l.proxies[i];
      ASSERT_GE(p.radius, in.min_radius - tol);
      ASSERT_LE(p.radius, in.max_radius + tol);
      // Inside the canvas, with the gap.
      ASSERT_GE(std::min({p.center.x, in.width - p.center.x, p.center.y, in.height - p.center.y}),
                p.radius + gap - tol);
      // No overlap with another proxy.
      for (std::size_t j = i + 1; j < l.proxies.size(); ++j) {
        const Proxy& q = l.proxies[j];
        ASSERT_GE(std::hypot(p.center.x - q.center.x, p.center.y - q.center.y),
                  p.radius + q.radius + gap - tol)
            << i << " " << j;
      }
      // No crossing of a curve stroke that is an obstacle.
      for (std::size_t c = 0; c < in.curves.size(); ++c) {
        if (!in.curves[c].obstacle) continue;
        ASSERT_GE(polyline_distance(p.center, l.sampled[c].polyline) - in.curves[c].half_width,
                  p.radius + gap - tol)
            << "proxy " << i << " crosses curve " << c;
      }
      // None in an active no-draw region.
      if (in.no_draw_active) {
        for (const auto& poly : in.no_draw) {
          ASSERT_FALSE(inside_even_odd(p.center, poly));
          std::vector<Vec2> ring(poly);
          ring.push_back(poly.front());
          ASSERT_GE(polyline_distance(p.center, ring), p.radius + gap - tol);
        }
      }
      // Clear of every covered cell of the artwork raster.
      if (in.raster) {
        const CoverageMask& m = *in.raster;
        const double reach = p.radius + gap;
        const int i0 =
            std::max(0, static_cast<int>((p.center.x - reach - m.origin.x) / m.cell) - 1);
        const int i1 =
            std::min(m.width - 1, static_cast<int>((p.center.x + reach - m.origin.x) / m.cell) + 1);
        const int j0 =
            std::max(0, static_cast<int>((p.center.y - reach - m.origin.y) / m.cell) - 1);
        const int j1 = std::min(m.height - 1,
                                static_cast<int>((p.center.y + reach - m.origin.y) / m.cell) + 1);
        for (int cj = j0; cj <= j1; ++cj) {
          for (int ci = i0; ci <= i1; ++ci) {
            if (m.coverage[static_cast<std::size_t>(cj) * static_cast<std::size_t>(m.width) +
                           static_cast<std::size_t>(ci)] == 0) {
              continue;
            }
            ASSERT_GE(cell_distance(p.center, m, ci, cj), reach - tol)
                << "proxy " << i << " overlaps artwork cell " << ci << ", " << cj;
          }
        }
        ++raster_checked;
      }
      // Tangent along-curve proxies touch their curve at the foot.
      if (in.seeding.mode == SeedingMode::curve) {
        ASSERT_TRUE(p.foot);
        ASSERT_NE(p.side, Side::none);
        if (p.tangent) {
          const auto& curve = in.curves[static_cast<std::size_t>(p.curve)];
          const double hw = curve.obstacle ? curve.half_width : 0.0;
          ASSERT_NEAR(std::hypot(p.center.x - p.foot->x, p.center.y - p.foot->y),
                      p.radius + hw + gap, 1e-6);
          ++tangent_checked;
        }
      } else {
        ASSERT_FALSE(p.foot);
        ASSERT_EQ(p.side, Side::none);
      }
      ASSERT_GE(p.angle, 0.0);
      ASSERT_LT(p.angle, 360.0);
    }
    // By ink, a side weighs the ink of the elements its proxies map to, as drawn.
    if (in.balance == Balance::ink && in.seeding.mode == SeedingMode::curve) {
      const std::vector<MotifRange> ranges =
          effective_ranges(in.motifs, in.smart_ranges, in.min_radius, in.max_radius);
      double left = 0.0, right = 0.0;
      for (const Proxy& p : l.proxies) {
        const double ink = p.motif ? ranges[*p.motif].ink * p.radius * p.radius : 0.0;
        (p.side == Side::left ? left : right) += ink;
      }
      ASSERT_NEAR(left, l.totals.left, 1e-9 * std::max(1.0, left));
      ASSERT_NEAR(right, l.totals.right, 1e-9 * std::max(1.0, right));
      ++ink_checked;
    }
    // Balanced whenever the check said it was possible.
    if (in.balance != Balance::none && in.seeding.mode == SeedingMode::curve) {
      bool impossible = false;
      for (const Warning& w : l.warnings) impossible = impossible || w.code == "balance-partial";
      if (!impossible) {
        ASSERT_TRUE(l.totals.balanced)
            << l.totals.left << " vs " << l.totals.right << " before " << l.totals.before_left
            << " " << l.totals.before_right << " proxies " << l.proxies.size() << " min "
            << in.min_radius;
        ASSERT_NEAR(l.totals.left, l.totals.right,
                    1e-9 * std::max({1.0, l.totals.left, l.totals.right}));
        ++balanced_checked;
      }
    }
  }
  // The generator must exercise what it claims to.
  EXPECT_GT(total_proxies, 20000);
  EXPECT_GT(balanced_checked, 50);
  EXPECT_GT(tangent_checked, 5000);
  EXPECT_GT(raster_checked, 2000);
  EXPECT_GT(ink_checked, 50);
}

void expect_same_layout(const Layout& a, const Layout& b) {
  ASSERT_EQ(a.proxies.size(), b.proxies.size());
  for (std::size_t i = 0; i < a.proxies.size(); ++i) {
    const Proxy &p = a.proxies[i], &q = b.proxies[i];
    ASSERT_EQ(p.center, q.center) << i;
    ASSERT_EQ(p.radius, q.radius) << i;
    ASSERT_EQ(p.side, q.side) << i;
    ASSERT_EQ(p.curve, q.curve) << i;
    ASSERT_EQ(p.foot, q.foot) << i;
    ASSERT_EQ(p.tangent, q.tangent) << i;
    ASSERT_EQ(p.motif, q.motif) << i;
    ASSERT_EQ(p.angle, q.angle) << i;
    ASSERT_EQ(p.flip, q.flip) << i;
  }
  ASSERT_EQ(a.sampled.size(), b.sampled.size());
  for (std::size_t c = 0; c < a.sampled.size(); ++c) {
    EXPECT_EQ(a.sampled[c].polyline, b.sampled[c].polyline);
    EXPECT_EQ(a.sampled[c].points, b.sampled[c].points);
    EXPECT_EQ(a.sampled[c].foot_segments, b.sampled[c].foot_segments);
    EXPECT_EQ(a.sampled[c].sides, b.sampled[c].sides);
  }
  EXPECT_EQ(a.totals.left, b.totals.left);
  EXPECT_EQ(a.totals.right, b.totals.right);
  EXPECT_EQ(a.totals.balanced, b.totals.balanced);
  EXPECT_EQ(a.warnings, b.warnings);
}

// One Layouter through a run of different scenes (canvas sizes, modes, polygons, a raster
// now and then) answers each as a fresh layout() does: nothing of one run leaks into the next.
TEST(Property, ALayouterReusedGivesWhatAFreshLayoutGives) {
  std::mt19937_64 rng(4242);
  Layouter layouter;
  for (int scene = 0; scene < 300; ++scene) {
    LayoutInput in = random_input(rng);
    if (scene % 3 == 1) {
      CoverageMask mask;
      mask.width = 40;
      mask.height = 30;
      mask.cell = 2.0;
      mask.origin = {in.width * 0.3, in.height * 0.3};
      mask.coverage.assign(40 * 30, 0);
      for (int j = 5; j < 25; ++j) {
        for (int i = 10; i < 30; ++i) mask.coverage[static_cast<std::size_t>(j * 40 + i)] = 255;
      }
      in.raster = mask;
    }
    SCOPED_TRACE("scene " + std::to_string(scene));
    const Layout fresh = layout(in);
    const Layout& reused = layouter.run(in);
    expect_same_layout(reused, fresh);
  }
}

// layout() keeps a working grid per thread: a thread's first layout (a fresh grid) and one
// after hundreds of others, and layouts running at once in two threads, are all the same.
TEST(Property, LayoutGivesTheSameInAFreshThreadAndConcurrently) {
  std::mt19937_64 rng(777);
  std::vector<LayoutInput> inputs;
  for (int i = 0; i < 40; ++i) inputs.push_back(random_input(rng));
  std::vector<Layout> warm;
  for (const LayoutInput& in : inputs) warm.push_back(layout(in));
  for (std::size_t i = 0; i < inputs.size(); i += 7) {
    Layout fresh;
    std::thread([&] { fresh = layout(inputs[i]); }).join();
    SCOPED_TRACE("scene " + std::to_string(i));
    expect_same_layout(fresh, warm[i]);
  }
  std::vector<Layout> a(inputs.size()), b(inputs.size());
  std::thread ta([&] {
    for (std::size_t i = 0; i < inputs.size(); ++i) a[i] = layout(inputs[i]);
  });
  std::thread tb([&] {
    for (std::size_t i = inputs.size(); i-- > 0;) b[i] = layout(inputs[i]);
  });
  ta.join();
  tb.join();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    SCOPED_TRACE("scene " + std::to_string(i));
    expect_same_layout(a[i], warm[i]);
    expect_same_layout(b[i], warm[i]);
  }
}

}  // namespace
}  // namespace flourish
