// Seeding, balancing and mapping: hand-checked cases and the thesis's worked examples.
#include "flourish/layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <numbers>

#include "flourish/error.hpp"
#include "geometry_oracle.hpp"

namespace flourish {
namespace {

LayoutInput line_scene() {
  LayoutInput in;
  in.width = 400;
  in.height = 200;
  in.curves.push_back({.shape = {.points = {{20, 100}, {380, 100}}}, .half_width = 1.5});
  in.min_radius = 5;
  in.max_radius = 20;
  in.seeding.sample_distance = 10;
  in.motifs = {{5, 20}};
  return in;
}

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Seeding, LeftOnlyProxiesSitAboveARightwardLineTangentToIt) {
  LayoutInput in = line_scene();
  in.seeding.group_sizes = {1, 0};
  const Layout l = layout(in);
  ASSERT_FALSE(l.proxies.empty());
  for (const Proxy& p : l.proxies) {
    EXPECT_EQ(p.side, Side::left);
    EXPECT_LT(p.center.y, 100.0);  // left of a rightward walk is up on screen
    ASSERT_TRUE(p.foot);
    EXPECT_NEAR(distance(p.center, *p.foot), p.radius + 1.5, 1e-9);
    EXPECT_NEAR(p.center.y, 100.0 - 1.5 - p.radius, 1e-9);
    EXPECT_NEAR(p.angle, 0.0, 1e-9);  // upright: facing away from the curve
  }
  // The first proxy has the whole room: the largest radius, at the curve's start.
  EXPECT_NEAR(l.proxies[0].radius, 20.0, 1e-12);
  // Neighbours along a straight line touch: each is as large as the space allows.
  for (std::size_t i = 1; i < l.proxies.size(); ++i) {
    const Proxy& a = l.proxies[i - 1];
    const Proxy& b = l.proxies[i];
    EXPECT_GE(distance(a.center, b.center), a.radius + b.radius - 1e-9);
  }
}

TEST(Seeding, RightOnlyAndSwapPutProxiesBelow) {
  for (auto [sizes, swap] :
       {std::pair{std::array<int, 2>{0, 1}, false}, std::pair{std::array<int, 2>{1, 0}, true}}) {
    LayoutInput in = line_scene();
    in.seeding.group_sizes = sizes;
    in.seeding.swap_sides = swap;
    const Layout l = layout(in);
    ASSERT_FALSE(l.proxies.empty());
    for (const Proxy& p : l.proxies) {
      EXPECT_EQ(p.side, Side::right);
      EXPECT_GT(p.center.y, 100.0);
      EXPECT_NEAR(p.angle, 180.0, 1e-9);
    }
  }
}

// Both sides at every sample: pairs of one size at the same foot, the smaller of what each
// side has room for, so the two sides mirror each other (here a no-draw box above the line
// squeezes the left; the right takes the same sizes, and grows alone where the left has none).
TEST(Seeding, BothSidesSeedsAPairOfOneSizeAtEverySample) {
  LayoutInput in = line_scene();
  in.seeding.both_sides = true;
  in.no_draw.push_back({{150, 60}, {250, 60}, {250, 90}, {150, 90}});
  const Layout l = layout(in);
  std::size_t pairs = 0, alone = 0;
  for (std::size_t i = 0; i < l.proxies.size(); ++i) {
    const Proxy& p = l.proxies[i];
    ASSERT_TRUE(p.foot);
    const bool paired = i + 1 < l.proxies.size() && l.proxies[i + 1].foot &&
                        distance(*l.proxies[i + 1].foot, *p.foot) < 1e-9;
    if (!paired) {
      // Under the box only the right has room (and past it, where the right's last large
      // ones leave none, the left may grow alone).
      if (p.foot->x > 150.0 && p.foot->x < 250.0) {
        EXPECT_EQ(p.side, Side::right);
        ++alone;
      }
      continue;
    }
    const Proxy& q = l.proxies[++i];
    ++pairs;
    EXPECT_EQ(p.side, Side::left);  // left first
    EXPECT_EQ(q.side, Side::right);
    EXPECT_EQ(p.radius, q.radius);
    EXPECT_NEAR(p.center.x, q.center.x, 1e-9);
    EXPECT_NEAR(p.center.y - 100.0, 100.0 - q.center.y, 1e-9);  // mirrored across the line
  }
  EXPECT_GT(pairs, 4u);
  EXPECT_GT(alone, 0u);
  // The right side is no larger than the left allows where both grow: its total is the left's
  // plus what it has alone.
  double left = 0.0, right = 0.0;
  for (const Proxy& p : l.proxies) (p.side == Side::left ? left : right) += p.radius;
  EXPECT_GT(right, left);
}

// A closed curve has no seam: where it starts, no proxy is larger than the loop's end lets it
// be (the first samples grow again once the loop is closed). On a circle every stretch is
// alike, so the largest proxy near the start is no larger than the largest elsewhere, on
// either side, and still no two overlap.
TEST(Seeding, AClosedCurveHasNoSeamWhereItStarts) {
  LayoutInput in;
  in.width = in.height = 400;
  CurveShape circle;
  for (int k = 0; k < 12; ++k) {
    const double a = k * std::numbers::pi / 6.0;
    circle.points.push_back({200 + 130 * std::cos(a), 200 + 130 * std::sin(a)});
  }
  circle.closed = true;
  in.curves.push_back({.shape = circle, .half_width = 1.5});
  in.min_radius = 4;
  in.max_radius = 40;
  in.seeding.sample_distance = 10;
  in.motifs = {{4, 40}};
  const Layout l = layout(in);
  const Vec2 start = in.curves[0].shape.points.front();
  for (Side side : {Side::left, Side::right}) {
    double near = 0.0, far = 0.0;
    for (const Proxy& p : l.proxies) {
      if (p.side != side) continue;
      (distance(*p.foot, start) < 2.0 * in.max_radius ? near : far) =
          std::max(distance(*p.foot, start) < 2.0 * in.max_radius ? near : far, p.radius);
    }
    ASSERT_GT(far, 0.0);
    EXPECT_LE(near, far + 1e-9) << (side == Side::left ? "left" : "right");
  }
  for (std::size_t i = 0; i < l.proxies.size(); ++i) {
    for (std::size_t j = i + 1; j < l.proxies.size(); ++j) {
      EXPECT_GE(distance(l.proxies[i].center, l.proxies[j].center),
                l.proxies[i].radius + l.proxies[j].radius - 1e-6);
    }
  }
}

// A taper lets an open curve's proxies grow to the largest radius only away from its ends:
// within `taper` of an end, at most min + (max - min) * distance / taper, in or out of
// hugging, on one side or both; the middle is as without it, and a closed curve has no ends.
TEST(Seeding, ATaperShrinksTheLargestRadiusTowardsEachEnd) {
  for (const bool hug : {true, false}) {
    for (const bool both : {false, true}) {
      LayoutInput in = line_scene();
      in.max_radius = 30;
      in.seeding.hug_curve = hug;
      in.seeding.both_sides = both;
      // The largest radius within 20 of an end, with the taper `taper`.
      auto largest_at_ends = [&](double taper) {
        in.seeding.taper = taper;
        const Layout l = layout(in);
        const SampledCurve& sc = l.sampled.at(0);
        const double length = sc.arc(sc.size() - 1);
        EXPECT_GT(l.proxies.size(), 10u);
        double largest = 0.0;
        for (const Proxy& p : l.proxies) {
          double arc = -1.0;
          for (std::size_t i = 0; i < sc.size(); ++i) {
            if (sc.foot(i) == *p.foot) arc = sc.arc(i);
          }
          EXPECT_GE(arc, 0.0);
          const double from_end = std::min(arc, length - arc);
          if (taper > 0.0) {
            const double cap =
                in.min_radius + (in.max_radius - in.min_radius) * std::min(1.0, from_end / taper);
            EXPECT_LE(p.radius, cap + 1e-9) << "at " << arc << (hug ? " hugging" : " in place");
            if (!hug) EXPECT_NEAR(distance(p.center, *p.foot), cap + 1.5, 1e-9);  // at its cap
          }
          if (from_end < 20) largest = std::max(largest, p.radius);
        }
        return largest;
      };
      const double plain = largest_at_ends(0.0), tapered = largest_at_ends(120.0);
      EXPECT_LE(tapered, in.min_radius + (in.max_radius - in.min_radius) / 6.0 + 1e-9);
      EXPECT_LT(tapered, plain);
    }
  }
  // A closed curve lays out as without a taper.
  LayoutInput ring = line_scene();
  ring.curves[0].shape.points = {{100, 40}, {300, 40}, {300, 160}, {100, 160}};
  ring.curves[0].shape.closed = true;
  const Layout plain = layout(ring);
  ring.seeding.taper = 200;
  const Layout tapered = layout(ring);
  ASSERT_EQ(plain.proxies.size(), tapered.proxies.size());
  for (std::size_t i = 0; i < plain.proxies.size(); ++i) {
    EXPECT_EQ(plain.proxies[i].radius, tapered.proxies[i].radius);
  }
}

// A frame's corners and a rule's ends get motifs of their own (EndMotifs): each corner of a
// rectangle drawn as four lines is found once, grows on both sides and shows the corner
// motif; the first and last samples of an open curve show theirs; the rest is chosen by
// radius, and nothing overlaps.
TEST(Seeding, CornersAndEndsShowTheirOwnMotifs) {
  auto line = [](Vec2 a, Vec2 b) {
    return Bezier{a, a + (b - a) / 3.0, a + (b - a) * (2.0 / 3.0), b};
  };
  LayoutInput in;
  in.width = 400;
  in.height = 300;
  const Vec2 c[] = {{60, 60}, {340, 60}, {340, 240}, {60, 240}};
  CurveShape frame;
  frame.points = {c[0], c[1], c[2], c[3], c[0]};
  frame.closed = true;
  for (int k = 0; k < 4; ++k) frame.beziers.push_back(line(c[k], c[(k + 1) % 4]));
  in.curves.push_back({.shape = frame, .half_width = 1.0});
  in.min_radius = 3;
  in.max_radius = 15;
  in.seeding.sample_distance = 7;
  in.motifs = {{3, 8}, {8, 15}, {0, 0, false}};  // the third only at corners
  in.ends.corner = 2;
  const Layout l = layout(in);
  // Two at each corner, one inside and one outside.
  int at_corner[4] = {0, 0, 0, 0};
  for (const Proxy& p : l.proxies) {
    if (p.place != Place::corner) {
      EXPECT_NE(p.motif, std::optional<std::size_t>(2));
      continue;
    }
    EXPECT_EQ(p.motif, std::optional<std::size_t>(2));
    int nearest = 0;
    for (int k = 1; k < 4; ++k) {
      if (distance(*p.foot, c[k]) < distance(*p.foot, c[nearest])) nearest = k;
    }
    EXPECT_LT(distance(*p.foot, c[nearest]), in.seeding.sample_distance);
    ++at_corner[nearest];
    // On the bisector, the foot the apex, as large as allowed (the corners' tiles first):
    // inside touching both edges, outside touching the apex.
    EXPECT_LT(distance(*p.foot, c[nearest]), 1e-6);
    EXPECT_EQ(p.radius, in.max_radius);
    const Vec2 o = p.center - c[nearest];
    const bool inside = p.center.x > 60 && p.center.x < 340 && p.center.y > 60 && p.center.y < 240;
    if (inside) {
      EXPECT_NEAR(std::abs(o.x), p.radius + 1.0, 1e-6);
      EXPECT_NEAR(std::abs(o.y), p.radius + 1.0, 1e-6);
    } else {
      EXPECT_NEAR(glm::length(o), p.radius + 1.0, 1e-6);
      EXPECT_NEAR(std::abs(o.x), std::abs(o.y), 1e-6);
    }
  }
  for (int k = 0; k < 4; ++k) EXPECT_EQ(at_corner[k], 2) << "corner " << k;
  for (std::size_t i = 0; i < l.proxies.size(); ++i) {
    for (std::size_t j = i + 1; j < l.proxies.size(); ++j) {
      EXPECT_GE(distance(l.proxies[i].center, l.proxies[j].center),
                l.proxies[i].radius + l.proxies[j].radius - 1e-6);
    }
  }
  // Balanced, the corners keep their tiles and nothing crosses the frame or another proxy.
  for (const Balance by : {Balance::radius, Balance::area}) {
    LayoutInput balanced = in;
    balanced.balance = by;
    balanced.seeding.group_sizes = {2, 1};
    const Layout b = layout(balanced);
    for (std::size_t i = 0; i < b.proxies.size(); ++i) {
      if (b.proxies[i].place == Place::corner) EXPECT_EQ(b.proxies[i].radius, in.max_radius);
      for (std::size_t j = i + 1; j < b.proxies.size(); ++j) {
        EXPECT_GE(distance(b.proxies[i].center, b.proxies[j].center),
                  b.proxies[i].radius + b.proxies[j].radius - 1e-6);
      }
      const Vec2 q = b.proxies[i].center;
      const double to_frame = std::min(
          {std::abs(q.x - 60), std::abs(q.x - 340), std::abs(q.y - 60), std::abs(q.y - 240)});
      const bool inside = q.x > 60 && q.x < 340 && q.y > 60 && q.y < 240;
      if (inside) EXPECT_GE(to_frame, b.proxies[i].radius + 1.0 - 1e-6);
    }
  }
  // Without a corner motif a frame's corners are samples as any other.
  in.ends.corner.reset();
  for (const Proxy& p : layout(in).proxies) EXPECT_EQ(p.place, Place::run);

  // An open rule's first and last samples.
  LayoutInput rule = line_scene();
  rule.motifs = {{5, 20}, {0, 0, false}, {0, 0, false}};
  rule.ends.first = 1;
  rule.ends.last = 2;
  const Layout r = layout(rule);
  ASSERT_GT(r.proxies.size(), 4u);
  EXPECT_EQ(r.proxies.front().place, Place::first);
  EXPECT_EQ(r.proxies.front().motif, std::optional<std::size_t>(1));
  EXPECT_EQ(r.proxies.back().place, Place::last);
  EXPECT_EQ(r.proxies.back().motif, std::optional<std::size_t>(2));
  for (std::size_t i = 1; i + 1 < r.proxies.size(); ++i) {
    EXPECT_EQ(r.proxies[i].motif, std::optional<std::size_t>(0));
  }
  // A name past the list is refused, as any bad input.
  rule.ends.last = 3;
  EXPECT_THROW(layout(rule), InputError);
}

// Focal elements are placed by hand: first among the proxies, where and as large and as
// turned as given, showing their motif, and an obstacle to everything grown, along the curve
// or filling the canvas; balancing does not count them.
TEST(Layout, FocalElementsStandWherePlacedAndEverythingGrowsAroundThem) {
  for (const SeedingMode mode : {SeedingMode::curve, SeedingMode::fill}) {
    LayoutInput in = line_scene();
    in.seeding.mode = mode;
    in.balance = Balance::radius;
    in.motifs = {{5, 20}, {0, 0, false}};
    in.focal = {{.center = {200, 100}, .radius = 30, .motif = 1, .angle = 45, .flip = true},
                {.center = {60, 60}, .radius = 12, .motif = 0}};
    const Layout l = layout(in);
    ASSERT_GT(l.proxies.size(), 4u);
    for (std::size_t k = 0; k < 2; ++k) {
      const Proxy& f = l.proxies[k];
      EXPECT_EQ(f.place, Place::focal);
      EXPECT_EQ(f.center, in.focal[k].center);
      EXPECT_EQ(f.radius, in.focal[k].radius);
      EXPECT_EQ(f.motif, std::optional<std::size_t>(in.focal[k].motif));
      EXPECT_EQ(f.angle, in.focal[k].angle);
      EXPECT_EQ(f.flip, in.focal[k].flip);
      EXPECT_EQ(f.side, Side::none);
    }
    for (std::size_t i = 2; i < l.proxies.size(); ++i) {
      EXPECT_NE(l.proxies[i].place, Place::focal);
      EXPECT_NE(l.proxies[i].motif, std::optional<std::size_t>(1));
    }
    for (std::size_t i = 0; i < l.proxies.size(); ++i) {
      for (std::size_t j = i + 1; j < l.proxies.size(); ++j) {
        EXPECT_GE(distance(l.proxies[i].center, l.proxies[j].center),
                  l.proxies[i].radius + l.proxies[j].radius - 1e-6);
      }
    }
    if (mode == SeedingMode::curve) {  // along a curve, balanced: the focal ones not counted
      for (const Warning& w : l.warnings) EXPECT_NE(w.code, "balance-scattered");
      EXPECT_TRUE(l.totals.balanced);
    }
  }
  LayoutInput bad = line_scene();
  bad.focal = {{.center = {200, 100}, .radius = 30, .motif = 4}};
  EXPECT_THROW(layout(bad), InputError);
  bad.focal = {{.center = {200, 100}, .radius = 0, .motif = 0}};
  EXPECT_THROW(layout(bad), InputError);
}

TEST(Seeding, GapIsKeptFromTheCurveAndFromOtherProxies) {
  LayoutInput in = line_scene();
  in.seeding.gap = 3;
  const Layout l = layout(in);
  ASSERT_GT(l.proxies.size(), 4u);
  for (std::size_t i = 0; i < l.proxies.size(); ++i) {
    const Proxy& a = l.proxies[i];
    EXPECT_NEAR(distance(a.center, *a.foot), a.radius + 1.5 + 3.0, 1e-9);
    for (std::size_t j = i + 1; j < l.proxies.size(); ++j) {
      const Proxy& b = l.proxies[j];
      EXPECT_GE(distance(a.center, b.center), a.radius + b.radius + 3.0 - 1e-9);
    }
  }
}

TEST(Seeding, AZeroWidthStrokeIsHuggedLikeAThinOne) {
  LayoutInput thin = line_scene();
  thin.curves[0].shape.points = {{20, 150}, {120, 60}, {220, 140}, {380, 50}};
  LayoutInput zero = thin;
  thin.curves[0].half_width = 1e-6;
  zero.curves[0].half_width = 0.0;
  const Layout a = layout(thin), b = layout(zero);
  ASSERT_GT(a.proxies.size(), 10u);
  EXPECT_NEAR(static_cast<double>(b.proxies.size()), static_cast<double>(a.proxies.size()), 1.0);
}

TEST(Seeding, HiddenCurvesAreNotObstacles) {
  LayoutInput in = line_scene();
  in.curves[0].obstacle = false;
  in.seeding.group_sizes = {1, 1};
  const Layout l = layout(in);
  ASSERT_FALSE(l.proxies.empty());
  for (const Proxy& p : l.proxies) EXPECT_NEAR(distance(p.center, *p.foot), p.radius, 1e-9);
  // A second, visible curve crossing the hidden one still blocks.
  LayoutInput both = line_scene();
  both.curves[0].obstacle = false;
  both.curves.push_back({.shape = {.points = {{200, 10}, {200, 190}}}, .half_width = 1.5});
  const Layout lb = layout(both);
  for (const Proxy& p : lb.proxies) {
    EXPECT_GE(testing::polyline_distance(p.center, lb.sampled[1].polyline), p.radius + 1.5 - 1e-9);
  }
}

TEST(Seeding, ShrinkingInPlaceKeepsTheStartingCentre) {
  LayoutInput in = line_scene();
  in.seeding.hug_curve = false;
  in.seeding.group_sizes = {1, 0};
  const Layout l = layout(in);
  ASSERT_GT(l.proxies.size(), 2u);
  bool some_shrunk = false;
  for (const Proxy& p : l.proxies) {
    EXPECT_NEAR(p.center.y, 100.0 - 1.5 - 20.0, 1e-9);  // always at the largest radius's centre
    EXPECT_EQ(p.tangent, p.radius >= 20.0 - 1e-12);
    some_shrunk = some_shrunk || p.radius < 19.0;
  }
  EXPECT_TRUE(some_shrunk);
}

TEST(Seeding, ProxiesThatCannotReachTheMinimumAreSkipped) {
  LayoutInput in = line_scene();
  in.seeding.sample_distance = 1;
  in.seeding.group_sizes = {1, 0};
  const Layout l = layout(in);
  // Samples every unit, radius at least 5: far fewer proxies than samples.
  EXPECT_LT(l.proxies.size(), l.sampled[0].size() / 4);
  for (const Proxy& p : l.proxies) EXPECT_GE(p.radius, 5.0);
}

// The 1-unit-step search of the thesis, on the same grid as flourish at each step: the
// radius found by jumping must be within one unit of it.
TEST(Seeding, JumpsFindTheSameRadiusAsOneUnitStepsToWithinOneUnit) {
  for (int variant = 0; variant < 6; ++variant) {
    LayoutInput in;
    in.width = in.height = 600;
    in.curves.push_back(
        {.shape = {.points = {{40, 500}, {150, 120}, {300, 420}, {450, 90}, {560, 480}}},
         .half_width = 1.0 + variant * 0.5});
    in.no_draw.push_back({{250, 250}, {330, 230}, {320, 330}});
    in.min_radius = 2 + variant;
    in.max_radius = 25 + 5 * variant;
    in.seeding.sample_distance = 3 + 4 * variant;
    in.seeding.group_sizes = {1 + variant % 2, 1 + variant % 3};
    in.seeding.gap = variant % 2 ? 1.5 : 0.0;
    const Layout l = layout(in);
    const auto sampled = sample_curves(in);
    OccupancyGrid g = make_grid(in, sampled);
    const double hw = in.curves[0].half_width, gap = in.seeding.gap;
    std::size_t next = 0;
    int compared = 0;
    for (std::size_t i = 0; i < sampled[0].size(); ++i) {
      const Sample s = sampled[0].sample(i);
      const Vec2 n = s.side == Side::left ? s.foot_normal : -s.foot_normal;
      double r = in.max_radius;
      bool found = false;
      for (; r >= in.min_radius; r -= 1.0) {
        const Vec2 c = s.foot + n * (r + hw + gap);
        if (g.clearance(c, r + gap) >= r + gap - 1e-9) {
          found = true;
          break;
        }
      }
      const bool placed =
          next < l.proxies.size() && distance(*l.proxies[next].foot, s.foot) < 1e-12;
      if (placed) {
        const Proxy& p = l.proxies[next++];
        if (found) {
          EXPECT_NEAR(p.radius, r, 1.0) << "variant " << variant;
          ++compared;
        } else {
          EXPECT_LT(p.radius, in.min_radius + 1.0);  // the step search stepped past it
        }
        g.add_circle(p.center, p.radius);
      } else {
        EXPECT_FALSE(found && r >= in.min_radius + 1.0) << "variant " << variant;
      }
    }
    EXPECT_EQ(next, l.proxies.size());
    EXPECT_GT(compared, 10);
  }
}

Proxy sided(Side side, double r) {
  Proxy p;
  p.side = side;
  p.radius = r;
  return p;
}

TEST(Balance, ThesisImpossibilityExampleWarnsAndBalancesAsFarAsPossible) {
  // 5.2.5: max 55, min 5, 1 left against 12 right.
  std::vector<Proxy> ps{sided(Side::left, 55)};
  for (int i = 0; i < 12; ++i) ps.push_back(sided(Side::right, 30));
  Warnings warnings;
  const Totals t = balance_proxies(ps, Balance::radius, 5, 0, {}, warnings);
  EXPECT_FALSE(t.balanced);
  EXPECT_DOUBLE_EQ(t.before_left, 55.0);
  EXPECT_DOUBLE_EQ(t.before_right, 360.0);
  EXPECT_DOUBLE_EQ(t.left, 55.0);
  EXPECT_DOUBLE_EQ(t.right, 60.0);  // every right proxy at the minimum
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].code, "balance-partial");
  EXPECT_NE(warnings[0].message.find("cannot be fully balanced (balanced as much as possible)"),
            std::string::npos);
  EXPECT_NE(warnings[0].message.find("left 55"), std::string::npos);
  EXPECT_NE(warnings[0].message.find("right 60"), std::string::npos);
}

TEST(Balance, ByRadiusShrinksTheHeavierSideInTurnAndFinishesExactly) {
  std::vector<Proxy> ps{sided(Side::left, 10), sided(Side::left, 10), sided(Side::right, 16),
                        sided(Side::right, 12)};
  Warnings warnings;
  const Totals t = balance_proxies(ps, Balance::radius, 5, 0, {}, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_TRUE(t.balanced);
  EXPECT_DOUBLE_EQ(t.left, 20.0);
  EXPECT_DOUBLE_EQ(t.right, 20.0);
  // In turn, one unit each: 16,12 -> 15,11 -> 14,10 -> 13,9 -> 12,8 (= 20).
  EXPECT_DOUBLE_EQ(ps[2].radius, 12.0);
  EXPECT_DOUBLE_EQ(ps[3].radius, 8.0);
}

// Ink balance: a proxy weighs ink * r^2 of the motif its radius maps to.
TEST(Balance, ByInkWeighsTheMotifEachRadiusMapsTo) {
  // Motif 0 (radius 2-10) covers 1 per r^2, motif 1 (10-40) covers 0.5 per r^2.
  const std::vector<MotifRange> ranges{{.min = 2, .max = 10, .enabled = true, .ink = 1.0},
                                       {.min = 10, .max = 40, .enabled = true, .ink = 0.5}};
  // Left: one of 20 (motif 1: 0.5 * 400 = 200); right: two of 12 (motif 1: 72 each, 144).
  // Left is heavier: 20 -> 19 (180.5) -> 18 (162) -> 17 (144.5) -> 16 would be 128 < 144, so
  // it takes sqrt(144 / 0.5) = 16.97, within motif 1's range.
  std::vector<Proxy> ps{sided(Side::left, 20), sided(Side::right, 12), sided(Side::right, 12)};
  Warnings warnings;
  const Totals t = balance_proxies(ps, Balance::ink, 2, 0, {}, warnings, ranges);
  EXPECT_TRUE(warnings.empty()) << warnings[0].message;
  EXPECT_TRUE(t.balanced);
  EXPECT_DOUBLE_EQ(t.before_left, 200.0);
  EXPECT_DOUBLE_EQ(t.before_right, 144.0);
  EXPECT_NEAR(ps[0].radius, std::sqrt(288.0), 1e-12);
  EXPECT_NEAR(t.left, 144.0, 1e-9);
  EXPECT_NEAR(t.right, 144.0, 1e-9);
}

TEST(Balance, ByInkCrossesIntoADenserMotifAndStillFinishesExactly) {
  // Motif 0 (2-10) is dense (ink 2), motif 1 (10-40) sparse (ink 0.5). Left: one of 11
  // (motif 1: 60.5). Right: A of 11 (60.5) and B of 3 (motif 0: 18), 78.5 in all.
  // Right shrinks in turn: A 11 -> 10 changes motif and gains weight (200), B 3 -> 2 (8);
  // then A alone: 9 (162), 8 (128), 7 (98), 6 (72), and 5 would weigh 50, below what is
  // left (60.5 - 8 = 52.5): A takes sqrt(52.5 / 2), still motif 0.
  const std::vector<MotifRange> ranges{{.min = 2, .max = 10, .enabled = true, .ink = 2.0},
                                       {.min = 10, .max = 40, .enabled = true, .ink = 0.5}};
  std::vector<Proxy> ps{sided(Side::left, 11), sided(Side::right, 11), sided(Side::right, 3)};
  Warnings warnings;
  const Totals t = balance_proxies(ps, Balance::ink, 2, 0, {}, warnings, ranges);
  EXPECT_TRUE(warnings.empty());
  EXPECT_TRUE(t.balanced);
  EXPECT_DOUBLE_EQ(t.before_right, 78.5);
  EXPECT_DOUBLE_EQ(ps[0].radius, 11.0);
  EXPECT_NEAR(ps[1].radius, std::sqrt(26.25), 1e-12);
  EXPECT_DOUBLE_EQ(ps[2].radius, 2.0);
  EXPECT_NEAR(t.right, 60.5, 1e-9);
  EXPECT_NEAR(t.left, 60.5, 1e-12);
}

TEST(Balance, ByInkFindsTheSparserMotifPastABoundary) {
  // Motif 0 (5-10) dense, motif 1 (10-40) sparse: just past 10 a proxy weighs less than at
  // the minimum. Left r = 40 (160) against right 12: shrinking left to sqrt(120) (motif 1)
  // balances exactly; stepping through 10 (motif 0, 100) must not hide that.
  const std::vector<MotifRange> ranges{{.min = 5, .max = 10, .enabled = true, .ink = 1.0},
                                       {.min = 10, .max = 40, .enabled = true, .ink = 0.1}};
  std::vector<Proxy> ps{sided(Side::left, 40), sided(Side::right, std::sqrt(120.0))};
  Warnings warnings;
  const Totals t = balance_proxies(ps, Balance::ink, 5, 0, {}, warnings, ranges);
  EXPECT_TRUE(warnings.empty()) << warnings[0].message;
  EXPECT_TRUE(t.balanced);
  EXPECT_NEAR(ps[0].radius, std::sqrt(120.0), 1e-9);
  EXPECT_NEAR(t.left, 12.0, 1e-9);
  // When even the lightest radii are too heavy, each proxy takes its lightest radius (just
  // past 10, weighing 10), not the minimum (25).
  std::vector<Proxy> qs{sided(Side::left, 40), sided(Side::left, 30),
                        sided(Side::right, std::sqrt(120.0))};
  warnings.clear();
  const Totals u = balance_proxies(qs, Balance::ink, 5, 0, {}, warnings, ranges);
  EXPECT_FALSE(u.balanced);
  for (int i : {0, 1}) {
    EXPECT_GT(qs[i].radius, 10.0);
    EXPECT_LT(qs[i].radius, 10.0 + 1e-9);
  }
  EXPECT_NEAR(u.left, 20.0, 1e-6);
  ASSERT_EQ(warnings.size(), 1u);
}

TEST(Balance, ByInkImpossibleWarnsWithBothTotals) {
  // One small left proxy against many right ones that weigh more even at the minimum.
  const std::vector<MotifRange> ranges{{.min = 5, .max = 40, .enabled = true, .ink = 1.0}};
  std::vector<Proxy> ps{sided(Side::left, 5)};
  for (int i = 0; i < 4; ++i) ps.push_back(sided(Side::right, 20));
  Warnings warnings;
  const Totals t = balance_proxies(ps, Balance::ink, 5, 0, {}, warnings, ranges);
  EXPECT_FALSE(t.balanced);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(
      warnings[0].message.find("cannot be fully balanced (balanced as much as possible): left 25, "
                               "right 100 by ink"),
      std::string::npos)
      << warnings[0].message;
  for (std::size_t i = 1; i < ps.size(); ++i) EXPECT_DOUBLE_EQ(ps[i].radius, 5.0);
}

TEST(Balance, ByAreaGivesTheLastProxyTheExactRadius) {
  // left: one of 10 (area 100 pi); right: two of 8 (128 pi). Right shrinks 8 -> 7 (113 pi),
  // then the second would go to 7 (98 pi < 100 pi): it gets sqrt(100 - 49) instead.
  std::vector<Proxy> ps{sided(Side::left, 10), sided(Side::right, 8), sided(Side::right, 8)};
  Warnings warnings;
  const Totals t = balance_proxies(ps, Balance::area, 2, 0, {}, warnings);
  EXPECT_TRUE(t.balanced);
  EXPECT_NEAR(ps[1].radius, 7.0, 1e-12);
  EXPECT_NEAR(ps[2].radius, std::sqrt(51.0), 1e-12);
  EXPECT_NEAR(t.left, 100.0 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(t.right, t.left, 1e-9 * t.left);
}

TEST(Balance, ShrunkProxiesStayTangentAtTheirFeet) {
  LayoutInput in = line_scene();
  in.seeding.group_sizes = {1, 3};
  in.balance = Balance::radius;
  const Layout l = layout(in);
  ASSERT_TRUE(l.totals.balanced);
  EXPECT_NEAR(l.totals.left, l.totals.right, 1e-9 * l.totals.left);
  EXPECT_GT(l.totals.before_right, l.totals.right);
  for (const Proxy& p : l.proxies) {
    EXPECT_NEAR(distance(p.center, *p.foot), p.radius + 1.5, 1e-9);
    EXPECT_GE(p.radius, in.min_radius);
  }
}

TEST(Balance, ScatteredProxiesAreNotBalancedAndSaySo) {
  LayoutInput in = line_scene();
  in.seeding.mode = SeedingMode::scatter;
  in.balance = Balance::area;
  const Layout l = layout(in);
  ASSERT_FALSE(l.warnings.empty());
  EXPECT_NE(l.warnings[0].message.find("not balanced"), std::string::npos);
}

TEST(Mapping, SmartRangesCoverTheWholeSpanAndDisablingWidensTheNext) {
  const std::vector<MotifRange> motifs{{5, 12}, {12, 25, false}, {25, 40}};
  const auto r = effective_ranges(motifs, true, 5, 40);
  EXPECT_DOUBLE_EQ(r[0].min, 5);
  EXPECT_DOUBLE_EQ(r[0].max, 12);
  EXPECT_DOUBLE_EQ(r[2].min, 12);  // takes over the disabled motif's range
  EXPECT_DOUBLE_EQ(r[2].max, 40);
  std::vector<Proxy> ps{sided(Side::left, 5), sided(Side::left, 11.9), sided(Side::left, 18),
                        sided(Side::left, 40)};
  Warnings warnings;
  map_motifs(ps, motifs, true, 5, 40, warnings);
  EXPECT_EQ(ps[0].motif, 0u);
  EXPECT_EQ(ps[1].motif, 0u);
  EXPECT_EQ(ps[2].motif, 2u);
  EXPECT_EQ(ps[3].motif, 2u);
  EXPECT_TRUE(warnings.empty());
}

TEST(Mapping, WithoutSmartRangesTheLowestIndexWinsAndGapsAreCounted) {
  const std::vector<MotifRange> motifs{{5, 20}, {10, 30}, {35, 40}};
  std::vector<Proxy> ps{sided(Side::left, 15), sided(Side::left, 25), sided(Side::left, 32),
                        sided(Side::left, 33), sided(Side::left, 36)};
  Warnings warnings;
  map_motifs(ps, motifs, false, 5, 40, warnings);
  EXPECT_EQ(ps[0].motif, 0u);
  EXPECT_EQ(ps[1].motif, 1u);
  EXPECT_FALSE(ps[2].motif);
  EXPECT_FALSE(ps[3].motif);
  EXPECT_EQ(ps[4].motif, 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].code, "motif-unmapped");
  EXPECT_NE(warnings[0].message.find("2 proxies have no motif"), std::string::npos);
}

TEST(Mapping, ManyMotifsHaveNoCap) {
  std::vector<MotifRange> motifs;
  for (int i = 0; i < 40; ++i) motifs.push_back({1.0 + i, 2.0 + i});
  std::vector<Proxy> ps{sided(Side::left, 39.5)};
  Warnings warnings;
  map_motifs(ps, motifs, true, 1, 41, warnings);
  EXPECT_EQ(ps[0].motif, 38u);
}

TEST(Scatter, SeedsThatLandOnTheCurveAreDrawnAgain) {
  // A stroke 700 wide covers 7/8 of the canvas: without the thesis's fifty re-draws most
  // seeds would be lost; with them nearly every seed finds the free strip.
  LayoutInput in;
  in.curves.push_back({.shape = {.points = {{-100, 400}, {900, 400}}}, .half_width = 350});
  in.seeding.mode = SeedingMode::scatter;
  in.seeding.scatter_count = 200;
  in.min_radius = 0.5;
  in.max_radius = 2;
  const Layout l = layout(in);
  EXPECT_GT(l.proxies.size(), 150u);
  for (const Proxy& p : l.proxies) EXPECT_TRUE(p.center.y < 50.0 || p.center.y > 750.0);
}

TEST(Layout, SameInputAndSeedGiveABitIdenticalLayout) {
  for (SeedingMode mode :
       {SeedingMode::curve, SeedingMode::scatter, SeedingMode::blue_noise, SeedingMode::fill}) {
    LayoutInput in = line_scene();
    in.seeding.mode = mode;
    in.seeding.scatter_count = 300;
    in.orient = false;
    in.seed = 42;
    const Layout a = layout(in), b = layout(in);
    ASSERT_EQ(a.proxies.size(), b.proxies.size());
    ASSERT_FALSE(a.proxies.empty());
    for (std::size_t i = 0; i < a.proxies.size(); ++i) {
      const Proxy &p = a.proxies[i], &q = b.proxies[i];
      EXPECT_EQ(std::memcmp(&p.center, &q.center, sizeof p.center), 0);
      EXPECT_EQ(std::memcmp(&p.radius, &q.radius, sizeof p.radius), 0);
      EXPECT_EQ(std::memcmp(&p.angle, &q.angle, sizeof p.angle), 0);
      EXPECT_EQ(p.flip, q.flip);
    }
    in.seed = 43;
    const Layout c = layout(in);
    if (mode != SeedingMode::curve && mode != SeedingMode::fill) {
      EXPECT_NE(c.proxies[0].center, a.proxies[0].center) << "the seed is used";
    }
    EXPECT_NE(c.proxies[0].angle, a.proxies[0].angle);
  }
}

TEST(Layout, NotOrientedElementsGetRandomAnglesAndFlips) {
  LayoutInput in = line_scene();
  in.orient = false;
  const Layout l = layout(in);
  int flips = 0;
  for (const Proxy& p : l.proxies) {
    EXPECT_GE(p.angle, 0.0);
    EXPECT_LT(p.angle, 360.0);
    flips += p.flip;
  }
  EXPECT_GT(flips, 0);
  EXPECT_LT(flips, static_cast<int>(l.proxies.size()));
}

TEST(Fill, PlacesTheLargestCirclesFirstUntilNoneOfTheMinimumFits) {
  LayoutInput in;
  in.width = in.height = 300;
  in.min_radius = 3;
  in.max_radius = 30;
  in.seeding.mode = SeedingMode::fill;  // no count given: fill the canvas (not scatter's 50)
  const Layout l = layout(in);
  ASSERT_GT(l.proxies.size(), 50u);
  // Largest first, up to what refining between lattice points (half the minimum radius
  // apart) can add.
  const double lattice = in.min_radius / 2.0;
  for (std::size_t i = 1; i < l.proxies.size(); ++i) {
    EXPECT_LE(l.proxies[i].radius, l.proxies[i - 1].radius + lattice * 0.7072) << i;
  }
  OccupancyGrid g(in.width, in.height, 10);
  for (const Proxy& p : l.proxies) g.add_circle(p.center, p.radius);
  double most = 0.0;
  for (double y = 0.25; y < 300; y += 0.5) {
    for (double x = 0.25; x < 300; x += 0.5) most = std::max(most, g.clearance({x, y}, 10));
  }
  EXPECT_LT(most, 3.0 + 0.05) << "a circle of the minimum radius still fits";
  in.seeding.scatter_count = 10;
  EXPECT_EQ(layout(in).proxies.size(), 10u);
}

}  // namespace
}  // namespace flourish
