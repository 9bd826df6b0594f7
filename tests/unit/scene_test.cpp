// The scene layer: JSON round trips, every validation rule of SCENE.md and docs/scene-reference.md,
// the default scene, style lookup and the mapping to LayoutInput.
#include "flourish/scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "flourish/error.hpp"
#include "flourish/layout.hpp"
#include "temp_dir.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;

// A folder of its own for each test, removed afterwards.
using testing::TempDir;

// Points the motif library at `dir` for the lifetime of the object.
class MotifLibrary {
 public:
  explicit MotifLibrary(const fs::path& dir) { set_motif_library_dir(dir); }
  ~MotifLibrary() { set_motif_library_dir(default_motif_library_dir()); }
};

// A valid scene body with one curve; `extra` is spliced in as further top-level keys.
std::string scene_with(const std::string& extra) {
  std::string s = R"({"flourish": 1, "curves": [{"points": [[100, 100], [700, 600]]}])";
  if (!extra.empty()) s += ", " + extra;
  return s + "}";
}

// The message of the InputError that parsing `text` throws, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "scene.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Scene every_key_changed() {
  Scene s;
  s.seed = 18446744073709551615ull;
  s.canvas = {
      .width = 1200.5, .height = 640, .unit = CanvasUnit::mm, .dpi = 300, .background = "#102030"};
  SceneCurve a;
  a.points = {{10, 20.25}, {300, 400}, {-5, 600}};
  a.tension = 0.3;
  a.parameterization = Parameterization::centripetal;
  a.closed = true;
  a.display = CurveDisplay::points;
  a.width = 4.5;
  a.color = "#abcdef";
  a.outline = {.show = true, .width = 1.25, .color = "#00ff00"};
  SceneCurve b;
  b.points = {{0, 0}, {0.1, 0.2}};
  b.display = CurveDisplay::hidden;
  s.curves = {a, b};
  s.no_draw = {{{300, 300}, {380, 300}, {380, 380}}, {{1, 1}, {2, 1}, {2, 2}, {1, 2}}};
  s.no_draw_active = false;
  s.ends = {
      .first = "motifs/floral/bud.svg", .last = "leaf", .corner = "bud.svg", .corner_angle = 45};
  s.focal = {{.motif = "leaf", .at = {400, 300.5}, .radius = 25, .rotate = -30, .flip = true}};
  s.seeding = {.mode = SeedingMode::blue_noise,
               .sample_distance = 7.5,
               .interpolate = true,
               .group_sizes = {2, 0},
               .swap_sides = true,
               .hug_curve = false,
               .gap = 1.5,
               .taper = 42.5,
               .scatter_count = 999,
               .candidates = 30};
  s.min_radius = 2.5;
  s.max_radius = 60;
  s.balance = Balance::area;
  s.orient = false;
  s.fit = Fit::square;
  s.style = "styles/mine.json";
  s.smart_ranges = false;
  s.motifs = std::vector<MotifEntry>{{"motifs/floral/bud.svg", 0, 12.5, false},
                                     {"leaf.svg", 12.5, 40, true}};
  s.show = {.elements = false,
            .curve = false,
            .control_points = true,
            .proxies = true,
            .normals = true,
            .grid = true,
            .no_draw = true};
  s.invert = true;
  s.imports = {{.file = "logo.svg", .at = {12, -3.5}, .scale = 0.5, .rotate = -90}};
  return s;
}

TEST(SceneJson, DefaultSceneRoundTrips) {
  Scene s = default_scene();
  Scene back = parse_scene(scene_to_json(s), "default.json");
  EXPECT_EQ(back, s);
  EXPECT_EQ(scene_to_json(back), scene_to_json(s));
}

TEST(SceneJson, EveryKeyRoundTrips) {
  Scene s = every_key_changed();
  Scene back = parse_scene(scene_to_json(s), "all.json");
  EXPECT_EQ(back, s);
  // Each field really is compared: change one and the scenes differ.
  Scene other = back;
  other.seeding.candidates = 31;
  EXPECT_NE(other, s);
  other = back;
  other.show.grid = false;
  EXPECT_NE(other, s);
  other = back;
  other.motifs.reset();
  EXPECT_NE(other, s);
}

TEST(SceneJson, BothSidesReadsAndWritesAsBoth) {
  Scene s = parse_scene(scene_with(R"("seeding": {"group_sizes": "both", "swap_sides": true})"),
                        "both.json");
  EXPECT_TRUE(s.seeding.both_sides);
  EXPECT_TRUE(s.seeding.swap_sides);
  const std::string json = scene_to_json(s);
  EXPECT_NE(json.find("\"group_sizes\": \"both\""), std::string::npos) << json;
  EXPECT_EQ(parse_scene(json, "back.json"), s);
  Scene pairs = s;
  pairs.seeding.both_sides = false;
  EXPECT_NE(pairs, s);
  try {
    parse_scene(scene_with(R"("seeding": {"group_sizes": "all"})"), "s.json");
    FAIL() << "\"all\" read as group sizes";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/seeding/group_sizes");
    EXPECT_NE(std::string(e.what()).find("\"both\""), std::string::npos) << e.what();
  }
}

// A style's ranges scale onto the scene's radius range by ratio: the ends exactly, a pure
// change of scale by that scale, in order; linearly from 0; a point onto the whole range.
TEST(StyleRanges, ScaleOntoTheScenesRadiusRangeByRatio) {
  const std::vector<MotifEntry> style = {{.file = "a", .min = 3, .max = 6},
                                         {.file = "b", .min = 6, .max = 12},
                                         {.file = "c", .min = 12, .max = 48}};
  auto scaled = style_ranges_for(style, 1.2, 7.0);
  ASSERT_EQ(scaled.size(), 3u);
  EXPECT_DOUBLE_EQ(scaled[0].min, 1.2);
  EXPECT_DOUBLE_EQ(scaled[2].max, 7.0);
  // Each doubling of the style's radii is a quarter of its four doublings: so of the scene's.
  const double step = std::pow(7.0 / 1.2, 0.25);
  EXPECT_NEAR(scaled[0].max, 1.2 * step, 1e-12);
  EXPECT_NEAR(scaled[1].max, 1.2 * step * step, 1e-12);
  EXPECT_EQ(scaled[0].max, scaled[1].min);  // ranges that met still meet
  // Ten times smaller: every range ten times smaller.
  scaled = style_ranges_for(style, 0.3, 4.8);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(scaled[i].min, style[i].min / 10, 1e-12);
    EXPECT_NEAR(scaled[i].max, style[i].max / 10, 1e-12);
  }
  // From zero: linear.
  scaled = style_ranges_for(
      {{.file = "a", .min = 0, .max = 10}, {.file = "b", .min = 10, .max = 20}}, 0.0, 40.0);
  EXPECT_DOUBLE_EQ(scaled[0].max, 20.0);
  // One point: the whole range.
  scaled = style_ranges_for({{.file = "a", .min = 5, .max = 5}}, 2.0, 9.0);
  EXPECT_DOUBLE_EQ(scaled[0].min, 2.0);
  EXPECT_DOUBLE_EQ(scaled[0].max, 9.0);
}

// The issue's wedding card: a 210 x 148 mm page, radius 1.2-7 mm, floral. With the style's
// ranges scaled the layout uses four or more of its motifs; taken as absolute (scale_ranges false)
// one motif takes everything, as before. A page in mm with no radius given gets radii in
// proportion to it.
TEST(StyleRanges, AStyleLooksLikeItselfOnAPageInMillimetres) {
  const std::string card = R"({"flourish": 1, "canvas": {"width": 210, "height": 148, "unit": "mm"},
    "curves": [{"points": [[20, 20], [190, 20], [190, 128], [20, 128]], "closed": true,
                "width": 0.5}],
    "seeding": {"sample_distance": 2}, "radius": {"min": 1.2, "max": 7}, "style": "floral")";
  auto motifs_used = [](const Scene& scene) {
    Warnings warnings;
    const LayoutInput in = to_layout_input(scene, "card.json", ".", warnings);
    const Layout l = layout(in);
    std::set<std::size_t> used;
    for (const Proxy& p : l.proxies) {
      if (p.motif) used.insert(*p.motif);
    }
    return used.size();
  };
  EXPECT_GE(motifs_used(parse_scene(card + "}", "card.json")), 4u);
  EXPECT_EQ(motifs_used(parse_scene(card + R"(, "motifs": {"scale_ranges": false}})", "card.json")),
            1u);
  const Scene plain = parse_scene(
      R"({"flourish": 1, "canvas": {"width": 210, "height": 148, "unit": "mm"},
          "curves": [{"points": [[20, 20], [190, 20]]}]})",
      "plain.json");
  EXPECT_DOUBLE_EQ(plain.min_radius, 148.0 / 160.0);
  EXPECT_DOUBLE_EQ(plain.max_radius, 148.0 / 20.0);
  // In px (SCENE.md's canvas), SCENE.md's defaults.
  const Scene px =
      parse_scene(R"({"flourish": 1, "curves": [{"points": [[20, 20], [190, 20]]}]})", "px.json");
  EXPECT_EQ(px.min_radius, 5.0);
  EXPECT_EQ(px.max_radius, 40.0);
}

TEST(SceneJson, CanonicalJsonWritesEveryKey) {
  std::string json = scene_to_json(every_key_changed());
  for (const char* key : {"\"flourish\": 1",
                          "\"seed\"",
                          "\"canvas\"",
                          "\"unit\": \"mm\"",
                          "\"dpi\"",
                          "\"background\"",
                          "\"curves\"",
                          "\"tension\"",
                          "\"parameterization\"",
                          "\"closed\"",
                          "\"display\"",
                          "\"outline\"",
                          "\"no_draw\"",
                          "\"no_draw_active\"",
                          "\"seeding\"",
                          "\"mode\"",
                          "\"sample_distance\"",
                          "\"interpolate\"",
                          "\"group_sizes\"",
                          "\"swap_sides\"",
                          "\"hug_curve\"",
                          "\"gap\"",
                          "\"scatter_count\"",
                          "\"candidates\"",
                          "\"radius\"",
                          "\"balance\"",
                          "\"elements\"",
                          "\"orient\"",
                          "\"fit\"",
                          "\"style\"",
                          "\"motifs\"",
                          "\"smart_ranges\"",
                          "\"list\"",
                          "\"enabled\"",
                          "\"show\"",
                          "\"control_points\"",
                          "\"normals\"",
                          "\"grid\"",
                          "\"invert\"",
                          "\"imports\"",
                          "\"rotate\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  // Whole numbers are written as integers, for people.
  EXPECT_NE(json.find("\"height\": 640,"), std::string::npos) << json;
  // A scene without its own motif list writes none, so that it keeps using its style's.
  EXPECT_EQ(scene_to_json(default_scene()).find("\"list\""), std::string::npos);
}

TEST(SceneJson, MinimalSceneTakesSceneMdDefaults) {
  Scene s = parse_scene(scene_with(""), "scene.json");
  Scene expected;
  SceneCurve curve;
  curve.points = {{100, 100}, {700, 600}};
  expected.curves.push_back(curve);
  EXPECT_EQ(s, expected);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.style, "floral");
  EXPECT_FALSE(s.motifs.has_value());
  EXPECT_EQ(s.seeding.group_sizes[0], 1);
  EXPECT_EQ(s.seeding.group_sizes[1], 1);
}

TEST(SceneJson, SceneMdExampleParses) {
  const std::string example = R"({
    "flourish": 1, "seed": 1,
    "canvas": { "width": 800, "height": 800, "unit": "px", "dpi": 96, "background": "#ffffff" },
    "curves": [ { "points": [[120, 680], [260, 420], [420, 560], [640, 200]], "tension": 0.5,
      "parameterization": "uniform", "closed": false, "display": "solid", "width": 3,
      "color": "#000000", "outline": { "show": false, "width": 2, "color": "#ff8800" } } ],
    "no_draw": [ { "polygon": [[300, 300], [380, 300], [380, 380], [300, 380]] } ],
    "no_draw_active": true,
    "seeding": { "mode": "curve", "sample_distance": 10, "interpolate": false,
      "group_sizes": [1, 1], "swap_sides": false, "hug_curve": true, "gap": 0,
      "scatter_count": 50, "candidates": 12 },
    "radius": { "min": 5, "max": 40 }, "balance": "none",
    "elements": { "orient": true, "fit": "contain" }, "style": "floral",
    "motifs": { "smart_ranges": true, "list": [
      { "file": "motifs/floral/bud.svg", "min": 5, "max": 12, "enabled": true },
      { "file": "motifs/floral/leaf.svg", "min": 12, "max": 25 },
      { "file": "motifs/floral/rose.svg", "min": 25, "max": 40 } ] },
    "show": { "elements": true, "curve": true, "control_points": false, "proxies": false,
      "normals": false, "grid": false, "no_draw": false },
    "invert": false })";
  Scene s = parse_scene(example, "example.json");
  ASSERT_TRUE(s.motifs.has_value());
  ASSERT_EQ(s.motifs->size(), 3u);
  EXPECT_TRUE((*s.motifs)[1].enabled);
  EXPECT_EQ((*s.motifs)[2].file, "motifs/floral/rose.svg");
  EXPECT_EQ(s.no_draw.size(), 1u);
  EXPECT_EQ(s.curves[0].points.size(), 4u);
}

TEST(SceneJson, AcceptsBoundaryValues) {
  Scene s = parse_scene(scene_with(R"(
    "seed": 18446744073709551615,
    "canvas": {"width": 100000, "height": 0.5, "background": "#ABCDEF"},
    "seeding": {"sample_distance": 100, "group_sizes": [0, 100], "gap": 0,
                "scatter_count": 1000000, "candidates": 1000},
    "radius": {"min": 0.001, "max": 0.001})"),
                        "scene.json");
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_EQ(s.canvas.background, "#abcdef");  // colours are stored in lower case
  EXPECT_EQ(s.seeding.scatter_count, 1000000);
  EXPECT_EQ(s.seeding.group_sizes[1], 100);

  s = parse_scene(R"({"flourish": 1, "seeding": {"sample_distance": 1, "group_sizes": [2.0, 0]},
                       "curves": [{"points": [[0, 0], [1, 0]], "tension": 1}]})",
                  "scene.json");
  EXPECT_EQ(s.seeding.group_sizes[0], 2);  // a whole number written as 2.0 is whole
  EXPECT_EQ(error_of(R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 0]], "tension": 0}]})"),
            "");
  // The work budgets are inclusive, and only count for the modes they concern.
  EXPECT_EQ(error_of(R"({"flourish": 1, "curves": [{"points": [[0, 0], [60000, 0]]}],
                         "seeding": {"sample_distance": 1}})"),
            "");
  EXPECT_EQ(error_of(R"({"flourish": 1, "curves": [{"points": [[0, 0], [60000, 0]]}],
                         "seeding": {"mode": "scatter", "sample_distance": 1, "interpolate": true}})"),
            "");
  EXPECT_EQ(error_of(R"({"flourish": 1, "seeding": {"mode": "blue_noise", "scatter_count": 1000000,
                         "candidates": 20}})"),
            "");
  // Along-curve seeding needs a curve; the other modes do not.
  EXPECT_EQ(error_of(R"({"flourish": 1, "seeding": {"mode": "fill"}})"), "");
}

// Every rule: a scene and a fragment of the one-line message it must give.
struct Rule {
  std::string scene;
  std::string message;
};

TEST(SceneValidation, EveryRuleNamesItsPointer) {
  const std::vector<Rule> rules = {
      // the document
      {"[1, 2]", "scene.json: expected a scene object {\"flourish\": 1, ...}, got an array of 2"},
      {"{\"seed\": 1}", "scene.json: missing key 'flourish'"},
      {"{\"flourish\": 2}", "scene.json: /flourish: expected 1"},
      {"{\"flourish\": \"1\"}", "/flourish: expected 1 (the only scene format version), got \"1\""},
      {"{\"flourish\": 1, \"flourish\": 1}", "/flourish: duplicate key 'flourish'"},
      {"{\"flourish\": 1,\n \"seed\": }", "scene.json: line 2:10: syntax error"},
      {scene_with("\"sead\": 2"), "/sead: unknown key 'sead' (did you mean 'seed'?)"},
      {scene_with("\"zebra\": 2"), "/zebra: unknown key 'zebra'"},
      {scene_with("\"seeding\": {\"sample_distnce\": 3}"),
       "scene.json: /seeding/sample_distnce: unknown key 'sample_distnce' (did you mean "
       "'sample_distance'?)"},
      {scene_with("\"seed\": -1"), "/seed: expected a whole number \u2265 0, got -1"},
      {scene_with("\"seed\": 0.5"), "/seed: expected a whole number \u2265 0, got 0.5"},
      {scene_with("\"seed\": 1e30"), "/seed: expected a whole number \u2265 0, got 1e+30"},
      // canvas
      {scene_with("\"canvas\": 5"), "/canvas: expected an object, got 5"},
      {scene_with("\"canvas\": {\"width\": 0}"),
       "/canvas/width: expected a number > 0, at most 100000, got 0"},
      {scene_with("\"canvas\": {\"height\": 100001}"), "/canvas/height: expected a number > 0"},
      {scene_with("\"canvas\": {\"unit\": \"cm\"}"),
       "/canvas/unit: expected one of \"px\", \"mm\", \"in\", \"pt\", got \"cm\""},
      {scene_with("\"canvas\": {\"dpi\": -96}"), "/canvas/dpi: expected a number > 0"},
      {scene_with("\"canvas\": {\"background\": \"white\"}"),
       "/canvas/background: expected a colour \"#rrggbb\", got \"white\""},
      {scene_with("\"canvas\": {\"background\": \"#12345g\"}"), "/canvas/background"},
      // curves
      {R"({"flourish": 1, "curves": {}})", "/curves: expected an array of at most 1000 curves"},
      {R"({"flourish": 1, "curves": [{"points": [[1, 2]]}]})",
       "/curves/0/points: expected an array of 2 to 10000 control points [x, y], got 1"},
      {R"({"flourish": 1, "curves": [{"tension": 0.5}]})",
       "/curves/0: missing key 'points' (a curve needs 2 or more control points)"},
      {R"({"flourish": 1, "curves": [{"points": [[1, 2], [3, 4, 5]]}]})",
       "/curves/0/points/1: expected a point [x, y], got an array of 3 values"},
      {R"({"flourish": 1, "curves": [{"points": [[1, 2], ["3", 4]]}]})",
       "/curves/0/points/1/0: expected a number from -1000000 to 1000000, got \"3\""},
      {R"({"flourish": 1, "curves": [{"points": [[1, 2], [3, 2000000]]}]})",
       "/curves/0/points/1/1: expected a number from -1000000 to 1000000, got 2000000"},
      {R"({"flourish": 1, "curves": [{"points": [[5, 5], [5, 5], [5, 5]]}]})",
       "/curves/0/points: all control points are the same point (or nearly), so the curve has no "
       "length"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [9, 9], [0, 0]], "closed": true}]})",
       "/curves/0/points: a closed curve needs at least 3 distinct control points, got 2"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "tension": 1.5}]})",
       "/curves/0/tension: expected a number from 0 to 1, got 1.5"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "tension": -0.1}]})",
       "/curves/0/tension: expected a number from 0 to 1, got -0.1"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "parameterization": "chordal"}]})",
       "/curves/0/parameterization: expected one of \"uniform\", \"centripetal\""},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "display": "hiden"}]})",
       "/curves/0/display: expected one of \"solid\", \"points\", \"hidden\", got \"hiden\" (did "
       "you mean 'hidden'?)"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "closed": 1}]})",
       "/curves/0/closed: expected true or false, got 1"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "width": -3}]})",
       "/curves/0/width: expected a number from 0 to 1000, got -3"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "colour": "#000000"}]})",
       "/curves/0/colour: unknown key 'colour' (did you mean 'color'?)"},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "outline": {"show": "yes"}}]})",
       "/curves/0/outline/show: expected true or false, got \"yes\""},
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [1, 1]], "outline": {"color": "#fff"}}]})",
       "/curves/0/outline/color: expected a colour \"#rrggbb\", got \"#fff\""},
      {R"({"flourish": 1, "curves": [{"points": [[-1000000, 0], [1000000, 0]]}]})",
       "/curves/0: the curves' control polygons are longer than 1000000 canvas units in all"},
      // no-draw regions
      {scene_with(R"("no_draw": [{"polygon": [[0, 0], [1, 1]]}])"),
       "/no_draw/0/polygon: expected an array of 3 to 10000 points [x, y], got 2"},
      {scene_with(R"("no_draw": [{}])"), "/no_draw/0: missing key 'polygon'"},
      {scene_with(R"("no_draw": [[[0, 0], [1, 1], [2, 0]]])"), "/no_draw/0: expected an object"},
      {scene_with(R"("no_draw_active": "false")"), "/no_draw_active: expected true or false"},
      // seeding
      {scene_with(R"("seeding": {"mode": "random"})"),
       "/seeding/mode: expected one of \"curve\", \"scatter\", \"blue_noise\", \"fill\""},
      {R"({"flourish": 1})", "/curves: seeding mode \"curve\" needs at least one curve"},
      {R"({"flourish": 1, "curves": []})",
       "/curves: seeding mode \"curve\" needs at least one curve: add one under /curves"},
      // A guide drawing's settings, read as a scene, are told apart.
      {R"({"flourish": 1, "seeding": {"sample_distance": 9}})",
       "/curves: seeding mode \"curve\" needs at least one curve: with no canvas and no curves, "
       "this reads as a guide drawing's settings: give it with its drawing (GUIDE.svg --scene "
       "scene.json), or add one under /curves"},
      {scene_with(R"("seeding": {"sample_distance": 0.5})"),
       "/seeding/sample_distance: expected a number from 1 to 100, got 0.5"},
      {scene_with(R"("seeding": {"sample_distance": 101})"),
       "/seeding/sample_distance: expected a number from 1 to 100, got 101"},
      {scene_with(R"("seeding": {"interpolate": null})"),
       "/seeding/interpolate: expected true or false, got null"},
      {scene_with(R"("seeding": {"group_sizes": [1, -2]})"),
       "scene.json: /seeding/group_sizes/1: expected a whole number from 0 to 100, got -2"},
      {scene_with(R"("seeding": {"group_sizes": [101, 1]})"),
       "/seeding/group_sizes/0: expected a whole number from 0 to 100, got 101"},
      {scene_with(R"("seeding": {"group_sizes": [1.5, 1]})"),
       "/seeding/group_sizes/0: expected a whole number from 0 to 100, got 1.5"},
      {scene_with(R"("seeding": {"group_sizes": [0, 0]})"),
       "/seeding/group_sizes: expected at least one side's group size above 0, got [0, 0]"},
      {scene_with(R"("seeding": {"group_sizes": [1]})"),
       "/seeding/group_sizes: expected [left, right] group sizes or \"both\", got an array of 1 "
       "value"},
      {scene_with(R"("seeding": {"swap_sides": 0})"),
       "/seeding/swap_sides: expected true or false"},
      {scene_with(R"("seeding": {"hug_curve": "no"})"),
       "/seeding/hug_curve: expected true or false"},
      {scene_with(R"("seeding": {"gap": -1})"),
       "/seeding/gap: expected a number from 0 to 1131.37 (the canvas diagonal), got -1"},
      {scene_with(R"("seeding": {"gap": 5000})"), "/seeding/gap: expected a number from 0 to"},
      {scene_with(R"("seeding": {"taper": -3})"),
       "/seeding/taper: expected a number from 0 to 1000000, got -3"},
      {scene_with(R"("ends": {"corner_angle": 0})"),
       "/ends/corner_angle: expected a number > 0, at most 180, got 0"},
      {scene_with(R"("ends": {"corners": "a.svg"})"),
       "/ends/corners: unknown key 'corners' (did you mean 'corner'?)"},
      {scene_with(R"("ends": {"first": 3})"), "/ends/first: expected a string"},
      {scene_with(R"("focal": [{"motif": "a", "at": [1, 2]}])"),
       "/focal/0: missing key 'radius' (its radius)"},
      {scene_with(R"("focal": [{"motif": "a", "at": [1, 2], "radius": 5, "rotate": 400}])"),
       "/focal/0/rotate: expected a number from -360 to 360, got 400"},
      {scene_with(R"("focal": [{"motif": "a", "at": [2e7, 2], "radius": 5}])"),
       "/focal/0/at/0: expected a number from -1000000 to 1000000"},
      {scene_with(R"("seeding": {"scatter_count": 0})"),
       "/seeding/scatter_count: expected a whole number from 1 to 1000000, got 0"},
      {scene_with(R"("seeding": {"scatter_count": 1000001})"),
       "/seeding/scatter_count: expected a whole number from 1 to 1000000, got 1000001"},
      {scene_with(R"("seeding": {"candidates": 0})"),
       "/seeding/candidates: expected a whole number from 1 to 1000, got 0"},
      {scene_with(R"("seeding": {"candidates": 1001})"),
       "/seeding/candidates: expected a whole number from 1 to 1000, got 1001"},
      // radius
      {scene_with(R"("radius": {"min": 0})"),
       "/radius/min: expected a number > 0, at most 1131.37 (the canvas diagonal), got 0"},
      {scene_with(R"("radius": {"max": -4})"), "/radius/max: expected a number > 0"},
      {scene_with(R"("radius": {"min": 30, "max": 20})"),
       "/radius: expected min \u2264 max, got min 30 and max 20"},
      {scene_with(R"("radius": {"min": 50})"),
       "/radius: expected min \u2264 max, got min 50 and max 40"},
      {scene_with(R"("radius": {"max": 2000})"),
       "/radius/max: expected a number > 0, at most 1131.37 (the canvas diagonal), got 2000"},
      {scene_with(R"("radius": {"mid": 2})"),
       "/radius/mid: unknown key 'mid' (did you mean 'min'?)"},
      // balance, elements, style
      {scene_with(R"("balance": "weight")"),
       "/balance: expected one of \"none\", \"radius\", \"area\", \"ink\", got \"weight\""},
      {scene_with(R"("elements": {"orient": "yes"})"), "/elements/orient: expected true or false"},
      {scene_with(R"("elements": {"fit": "cover"})"),
       "/elements/fit: expected one of \"contain\", \"square\", got \"cover\""},
      {scene_with(R"("style": "")"), "/style: expected a non-empty string"},
      {scene_with(R"("style": 3)"), "/style: expected a string, got 3"},
      {scene_with(R"("style": "../../etc/passwd")"),
       "/style: expected a built-in style name (letters, digits, '-', '_') or a path ending .json"},
      // motifs
      {scene_with(R"("motifs": {"smart_ranges": 1})"),
       "/motifs/smart_ranges: expected true or false"},
      {scene_with(R"("motifs": {"list": []})"),
       "/motifs/list: expected at least one motif, got an empty array"},
      {scene_with(R"("motifs": {"list": [{"file": "a.svg", "max": 3}]})"),
       "/motifs/list/0: missing key 'min'"},
      {scene_with(R"("motifs": {"list": [{"min": 1, "max": 3}]})"),
       "/motifs/list/0: missing key 'file'"},
      {scene_with(R"("motifs": {"list": [{"file": "", "min": 1, "max": 3}]})"),
       "/motifs/list/0/file: expected a non-empty string"},
      {scene_with(R"("motifs": {"list": [{"file": "a.svg", "min": 9, "max": 3}]})"),
       "/motifs/list/0: expected min \u2264 max, got min 9 and max 3"},
      {scene_with(R"("motifs": {"list": [{"file": "a.svg", "min": -1, "max": 3}]})"),
       "/motifs/list/0/min: expected a number from 0 to 1000000, got -1"},
      {scene_with(R"("motifs": {"list": [{"file": "a.svg", "min": 1, "max": 3, "on": true}]})"),
       "/motifs/list/0/on: unknown key 'on'"},
      {scene_with(R"("motifs": {"list": [{"file": "a.svg", "min": 1, "max": 3, "enabled": "y"}]})"),
       "/motifs/list/0/enabled: expected true or false"},
      // show, invert, imports
      {scene_with(R"("show": {"grid": 1})"), "/show/grid: expected true or false, got 1"},
      {scene_with(R"("show": {"normal": true})"),
       "/show/normal: unknown key 'normal' (did you mean 'normals'?)"},
      {scene_with(R"("invert": "no")"), "/invert: expected true or false, got \"no\""},
      {scene_with(R"("imports": [{"at": [0, 0]}])"), "/imports/0: missing key 'file'"},
      {scene_with(R"("imports": [{"file": "a.svg", "scale": 0}])"),
       "/imports/0/scale: expected a number > 0, at most 1000, got 0"},
      {scene_with(R"("imports": [{"file": "a.svg", "at": [1]}])"),
       "/imports/0/at: expected a point [x, y], got an array of 1 value"},
      {scene_with(R"("imports": [{"file": "a.svg", "rotate": 400}])"),
       "/imports/0/rotate: expected a number from -360 to 360, got 400"},
      // work budgets
      {R"({"flourish": 1, "curves": [{"points": [[0, 0], [60000, 0]]}],
           "seeding": {"sample_distance": 1, "interpolate": true}})",
       "/seeding/sample_distance: the curves would need about 120000 samples at sample distance "
       "1; at most 100000 are allowed"},
      {R"({"flourish": 1, "seeding": {"mode": "blue_noise", "scatter_count": 100000,
           "candidates": 201}})",
       "/seeding/candidates: blue-noise seeding would try 20100000 candidates (scatter_count x "
       "candidates); at most 20000000 are allowed"},
      // JSON pointer escaping of odd keys
      {scene_with(R"("a/b~c": 1)"), "/a~1b~0c: unknown key 'a/b~c'"},
  };
  for (const Rule& rule : rules) {
    std::string message = error_of(rule.scene);
    EXPECT_NE(message.find(rule.message), std::string::npos)
        << "scene: " << rule.scene << "\n  got: " << message << "\n  want: " << rule.message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneValidation, ErrorCarriesFileWhereAndReason) {
  try {
    parse_scene(scene_with(R"("seeding": {"group_sizes": [1, -2]})"), "my scene.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "my scene.json");
    EXPECT_EQ(e.where(), "/seeding/group_sizes/1");
    EXPECT_EQ(e.reason(), "expected a whole number from 0 to 100, got -2");
  }
}

TEST(SceneValidation, SyntaxErrorsGiveLineAndColumn) {
  try {
    parse_scene("{\n  \"flourish\": 1,\n  \"seed\": 1,,\n}", "s.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "line 3:13");
    EXPECT_NE(e.reason().find("syntax error"), std::string::npos) << e.reason();
  }
  EXPECT_NE(error_of("").find("line 1:1: syntax error"), std::string::npos);
  EXPECT_NE(
      error_of("{\"flourish\": 1, \"seed\": 1e400}").find("line 1:25: number 1e400 is too large"),
      std::string::npos)
      << error_of("{\"flourish\": 1, \"seed\": 1e400}");
}

TEST(SceneValidation, TooDeepNestingIsAnError) {
  std::string deep =
      "{\"flourish\": 1, \"x\": " + std::string(200, '[') + std::string(200, ']') + "}";
  EXPECT_NE(error_of(deep).find("nested deeper than 64 levels"), std::string::npos);
}

TEST(SceneValidation, MangledScenesGiveInputErrorsOnly) {
  // Byte-level damage to a full scene: every outcome is a scene or one InputError.
  const std::string original = scene_to_json(every_key_changed());
  const std::string alphabet = "{}[],:\"-.0123456789eE truefalsnul#\\/\xff";
  std::mt19937 random(12345);
  int errors = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text = original;
    int edits = 1 + static_cast<int>(random() % 4);
    for (int e = 0; e < edits; ++e) {
      std::size_t at = random() % text.size();
      char c = alphabet[random() % alphabet.size()];
      switch (random() % 3) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(at, 1, c);
          break;
        default:
          text.erase(at, 1 + random() % 8);
      }
    }
    try {
      Scene s = parse_scene(text, "mangled.json");
      EXPECT_EQ(parse_scene(scene_to_json(s), "again.json"), s);
    } catch (const InputError& e) {
      ++errors;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\n" << text;
    }
  }
  EXPECT_GT(errors, 1000);  // the damage really was damage
}

TEST(SceneFiles, MissingFolderAndOversizedFilesAreInputErrors) {
  TempDir dir;
  auto message_of_load = [](const fs::path& p) -> std::string {
    try {
      load_scene(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  fs::path missing = dir.path() / "missing.json";
  EXPECT_EQ(message_of_load(missing), missing.string() + ": no such file");
  EXPECT_EQ(message_of_load(dir.path()), dir.path().string() + ": is a folder, not a file");
  fs::path big = dir.write("big.json", "");
  fs::resize_file(big, kMaxSceneBytes + 1);  // sparse: cheap to make
  EXPECT_EQ(message_of_load(big), big.string() + ": the file is larger than 64 MB");
  fs::path good = dir.write("good.json", scene_with(""));
  EXPECT_EQ(message_of_load(good), "");
}

TEST(DefaultScene, IsAValidFloralSCurve) {
  Scene s = default_scene();
  ASSERT_EQ(s.curves.size(), 1u);
  const auto& pts = s.curves[0].points;
  EXPECT_GE(pts.size(), 10u);
  EXPECT_LE(pts.size(), 14u);
  for (Vec2 p : pts) {
    EXPECT_GE(p.x, s.max_radius);
    EXPECT_LE(p.x, s.canvas.width - s.max_radius);
    EXPECT_GE(p.y, s.max_radius);
    EXPECT_LE(p.y, s.canvas.height - s.max_radius);
  }
  EXPECT_EQ(s.canvas, Canvas{});
  EXPECT_EQ(s.seeding.sample_distance, 10.0);
  EXPECT_EQ(s.min_radius, 4.0);
  EXPECT_EQ(s.max_radius, 36.0);
  EXPECT_EQ(s.seeding.mode, SeedingMode::curve);
}

TEST(LayoutInputMapping, CarriesEveryLayoutSetting) {
  TempDir dir;
  Scene s = every_key_changed();
  s.imports.clear();
  // The scene's own motif list is laid out; its style file still brings its colours.
  dir.write("styles/mine.json", R"({"motifs": [{"file": "x.svg", "min": 1, "max": 2}]})");
  Warnings warnings;
  LayoutInput in = to_layout_input(s, "all.json", dir.path(), warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(in.width, 1200.5);
  EXPECT_EQ(in.height, 640.0);
  ASSERT_EQ(in.curves.size(), 2u);
  EXPECT_EQ(in.curves[0].shape.points, s.curves[0].points);
  EXPECT_EQ(in.curves[0].shape.tension, 0.3);
  EXPECT_EQ(in.curves[0].shape.parameterization, Parameterization::centripetal);
  EXPECT_TRUE(in.curves[0].shape.closed);
  EXPECT_NEAR(in.curves[0].half_width, 4.5 / 2 + 1.25, 1e-12);  // stroke and outline
  EXPECT_TRUE(in.curves[0].obstacle);                           // "points" still an obstacle
  EXPECT_NEAR(in.curves[1].half_width, 1.5, 1e-12);             // outline off
  EXPECT_FALSE(in.curves[1].obstacle);                          // hidden
  EXPECT_EQ(in.no_draw, s.no_draw);
  EXPECT_FALSE(in.no_draw_active);
  EXPECT_FALSE(in.raster.has_value());
  EXPECT_EQ(in.seeding.mode, SeedingMode::blue_noise);
  EXPECT_EQ(in.seeding.group_sizes[0], 2);
  EXPECT_EQ(in.seeding.candidates, 30);
  EXPECT_TRUE(in.seeding.interpolate);
  EXPECT_FALSE(in.seeding.hug_curve);
  EXPECT_EQ(in.min_radius, 2.5);
  EXPECT_EQ(in.max_radius, 60.0);
  EXPECT_EQ(in.balance, Balance::area);
  EXPECT_FALSE(in.orient);
  EXPECT_FALSE(in.smart_ranges);
  ASSERT_EQ(in.motifs.size(), 2u);
  EXPECT_EQ(in.motifs[0].max, 12.5);
  EXPECT_FALSE(in.motifs[0].enabled);
  // The ends by the file as written, by its name without .svg, by its file name.
  EXPECT_EQ(in.ends.first, std::optional<std::size_t>(0));
  EXPECT_EQ(in.ends.last, std::optional<std::size_t>(1));
  EXPECT_EQ(in.ends.corner, std::optional<std::size_t>(0));
  EXPECT_EQ(in.ends.corner_angle, 45.0);
  ASSERT_EQ(in.focal.size(), 1u);
  EXPECT_EQ(in.focal[0].motif, 1u);
  EXPECT_EQ(in.focal[0].center, Vec2(400, 300.5));
  EXPECT_EQ(in.focal[0].radius, 25.0);
  EXPECT_EQ(in.focal[0].angle, -30.0);
  EXPECT_TRUE(in.focal[0].flip);
  EXPECT_EQ(in.seed, s.seed);
}

// The scene library cannot draw artwork or motifs (that is librsvg's, in flourish::project): a
// scene with imports or ink balance is refused there, never laid out as if they were not.
TEST(LayoutInputMapping, InkBalanceAndUndrawnImportsNeedTheProject) {
  TempDir dir;
  Warnings warnings;
  Scene s = parse_scene(scene_with(R"("balance": "ink")"), "ink.json");
  try {
    to_layout_input(s, "ink.json", dir.path(), warnings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ink.json: /balance: balance \"ink\" measures the motifs' ink, which needs them "
              "drawn: lay the scene out with flourish::lay_out_input (project.hpp)");
  }
  s = parse_scene(scene_with(R"("imports": [{"file": "logo.svg"}])"), "imp.json");
  try {
    to_layout_input(s, "imp.json", dir.path(), warnings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/imports");
    EXPECT_NE(e.reason().find("imported artwork must be drawn first"), std::string::npos);
  }
}

// A fill with no scatter_count fills the canvas (scatter's 50 filled one corner); one given
// is a bound, and a fill it stops with room left says so.
TEST(SceneJson, FillWithItsDefaultsFillsTheCanvas) {
  TempDir dir;
  MotifLibrary library(dir.path() / "empty");
  const std::string canvas = R"({"flourish": 1, "canvas": {"width": 1000, "height": 1000},)";
  auto covered = [](const SceneLayout& r) {
    double area = 0.0;
    for (const Proxy& p : r.layout.proxies) area += 3.14159265 * p.radius * p.radius;
    return area / 1e6;
  };
  const SceneLayout full =
      lay_out_scene(parse_scene(canvas + R"("seeding": {"mode": "fill"}})", "fill.json"),
                    "fill.json", dir.path());
  EXPECT_GT(covered(full), 0.55);
  // The canvas's four quarters alike.
  int quarters[4] = {0, 0, 0, 0};
  for (const Proxy& p : full.layout.proxies) {
    ++quarters[(p.center.x < 500 ? 0 : 1) + (p.center.y < 500 ? 0 : 2)];
  }
  for (int q : quarters) EXPECT_GT(q, static_cast<int>(full.layout.proxies.size()) / 6);
  for (const Warning& w : full.layout.warnings) EXPECT_NE(w.code, "fill-bound") << w.message;

  const SceneLayout bound = lay_out_scene(
      parse_scene(canvas + R"("seeding": {"mode": "fill", "scatter_count": 50}})", "fifty.json"),
      "fifty.json", dir.path());
  EXPECT_EQ(bound.layout.proxies.size(), 50u);
  EXPECT_TRUE(std::any_of(bound.layout.warnings.begin(), bound.layout.warnings.end(),
                          [](const Warning& w) { return w.code == "fill-bound"; }));
}

// A file named "motifs/floral/bud.svg", as SCENE.md's example names it, is the library's
// floral/bud.svg (the library by its own name); the scene's folder comes first.
TEST(SceneFiles, TheLibraryMayBeNamedByItsFolder) {
  TempDir dir;
  dir.write("motifs/floral/bud.svg", "<svg/>");
  dir.write("scene/here.svg", "<svg/>");
  MotifLibrary library(dir.path() / "motifs");
  const fs::path scene_dir = dir.path() / "scene";
  EXPECT_EQ(find_scene_file("motifs/floral/bud.svg", scene_dir, "s.json", "/motifs", "motif file"),
            dir.path() / "motifs" / "floral" / "bud.svg");
  EXPECT_EQ(find_scene_file("floral/bud.svg", scene_dir, "s.json", "/motifs", "motif file"),
            dir.path() / "motifs" / "floral" / "bud.svg");
  EXPECT_EQ(find_scene_file("here.svg", scene_dir, "s.json", "/motifs", "motif file"),
            scene_dir / "here.svg");
  EXPECT_THROW(find_scene_file("motifs/../../x.svg", scene_dir, "s.json", "/m", "motif file"),
               InputError);
}

// A fill has no edge pattern: no motif crowds the canvas's edges (a fill taken row by row
// from one corner left a column of one motif down the right edge and a row along the
// bottom, 38 times as dense there as inside).
TEST(SceneJson, FillLeavesNoRowAlongAnEdge) {
  MotifLibrary library(fs::path(FLOURISH_SOURCE_DIR) / "motifs");
  const SceneLayout r =
      lay_out_scene(parse_scene(R"({"flourish": 1, "canvas": {"width": 1000, "height": 1000},
                      "seeding": {"mode": "fill"}, "radius": {"min": 2, "max": 30},
                      "style": "geometric"})",
                                "geometric.json"),
                    "geometric.json", ".");
  constexpr double kStrip = 60.0;                           // two of the largest circles' radii
  std::map<std::size_t, std::pair<double, double>> counts;  // motif: (edge, inside)
  for (const Proxy& p : r.layout.proxies) {
    ASSERT_TRUE(p.motif.has_value());
    const bool edge = p.center.x > 1000 - kStrip || p.center.y > 1000 - kStrip ||
                      p.center.x < kStrip || p.center.y < kStrip;
    (edge ? counts[*p.motif].first : counts[*p.motif].second) += 1.0;
  }
  const double inside_area = (1000 - 2 * kStrip) * (1000 - 2 * kStrip);
  const double edge_area = 1000.0 * 1000.0 - inside_area;
  for (const auto& [motif, n] : counts) {
    if (n.first + n.second < 8) continue;
    const double ratio = (n.first / edge_area) / std::max(n.second / inside_area, 1e-9);
    EXPECT_LT(ratio, 2.5) << "motif " << motif << ": " << n.first << " at the edges, " << n.second
                          << " inside";
  }
}

TEST(Styles, MissingBuiltInStyleGivesOneMotifAndAWarning) {
  TempDir dir;
  MotifLibrary library(dir.path() / "empty");
  Scene s = parse_scene(scene_with(R"("radius": {"min": 5, "max": 40})"), "s.json");
  Warnings warnings;
  LayoutInput in = to_layout_input(s, "s.json", dir.path(), warnings);
  ASSERT_EQ(in.motifs.size(), 1u);
  EXPECT_EQ(in.motifs[0].min, 5.0);
  EXPECT_EQ(in.motifs[0].max, 40.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].code, "style-not-found");
  EXPECT_EQ(warnings[0].message, "style \"floral\" not found (no " +
                                     (dir.path() / "empty" / "styles" / "floral.json").string() +
                                     "): laying out with one motif covering radius 5\u201340");
}

TEST(Styles, BuiltInAndSceneRelativeStyleFilesAreRead) {
  TempDir dir;
  MotifLibrary library(dir.path() / "library");
  dir.write("library/styles/waves.json", R"({"flourish": 1, "name": "Waves", "invert": false,
    "curve_color": "#003366", "motifs": [
      {"file": "waves/crest.svg", "min": 5, "max": 20},
      {"file": "waves/swell.svg", "min": 20, "max": 40, "enabled": false}]})");
  dir.write("scenes/mine.json", R"({"motifs": [{"file": "dot.svg", "min": 1, "max": 2}]})");

  Scene s = parse_scene(scene_with(R"("style": "waves")"), "s.json");
  Warnings warnings;
  std::vector<MotifEntry> motifs =
      effective_motifs(s, scene_style(s, "s.json", dir.path() / "scenes"), warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(motifs.size(), 2u);
  EXPECT_EQ(motifs[0].file, "waves/crest.svg");
  EXPECT_FALSE(motifs[1].enabled);

  s.style = "mine.json";  // beside the scene
  motifs = effective_motifs(s, scene_style(s, "s.json", dir.path() / "scenes"), warnings);
  ASSERT_EQ(motifs.size(), 1u);
  EXPECT_EQ(motifs[0].file, "dot.svg");

  // The scene's own list wins over its style.
  s.motifs = std::vector<MotifEntry>{{"own.svg", 3, 4, true}};
  motifs = effective_motifs(s, scene_style(s, "s.json", dir.path() / "scenes"), warnings);
  ASSERT_EQ(motifs.size(), 1u);
  EXPECT_EQ(motifs[0].file, "own.svg");
  EXPECT_TRUE(warnings.empty());
}

TEST(Styles, ColoursAStyleMayGiveStayUnsetUntilTheSceneSetsThem) {
  Scene s = parse_scene(scene_with(R"("style": "snow")"), "s.json");
  EXPECT_FALSE(s.canvas.background);
  EXPECT_FALSE(s.curves[0].color);
  EXPECT_FALSE(s.curves[0].outline.color);
  EXPECT_FALSE(s.invert);
  // Written back without them, so that the style still decides after a round trip.
  const std::string json = scene_to_json(s);
  EXPECT_EQ(json.find("background"), std::string::npos);
  EXPECT_EQ(json.find("\"invert\""), std::string::npos);
  EXPECT_EQ(parse_scene(json, "again.json"), s);
  s = parse_scene(scene_with(R"("invert": false, "canvas": {"background": "#ABCDEF"})"), "t.json");
  EXPECT_EQ(s.invert, std::optional<bool>(false));
  EXPECT_EQ(s.canvas.background, std::optional<std::string>("#abcdef"));
  EXPECT_EQ(parse_scene(scene_to_json(s), "again.json"), s);
}

// Corner and end motifs are named by file (as written, by its file name, or without .svg)
// among the effective list, a scene's names before its style's; a name the list lacks is
// one error naming where it was given.
TEST(Styles, EndsNameMotifsOfTheListByFile) {
  const std::string canvas =
      R"({"flourish": 1, "canvas": {"width": 400, "height": 300},
          "curves": [{"points": [[50, 50], [350, 50], [350, 250], [50, 250]], "closed": true,
                      "tension": 0}],)";
  const SceneLayout laid = lay_out_scene(
      parse_scene(canvas + R"("style": "celtic", "ends": {"corner": "rosette"}})", "c.json"),
      "c.json", ".");
  ASSERT_TRUE(laid.input.ends.corner);
  EXPECT_EQ(std::filesystem::path(laid.motifs.at(*laid.input.ends.corner).file).filename(),
            "rosette.svg");
  std::size_t corners = 0;
  for (const Proxy& p : laid.layout.proxies) {
    if (p.place != Place::corner) continue;
    ++corners;
    EXPECT_EQ(p.motif, laid.input.ends.corner);
  }
  EXPECT_EQ(corners, 8u);
  try {
    lay_out_scene(
        parse_scene(canvas + R"("style": "celtic", "ends": {"last": "rose.svg"}})", "c.json"),
        "c.json", ".");
    ADD_FAILURE() << "a motif the list lacks was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "c.json");
    EXPECT_EQ(e.where(), "/ends/last");
    EXPECT_NE(std::string(e.what()).find("names \"rose.svg\", which is not a motif of the list "
                                         "(bead.svg, solomon.svg"),
              std::string::npos)
        << e.what();
  }
  // A focal element's motif is named the same way.
  try {
    lay_out_scene(parse_scene(canvas + R"("style": "celtic", "focal": [{"motif": "rose",
                                "at": [200, 150], "radius": 20}]})",
                              "c.json"),
                  "c.json", ".");
    ADD_FAILURE() << "a focal motif the list lacks was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/focal/0/motif");
  }
  const SceneLayout focal =
      lay_out_scene(parse_scene(canvas + R"("style": "celtic", "focal": [{"motif": "rosette",
                      "at": [200, 150], "radius": 20, "rotate": 10}]})",
                                "c.json"),
                    "c.json", ".");
  ASSERT_FALSE(focal.layout.proxies.empty());
  EXPECT_EQ(focal.layout.proxies[0].place, Place::focal);
  EXPECT_EQ(std::filesystem::path(focal.motifs.at(*focal.layout.proxies[0].motif).file).stem(),
            "rosette");
  // A style's own ends, read and written back.
  const Style style = parse_style(R"({"flourish": 1, "motifs": [
      {"file": "a.svg", "min": 1, "max": 5}, {"file": "b.svg", "min": 5, "max": 9}],
      "ends": {"first": "b", "corner_angle": 75}})",
                                  "s.json");
  EXPECT_EQ(style.ends.first, "b");
  EXPECT_EQ(style.ends.corner_angle, 75);
  EXPECT_EQ(parse_style(style_to_json(style), "again.json"), style);
}

TEST(Styles, AStyleFileWithAnchorsAndUpReadsAndWritesBack) {
  const Style style = parse_style(R"({"flourish": 1, "name": "n", "description": "d",
    "invert": true, "curve_color": "#010203", "motifs": [
      {"file": "a.svg", "min": 1, "max": 5, "anchor": [0.5, 0.96]},
      {"file": "b.svg", "min": 5, "max": 9, "up": [1, 0], "enabled": false}]})",
                                  "n.json");
  EXPECT_EQ(style.name, "n");
  EXPECT_TRUE(style.invert);
  EXPECT_EQ(style.curve_color, std::optional<std::string>("#010203"));
  EXPECT_FALSE(style.background);
  ASSERT_EQ(style.motifs.size(), 2u);
  EXPECT_EQ(style.motifs[0].anchor, std::optional<Vec2>(Vec2(0.5, 0.96)));
  EXPECT_FALSE(style.motifs[0].up);
  EXPECT_EQ(style.motifs[1].up, std::optional<Vec2>(Vec2(1, 0)));
  EXPECT_EQ(parse_style(style_to_json(style), "again.json"), style);
  auto message = [](const std::string& text) -> std::string {
    try {
      parse_style(text, "bad.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(R"({"motifs": [{"file": "a.svg", "min": 1, "max": 5, "anchor": [0.5, 2]}]})"),
            "bad.json: /motifs/0/anchor/1: expected a number from 0 to 1, got 2");
  EXPECT_EQ(message(R"({"motifs": [{"file": "a.svg", "min": 1, "max": 5, "up": [0, 0]}]})"),
            "bad.json: /motifs/0/up: expected a direction, got [0, 0]");
  EXPECT_EQ(message(R"([1])"),
            "bad.json: expected a style object {\"flourish\": 1, \"motifs\": [...]}, got an array "
            "of 1 value");
}

TEST(Styles, BadOrMissingStyleFilesAreInputErrors) {
  TempDir dir;
  MotifLibrary library(dir.path() / "library");
  fs::path bad = dir.write("library/styles/bad.json",
                           R"({"motifs": [{"file": "a.svg", "min": 1, "max": -3}]})");
  dir.write("library/styles/typo.json", R"({"motif": []})");
  Warnings warnings;
  auto message_of = [&](const std::string& style) -> std::string {
    Scene s = parse_scene(scene_with("\"style\": \"" + style + "\""), "s.json");
    try {
      scene_style(s, "s.json", dir.path());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message_of("bad"), bad.string() +
                                   ": /motifs/0/max: expected a number from 0 to "
                                   "1000000, got -3");
  EXPECT_NE(message_of("typo").find("typo.json: /motif: unknown key 'motif' (did you mean "
                                    "'motifs'?)"),
            std::string::npos)
      << message_of("typo");
  EXPECT_NE(message_of("nowhere.json").find("s.json: /style: style file not found"),
            std::string::npos);
}

TEST(LayOutScene, DefaultSceneLaysOutWithinItsRanges) {
  TempDir dir;
  MotifLibrary library(dir.path());
  SceneLayout r = lay_out_scene_file(std::nullopt);
  EXPECT_EQ(r.name, "default scene");
  ASSERT_FALSE(r.layout.proxies.empty());
  const double tolerance = 1e-9 * r.input.max_radius;
  for (const Proxy& p : r.layout.proxies) {
    EXPECT_GE(p.radius, r.input.min_radius - tolerance);
    EXPECT_LE(p.radius, r.input.max_radius + tolerance);
    EXPECT_NE(p.side, Side::none);
    ASSERT_TRUE(p.motif.has_value());  // one motif covers the whole range
    EXPECT_EQ(*p.motif, 0u);
  }
  // The style warning comes first, before the layout's own.
  ASSERT_FALSE(r.layout.warnings.empty());
  EXPECT_EQ(r.layout.warnings[0].code, "style-not-found");
  std::string summary = layout_summary(r);
  EXPECT_NE(summary.find("default scene: " + std::to_string(r.layout.proxies.size()) + " proxies"),
            std::string::npos)
      << summary;
  EXPECT_NE(
      summary.find("proxies per motif: #0 (no file) " + std::to_string(r.layout.proxies.size())),
      std::string::npos)
      << summary;
}

}  // namespace
}  // namespace flourish
