// The composer: layers drawn in order into one Cairo context, motifs recorded once.
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>

#include "flourish/error.hpp"
#include "flourish/render.hpp"
#include "flourish/svg.hpp"
#include "render_detail.hpp"
#include "rsvg_library.hpp"

namespace flourish {
namespace {

struct SurfaceFree {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceFree>;
using Context = std::unique_ptr<cairo_t, ContextFree>;

struct Rgb {
  double r = 0, g = 0, b = 0;
};

// "#rrggbb" (the scene's colours are validated so); black otherwise.
Rgb rgb(const std::string& hex) {
  if (hex.size() != 7 || hex[0] != '#') return {};
  auto byte = [&](std::size_t i) { return std::stoi(hex.substr(i, 2), nullptr, 16) / 255.0; };
  try {
    return {byte(1), byte(3), byte(5)};
  } catch (const std::exception&) {
    return {};
  }
}

void set_colour(cairo_t* cr, const std::string& hex, double alpha = 1.0) {
  const Rgb c = rgb(hex);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Work done so far, told to RenderOptions::progress: one unit per motif drawn and per
// element placed, at most once per percent. The elements are work in SVG, which holds every
// layer, and elsewhere when they are shown.
class Progress {
 public:
  Progress(const Drawing& d, const RenderOptions& o, RenderFormat format)
      : report_(o.progress), total_(work(d, format)) {}
  void step() {
    if (!report_ || total_ <= 0.0) return;
    ++done_;
    const double f = std::min(1.0, done_ / total_);
    if (f - told_ >= 0.01 || f == 1.0) {
      told_ = f;
      report_(f);
    }
  }
  // Says the whole is done, if the steps have not (nothing to count, or less than counted).
  void finish() {
    if (report_ && told_ < 1.0) {
      told_ = 1.0;
      report_(1.0);
    }
  }

 private:
  static double work(const Drawing& d, RenderFormat format);
  const std::function<void(double)>& report_;
  double total_, done_ = 0.0, told_ = 0.0;
};

// What a motif is drawn from: its SVG, its colours inverted when the drawing asks.
Artwork motif_artwork(const Drawing& d, const Motif& m) {
  Artwork art;
  art.name = m.name;
  art.svg = d.invert ? svg::invert_colours(m.svg, m.name) : m.svg;
  art.base_dir = m.base_dir;
  art.width = m.width;
  art.height = m.height;
  return art;
}

// "2026-12-22T10:17:00Z" for seconds since 1970 UTC (RenderOptions::created).
std::string iso_date(std::int64_t seconds) {
  if (seconds < 0 || seconds > kLastPdfSecond) {
    throw InputError(
        "", "RenderOptions::created",
        "expected seconds since 1970 from 0 to 253402300799, got " + std::to_string(seconds));
  }
  namespace c = std::chrono;
  const c::sys_seconds time{c::seconds{seconds}};
  const c::sys_days day = c::floor<c::days>(time);
  const c::year_month_day date{day};
  const c::hh_mm_ss clock{time - day};
  char text[32];
  std::snprintf(text, sizeof text, "%04d-%02u-%02uT%02d:%02d:%02dZ", static_cast<int>(date.year()),
                static_cast<unsigned>(date.month()), static_cast<unsigned>(date.day()),
                static_cast<int>(clock.hours().count()), static_cast<int>(clock.minutes().count()),
                static_cast<int>(clock.seconds().count()));
  return text;
}

// One recording per motif, bounded by its box, so that every element showing it paints the
// same surface (PDF then holds it once, as a form).
std::vector<Surface> record_motifs(const Drawing& d, Progress& progress) {
  std::vector<Surface> out;
  for (const std::optional<Motif>& m : d.motifs) {
    if (!m) {
      out.emplace_back();
      continue;
    }
    const cairo_rectangle_t box{0.0, 0.0, m->width, m->height};
    Surface rec(cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &box));
    Context cr(cairo_create(rec.get()));
    detail::draw_svg(motif_artwork(d, *m), cr.get());
    out.push_back(std::move(rec));
    progress.step();
  }
  return out;
}

// How many of the SVG's document unit make a point.
double svg_units_per_point(CanvasUnit unit) {
  switch (unit) {
    case CanvasUnit::px:
      return 96.0 / 72.0;
    case CanvasUnit::mm:
      return 25.4 / 72.0;
    case CanvasUnit::in:
      return 1.0 / 72.0;
    default:
      return 1.0;
  }
}

cairo_svg_unit_t svg_unit(CanvasUnit unit) {
  switch (unit) {
    case CanvasUnit::px:
      return CAIRO_SVG_UNIT_PX;
    case CanvasUnit::mm:
      return CAIRO_SVG_UNIT_MM;
    case CanvasUnit::in:
      return CAIRO_SVG_UNIT_IN;
    default:
      return CAIRO_SVG_UNIT_PT;
  }
}

// Hairlines for the overlays: a thousandth of the canvas diagonal.
double hairline(const Drawing& d) { return std::hypot(d.width, d.height) / 1000.0; }

// Where a placed element's motif goes, as Cairo takes it (element_transform).
std::optional<cairo_matrix_t> element_matrix(const Drawing& d, const Proxy& p) {
  const std::optional<svg::Affine> m = element_transform(d, p);
  if (!m) return std::nullopt;
  cairo_matrix_t t;
  cairo_matrix_init(&t, m->a, m->b, m->c, m->d, m->e, m->f);
  return t;
}

struct Placed {
  cairo_surface_t* motif;
  cairo_matrix_t transform;
};

void paint_placed(cairo_t* cr, const Placed& e) {
  cairo_save(cr);
  cairo_transform(cr, &e.transform);
  cairo_set_source_surface(cr, e.motif, 0.0, 0.0);
  cairo_paint(cr);
  cairo_restore(cr);
}

// Elements painted in order, in nested groups of at most kFan for a vector surface. Cairo
// 1.16's PDF and SVG surfaces analyse a page by uniting every operation's extents into one
// region, whose cost grows with the region: one paint per element on the page made that
// quadratic in the number of elements (10,000 took 0.6 s, 40,000 minutes). A group is one
// operation on the page above it, so no region holds more than kFan elements' extents and
// the work is n log n; the order of painting, and so the picture, is the same.
constexpr std::size_t kFan = 64;

void paint_grouped(const Drawing& d, cairo_t* cr, std::span<const Placed> run) {
  if (run.size() <= kFan) {
    for (const Placed& e : run) paint_placed(cr, e);
    return;
  }
  std::size_t chunk = kFan;
  while (chunk * kFan < run.size()) chunk *= kFan;
  for (std::size_t s = 0; s < run.size(); s += chunk) {
    const std::span<const Placed> part = run.subspan(s, std::min(chunk, run.size() - s));
    if (part.size() == 1) {
      paint_placed(cr, part.front());
      continue;
    }
    const cairo_rectangle_t box{0.0, 0.0, d.width, d.height};
    Surface group(cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &box));
    {
      Context g(cairo_create(group.get()));
      paint_grouped(d, g.get(), part);
    }
    cairo_set_source_surface(cr, group.get(), 0.0, 0.0);
    cairo_paint(cr);
  }
}

void draw_elements(const Drawing& d, cairo_t* cr, const std::vector<Surface>& motifs,
                   Progress& progress, bool group) {
  std::vector<Placed> placed;
  placed.reserve(d.layout->proxies.size());
  for (const Proxy& p : d.layout->proxies) {
    progress.step();
    if (const std::optional<cairo_matrix_t> t = element_matrix(d, p)) {
      placed.push_back({motifs[*p.motif].get(), *t});
    }
  }
  if (group) {
    paint_grouped(d, cr, placed);
  } else {
    for (const Placed& e : placed) paint_placed(cr, e);
  }
}

void polyline_path(cairo_t* cr, const std::vector<Vec2>& pts) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i == 0) {
      cairo_move_to(cr, pts[i].x, pts[i].y);
    } else {
      cairo_line_to(cr, pts[i].x, pts[i].y);
    }
  }
}

// The curve as the layout's Bezier segments (its polyline for a layout made without them).
void curve_path(cairo_t* cr, const SampledCurve& s) {
  if (s.path.empty()) {
    polyline_path(cr, s.polyline);
    return;
  }
  cairo_move_to(cr, s.path.front()[0].x, s.path.front()[0].y);
  for (const Bezier& b : s.path) {
    cairo_curve_to(cr, b[1].x, b[1].y, b[2].x, b[2].y, b[3].x, b[3].y);
  }
  if (s.closed) cairo_close_path(cr);
}

// One curve in its look.
void draw_curve(const Drawing& d, cairo_t* cr, const CurveLook& look, const SampledCurve& s) {
  if (look.display == CurveDisplay::hidden) return;
  if (look.display == CurveDisplay::points) {
    set_colour(cr, look.color);
    for (Vec2 v : s.points) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, v.x, v.y, std::max(look.width, hairline(d)) / 2.0, 0.0, 2.0 * std::numbers::pi);
    }
    cairo_fill(cr);
    return;
  }
  if (look.outline) {
    curve_path(cr, s);
    set_colour(cr, look.outline_color);
    cairo_set_line_width(cr, look.width + 2.0 * look.outline_width);
    cairo_stroke(cr);
  }
  if (look.width > 0.0) {
    curve_path(cr, s);
    set_colour(cr, look.color);
    cairo_set_line_width(cr, look.width);
    cairo_stroke(cr);
  }
}

void draw_curves(const Drawing& d, cairo_t* cr) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // Each curve as it is, then under each map of the layout's symmetry (a mirrored half, a
  // band's neighbours).
  std::vector<Isometry> maps{Isometry{}};
  maps.insert(maps.end(), d.layout->symmetry.begin(), d.layout->symmetry.end());
  for (const Isometry& g : maps) {
    cairo_save(cr);
    cairo_matrix_t m;
    cairo_matrix_init(&m, g.linear[0][0], g.linear[0][1], g.linear[1][0], g.linear[1][1],
                      g.offset.x, g.offset.y);
    cairo_transform(cr, &m);
    for (std::size_t i = 0; i < d.curves.size() && i < d.layout->sampled.size(); ++i) {
      draw_curve(d, cr, d.curves[i], d.layout->sampled[i]);
    }
    cairo_restore(cr);
  }
}

void draw_no_draw(const Drawing& d, cairo_t* cr) {
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  for (const auto& poly : d.no_draw) {
    polyline_path(cr, poly);
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, 1.0, 0.0, 0.0, 0.35);
    cairo_fill(cr);
  }
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
}

void draw_proxies(const Drawing& d, cairo_t* cr) {
  const double w = hairline(d);
  cairo_set_line_width(cr, w);
  for (const Proxy& p : d.layout->proxies) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.center.x, p.center.y, p.radius, 0.0, 2.0 * std::numbers::pi);
  }
  cairo_set_source_rgba(cr, 0.0, 0.55, 0.25, 0.9);
  cairo_stroke(cr);
  for (const Proxy& p : d.layout->proxies) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.center.x, p.center.y, 1.5 * w, 0.0, 2.0 * std::numbers::pi);
  }
  cairo_fill(cr);
}

void draw_normals(const Drawing& d, cairo_t* cr) {
  cairo_set_line_width(cr, hairline(d));
  for (const Proxy& p : d.layout->proxies) {
    if (!p.foot) continue;
    cairo_move_to(cr, p.foot->x, p.foot->y);
    cairo_line_to(cr, p.center.x, p.center.y);
  }
  cairo_set_source_rgba(cr, 0.1, 0.3, 0.9, 0.9);
  cairo_stroke(cr);
}

void draw_control_points(const Drawing& d, cairo_t* cr) {
  const double h = 3.0 * hairline(d);
  for (const CurveLook& c : d.curves) {
    for (Vec2 v : c.control_points) cairo_rectangle(cr, v.x - h, v.y - h, 2.0 * h, 2.0 * h);
  }
  cairo_set_source_rgba(cr, 0.85, 0.1, 0.6, 1.0);
  cairo_fill(cr);
}

void draw_grid(const Drawing& d, cairo_t* cr) {
  cairo_set_line_width(cr, hairline(d));
  for (int k = 1; k < 10; ++k) {
    cairo_move_to(cr, d.width * k / 10.0, 0.0);
    cairo_line_to(cr, d.width * k / 10.0, d.height);
    cairo_move_to(cr, 0.0, d.height * k / 10.0);
    cairo_line_to(cr, d.width, d.height * k / 10.0);
  }
  cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.6);
  cairo_stroke(cr);
}

bool shown(const Drawing& d, Layer id) {
  for (const LayerInfo& layer : kLayers) {
    if (layer.layer == id) return flourish::shown(d.show, layer);
  }
  return false;
}

double Progress::work(const Drawing& d, RenderFormat format) {
  if (format != RenderFormat::svg && !shown(d, Layer::elements)) return 0.0;
  const auto motifs = std::count_if(d.motifs.begin(), d.motifs.end(),
                                    [](const std::optional<Motif>& m) { return m.has_value(); });
  return static_cast<double>(motifs) + static_cast<double>(d.layout ? d.layout->proxies.size() : 0);
}

// `group`: paint the elements in nested groups (Cairo's PDF surface, see paint_grouped).
void draw_layer(const Drawing& d, Layer id, cairo_t* cr, const std::vector<Surface>& motifs,
                Progress& progress, bool group) {
  if (id == Layer::background) {
    set_colour(cr, d.background);
    cairo_paint(cr);
    return;
  }
  if (id == Layer::artwork) {
    detail::SvgHandles handles;
    for (const Artwork& art : d.artworks) detail::draw_svg(art, cr, &handles);
    return;
  }
  if (!d.layout) return;
  switch (id) {
    case Layer::elements:
      draw_elements(d, cr, motifs, progress, group);
      break;
    case Layer::curve:
      draw_curves(d, cr);
      break;
    case Layer::no_draw:
      draw_no_draw(d, cr);
      break;
    case Layer::proxies:
      draw_proxies(d, cr);
      break;
    case Layer::normals:
      draw_normals(d, cr);
      break;
    case Layer::control_points:
      draw_control_points(d, cr);
      break;
    case Layer::grid:
      draw_grid(d, cr);
      break;
    default:
      break;
  }
}

void check(cairo_t* cr) {
  if (cairo_status(cr) == CAIRO_STATUS_INVALID_MATRIX) {
    // A canvas of 1e-300 units: its map to the page cannot be inverted in doubles.
    throw InputError("", "",
                     "cannot be drawn: its canvas is too small (or too large) for Cairo to map "
                     "onto the page");
  }
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("drawing failed: ") +
                             cairo_status_to_string(cairo_status(cr)));
  }
}

// The visible layers, in order, nothing outside the canvas.
void draw(const Drawing& d, cairo_t* cr, Progress& progress, bool group) {
  const std::vector<Surface> motifs =
      shown(d, Layer::elements) ? record_motifs(d, progress) : std::vector<Surface>{};
  cairo_rectangle(cr, 0.0, 0.0, d.width, d.height);
  cairo_clip(cr);
  for (const LayerInfo& layer : kLayers) {
    if (flourish::shown(d.show, layer)) draw_layer(d, layer.layer, cr, motifs, progress, group);
  }
  if (!d.cut_lines.empty()) {
    // Red lines a 900th of the canvas's diagonal wide (0.3 mm on A4), closed, over everything.
    cairo_set_line_width(cr, std::hypot(d.width, d.height) / 900.0);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const auto& line : d.cut_lines) {
      if (line.empty()) continue;
      cairo_move_to(cr, line[0].x, line[0].y);
      for (std::size_t k = 1; k < line.size(); ++k) cairo_line_to(cr, line[k].x, line[k].y);
      cairo_close_path(cr);
    }
    cairo_set_source_rgb(cr, 0.9, 0.0, 0.0);
    cairo_stroke(cr);
  }
  check(cr);
}

// An SVG document as Cairo writes it, `width` x `height` in `unit`, of what `paint` draws.
template <typename Paint>
std::string cairo_svg(double width, double height, cairo_svg_unit_t unit, Paint&& paint) {
  std::string text;
  {
    Surface surface(cairo_svg_surface_create_for_stream(append_to_string, &text, width, height));
    cairo_svg_surface_set_document_unit(surface.get(), unit);
    {
      Context cr(cairo_create(surface.get()));
      paint(cr.get());
      check(cr.get());
    }
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(std::string("cannot write the SVG: ") +
                               cairo_status_to_string(cairo_surface_status(surface.get())));
    }
  }
  return text;
}

// The elements layer: each motif drawn once (by librsvg, into Cairo's SVG; clipped to its
// box by instances_layer, as PDF and PNG clip it) and a <use> of it per element, written as
// text. Painting the elements through Cairo instead wrote the same <use>s, but Cairo's page
// analysis made that quadratic in the number of elements (see paint_grouped), and grouping
// would have hidden the elements in nested definitions where a designer cannot select them.
svg::LayerPieces elements_svg(const Drawing& d, double scale, const std::string& prefix,
                              Progress& progress, bool clip = true) {
  std::vector<bool> used(d.motifs.size(), false);
  std::vector<svg::Instance> instances;
  instances.reserve(d.layout->proxies.size());
  for (const Proxy& p : d.layout->proxies) {
    progress.step();
    const std::optional<cairo_matrix_t> t = element_matrix(d, p);
    if (!t) continue;
    used[*p.motif] = true;
    instances.push_back({*p.motif,
                         {scale * t->xx, scale * t->yx, scale * t->xy, scale * t->yy, scale * t->x0,
                          scale * t->y0}});
  }
  std::vector<svg::MotifDocument> motifs(d.motifs.size());
  for (std::size_t k = 0; k < d.motifs.size(); ++k) {
    if (!d.motifs[k]) continue;
    progress.step();
    if (!used[k]) continue;
    const Motif& m = *d.motifs[k];
    motifs[k] = {m.name,
                 cairo_svg(m.width, m.height, CAIRO_SVG_UNIT_USER,
                           [&](cairo_t* cr) { detail::draw_svg(motif_artwork(d, m), cr); }),
                 m.width, m.height};
  }
  return svg::instances_layer(motifs, instances, d.width * scale, d.height * scale, prefix, clip);
}

// An SVG document of the canvas, as render_svg's layers are: `paint` draws in canvas units,
// clipped to the canvas.
std::string canvas_svg(const Drawing& d, const std::function<void(cairo_t*)>& paint) {
  const double per_pt = svg_units_per_point(d.unit);
  return cairo_svg(d.width_pt * per_pt, d.height_pt * per_pt, svg_unit(d.unit), [&](cairo_t* cr) {
    cairo_scale(cr, d.width_pt * per_pt / d.width, d.height_pt * per_pt / d.height);
    cairo_rectangle(cr, 0.0, 0.0, d.width, d.height);
    cairo_clip(cr);
    paint(cr);
  });
}

// Each layer, shown or not, a layer of one SVG (svg::merge_layers). Cairo draws every layer
// but two, which are written as text: the elements (elements_svg) and the proxies, as
// <circle>s, which Cairo would write as four Bezier segments each at five times the size.
// Both hold an element per proxy; as text, a million of them take seconds, not minutes.
std::string render_svg(const Drawing& d, Progress& progress) {
  // Cairo writes the surface's size with the document unit's name as given, so the size is
  // given in that unit: the SVG is w mm wide for an mm canvas, its user unit a mm.
  const double per_pt = svg_units_per_point(d.unit);
  const double scale = d.width_pt * per_pt / d.width;  // document units a canvas unit
  std::vector<svg::LayerDocument> layers;
  for (const LayerInfo& layer : kLayers) {
    const Layer id = layer.layer;
    svg::LayerDocument doc;
    doc.label = layer.label;
    doc.visible = flourish::shown(d.show, layer);
    const std::string prefix = svg::layer_prefix(layers.size());
    if (id == Layer::artwork) {
      // The person's own drawing as they drew it (text stays text), not as Cairo would
      // redraw it (glyph outlines): svg::artwork_layer.
      std::vector<svg::ArtworkCopy> copies;
      for (const Artwork& art : d.artworks) {
        const svg::Affine m = svg::Affine{scale, 0, 0, scale, 0, 0} * art.to_canvas;
        svg::ArtworkCopy copy{
            art.name, art.svg, art.width, art.height, {m.a, m.b, m.c, m.d, m.e, m.f}, art.base_dir};
        copy.drawn = [&d, &art] {
          return canvas_svg(d, [&](cairo_t* cr) { detail::draw_svg(art, cr); });
        };
        copies.push_back(std::move(copy));
      }
      doc.pieces = svg::artwork_layer(copies, prefix);
    } else if (d.layout && id == Layer::elements) {
      doc.pieces = elements_svg(d, scale, prefix, progress);
    } else if (d.layout && id == Layer::proxies) {
      std::vector<svg::Circle> circles;
      circles.reserve(d.layout->proxies.size());
      for (const Proxy& p : d.layout->proxies) {
        circles.push_back({p.center * scale, p.radius * scale});
      }
      doc.pieces = svg::circles_layer(circles, hairline(d) * scale, "rgb(0%,55%,25%)", 0.9,
                                      d.width * scale, d.height * scale, prefix);
    } else {
      doc.svg = canvas_svg(d, [&](cairo_t* cr) { draw_layer(d, id, cr, {}, progress, false); });
    }
    layers.push_back(std::move(doc));
  }
  return svg::merge_layers(layers, d.title);
}

std::string render_format(const Drawing& d, RenderFormat format, const RenderOptions& options,
                          Progress& progress) {
  if (format == RenderFormat::svg) return render_svg(d, progress);
  std::string out;
  if (format == RenderFormat::png) {
    const auto [w, h] = png_size(d, options.dpi);
    if (static_cast<double>(w) * h > 400e6 || w > 32767 || h > 32767) {
      throw InputError("", "",
                       "a PNG of " + std::to_string(w) + " x " + std::to_string(h) +
                           " pixels is too large (at most 32767 a side, 400 million in all); "
                           "lower --dpi");
    }
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("cannot make a " + std::to_string(w) + " x " + std::to_string(h) +
                               " image");
    }
    {
      Context cr(cairo_create(surface.get()));
      cairo_scale(cr.get(), w / d.width, h / d.height);
      draw(d, cr.get(), progress, false);
    }
    if (cairo_surface_write_to_png_stream(surface.get(), append_to_string, &out) !=
        CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error("cannot encode the PNG");
    }
    return out;
  }
  Surface surface(
      cairo_pdf_surface_create_for_stream(append_to_string, &out, d.width_pt, d.height_pt));
  // Metadata that the same scene makes the same bytes of: no date unless one is given (an
  // empty date is none to Cairo, which otherwise writes the time of the run).
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, d.title.c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "flourish");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                 options.created ? iso_date(*options.created).c_str() : "");
  {
    Context cr(cairo_create(surface.get()));
    cairo_scale(cr.get(), d.width_pt / d.width, d.height_pt / d.height);
    draw(d, cr.get(), progress, true);
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cannot write the PDF: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  return out;
}

}  // namespace

std::pair<int, int> png_size(const Drawing& d, double dpi) {
  auto px = [&](double pt) { return std::max(1, static_cast<int>(std::lround(pt / 72.0 * dpi))); };
  return {px(d.width_pt), px(d.height_pt)};
}

namespace {

// The way down from a proxy's centre in its element's frame (the layout's angle turns an
// upright motif, y down).
Vec2 down_of(const Proxy& p) {
  const double a = p.angle * std::numbers::pi / 180.0;
  return {-std::sin(a), std::cos(a)};
}

// How far below its centre a standing element's anchor goes: the proxy's edge, or for an
// along-curve proxy a quarter of the way into its curve's stroke (past the proxy by the gap,
// or by what balancing shrank it): the stem grows out of the line, and a cut unites the two
// instead of leaving a hairline between them. None when the element does not face its curve.
std::optional<double> standing_depth(const Drawing& d, const Proxy& p) {
  if (!p.foot) return p.radius;
  // A proxy that does not touch its curve (shrunk in place, away from it) would put the stem
  // into whatever shrank it: such an element is centred.
  if (!p.tangent) return std::nullopt;
  const Vec2 to_foot = *p.foot - p.center;
  const double distance = std::hypot(to_foot.x, to_foot.y);
  if (!(distance > 0.0)) return std::nullopt;
  const Vec2 down = down_of(p);
  if ((to_foot.x * down.x + to_foot.y * down.y) / distance < 0.999) return std::nullopt;
  double half = 0.0;
  if (p.curve >= 0 && static_cast<std::size_t>(p.curve) < d.curves.size()) {
    const CurveLook& c = d.curves[static_cast<std::size_t>(p.curve)];
    // Only a drawn stroke is reached into; otherwise the stem stands on the curve's line.
    if (c.display == CurveDisplay::solid)
      half = c.width / 2.0 + (c.outline ? c.outline_width : 0.0);
  }
  return std::max(p.radius, distance - half / 2.0);
}

}  // namespace

ElementFit element_fit(const Drawing& d, const Proxy& p) {
  if (!p.motif || *p.motif >= d.motifs.size() || !d.motifs[*p.motif]) return {};
  return contain_fit(*d.motifs[*p.motif], p.radius, standing_depth(d, p).has_value());
}

std::optional<svg::Affine> element_transform(const Drawing& d, const Proxy& p) {
  if (!p.motif || *p.motif >= d.motifs.size() || !d.motifs[*p.motif]) return std::nullopt;
  const Motif& m = *d.motifs[*p.motif];
  const ElementFit fit = d.fit == Fit::contain ? element_fit(d, p) : ElementFit{};
  if (d.fit == Fit::contain && !(fit.scale > 0.0)) return std::nullopt;  // no ink to fit
  auto translate = [](double x, double y) { return svg::Affine{1, 0, 0, 1, x, y}; };
  auto scale = [](double x, double y) { return svg::Affine{x, 0, 0, y, 0, 0}; };
  auto rotate = [](double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    return svg::Affine{c, s, -s, c, 0, 0};
  };
  // The layout's angle turns an upright motif (up the page) to its place; the flip mirrors
  // it about its vertical axis first. A motif whose own up is elsewhere turns upright first.
  svg::Affine t = translate(p.center.x, p.center.y) * rotate(p.angle * std::numbers::pi / 180.0);
  if (p.flip) t = t * scale(-1.0, 1.0);
  if (d.fit == Fit::square) {
    // The thesis's texture quad: the box on the proxy's 2r square, upright.
    return t * scale(2.0 * p.radius / m.width, 2.0 * p.radius / m.height) *
           translate(-m.width / 2.0, -m.height / 2.0);
  }
  // Standing: the base sits below its centre, on the curve's stroke (standing_depth).
  if (fit.standing) t = t * translate(0.0, standing_depth(d, p).value_or(p.radius));
  return t * rotate(-std::atan2(m.up.x, -m.up.y)) * scale(fit.scale, fit.scale) *
         translate(-fit.origin.x, -fit.origin.y);
}

std::string render(const Drawing& d, RenderFormat format, const RenderOptions& options) {
  Progress progress(d, options, format);
  std::string out = render_format(d, format, options, progress);
  progress.finish();
  return out;
}

std::string render_elements(const Drawing& d, const std::string& prefix) {
  const RenderOptions quiet;  // nothing told; Progress keeps a reference to it
  Progress progress(d, quiet, RenderFormat::svg);
  const svg::LayerPieces pieces =
      d.layout ? elements_svg(d, 1.0, prefix, progress, false) : svg::LayerPieces{};
  return svg::group_document(pieces, d.origin, d.width, d.height, d.width_pt, d.height_pt, prefix,
                             d.layout ? d.layout->symmetry : std::vector<Isometry>{});
}

ElementFit contain_fit(const Motif& m, double r, bool may_stand) {
  const double on_anchor = m.radius > 0.0 ? r / m.radius : 0.0;
  const double on_centre = m.centre_radius > 0.0 ? r / m.centre_radius : 0.0;
  const double standing = m.stand > 0.0 ? 2.0 * r / m.stand : 0.0;
  // Standing unless centring makes the element clearly larger; centred on the anchor unless
  // on the box's centre is.
  const double centred = std::max(on_anchor, on_centre);
  if (may_stand && standing > 0.0 && standing * kStandPreference >= centred) {
    return {.scale = standing, .standing = true, .origin = m.anchor};
  }
  if (on_anchor >= on_centre) return {.scale = on_anchor, .standing = false, .origin = m.anchor};
  return {.scale = on_centre, .standing = false, .origin = Vec2{m.width / 2.0, m.height / 2.0}};
}

double element_ink(const Motif& m, Fit fit) {
  if (fit == Fit::square) return 4.0 * m.coverage;
  const double s = contain_fit(m, 1.0).scale;
  return m.coverage * m.width * m.height * s * s;
}

void keep_library_logs() { detail::keep_structured_logs(); }

}  // namespace flourish
