// Motif measurement against shapes whose ink is known: bounding circles about the anchor
// and coverage of the box.
#include "flourish/motif.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flourish/error.hpp"

namespace flourish {
namespace {

// One measuring cell of a 100-unit box, and its diagonal: the circle is found on the
// outside, within a cell's diagonal.
constexpr double kCell = 100.0 / 512.0;
constexpr double kDiagonal = kCell * 1.4142135623730951;

Motif motif(const std::string& body, const MotifOptions& options = {},
            const std::string& box = "viewBox='0 0 100 100'") {
  return read_motif("<svg xmlns='http://www.w3.org/2000/svg' " + box + ">" + body + "</svg>",
                    "m.svg", {}, options);
}

TEST(Motif, ASquaresCircleAndCoverage) {
  const Motif m = motif("<rect x='25' y='25' width='50' height='50'/>");
  EXPECT_EQ(m.width, 100.0);
  EXPECT_EQ(m.anchor, Vec2(50, 50));
  EXPECT_EQ(m.up, Vec2(0, -1));
  EXPECT_GE(m.radius, 25 * std::sqrt(2.0));
  EXPECT_LE(m.radius, 25 * std::sqrt(2.0) + kDiagonal);
  EXPECT_NEAR(m.coverage, 0.25, 1e-9);  // pixel-aligned edges: exact
}

TEST(Motif, ADiscAboutAnAnchorAtItsBase) {
  // A leaf-like motif grows from the bottom centre: its circle about that anchor reaches
  // the disc's top, 90 units up.
  const Motif m = motif("<circle cx='50' cy='50' r='40'/>", {.anchor = Vec2{0.5, 1.0}});
  EXPECT_GE(m.radius, 90.0 - 1e-9);
  EXPECT_LE(m.radius, 90.0 + kDiagonal);
  EXPECT_NEAR(m.coverage, std::numbers::pi * 0.16, 0.002);
  const Motif centred = motif("<circle cx='50' cy='50' r='40'/>");
  EXPECT_GE(centred.radius, 40.0 - 1e-9);
  EXPECT_LE(centred.radius, 40.0 + kDiagonal);
}

TEST(Motif, StandsOnAnAnchorAtItsBase) {
  // A disc resting on the box's bottom edge, anchored there: the smallest circle resting on
  // the anchor that holds it is the disc itself, diameter 80.
  const Motif m = motif("<circle cx='50' cy='60' r='40'/>", {.anchor = Vec2{0.5, 1.0}});
  EXPECT_GE(m.stand, 80.0 - 2.0);
  EXPECT_LE(m.stand, 80.0 + 2.0);
  // Standing makes it larger than centring it on that anchor (radius 80 about it).
  EXPECT_GT(2.0 / m.stand, 1.0 / m.radius);
  // Centred on its middle, ink lies on every side: it cannot stand.
  EXPECT_EQ(motif("<circle cx='50' cy='50' r='40'/>").stand, 0.0);
  // A stem drawn a little past the anchor still stands: the circle reaches the top of the
  // head, 87 units above the anchor (less the tolerance).
  const Motif stem = motif("<path d='M47 99 V40 H53 V99 Z'/><circle cx='50' cy='30' r='20'/>",
                           {.anchor = Vec2{0.5, 0.97}});
  EXPECT_GT(stem.stand, 87.0 - 2.0 * kStandTolerance * 100.0);
  EXPECT_LT(stem.stand, 87.0 + 1.0);
  // A small drawing on a large page is judged at its own size: a flat ellipse 20 x 12 resting
  // on the bottom edge needs, near its foot, a circle of x^2 / y -> 100 / 3 = 33.3 (less the
  // tolerance, a fraction of the ellipse, not of the page).
  const Motif sprout =
      motif("<ellipse cx='50' cy='94' rx='10' ry='6'/>", {.anchor = Vec2{0.5, 1.0}});
  EXPECT_GT(sprout.stand, 25.0);
  EXPECT_LT(sprout.stand, 33.4);
  // A dot on its centre anchor with a speck far above cannot stand: the dot lies below it.
  EXPECT_EQ(motif("<circle cx='50' cy='50' r='6'/><rect x='49' y='5' width='2' height='2'/>").stand,
            0.0);
}

TEST(Motif, StrokesGradientsAndTextAreInk) {
  // A stroked line: its ink is the stroke, as librsvg draws it.
  const Motif line = motif("<path d='M10 50 H90' stroke='#000' stroke-width='10'/>");
  EXPECT_NEAR(line.coverage, 0.08, 0.002);  // 80 x 10 of 100 x 100
  EXPECT_GE(line.radius, std::hypot(40.0, 5.0));
  const Motif faded = motif(
      "<defs><linearGradient id='g'><stop offset='0' stop-color='#000'/>"
      "<stop offset='1' stop-color='#000' stop-opacity='0'/></linearGradient></defs>"
      "<rect width='100' height='100' fill='url(#g)'/>");
  EXPECT_NEAR(faded.coverage, 0.5, 0.01);  // alpha falls from 1 to 0 across the box
  const Motif text = motif("<text x='10' y='70' font-family='DejaVu Sans' font-size='60'>A</text>");
  EXPECT_GT(text.coverage, 0.05);
  EXPECT_LT(text.coverage, 0.5);
}

TEST(Motif, TheBoxIsTheViewportAndNothingIsNoInk) {
  const Motif m = motif("", {}, "width='40mm' height='20mm' viewBox='0 0 40 20'");
  EXPECT_NEAR(m.width, 40 / 25.4 * 96, 1e-9);
  EXPECT_NEAR(m.height, 20 / 25.4 * 96, 1e-9);
  EXPECT_EQ(m.radius, 0.0);
  EXPECT_EQ(m.coverage, 0.0);
  EXPECT_THROW(motif("<rect width='1' height='1'/>", {}, ""), InputError);  // no size
  EXPECT_THROW(read_motif("<svg", "bad.svg", {}), InputError);
  EXPECT_THROW(load_motif("/no/such/motif.svg"), InputError);
}

}  // namespace
}  // namespace flourish
