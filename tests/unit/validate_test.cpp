// The one validator: scenes built in code with every out-of-range value of every key are
// refused with the JSON pointer of that key, as a scene file would be, and a LayoutInput
// given straight to the core is refused the same way: never a hang, an assert or a crash.
// (Every test here runs under ctest's time limit, so a hang fails it.)
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "flourish/error.hpp"
#include "flourish/layout.hpp"
#include "flourish/scene.hpp"

namespace flourish {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  const char* what;
  std::function<void(Scene&)> change;
  const char* pointer;
};

Scene fill_scene() {
  Scene s = default_scene();
  s.seeding.mode = SeedingMode::fill;
  return s;
}

MotifEntry motif() { return {.file = "floral/bud.svg", .min = 4, .max = 36}; }

std::vector<Vec2> square() { return {{100, 100}, {300, 100}, {300, 300}, {100, 300}}; }

std::vector<Case> cases() {
  return {
      {"canvas width 0", [](Scene& s) { s.canvas.width = 0; }, "/canvas/width"},
      {"canvas width negative", [](Scene& s) { s.canvas.width = -5; }, "/canvas/width"},
      {"canvas width NaN", [](Scene& s) { s.canvas.width = kNaN; }, "/canvas/width"},
      {"canvas width too large", [](Scene& s) { s.canvas.width = 1e6; }, "/canvas/width"},
      {"canvas height infinite", [](Scene& s) { s.canvas.height = kInf; }, "/canvas/height"},
      {"canvas dpi 0", [](Scene& s) { s.canvas.dpi = 0; }, "/canvas/dpi"},
      {"canvas dpi NaN", [](Scene& s) { s.canvas.dpi = kNaN; }, "/canvas/dpi"},
      {"canvas unit", [](Scene& s) { s.canvas.unit = static_cast<CanvasUnit>(9); }, "/canvas/unit"},
      {"background colour", [](Scene& s) { s.canvas.background = "red"; }, "/canvas/background"},
      {"one control point", [](Scene& s) { s.curves[0].points.resize(1); }, "/curves/0/points"},
      {"too many control points",
       [](Scene& s) {
         s.curves[0].points.clear();
         for (int i = 0; i < 10001; ++i) s.curves[0].points.push_back({i % 700 + 1.0, 1.0 + i % 3});
       },
       "/curves/0/points"},
      {"control point NaN", [](Scene& s) { s.curves[0].points[0].x = kNaN; },
       "/curves/0/points/0/0"},
      {"control point far away", [](Scene& s) { s.curves[0].points[3].y = 2e6; },
       "/curves/0/points/3/1"},
      {"all points the same",
       [](Scene& s) {
         s.curves[0].points.assign(5, Vec2{10, 10});
       },
       "/curves/0/points"},
      {"closed curve of two points",
       [](Scene& s) {
         s.curves[0].points = {{10, 10}, {50, 50}};
         s.curves[0].closed = true;
       },
       "/curves/0/points"},
      {"tension 2", [](Scene& s) { s.curves[0].tension = 2; }, "/curves/0/tension"},
      {"tension negative", [](Scene& s) { s.curves[0].tension = -0.1; }, "/curves/0/tension"},
      {"parameterization",
       [](Scene& s) { s.curves[0].parameterization = static_cast<Parameterization>(4); },
       "/curves/0/parameterization"},
      {"display", [](Scene& s) { s.curves[0].display = static_cast<CurveDisplay>(7); },
       "/curves/0/display"},
      {"stroke negative", [](Scene& s) { s.curves[0].width = -1; }, "/curves/0/width"},
      {"stroke too wide", [](Scene& s) { s.curves[0].width = 1e4; }, "/curves/0/width"},
      {"curve colour", [](Scene& s) { s.curves[0].color = "#12345"; }, "/curves/0/color"},
      {"outline width NaN", [](Scene& s) { s.curves[0].outline.width = kNaN; },
       "/curves/0/outline/width"},
      {"outline colour", [](Scene& s) { s.curves[0].outline.color = "#gg0000"; },
       "/curves/0/outline/color"},
      {"curves too long",
       [](Scene& s) {
         s.curves[0].points = {{0, 0}, {900000, 0}, {0, 1}, {900000, 1}};
         s.seeding.sample_distance = 100;
       },
       "/curves/0"},
      {"too many curves", [](Scene& s) { s.curves.assign(1001, s.curves[0]); }, "/curves"},
      {"curve seeding without curves", [](Scene& s) { s.curves.clear(); }, "/curves"},
      {"no-draw of two points",
       [](Scene& s) {
         s.no_draw = {{{1, 1}, {5, 5}}};
       },
       "/no_draw/0/polygon"},
      {"no-draw point NaN",
       [](Scene& s) {
         s.no_draw = {{{1, 1}, {kNaN, 5}, {9, 1}}};
       },
       "/no_draw/0/polygon/1/0"},
      {"too many no-draw regions",
       [](Scene& s) {
         s.no_draw.assign(1001, {{1, 1}, {5, 5}, {9, 1}});
       },
       "/no_draw"},
      {"seeding mode", [](Scene& s) { s.seeding.mode = static_cast<SeedingMode>(9); },
       "/seeding/mode"},
      {"sample distance 0", [](Scene& s) { s.seeding.sample_distance = 0; },
       "/seeding/sample_distance"},
      {"sample distance 101", [](Scene& s) { s.seeding.sample_distance = 101; },
       "/seeding/sample_distance"},
      {"sample distance NaN", [](Scene& s) { s.seeding.sample_distance = kNaN; },
       "/seeding/sample_distance"},
      {"group size negative",
       [](Scene& s) {
         s.seeding.group_sizes = {-1, 1};
       },
       "/seeding/group_sizes/0"},
      {"group size 101",
       [](Scene& s) {
         s.seeding.group_sizes = {1, 101};
       },
       "/seeding/group_sizes/1"},
      {"group sizes both 0",
       [](Scene& s) {
         s.seeding.group_sizes = {0, 0};
       },
       "/seeding/group_sizes"},
      {"gap negative", [](Scene& s) { s.seeding.gap = -1; }, "/seeding/gap"},
      {"gap beyond the diagonal", [](Scene& s) { s.seeding.gap = 5000; }, "/seeding/gap"},
      {"taper negative", [](Scene& s) { s.seeding.taper = -1; }, "/seeding/taper"},
      {"taper not a number", [](Scene& s) { s.seeding.taper = std::nan(""); }, "/seeding/taper"},
      {"taper beyond any curve", [](Scene& s) { s.seeding.taper = 2e6; }, "/seeding/taper"},
      {"scatter count 0", [](Scene& s) { s.seeding.scatter_count = 0; }, "/seeding/scatter_count"},
      {"scatter count 2 million", [](Scene& s) { s.seeding.scatter_count = 2000000; },
       "/seeding/scatter_count"},
      {"candidates 0", [](Scene& s) { s.seeding.candidates = 0; }, "/seeding/candidates"},
      {"candidates 1001", [](Scene& s) { s.seeding.candidates = 1001; }, "/seeding/candidates"},
      {"too many samples",
       [](Scene& s) {
         s.curves[0].points = {{0, 0}, {90000, 0}, {0, 10}, {90000, 10}};
         s.seeding.sample_distance = 1;
       },
       "/seeding/sample_distance"},
      {"blue-noise budget",
       [](Scene& s) {
         s.seeding.mode = SeedingMode::blue_noise;
         s.seeding.scatter_count = 1000000;
         s.seeding.candidates = 1000;
       },
       "/seeding/candidates"},
      // Fill with a minimum radius of 0 once looped for ever (its lattice step was 0).
      {"fill, radius min 0",
       [](Scene& s) {
         s = fill_scene();
         s.min_radius = 0;
       },
       "/radius/min"},
      {"radius min negative", [](Scene& s) { s.min_radius = -1; }, "/radius/min"},
      {"radius min NaN", [](Scene& s) { s.min_radius = kNaN; }, "/radius/min"},
      {"radius max beyond the diagonal", [](Scene& s) { s.max_radius = 1e9; }, "/radius/max"},
      {"radius max infinite", [](Scene& s) { s.max_radius = kInf; }, "/radius/max"},
      {"radius min above max", [](Scene& s) { s.min_radius = 50; }, "/radius"},
      {"balance", [](Scene& s) { s.balance = static_cast<Balance>(9); }, "/balance"},
      {"fit", [](Scene& s) { s.fit = static_cast<Fit>(5); }, "/elements/fit"},
      {"style reaching out", [](Scene& s) { s.style = "../../etc/passwd"; }, "/style"},
      {"style empty", [](Scene& s) { s.style = ""; }, "/style"},
      {"motif list empty", [](Scene& s) { s.motifs = std::vector<MotifEntry>{}; }, "/motifs/list"},
      {"too many motifs", [](Scene& s) { s.motifs = std::vector<MotifEntry>(1001, motif()); },
       "/motifs/list"},
      {"motif without a file",
       [](Scene& s) {
         s.motifs = {motif()};
         (*s.motifs)[0].file = "";
       },
       "/motifs/list/0/file"},
      {"motif min negative",
       [](Scene& s) {
         s.motifs = {motif(), motif()};
         (*s.motifs)[1].min = -1;
       },
       "/motifs/list/1/min"},
      {"motif max NaN",
       [](Scene& s) {
         s.motifs = {motif()};
         (*s.motifs)[0].max = kNaN;
       },
       "/motifs/list/0/max"},
      {"motif min above max",
       [](Scene& s) {
         s.motifs = {motif()};
         (*s.motifs)[0].min = 40;
       },
       "/motifs/list/0"},
      {"motif anchor outside its box",
       [](Scene& s) {
         s.motifs = {motif()};
         (*s.motifs)[0].anchor = Vec2{2, 0.5};
       },
       "/motifs/list/0/anchor/0"},
      {"motif up of no direction",
       [](Scene& s) {
         s.motifs = {motif()};
         (*s.motifs)[0].up = Vec2{0, 0};
       },
       "/motifs/list/0/up"},
      {"import without a file", [](Scene& s) { s.imports = {Import{.file = ""}}; },
       "/imports/0/file"},
      {"import scale 0", [](Scene& s) { s.imports = {Import{.file = "a.svg", .scale = 0}}; },
       "/imports/0/scale"},
      {"import rotate 400", [](Scene& s) { s.imports = {Import{.file = "a.svg", .rotate = 400}}; },
       "/imports/0/rotate"},
      {"import at NaN",
       [](Scene& s) {
         s.imports = {Import{.file = "a.svg", .at = {kNaN, 0}}};
       },
       "/imports/0/at/0"},
      {"too many imports", [](Scene& s) { s.imports.assign(1001, Import{.file = "a.svg"}); },
       "/imports"},
      {"region of two points",
       [](Scene& s) {
         s.regions = {{.polygon = {{1, 1}, {5, 5}}}};
       },
       "/regions/0/polygon"},
      {"region point infinite",
       [](Scene& s) {
         s.regions = {{.polygon = {{1, 1}, {9, 1}, {kInf, 5}}}};
       },
       "/regions/0/polygon/2/0"},
      {"too many regions", [](Scene& s) { s.regions.assign(1001, {.polygon = square()}); },
       "/regions"},
      {"region sample distance 0.5",
       [](Scene& s) { s.regions = {{.polygon = square(), .sample_distance = 0.5}}; },
       "/regions/0/sample_distance"},
      {"region sample distance NaN",
       [](Scene& s) { s.regions = {{.polygon = square(), .sample_distance = kNaN}}; },
       "/regions/0/sample_distance"},
      {"region radius min 0",
       [](Scene& s) { s.regions = {{.polygon = square(), .min_radius = 0.0}}; },
       "/regions/0/radius/min"},
      {"region radius max beyond the diagonal",
       [](Scene& s) { s.regions = {{.polygon = square(), .max_radius = 1e7}}; },
       "/regions/0/radius/max"},
      // Its min above the scene's max, its own max not given.
      {"region radius min above the scene's max",
       [](Scene& s) { s.regions = {{.polygon = square(), .min_radius = 50.0}}; },
       "/regions/0/radius"},
      {"region with a style and motifs",
       [](Scene& s) {
         s.regions = {{.polygon = square(), .style = "floral", .motifs = {{motif()}}}};
       },
       "/regions/0"},
      {"region style reaching out",
       [](Scene& s) { s.regions = {{.polygon = square(), .style = "../x"}}; }, "/regions/0/style"},
      {"region motif min above max",
       [](Scene& s) {
         MotifEntry m = motif();
         m.min = 90;
         s.regions = {{.polygon = square(), .motifs = {{motif(), m}}}};
       },
       "/regions/0/motifs/1"},
      {"region motifs empty",
       [](Scene& s) { s.regions = {{.polygon = square(), .motifs = std::vector<MotifEntry>{}}}; },
       "/regions/0/motifs"},
      // A fine region over long curves: the samples budget counts the curves' length in it at
      // its distance, and names it.
      {"region sampling past the budget",
       [](Scene& s) {
         s.curves[0].points = {{0, 0}, {700, 700}, {0, 700}, {700, 0}};
         for (int i = 0; i < 60; ++i) s.curves.push_back(s.curves[0]);
         s.regions = {{.polygon = {{0, 0}, {800, 0}, {800, 800}, {0, 800}}, .sample_distance = 1}};
       },
       "/regions/0/sample_distance"},
      // The curves' length outside it counts at the scene's distance.
      {"sampling past the budget beside a region",
       [](Scene& s) {
         s.curves[0].points = {{0, 0}, {700, 700}, {0, 700}, {700, 0}};
         for (int i = 0; i < 60; ++i) s.curves.push_back(s.curves[0]);
         s.seeding.sample_distance = 1;
         s.regions = {{.polygon = square(), .sample_distance = 50}};
       },
       "/seeding/sample_distance"},
  };
}

// Every case through each entry point that takes a scene from code.
TEST(Validate, EveryOutOfRangeValueOfACodeSceneIsRefusedWithItsPointer) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.what);
    Scene scene = default_scene();
    c.change(scene);
    const std::optional<InputProblem> problem = scene_problem(scene);
    ASSERT_TRUE(problem.has_value());
    EXPECT_EQ(problem->pointer, c.pointer) << problem->reason;
    EXPECT_FALSE(problem->reason.empty());
    try {
      (void)lay_out_scene(scene, "code.json", ".");
      ADD_FAILURE() << "laid out";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "code.json");
      EXPECT_EQ(e.where(), c.pointer) << e.what();
    }
    Warnings warnings;
    EXPECT_THROW((void)to_layout_input(scene, "code.json", ".", warnings), InputError);
  }
}

// A code scene is told what a file with the same values is told, word for word.
TEST(Validate, CodeAndFileGiveTheSameMessage) {
  Scene scene = default_scene();
  scene.seeding.group_sizes = {1, -2};
  ASSERT_TRUE(scene_problem(scene));
  EXPECT_EQ(scene_problem(scene)->reason, "expected a whole number from 0 to 100, got -2");
  try {
    (void)parse_scene(scene_to_json(scene), "scene.json");
    FAIL() << "parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/seeding/group_sizes/1");
    EXPECT_EQ(e.reason(), scene_problem(scene)->reason);
  }
}

TEST(Validate, TheDefaultSceneAndEveryModePass) {
  for (SeedingMode mode :
       {SeedingMode::curve, SeedingMode::scatter, SeedingMode::blue_noise, SeedingMode::fill}) {
    Scene s = default_scene();
    s.seeding.mode = mode;
    EXPECT_FALSE(scene_problem(s).has_value());
  }
}

LayoutInput good_input() {
  LayoutInput in;
  in.seeding.mode = SeedingMode::fill;
  in.min_radius = 10;
  in.max_radius = 40;
  in.motifs = {{.min = 10, .max = 40}};
  return in;
}

// The core refuses what the scene validator would, for a LayoutInput made without a scene.
TEST(Validate, TheCoreRefusesALayoutInputOutOfRange) {
  struct InputCase {
    const char* what;
    std::function<void(LayoutInput&)> change;
    const char* pointer;
  };
  const std::vector<InputCase> input_cases = {
      {"fill, radius 0", [](LayoutInput& in) { in.min_radius = 0; }, "/radius/min"},
      {"radius NaN", [](LayoutInput& in) { in.max_radius = kNaN; }, "/radius/max"},
      {"width 0", [](LayoutInput& in) { in.width = 0; }, "/canvas/width"},
      {"curve seeding, no curve", [](LayoutInput& in) { in.seeding.mode = SeedingMode::curve; },
       "/curves"},
      {"a curve of one point",
       [](LayoutInput& in) {
         in.curves = {LayoutCurve{.shape = {.points = {{1, 1}}}}};
       },
       "/curves/0/points"},
      {"negative half width",
       [](LayoutInput& in) {
         in.curves = {LayoutCurve{.shape = {.points = {{1, 1}, {50, 60}}}, .half_width = -1}};
       },
       "/curves/0/width"},
      {"a Bezier curve far away",
       [](LayoutInput& in) {
         LayoutCurve c;
         c.shape.points = {{0, 0}, {1, 1}};
         c.shape.beziers = {Bezier{Vec2{0, 0}, Vec2{1e7, 0}, Vec2{1, 1}, Vec2{1, 1}}};
         in.curves = {c};
       },
       "/curves/0"},
      {"group sizes 0, 0",
       [](LayoutInput& in) {
         in.seeding.group_sizes = {0, 0};
       },
       "/seeding/group_sizes"},
      {"scatter count negative", [](LayoutInput& in) { in.seeding.scatter_count = -3; },
       "/seeding/scatter_count"},
      {"motif ink NaN", [](LayoutInput& in) { in.motifs[0].ink = kNaN; }, "/motifs/list/0"},
      {"raster of the wrong size",
       [](LayoutInput& in) {
         in.raster = CoverageMask{.width = 10, .height = 10, .cell = 1, .coverage = {1, 2, 3}};
       },
       "/imports"},
      {"raster cell 0",
       [](LayoutInput& in) {
         in.raster = CoverageMask{.width = 1, .height = 1, .cell = 0, .coverage = {0}};
       },
       "/imports"},
      {"region of two points",
       [](LayoutInput& in) {
         in.regions = {{.polygon = {{1, 1}, {2, 2}}}};
       },
       "/regions/0/polygon"},
      {"region point NaN",
       [](LayoutInput& in) {
         in.regions = {{.polygon = {{1, 1}, {kNaN, 2}, {5, 1}}}};
       },
       "/regions/0/polygon/1/0"},
      {"region radius max below its min",
       [](LayoutInput& in) {
         in.regions = {
             {.polygon = {{1, 1}, {90, 2}, {5, 80}}, .min_radius = 20.0, .max_radius = 15.0}};
       },
       "/regions/0/radius"},
      {"region ranges for another list",
       [](LayoutInput& in) {
         in.regions = {{.polygon = {{1, 1}, {90, 2}, {5, 80}}, .motifs = {{}, {}}}};
       },
       "/regions/0/motifs"},
      // The curves' arches pass through the region, their control polygons round it: the
      // budget counts what the curves can reach, not what the polygons cross.
      {"region sampling arches past the budget",
       [](LayoutInput& in) {
         in.seeding.mode = SeedingMode::curve;
         in.seeding.sample_distance = 100;
         LayoutCurve arch;
         arch.shape.points = {{0, 0}, {1000, 0}};
         arch.shape.beziers = {Bezier{Vec2{0, 0}, Vec2{0, 1000}, Vec2{1000, 1000}, Vec2{1000, 0}}};
         in.curves.assign(150, arch);
         in.regions = {
             {.polygon = {{50, 300}, {950, 300}, {950, 900}, {50, 900}}, .sample_distance = 1}};
       },
       "/regions/0/sample_distance"},
      {"region range NaN",
       [](LayoutInput& in) {
         in.regions = {{.polygon = {{1, 1}, {90, 2}, {5, 80}}, .motifs = {{.min = kNaN}}}};
       },
       "/regions/0/motifs/0/min"},
  };
  Layouter layouter;
  for (const InputCase& c : input_cases) {
    SCOPED_TRACE(c.what);
    LayoutInput in = good_input();
    c.change(in);
    ASSERT_TRUE(check_layout_input(in).has_value());
    EXPECT_EQ(check_layout_input(in)->pointer, c.pointer);
    try {
      (void)layout(in);
      ADD_FAILURE() << "laid out";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), c.pointer) << e.what();
    }
    EXPECT_THROW((void)layouter.run(in), InputError);
  }
  // And the good input lays out.
  EXPECT_FALSE(check_layout_input(good_input()).has_value());
  EXPECT_GT(layout(good_input()).proxies.size(), 10u);
}

}  // namespace
}  // namespace flourish

namespace flourish {
namespace {

// The one number formatter of messages and summaries: shortest round trip, or rounded for
// people, never in the locale's words.
TEST(Validate, NumbersAreWrittenOneWay) {
  EXPECT_EQ(format_number(5.0), "5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1000000.0), "1000000");
  EXPECT_EQ(format_number(std::hypot(800.0, 800.0), 6), "1131.37");
  EXPECT_EQ(format_number(1000000.0, 6), "1000000");
  EXPECT_EQ(format_number(1.0 / 3.0, 3), "0.333");
  EXPECT_EQ(format_fixed(812.5, 1), "812.5");
  EXPECT_EQ(format_fixed(2.0 / 3.0, 1), "0.7");
  EXPECT_EQ(expectation(limits::up_to_diagonal(800, 800, 0, true)),
            "a number > 0, at most 1131.37 (the canvas diagonal)");
}

}  // namespace
}  // namespace flourish

namespace flourish {
namespace {

// The core's building blocks, called directly, refuse what they cannot work with.
TEST(Validate, TheCoresBuildingBlocksRefuseBadValues) {
  EXPECT_THROW(Curve({.points = {{1, 1}}}), InputError);
  EXPECT_THROW(Curve({.points = {{1, 1}, {1, 1}}}), InputError);
  EXPECT_THROW(Curve({.points = {{1, 1}, {kNaN, 5}, {9, 9}}}), InputError);
  EXPECT_THROW(Curve({.points = {{1, 1}, {9, 9}, {5, 1}}, .tension = 7}), InputError);
  EXPECT_THROW(Curve({.points = {{1, 1}, {9, 9}}, .closed = true}), InputError);
  EXPECT_THROW(Curve({.points = {{0, 0}, {1, 1}},
                      .beziers = {Bezier{Vec2{0, 0}, Vec2{kInf, 0}, Vec2{1, 1}, Vec2{1, 1}}}}),
               InputError);
  const Curve line({.points = {{0, 0}, {100, 0}}});
  EXPECT_THROW((void)sample_curve(line, {.spacing = 0}), InputError);
  EXPECT_THROW((void)sample_curve(line, {.spacing = kNaN}), InputError);
  EXPECT_THROW((void)sample_curve(line, {.spacing = 1, .max_polyline_spacing = 1e-12}), InputError);
  SampledCurve s = sample_curve(line, {.spacing = 10});
  EXPECT_THROW(assign_sides(s, {0, 0}, false), InputError);
  EXPECT_THROW(assign_sides(s, {-1, 2}, false), InputError);

  EXPECT_THROW(OccupancyGrid(0, 10, 1), InputError);
  EXPECT_THROW(OccupancyGrid(10, kNaN, 1), InputError);
  EXPECT_THROW(OccupancyGrid(10, 10, 0), InputError);
  OccupancyGrid grid(100, 100, 10);
  EXPECT_THROW(grid.add_circle({kNaN, 5}, 3), InputError);
  EXPECT_THROW(grid.add_circle({5, 5}, -3), InputError);
  const std::vector<Vec2> bad{{1, 1}, {kInf, 1}, {5, 5}};
  EXPECT_THROW(grid.add_polygon(bad), InputError);
  EXPECT_THROW(grid.add_polyline(bad, 1), InputError);
  EXPECT_THROW(grid.set_raster(CoverageMask{.width = 4, .height = 4, .coverage = {1}}), InputError);
  // Huge but finite geometry costs what its part over the grid costs, and casts nothing
  // beyond an int.
  const std::vector<Vec2> far{{-1e12, 5}, {1e12, 5}};
  grid.add_polyline(far, 1);
  EXPECT_NEAR(grid.clearance({50, 30}, 100), 24.0, 1e-6);
  const std::vector<Vec2> farther{{-1e300, 95}, {1e300, 95}};
  grid.add_polyline(farther, 1);  // at once, not after 1e300 steps
  EXPECT_GT(Curve({.points = {{0, 0}, {1e12, 0}}}).length(), 9e11);
  EXPECT_THROW(assign_sides(s, {2147483647, 1}, false), InputError);
  // A negative seed written as a float is refused, not converted.
  EXPECT_THROW((void)parse_scene(R"({"flourish": 1, "seed": -1.0})", "s.json"), InputError);
  // A query anywhere, even at no number, answers without indexing outside the grid.
  grid.add_circle({50, 50}, 10);
  EXPECT_NEAR(grid.clearance({80, 50}, 100), 20.0, 1e-9);
  (void)grid.clearance({kNaN, kInf}, 100);
  (void)grid.clearance({-1e300, 1e300}, 100);
}

}  // namespace
}  // namespace flourish

namespace flourish {
namespace {

// No-draw polygons far larger than the canvas cost what their part over the canvas costs:
// a thousand of them, each a million units a side, around a one-unit canvas (this ran for
// minutes when every edge was stepped along its whole length).
TEST(Validate, HugeNoDrawPolygonsAroundATinyCanvasAreQuick) {
  Scene s = default_scene();
  s.canvas.width = s.canvas.height = 1;
  s.curves.clear();
  s.seeding.mode = SeedingMode::fill;
  s.min_radius = 0.1;
  s.max_radius = 0.2;
  for (int i = 0; i < 1000; ++i) {
    s.no_draw.push_back({{-1e6, -1e6}, {1e6, -1e6}, {1e6, 1e6 - i}, {-1e6, 1e6}});
  }
  const SceneLayout r = lay_out_scene(s, "tiny.json", ".");
  EXPECT_TRUE(r.layout.proxies.empty());  // the canvas lies inside every one of them
}

}  // namespace
}  // namespace flourish
