// Guide drawings: an SVG drawn in Inkscape or Illustrator read as the plan of an ornament
// (SCENE.md, "Guide drawings"; docs/guides.md has the rules in full). Paths in a layer (or
// a group) whose name begins with "curve", or whose own id does, are structural curves, one
// per subpath, kept as drawn (one drawn without a stroke is a hidden curve); filled shapes in
// a layer or group named "no-draw" are no-draw polygons, one per subpath (a hole inside a
// shape is taken too); shapes in a layer or group whose name begins with "region" or "density"
// are the outlines of density regions, one per shape (its subpaths even-odd), which the
// settings name by id; every other visible element is artwork, which librsvg draws into the
// occupancy grid's raster. Coordinates are those of svg::Document: the viewBox's user units
// from its top-left corner.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "flourish/curve.hpp"
#include "flourish/svg.hpp"

namespace flourish::svg {

struct GuideCurve {
  std::string id;  // the element's id (or empty), for messages
  int line = 0;    // the element's line in the file
  std::vector<Bezier> beziers;
  bool closed = false;
  std::string stroke;  // its paint as drawn, for the curve layer
  double stroke_width = 1.0;
};

struct GuidePolygon {
  std::string id;
  int line = 0;
  std::vector<Vec2> points;  // flattened within kGuideTolerance
};

// Flattening tolerance for no-draw outlines, in document units; the scene's limits on
// no-draw polygons (docs/scene-reference.md).
inline constexpr double kGuideTolerance = 0.05;
inline constexpr std::size_t kMaxGuidePolygons = 1000;
inline constexpr std::size_t kMaxGuidePolygonPoints = 10000;

struct Guide {
  Document document;  // everything read, and the warnings
  std::vector<GuideCurve> curves;
  std::vector<GuidePolygon> no_draw;
  // Density regions' outlines, one per shape (its subpaths joined into one even-odd ring),
  // in drawing order; the settings' "regions" name them by id.
  std::vector<GuidePolygon> regions;
  std::size_t artwork_items = 0;  // visible elements that are neither curve nor no-draw
  std::size_t artwork_texts = 0;  // ... of which text
  // The guide without its curves, no-draw and regions layers: what librsvg draws as artwork. Empty
  // when there is no artwork.
  std::string artwork_svg;
};

// Elements chosen by id instead of by the naming rules (a selection in Inkscape): when either
// list is given (or by_id), the elements named in `curves` (or held by a group named there) are the
// curves, one per subpath; those in `no_draw` keep the ornament clear: a shape or path as the
// polygon of its area (filled or not), text, an image or a clone by its ink, as artwork;
// the rest of the drawing takes no part (it is neither an obstacle nor drawn as artwork).
// Every id must name a visible element of the drawing, and none may be in both lists.
struct GuideSelection {
  std::vector<std::string> curves;
  std::vector<std::string> no_draw;
  // Chosen by id even with both lists empty: nothing is a curve or keeps clear (a fill of the
  // whole page, whatever the drawing holds).
  bool by_id = false;
  // Shapes that are density regions' outlines besides those in a regions layer, chosen this
  // way or by the names; not in either list above.
  std::vector<std::string> regions{};

  bool empty() const { return !by_id && curves.empty() && no_draw.empty(); }
};

// Reads a guide. Throws InputError for malformed files; a guide without any curve is not an
// error here (scatter and fill need none): callers that need one say how to mark it
// (kHowToMarkCurves).
Guide read_guide(std::string_view text, const std::string& name, const ReadOptions& options = {},
                 const GuideSelection& selection = {});
Guide load_guide(const std::filesystem::path& path, const ReadOptions& options = {},
                 const GuideSelection& selection = {});

inline constexpr const char* kHowToMarkCurves =
    "put the structural curve's paths in a layer labelled \"curves\" (in Inkscape: Layer > "
    "Add Layer, then move the paths there with Shift+PgUp/PgDn), or give each an id starting "
    "with \"curve\" (Object > Object Properties)";

}  // namespace flourish::svg
