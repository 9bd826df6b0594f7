// flourish's layout against the thesis's pixel-buffer algorithm (tests/reference/): on random
// along-curve scenes both must place about as many proxies, of about the same mean radius.
// They cannot agree proxy for proxy: the reference steps radii by whole pixels and tests
// pixel centres, flourish finds the largest fitting radius to 1/16 unit against exact
// geometry, and each small difference changes what the following samples see.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "flourish/layout.hpp"
#include "splitmix.hpp"
#include "thesis_reference.hpp"

namespace flourish {
namespace {

using TestRandom = testing::SplitMix;

// A random star-shaped polygon around a random centre.
std::vector<Vec2> random_polygon(TestRandom& rng) {
  const Vec2 c{rng.uniform(100, 700), rng.uniform(100, 700)};
  const int n = rng.integer(3, 8);
  const double size = rng.uniform(30, 120);
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + rng.uniform(0.0, 0.8)) / n;
    const double r = size * rng.uniform(0.4, 1.0);
    out.push_back(c + r * Vec2{std::cos(a), std::sin(a)});
  }
  return out;
}

LayoutInput random_scene(std::uint64_t seed) {
  TestRandom rng(seed * 7919 + 17);
  LayoutInput in;
  in.width = in.height = 800.0;
  in.seed = seed;
  LayoutCurve curve;
  const int points = rng.integer(3, 15);
  for (int k = 0; k < points; ++k) {
    curve.shape.points.push_back({rng.uniform(40, 760), rng.uniform(40, 760)});
  }
  curve.half_width = rng.uniform(1.0, 3.0);
  in.curves.push_back(curve);
  in.min_radius = rng.integer(2, 6);
  in.max_radius = rng.integer(15, 40);
  in.seeding.sample_distance = rng.uniform(3.0, 20.0);
  do {
    in.seeding.group_sizes = {rng.integer(0, 3), rng.integer(0, 3)};
  } while (in.seeding.group_sizes[0] + in.seeding.group_sizes[1] == 0);
  in.seeding.hug_curve = true;
  if (seed % 3 == 1) {
    const int polygons = rng.integer(1, 3);
    for (int k = 0; k < polygons; ++k) in.no_draw.push_back(random_polygon(rng));
  }
  return in;
}

double mean_radius(const std::vector<Proxy>& proxies) {
  double sum = 0.0;
  for (const Proxy& p : proxies) sum += p.radius;
  return proxies.empty() ? 0.0 : sum / static_cast<double>(proxies.size());
}

// flourish's proxy grown from `foot`, if it is the next one (proxies come in sample order).
const Proxy* proxy_at(const std::vector<Proxy>& proxies, std::size_t& next, Vec2 foot) {
  if (next < proxies.size() && proxies[next].foot && *proxies[next].foot == foot) {
    return &proxies[next++];
  }
  return nullptr;
}

// Whole layouts. Seeding is a greedy chain: where proxies crowd (one side only, or samples a
// few units apart) each proxy's radius decides whether the next reaches the minimum radius,
// and a fraction of a pixel flips a run between two patterns (say 6, 3, 6, 3 against 6, -,
// 11, -): the reference's own counts move by up to 9 % when the same scene is drawn at 2, 4
// or 8 times the resolution, and flourish's by 4.5 % when the scene is scaled by 4. So a
// single scene cannot be held to 3 %; the 20 scenes together are, and each to 15 % (a guard
// against gross failure). Proxy-for-proxy agreement is the replay test below.
//
// Observed over these 20 scenes (Release and ASan alike; layouts are deterministic):
// pooled count -0.4 % and pooled mean radius -0.6 % (flourish against the reference);
// 13 of 20 scenes within 3 % on both; worst single scene count 8.5 %, mean radius 9.3 %
// (scene 1: groups 3:0, sample distance 8.6, radius 3-18, the 6,3 / 6,-,11 flip).
TEST(ReferenceAgreement, AlongCurveCountAndMeanRadius) {
  constexpr int kScenes = 20;
  double worst_count = 0.0, worst_radius = 0.0;
  double ours_n = 0.0, theirs_n = 0.0, ours_sum = 0.0, theirs_sum = 0.0;
  int within = 0;
  for (int scene = 0; scene < kScenes; ++scene) {
    const LayoutInput in = random_scene(static_cast<std::uint64_t>(scene) + 1);
    const std::vector<Proxy> ours = layout(in).proxies;
    const std::vector<Proxy> theirs = reference::layout(in);
    ASSERT_FALSE(theirs.empty()) << "scene " << scene;
    const double count_diff =
        (static_cast<double>(ours.size()) - static_cast<double>(theirs.size())) /
        static_cast<double>(theirs.size());
    const double radius_diff = (mean_radius(ours) - mean_radius(theirs)) / mean_radius(theirs);
    std::printf(
        "scene %2d: %2zu points, r %2.0f-%2.0f, sd %5.2f, groups %d:%d, %zu no-draw | count "
        "%4zu vs %4zu (%+5.1f %%) | mean r %6.3f vs %6.3f (%+5.1f %%)\n",
        scene, in.curves[0].shape.points.size(), in.min_radius, in.max_radius,
        in.seeding.sample_distance, in.seeding.group_sizes[0], in.seeding.group_sizes[1],
        in.no_draw.size(), ours.size(), theirs.size(), 100.0 * count_diff, mean_radius(ours),
        mean_radius(theirs), 100.0 * radius_diff);
    EXPECT_LE(std::abs(count_diff), 0.15) << "scene " << scene;
    EXPECT_LE(std::abs(radius_diff), 0.15) << "scene " << scene;
    worst_count = std::max(worst_count, std::abs(count_diff));
    worst_radius = std::max(worst_radius, std::abs(radius_diff));
    if (std::abs(count_diff) <= 0.03 && std::abs(radius_diff) <= 0.03) ++within;
    ours_n += static_cast<double>(ours.size());
    theirs_n += static_cast<double>(theirs.size());
    ours_sum += mean_radius(ours) * static_cast<double>(ours.size());
    theirs_sum += mean_radius(theirs) * static_cast<double>(theirs.size());
  }
  const double pooled_count = (ours_n - theirs_n) / theirs_n;
  const double pooled_radius = (ours_sum / ours_n) / (theirs_sum / theirs_n) - 1.0;
  std::printf(
      "pooled: count %+.2f %%, mean radius %+.2f %%; %d of %d scenes within 3 %%; worst scene: "
      "count %.2f %%, mean radius %.2f %%\n",
      100.0 * pooled_count, 100.0 * pooled_radius, within, kScenes, 100.0 * worst_count,
      100.0 * worst_radius);
  EXPECT_LE(std::abs(pooled_count), 0.03);
  EXPECT_LE(std::abs(pooled_radius), 0.03);
}

// Sample by sample from the same state: flourish's proxies so far are drawn into the
// reference's buffer (and added to an exact grid), and the reference's pixel search is run
// for the next sample. Where flourish places r, the reference must place a radius of at least
// r - 1 (it steps whole pixels; flourish's search is exact to 1/16), and any radius it finds
// above r must really overlap something, by less than a pixel (pixel-centre tests miss
// overlaps shallower than that). Where flourish skips a sample, a reference proxy there must
// overlap too. In short: every difference is the pixel grid's, and flourish never gives up a
// radius that fits. (The hugging discs of one sample are nested, all touching at the point
// half_width + gap out from the foot, so for both searches whether a radius fits is monotone
// in the radius: there is no fitting window for a pixel step to jump over.)
//
// Observed over the 20 scenes (5675 samples): reference minus flourish radius in
// [-0.96, +5.06], 96 % of them in [-1, +0.5); the reference places 77 proxies where flourish
// skips; where the reference has more radius, its proxy overlaps by up to 0.91 (the +5 cases
// are inside bends, where a hugging proxy's overlap with its own curve grows by only about
// 0.06 per unit of radius, so a sub-pixel overlap hides several pixels of radius).
TEST(ReferenceAgreement, ReplayEachSampleAgreesToThePixel) {
  std::size_t samples = 0, extra = 0;
  double low = 0.0, high = 0.0, deepest = 0.0;
  for (int scene = 0; scene < 20; ++scene) {
    const LayoutInput in = random_scene(static_cast<std::uint64_t>(scene) + 1);
    const std::vector<SampledCurve> sampled = sample_curves(in);
    const std::vector<Proxy> ours = layout(in).proxies;
    reference::ImageBuffer buffer = reference::load_buffer(in, sampled);
    OccupancyGrid grid = make_grid(in, sampled);
    const double hw = in.curves[0].half_width;
    std::size_t next = 0;
    for (std::size_t i = 0; i < sampled[0].size(); ++i) {
      const Sample s = sampled[0].sample(i);
      ++samples;
      const Proxy* mine = proxy_at(ours, next, s.foot);
      const Vec2 n = s.side == Side::left ? s.foot_normal : -s.foot_normal;
      // One reference step, exactly as reference::seed_along_curve does it (hug, no gap).
      double r = in.max_radius;
      while (r >= in.min_radius && buffer.intersects(s.foot + n * (r + hw), r)) r -= 1.0;
      const bool placed = r >= in.min_radius;
      const Vec2 c = s.foot + n * (r + hw);
      const double overlap = placed ? r - grid.clearance(c, r + 1.0) : 0.0;
      if (mine) {
        EXPECT_TRUE(placed) << "scene " << scene << ": the reference skips a sample flourish fills";
        EXPECT_GE(r, mine->radius - 1.0 - 1.0 / 16.0) << "scene " << scene;
        EXPECT_LE(mine->radius - grid.clearance(mine->center, mine->radius + 1.0), 1e-8);
        low = std::min(low, r - mine->radius);
        high = std::max(high, r - mine->radius);
        if (r > mine->radius + 1.0 / 16.0) {
          EXPECT_GT(overlap, 0.0) << "scene " << scene << ": flourish missed a fitting radius";
        }
      } else if (placed) {
        ++extra;
        EXPECT_GT(overlap, 0.0) << "scene " << scene << ": flourish skipped a fitting proxy";
      }
      if (placed && (!mine || r > mine->radius + 1.0 / 16.0)) deepest = std::max(deepest, overlap);
      EXPECT_LT(overlap, 1.0) << "scene " << scene;
      if (mine) {
        buffer.draw_disc(mine->center, mine->radius);
        grid.add_circle(mine->center, mine->radius);
      }
    }
    EXPECT_EQ(next, ours.size()) << "scene " << scene << ": proxies out of sample order";
  }
  std::printf(
      "replay: %zu samples; reference minus flourish radius in [%+.3f, %+.3f]; %zu reference "
      "proxies where flourish skips; their overlap at most %.3f\n",
      samples, low, high, extra, deepest);
}

// The reference's proxies, measured against flourish's exact geometry: pixel-centre tests
// let a proxy reach into an obstacle or another proxy by at most a pixel.
TEST(ReferenceAgreement, ReferenceProxiesOverlapByAtMostAPixel) {
  for (std::uint64_t seed : {2u, 4u, 7u}) {
    const LayoutInput in = random_scene(seed);
    const std::vector<SampledCurve> sampled = sample_curves(in);
    const OccupancyGrid grid = make_grid(in, sampled);
    const std::vector<Proxy> proxies = reference::layout(in);
    double worst = 0.0;
    for (const Proxy& p : proxies) {
      worst = std::max(worst, p.radius - grid.clearance(p.center, p.radius + 2.0));
    }
    for (std::size_t a = 0; a < proxies.size(); ++a) {
      for (std::size_t b = 0; b < a; ++b) {
        const double d = glm::length(proxies[a].center - proxies[b].center);
        worst = std::max(worst, proxies[a].radius + proxies[b].radius - d);
      }
    }
    EXPECT_LE(worst, 1.0 + 1e-9) << "scene seed " << seed;
  }
}

TEST(ThesisReference, StraightLineWithRoomGivesLargestTangentProxies) {
  LayoutInput in;
  in.width = in.height = 400.0;
  LayoutCurve curve;
  curve.shape.points = {{40.0, 200.0}, {360.0, 200.0}};
  curve.half_width = 1.5;
  in.curves.push_back(curve);
  in.min_radius = 5.0;
  in.max_radius = 30.0;
  in.seeding.sample_distance = 130.0;
  in.seeding.group_sizes = {1, 0};  // left only: above the line on screen (y down)
  const std::vector<Proxy> proxies = reference::layout(in);
  ASSERT_EQ(proxies.size(), 3u);  // samples at 0, 130, 260; feet at 0, 65, 195
  for (const Proxy& p : proxies) {
    EXPECT_EQ(p.radius, 30.0);
    EXPECT_EQ(p.side, Side::left);
    EXPECT_NEAR(p.center.y, 200.0 - 31.5, 1e-9);
    EXPECT_TRUE(p.tangent);
  }
}

TEST(ThesisReference, ShrinksOnePixelAtATimeAgainstTheCanvasEdge) {
  // One sample near the top edge: a left proxy (upwards) must shrink to fit under it.
  LayoutInput in;
  in.width = in.height = 200.0;
  LayoutCurve curve;
  curve.shape.points = {{50.0, 40.0}, {150.0, 40.0}};
  curve.half_width = 1.0;
  in.curves.push_back(curve);
  in.min_radius = 3.0;
  in.max_radius = 30.0;
  in.seeding.sample_distance = 100.0;
  in.seeding.group_sizes = {1, 0};
  const std::vector<Proxy> proxies = reference::layout(in);
  ASSERT_EQ(proxies.size(), 2u);
  // Tangent above the stroke, the centre is at y = 39 - r. The off-canvas row of centres at
  // y = -0.5 is covered while 39 - r - r < -0.5: radii 30 down to 20 intersect, 19 is free.
  for (const Proxy& p : proxies) {
    EXPECT_EQ(p.radius, 19.0);
    EXPECT_NEAR(p.center.y, 20.0, 1e-9);
  }
}

TEST(ThesisReference, ScatterPlacesDisjointProxiesOffTheCurve) {
  LayoutInput in;
  in.width = in.height = 300.0;
  LayoutCurve curve;
  curve.shape.points = {{20.0, 150.0}, {150.0, 60.0}, {280.0, 150.0}};
  in.curves.push_back(curve);
  in.seeding.mode = SeedingMode::scatter;
  in.seeding.scatter_count = 200;
  in.min_radius = 3.0;
  in.max_radius = 20.0;
  const std::vector<Proxy> proxies = reference::layout(in);
  ASSERT_GT(proxies.size(), 20u);
  const std::vector<SampledCurve> sampled = sample_curves(in);
  const OccupancyGrid grid = make_grid(in, sampled);
  for (std::size_t a = 0; a < proxies.size(); ++a) {
    EXPECT_GE(proxies[a].radius, 3.0);
    EXPECT_LE(proxies[a].radius, 20.0);
    EXPECT_GE(grid.clearance(proxies[a].center, 25.0), proxies[a].radius - 1.0 - 1e-9);
    for (std::size_t b = 0; b < a; ++b) {
      const double d = glm::length(proxies[a].center - proxies[b].center);
      EXPECT_GE(d, proxies[a].radius + proxies[b].radius - 1.0 - 1e-9);
    }
  }
}

TEST(ThesisReference, BufferDrawsAndTestsByPixelCentres) {
  reference::ImageBuffer buffer(100, 100);
  buffer.draw_disc({50.0, 50.0}, 10.0);
  const double area = std::numbers::pi * 100.0;
  EXPECT_NEAR(static_cast<double>(buffer.count(reference::Pixel::proxy)), area, 0.05 * area);
  EXPECT_TRUE(buffer.intersects({50.0, 75.0}, 16.0));
  EXPECT_FALSE(buffer.intersects({50.0, 75.0}, 14.0));
  EXPECT_TRUE(buffer.intersects({5.0, 5.0}, 6.0));   // reaches past the edge
  EXPECT_FALSE(buffer.intersects({5.0, 5.0}, 5.0));  // covers centres down to 0.5 only
  buffer.draw_polygon(std::vector<Vec2>{{0, 0}, {20, 0}, {0, 20}});
  EXPECT_EQ(buffer.at(2, 2), reference::Pixel::nodraw);
  EXPECT_EQ(buffer.at(15, 15), reference::Pixel::empty);
  EXPECT_EQ(buffer.at(-1, 3), reference::Pixel::nodraw);  // off the canvas
}

}  // namespace
}  // namespace flourish
