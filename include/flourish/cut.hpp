// Cut output for laser cutters and vinyl cutters: every element's outline from its motif's
// vector geometry (never from pixels), unioned with Clipper so that nothing is cut twice,
// cleaned of features too small to cut, ordered for a short head travel, written as SVG.
//
// What a Cut holds, in millimetres on the page (y down, the page's top-left at 0, 0):
// - `cut`: closed contours, each a simple polygon (its first point not repeated), none
//   touching another; a contour inside another comes before it; between pieces, each next
//   piece is the nearest to where the head stands;
// - `score`: open polylines (the curve's centre line when asked);
// - everything inside the page.
// No Clipper type appears here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "flourish/geometry.hpp"
#include "flourish/scene.hpp"
#include "flourish/svg.hpp"
#include "flourish/warning.hpp"

namespace flourish {

// A motif as the cut takes it: its geometry as flourish's SVG reader gives it, and the map
// from that document's coordinates to the motif's box (the viewBox fitted to its viewport).
struct CutMotif {
  std::string name;  // for messages
  svg::Document geometry;
  svg::Affine to_box{};
};

// One element: its motif and the map from the motif's box to the canvas (element_transform).
struct CutElement {
  std::size_t motif = 0;
  svg::Affine transform{};
};

// A structural curve as drawn: its polyline in canvas units and its stroke's full width.
struct CutCurve {
  std::vector<Vec2> polyline;
  double width = 0.0;
  bool closed = false;
  bool drawn = true;  // false for a hidden curve, which is not cut
};

struct CutInput {
  std::string name = "cut";  // the scene, as messages name it
  double width = 0.0;        // the canvas, in its units
  double height = 0.0;
  double mm_per_unit = 1.0;  // its physical scale
  std::vector<CutMotif> motifs;
  std::vector<CutElement> elements;
  std::vector<CutCurve> curves;
  CutSettings settings;
};

struct Cut {
  double width = 0.0;  // the page, mm
  double height = 0.0;
  std::vector<std::vector<Vec2>> cut;
  std::vector<std::vector<Vec2>> score;
  // engrave_detail: regions to engrave, each its outer contour and its holes (filled even-odd):
  // the elements' inner detail, inside the pieces.
  std::vector<std::vector<std::vector<Vec2>>> engrave;
  // The head's travel between contours (mm), in the order the union gave them and as
  // ordered: what the nearest-neighbour order saves.
  double travel_unordered = 0.0;
  double travel = 0.0;
  // For a vinyl cutter: how far (mm) each contour's path runs on past its start, over its
  // first edges, so that the blade's cut closes (0: paths end where they start, as a laser
  // wants).
  double overlap = 0.0;
  bool mirrored = false;  // cut.mirror: left and right exchanged
  Warnings warnings;      // codes cut-*: text not cut, slivers removed, islands dropped
};

// A vinyl cut's overlap: half a millimetre, the length vinyl cutters' own "overcut" uses.
inline constexpr double kVinylOverlap = 0.5;

// The points of `contour` (closed) from its first onwards for `length` mm: the tail a vinyl
// path runs on by (the last point on an edge, where the length ends).
std::vector<Vec2> overlap_tail(const std::vector<Vec2>& contour, double length);

// The cut of `input` in its settings' mode. Throws InputError (naming the motif) for a motif
// whose geometry cannot be outlined, and for settings the page cannot hold (a frame wider
// than half the page).
Cut make_cut(const CutInput& input);

// The cut as an SVG for a cutter's software: width and height in mm with a viewBox of the
// same numbers; each contour closed by Z, or, with an overlap, run on past its start (the
// blade closes its cut) without Z; only layer groups at the top (ENGRAVE, SCORE, CUT, in that
// order), each path unfilled with a hairline stroke of 0.025 mm in the layer's pure colour (CUT
// #ff0000, SCORE #0000ff); no transform, use, text, clip or gradient anywhere. `title` names the
// design.
std::string cut_svg(const Cut& cut, const std::string& title);

// The cut as DXF release 12 (AC1009, which every cutter's software reads): the same contours
// as closed POLYLINEs on layer CUT and the score lines as open ones on SCORE, in millimetres
// (R12 has no unit header; millimetres are the convention), y up as CAD expects. Numbers have
// six significant digits (libdime's): a micrometre on a page under 100 mm, 10 on one under a
// metre. Throws std::runtime_error when libdime cannot write.
std::string cut_dxf(const Cut& cut);

}  // namespace flourish
