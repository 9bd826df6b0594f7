// The SVG geometry reader against hand-computed geometry: path commands, arcs, transforms,
// units, viewports, use and symbols, the style cascade, layers, and its errors.
#include "flourish/svg.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "flourish/error.hpp"

namespace flourish::svg {
namespace {

constexpr double kEps = 1e-9;

void expect_point(Vec2 got, Vec2 want, double eps = kEps) {
  EXPECT_NEAR(got.x, want.x, eps) << "x of (" << got.x << ", " << got.y << ")";
  EXPECT_NEAR(got.y, want.y, eps) << "y of (" << got.x << ", " << got.y << ")";
}

// The point of segment `s` (starting at `from`) at parameter t.
Vec2 at(Vec2 from, const Segment& s, double t) {
  const double u = 1.0 - t;
  return u * u * u * from + 3.0 * u * u * t * s.c1 + 3.0 * u * t * t * s.c2 + t * t * t * s.to;
}

std::vector<Vec2> ends(const Subpath& s) {
  std::vector<Vec2> out{s.start};
  for (const Segment& seg : s.segments) out.push_back(seg.to);
  return out;
}

PathDataError path_error(std::string_view d) {
  try {
    parse_path_data(d);
  } catch (const PathDataError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for \"" << d << "\"";
  return {};
}

TEST(PathData, LinesAbsoluteAndRelative) {
  const Path p = parse_path_data("M10 20 L30 40 H50 V60 l-10 0 h-5 v5 Z");
  ASSERT_EQ(p.size(), 1u);
  const std::vector<Vec2> want{{10, 20}, {30, 40}, {50, 40}, {50, 60},
                               {40, 60}, {35, 60}, {35, 65}};
  ASSERT_EQ(ends(p[0]).size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) expect_point(ends(p[0])[i], want[i]);
  EXPECT_TRUE(p[0].closed);
  for (const Segment& s : p[0].segments) EXPECT_TRUE(s.line);
}

TEST(PathData, ImplicitRepeatsAfterMovetoAreLinetos) {
  const Path a = parse_path_data("M0 0 10 0 10 10");
  ASSERT_EQ(a[0].segments.size(), 2u);
  expect_point(a[0].segments[1].to, {10, 10});
  const Path b = parse_path_data("m1 1 2 2 3 0");  // relative: each pair from the last point
  expect_point(b[0].start, {1, 1});
  expect_point(b[0].segments[0].to, {3, 3});
  expect_point(b[0].segments[1].to, {6, 3});
  const Path c = parse_path_data("M0 0 L1 1 2 0 3 1");
  EXPECT_EQ(c[0].segments.size(), 3u);
}

TEST(PathData, CompactNumbers) {
  const Path p = parse_path_data("M.5.5L-.5-.5l1e-3,2E1 1.5e+1-2");
  expect_point(p[0].start, {0.5, 0.5});
  expect_point(p[0].segments[0].to, {-0.5, -0.5});
  expect_point(p[0].segments[1].to, {-0.499, 19.5});
  expect_point(p[0].segments[2].to, {14.501, 17.5});
}

TEST(PathData, CubicsAndTheSmoothReflection) {
  const Path p = parse_path_data("M0 0 C0 10 10 10 10 0 S20 -10 20 0 s5 5 10 0");
  ASSERT_EQ(p[0].segments.size(), 3u);
  expect_point(p[0].segments[1].c1, {10, -10});  // (10, 10) reflected about (10, 0)
  expect_point(p[0].segments[1].c2, {20, -10});
  expect_point(p[0].segments[2].c1, {20, 10});
  expect_point(p[0].segments[2].c2, {25, 5});
  expect_point(p[0].segments[2].to, {30, 0});
  // S after a non-cubic: the first control is the current point.
  const Path q = parse_path_data("M0 0 L5 5 S10 10 15 5");
  expect_point(q[0].segments[1].c1, {5, 5});
}

TEST(PathData, QuadraticsAreRaisedExactly) {
  const Path p = parse_path_data("M0 0 Q10 10 20 0 T40 0 t20 0");
  ASSERT_EQ(p[0].segments.size(), 3u);
  // A quadratic's midpoint is (p0 + 2q + p2) / 4.
  expect_point(at({0, 0}, p[0].segments[0], 0.5), {10, 5});
  expect_point(at({20, 0}, p[0].segments[1], 0.5), {30, -5});  // control (30, -10)
  expect_point(at({40, 0}, p[0].segments[2], 0.5), {50, 5});   // control (50, 10)
  // T after a non-quadratic: a straight line.
  const Path q = parse_path_data("M0 0 T10 0");
  for (double t : {0.25, 0.5, 0.75}) {
    const Vec2 v = at({0, 0}, q[0].segments[0], t);
    EXPECT_NEAR(v.y, 0.0, kEps);
    EXPECT_GT(v.x, 0.0);
    EXPECT_LT(v.x, 10.0);
  }
}

TEST(PathData, QuarterArcIsOnTheCircle) {
  const Path p = parse_path_data("M10 0 A10 10 0 0 1 0 10");
  for (const auto& line : flatten(p, 1e-3)) {
    for (Vec2 v : line) EXPECT_NEAR(glm::length(v), 10.0, 3e-3);
  }
  expect_point(p[0].segments.back().to, {0, 10});
  // Through (cos 45, sin 45) * 10 at the middle.
  expect_point(at({10, 0}, p[0].segments[0], 0.5), Vec2{1, 1} * (10 / std::sqrt(2.0)), 3e-3);
}

TEST(PathData, ArcFlagsWrittenTogetherAndRadiiTooSmall) {
  // Radius 1 cannot reach from (0, 0) to (2, 2): scaled up to sqrt 2 about (1, 1); sweep 1
  // turns through (2, 0).
  const Path p = parse_path_data("M0 0a1 1 0 012 2");
  bool through = false;
  for (const auto& line : flatten(p, 1e-4)) {
    for (Vec2 v : line) {
      EXPECT_NEAR(glm::length(v - Vec2{1, 1}), std::sqrt(2.0), 1e-3);
      through = through || glm::length(v - Vec2{2, 0}) < 1e-2;
    }
  }
  EXPECT_TRUE(through);
  expect_point(p[0].segments.back().to, {2, 2});
  // Large arc, sweep 0: the long way round from (0, 0) to (10, 0) on radius 10 ...
  const Path big = parse_path_data("M0 0 A10 10 0 1 0 10 0");
  double lowest = 0.0;
  for (const auto& line : flatten(big, 1e-3)) {
    for (Vec2 v : line) lowest = std::max(lowest, v.y);
  }
  // centre (5, 5 sqrt 3) below the chord: the far side reaches y = 5 sqrt 3 + 10.
  EXPECT_NEAR(lowest, 5 * std::sqrt(3.0) + 10, 1e-2);
}

TEST(PathData, DegenerateArcs) {
  const Path line = parse_path_data("M0 0 A0 5 0 0 1 10 0");
  ASSERT_EQ(line[0].segments.size(), 1u);
  EXPECT_TRUE(line[0].segments[0].line);
  const Path none = parse_path_data("M5 5 A3 3 0 0 1 5 5");
  EXPECT_TRUE(none[0].segments.empty());
  // Found by fuzzing: an end point so far away that the radius correction overflows. The
  // chord stands in for the arc (no NaN reaches the geometry).
  const Path huge = parse_path_data("M0 0a1 1 0 015e+155.1e-3");
  ASSERT_EQ(huge[0].segments.size(), 1u);
  EXPECT_TRUE(huge[0].segments[0].line);
  EXPECT_TRUE(std::isfinite(huge[0].segments[0].c1.x));
  const Path negative = parse_path_data("M10 0 A-10 -10 0 0 1 0 10");  // |r| is used
  expect_point(at({10, 0}, negative[0].segments[0], 0.5), Vec2{1, 1} * (10 / std::sqrt(2.0)), 3e-3);
}

TEST(PathData, DrawingAfterClosePathStartsAtTheClosedStart) {
  const Path p = parse_path_data("M10 10 l10 0 z l0 10 M50 50 h1 z m5 5 h1");
  ASSERT_EQ(p.size(), 4u);
  expect_point(p[1].start, {10, 10});
  expect_point(p[1].segments[0].to, {10, 20});
  expect_point(p[3].start, {55, 55});  // m after z: relative to the closed subpath's start
}

TEST(PathData, ErrorsGiveTheCharacterIndex) {
  EXPECT_EQ(path_error("L10 10").index, 0u);
  EXPECT_EQ(path_error("M10").index, 3u);
  EXPECT_EQ(path_error("M 10 10 X 5").index, 8u);
  EXPECT_EQ(path_error("M0 0 A1 1 0 2 1 5 5").index, 12u);
  EXPECT_EQ(path_error("M0 0 L 5,,5").index, 9u);
  EXPECT_NE(path_error("M0 0 L1e999 0").reason.find("number"), std::string::npos);
  EXPECT_TRUE(parse_path_data("").empty());
  EXPECT_TRUE(parse_path_data("  \n ").empty());
}

TEST(Transform, ListsComposeRightmostFirst) {
  expect_point(parse_transform("translate(10,20) scale(2)").apply({1, 1}), {12, 22});
  expect_point(parse_transform("scale(2) translate(10,20)").apply({1, 1}), {22, 42});
  expect_point(parse_transform("rotate(90 10 10)").apply({20, 10}), {10, 20});
  expect_point(parse_transform("rotate(90)").apply({1, 0}), {0, 1});
  expect_point(parse_transform("skewX(45)").apply({0, 10}), {10, 10});
  expect_point(parse_transform("skewY(45)").apply({10, 0}), {10, 10});
  expect_point(parse_transform("matrix(1 2 3 4 5 6)").apply({1, 1}), {9, 12});
  expect_point(parse_transform("translate(5)").apply({0, 0}), {5, 0});
  expect_point(parse_transform(" scale( 2 , 3 ) ,translate(1 1)").apply({0, 0}), {2, 3});
  expect_point(parse_transform("").apply({3, 4}), {3, 4});
  for (const char* bad : {"rotate(1 2)", "scale()", "foo(1)", "translate(1", "matrix(1 2 3)",
                          "translate(1,,2)", "scale(1,)"}) {
    EXPECT_THROW(parse_transform(bad), TransformError) << bad;
  }
}

Document read(const std::string& body, const std::string& root_attrs = "viewBox=\"0 0 100 100\"") {
  return read_svg(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" " +
          root_attrs + ">" + body + "</svg>",
      "test.svg");
}

std::string error_of(const std::string& body,
                     const std::string& root_attrs = "viewBox=\"0 0 100 100\"") {
  try {
    read(body, root_attrs);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << body;
  return {};
}

TEST(SvgReader, UnitsAndThePhysicalSize) {
  const Document d = read("<rect x='1in' y='2.54cm' width='72pt' height='6pc'/>",
                          "width='100mm' height='50mm' viewBox='0 0 100 50'");
  EXPECT_NEAR(d.width, 100, kEps);
  EXPECT_NEAR(d.height, 50, kEps);
  EXPECT_NEAR(d.width_px, 100 / 25.4 * 96, 1e-9);
  EXPECT_NEAR(d.height_px, 50 / 25.4 * 96, 1e-9);
  ASSERT_EQ(d.items.size(), 1u);
  const auto pts = ends(d.items[0].path[0]);
  expect_point(pts[0], {96, 96});
  expect_point(pts[2], {96 + 96, 96 + 96});
  const Document px = read("", "width='300' height='200'");
  EXPECT_EQ(px.width, 300);
  EXPECT_EQ(px.height_px, 200);
  EXPECT_NE(error_of("<rect width='10qq' height='1'/>").find("unknown unit \"qq\""),
            std::string::npos);
}

TEST(SvgReader, ViewBoxOriginIsTheCanvasOrigin) {
  const Document d = read("<circle cx='0' cy='0' r='10'/>", "viewBox='-50 -50 100 100'");
  expect_point(d.origin, {-50, -50});
  ASSERT_EQ(d.items.size(), 1u);
  expect_point(d.items[0].path[0].start, {60, 50});  // (0 + 10, 0) moved by (50, 50)
}

TEST(SvgReader, NestedTransformsApplyInsideOut) {
  const Document d = read(
      "<g transform='translate(10,0)'><g transform='scale(2)'>"
      "<rect x='1' y='1' width='1' height='1' transform='rotate(90 1 1)'/></g></g>");
  ASSERT_EQ(d.items.size(), 1u);
  // rect corner (2, 1) rotated about (1, 1) -> (1, 2), scaled -> (2, 4), moved -> (12, 4).
  expect_point(ends(d.items[0].path[0])[1], {12, 4});
  EXPECT_NEAR(d.items[0].stroke_width, 2.0, kEps);  // the stroke scales with the map
}

TEST(SvgReader, ShapesGiveTheirOutlines) {
  const Document d = read(
      "<rect x='10' y='10' width='40' height='20' rx='5'/>"
      "<ellipse cx='50' cy='50' rx='20' ry='10'/>"
      "<line x1='0' y1='0' x2='10' y2='5'/>"
      "<polyline points='0,0 10,0 10,10'/>"
      "<polygon points='0 0, 5 0 5 5'/>"
      "<rect width='0' height='10'/>");
  ASSERT_EQ(d.items.size(), 5u);  // the zero-width rect draws nothing
  const auto rect = flatten(d.items[0].path, 1e-3)[0];
  for (Vec2 v : rect) {
    EXPECT_GE(v.x, 10 - 1e-9);
    EXPECT_LE(v.x, 50 + 1e-9);
  }
  EXPECT_TRUE(d.items[0].path[0].closed);
  const auto ellipse = flatten(d.items[1].path, 1e-3);
  for (Vec2 v : ellipse[0]) {
    const Vec2 q = (v - Vec2{50, 50}) / Vec2{20, 10};
    EXPECT_NEAR(glm::length(q), 1.0, 1e-3);
  }
  expect_point(d.items[1].path[0].start, {70, 50});
  EXPECT_FALSE(d.items[3].path[0].closed);
  EXPECT_TRUE(d.items[4].path[0].closed);
  EXPECT_EQ(d.items[4].tag, "polygon");
  EXPECT_NE(error_of("<polygon points='0 0 5'/>").find("odd count"), std::string::npos);
}

TEST(SvgReader, UseSymbolAndNestedViewports) {
  const Document d = read(
      "<defs><rect id='r' width='10' height='10'/>"
      "<symbol id='s' viewBox='0 0 10 10'><rect width='10' height='10'/></symbol></defs>"
      "<use id='clone' xlink:href='#r' x='5' y='5' transform='translate(10 0)'/>"
      "<use href='#s' x='50' y='50' width='20' height='20'/>"
      "<svg x='0' y='80' width='40' height='20' viewBox='0 0 10 10'>"
      "<rect width='10' height='10'/></svg>");
  ASSERT_EQ(d.items.size(), 3u);
  EXPECT_EQ(d.items[0].id, "clone");
  expect_point(d.items[0].path[0].start, {15, 5});
  expect_point(ends(d.items[1].path[0])[2], {70, 70});  // the symbol scaled to 20 x 20
  // xMidYMid meet: 10 x 10 into 40 x 20 scales by 2 and centres: x from 10 to 30.
  expect_point(d.items[2].path[0].start, {10, 80});
  expect_point(ends(d.items[2].path[0])[2], {30, 100});
}

TEST(SvgReader, UseCyclesAndDeepNestingAreErrors) {
  EXPECT_NE(error_of("<g id='a'><use href='#b'/></g><g id='b'><use href='#a'/></g>").find("cycle"),
            std::string::npos);
  EXPECT_NE(error_of("<g id='a'><use href='#a'/></g>").find("holding it"), std::string::npos);
  EXPECT_NE(error_of("<use href='#root'/>", "id='root' viewBox='0 0 10 10'").find("holding it"),
            std::string::npos);
  std::string deep;
  for (int i = 0; i < 300; ++i) deep += "<g>";
  for (int i = 0; i < 300; ++i) deep += "</g>";
  EXPECT_NE(error_of(deep).find("nested more than 256"), std::string::npos);
  // A use chain that multiplies: 10 uses of 10 uses of ... of an empty group.
  std::string bomb = "<defs><g id='l0'/>";
  for (int level = 1; level <= 7; ++level) {
    bomb += "<g id='l" + std::to_string(level) + "'>";
    for (int k = 0; k < 10; ++k) bomb += "<use href='#l" + std::to_string(level - 1) + "'/>";
    bomb += "</g>";
  }
  bomb += "</defs><use href='#l7'/>";
  EXPECT_NE(error_of(bomb).find("more than 500,000 elements through <use>"), std::string::npos);
}

TEST(SvgReader, DisplayVisibilityAndTheStyleCascade) {
  const Document d = read(
      "<style>.red { fill: #f00 } #special { stroke: blue; stroke-width: 3 } rect.red { fill-rule: "
      "evenodd }</style>"
      "<g style='display:none'><rect width='1' height='1'/></g>"
      "<g visibility='hidden'><rect id='hidden' width='1' height='1'/>"
      "<rect id='shown' visibility='visible' width='1' height='1'/></g>"
      "<rect id='special' class='red' fill='green' width='1' height='1'/>"
      "<rect class='red' style='fill:none' width='1' height='1'/>"
      "<g fill='yellow' opacity='0.5'><circle r='1' opacity='0.5' fill-opacity='50%'/></g>");
  ASSERT_EQ(d.items.size(), 4u);
  EXPECT_EQ(d.items[0].id, "shown");
  EXPECT_EQ(d.items[1].fill, "#f00");  // the sheet beats the attribute
  EXPECT_EQ(d.items[1].stroke, "blue");
  EXPECT_NEAR(d.items[1].stroke_width, 3, kEps);
  EXPECT_EQ(d.items[1].fill_rule, FillRule::evenodd);
  EXPECT_EQ(d.items[2].fill, "none");  // the style attribute beats the sheet
  EXPECT_FALSE(d.items[2].filled());
  EXPECT_EQ(d.items[3].fill, "yellow");
  EXPECT_NEAR(d.items[3].opacity, 0.125, kEps);
}

TEST(SvgReader, InkscapeLayersAndIds) {
  const Document d = read(
      "<g inkscape:groupmode='layer' inkscape:label='curves' id='layer1'>"
      "<path id='curve1' d='M0 0 L10 10'/><g><path d='M1 1 L2 2'/></g></g>"
      "<g inkscape:groupmode='layer' id='layer2'><path d='M0 0 L1 0'/></g>"
      "<path d='M5 5 h1'/>");
  ASSERT_EQ(d.items.size(), 4u);
  EXPECT_EQ(d.layer_of(d.items[0]), "curves");
  EXPECT_EQ(d.items[0].id, "curve1");
  EXPECT_EQ(d.layer_of(d.items[1]), "curves");
  EXPECT_EQ(d.layer_of(d.items[2]), "layer2");  // no label: the id
  EXPECT_EQ(d.layer_of(d.items[3]), "");
}

TEST(SvgReader, MalformedInputNamesThePlace) {
  EXPECT_NE(error_of("<rect width='1'").find("line 1:"), std::string::npos);
  const std::string bad_d = error_of("\n<path id='p7' d='M0 0 L 1'/>");
  EXPECT_NE(bad_d.find("line 2:"), std::string::npos) << bad_d;
  EXPECT_NE(bad_d.find("id=\"p7\""), std::string::npos) << bad_d;
  EXPECT_NE(bad_d.find("character 8"), std::string::npos) << bad_d;
  EXPECT_THROW(read_svg("<html/>", "x.svg"), InputError);
  EXPECT_THROW(read_svg("", "x.svg"), InputError);
  EXPECT_THROW(read_svg(std::string("<svg>\0</svg>", 12), "x.svg"), InputError);
  EXPECT_NE(error_of("", "viewBox='0 0 0 10'").find("above zero"), std::string::npos);
  EXPECT_NE(error_of("<g transform='rotate(1 2)'/>").find("transform"), std::string::npos);
}

TEST(SvgReader, TheRootsStyleSwitchesAndClones) {
  // The root's presentation attributes start the cascade, as icon exporters rely on.
  const Document root = read("<path d='M0 0 H10'/>",
                             "viewBox='0 0 100 100' fill='none' stroke='#f00' stroke-width='4'");
  ASSERT_EQ(root.items.size(), 1u);
  EXPECT_EQ(root.items[0].fill, "none");
  EXPECT_EQ(root.items[0].stroke, "#f00");
  EXPECT_NEAR(root.items[0].stroke_width, 4, kEps);
  // A switch draws its first child whose conditions hold.
  const Document sw = read(
      "<switch><path id='other' systemLanguage='fr' d='M0 0 H1'/><path id='first' d='M0 0 H2'/>"
      "<path id='second' d='M0 0 H3'/></switch>");
  ASSERT_EQ(sw.items.size(), 1u);
  EXPECT_EQ(sw.items[0].id, "first");
  // A hidden clone draws nothing and renames nothing.
  const Document hid =
      read("<path id='p' d='M0 0 H1'/><use id='copy' href='#p' visibility='hidden'/>");
  ASSERT_EQ(hid.items.size(), 1u);
  EXPECT_EQ(hid.items[0].id, "p");
  // A use of an svg keeps that svg's own x and y.
  const Document usesvg = read(
      "<defs><svg id='s' x='30' y='30' width='20' height='20'><rect width='20' "
      "height='20'/></svg></defs>"
      "<use href='#s' x='5'/>");
  ASSERT_EQ(usesvg.items.size(), 1u);
  expect_point(usesvg.items[0].path[0].start, {35, 30});
}

TEST(SvgReader, UnsupportedElementsWarnOrFailWhenStrict) {
  const std::string body = "<foreignObject width='10' height='10'/><path d='M0 0 h1'/>";
  const Document d = read(body);
  EXPECT_EQ(d.items.size(), 1u);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].code, "svg-unsupported-element");
  EXPECT_NE(d.warnings[0].message.find("foreignObject"), std::string::npos);
  EXPECT_THROW(read_svg("<svg viewBox='0 0 1 1'>" + body + "</svg>", "x.svg", {.strict = true}),
               InputError);
}

// A style's invert: every paint colour becomes its complement, and stays vector.
// A style sheet is read and inverted as one text (every text and CDATA child, in order),
// split into blocks the same way, so inverting changes colours and nothing else: here a
// block left open, a second text child after a comment, and an element inside <style>.
TEST(InvertColours, AStyleSheetKeepsEverythingButItsColours) {
  const std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
  <style>.a { stroke-width: 7; stroke: #102030 } /* } */<b/>.b{fill:red;stroke-width:3<![CDATA[
  ;stroke:blue}]]> .c { stroke-width: 5 </style>
  <path class="a" d="M0 0L10 10"/><path class="b" d="M0 0L10 20"/><path class="c" d="M5 5L9 9"/>
</svg>)";
  const Document before = read_svg(svg, "s.svg");
  const std::string inverted = invert_colours(svg, "s.svg");
  const Document after = read_svg(inverted, "inverted.svg");
  ASSERT_EQ(before.items.size(), 3u);
  ASSERT_EQ(after.items.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(before.items[i].stroke_width, after.items[i].stroke_width) << i;
    EXPECT_EQ(before.items[i].path.size(), after.items[i].path.size()) << i;
  }
  EXPECT_EQ(before.items[0].stroke_width, 7.0);
  EXPECT_EQ(before.items[1].stroke_width, 3.0);
  EXPECT_EQ(before.items[2].stroke_width, 5.0);  // the block never closed
  EXPECT_EQ(after.items[0].stroke, "#efdfcf");
  EXPECT_EQ(after.items[1].fill, "#00ffff");
}

// A switch inside a child its outer switch does not choose: the outer one is reduced first,
// the child not chosen kept undrawn in a <defs> (a <use> may still name what it holds).
TEST(NormalizedSvg, NestedSwitchesReduceTopDown) {
  const std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">
  <switch><g systemLanguage="fr" id="fr"><switch><rect id="a" width="1" height="1"/>
  <circle r="1"/></switch></g><rect id="en" width="2" height="2"/></switch></svg>)";
  const std::string out = normalized_svg(svg, "s.svg");
  EXPECT_NE(out.find("<rect id=\"en\""), std::string::npos) << out;
  EXPECT_NE(out.find("<defs><g systemLanguage=\"fr\" id=\"fr\">"), std::string::npos) << out;
  const std::string fr = normalized_svg(svg, "s.svg", {.language = "fr"});
  EXPECT_NE(fr.find("<g id=\"fr\"><switch><rect id=\"a\""), std::string::npos) << fr;
  EXPECT_NE(fr.find("<defs><circle"), std::string::npos) << fr;
}

// At-rules nested past any real sheet are kept as they are, not followed (no deep recursion).
TEST(InvertColours, DeeplyNestedAtRulesAreKept) {
  std::string sheet;
  for (int i = 0; i < 100000; ++i) sheet += "@a{";
  const std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='4' height='4'><style>" +
                          sheet + "</style><rect width='4' height='4' fill='#000000'/></svg>";
  const std::string inverted = invert_colours(svg, "deep.svg");
  EXPECT_NE(inverted.find("#ffffff"), std::string::npos);
  EXPECT_EQ(read_svg(inverted, "deep.svg").items.size(), 1u);
}

TEST(InvertColours, HslIccMasksFiltersAndWhatIsNotAColour) {
  const std::string out = invert_colours(
      "<svg xmlns='http://www.w3.org/2000/svg'>"
      "<mask id='m'><rect width='9' height='9' fill='white'/><circle r='2'/></mask>"
      "<filter id='f'><feFlood/><feDiffuseLighting/></filter>"
      "<rect fill='hsl(120, 100%, 25%)' stroke='hsla(0deg 100% 50% / 0.5)' width='1' height='1'/>"
      "<rect fill='#ff0000 icc-color(sRGB, 1, 0, 0)' stroke='var(--ink)' width='1' height='1'/>"
      "<rect fill='rgb(nan, 0, 0)' stroke='rgb(1, 2, 3, 4, 5)' width='1' height='1'/></svg>",
      "m.svg");
  // Masks keep their luminance, and the default fill inside them stays black.
  EXPECT_NE(out.find("<mask id=\"m\" fill=\"#000000\" color=\"#000000\"><rect width=\"9\" "
                     "height=\"9\" fill=\"white\"/>"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("<feFlood flood-color=\"#ffffff\"/>"), std::string::npos) << out;
  EXPECT_NE(out.find("<feDiffuseLighting lighting-color=\"#000000\"/>"), std::string::npos) << out;
  EXPECT_NE(out.find("fill=\"#ff7fff\""), std::string::npos) << out;  // hsl(120,100%,25%) = #008000
  EXPECT_NE(out.find("stroke=\"rgba(0,255,255,0.5)\""), std::string::npos) << out;
  EXPECT_NE(out.find("fill=\"#00ffff icc-color(sRGB, 1, 0, 0)\""), std::string::npos) << out;
  EXPECT_NE(out.find("stroke=\"var(--ink)\""), std::string::npos) << out;
  // Not colours, left as they were (librsvg will say what it makes of them).
  EXPECT_NE(out.find("fill=\"rgb(nan, 0, 0)\""), std::string::npos) << out;
  EXPECT_NE(out.find("stroke=\"rgb(1, 2, 3, 4, 5)\""), std::string::npos) << out;
}

TEST(InvertColours, EveryWayOfGivingAColour) {
  const std::string out = invert_colours(
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>"
      "<style>.a { fill: #102030; stroke: rgb(255, 0, 0) } .b{stop-color:Navy!important}</style>"
      "<linearGradient id='g'><stop offset='0' stop-color='#abc'/><stop offset='1'/>"
      "</linearGradient>"
      "<rect class='a' width='5' height='5'/>"
      "<rect fill='white' stroke='none' width='1' height='1'/>"
      "<path style='fill:url(#g) #00ff00; stroke-width:2; stroke:rgba(0,0,255,0.5)' d='M0 0H1'/>"
      "<circle fill='url(#g)' color='#000000' r='1'/></svg>",
      "m.svg");
  EXPECT_NE(out.find(".a { fill:#efdfcf; stroke:#00ffff}"), std::string::npos) << out;
  EXPECT_NE(out.find("stop-color:#ffff7f !important"), std::string::npos) << out;
  EXPECT_NE(out.find("stop-color=\"#554433\""), std::string::npos) << out;
  EXPECT_NE(out.find("offset=\"1\" stop-color=\"#ffffff\""), std::string::npos) << out;
  EXPECT_NE(out.find("fill=\"#000000\" stroke=\"none\""), std::string::npos) << out;
  EXPECT_NE(out.find("fill:url(#g) #ff00ff"), std::string::npos) << out;
  EXPECT_NE(out.find("stroke-width:2"), std::string::npos) << out;
  EXPECT_NE(out.find("stroke:rgba(255,255,0,0.5)"), std::string::npos) << out;
  EXPECT_NE(out.find("fill=\"url(#g)\" color=\"#ffffff\""), std::string::npos) << out;
  // The initial fill (black) becomes white on the root; inverting twice gives the colours back.
  EXPECT_NE(out.find("fill=\"#ffffff\""), std::string::npos);
  const std::string twice = invert_colours(out, "m.svg");
  EXPECT_NE(twice.find(".a { fill:#102030; stroke:#ff0000}"), std::string::npos) << twice;
  EXPECT_NE(twice.find("stroke:rgba(0,0,255,0.5)"), std::string::npos) << twice;
  EXPECT_THROW(invert_colours("<svg><rect></svg>", "bad.svg"), InputError);
}

}  // namespace
}  // namespace flourish::svg

namespace flourish::svg {
namespace {

// How often the file's paths cross themselves, as the reader counts them against
// kMaxPathCrossings (a bound on librsvg's tessellation work).
std::size_t crossings_in(const std::string& body) {
  return read_svg(R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">)" + body +
                      "</svg>",
                  "x.svg")
      .crossings;
}

TEST(SvgReader, PathCrossingsAreCountedAsDrawn) {
  const std::string star = R"(d="M 50 0 L 79 90 L 2 35 L 98 35 L 21 90 Z")";
  EXPECT_EQ(crossings_in("<path " + star + "/>"), 5u);
  // Affine maps keep the count; touching ends and shared edges are no crossing.
  EXPECT_EQ(crossings_in(R"x(<path transform="matrix(3 1 -2 0.5 7 9)" )x" + star + "/>"), 5u);
  EXPECT_EQ(crossings_in(R"(<path d="M 0 0 L 50 0 L 50 50 Z M 50 0 L 100 0 L 50 50 Z"/>)"), 0u);
  // Two squares overlapping at a corner, in one path: their edges cross twice.
  EXPECT_EQ(crossings_in(R"(<path d="M 0 0 H 60 V 60 H 0 Z M 40 40 H 100 V 100 H 40 Z"/>)"), 2u);
  // Separate paths are tessellated apart: no crossing between them.
  EXPECT_EQ(
      crossings_in(R"(<path d="M 0 0 H 60 V 60 H 0 Z"/><path d="M 40 40 H 100 V 100 H 40 Z"/>)"),
      0u);
  // Each time a path is drawn counts, and so does a mask's, a pattern's or a marker's each
  // time it is drawn (a marker-mid at every vertex but the ends); a clip path's does not
  // (Cairo rasterises clips without tessellating them), nor what nothing draws.
  EXPECT_EQ(
      crossings_in(R"(<defs><path id="s" )" + star +
                   R"(/></defs><use href="#s"/><use href="#s" x="5"/><use href="#s" x="9"/>)"),
      15u);
  const std::string defs = "<defs><mask id='m'><path " + star + "/></mask><pattern id='p'><path " +
                           star + "/></pattern><clipPath id='c'><path " + star +
                           "/></clipPath><marker id='k'><path " + star + "/></marker></defs>";
  EXPECT_EQ(crossings_in(defs), 0u);
  EXPECT_EQ(crossings_in(defs + R"x(<rect width="9" height="9" mask="url(#m)"/>)x"
                                R"x(<g style="mask: url(#m)"><rect width="9" height="9"/></g>)x"
                                R"x(<rect width="9" height="9" fill="url(#p)"/>)x"
                                R"x(<rect width="9" height="9" clip-path="url(#c)"/>)x"),
            15u);
  EXPECT_EQ(crossings_in(defs + R"x(<g marker-mid="url(#k)">)x"
                                R"x(<polyline points="0,0 1,1 2,1.5 3,1.5 4,1 5,0"/></g>)x"),
            20u);
  // A pattern's own drawing may be another's (href), counted as drawn.
  EXPECT_EQ(crossings_in(defs + R"x(<pattern id="q" href="#p"/><circle r="5" fill="url(#q)"/>)x"),
            5u);
  // A hatching of long level strokes and a fine zigzag are counted exactly and quickly.
  std::string hatch = "M 0 0";
  for (int i = 0; i < 4000; ++i) hatch += " M 0 " + std::to_string(i * 0.025) + " H 100";
  EXPECT_EQ(crossings_in("<path d=\"" + hatch + "\"/>"), 0u);
  // 30 strokes down and 30 across, each a subpath (so each lies twice: drawn, and as the
  // line closing it): every one of their 900 crossings counts four times.
  std::string grid;
  for (int i = 0; i < 30; ++i) {
    const std::string at = std::to_string(1.5 + 3.2 * i);
    grid += " M " + at + " 0 V 100 M 0 " + at + " H 100";
  }
  EXPECT_EQ(crossings_in("<path d=\"" + grid + "\"/>"), 3600u);
  // Strokes lying on one another cross nowhere, however many; a scribble far out is counted.
  std::string overlap = "M 0 0";
  for (int i = 0; i < 200; ++i) overlap += i % 2 ? " L 0 0" : " L 100 0";
  EXPECT_EQ(crossings_in("<path d=\"" + overlap + "\"/>"), 0u);
  EXPECT_EQ(crossings_in(R"(<path d="M 1e30 0 L 3e30 2e30 L 3e30 0 L 1e30 2e30 Z"/>)"), 1u);
}

// Against a count of every pair, exact in integers, on random walks over a small lattice:
// crossings on the grid's cell edges and on the halving lines, touching ends, pieces on one
// another and several subpaths (each closed) are all met.
TEST(SvgReader, PathCrossingsMatchACountOfEveryPair) {
  unsigned seed = 12345;
  auto next = [&](int n) {
    seed = seed * 1103515245u + 12345u;
    return static_cast<int>((seed >> 8) % static_cast<unsigned>(n));
  };
  for (int trial = 0; trial < 300; ++trial) {
    const int side = 4 + next(30), count = 2 + next(120), subpaths = 1 + next(3);
    std::vector<std::vector<std::array<long long, 2>>> walks(subpaths);
    std::string d;
    for (auto& walk : walks) {
      for (int i = 0; i < count / subpaths + 1; ++i) walk.push_back({next(side), next(side)});
      d += " M " + std::to_string(walk[0][0]) + " " + std::to_string(walk[0][1]);
      for (std::size_t i = 1; i < walk.size(); ++i) {
        d += " L " + std::to_string(walk[i][0]) + " " + std::to_string(walk[i][1]);
      }
    }
    using Piece = std::array<std::array<long long, 2>, 2>;
    std::vector<Piece> pieces;
    for (const auto& walk : walks) {
      for (std::size_t i = 0; i < walk.size(); ++i) {
        const auto& a = walk[i];
        const auto& b = walk[(i + 1) % walk.size()];
        if (a != b) pieces.push_back({a, b});
      }
    }
    auto orient = [](const std::array<long long, 2>& p, const std::array<long long, 2>& q,
                     const std::array<long long, 2>& r) {
      const long long v = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
      return (v > 0) - (v < 0);
    };
    std::size_t expected = 0;
    for (std::size_t u = 0; u < pieces.size(); ++u) {
      for (std::size_t v = u + 1; v < pieces.size(); ++v) {
        const Piece &s = pieces[u], &t = pieces[v];
        if (orient(s[0], s[1], t[0]) * orient(s[0], s[1], t[1]) < 0 &&
            orient(t[0], t[1], s[0]) * orient(t[0], t[1], s[1]) < 0) {
          ++expected;
        }
      }
    }
    ASSERT_EQ(crossings_in("<path d=\"" + d + "\"/>"), expected) << d;
  }
}

}  // namespace
}  // namespace flourish::svg
