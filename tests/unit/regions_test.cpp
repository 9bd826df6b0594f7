// Density regions (thesis 7.3, "Area Alterations"; LayoutInput::regions, a scene's "regions"):
// inside a polygon the ornament takes its own sample distance, radii and motifs. Tested as a
// person relies on them: samples inside are spaced by the region's distance and outside by
// the scene's; every proxy in a region (by its foot, or its centre when scattered) is within
// the region's radii and shows one of its motifs, the last listed region winning an overlap;
// nothing overlaps in any seeding mode; balancing keeps each proxy within its own region's
// radii; a region allowing larger radii than the scene keeps a band seamless.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <set>
#include <string>

#include "flourish/error.hpp"
#include "flourish/layout.hpp"
#include "flourish/project.hpp"
#include "flourish/scene.hpp"

namespace flourish {
namespace {

// Even-odd point in polygon, written here rather than taken from the library.
bool inside(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      in = !in;
    }
  }
  return in;
}

// The region a point is in by the documented rule: the last listed that holds it, or -1.
int region_of(const LayoutInput& in, Vec2 p) {
  int found = -1;
  for (std::size_t k = 0; k < in.regions.size(); ++k) {
    if (inside(in.regions[k].polygon, p)) found = static_cast<int>(k);
  }
  return found;
}

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// The first pair of proxies that overlap (by more than a hair), as text, or "".
std::string first_overlap(const std::vector<Proxy>& ps, double gap) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const double d = glm::length(ps[i].center - ps[j].center);
      if (d < ps[i].radius + ps[j].radius + gap - 1e-6) {
        return std::to_string(i) + " and " + std::to_string(j) + " at distance " +
               std::to_string(d);
      }
    }
  }
  return "";
}

// A wavy curve across an 1000 x 400 canvas, four motifs (0 and 1 the scene's, 2 and 3 a
// region's own), radius 6 to 30, and two regions: a dense strip of small elements, and over
// part of it a second with the motifs of its own.
LayoutInput two_regions(SeedingMode mode) {
  LayoutInput in;
  in.width = 1000;
  in.height = 400;
  in.seeding.mode = mode;
  in.seeding.sample_distance = 12;
  in.min_radius = 6;
  in.max_radius = 30;
  in.curves = {{.shape = {.points = {{20, 200}, {250, 120}, {500, 260}, {750, 140}, {980, 200}}},
                .half_width = 1.5}};
  in.motifs = {{.min = 6, .max = 15, .ink = 0.5},
               {.min = 15, .max = 30, .ink = 0.3},
               {.min = 0, .max = 0, .enabled = false, .ink = 0.4},
               {.min = 0, .max = 0, .enabled = false, .ink = 0.6}};
  DensityRegion dense{.polygon = rect(300, 0, 700, 400),
                      .sample_distance = 3,
                      .min_radius = 2.0,
                      .max_radius = 8.0};
  DensityRegion own{.polygon = {{550, 0}, {900, 0}, {900, 400}, {620, 400}},
                    .min_radius = 10.0,
                    .max_radius = 45.0};
  own.motifs = in.motifs;
  own.motifs[0].enabled = own.motifs[1].enabled = false;
  own.motifs[2] = {.min = 10, .max = 20, .ink = 0.4};
  own.motifs[3] = {.min = 20, .max = 45, .ink = 0.6};
  in.regions = {dense, own};
  return in;
}

TEST(Regions, SamplesInARegionAreSpacedByItsDistance) {
  for (const bool interpolate : {false, true}) {
    SCOPED_TRACE(interpolate ? "interpolated" : "plain");
    LayoutInput in;
    in.width = 1000;
    in.height = 200;
    in.seeding.sample_distance = 10;
    in.seeding.interpolate = interpolate;
    in.curves = {{.shape = {.points = {{0, 100}, {1000, 100}}}}};
    in.regions = {{.polygon = rect(400, 0, 600, 200), .sample_distance = 2}};
    const std::vector<SampledCurve> sampled = sample_curves(in);
    ASSERT_EQ(sampled.size(), 1u);
    const SampledCurve& sc = sampled[0];
    std::size_t in_region = 0;
    // Each plain sample is followed by the next at the distance of the place it lies in
    // (interpolation halves it: the midpoints lie between).
    const std::size_t stride = interpolate ? 2 : 1;
    for (std::size_t i = 0; i + stride < sc.size(); i += stride) {
      const double want = region_of(in, sc.points[i]) == 0 ? 2.0 : 10.0;
      EXPECT_NEAR(sc.arc(i + stride) - sc.arc(i), want, 1e-6) << "sample " << i;
      EXPECT_NEAR(sc.points[i].x, sc.arc(i), 1e-3);  // a straight line: arc is x
      if (interpolate) EXPECT_NEAR(sc.arc(i + 1), 0.5 * (sc.arc(i) + sc.arc(i + 2)), 1e-9);
      in_region += region_of(in, sc.points[i]) == 0;
    }
    // 200 units at 2, 800 at 10: about 100 + 80 plain samples.
    EXPECT_NEAR(static_cast<double>(in_region), 100.0, 2.0);
    EXPECT_NEAR(static_cast<double>(sc.size() / stride), 180.0, 3.0);
    EXPECT_GE(sc.arc(sc.size() - 1), 990.0);
  }
}

TEST(Regions, ProxiesTakeTheRadiiAndMotifsOfTheirRegion) {
  for (const SeedingMode mode :
       {SeedingMode::curve, SeedingMode::scatter, SeedingMode::blue_noise, SeedingMode::fill}) {
    SCOPED_TRACE(static_cast<int>(mode));
    LayoutInput in = two_regions(mode);
    if (mode != SeedingMode::curve) in.seeding.scatter_count = 3000;
    const Layout l = layout(in);
    ASSERT_GT(l.proxies.size(), 40u);
    std::array<int, 3> count{};
    for (const Proxy& p : l.proxies) {
      const Vec2 where = p.foot ? *p.foot : p.center;
      const int want = region_of(in, where);
      ASSERT_EQ(p.region, want) << "at " << where.x << ", " << where.y;
      ++count[static_cast<std::size_t>(want + 1)];
      const double lo = want < 0 ? in.min_radius : *in.regions[want].min_radius;
      const double hi = want < 0 ? in.max_radius : *in.regions[want].max_radius;
      EXPECT_GE(p.radius, lo - 1e-9);
      EXPECT_LE(p.radius, hi + 1e-9);
      // Along the curve each touches it at its foot, whatever its region's size.
      if (mode == SeedingMode::curve) {
        EXPECT_TRUE(p.tangent);
        EXPECT_NEAR(glm::length(p.center - *p.foot), p.radius + 1.5, 1e-6);
      }
      ASSERT_TRUE(p.motif.has_value());
      // The second region maps by its own list only; the rest by the scene's.
      if (want == 1) {
        EXPECT_TRUE(*p.motif == 2 || *p.motif == 3) << *p.motif;
        EXPECT_EQ(*p.motif, p.radius <= 20 ? 2u : 3u);
      } else {
        EXPECT_TRUE(*p.motif == 0 || *p.motif == 1) << *p.motif;
      }
    }
    // Something grew in each; the dense strip holds more than its share.
    EXPECT_GT(count[0], 5);
    EXPECT_GT(count[1], 5);
    EXPECT_GT(count[2], 2);
    EXPECT_EQ(first_overlap(l.proxies, 0.0), "");
    EXPECT_TRUE(l.warnings.empty()) << l.warnings.front().message;
  }
}

// Along the curve the dense strip is denser: more proxies per unit of curve, and smaller.
TEST(Regions, ADenseRegionGrowsMoreSmallerElements) {
  LayoutInput in = two_regions(SeedingMode::curve);
  in.regions.resize(1);
  const Layout dense = layout(in);
  in.regions.clear();
  const Layout plain = layout(in);
  auto in_strip = [&](const Layout& l) {
    std::size_t n = 0;
    for (const Proxy& p : l.proxies) n += p.foot && p.foot->x > 300 && p.foot->x < 700;
    return n;
  };
  EXPECT_GT(in_strip(dense), 3 * in_strip(plain));
  // Outside it the layout is the same as without the region, up to its edges' reach.
  std::size_t same = 0, far = 0;
  for (const Proxy& p : plain.proxies) {
    if (p.foot->x > 220) continue;
    ++far;
    for (const Proxy& q : dense.proxies) same += q.center == p.center && q.radius == p.radius;
  }
  EXPECT_EQ(same, far);
}

TEST(Regions, BalancingKeepsEachProxyWithinItsRegionsRadii) {
  LayoutInput in = two_regions(SeedingMode::curve);
  in.seeding.group_sizes = {2, 1};
  for (const Balance by : {Balance::radius, Balance::area, Balance::ink}) {
    SCOPED_TRACE(balance_name(by));
    in.balance = by;
    const Layout l = layout(in);
    // Unequal before, so that something shrank.
    EXPECT_GT(std::abs(l.totals.before_left - l.totals.before_right),
              0.03 * std::max(l.totals.before_left, l.totals.before_right));
    EXPECT_TRUE(l.totals.balanced);
    EXPECT_NEAR(l.totals.left, l.totals.right, 1e-6 * l.totals.left);
    for (const Proxy& p : l.proxies) {
      const double lo = p.region < 0 ? in.min_radius : *in.regions[p.region].min_radius;
      EXPECT_GE(p.radius, lo - 1e-9);
    }
    EXPECT_EQ(first_overlap(l.proxies, 0.0), "");
  }
}

// A region may allow larger elements than the scene: a band's period and its seam account
// for them.
TEST(Regions, ALargerRegionKeepsABandSeamless) {
  LayoutInput in;
  in.width = 600;
  in.height = 200;
  in.seeding.mode = SeedingMode::fill;
  in.min_radius = 4;
  in.max_radius = 10;
  in.symmetry.repeat = Repeat::band;
  // Across the seam: its right part near x = 600 sees the images of the left part.
  in.regions = {{.polygon = rect(480, 0, 600, 200), .min_radius = 15.0, .max_radius = 35.0}};
  const Layout l = layout(in);
  std::vector<Proxy> tiled;
  for (int t = 0; t < 3; ++t) {
    for (const Proxy& p : l.proxies) {
      if (p.center.x < 0 || p.center.x >= in.width) continue;
      Proxy q = p;
      q.center.x += t * in.width;
      tiled.push_back(q);
    }
  }
  EXPECT_EQ(first_overlap(tiled, 0.0), "");
  std::size_t large = 0;
  for (const Proxy& p : l.proxies) large += p.radius > 14;
  EXPECT_GT(large, 3u);
  // A period too short for the region's largest is refused, though the scene's would fit.
  in.width = 100;
  in.regions[0].polygon = rect(50, 0, 100, 200);
  ASSERT_TRUE(check_layout_input(in).has_value());
  EXPECT_EQ(check_layout_input(in)->pointer, "/canvas/width");
}

// A corner's tiles take the radii of the region their foot, the corner's apex, lies in, in
// every arrangement of a region round a corner.
TEST(Regions, ACornersTilesTakeTheirApexsRegion) {
  for (const auto& outline :
       {rect(54, 54, 66, 66), rect(32, 32, 88, 88), rect(40, 61, 80, 120), rect(61, 40, 120, 80)}) {
    LayoutInput in;
    in.width = 600;  // a loop of 64 samples, its first foot 15 before the corner
    in.height = 600;
    in.seeding.sample_distance = 30;
    in.min_radius = 5;
    in.max_radius = 40;
    in.curves = {{.shape = {.points = {{60, 60}, {540, 60}, {540, 540}, {60, 540}},
                            .tension = 0.0,
                            .closed = true}}};
    in.motifs = {{.min = 5, .max = 40}};
    in.ends.corner = 0;
    in.regions = {{.polygon = outline, .min_radius = 2.0, .max_radius = 6.0}};
    const Layout l = layout(in);
    std::size_t corners = 0;
    for (const Proxy& p : l.proxies) {
      const int want = region_of(in, *p.foot);
      EXPECT_EQ(p.region, want);
      const double lo = want < 0 ? 5.0 : 2.0, hi = want < 0 ? 40.0 : 6.0;
      EXPECT_GE(p.radius, lo - 1e-9) << p.foot->x << ", " << p.foot->y;
      EXPECT_LE(p.radius, hi + 1e-9) << p.foot->x << ", " << p.foot->y;
      corners += p.place == Place::corner;
    }
    EXPECT_GE(corners, 6u);
    EXPECT_EQ(first_overlap(l.proxies, 0.0), "");
  }
}

// Under a symmetry a region holds its images: a region on one side of a mirror acts on both
// (an element and its image share a size), and one over a band's edge on both sides of it.
TEST(Regions, ARegionHoldsItsImagesUnderASymmetry) {
  LayoutInput in;
  in.width = 900;
  in.height = 400;
  in.seeding.mode = SeedingMode::fill;
  in.min_radius = 8;
  in.max_radius = 30;
  in.symmetry.mirror = Mirror::vertical;
  in.regions = {{.polygon = rect(0, 0, 300, 400), .min_radius = 2.0, .max_radius = 6.0}};
  const Layout l = layout(in);
  std::size_t sides = 0, middle = 0;
  for (const Proxy& p : l.proxies) {
    const double x = p.center.x;
    if (x < 295 || x > 605) {
      EXPECT_EQ(p.region, 0) << x;
      EXPECT_LE(p.radius, 6.0 + 1e-9) << x;
      ++sides;
    } else if (x > 305 && x < 595) {
      EXPECT_EQ(p.region, -1) << x;
      EXPECT_GE(p.radius, 8.0 - 1e-9) << x;
      ++middle;
    }
  }
  EXPECT_GT(sides, 200u);
  EXPECT_GT(middle, 20u);
  EXPECT_EQ(first_overlap(l.proxies, 0.0), "");

  // A band: the curve runs on past the right edge, where it grows at its image on the
  // canvas's left, in the region there; its samples are spaced as the region says.
  LayoutInput band;
  band.width = 1200;
  band.height = 300;
  band.min_radius = 3;
  band.max_radius = 20;
  band.seeding.sample_distance = 30;
  band.symmetry.repeat = Repeat::band;
  band.curves = {{.shape = {.points = {{100, 150}, {1300, 150}}}}};
  band.regions = {{.polygon = rect(0, 0, 400, 300), .sample_distance = 3, .max_radius = 6.0}};
  const std::vector<SampledCurve> sampled = sample_curves(band);
  std::size_t past = 0;
  for (std::size_t i = 0; i + 1 < sampled[0].size(); ++i) {
    const double x = sampled[0].points[i].x;
    if (x > 1205 && x < 1290) {
      EXPECT_NEAR(sampled[0].arc(i + 1) - sampled[0].arc(i), 3.0, 1e-6) << x;
      ++past;
    }
  }
  EXPECT_GT(past, 20u);
  const Layout bl = layout(band);
  std::size_t wrapped = 0;
  for (const Proxy& p : bl.proxies) {
    if (p.place == Place::image || !p.foot) continue;
    EXPECT_GE(p.foot->x, 0.0);
    EXPECT_LT(p.foot->x, 1200.0);
    if (p.foot->x < 95) {
      EXPECT_EQ(p.region, 0);
      EXPECT_LE(p.radius, 6.0 + 1e-9);
      ++wrapped;
    }
  }
  EXPECT_GT(wrapped, 10u);
}

// The scene form: read, written back, resolved into the layout's list, and refused by pointer.
TEST(Regions, AScenesRegionsBringTheirStyleOrList) {
  const std::string text = R"({
    "flourish": 1,
    "canvas": {"width": 900, "height": 300},
    "curves": [{"points": [[20, 150], [300, 100], [600, 200], [880, 150]]}],
    "radius": {"min": 5, "max": 30},
    "style": "floral",
    "regions": [
      {"polygon": [[0, 0], [300, 0], [300, 300], [0, 300]], "sample_distance": 4,
       "radius": {"max": 10}},
      {"polygon": [[600, 0], [900, 0], [900, 300], [600, 300]], "style": "celtic",
       "radius": {"min": 8, "max": 40}},
      {"polygon": [[300, 0], [450, 0], [450, 300]],
       "motifs": [{"file": "floral/leaf.svg", "min": 5, "max": 30}]}
    ]
  })";
  const Scene scene = parse_scene(text, "r.json");
  ASSERT_EQ(scene.regions.size(), 3u);
  EXPECT_EQ(scene.regions[0].sample_distance, 4.0);
  EXPECT_FALSE(scene.regions[0].min_radius.has_value());
  EXPECT_EQ(scene.regions[0].max_radius, 10.0);
  EXPECT_EQ(scene.regions[1].style, "celtic");
  EXPECT_EQ(parse_scene(scene_to_json(scene), "again.json"), scene);

  const SceneLayout r = lay_out_scene(scene, "r.json", FLOURISH_SOURCE_DIR "/examples");
  const Style floral = load_builtin_style("floral", "test", "");
  const Style celtic = load_builtin_style("celtic", "test", "");
  // The scene's list, then the celtic region's (scaled onto 8 to 40), then the leaf.
  ASSERT_EQ(r.motifs.size(), floral.motifs.size() + celtic.motifs.size() + 1);
  const std::size_t celtic_at = floral.motifs.size();
  EXPECT_EQ(r.motifs[celtic_at].file, celtic.motifs[0].file);
  EXPECT_EQ(r.motifs.back().file, "floral/leaf.svg");
  EXPECT_EQ(r.motif_origins.back().pointer, "/regions/2/motifs/0");
  EXPECT_EQ(r.motif_origins.size(), r.motifs.size());
  double lo = 1e9, hi = 0;
  for (std::size_t i = celtic_at; i + 1 < r.motifs.size(); ++i) {
    lo = std::min(lo, r.motifs[i].min);
    hi = std::max(hi, r.motifs[i].max);
  }
  EXPECT_DOUBLE_EQ(lo, 8.0);
  EXPECT_DOUBLE_EQ(hi, 40.0);
  // Only the scene's motifs are chosen outside the regions with lists of their own.
  std::set<std::size_t> shown[4];
  for (const Proxy& p : r.layout.proxies) {
    ASSERT_TRUE(p.motif.has_value());
    shown[p.region + 1].insert(*p.motif);
  }
  for (int k : {0, 1}) {
    ASSERT_FALSE(shown[k].empty());
    EXPECT_LT(*shown[k].rbegin(), celtic_at) << "region " << k - 1;
  }
  ASSERT_FALSE(shown[2].empty());
  EXPECT_GE(*shown[2].begin(), celtic_at);
  EXPECT_LT(*shown[2].rbegin(), r.motifs.size() - 1);
  ASSERT_FALSE(shown[3].empty());
  EXPECT_EQ(*shown[3].begin(), r.motifs.size() - 1);

  // Refused by pointer.
  auto error = [](const std::string& regions) {
    try {
      parse_scene(R"({"flourish": 1, "curves": [{"points": [[0, 0], [100, 100]]}], "regions": )" +
                      regions + "}",
                  "s.json");
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(R"([{"polygon": [[0, 0], [1, 1], [0, 1]], "density": 2}])"),
            "/regions/0/density");
  EXPECT_EQ(error(R"([{"sample_distance": 2}])"), "/regions/0");
  EXPECT_EQ(error(R"([{"polygon": [[0, 0], [1, 1], [0, 1]], "sample_distance": 0}])"),
            "/regions/0/sample_distance");
  EXPECT_EQ(error(R"([{"polygon": [[0, 0], [1, 1], [0, 1]], "radius": {"min": 50}}])"),
            "/regions/0/radius");
  EXPECT_EQ(error(R"([{"polygon": [[0, 0], [1, 1], [0, 1]], "motifs": []}])"), "/regions/0/motifs");
  EXPECT_EQ(error(R"([{"polygon": [[0, 0], [1, 1], [0, 1]], "style": "floral",
                       "motifs": [{"file": "a.svg", "min": 1, "max": 2}]}])"),
            "/regions/0");
  EXPECT_EQ(error(R"({"polygon": []})"), "/regions");
  // A style the library lacks, named where it is.
  Scene typo = scene;
  typo.regions[1].style = "celtik";
  try {
    (void)lay_out_scene(typo, "t.json", ".");
    ADD_FAILURE() << "laid out";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/regions/1/style");
    EXPECT_NE(std::string(e.what()).find("celtic"), std::string::npos) << e.what();
  }
}

// A guide drawn as in Inkscape: a layer labelled "regions" holds the outlines, named by id in
// the settings; a shape with a hole is one region without the hole; the regions are neither
// artwork nor obstacles.
TEST(Regions, AGuidesRegionsLayerGivesTheOutlines) {
  const std::filesystem::path dir = testing::TempDir() + "/regions-guide";
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const auto svg = write("guide.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"
      xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" viewBox="0 0 1000 400">
    <g inkscape:groupmode="layer" inkscape:label="curves">
      <path d="M 20 200 C 300 100 700 300 980 200" stroke="#000" stroke-width="3" fill="none"/>
    </g>
    <g inkscape:groupmode="layer" inkscape:label="Regions">
      <path id="ring" d="M 300 0 H 700 V 400 H 300 Z M 450 0 H 550 V 400 H 450 Z" fill="#ccc"/>
      <rect id="spare" x="900" y="0" width="100" height="100"/>
      <line id="flat" x1="0" y1="390" x2="100" y2="390" stroke="#000"/>
    </g>
  </svg>)");
  const auto settings = write("guide.json", R"({"flourish": 1, "radius": {"min": 5, "max": 30},
    "seeding": {"sample_distance": 12},
    "regions": [{"id": "ring", "sample_distance": 3, "radius": {"min": 2, "max": 6}}]})");
  const Project project = open_input(svg, {.settings = settings});
  EXPECT_EQ(project.artwork_items, 0u);  // the regions layer is not artwork
  ASSERT_EQ(project.scene.regions.size(), 1u);
  const SceneLayout r = lay_out_project(project, {});
  std::size_t ring = 0, hole = 0;
  for (const Proxy& p : r.layout.proxies) {
    const double x = p.foot->x;
    const bool in_ring = (x > 300 && x < 450) || (x > 550 && x < 700);
    if (x > 452 && x < 548) {
      EXPECT_EQ(p.region, -1) << x;
      ++hole;
    }
    if (in_ring && std::abs(x - 450) > 2 && std::abs(x - 550) > 2) {
      EXPECT_EQ(p.region, 0) << x;
      EXPECT_LE(p.radius, 6.0 + 1e-9);
      ++ring;
    }
  }
  EXPECT_GT(ring, 40u);
  EXPECT_GT(hole, 2u);
  const bool said = std::any_of(r.layout.warnings.begin(), r.layout.warnings.end(),
                                [](const Warning& w) { return w.code == "guide-region-unset"; });
  EXPECT_TRUE(said) << "the spare shape";
  const bool flat =
      std::any_of(project.warnings.begin(), project.warnings.end(), [](const Warning& w) {
        return w.code == "guide-element-skipped" &&
               w.message.find("encloses no area") != std::string::npos;
      });
  EXPECT_TRUE(flat) << "a line has no inside";
  // A name the drawing does not have is the settings' error, by pointer.
  const auto typo = write("typo.json", R"({"flourish": 1, "regions": [{"id": "rimg"}]})");
  try {
    (void)open_input(svg, {.settings = typo});
    ADD_FAILURE() << "opened";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), typo.string());
    EXPECT_EQ(e.where(), "/regions/0/id");
    EXPECT_NE(std::string(e.what()).find("ring, spare"), std::string::npos) << e.what();
  }
  // A shape anywhere named by --regions (the Inkscape effect's selected shapes) is one too,
  // whether the rest is chosen by the layers' names or by id; named twice, it is refused.
  const auto drawn = write("drawn.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"
      viewBox="0 0 1000 400">
    <path id="curve-vine" d="M 20 200 C 300 100 700 300 980 200" stroke="#000" fill="none"/>
    <g id="keep">
      <ellipse id="oval" cx="500" cy="200" rx="150" ry="150" fill="#eee"/>
    </g>
  </svg>)");
  const auto oval = write("oval.json", R"({"flourish": 1, "radius": {"min": 5, "max": 30},
    "regions": [{"id": "oval", "radius": {"min": 2, "max": 4}}]})");
  // (By id, the group holding it is named as what keeps clear: its own id decides.)
  for (const bool by_id : {false, true}) {
    svg::GuideSelection chosen{.regions = {"oval"}};
    if (by_id) chosen.curves = {"curve-vine"}, chosen.no_draw = {"keep"};
    const Project named = open_input(drawn, {.settings = oval, .selection = chosen});
    EXPECT_EQ(named.artwork_items, 0u) << by_id;  // not artwork, nor in the way
    const SceneLayout laid = lay_out_project(named, {});
    std::size_t in_oval = 0;
    for (const Proxy& p : laid.layout.proxies) {
      if (p.region != 0) continue;
      ++in_oval;
      EXPECT_LE(p.radius, 4.0 + 1e-9);
    }
    EXPECT_GT(in_oval, 10u) << by_id;
  }
  try {
    (void)open_input(drawn,
                     {.settings = oval, .selection = {.no_draw = {"oval"}, .regions = {"oval"}}});
    ADD_FAILURE() << "opened";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("choose one"), std::string::npos) << e.what();
  }

  // And without a guide, an id is no outline.
  try {
    (void)parse_scene(R"({"flourish": 1, "curves": [{"points": [[0, 0], [9, 9]]}],
        "regions": [{"id": "ring"}]})",
                      "s.json");
    ADD_FAILURE() << "parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/regions/0/id");
  }
}

}  // namespace
}  // namespace flourish
