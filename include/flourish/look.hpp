// How an ornament is shown, one name per concept for the scene, the composer and the command:
// the canvas's unit, how a curve is drawn, how an element fits its proxy, and the layers (one
// table: their order, their names in scenes, on the command line and in SVG output, and
// which the scene switches). Plain values, no I/O.
#pragma once

#include <string_view>

namespace flourish {

// The physical size of one canvas unit: px (at the canvas's dpi), mm, in or pt.
enum class CanvasUnit { px, mm, in, pt };
// A curve drawn as a stroke, as its sample points, or not at all (hidden curves are no
// obstacle either).
enum class CurveDisplay { solid, points, hidden };
// An element in its proxy: its bounding circle inside the proxy (contain), or its box on the
// proxy's 2r square (square, the thesis's texture quads).
enum class Fit { contain, square };

// Which of the switchable layers are shown (SCENE.md's `show`).
struct Show {
  bool elements = true;
  bool curve = true;
  bool control_points = false;
  bool proxies = false;
  bool normals = false;
  bool grid = false;
  bool no_draw = false;
  bool operator==(const Show&) const = default;
};

enum class Layer {
  background,
  artwork,
  elements,
  curve,
  no_draw,
  proxies,
  normals,
  control_points,
  grid
};

struct LayerInfo {
  Layer layer;
  std::string_view key;    // the scene's `show` key; on the command line with '-' for '_'
  std::string_view label;  // the Inkscape layer's label in SVG output
  bool Show::*flag;        // where Show switches it; null: always drawn
  int scene_order;         // its place among SCENE.md's `show` keys; -1: not one
};

// Bottom to top.
inline constexpr LayerInfo kLayers[] = {
    {Layer::background, "background", "background", nullptr, -1},
    {Layer::artwork, "artwork", "artwork", nullptr, -1},
    {Layer::elements, "elements", "elements", &Show::elements, 0},
    {Layer::curve, "curve", "curve", &Show::curve, 1},
    {Layer::no_draw, "no_draw", "no-draw", &Show::no_draw, 6},
    {Layer::proxies, "proxies", "proxies", &Show::proxies, 3},
    {Layer::normals, "normals", "normals", &Show::normals, 4},
    {Layer::control_points, "control_points", "control points", &Show::control_points, 2},
    {Layer::grid, "grid", "grid", &Show::grid, 5},
};
inline constexpr int kShowKeys = 7;

// Whether `show` shows `layer` (background and artwork always).
constexpr bool shown(const Show& show, const LayerInfo& layer) {
  return layer.flag == nullptr || show.*(layer.flag);
}

}  // namespace flourish
