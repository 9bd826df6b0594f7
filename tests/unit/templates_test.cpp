// Templates and symmetries: panels (LayoutInput::panel), mirrored halves, seamless bands and
// wallpaper tiles in every frieze and wallpaper group (LayoutInput::symmetry), tested as a
// person uses them: tiled 3 x 3, nothing overlaps across a tile's edge, the tiling is
// invariant under the group, and a fill leaves no room for another circle at the seams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <string>

#include "flourish/error.hpp"
#include "flourish/layout.hpp"
#include "flourish/scene.hpp"
#include "geometry_oracle.hpp"

namespace flourish {
namespace {

struct Disc {
  Vec2 c;
  double r;
};

// The message parse_scene gives for `text` (named s.json), or "no error".
std::string parse_error(const std::string& text) {
  try {
    parse_scene(text, "s.json");
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

// A fill of a w x h canvas with radii lo to hi, no symmetry yet.
LayoutInput fill_input(double w, double h, double lo, double hi) {
  LayoutInput in;
  in.width = w;
  in.height = h;
  in.min_radius = lo;
  in.max_radius = hi;
  in.seeding.mode = SeedingMode::fill;
  return in;
}

// The first pair of discs that overlap by more than `tol`, as "i j", or "".
std::string first_overlap(std::vector<Disc> d, double gap, double tol) {
  std::sort(d.begin(), d.end(), [](const Disc& a, const Disc& b) { return a.c.x < b.c.x; });
  double rmax = 0.0;
  for (const Disc& x : d) rmax = std::max(rmax, x.r);
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = i + 1; j < d.size() && d[j].c.x - d[i].c.x < d[i].r + rmax + gap; ++j) {
      const double dist = std::hypot(d[j].c.x - d[i].c.x, d[j].c.y - d[i].c.y);
      if (dist < d[i].r + d[j].r + gap - tol) {
        return "(" + std::to_string(d[i].c.x) + ", " + std::to_string(d[i].c.y) + ") r " +
               std::to_string(d[i].r) + " and (" + std::to_string(d[j].c.x) + ", " +
               std::to_string(d[j].c.y) + ") r " + std::to_string(d[j].r);
      }
    }
  }
  return "";
}

// The layout's discs tiled nx x ny times, the tile at (i, j) shifted by (i W, j H): each
// tile's own, those whose centres lie on it (the others are its neighbours' elements
// reaching across its edge, given so that one tile drawn alone shows them).
std::vector<Disc> tiled(const Layout& l, const LayoutInput& in, int nx, int ny) {
  const bool plane = in.symmetry.repeat == Repeat::plane;
  std::vector<Disc> out;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      for (const Proxy& p : l.proxies) {
        if (p.center.x < 0 || p.center.x >= in.width) continue;
        if (plane && (p.center.y < 0 || p.center.y >= in.height)) continue;
        out.push_back({p.center + Vec2{i * in.width, j * in.height}, p.radius});
      }
    }
  }
  return out;
}

// A key for a disc's centre modulo the tile, to find images.
std::pair<long long, long long> key(Vec2 p, const LayoutInput& in, bool wrap_y) {
  double x = std::fmod(p.x, in.width);
  if (x < 0) x += in.width;
  double y = p.y;
  if (wrap_y) {
    y = std::fmod(y, in.height);
    if (y < 0) y += in.height;
  }
  auto q = [](double v) { return static_cast<long long>(std::llround(v * 1e3)); };
  // Near the period's end, a coordinate may round to either side.
  if (q(x) == q(in.width)) x = 0.0;
  if (wrap_y && q(y) == q(in.height)) y = 0.0;
  return {q(x), q(y)};
}

// The maps of each group, written out here from the International Tables (not from the
// library): x -> sx x + tx W, y -> sy y + ty H (a band's y flips are about its middle line).
struct Op {
  int sx, sy;
  double tx, ty;
};
const std::map<std::string, std::vector<Op>>& frieze_ops() {
  static const std::map<std::string, std::vector<Op>> m = {
      {"p1", {}},
      {"p11g", {{1, -1, 0.5, 1}}},
      {"p1m1", {{-1, 1, 0, 0}}},
      {"p2", {{-1, -1, 0, 1}}},
      {"p2mg", {{-1, -1, 0, 1}, {-1, 1, 0.5, 0}, {1, -1, 0.5, 1}}},
      {"p11m", {{1, -1, 0, 1}}},
      {"p2mm", {{-1, 1, 0, 0}, {1, -1, 0, 1}, {-1, -1, 0, 1}}}};
  return m;
}
const std::map<std::string, std::vector<Op>>& wallpaper_ops() {
  static const std::map<std::string, std::vector<Op>> m = {
      {"p1", {}},
      {"p2", {{-1, -1, 0, 0}}},
      {"pm", {{-1, 1, 0, 0}}},
      {"pg", {{-1, 1, 0, 0.5}}},
      {"cm", {{-1, 1, 0, 0}, {1, 1, 0.5, 0.5}}},
      {"pmm", {{-1, 1, 0, 0}, {1, -1, 0, 0}, {-1, -1, 0, 0}}},
      {"pmg", {{-1, -1, 0, 0}, {-1, 1, 0.5, 0}, {1, -1, 0.5, 0}}},
      {"pgg", {{-1, -1, 0, 0}, {-1, 1, 0.5, 0.5}, {1, -1, 0.5, 0.5}}},
      {"cmm", {{-1, 1, 0, 0}, {1, -1, 0, 0}, {1, 1, 0.5, 0.5}}}};
  return m;
}

LayoutInput tile_input(Repeat repeat, const std::string& group, SeedingMode mode) {
  LayoutInput in;
  in.width = repeat == Repeat::band ? 420 : 260;
  in.height = repeat == Repeat::band ? 130 : 220;
  in.min_radius = 4;
  in.max_radius = 18;
  in.seeding.mode = mode;
  in.seeding.gap = 1.0;
  in.symmetry.repeat = repeat;
  in.symmetry.group = *symmetry_group_named(group);
  in.seed = 7;
  if (mode == SeedingMode::curve) {
    // A wave from past the left edge to past the right: periodic, as a band's curve is drawn.
    LayoutCurve c;
    for (double x = -in.width / 4; x <= in.width * 1.25 + 1e-9; x += in.width / 8) {
      c.shape.points.push_back(
          {x, in.height * 0.42 + 0.16 * in.height * std::sin(2 * std::numbers::pi * x / in.width)});
    }
    c.half_width = 1.5;
    in.curves.push_back(c);
    in.seeding.sample_distance = 6;
  }
  if (mode == SeedingMode::blue_noise) in.seeding.scatter_count = 300;
  return in;
}

void expect_seamless(const LayoutInput& in, const std::string& group, bool fill) {
  SCOPED_TRACE(group);
  const Layout l = layout(in);
  ASSERT_GT(l.proxies.size(), 10u);
  const bool plane = in.symmetry.repeat == Repeat::plane;
  const double W = in.width, H = in.height;
  const double tol = 1e-6 * in.width;
  // Nothing overlaps within a tile or across its edges, tiled 3 x 3.
  const std::vector<Disc> discs = tiled(l, in, 3, plane ? 3 : 1);
  EXPECT_EQ(first_overlap(discs, in.seeding.gap, tol), "") << "overlap in the 3 x 3 tiling";
  // Exact centres, to find a proxy's shifted copies.
  std::map<std::pair<long long, long long>, const Proxy*> exact;
  auto round_key = [](Vec2 v) {
    return std::pair{std::llround(v.x * 1e6), std::llround(v.y * 1e6)};
  };
  for (const Proxy& p : l.proxies) exact[round_key(p.center)] = &p;
  for (const Proxy& p : l.proxies) {
    // Each proxy may show on the tile (its element reaches up to half its radius past it);
    // a band's stay between its top and bottom edges.
    EXPECT_LT(std::max({0.0, -p.center.x, p.center.x - in.width}), 1.5 * p.radius);
    // Its shifted copies that may show on the tile are given too, the same in all but place.
    for (int kx = -1; kx <= 1; ++kx) {
      for (int ky = plane ? -1 : 0; ky <= (plane ? 1 : 0); ++ky) {
        if (kx == 0 && ky == 0) continue;
        const Vec2 q = p.center + Vec2{kx * W, ky * H};
        const double dx = std::max({0.0, -q.x, q.x - W}), dy = std::max({0.0, -q.y, q.y - H});
        if (!(std::hypot(dx, dy) < 1.5 * p.radius - 1e-6)) continue;
        const auto it = exact.find(round_key(q));
        ASSERT_NE(it, exact.end()) << "no copy of (" << p.center.x << ", " << p.center.y
                                   << ") shifted by (" << kx << ", " << ky << ")";
        EXPECT_EQ(it->second->motif, p.motif);
        EXPECT_EQ(it->second->flip, p.flip);
        EXPECT_NEAR(std::remainder(it->second->angle - p.angle, 360.0), 0.0, 1e-9);
      }
    }
    if (!plane) {
      EXPECT_GE(p.center.y - p.radius, -tol);
      EXPECT_LE(p.center.y + p.radius, in.height + tol);
    }
  }
  // The tiling is invariant under every map of the group: each disc's image is a disc.
  std::map<std::pair<long long, long long>, const Proxy*> at;
  for (const Proxy& p : l.proxies) at[key(p.center, in, plane)] = &p;
  const auto& ops = plane ? wallpaper_ops().at(group) : frieze_ops().at(group);
  std::size_t checked = 0;
  for (const Proxy& p : l.proxies) {
    for (const Op& op : ops) {
      const Vec2 q{op.sx * p.center.x + op.tx * in.width, op.sy * p.center.y + op.ty * in.height};
      const auto it = at.find(key(q, in, plane));
      ASSERT_NE(it, at.end()) << "no image of (" << p.center.x << ", " << p.center.y << ")";
      const Proxy& o = *it->second;
      EXPECT_NEAR(o.radius, p.radius, 1e-9);
      EXPECT_EQ(o.motif, p.motif);
      // A mirror or glide flips the element and reverses its turn; a half turn adds 180.
      const bool mirrored = op.sx * op.sy < 0;
      EXPECT_EQ(o.flip, mirrored ? !p.flip : p.flip);
      const double want =
          mirrored ? (op.sx < 0 ? -p.angle : 180.0 - p.angle) : p.angle + (op.sx < 0 ? 180.0 : 0.0);
      EXPECT_NEAR(std::remainder(o.angle - want, 360.0), 0.0, 1e-9);
      ++checked;
    }
  }
  EXPECT_EQ(checked, ops.size() * l.proxies.size());
  if (!fill) return;
  // What the group leaves in place, from its maps composed with each other (modulo the
  // lattice): mirror lines and half-turn centres, which proxies keep off (a disc on one would
  // be its own image, its element drawn over its own mirror image).
  std::vector<Op> all{{1, 1, 0, 0}};
  for (std::size_t k = 0; k < all.size() && all.size() < 64; ++k) {
    for (const Op& b : ops) {
      const Op& a = all[k];
      Op c{a.sx * b.sx, a.sy * b.sy, a.sx * b.tx + a.tx, a.sy * b.ty + a.ty};
      c.tx -= std::floor(c.tx + 1e-9);
      if (plane) c.ty -= std::floor(c.ty + 1e-9);
      const bool known = std::any_of(all.begin(), all.end(), [&](const Op& o) {
        return o.sx == c.sx && o.sy == c.sy && std::abs(o.tx - c.tx) < 1e-9 &&
               std::abs(o.ty - c.ty) < 1e-9;
      });
      if (!known) all.push_back(c);
    }
  }
  const double need = in.min_radius + in.seeding.gap;
  auto off_the_fixed = [&](Vec2 p) {  // p on the tile; every fixed set at least `need` away
    auto near_multiple = [](double v, double base, double step, double d) {
      const double k = std::round((v - base) / step);
      return std::abs(v - (base + k * step)) < d;
    };
    for (const Op& o : all) {
      const bool rx = o.sx < 0 && o.sy > 0 && std::abs(o.ty) < 1e-9;
      const bool ry = o.sx > 0 && o.sy < 0 && std::abs(o.tx) < 1e-9;
      if (rx && near_multiple(p.x, o.tx * W / 2, W / 2, need)) return false;
      if (ry && near_multiple(p.y, o.ty * H / 2, plane ? H / 2 : H, need)) return false;
      if (o.sx < 0 && o.sy < 0) {
        for (int k = -2; k <= 4; ++k) {
          for (int m = -2; m <= 4; ++m) {
            const Vec2 c{(o.tx + k) * W / 2, (o.ty + m) * H / 2};
            if (!plane && m != 0 && o.ty + m != 1.0) continue;
            if (std::hypot(p.x - c.x, p.y - c.y) < need) return false;
          }
        }
      }
    }
    return true;
  };
  // A fill leaves no room for one more circle of the minimum size anywhere on the middle
  // tile, its edges included, but on what the group leaves in place.
  OccupancyGrid g(3 * W, plane ? 3 * H : H, 10);
  for (const Disc& d : discs) g.add_circle(d.c, d.r);
  double most = 0.0;
  Vec2 where{};
  const double y0 = plane ? H : 0.0;
  for (double y = y0 + 0.25; y < y0 + H; y += 0.5) {
    for (double x = W + 0.25; x < 2 * W; x += 0.5) {
      if (!off_the_fixed({x - W, y - y0})) continue;
      const double room = g.clearance({x, y}, 10);
      if (room > most) most = room, where = {x - W, y - y0};
    }
  }
  EXPECT_LT(most, in.min_radius + in.seeding.gap + 0.05)
      << "a circle of the minimum radius still fits at (" << where.x << ", " << where.y << ")";
}

TEST(Symmetry, EveryFriezeGroupTilesABandWithoutASeam) {
  for (const auto& [group, ops] : frieze_ops()) {
    expect_seamless(tile_input(Repeat::band, group, SeedingMode::fill), group, true);
    expect_seamless(tile_input(Repeat::band, group, SeedingMode::curve), group, false);
  }
}

TEST(Symmetry, EveryWallpaperGroupTilesThePlaneWithoutASeam) {
  for (const auto& [group, ops] : wallpaper_ops()) {
    expect_seamless(tile_input(Repeat::plane, group, SeedingMode::fill), group, true);
    expect_seamless(tile_input(Repeat::plane, group, SeedingMode::blue_noise), group, false);
  }
}

// A mirrored ornament: each element has its mirror image, flipped, its turn reversed.
TEST(Symmetry, MirrorMakesOneHalfTheImageOfTheOther) {
  for (const Mirror axis : {Mirror::vertical, Mirror::horizontal, Mirror::both}) {
    for (const SeedingMode mode : {SeedingMode::curve, SeedingMode::fill}) {
      SCOPED_TRACE(static_cast<int>(axis) * 10 + static_cast<int>(mode));
      LayoutInput in;
      in.width = 500;
      in.height = 300;
      in.min_radius = 5;
      in.max_radius = 30;
      in.seeding.mode = mode;
      in.seeding.sample_distance = 8;
      in.symmetry.mirror = axis;
      in.symmetry.center = Vec2{230, 160};  // off the middle: the far strips stay empty
      LayoutCurve c;
      c.shape.points = {{40, 250}, {150, 120}, {240, 200}, {330, 90}, {460, 60}};
      in.curves.push_back(c);
      in.focal.push_back({.center = {230, 160}, .radius = 20, .motif = 0});
      in.focal.push_back({.center = {120, 60}, .radius = 12, .motif = 0, .angle = 30});
      in.motifs.push_back({.min = 0, .max = 100});
      const Layout l = layout(in);
      ASSERT_GT(l.proxies.size(), 20u);
      std::vector<Disc> discs;
      for (const Proxy& p : l.proxies) discs.push_back({p.center, p.radius});
      EXPECT_EQ(first_overlap(discs, 0.0, 1e-6), "");
      const Vec2 m = *in.symmetry.center;
      std::vector<std::pair<int, int>> flips;
      if (axis != Mirror::horizontal) flips.push_back({-1, 1});
      if (axis != Mirror::vertical) flips.push_back({1, -1});
      if (axis == Mirror::both) flips.push_back({-1, -1});
      std::size_t centred = 0;
      for (const Proxy& p : l.proxies) {
        // Inside the canvas, with a mirror off its centre too.
        EXPECT_GE(p.center.x - p.radius, -1e-6);
        EXPECT_LE(p.center.x + p.radius, in.width + 1e-6);
        EXPECT_GE(p.center.y - p.radius, -1e-6);
        EXPECT_LE(p.center.y + p.radius, in.height + 1e-6);
        if (p.place == Place::focal && p.center == m) {
          ++centred;  // the centrepiece straddles every axis: it stands alone
          continue;
        }
        for (const auto& [sx, sy] : flips) {
          const Vec2 q{sx > 0 ? p.center.x : 2 * m.x - p.center.x,
                       sy > 0 ? p.center.y : 2 * m.y - p.center.y};
          const auto it = std::find_if(l.proxies.begin(), l.proxies.end(), [&](const Proxy& o) {
            return std::hypot(o.center.x - q.x, o.center.y - q.y) < 1e-6;
          });
          ASSERT_NE(it, l.proxies.end())
              << "no mirror image of (" << p.center.x << ", " << p.center.y << ")";
          EXPECT_NEAR(it->radius, p.radius, 1e-9);
          EXPECT_EQ(it->motif, p.motif);
          // A mirror flips the element and reverses its turn; a half turn adds 180 degrees.
          const bool mirrored = sx * sy < 0;
          // Mirrored, the curve's left is its image's right.
          if (p.side != Side::none) EXPECT_EQ(it->side == p.side, !mirrored);
          EXPECT_EQ(it->flip, mirrored ? !p.flip : p.flip);
          double want = mirrored ? (sx < 0 ? -p.angle : 180.0 - p.angle) : p.angle + 180.0;
          want = std::fmod(std::fmod(want, 360.0) + 360.0, 360.0);
          const double diff = std::remainder(it->angle - want, 360.0);
          EXPECT_NEAR(diff, 0.0, 1e-9) << p.angle << " -> " << it->angle;
        }
      }
      EXPECT_EQ(centred, 1u);
      EXPECT_TRUE(std::any_of(l.proxies.begin(), l.proxies.end(),
                              [](const Proxy& p) { return p.place == Place::image; }));
      EXPECT_EQ(l.symmetry.size(), flips.size());
    }
  }
}

// A fill with focal elements anywhere (a given-up candidate beside a spot once made its
// parabola's vertex NaN), mirrored or not, and a focal element across an axis off its centre:
// nothing grows over it or over its image.
TEST(Symmetry, FocalElementsAnywhereInAFill) {
  for (int k = 0; k < 40; ++k) {
    for (const bool mirrored : {false, true}) {
      LayoutInput in = fill_input(600, 400, 4, 20);
      if (mirrored) in.symmetry.mirror = Mirror::vertical;
      in.motifs.push_back({.min = 0, .max = 100});
      const Vec2 at{280.0 + 3.7 * k, 120.0 + 4.1 * k};
      in.focal.push_back({.center = at, .radius = 40, .motif = 0});
      const Layout l = layout(in);  // throws on a NaN centre
      for (const Proxy& p : l.proxies) {
        if (p.place == Place::focal) continue;
        for (const Vec2 f : {at, Vec2{600 - at.x, at.y}}) {
          if (!mirrored && f != at) continue;
          if (glm::length(p.center - f) < 1e-6) continue;  // the focal element's own image
          EXPECT_GE(glm::length(p.center - f), p.radius + 40 - 1e-6)
              << "over the focal element or its image at " << at.x;
        }
      }
    }
  }
}

// Artwork near a band's edge keeps the ornament off it on the tile, across the seam too.
TEST(Symmetry, ArtworkKeepsClearAcrossABandsSeam) {
  LayoutInput in = fill_input(400, 120, 4, 16);
  in.symmetry.repeat = Repeat::band;
  CoverageMask mask;
  mask.width = 400;
  mask.height = 120;
  mask.cell = 1.0;
  mask.coverage.assign(400 * 120, 0);
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 30; ++x) mask.coverage[static_cast<std::size_t>(y) * 400 + x] = 255;
  }
  in.raster = mask;
  const Layout l = layout(in);
  ASSERT_GT(l.proxies.size(), 20u);
  for (const Proxy& p : l.proxies) {
    // The artwork is x in [0, 30] on every tile: its copies at [-400, -370] and [400, 430].
    for (const double x0 : {-400.0, 0.0, 400.0}) {
      const double dx = std::max({x0 - p.center.x, 0.0, p.center.x - (x0 + 30)});
      EXPECT_GE(dx, p.radius - 1.5) << p.center.x << ", " << p.center.y;  // a raster cell's slack
    }
  }
}

// A guide's settings may ask for a band or a mirror before the guide brings its page.
TEST(Symmetry, GuideSettingsWaitForTheGuidesPage) {
  const SceneReadOptions settings{.settings_only = true};
  EXPECT_NO_THROW(parse_scene(R"({"flourish": 1, "radius": {"min": 10, "max": 300},
      "template": {"kind": "band"}})",
                              "wide.settings.json", settings));
  EXPECT_NO_THROW(parse_scene(R"({"flourish": 1, "mirror": {"axis": "both",
      "center": [1000, 150]}})",
                              "wide.settings.json", settings));
}

// A no-draw region on one side keeps the other side's images out of it too.
TEST(Symmetry, NoDrawRegionsAndTheirImagesStayEmpty) {
  LayoutInput in = fill_input(400, 300, 4, 20);
  in.symmetry.mirror = Mirror::vertical;
  in.no_draw.push_back({{40, 40}, {140, 40}, {140, 140}, {40, 140}});
  const Layout l = layout(in);
  ASSERT_GT(l.proxies.size(), 50u);
  for (const Proxy& p : l.proxies) {
    for (const double x0 : {40.0, 260.0}) {  // the region, and its mirror image
      const double dx = std::max({x0 - p.center.x, 0.0, p.center.x - (x0 + 100)});
      const double dy = std::max({40 - p.center.y, 0.0, p.center.y - 140});
      EXPECT_GE(std::hypot(dx, dy), p.radius - 1e-6) << p.center.x << ", " << p.center.y;
    }
  }
}

// A panel: whatever the seeding, every element lies inside the closed curve, clear of its
// stroke, and a fill fills the inside (not the canvas).
TEST(Panel, EverythingGrowsInsideTheClosedCurve) {
  for (const SeedingMode mode :
       {SeedingMode::curve, SeedingMode::scatter, SeedingMode::blue_noise, SeedingMode::fill}) {
    for (const bool mirrored : {false, true}) {
      SCOPED_TRACE(static_cast<int>(mode) * 10 + mirrored);
      LayoutInput in;
      in.width = 500;
      in.height = 480;
      in.min_radius = 5;
      in.max_radius = 28;
      in.seeding.mode = mode;
      in.seeding.scatter_count = 400;
      if (mode == SeedingMode::fill) in.seeding.scatter_count.reset();
      LayoutCurve heart;  // an unsymmetric heart: the mirror keeps inside it and its image
      heart.shape.points = {{250, 150}, {310, 80},  {420, 70}, {470, 170}, {430, 290}, {330, 390},
                            {250, 450}, {170, 390}, {80, 300}, {60, 180},  {110, 90},  {200, 90}};
      heart.shape.closed = true;
      heart.half_width = 2;
      in.curves.push_back(heart);
      in.panel = 0;
      if (mirrored) in.symmetry.mirror = Mirror::vertical;
      const Layout l = layout(in);
      ASSERT_GT(l.proxies.size(), 15u);
      const std::vector<Vec2>& outline = l.sampled[0].polyline;
      std::vector<Vec2> reflected = outline;
      for (Vec2& v : reflected) v.x = in.width - v.x;
      double area = 0.0;
      for (const Proxy& p : l.proxies) {
        EXPECT_TRUE(testing::inside_even_odd(p.center, outline))
            << p.center.x << ", " << p.center.y;
        EXPECT_GE(testing::polyline_distance(p.center, outline),
                  p.radius + heart.half_width - 1e-6);
        if (mirrored) {
          EXPECT_TRUE(testing::inside_even_odd(p.center, reflected));
          EXPECT_GE(testing::polyline_distance(p.center, reflected),
                    p.radius + heart.half_width - 1e-6);
        }
        area += std::numbers::pi * p.radius * p.radius;
      }
      if (mode == SeedingMode::fill && !mirrored) {
        // A fill covers most of the heart (not a tenth of the canvas outside it).
        double inside = 0.0;
        for (std::size_t k = 0; k + 1 < outline.size(); ++k) {
          inside += outline[k].x * outline[k + 1].y - outline[k + 1].x * outline[k].y;
        }
        inside = std::abs(inside) / 2.0;
        EXPECT_GT(area, 0.6 * inside);
        EXPECT_LT(area, inside);
      }
    }
  }
}

// A border: a rectangle the margin inside the page, its corners showing a corner piece (the
// list's largest motif when none is named), its sides the ornament's run.
TEST(Border, RunsRoundThePageWithCornerPieces) {
  const std::string page = R"({"flourish": 1, "canvas": {"width": 297, "height": 210, "unit": "mm"},
      "radius": {"min": 1.2, "max": 10}, "style": "celtic", "seeding": {"group_sizes": "both"},
      "template": {"kind": "border", "margin": 20)";
  const Scene scene = parse_scene(page + "}}", "border.json");
  ASSERT_TRUE(scene.border);
  EXPECT_TRUE(scene.curves.empty());  // the rectangle is the template's, not written back
  EXPECT_EQ(parse_scene(scene_to_json(scene), "again.json"), scene);
  const std::vector<SceneCurve> curves = drawn_curves(scene);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].points, (std::vector<Vec2>{{20, 20}, {277, 20}, {277, 190}, {20, 190}}));
  EXPECT_TRUE(curves[0].closed);
  EXPECT_NEAR(curves[0].width, 0.6, 1e-9);  // 210 / 350
  const SceneLayout laid = lay_out_scene(scene, "border.json", ".");
  ASSERT_TRUE(laid.input.ends.corner);
  EXPECT_EQ(std::filesystem::path(laid.motifs.at(*laid.input.ends.corner).file).filename(),
            "rosette.svg");
  std::size_t corners = 0;
  for (const Proxy& p : laid.layout.proxies) {
    if (p.place != Place::corner) continue;
    ++corners;
    // On a corner's bisector: as far from the nearer side as from the nearer end.
    const double dx = std::min(std::abs(p.center.x - 20), std::abs(p.center.x - 277));
    const double dy = std::min(std::abs(p.center.y - 20), std::abs(p.center.y - 190));
    EXPECT_NEAR(dx, dy, 1e-6);
  }
  EXPECT_EQ(corners, 8u);  // inside and outside each of the four
  EXPECT_GT(laid.layout.proxies.size(), 100u);
  // A named corner motif wins; the margin must leave a page inside it.
  const Scene named = parse_scene(page + R"(}, "ends": {"corner": "ring"}})", "border.json");
  const SceneLayout ring = lay_out_scene(named, "border.json", ".");
  EXPECT_EQ(std::filesystem::path(ring.motifs.at(*ring.input.ends.corner).file).filename(),
            "ring.svg");
  try {
    parse_scene(R"({"flourish": 1, "canvas": {"width": 297, "height": 210},
        "template": {"kind": "border", "margin": 105}})",
                "b.json");
    ADD_FAILURE() << "a margin with no page inside it was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "b.json: /template/margin: expected a margin above 0 and under half the page's "
              "shorter side (105), got 105");
  }
}

// Branches: a tendril sprouts every so often on alternating sides, leaves at its angle,
// grows its length, curls its curl away from the parent, and the ornament grows along it.
TEST(Branches, SproutAlongEachCurveCurlAwayAndGrowOrnament) {
  const Scene scene = parse_scene(R"({"flourish": 1, "canvas": {"width": 1200, "height": 500},
      "curves": [{"points": [[100, 250], [1100, 250]], "width": 4}],
      "radius": {"min": 4, "max": 20}, "seeding": {"sample_distance": 8},
      "branches": {"every": 250, "length": 120, "angle": 40, "curl": 240}})",
                                  "b.json");
  EXPECT_EQ(parse_scene(scene_to_json(scene), "again.json"), scene);
  const std::vector<SceneCurve> curves = drawn_curves(scene);
  ASSERT_EQ(curves.size(), 1u + 4u);  // at 125, 375, 625, 875 of the 1000-unit line
  for (std::size_t k = 1; k < curves.size(); ++k) {
    SCOPED_TRACE(k);
    const std::vector<Vec2>& b = curves[k].points;
    EXPECT_NEAR(b.front().y, 250.0, 1e-9);  // on the parent
    EXPECT_NEAR(b.front().x, 100.0 + 125.0 + 250.0 * (k - 1), 1e-6);
    EXPECT_NEAR(curves[k].width, 2.4, 1e-12);
    const double side = k % 2 == 1 ? -1.0 : 1.0;  // the first on the left: up the page
    // Leaves at 40 degrees off the line's direction, towards its side.
    const Vec2 d = b[1] - b[0];
    EXPECT_NEAR(std::atan2(side * d.y, d.x) * 180.0 / std::numbers::pi, 40.0, 1.0);
    double length = 0.0, turned = 0.0;
    for (std::size_t i = 1; i < b.size(); ++i) length += glm::length(b[i] - b[i - 1]);
    for (std::size_t i = 2; i < b.size(); ++i) {
      const Vec2 u = b[i - 1] - b[i - 2], v = b[i] - b[i - 1];
      turned += std::atan2(u.x * v.y - u.y * v.x, glm::dot(u, v));
    }
    EXPECT_NEAR(length, 120.0, 1e-6);
    // Turning on towards its side, 240 degrees in all (the last half-step short of it).
    EXPECT_NEAR(side * turned * 180.0 / std::numbers::pi, 240.0 * (1 - 1.0 / 576), 15.0);
    for (const Vec2& v : b) EXPECT_GE(side * (v.y - 250.0), -1e-9);  // never back over the line
  }
  const SceneLayout laid = lay_out_scene(scene, "b.json", ".");
  std::size_t on_branches = 0;
  std::vector<Disc> discs;
  for (const Proxy& p : laid.layout.proxies) {
    on_branches += p.curve >= 1;
    discs.push_back({p.center, p.radius});
  }
  EXPECT_GT(on_branches, 20u);
  EXPECT_EQ(first_overlap(discs, 0.0, 1e-6), "");
  EXPECT_NE(
      parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "branches": {"length": 9}})")
          .find("s.json: /branches: say where branches start"),
      std::string::npos);
  EXPECT_NE(parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "branches": {"every": 50,
      "at": [0.5]}})")
                .find("/branches/at: give \"every\" or \"at\", not both"),
            std::string::npos);
  EXPECT_NE(
      parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "branches": {"at": [1.5]}})")
          .find("/branches/at/0"),
      std::string::npos);
}

TEST(Symmetry, OutOfRangeSymmetryIsRefusedByItsPointer) {
  auto problem = [](auto change) {
    LayoutInput in;
    in.seeding.mode = SeedingMode::fill;
    change(in);
    const auto p = check_layout_input(in);
    EXPECT_TRUE(p.has_value());
    EXPECT_THROW(layout(in), InputError);
    return p ? p->pointer + ": " + p->reason : std::string();
  };
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.repeat = Repeat::band;
              in.symmetry.group = SymmetryGroup::pmm;
            }),
            "/template/group: a band takes a frieze group (p1, p11g, p1m1, p2, p2mg, p11m, "
            "p2mm), got pmm");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.repeat = Repeat::plane;
              in.symmetry.group = SymmetryGroup::p2mg;
            }),
            "/template/group: a plane takes a wallpaper group (p1, p2, pm, pg, cm, pmm, pmg, "
            "pgg, cmm), got p2mg");
  EXPECT_EQ(problem([](LayoutInput& in) { in.symmetry.group = SymmetryGroup::p2; }),
            "/template/group: a symmetry group (p2) needs a band or a plane template");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.repeat = Repeat::band;
              in.width = 100;  // radius 5-40: a period under 160 lets a proxy meet its image
            }),
            "/canvas/width: a band repeats every canvas width: expected at least 4 \u00d7 "
            "(radius.max + gap) = 160, got 100");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.repeat = Repeat::plane;
              in.height = 150;
            }),
            "/canvas/height: a plane repeats every canvas height: expected at least 4 \u00d7 "
            "(radius.max + gap) = 160, got 150");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.repeat = Repeat::band;
              in.symmetry.mirror = Mirror::vertical;
            }).substr(0, 40),
            "/mirror: a band or a plane takes its mir");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.mirror = Mirror::both;
              in.symmetry.center = Vec2{900, 10};
            }),
            "/mirror/center: expected a point inside the canvas (0 to 800, 0 to 800, not on its "
            "edge), got [900, 10]");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.mirror = Mirror::vertical;
              in.symmetry.center = Vec2{0, 400};  // on the edge: no image would meet the canvas
            }).substr(0, 50),
            "/mirror/center: expected a point inside the canvas");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.symmetry.repeat = Repeat::band;
              in.motifs.push_back({.min = 0, .max = 100});
              in.focal.push_back({.center = {400, 400}, .radius = 250, .motif = 0});
            }),
            "/focal/0/radius: a repeating tile takes focal elements up to a quarter of its period "
            "(200), got 250");
  EXPECT_EQ(problem([](LayoutInput& in) { in.symmetry.repeat = static_cast<Repeat>(9); }),
            "/template: not a repeat, mirror or symmetry group");
  EXPECT_EQ(problem([](LayoutInput& in) {
              in.curves.push_back({});
              in.curves[0].shape.points = {{10, 10}, {200, 40}, {90, 300}};
              in.panel = 0;  // open
            }),
            "/template/curve: a panel is the inside of a closed curve: expected the index of one "
            "of the 1 curves that is closed, got 0");
  EXPECT_EQ(problem([](LayoutInput& in) { in.panel = 3; }).substr(0, 36),
            "/template/curve: a panel is the insi");
}

TEST(Symmetry, ScenesReadAndWriteTemplateAndMirror) {
  const Scene s = parse_scene(R"({"flourish": 1, "seeding": {"mode": "fill"},
      "template": {"kind": "band", "group": "p2mg"}})",
                              "band.json");
  EXPECT_EQ(s.symmetry.repeat, Repeat::band);
  EXPECT_EQ(s.symmetry.group, SymmetryGroup::p2mg);
  EXPECT_EQ(parse_scene(scene_to_json(s), "again.json"), s);
  const Scene m = parse_scene(R"({"flourish": 1, "seeding": {"mode": "fill"},
      "mirror": {"axis": "both", "center": [300, 420]}})",
                              "m.json");
  EXPECT_EQ(m.symmetry.mirror, Mirror::both);
  EXPECT_EQ(m.symmetry.center, Vec2(300, 420));
  EXPECT_EQ(parse_scene(scene_to_json(m), "again.json"), m);
  EXPECT_EQ(parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "template": {"kind": "band",
      "group": "pmm"}})"),
            "s.json: /template/group: a band takes a frieze group (p1, p11g, p1m1, p2, p2mg, "
            "p11m, p2mm), got pmm");
  EXPECT_NE(
      parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "template": {"kind": "tile"}})")
          .find("/template/kind"),
      std::string::npos);
  EXPECT_NE(
      parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "template": {"group": "p1"}})")
          .find("/template: missing key 'kind'"),
      std::string::npos)
      << parse_error(
             R"({"flourish": 1, "seeding": {"mode": "fill"}, "template": {"group": "p1"}})");
  const Scene panel = parse_scene(R"({"flourish": 1, "seeding": {"mode": "fill"},
      "curves": [{"points": [[10, 10], [300, 20], [200, 300]], "closed": true}],
      "template": {"kind": "panel"}})",
                                  "panel.json");
  EXPECT_EQ(panel.panel, std::optional<std::size_t>(0));
  EXPECT_EQ(parse_scene(scene_to_json(panel), "again.json"), panel);
  EXPECT_EQ(parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "template": {"kind": "band",
      "curve": 0}})"),
            "s.json: /template/curve: only a panel takes curve");
  EXPECT_NE(
      parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "mirror": {"axis": "left"}})")
          .find("/mirror/axis"),
      std::string::npos);
  EXPECT_NE(
      parse_error(R"({"flourish": 1, "seeding": {"mode": "fill"}, "mirror": {"axes": "both"}})")
          .find("unknown key 'axes'"),
      std::string::npos);
}

}  // namespace
}  // namespace flourish
