// Composition: a laid-out ornament drawn with Cairo, layer by layer, into SVG, PDF or PNG.
// In SVG each layer is an Inkscape layer (<g inkscape:groupmode="layer"
// inkscape:label="elements">), the ones not shown present with display:none, so the file
// opened in Inkscape is the thesis's buffer window; PDF and PNG hold the shown layers.
// Layers, bottom to top: background, artwork, elements,
// curve, no-draw regions, proxies with their centres, normals, control points, a 10 x 10
// grid. Each distinct motif is drawn once (a Cairo recording surface) and reused by every
// element that shows it. No Cairo or librsvg type appears here.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flourish/artwork.hpp"
#include "flourish/layout.hpp"
#include "flourish/look.hpp"
#include "flourish/motif.hpp"
#include "flourish/svg.hpp"

namespace flourish {

enum class RenderFormat { svg, pdf, png };

// How a curve is drawn: SCENE.md's display, width, colour and outline.
struct CurveLook {
  CurveDisplay display = CurveDisplay::solid;
  double width = 3.0;
  std::string color = "#000000";
  bool outline = false;
  double outline_width = 2.0;
  std::string outline_color = "#ff8800";
  std::vector<Vec2> control_points;
};

// Everything a render needs, in canvas units.
struct Drawing {
  double width = 0.0;  // the canvas
  double height = 0.0;
  // The canvas's top-left corner in the drawing it came from (Project::origin), where
  // render_elements() puts the elements.
  Vec2 origin{};
  double width_pt = 0.0;  // its physical size in points (1/72 in)
  double height_pt = 0.0;
  // The unit of the SVG's width and height (the canvas's own; the size is width_pt either way).
  CanvasUnit unit = CanvasUnit::pt;
  std::string background = "#ffffff";
  std::vector<Artwork> artworks;
  // Motif i is what Proxy::motif == i shows; none: the element is not drawn.
  std::vector<std::optional<Motif>> motifs;
  Fit fit = Fit::contain;
  bool invert = false;  // the elements' colours inverted (svg::invert_colours)
  const Layout* layout = nullptr;
  std::vector<CurveLook> curves;           // one per layout curve
  std::vector<std::vector<Vec2>> no_draw;  // the scene's no-draw polygons
  Show show;
  std::string title;  // the PDF's title
  // Lines drawn over everything in PNG and PDF, in canvas units: a cut's contours over the
  // ornament, as a person checks a cut file before cutting (flourish cut -o proof.png).
  std::vector<std::vector<Vec2>> cut_lines;
};

struct RenderOptions {
  double dpi = 96.0;  // PNG pixels per inch, > 0
  // Told the fraction done (0 to 1, at most once a percent) as motifs are drawn and
  // elements placed, and 1 at the end in any case; empty: nothing is told.
  std::function<void(double)> progress{};
  // The PDF's creation date, in seconds since 1970 UTC (the command passes
  // SOURCE_DATE_EPOCH, the reproducible-builds convention); none: the PDF has no date, so
  // that the same scene gives the same bytes.
  std::optional<std::int64_t> created{};  // 0 to kLastPdfSecond, else an InputError
};

// The last second a PDF date can hold: 9999-12-31T23:59:59Z.
inline constexpr std::int64_t kLastPdfSecond = 253402300799;

// The file's bytes. Throws InputError when a motif or artwork cannot be drawn or a PNG would
// be too large (over 32767 pixels a side or 400 million in all: lower the dpi), and
// std::runtime_error when Cairo cannot make the surface (memory).
std::string render(const Drawing& drawing, RenderFormat format, const RenderOptions& options);

// The elements alone, to be spliced into the drawing the canvas came from (the Inkscape
// effect does): an SVG document of that drawing's size and viewBox whose <defs> hold each
// motif drawn once and whose one group, <g id="PREFIXornament">, holds a <use> per element,
// in the drawing's user units from its origin (Drawing::origin), not clipped to the canvas.
// Every id in it begins with `prefix`. Throws as render() does.
std::string render_elements(const Drawing& drawing, const std::string& prefix);

// Keeps the messages that librsvg, Pango and GLib log (a font Cairo cannot scale, a CSS rule
// librsvg skips) off stderr for the rest of the process: those drawing artwork become layout
// warnings, the rest are dropped. It sets GLib's log writer, which a process may set once,
// so a program with its own GLib log writer does not call it (its messages then go there).
// Without it the library still keeps the messages GLib logs through its older, per-domain
// handlers for those libraries' domains.
void keep_library_logs();

// How an element of `motif` sits on a proxy of radius r with fit contain: standing on its
// anchor at the proxy's edge towards the curve (the circle of Motif::stand on the proxy, so
// the anchor touches the curve), unless centring it makes it larger by more than
// 1 / kStandPreference; then centred on its anchor (its bounding circle about the anchor on
// the proxy) or on its box's centre, whichever is larger. Scale 0: no ink, nothing drawn.
inline constexpr double kStandPreference = 1.15;
struct ElementFit {
  double scale = 0.0;  // box units to canvas units
  bool standing = false;
  Vec2 origin{};  // the box point on the proxy's centre (or, standing, on its edge)
};
// `may_stand` false: centred in any case (an element that cannot face its curve).
ElementFit contain_fit(const Motif& motif, double r, bool may_stand = true);
// How the element of `proxy` sits: as contain_fit, but standing only where it faces its
// curve (an along-curve proxy whose element is turned towards its foot, or a scattered
// one); an upright element beside a curve is centred. Standing, its anchor is on the curve's
// stroke (past the proxy's edge by the gap, or by what balancing shrank it).
ElementFit element_fit(const Drawing& drawing, const Proxy& proxy);
// The ink an element of `motif` covers on a proxy of radius 1 (it grows as r^2), as drawn with
// `fit`: MotifRange::ink for ink balance.
double element_ink(const Motif& motif, Fit fit);

// The map from the box of an element's motif (its CSS px) to the canvas: where render()
// draws it and cut outlines it; none when the element has no motif or no ink to fit.
std::optional<svg::Affine> element_transform(const Drawing& drawing, const Proxy& proxy);

// PNG pixels for a drawing at `dpi`: its physical size times the dpi, at least 1 a side.
std::pair<int, int> png_size(const Drawing& drawing, double dpi);

}  // namespace flourish
