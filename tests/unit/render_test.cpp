// Composition into PDF and PNG: physical size, pixels per inch, layers, motif reuse and
// reproducible bytes.
#include "flourish/render.hpp"

#include <cairo.h>
#include <gtest/gtest.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <pugixml.hpp>
#include <regex>
#include <set>

#include "flourish/error.hpp"
#include "flourish/project.hpp"
#include "flourish/scene.hpp"
#include "flourish/svg.hpp"
#include "temp_dir.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

constexpr const char* kBud = R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <circle cx="50" cy="50" r="44" fill="#a33b4c"/><circle cx="50" cy="50" r="18" fill="#f2c14e"/></svg>)";

// A scene of one curve and one motif (the bud) in `dir`, with the canvas given.
fs::path write_scene(const TempDir& dir, const std::string& canvas, const std::string& extra = "") {
  dir.write("bud.svg", kBud);
  return dir.write("scene.json", R"({"flourish": 1, "canvas": )" + canvas + R"(,
    "curves": [{"points": [[20, 80], [100, 30], [180, 70]], "width": 2}],
    "seeding": {"sample_distance": 8}, "radius": {"min": 3, "max": 12},
    "motifs": {"list": [{"file": "bud.svg", "min": 3, "max": 12}]})" +
                                     extra + "}");
}

// A scene balanced by ink with two motifs of very different ink (the bud, a thin bar) in `dir`.
fs::path write_ink_scene(const TempDir& dir) {
  dir.write("bud.svg", kBud);
  dir.write("thin.svg",
            "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
            "<rect x='48' y='4' width='4' height='92'/></svg>");
  return dir.write("scene.json", R"({"flourish": 1, "balance": "ink",
    "curves": [{"points": [[40, 400], [300, 200], [500, 500], [760, 300]]}],
    "seeding": {"group_sizes": [2, 1], "sample_distance": 12}, "radius": {"min": 4, "max": 30},
    "motifs": {"list": [{"file": "bud.svg", "min": 4, "max": 12},
                        {"file": "thin.svg", "min": 12, "max": 30}]}})");
}

struct Rendered {
  Project project;
  SceneLayout result;
  Drawing drawing;
};

Rendered prepare(const fs::path& scene) {
  Rendered r{open_input(scene, {}), {}, {}};
  r.result = lay_out_project(r.project, {});
  r.drawing = drawing_for(r.project, r.result);
  return r;
}

std::pair<int, int> png_header_size(const std::string& png) {
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(png.substr(1, 3), "PNG");
  return {be32(16), be32(20)};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Render, PdfPageIsTheCanvasPhysicalSize) {
  TempDir dir;
  Rendered r = prepare(write_scene(dir, R"({"width": 200, "height": 100, "unit": "mm"})"));
  const std::string pdf = render(r.drawing, RenderFormat::pdf, {});
  std::smatch box;
  ASSERT_TRUE(
      std::regex_search(pdf, box, std::regex(R"(/MediaBox \[\s*0 0 ([0-9.]+) ([0-9.]+)\s*\])")));
  EXPECT_NEAR(std::stod(box[1]), 200 / 25.4 * 72, 0.01);
  EXPECT_NEAR(std::stod(box[2]), 100 / 25.4 * 72, 0.01);
  EXPECT_NE(pdf.find("flourish"), std::string::npos);  // the creator
  // Vector all through: the motif is a form, drawn once and reused; no raster image.
  EXPECT_GT(r.result.layout.proxies.size(), 20u);
  EXPECT_EQ(count(pdf, "/Subtype /Image"), 0u);
  EXPECT_LE(count(pdf, "/Subtype /Form"), 3u);
  // The same scene gives the same bytes.
  EXPECT_EQ(render(r.drawing, RenderFormat::pdf, {}), pdf);
  // Dated when asked, in UTC; a date a PDF cannot hold is an error, not a wrong date.
  EXPECT_NE(render(r.drawing, RenderFormat::pdf, {.created = 951782400})
                .find("/CreationDate (20000229000000Z)"),
            std::string::npos);
  EXPECT_NE(render(r.drawing, RenderFormat::pdf, {.created = kLastPdfSecond})
                .find("/CreationDate (99991231235959Z)"),
            std::string::npos);
  EXPECT_THROW(render(r.drawing, RenderFormat::pdf, {.created = -1}), InputError);
}

TEST(Render, PngHasTheCanvasSizeAtTheDpi) {
  TempDir dir;
  Rendered r = prepare(write_scene(dir, R"({"width": 200, "height": 100})"));  // px at 96 dpi
  EXPECT_EQ(png_header_size(render(r.drawing, RenderFormat::png, {})), std::make_pair(200, 100));
  EXPECT_EQ(png_header_size(render(r.drawing, RenderFormat::png, {.dpi = 192})),
            std::make_pair(400, 200));
  Drawing inches = r.drawing;  // 2 x 1 inches
  inches.width_pt = 144;
  inches.height_pt = 72;
  EXPECT_EQ(png_size(inches, 300), std::make_pair(600, 300));
}

// Layers draw what they say: the elements layer holds the motif's colour and nothing else
// does; proxies, grid and no-draw add their own marks.
TEST(Render, LayersAppearAndDisappear) {
  TempDir dir;
  Rendered r =
      prepare(write_scene(dir, R"({"width": 200, "height": 100})",
                          R"(, "no_draw": [{"polygon": [[150, 5], [195, 5], [195, 25]]}])"));
  auto pixels = [&](const Drawing& d) {
    const std::string png = render(d, RenderFormat::png, {});
    return png;  // compared as encoded bytes: equal images encode equally
  };
  const std::string base = pixels(r.drawing);
  Drawing no_elements = r.drawing;
  no_elements.show.elements = false;
  Drawing proxies = r.drawing;
  proxies.show.proxies = true;
  Drawing grid = r.drawing;
  grid.show.grid = true;
  Drawing no_draw = r.drawing;
  no_draw.show.no_draw = true;
  EXPECT_NE(pixels(no_elements), base);
  EXPECT_NE(pixels(proxies), base);
  EXPECT_NE(pixels(grid), base);
  EXPECT_NE(pixels(no_draw), base);
  Drawing nothing = r.drawing;
  nothing.show = {.elements = false, .curve = false};
  Drawing blank = nothing;
  blank.layout = nullptr;
  EXPECT_EQ(pixels(nothing), pixels(blank));  // nothing shown but the background
}

// SVG: every layer present as an Inkscape layer with its label, the hidden ones with
// display:none; vector only; ids unique across layers; each motif defined once and used
// by every element; the document in the canvas's unit.
TEST(Render, SvgSizeIsInTheCanvasUnit) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"width": 200, "height": 100, "unit": "in"})", R"(width="200in" height="100in")"},
      {R"({"width": 200, "height": 100, "unit": "pt"})", R"(width="200pt" height="100pt")"},
      {R"({"width": 200, "height": 100})", R"(width="200px" height="100px")"},
      // px at another dpi: CSS px are 1/96 in, so 200 px at 192 dpi are 100 CSS px.
      {R"({"width": 200, "height": 100, "dpi": 192})", R"(width="100px" height="50px")"}};
  for (const auto& [canvas, size] : cases) {
    TempDir dir;
    Rendered r = prepare(write_scene(dir, canvas));
    const std::string svg = render(r.drawing, RenderFormat::svg, {});
    EXPECT_NE(svg.find(size), std::string::npos) << canvas << "\n" << svg.substr(0, 300);
  }
}

TEST(Render, SvgHoldsEveryLayerAsAnInkscapeLayer) {
  TempDir dir;
  Rendered r = prepare(write_scene(dir, R"({"width": 200, "height": 100, "unit": "mm"})"));
  r.drawing.show.proxies = true;
  const std::string svg = render(r.drawing, RenderFormat::svg, {});
  // In the canvas's own unit: 200 x 100 mm, one user unit a millimetre.
  EXPECT_NE(svg.find("width=\"200mm\" height=\"100mm\" viewBox=\"0 0 200 100\""), std::string::npos)
      << svg.substr(0, 400);
  for (const char* label : {"background", "artwork", "elements", "curve", "no-draw", "proxies",
                            "normals", "control points", "grid"}) {
    const std::string tag = std::string("inkscape:label=\"") + label + "\"";
    const std::size_t at = svg.find(tag);
    ASSERT_NE(at, std::string::npos) << label;
    const bool hidden = svg.compare(at + tag.size(), 21, " style=\"display:none\"") == 0;
    const bool want_hidden = std::string(label) == "no-draw" || std::string(label) == "normals" ||
                             std::string(label) == "control points" || std::string(label) == "grid";
    EXPECT_EQ(hidden, want_hidden) << label;
  }
  EXPECT_EQ(count(svg, "inkscape:groupmode=\"layer\""), 9u);
  EXPECT_EQ(count(svg, "<image"), 0u);
  std::set<std::string> ids;
  const std::regex id_re(R"re( id="([^"]+)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), id_re); it != std::sregex_iterator();
       ++it) {
    EXPECT_TRUE(ids.insert((*it)[1]).second) << "duplicate id " << (*it)[1];
  }
  EXPECT_GE(count(svg, "<use"), r.result.layout.proxies.size());
  // The curve is drawn as its two Catmull-Rom segments, cubic Beziers, not as the layout's
  // polyline (a vertex a unit apart): smooth at any zoom, and small.
  const std::size_t curve = svg.find("inkscape:label=\"curve\"");
  const std::string layer = svg.substr(curve, svg.find("inkscape:label", curve + 20) - curve);
  EXPECT_EQ(count(layer, " C "), 2u) << layer;
  EXPECT_EQ(count(layer, " L "), 0u) << layer;
  EXPECT_EQ(render(r.drawing, RenderFormat::svg, {}), svg);  // reproducible
}

// Pixels of an ARGB32 surface (premultiplied, native order), read row by row.
std::vector<std::uint32_t> pixels_of(cairo_surface_t* s) {
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  std::vector<std::uint32_t> out;
  for (int j = 0; j < h; ++j) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + j * stride);
    out.insert(out.end(), row, row + w);
  }
  return out;
}

struct PngReader {
  const std::string& bytes;
  std::size_t at = 0;
  static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
    auto* r = static_cast<PngReader*>(closure);
    if (r->at + length > r->bytes.size()) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(data, r->bytes.data() + r->at, length);
    r->at += length;
    return CAIRO_STATUS_SUCCESS;
  }
};

cairo_surface_t* png_surface(const std::string& png) {
  PngReader reader{png};
  return cairo_image_surface_create_from_png_stream(PngReader::read, &reader);
}

// How two pictures of the same size differ: the mean over pixels of the largest channel
// difference, and the share of pixels that differ visibly (by more than 48 of 255).
struct Difference {
  double mean = 0.0, visible = 0.0;
};

Difference difference(cairo_surface_t* want, cairo_surface_t* got) {
  const auto a = pixels_of(want), b = pixels_of(got);
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size() || a.empty()) return {255.0, 1.0};
  std::size_t far = 0;
  double total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    int worst = 0;
    for (int shift = 0; shift < 32; shift += 8) {
      worst = std::max(worst, std::abs(static_cast<int>((a[i] >> shift) & 255) -
                                       static_cast<int>((b[i] >> shift) & 255)));
    }
    total += worst;
    far += worst > 48 ? 1 : 0;
  }
  return {total / static_cast<double>(a.size()),
          static_cast<double>(far) / static_cast<double>(a.size())};
}

// The SVG of a drawing drawn back by librsvg at the size of its PNG, against the PNG: the
// same picture to within antialiasing.
void expect_svg_draws_the_png(const Drawing& d) {
  const std::string png = render(d, RenderFormat::png, {});
  const std::string svg = render(d, RenderFormat::svg, {});
  cairo_surface_t* want = png_surface(png);
  ASSERT_EQ(cairo_surface_status(want), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(want), h = cairo_image_surface_get_height(want);
  cairo_surface_t* got = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(got);
  GError* error = nullptr;
  RsvgHandle* handle =
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error);
  ASSERT_NE(handle, nullptr) << (error ? error->message : "");
  const RsvgRectangle viewport{0, 0, static_cast<double>(w), static_cast<double>(h)};
  ASSERT_TRUE(rsvg_handle_render_document(handle, cr, &viewport, &error));
  g_object_unref(handle);
  cairo_destroy(cr);
  const Difference diff = difference(want, got);
  EXPECT_LT(diff.mean, 2.0);
  EXPECT_LT(diff.visible, 0.01);
  cairo_surface_destroy(want);
  cairo_surface_destroy(got);
}

// The SVG output, drawn back by librsvg at the PNG's size, matches the PNG output, in px at
// 96 and at 192 dpi and in mm (each a different scale from canvas to SVG units).
TEST(Render, SvgDrawnBackMatchesThePng) {
  for (const char* canvas :
       {R"({"width": 200, "height": 100, "background": "#fbf7ee"})",
        R"({"width": 200, "height": 100, "background": "#fbf7ee", "dpi": 192})",
        R"({"width": 200, "height": 100, "background": "#fbf7ee", "unit": "mm"})"}) {
    SCOPED_TRACE(canvas);
    TempDir dir;
    Rendered r = prepare(
        write_scene(dir, canvas, R"(, "no_draw": [{"polygon": [[150, 5], [195, 5], [195, 25]]}])"));
    r.drawing.show.proxies = true;
    r.drawing.show.no_draw = true;
    expect_svg_draws_the_png(r.drawing);
  }
}

// The artwork layer of the SVG keeps a person's drawing as they drew it, to go on editing:
// text as text, their ids (made unique where two copies or the drawing's own ids would
// collide, references following), no script or event attribute, an image file embedded;
// drawn back, it is the PNG. Here one artwork file imported twice, turned and scaled, into
// an mm canvas.
TEST(Render, SvgArtworkLayerKeepsTheDrawingEditable) {
  TempDir dir;
  // A 2 x 2 PNG (red), as an image the artwork names: drawn in both, so the comparison sees it.
  static const unsigned char kPng[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
      0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00, 0x00, 0xfd,
      0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x10, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x38,
      0xa3, 0xa4, 0x04, 0x44, 0x0c, 0x10, 0x0a, 0x00, 0x20, 0x76, 0x04, 0x41, 0x84, 0xd8, 0xac,
      0xfe, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  dir.write("dot.png", std::string(reinterpret_cast<const char*>(kPng), sizeof kPng));
  dir.write("notes.txt", "not an image: never embedded");
  dir.write("art.svg", R"x(<svg xmlns="http://www.w3.org/2000/svg"
      xmlns:xlink="http://www.w3.org/1999/xlink" width="80" height="40" viewBox="0 0 160 80"
      overflow="hidden">
    <script>alert(1)</script>
    <a xlink:href=" JaVaScRiPt:alert(3)"><rect id="linked" x="70" y="4" width="10" height="10"
      fill="#492"><set attributeName="onclick" to="alert(4)"/></rect></a>
    <foreignObject width="10" height="10"><p xmlns="http://www.w3.org/1999/xhtml">x</p></foreignObject>
    <image x="0" y="0" width="5" height="5" href="https://example.com/x.png"/>
    <image x="0" y="0" width="5" height="5" href="notes.txt"/>
    <rect x="90" y="4" width="10" height="10" fill="#249" filter="url(file:///etc/passwd#f)"/>
    <defs><linearGradient id="sky"><stop offset="0" stop-color="#246"/>
      <stop offset="1" stop-color="#8ac"/></linearGradient></defs>
    <rect id="layer-elements" x="4" y="4" width="60" height="30" fill="url(#sky)"
          onclick="alert(2)"/>
    <text id="names" x="10" y="70" style="font-family:'DejaVu Sans';font-size:24px"
          fill="#333">Ann &amp; Ben</text>
    <image id="photo" x="120" y="4" width="30" height="30" xlink:href="dot.png"/>
    <image x="120" y="40" width="30" height="30" href="../outside.png"/>
  </svg>)x");
  dir.write("bud.svg", kBud);
  const fs::path scene = dir.write("scene.json", R"({"flourish": 1,
    "canvas": {"width": 200, "height": 100, "unit": "mm", "background": "#fbf7ee"},
    "curves": [{"points": [[20, 90], [100, 60], [180, 90]], "width": 1}],
    "seeding": {"sample_distance": 8}, "radius": {"min": 2, "max": 8},
    "motifs": {"list": [{"file": "bud.svg", "min": 2, "max": 8}]},
    "imports": [{"file": "art.svg", "at": [10, 5], "scale": 0.9},
                {"file": "art.svg", "at": [120, 10], "scale": 0.6, "rotate": 15}]})");
  Rendered r = prepare(scene);
  const std::string svg = render(r.drawing, RenderFormat::svg, {});
  EXPECT_EQ(count(svg, ">Ann &amp; Ben</text>"), 2u);  // text, not glyph outlines
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("onclick"), std::string::npos);
  EXPECT_EQ(svg.find("outside.png"), std::string::npos);
  for (const char* gone : {"avaScri", "<set", "foreignObject", "example.com", "notes.txt",
                           "file:///", "overflow=\"hidden\""}) {
    EXPECT_EQ(svg.find(gone), std::string::npos) << gone;
  }
  EXPECT_EQ(count(svg, "id=\"linked\""), 1u);  // the link's content stays, its script goes
  EXPECT_EQ(count(svg, "data:image/png;base64,iVBORw0KGgo"), 2u);
  // Every id once; every reference to an id names one.
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str()));
  std::set<std::string> ids;
  std::vector<std::string> references;
  for (const pugi::xpath_node& n : doc.select_nodes("//*")) {
    for (const pugi::xml_attribute a : n.node().attributes()) {
      const std::string name = a.name(), value = a.value();
      if (name == "id") {
        EXPECT_TRUE(ids.insert(value).second) << "id " << value << " twice";
      } else if ((name == "href" || name == "xlink:href") && value.starts_with("#")) {
        references.push_back(value.substr(1));
      } else if (const auto at = value.find("url(#"); at != std::string::npos) {
        references.push_back(value.substr(at + 5, value.find(')', at) - at - 5));
      }
    }
  }
  for (const std::string& id : references) EXPECT_EQ(ids.count(id), 1u) << "#" << id;
  // The first copy keeps the person's ids where nothing else holds them.
  for (const char* id : {"sky", "names", "photo"}) EXPECT_EQ(ids.count(id), 1u) << id;
  EXPECT_EQ(ids.count("layer-elements"), 1u);  // the drawing's own layer, not the rect
  expect_svg_draws_the_png(r.drawing);
}

// An artwork with a style sheet is drawn, not copied: its sheet would style the whole drawing
// (two Illustrator files' .st0 each other's, a `path {...}` rule every element).
TEST(Render, SvgArtworkWithAStyleSheetIsDrawnNotCopied) {
  TempDir dir;
  dir.write("art.svg", R"x(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="50">
    <style>.st0{fill:#c03030} path{fill:lime !important}</style>
    <rect class="st0" x="5" y="5" width="40" height="40"/></svg>)x");
  dir.write("bud.svg", kBud);
  const fs::path scene = dir.write("scene.json", R"({"flourish": 1,
    "canvas": {"width": 200, "height": 100, "background": "#fbf7ee"},
    "curves": [{"points": [[20, 90], [100, 60], [180, 90]], "width": 1}],
    "seeding": {"sample_distance": 8}, "radius": {"min": 2, "max": 8},
    "motifs": {"list": [{"file": "bud.svg", "min": 2, "max": 8}]},
    "imports": [{"file": "art.svg", "at": [10, 5]}]})");
  Rendered r = prepare(scene);
  const std::string svg = render(r.drawing, RenderFormat::svg, {});
  EXPECT_EQ(svg.find("<style"), std::string::npos);
  EXPECT_EQ(svg.find("lime"), std::string::npos);
  expect_svg_draws_the_png(r.drawing);
}

// What a motif draws outside its own box is cut off in every format, and a closed curve is
// drawn closed: a bar twice as long as its motif's box, on a closed curve.
TEST(Render, AMotifIsClippedToItsBoxAndAClosedCurveClosesInEveryFormat) {
  TempDir dir;
  dir.write("bar.svg",
            "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
            "<rect x='-50' y='40' width='200' height='20' fill='#2a6f97'/></svg>");
  Rendered r = prepare(dir.write("scene.json", R"({"flourish": 1,
    "canvas": {"width": 240, "height": 240, "background": "#fbf7ee"},
    "curves": [{"points": [[60, 60], [180, 60], [180, 180], [60, 180]], "closed": true,
                "width": 3, "outline": {"show": true, "width": 2}}],
    "seeding": {"sample_distance": 14}, "radius": {"min": 4, "max": 10},
    "motifs": {"list": [{"file": "bar.svg", "min": 4, "max": 10}]}})"));
  ASSERT_GT(r.result.layout.proxies.size(), 10u);
  expect_svg_draws_the_png(r.drawing);
}

// The largest difference, in any channel, between the means of two pictures' blocks of
// `side` x `side` pixels: antialiasing evens out in a block, a missing element does not.
double block_difference(cairo_surface_t* want, cairo_surface_t* got, int side) {
  const auto a = pixels_of(want), b = pixels_of(got);
  const int w = cairo_image_surface_get_width(want), h = cairo_image_surface_get_height(want);
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size()) return 255.0;
  double worst = 0.0;
  for (int by = 0; by + side <= h; by += side) {
    for (int bx = 0; bx + side <= w; bx += side) {
      for (int shift = 0; shift < 32; shift += 8) {
        double sum = 0.0;
        for (int y = by; y < by + side; ++y) {
          for (int x = bx; x < bx + side; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                  static_cast<std::size_t>(x);
            sum += static_cast<double>(static_cast<int>((a[i] >> shift) & 255) -
                                       static_cast<int>((b[i] >> shift) & 255));
          }
        }
        worst = std::max(worst, std::abs(sum) / (side * side));
      }
    }
  }
  return worst;
}

// A scene of thousands of small elements (a fill), more than the PDF composer's groups of
// groups hold.
fs::path write_crowd(const TempDir& dir) {
  dir.write("bud.svg", kBud);
  return dir.write("crowd.json", R"({"flourish": 1,
    "canvas": {"width": 480, "height": 480, "background": "#fbf7ee"},
    "seeding": {"mode": "fill", "scatter_count": 6000}, "radius": {"min": 1.5, "max": 3},
    "motifs": {"list": [{"file": "bud.svg", "min": 1.5, "max": 3}]}})");
}

// Every element of a crowd is in the SVG once, as a <use> of the motif, which the file holds
// once; the proxies are circles.
TEST(Render, SvgHoldsEachMotifOnceAndAUsePerElement) {
  TempDir dir;
  Rendered r = prepare(write_crowd(dir));
  const std::size_t n = r.result.layout.proxies.size();
  ASSERT_GT(n, 4096u);
  const std::string svg = render(r.drawing, RenderFormat::svg, {});
  EXPECT_EQ(count(svg, "<use"), n);
  EXPECT_EQ(count(svg, "fill:rgb(63.921571%,23.137255%,29.803923%)"), 1u) << "the bud, once";
  EXPECT_EQ(count(svg, "<circle"), 2 * n) << "each proxy's circle and centre";
}

// A title or label with a control character or bytes that are not UTF-8 (a file's name can
// hold both) is written as XML readers take it: such characters become U+FFFD.
TEST(Render, SvgNamesAreWellFormedXml) {
  const std::string page = R"(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"/>)";
  flourish::svg::LayerDocument drawn, written;
  drawn.label =
      "a\x01"
      "b";
  drawn.svg = page;
  written.label = "x\xffy";
  written.pieces = {"", "<g/>"};
  const std::string svg = flourish::svg::merge_layers({drawn, written}, "t\x02\xc3\xa9\xff.json");
  EXPECT_EQ(svg.find("&#"), std::string::npos) << svg;
  EXPECT_NE(svg.find("<title>t\uFFFD\u00e9\uFFFD.json</title>"), std::string::npos) << svg;
  EXPECT_NE(svg.find("inkscape:label=\"a\uFFFDb\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("inkscape:label=\"x\uFFFDy\"><g/></g>"), std::string::npos) << svg;
  // Read back as XML, both layers whole.
  RsvgHandle* handle =
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), nullptr);
  ASSERT_NE(handle, nullptr) << svg;
  g_object_unref(handle);
}

// The PDF drawn back by poppler's pdftoppm (poppler-utils, installed by scripts/deps) is the
// picture the PNG is, thousands of elements and all.
TEST(Render, PdfOfThousandsOfElementsDrawnBackMatchesThePng) {
  TempDir dir;
  Rendered r = prepare(write_crowd(dir));
  ASSERT_GT(r.result.layout.proxies.size(), 4096u);
  cairo_surface_t* want = png_surface(render(r.drawing, RenderFormat::png, {.dpi = 144}));
  ASSERT_EQ(cairo_surface_status(want), CAIRO_STATUS_SUCCESS);
  dir.write("crowd.pdf", render(r.drawing, RenderFormat::pdf, {}));
  const std::string command = "pdftoppm -r 144 -png -singlefile '" +
                              (dir.path() / "crowd.pdf").string() + "' '" +
                              (dir.path() / "page").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command << " (is poppler-utils installed?)";
  cairo_surface_t* got = cairo_image_surface_create_from_png((dir.path() / "page.png").c_str());
  ASSERT_EQ(cairo_surface_status(got), CAIRO_STATUS_SUCCESS);
  // pdftoppm writes RGB; as ARGB32 with the alpha of an opaque page.
  cairo_surface_t* page = cairo_image_surface_create(
      CAIRO_FORMAT_ARGB32, cairo_image_surface_get_width(got), cairo_image_surface_get_height(got));
  cairo_t* cr = cairo_create(page);
  cairo_set_source_surface(cr, got, 0, 0);
  cairo_paint(cr);
  cairo_destroy(cr);
  // Poppler and Cairo antialias thousands of small edges differently, but alike on average
  // over 16 x 16 pixels (the means differ by 8.6 at most here), where one element left out
  // moves a mean by 36.
  EXPECT_LT(block_difference(want, page, 16), 16.0);
  cairo_surface_destroy(page);
  cairo_surface_destroy(got);
  cairo_surface_destroy(want);
}

// The pixel at (x, y) of a PNG as 0xRRGGBB (opaque images only).
std::uint32_t rgb_at(const std::string& png, int x, int y) {
  cairo_surface_t* s = png_surface(png);
  const auto px = pixels_of(s);
  const int w = cairo_image_surface_get_width(s);
  cairo_surface_destroy(s);
  return px[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
            static_cast<std::size_t>(x)] &
         0xffffffu;
}

TEST(Render, InvertDrawsTheElementsInTheirComplementaryColours) {
  TempDir dir;
  dir.write("square.svg",
            "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>"
            "<rect width='10' height='10' fill='#204060'/></svg>");
  auto scene = [&](const std::string& extra) {
    return dir.write("scene.json", R"({"flourish": 1, "canvas": {"width": 100, "height": 100},
      "seeding": {"mode": "fill", "scatter_count": 1}, "radius": {"min": 30, "max": 30},
      "elements": {"fit": "square"},
      "motifs": {"list": [{"file": "square.svg", "min": 30, "max": 30}]})" +
                                       extra + "}");
  };
  Rendered plain = prepare(scene(""));
  ASSERT_EQ(plain.result.layout.proxies.size(), 1u);
  const Vec2 c = plain.result.layout.proxies[0].center;
  EXPECT_EQ(rgb_at(render(plain.drawing, RenderFormat::png, {}), int(c.x), int(c.y)), 0x204060u);
  Rendered inverted = prepare(scene(R"(, "invert": true)"));
  const std::string png = render(inverted.drawing, RenderFormat::png, {});
  EXPECT_EQ(rgb_at(png, int(c.x), int(c.y)), 0xdfbf9fu);
  // The background is not an element's.
  EXPECT_EQ(rgb_at(png, 1, 1), rgb_at(render(plain.drawing, RenderFormat::png, {}), 1, 1));
  // Still vector: the SVG holds the inverted colour, and no image.
  const std::string svg = render(inverted.drawing, RenderFormat::svg, {});
  EXPECT_EQ(count(svg, "<image"), 0u);
  EXPECT_NE(svg.find("rgb(87.45"), std::string::npos);  // 0xdf / 255 in Cairo's percent form
}

TEST(Render, TheStylesColoursApplyWhereTheSceneGivesNone) {
  TempDir dir;
  dir.write("dot.svg", kBud);
  dir.write("mine.json", R"({"flourish": 1, "name": "mine", "invert": true,
    "curve_color": "#112233", "outline_color": "#445566", "background": "#778899",
    "motifs": [{"file": "dot.svg", "min": 3, "max": 12}]})");
  auto scene = [&](const std::string& curve_extra, const std::string& extra) {
    return dir.write("scene.json", R"({"flourish": 1, "style": "mine.json",
      "curves": [{"points": [[20, 80], [180, 70]], "outline": {"show": true})" +
                                       curve_extra + "}]" + extra + "}");
  };
  Rendered styled = prepare(scene("", ""));
  EXPECT_EQ(styled.drawing.background, "#778899");
  EXPECT_TRUE(styled.drawing.invert);
  ASSERT_EQ(styled.drawing.curves.size(), 1u);
  EXPECT_EQ(styled.drawing.curves[0].color, "#112233");
  EXPECT_EQ(styled.drawing.curves[0].outline_color, "#445566");
  Rendered own = prepare(scene(R"(, "color": "#010101")",
                               R"(, "canvas": {"background": "#020202"}, "invert": false)"));
  EXPECT_EQ(own.drawing.background, "#020202");
  EXPECT_FALSE(own.drawing.invert);
  EXPECT_EQ(own.drawing.curves[0].color, "#010101");
  EXPECT_EQ(own.drawing.curves[0].outline_color, "#445566");
  // --style replaces the scene's style and its own list; a missing built-in name is refused.
  EXPECT_THROW(style_option("no-such-style"), InputError);
  const Style mine = style_option((dir.path() / "mine.json").string());
  EXPECT_EQ(mine.name, "mine");
  EXPECT_EQ(mine.motifs.size(), 1u);
}

TEST(Render, AStyleBesideTheSceneMayNameMotifsAnywhereInTheScenesFolder) {
  TempDir dir;
  dir.write("dot.svg", kBud);
  dir.write("styles/mine.json", R"({"motifs": [{"file": "../dot.svg", "min": 3, "max": 12}]})");
  const fs::path scene = dir.write("scene.json", R"({"flourish": 1, "style": "styles/mine.json",
    "curves": [{"points": [[20, 80], [180, 70]]}], "radius": {"min": 3, "max": 12}})");
  Rendered r = prepare(scene);
  ASSERT_EQ(r.drawing.motifs.size(), 1u);
  ASSERT_TRUE(r.drawing.motifs[0]);
  EXPECT_EQ(fs::path(r.drawing.motifs[0]->name), dir.path() / "styles" / ".." / "dot.svg");
  // But not outside it: a scene in inner/ whose style reaches up to the dot.
  dir.write("inner/styles/far.json",
            R"({"motifs": [{"file": "../../dot.svg", "min": 3, "max": 12}]})");
  const fs::path far = dir.write("inner/far.json", R"({"flourish": 1, "style": "styles/far.json",
    "curves": [{"points": [[20, 80], [180, 70]]}], "radius": {"min": 3, "max": 12}})");
  try {
    prepare(far);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/motifs/0/file");
    EXPECT_NE(e.reason().find("is outside"), std::string::npos) << e.what();
  }
}

TEST(Render, InkBalanceWeighsTheElementsAndSaysSo) {
  TempDir dir;
  const fs::path scene = write_ink_scene(dir);
  const Project p = open_input(scene, {});
  const SceneLayout l = lay_out_project(p, {});
  EXPECT_EQ(l.layout.totals.by, Balance::ink);
  EXPECT_NE(l.layout.totals.before_left, l.layout.totals.before_right);
  // The totals are the ink of the elements as drawn: coverage x box area x scale^2.
  const Drawing d = drawing_for(p, l);
  double left = 0.0, right = 0.0;
  for (const Proxy& x : l.layout.proxies) {
    ASSERT_TRUE(x.motif);
    const double ink = element_ink(*d.motifs[*x.motif], d.fit) * x.radius * x.radius;
    (x.side == Side::left ? left : right) += ink;
  }
  EXPECT_NEAR(left, l.layout.totals.left, 1e-6 * left);
  EXPECT_NEAR(right, l.layout.totals.right, 1e-6 * right);
  if (l.layout.totals.balanced) {
    EXPECT_NEAR(left, right, 1e-6 * left);
  }
  const std::string json = layout_to_json(l.layout, l.input);
  EXPECT_NE(json.find("\"by\":\"ink\""), std::string::npos);
  EXPECT_NE(layout_summary(l).find("balanced by ink"), std::string::npos) << layout_summary(l);
}

TEST(Render, AStyleMotifThatIsBadNamesTheStyleFile) {
  TempDir dir;
  dir.write("broken.svg", "<svg xmlns='http://www.w3.org/2000/svg'><rect</svg>");
  const fs::path style =
      dir.write("s.json", R"({"motifs": [{"file": "broken.svg", "min": 3, "max": 12}]})");
  const fs::path scene = dir.write("scene.json", R"({"flourish": 1, "style": "s.json",
    "curves": [{"points": [[20, 80], [180, 70]]}]})");
  const Project p = open_input(scene, {});
  const SceneLayout l = lay_out_project(p, {});
  try {
    drawing_for(p, l);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), style.string());
    EXPECT_EQ(e.where(), "/motifs/0/file");
    EXPECT_NE(e.reason().find("broken.svg"), std::string::npos) << e.what();
  }
}

TEST(Render, MissingMotifFileIsAnInputError) {
  TempDir dir;
  const fs::path scene = dir.write("scene.json", R"({"flourish": 1,
    "curves": [{"points": [[20, 80], [700, 500]]}],
    "motifs": {"list": [{"file": "nowhere.svg", "min": 5, "max": 40}]}})");
  const Project p = open_input(scene, {});
  const SceneLayout l = lay_out_project(p, {});
  try {
    drawing_for(p, l);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), scene.string());
    EXPECT_NE(e.reason().find("nowhere.svg"), std::string::npos);
  }
}

}  // namespace
}  // namespace flourish

namespace flourish {
namespace {

// The engine measures a motif once per process: ink balance and drawing share the
// measurement, and a second render of the same scene measures nothing.
TEST(Render, TwoRendersInOneProcessMeasureEachMotifOnce) {
  TempDir dir;
  const fs::path scene = write_ink_scene(dir);
  clear_motif_cache();
  std::string first;
  for (int run = 0; run < 2; ++run) {
    Rendered r = prepare(scene);
    const std::string pdf = render(r.drawing, RenderFormat::pdf, {});
    if (run == 0) {
      first = pdf;
      EXPECT_EQ(motif_cache_stats().measured, 2u);
    }
    EXPECT_EQ(pdf, first);  // the reused measurement draws the same bytes
  }
  EXPECT_EQ(motif_cache_stats().measured, 2u);
  EXPECT_EQ(motif_cache_stats().entries, 2u);
  EXPECT_GE(motif_cache_stats().reused, 4u);  // ink and drawing, twice over
  // An edited file is a new motif: measured anew.
  dir.write("bud.svg",
            std::string(kBud).replace(std::string(kBud).find("r=\"44\""), 6, "r=\"40\""));
  (void)prepare(scene);
  EXPECT_EQ(motif_cache_stats().measured, 3u);
}

// The contact sheet's ornament is moved below the motif cells whole: the curve it draws (its
// Bezier path) with its samples and polyline.
TEST(Render, TheStyleSheetDrawsItsCurveUnderItsOrnament) {
  const StyleSheet sheet = style_sheet(load_style(builtin_style_file("floral")));
  ASSERT_FALSE(sheet.layout->sampled.empty());
  for (const SampledCurve& c : sheet.layout->sampled) {
    ASSERT_FALSE(c.path.empty());
    double lo = 1e300, hi = -1e300, path_lo = 1e300, path_hi = -1e300;
    for (Vec2 v : c.polyline) lo = std::min(lo, v.y), hi = std::max(hi, v.y);
    for (const Bezier& b : c.path) {
      for (double u = 0.0; u <= 1.0; u += 1.0 / 64.0) {
        const double v = 1.0 - u;
        const double y = v * v * v * b[0].y + 3.0 * v * v * u * b[1].y + 3.0 * v * u * u * b[2].y +
                         u * u * u * b[3].y;
        path_lo = std::min(path_lo, y), path_hi = std::max(path_hi, y);
      }
    }
    EXPECT_NEAR(path_lo, lo, 1.0);
    EXPECT_NEAR(path_hi, hi, 1.0);
  }
}

// RenderOptions::progress climbs to 1 and ends there, in every format, whether or not the
// elements are shown (a command draws its progress bar from it).
TEST(Render, ProgressClimbsToOneInEveryFormat) {
  TempDir dir;
  Rendered r = prepare(write_scene(dir, R"({"width": 200, "height": 100})"));
  for (const bool elements : {true, false}) {
    r.drawing.show.elements = elements;
    for (const RenderFormat format : {RenderFormat::png, RenderFormat::pdf, RenderFormat::svg}) {
      std::vector<double> told;
      render(r.drawing, format, {.progress = [&](double f) { told.push_back(f); }});
      ASSERT_FALSE(told.empty());
      EXPECT_EQ(told.back(), 1.0);
      EXPECT_TRUE(std::is_sorted(told.begin(), told.end()));
      EXPECT_GE(told.front(), 0.0);
    }
  }
}

}  // namespace
}  // namespace flourish
