// Guide drawings end to end: curves, no-draw regions and artwork from SVG files as Inkscape
// and Illustrator write them, laid out around the artwork's ink; imported artwork in scenes.
#include "flourish/guide.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "flourish/error.hpp"
#include "flourish/project.hpp"
#include "geometry_oracle.hpp"
#include "temp_dir.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const fs::path kGuides = fs::path(FLOURISH_TEST_DATA) / "guides";

// The distance from p to cell (i, j) of the mask (0 inside it).
double cell_distance(const CoverageMask& m, int i, int j, Vec2 p) {
  const Vec2 lo = m.origin + Vec2{i, j} * m.cell, hi = lo + Vec2{m.cell, m.cell};
  const Vec2 q = glm::clamp(p, lo, hi);
  return glm::length(p - q);
}

std::size_t covered_cells(const CoverageMask& m) {
  std::size_t n = 0;
  for (std::uint8_t c : m.coverage) n += c > 0 ? 1 : 0;
  return n;
}

// No proxy disc reaches into a cell the artwork covers: checked cell by cell against a mask
// drawn afresh from the project's artwork.
void expect_clear_of_ink(const SceneLayout& result, const CoverageMask& ink) {
  ASSERT_GT(covered_cells(ink), 0u);
  for (const Proxy& p : result.layout.proxies) {
    const int i0 = std::max(0, static_cast<int>((p.center.x - p.radius) / ink.cell) - 1);
    const int i1 =
        std::min(ink.width - 1, static_cast<int>((p.center.x + p.radius) / ink.cell) + 1);
    const int j0 = std::max(0, static_cast<int>((p.center.y - p.radius) / ink.cell) - 1);
    const int j1 =
        std::min(ink.height - 1, static_cast<int>((p.center.y + p.radius) / ink.cell) + 1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        if (ink.coverage[static_cast<std::size_t>(j * ink.width + i)] == 0) continue;
        ASSERT_GE(cell_distance(ink, i, j, p.center), p.radius - 1e-6)
            << "proxy at (" << p.center.x << ", " << p.center.y << ") r " << p.radius
            << " reaches inked cell (" << i << ", " << j << ")";
      }
    }
  }
}

// A background rectangle drawn under a guide is artwork over the whole canvas: nothing can
// grow, and the person is told why (and how to give the colour instead).
TEST(Guide, ABackgroundRectangleIsSaidToLeaveNoRoom) {
  TempDir dir;
  // A 200 x 100 guide with one curve over a rectangle of `rect` as artwork.
  auto guide = [&](const std::string& name, const std::string& rect) {
    return dir.write(name, R"(<svg xmlns="http://www.w3.org/2000/svg"
        xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="200" height="100">
      <rect )" + rect + R"( fill="#fbf6ee"/>
      <g inkscape:groupmode="layer" inkscape:label="curves">
        <path d="M 20 50 C 80 10 120 90 180 50" fill="none" stroke="#000" stroke-width="2"/></g>
    </svg>)");
  };
  auto said = [](const SceneLayout& r) {
    bool found = false;
    for (const Warning& w : r.layout.warnings) found |= w.code == "artwork-covers-canvas";
    return found;
  };
  const SceneLayout covered = lay_out_input(guide("card.svg", R"(width="200" height="100")"), {});
  EXPECT_TRUE(covered.layout.proxies.empty());
  EXPECT_TRUE(said(covered));
  // Without it, the ornament grows, and nothing is said.
  const SceneLayout open = lay_out_input(guide("plain.svg", R"(width="30" height="20")"), {});
  EXPECT_GT(open.layout.proxies.size(), 5u);
  EXPECT_FALSE(said(open));
}

// The issue's end-to-end case: a curve, two no-draw polygons and a name in text (figure
// 7.1 D's "Zoë"), drawn in Inkscape.
TEST(Guide, InkscapeDrawingWithANameLaysOutAroundTheText) {
  const fs::path file = kGuides / "inkscape-name.svg";
  const Project project = open_input(file, {});
  EXPECT_EQ(project.kind, InputKind::guide);
  ASSERT_EQ(project.scene.curves.size(), 1u);
  EXPECT_EQ(project.scene.no_draw.size(), 2u);
  EXPECT_EQ(project.text_items, 1u);
  EXPECT_EQ(project.scene.canvas.width, 200.0);
  EXPECT_EQ(project.scene.canvas.height, 120.0);
  EXPECT_EQ(project.scene.canvas.unit, CanvasUnit::mm);  // 200mm over a 200-unit viewBox
  EXPECT_EQ(project.scene.curves[0].color, "#1a1a1a");
  EXPECT_NEAR(project.scene.curves[0].width, 0.8, 1e-12);
  // The curve is the drawn path: it starts at (12, 96) and ends at (188, 24).
  const Bezier& first = project.scene.curves[0].beziers.front();
  EXPECT_EQ(first[0], Vec2(12, 96));
  EXPECT_EQ(project.scene.curves[0].beziers.back()[3], Vec2(188, 24));

  // No radius given on a page in mm: radii in proportion to it (1/160 to 1/20 of its 120 mm
  // side), not 5 to 40 mm.
  EXPECT_DOUBLE_EQ(project.scene.min_radius, 0.75);
  EXPECT_DOUBLE_EQ(project.scene.max_radius, 6.0);
  // Given 5 to 40 mm, the large proxies grow out to the name.
  testing::TempDir dir;
  const fs::path settings =
      dir.write("settings.json", R"({"flourish": 1, "radius": {"min": 5, "max": 40}})");
  const SceneLayout result = lay_out_input(file, {.settings = settings});
  ASSERT_GT(result.layout.proxies.size(), 20u);
  ASSERT_TRUE(result.input.raster.has_value());

  // The text alone, drawn afresh: only the artwork layer is in the project's artwork.
  Warnings warnings;
  const CoverageMask ink = rasterize_artwork(project.artworks, 200, 120, 1.0, warnings);
  expect_clear_of_ink(result, ink);
  // The ink is where the text is (x from 76, baseline 106, 22 units tall), and nowhere else.
  for (int j = 0; j < ink.height; ++j) {
    for (int i = 0; i < ink.width; ++i) {
      if (ink.coverage[static_cast<std::size_t>(j * ink.width + i)] == 0) continue;
      EXPECT_GE(i, 75);
      EXPECT_LE(i, 130);
      EXPECT_GE(j, 84);
      EXPECT_LE(j, 107);
    }
  }
  // Proxies come close to the ink: the name shapes the layout rather than sitting in a hole.
  double nearest = 1e9;
  for (const Proxy& p : result.layout.proxies) {
    for (int j = 0; j < ink.height; ++j) {
      for (int i = 0; i < ink.width; ++i) {
        if (ink.coverage[static_cast<std::size_t>(j * ink.width + i)] == 0) continue;
        nearest = std::min(nearest, cell_distance(ink, i, j, p.center) - p.radius);
      }
    }
  }
  EXPECT_LT(nearest, 3.0);
  // And the no-draw polygons hold.
  for (const Proxy& p : result.layout.proxies) {
    for (const auto& poly : result.input.no_draw) {
      EXPECT_FALSE(testing::inside_even_odd(p.center, poly));
    }
  }
}

TEST(Guide, IllustratorLayersAreGroupsNamedByIdAndStyledByClass) {
  const Project p = open_input(kGuides / "illustrator.svg", {});
  ASSERT_EQ(p.scene.curves.size(), 1u);
  EXPECT_EQ(p.scene.curves[0].color, "#000000");  // .st0's stroke
  EXPECT_NEAR(p.scene.curves[0].width, 2.0, 1e-12);
  ASSERT_EQ(p.scene.no_draw.size(), 1u);
  EXPECT_EQ(p.scene.no_draw[0].size(), 4u);
  EXPECT_EQ(p.artwork_items, 1u);  // the logo's circle
  const SceneLayout r = lay_out_project(p, {});
  for (const Proxy& q : r.layout.proxies) {
    // The circle (120, 90) r 40 is artwork: the raster keeps proxies off it, to a cell.
    EXPECT_GE(glm::length(q.center - Vec2{120, 90}), q.radius + 40 - 1.5);
  }
}

TEST(Guide, CurvesByIdThroughClonesAndAnOffsetViewBox) {
  const Project p = open_input(kGuides / "curve-ids.svg", {});
  ASSERT_EQ(p.scene.curves.size(), 2u);
  // viewBox "-100 -50 ...": the canvas starts at (-100, -50). The template starts at (0, 0),
  // moved by translate(-60 60): (-60, 60) in the drawing, (40, 110) on the canvas.
  EXPECT_EQ(p.scene.curves[0].beziers.front()[0], Vec2(40, 110));
  // The second clone is also mirrored and moved down 100: its quadratic bulges down.
  EXPECT_EQ(p.scene.curves[1].beziers.front()[0], Vec2(40, 210));
  EXPECT_GT(p.scene.curves[1].beziers.front()[1].y, 210);
  EXPECT_LT(p.scene.curves[0].beziers.front()[1].y, 110);
  EXPECT_EQ(p.artwork_items, 1u);  // the grey square; the template in defs is not drawn
}

// A selection by id (Inkscape's, through --curves and --no-draw) replaces the naming rules:
// the layer named "curves" is ignored, a group's id selects what it holds (the nearest named
// group deciding), a filled shape keeps clear by its area and by its ink, an unfilled one and
// text by their ink; a clone's copy of a path is not the path; the rest takes no part.
TEST(Guide, ASelectionByIdReplacesTheNamingRules) {
  constexpr const char* kDrawing = R"x(<svg xmlns="http://www.w3.org/2000/svg"
      xmlns:xlink="http://www.w3.org/1999/xlink"
      xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="300" height="200">
    <rect id="page" width="300" height="200" fill="#eee"/>
    <g inkscape:groupmode="layer" inkscape:label="curves" id="layer1">
      <path id="named" d="M 10 10 L 290 10" stroke="#000"/>
    </g>
    <g id="pair" transform="translate(0 100)">
      <path id="upper" d="M 10 0 L 290 0" stroke="#000"/>
      <g id="inner"><path id="lower" d="M 10 50 L 290 50" stroke="#000"/>
        <rect id="block" x="20" y="60" width="10" height="10" fill="#000"/></g>
    </g>
    <use id="copy" xlink:href="#pair" transform="translate(0 20)"/>
    <rect id="frame" x="100" y="120" width="40" height="20" fill="none" stroke="#000"/>
    <text id="label" x="200" y="60" font-size="20">Hi</text>
    <use id="badge" xlink:href="#label" y="30"/>
    <path id="hidden" d="M 0 0 L 5 5" style="display:none"/>
  </svg>)x";
  svg::GuideSelection selection{{"pair", "hidden"}, {"inner", "frame", "label", "badge"}};
  const svg::Guide g = svg::read_guide(kDrawing, "sel.svg", {}, selection);
  // upper through its group; not "named" (the layer's name), not lower (its nearer group
  // "inner" is no-draw), not the clone's copies, not the hidden path (which adds nothing).
  ASSERT_EQ(g.curves.size(), 1u);
  EXPECT_EQ(g.curves[0].id, "upper");
  EXPECT_EQ(g.curves[0].beziers.front()[0], Vec2(10, 100));
  ASSERT_EQ(g.no_draw.size(), 1u);  // the filled block, by its area
  EXPECT_EQ(g.no_draw[0].id, "block");
  EXPECT_EQ(g.no_draw[0].points.size(), 4u);
  // By their ink: lower, block, frame, label and the clone of the label.
  EXPECT_EQ(g.artwork_items, 5u);
  EXPECT_EQ(g.artwork_texts, 2u);
  for (const char* hidden : {"id=\"page\" width=\"300\" height=\"200\" fill=\"#eee\" "
                             "style=\";visibility:hidden\"",
                             "id=\"layer1\" style=\";visibility:hidden\""}) {
    EXPECT_NE(g.artwork_svg.find(hidden), std::string::npos) << hidden << "\n" << g.artwork_svg;
  }
  EXPECT_NE(g.artwork_svg.find("id=\"badge\" xlink:href=\"#label\" y=\"30\" "
                               "style=\";visibility:visible\""),
            std::string::npos);

  // Chosen by id with nothing named: nothing takes part (a fill of the whole page).
  const svg::Guide none = svg::read_guide(kDrawing, "sel.svg", {}, {{}, {}, true});
  EXPECT_TRUE(none.curves.empty());
  EXPECT_TRUE(none.no_draw.empty());
  EXPECT_EQ(none.artwork_items, 0u);
  EXPECT_TRUE(none.artwork_svg.empty());
  // The clone's own id selects its copies.
  const svg::Guide copies = svg::read_guide(kDrawing, "sel.svg", {}, {{"copy"}, {}});
  ASSERT_EQ(copies.curves.size(), 3u);  // upper, lower and the block, as drawn by the clone
  EXPECT_EQ(copies.curves[0].beziers.front()[0], Vec2(10, 120));

  auto refused = [&](const svg::GuideSelection& s) {
    try {
      svg::read_guide(kDrawing, "sel.svg", {}, s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused({{"nope"}, {}}),
            "sel.svg: id \"nope\": selected as a curve, but no element of the drawing has this "
            "id");
  EXPECT_EQ(refused({{"upper"}, {"upper"}}),
            "sel.svg: id \"upper\": selected both as a curve and as a no-draw region; choose one");
  EXPECT_EQ(refused({{}, {""}}),
            "sel.svg: id \"\": selected as a no-draw region, but no element of the drawing has "
            "this id");
  // A selection is a guide's: a scene has no ids to select.
  OpenOptions o;
  o.selection = {{"upper"}, {}};
  EXPECT_THROW(open_scene(default_scene(), "scene.json", ".", o), InputError);
}

TEST(Guide, ClosedPathsAndArcsKeepTheirShape) {
  const Project p = open_input(kGuides / "closed-and-arcs.svg", {});
  ASSERT_EQ(p.scene.curves.size(), 2u);
  EXPECT_TRUE(p.scene.curves[0].closed);
  EXPECT_FALSE(p.scene.curves[1].closed);
  // 3in over 300 units: 0.96 px a unit, so px at 100 dpi.
  EXPECT_EQ(p.scene.canvas.unit, CanvasUnit::px);
  EXPECT_NEAR(p.scene.canvas.dpi, 100.0, 1e-9);
  const SceneLayout r = lay_out_project(p, {});
  const auto& circle = r.layout.sampled[0].polyline;
  EXPECT_EQ(circle.front(), circle.back());
  for (Vec2 v : circle) EXPECT_NEAR(glm::length(v - Vec2{150, 150}), 100.0, 0.05);
  for (Vec2 v : r.layout.sampled[1].polyline) {
    EXPECT_NEAR(glm::length(v - Vec2{150, 150}), 30.0, 0.02);
    EXPECT_LE(v.y, 150 + 1e-9);  // sweep 1 from (120, 150) to (180, 150): the upper half
  }
}

void expect_near(Vec2 got, Vec2 want, double eps = 1e-9) {
  EXPECT_NEAR(got.x, want.x, eps) << "(" << got.x << ", " << got.y << ")";
  EXPECT_NEAR(got.y, want.y, eps) << "(" << got.x << ", " << got.y << ")";
}

Vec2 start_of(const SceneCurve& c) { return c.beziers.front()[0]; }
Vec2 end_of(const SceneCurve& c) { return c.beziers.back()[3]; }

TEST(Guide, TransformsNestFromTheOutsideIn) {
  const Project p = open_input(kGuides / "transforms.svg", {});
  ASSERT_EQ(p.scene.curves.size(), 3u);
  // rotate(90) inside translate(100, 50): (10, 0) -> (0, 10) -> (100, 60).
  expect_near(start_of(p.scene.curves[0]), {100, 60});
  expect_near(end_of(p.scene.curves[0]), {100, 110});
  // skewX(45), then scale(2, 3), then the layer: (0, 10) -> (10, 10) -> (20, 30) -> (120, 80).
  expect_near(start_of(p.scene.curves[1]), {120, 80});
  expect_near(end_of(p.scene.curves[1]), {160, 80});
  // translate(100 100) first, then the matrix, then the layer: (0, 0) -> (100, 100) ->
  // (70, 70) -> (170, 120).
  expect_near(start_of(p.scene.curves[2]), {170, 120});
  expect_near(end_of(p.scene.curves[2]), {190, 140});
}

TEST(Guide, SymbolsAndNestedViewports) {
  const Project p = open_input(kGuides / "symbols.svg", {});
  ASSERT_EQ(p.scene.curves.size(), 2u);
  EXPECT_EQ(p.artwork_items, 0u);  // the use's id marks the symbol's content as a curve
  expect_near(start_of(p.scene.curves[0]), {50, 50});
  expect_near(end_of(p.scene.curves[0]), {150, 150});
  expect_near(start_of(p.scene.curves[1]), {200, 100});  // xMaxYMax slice
  expect_near(end_of(p.scene.curves[1]), {400, 100});
}

TEST(Guide, HiddenElementsAndStyleSheets) {
  const Project p = open_input(kGuides / "hidden-and-styles.svg", {});
  ASSERT_EQ(p.scene.curves.size(), 1u);  // display:none and visibility:hidden are not drawn
  EXPECT_EQ(p.scene.curves[0].color, "#0000ff");
  EXPECT_NEAR(p.scene.curves[0].width, 2.5, 1e-12);
  ASSERT_EQ(p.scene.no_draw.size(), 1u);  // the layer label's case does not matter
  EXPECT_EQ(p.scene.no_draw[0].size(), 4u);
  ASSERT_EQ(p.warnings.size(), 1u);  // the unfilled rect
  EXPECT_EQ(p.warnings[0].code, "guide-element-skipped");
  EXPECT_NE(p.warnings[0].message.find("has no fill"), std::string::npos);
  EXPECT_THROW(open_input(kGuides / "hidden-and-styles.svg", {.strict = true}), InputError);
}

TEST(Guide, LengthUnits) {
  const Project p = open_input(kGuides / "units.svg", {});
  EXPECT_EQ(p.scene.canvas.unit, CanvasUnit::px);
  EXPECT_NEAR(p.scene.canvas.dpi, 96.0, 1e-9);
  ASSERT_EQ(p.scene.curves.size(), 1u);
  expect_near(start_of(p.scene.curves[0]), {48, 96});
  expect_near(end_of(p.scene.curves[0]), {336, 96});
  ASSERT_EQ(p.scene.no_draw.size(), 1u);
  const Vec2 corner{10 * 96 / 25.4, 2 * 96 / 2.54};
  expect_near(p.scene.no_draw[0][0], corner);
  expect_near(p.scene.no_draw[0][2], corner + Vec2{48, 48});  // 36pt and 3pc are 48 px
}

// The reader's verdict and the artwork document agree: what is a curve or no-draw is never
// also drawn as artwork, and what is artwork is never left out of it.
TEST(Guide, CurvesAndNoDrawAreNeverArtworkAndArtworkIsAlwaysDrawn) {
  TempDir dir;
  const fs::path file = dir.write("g.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"
      xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" viewBox="0 0 400 300">
    <g id="Curves"><path d="M20 150 C 120 20 280 280 380 150" fill="none" stroke="#000" stroke-width="30"/></g>
    <g inkscape:groupmode="layer" inkscape:label="Art" id="no-draw"><circle cx="60" cy="60" r="20"/></g>
    <g inkscape:groupmode="layer" inkscape:label="Curves-extra" id="layer9"><path d="M20 280 H380" stroke="#000"/></g>
  </svg>)");
  const Project p = open_input(file, {});
  EXPECT_EQ(p.scene.curves.size(), 2u);  // any case, a group's id or a layer's label
  EXPECT_EQ(p.artwork_items, 1u);        // the circle: its layer is named by its label, "Art"
  ASSERT_EQ(p.artworks.size(), 1u);
  Warnings warnings;
  const CoverageMask m = rasterize_artwork(p.artworks, 400, 300, 1.0, warnings);
  EXPECT_GT(m.coverage[60 * 400 + 60], 0);    // the circle is drawn
  EXPECT_EQ(m.coverage[150 * 400 + 20], 0);   // the 30-wide curve stroke is not
  EXPECT_EQ(m.coverage[280 * 400 + 200], 0);  // nor the second curve
}

// Clones follow the same rule: a clone drawn outside the curves layer of a shape inside it
// is artwork, and drawn; a clone of a shape whose own id marks a curve is a curve, and not.
TEST(Guide, ClonesOfGeometryAreClassifiedAndDrawnAlike) {
  TempDir dir;
  const fs::path file = dir.write("g.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"
      xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" viewBox="0 0 400 300">
    <g inkscape:groupmode="layer" inkscape:label="curves">
      <path id="p" d="M20 150 H380" fill="none" stroke="#000" stroke-width="20"/>
    </g>
    <use href="#p" y="100"/>
    <path id="curve-b" d="M20 50 H380" fill="none" stroke="#000" stroke-width="20"/>
    <use href="#curve-b" id="copy" y="-40"/>
  </svg>)");
  const Project p = open_input(file, {});
  EXPECT_EQ(p.scene.curves.size(), 3u);  // p, curve-b and its clone
  EXPECT_EQ(p.artwork_items, 1u);        // the clone of p, below the layer
  Warnings warnings;
  const CoverageMask m = rasterize_artwork(p.artworks, 400, 300, 1.0, warnings);
  EXPECT_GT(m.coverage[250 * 400 + 200], 0);  // the clone of p, at y 250
  EXPECT_EQ(m.coverage[150 * 400 + 200], 0);  // p itself
  EXPECT_EQ(m.coverage[50 * 400 + 200], 0);   // curve-b
  EXPECT_EQ(m.coverage[10 * 400 + 200], 0);   // its clone
}

TEST(Guide, AWideDrawingsArtworkIsCoarsenedToFitCairo) {
  TempDir dir;
  const fs::path file =
      dir.write("wide.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100000 40">
    <path id="curve" d="M10 20 H99990" stroke="#000"/><rect x="50000" y="0" width="500" height="10"/></svg>)");
  OpenOptions o;
  o.settings = dir.write(
      "s.json",
      R"({"flourish": 1, "radius": {"min": 2, "max": 8}, "seeding": {"sample_distance": 50}})");
  const SceneLayout r = lay_out_input(file, o);
  ASSERT_TRUE(r.input.raster.has_value());
  EXPECT_LE(r.input.raster->width, 32767);
  bool said = false;
  for (const Warning& w : r.layout.warnings) said = said || w.code == "artwork-mask-coarse";
  EXPECT_TRUE(said);
}

// A settings file's style resolves against its own folder, not the drawing's.
TEST(Guide, SettingsStylesResolveBesideTheSettings) {
  TempDir dir;
  dir.write("settings/mine.json",
            R"({"flourish": 1, "motifs": [{"file": "m.svg", "min": 5, "max": 40}]})");
  const fs::path settings =
      dir.write("settings/s.json", R"({"flourish": 1, "style": "mine.json"})");
  OpenOptions o;
  o.settings = settings;
  EXPECT_NO_THROW(lay_out_input(kGuides / "closed-and-arcs.svg", o));
  // The settings' imports resolve there too.
  dir.write(
      "settings/bar.svg",
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><rect width="10" height="10"/></svg>)");
  o.settings = dir.write("settings/imp.json",
                         R"({"flourish": 1, "imports": [{"file": "bar.svg", "at": [5, 5]}]})");
  const Project imported = open_input(kGuides / "closed-and-arcs.svg", o);
  ASSERT_EQ(imported.artworks.size(), 1u);  // the drawing itself has no artwork
  EXPECT_EQ(imported.artworks[0].name, (dir.path() / "settings" / "bar.svg").string());
  // A style outside the settings' folder and the motif library is not read.
  dir.write("elsewhere/far.json", R"({"flourish": 1, "motifs": []})");
  o.settings =
      dir.write("settings/far.json", R"({"flourish": 1, "style": "../elsewhere/far.json"})");
  try {
    lay_out_input(kGuides / "closed-and-arcs.svg", o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), o.settings->string());
    EXPECT_NE(e.reason().find("outside the scene's folder"), std::string::npos) << e.what();
  }
}

TEST(Guide, WithoutACurveSaysHowToMarkOne) {
  const fs::path file = kGuides / "no-curve.svg";
  try {
    lay_out_input(file, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(e.reason().find("layer labelled \"curves\""), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("id starting with \"curve\""), std::string::npos) << e.what();
  }
  // Scatter needs no curve: the same drawing as artwork to fill around.
  TempDir dir;
  OpenOptions o;
  o.settings =
      dir.write("s.json", R"({"flourish": 1, "seeding": {"mode": "fill", "scatter_count": 50},
                                     "radius": {"min": 2, "max": 4}})");
  EXPECT_EQ(lay_out_input(file, o).layout.proxies.size(), 50u);
  EXPECT_NE(describe_input(file, {}).find("no curves marked"), std::string::npos);
}

TEST(Guide, SettingsGiveTheRestAndTheSeedOverrides) {
  TempDir dir;
  const fs::path settings = dir.write("s.json", R"({"flourish": 1, "seed": 5,
    "curves": [{"points": [[0, 0], [10, 10]]}],
    "radius": {"min": 3, "max": 9}, "seeding": {"group_sizes": [1, 0]}})");
  OpenOptions o;
  o.settings = settings;
  const SceneLayout a = lay_out_input(kGuides / "closed-and-arcs.svg", o);
  EXPECT_EQ(a.scene.seed, 5u);
  EXPECT_EQ(a.scene.curves.size(), 2u);  // the guide's, not the settings'
  bool replaced = false;
  for (const Warning& w : a.layout.warnings)
    replaced = replaced || w.code == "settings-geometry-replaced";
  EXPECT_TRUE(replaced);
  for (const Proxy& p : a.layout.proxies) {
    EXPECT_EQ(p.side, Side::left);
    EXPECT_LE(p.radius, 9.0);
  }
  o.seed = 77;
  EXPECT_EQ(lay_out_input(kGuides / "closed-and-arcs.svg", o).scene.seed, 77u);
  // A settings scene goes with a guide only.
  EXPECT_THROW(open_input(settings, o), InputError);
}

// Entities are never expanded: an external entity in a guide is left as its literal name,
// and no file it names is read.
TEST(Guide, ExternalEntitiesAreNotExpanded) {
  TempDir dir;
  dir.write("secret.txt", "TOP-SECRET");
  const fs::path guide = dir.write("g.svg", R"(<?xml version="1.0"?>
<!DOCTYPE svg [ <!ENTITY xxe SYSTEM "secret.txt"> ]>
<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <path id="curve" d="M10 50 L90 50" stroke="#000"/>
  <text x="10" y="90">&xxe;</text>
</svg>)");
  const Project p = open_input(guide, {});
  ASSERT_EQ(p.artworks.size(), 1u);
  EXPECT_EQ(p.artworks[0].svg.find("TOP-SECRET"), std::string::npos);
  EXPECT_EQ(p.artworks[0].svg.find("DOCTYPE"), std::string::npos);
  EXPECT_EQ(p.artworks[0].svg.find("ENTITY"), std::string::npos);
  EXPECT_NO_THROW(lay_out_project(p, {}));
}

TEST(Imports, ArtworkIsPlacedScaledAndTurnedAndKeptClearOf) {
  TempDir dir;
  // A 20 x 10 bar at the file's top-left corner.
  dir.write(
      "art/bar.svg",
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="40" height="20" viewBox="0 0 40 20"><rect width="20" height="10"/></svg>)");
  const fs::path scene =
      dir.write("scene.json", R"({"flourish": 1, "canvas": {"width": 200, "height": 200},
    "seeding": {"mode": "fill", "scatter_count": 400}, "radius": {"min": 2, "max": 6},
    "imports": [{"file": "art/bar.svg", "at": [100, 50], "scale": 2, "rotate": 90}]})");
  const SceneLayout r = lay_out_input(scene, {});
  ASSERT_TRUE(r.input.raster.has_value());
  // Scaled by 2 (40 x 20) then turned 90 degrees clockwise about `at`: x from 80 to 100,
  // y from 50 to 90.
  const CoverageMask& m = *r.input.raster;
  for (int j = 0; j < m.height; ++j) {
    for (int i = 0; i < m.width; ++i) {
      const bool ink = m.coverage[static_cast<std::size_t>(j * m.width + i)] > 0;
      const bool inside = i >= 80 && i < 100 && j >= 50 && j < 90;
      EXPECT_EQ(ink, inside) << i << ", " << j;
    }
  }
  expect_clear_of_ink(r, m);
}

TEST(Imports, OnlyFilesInTheScenesFolderAreRead) {
  TempDir dir;
  dir.write("outside.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"/>)");
  const fs::path scene =
      dir.write("sub/scene.json", R"({"flourish": 1, "imports": [{"file": "/etc/passwd"}],
    "curves": [{"points": [[0, 0], [10, 10]]}]})");
  EXPECT_THROW(lay_out_input(scene, {}), InputError);
  const fs::path up =
      dir.write("sub/up.json", R"({"flourish": 1, "imports": [{"file": "../outside.svg"}],
    "curves": [{"points": [[0, 0], [10, 10]]}]})");
  try {
    lay_out_input(up, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/imports/0/file");
    EXPECT_NE(e.reason().find("outside the scene's folder"), std::string::npos);
  }
}

}  // namespace
}  // namespace flourish
