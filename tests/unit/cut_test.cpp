// Cut output: what a laser's or a vinyl cutter's software needs of the file (the issue's file
// rules, each checked over every example), and that the outline is the elements' own shape.
#include "flourish/cut.hpp"

#include <cairo.h>
#include <gtest/gtest.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <glm/common.hpp>
#include <map>
#include <numeric>
#include <pugixml.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "flourish/error.hpp"
#include "flourish/plan.hpp"
#include "flourish/render.hpp"
#include "temp_dir.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const fs::path kExamples = fs::path(FLOURISH_SOURCE_DIR) / "examples";

// Every example as the README runs it: scenes alone, guides with their settings.
std::vector<std::pair<std::string, Plan>> example_plans() {
  std::vector<std::pair<std::string, Plan>> out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kExamples)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    const std::string name = p.filename().string();
    if (p.extension() == ".json" && name.find(".settings.") == std::string::npos) {
      out.emplace_back(name, Plan::open(p));
    } else if (p.extension() == ".svg") {
      OpenOptions o;
      o.settings = kExamples / (p.stem().string() + ".settings.json");
      out.emplace_back(name, Plan::open(p, o));
    }
  }
  return out;
}

struct Contour {
  std::vector<Vec2> points;
  bool closed = false;
};

// The cut file's paths by layer, read back as a cutter's software reads them.
std::map<std::string, std::vector<Contour>> read_layers(const std::string& svg) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_string(svg.c_str()));
  std::map<std::string, std::vector<Contour>> out;
  for (pugi::xml_node g : doc.child("svg").children("g")) {
    auto& layer = out[g.attribute("id").value()];
    for (pugi::xml_node p : g.children("path")) {
      Contour c;
      const std::string d = p.attribute("d").value();
      static const std::regex number_pair(R"((-?[0-9.]+),(-?[0-9.]+))");
      for (auto it = std::sregex_iterator(d.begin(), d.end(), number_pair);
           it != std::sregex_iterator(); ++it) {
        c.points.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
      }
      c.closed = !d.empty() && d.back() == 'Z';
      layer.push_back(std::move(c));
    }
  }
  return out;
}

double signed_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 u = p[k], v = p[(k + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return a / 2.0;
}

bool inside(Vec2 q, const std::vector<Vec2>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) {
      in = !in;
    }
  }
  return in;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0.0;
  const Vec2 c = a + t * ab;
  return std::hypot(p.x - c.x, p.y - c.y);
}

// The page of a cut file from its root: width and height in mm and the viewBox.
struct Page {
  std::string width, height, view_box;
};
Page page_of(const std::string& svg) {
  pugi::xml_document doc;
  doc.load_string(svg.c_str());
  const pugi::xml_node root = doc.child("svg");
  return {root.attribute("width").value(), root.attribute("height").value(),
          root.attribute("viewBox").value()};
}

// Checks rules 1 to 7 of the issue on one cut file.
void expect_cutter_ready(const std::string& svg, const Cut& cut) {
  // 1. The page in mm, one user unit a millimetre.
  const Page page = page_of(svg);
  ASSERT_TRUE(page.width.ends_with("mm") && page.height.ends_with("mm"));
  const std::string w = page.width.substr(0, page.width.size() - 2);
  const std::string h = page.height.substr(0, page.height.size() - 2);
  EXPECT_EQ(page.view_box, "0 0 " + w + " " + h);
  EXPECT_NEAR(std::stod(w), cut.width, 1e-3);

  // 2. Only layers at the top, ENGRAVE first and CUT last; 3. nothing a cutter drops.
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str()));
  std::vector<std::string> layers;
  for (pugi::xml_node n : doc.child("svg").children()) {
    if (n.type() != pugi::node_element || std::string(n.name()) == "title") continue;
    ASSERT_EQ(std::string(n.name()), "g");
    EXPECT_EQ(std::string(n.attribute("inkscape:groupmode").value()), "layer");
    EXPECT_EQ(std::string(n.attribute("id").value()), n.attribute("inkscape:label").value());
    layers.push_back(n.attribute("id").value());
  }
  EXPECT_EQ(layers, (std::vector<std::string>{"ENGRAVE", "SCORE", "CUT"}));
  const std::set<std::string> banned{
      "use",    "symbol",  "text",           "image",          "clipPath", "mask",
      "filter", "pattern", "linearGradient", "radialGradient", "style"};
  for (pugi::xpath_node x : doc.select_nodes("//*")) {
    const pugi::xml_node n = x.node();
    EXPECT_EQ(banned.count(n.name()), 0u) << n.name();
    EXPECT_FALSE(n.attribute("transform")) << n.name();
    EXPECT_FALSE(n.attribute("xlink:href")) << n.name();
    EXPECT_FALSE(n.attribute("href")) << n.name();
  }
  // 4. Hairlines, unfilled, in the layer's pure colour.
  for (const auto& [layer, colour] : {std::pair{"CUT", "#ff0000"}, std::pair{"SCORE", "#0000ff"}}) {
    for (pugi::xml_node p : doc.child("svg").find_child_by_attribute("g", "id", layer).children()) {
      EXPECT_EQ(std::string(p.attribute("style").value()),
                std::string("fill:none;stroke:") + colour + ";stroke-width:0.025");
    }
  }
  auto paths = read_layers(svg);
  std::vector<Contour>& cuts = paths.at("CUT");
  ASSERT_EQ(cuts.size(), cut.cut.size());
  if (cut.overlap > 0.0) {
    // Vinyl: each path runs on past its start (checked in its own test); the contour is what
    // comes before.
    for (std::size_t i = 0; i < cuts.size(); ++i) {
      ASSERT_FALSE(cuts[i].closed);
      ASSERT_GT(cuts[i].points.size(), cut.cut[i].size());
      cuts[i].points.resize(cut.cut[i].size());
      cuts[i].closed = true;
    }
  }
  // 5. Closed, no zero-length segment, no two contours within 0.01 mm of each other; 7. all
  // inside the page.
  for (const Contour& c : cuts) {
    ASSERT_TRUE(c.closed);
    ASSERT_GE(c.points.size(), 3u);
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      const Vec2 a = c.points[k], b = c.points[(k + 1) % c.points.size()];
      EXPECT_GT(std::hypot(b.x - a.x, b.y - a.y), 0.0);
      EXPECT_TRUE(a.x >= 0.0 && a.y >= 0.0 && a.x <= cut.width + 1e-9 && a.y <= cut.height + 1e-9);
    }
  }
  // Segments binned on a 0.5 mm grid; each vertex against the other contours' segments near it.
  const double cell = 0.5;
  std::map<std::pair<long, long>, std::vector<std::pair<std::size_t, std::size_t>>> grid;
  auto key = [&](Vec2 p) {
    return std::pair{static_cast<long>(std::floor(p.x / cell)),
                     static_cast<long>(std::floor(p.y / cell))};
  };
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const auto& pts = cuts[i].points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Vec2 a = pts[k], b = pts[(k + 1) % pts.size()];
      const auto [x0, y0] = key(glm::min(a, b));
      const auto [x1, y1] = key(glm::max(a, b));
      for (long x = x0; x <= x1; ++x) {
        for (long y = y0; y <= y1; ++y) grid[{x, y}].push_back({i, k});
      }
    }
  }
  std::size_t too_close = 0;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    for (Vec2 p : cuts[i].points) {
      const auto it = grid.find(key(p));
      if (it == grid.end()) continue;
      for (const auto& [j, k] : it->second) {
        if (j == i) continue;
        const auto& q = cuts[j].points;
        if (segment_distance(p, q[k], q[(k + 1) % q.size()]) < 0.01 - 1e-6) {
          if (++too_close < 4) {
            ADD_FAILURE() << "contour " << i << " (" << cuts[i].points.size() << " points, area "
                          << signed_area(cuts[i].points) << ") at " << p.x << "," << p.y << " is "
                          << segment_distance(p, q[k], q[(k + 1) % q.size()]) << " mm from contour "
                          << j << " (" << q.size() << " points, area " << signed_area(q) << ")";
          }
        }
      }
    }
  }
  EXPECT_EQ(too_close, 0u);
  // 6. A contour inside another comes before it.
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const bool j_in_i =
          inside(cuts[j].points[0], cuts[i].points) &&
          std::abs(signed_area(cuts[j].points)) < std::abs(signed_area(cuts[i].points));
      const bool i_in_j =
          inside(cuts[i].points[0], cuts[j].points) &&
          std::abs(signed_area(cuts[i].points)) < std::abs(signed_area(cuts[j].points));
      EXPECT_FALSE(i_in_j) << "contour " << i << " lies inside contour " << j << ", cut before it";
      (void)j_in_i;
    }
  }
}

// Rule 8: the DXF read back by an independent reader (ezdxf, Debian's python3-ezdxf) holds
// the same contours as the SVG: as many, on layer CUT, closed (a vinyl cut's run on past their
// start instead), with the same areas within 0.1 % (y points up there: they turn the other
// way).
void expect_dxf_holds(const Cut& cut) {
  TempDir dir;
  const fs::path dxf = dir.write("cut.dxf", cut_dxf(cut));
  const fs::path out = dir.path() / "contours.txt";
  // Each entity on a line: type, layer, closed, its point count, then its points.
  const std::string script =
      "import ezdxf, sys\n"
      "doc = ezdxf.readfile(sys.argv[1])\n"
      "with open(sys.argv[2], 'w') as f:\n"
      "    f.write(doc.dxfversion + '\\n')\n"
      "    for e in doc.modelspace():\n"
      "        pts = [(p[0], p[1]) for p in e.points()]\n"
      "        f.write('%s %s %d %d ' % (e.dxftype(), e.dxf.layer, e.is_closed, len(pts)))\n"
      "        f.write(' '.join('%.6f %.6f' % p for p in pts) + '\\n')\n";
  const fs::path py = dir.write("read.py", script);
  const std::string command =
      "/usr/bin/python3 " + py.string() + " " + dxf.string() + " " + out.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << "python3-ezdxf is needed (scripts/deps)";
  std::ifstream in(out);
  std::string version;
  std::getline(in, version);
  EXPECT_EQ(version, "AC1009");
  std::vector<std::vector<Vec2>> contours;
  for (std::string type, layer; in >> type >> layer;) {
    int closed = 0;
    std::size_t count = 0;
    in >> closed >> count;
    std::vector<Vec2> points(count);
    for (Vec2& p : points) in >> p.x >> p.y;
    EXPECT_EQ(type, "POLYLINE");
    if (layer != "CUT") continue;
    EXPECT_EQ(closed, cut.overlap > 0.0 ? 0 : 1);
    contours.push_back(std::move(points));
  }
  ASSERT_EQ(contours.size(), cut.cut.size());
  for (std::size_t k = 0; k < contours.size(); ++k) {
    // A vinyl path's run-on past its start is not part of the contour.
    std::vector<Vec2> c = contours[k];
    if (cut.overlap > 0.0 && c.size() > cut.cut[k].size()) c.resize(cut.cut[k].size());
    const double svg_area = -signed_area(cut.cut[k]);
    EXPECT_NEAR(signed_area(c), svg_area, 0.001 * std::abs(svg_area) + 1e-4) << "contour " << k;
  }
}

TEST(Cut, EveryExampleGivesAFileACutterTakesAsItIs) {
  int checked = 0;
  for (const auto& [name, plan] : example_plans()) {
    SCOPED_TRACE(name);
    const SceneLayout laid_out = plan.lay_out();
    const Cut cut = plan.cut(laid_out);
    EXPECT_GE(cut.cut.size(), plan.scene().cut.mode == CutMode::lace ? 1u : 10u);
    expect_cutter_ready(cut_svg(cut, name), cut);
    expect_dxf_holds(cut);
    EXPECT_LE(cut.travel, cut.travel_unordered + 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// The ink of the cut's contours filled, and of the ornament drawn, in pixels: each pixel
// counts by its coverage. The ornament's coverage comes from two renders, on white and on
// black: an opaque ink c over a background b at coverage a gives a c + (1 - a) b, so the
// difference of the two is (1 - a) times 255, whatever the ink's colour.
double ink_of_cut(const Cut& cut, int w, int h, double px_per_mm) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_A8, w, h);
  cairo_t* cr = cairo_create(s);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  cairo_scale(cr, px_per_mm, px_per_mm);
  for (const auto& c : cut.cut) {
    cairo_move_to(cr, c[0].x, c[0].y);
    for (std::size_t k = 1; k < c.size(); ++k) cairo_line_to(cr, c[k].x, c[k].y);
    cairo_close_path(cr);
  }
  cairo_fill(cr);
  cairo_surface_flush(s);
  double ink = 0.0;
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) ink += data[y * stride + x] / 255.0;
  }
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return ink;
}

cairo_surface_t* png_surface(const std::string& png) {
  struct Reader {
    const std::string* bytes;
    std::size_t at = 0;
  } reader{&png};
  return cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* data, unsigned int length) {
        auto* r = static_cast<Reader*>(closure);
        if (r->at + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
        std::copy_n(r->bytes->data() + r->at, length, data);
        r->at += length;
        return CAIRO_STATUS_SUCCESS;
      },
      &reader);
}

// Per pixel, how much of it the drawing's ink covers (0 to 1), by the two renders as above.
std::vector<double> coverage_of_drawing(Drawing d, double dpi, int& w, int& h) {
  d.background = "#ffffff";
  cairo_surface_t* white = png_surface(render(d, RenderFormat::png, {.dpi = dpi}));
  d.background = "#000000";
  cairo_surface_t* black = png_surface(render(d, RenderFormat::png, {.dpi = dpi}));
  w = cairo_image_surface_get_width(white);
  h = cairo_image_surface_get_height(white);
  const int stride = cairo_image_surface_get_stride(white);
  std::vector<double> out(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const auto* a =
        reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(white) + y * stride);
    const auto* b =
        reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(black) + y * stride);
    for (int x = 0; x < w; ++x) {
      double through = 0.0;
      for (int shift : {0, 8, 16}) {
        through +=
            (static_cast<int>((a[x] >> shift) & 0xff) - static_cast<int>((b[x] >> shift) & 0xff)) /
            255.0;
      }
      out[static_cast<std::size_t>(y) * w + x] = std::clamp(1.0 - through / 3.0, 0.0, 1.0);
    }
  }
  cairo_surface_destroy(white);
  cairo_surface_destroy(black);
  return out;
}

double ink_of_drawing(const Drawing& d, double dpi, int& w, int& h) {
  const std::vector<double> coverage = coverage_of_drawing(d, dpi, w, h);
  return std::accumulate(coverage.begin(), coverage.end(), 0.0);
}

// The cut file as a viewer reads it: librsvg draws it (its mm size, viewBox and paths as
// written) at 1 px per 0.1 mm, with its CUT contours filled (one path, even-odd, so that holes
// stay open) instead of stroked; red coverage per pixel.
std::vector<double> coverage_of_cut_file(const std::string& svg, int w, int h) {
  std::string d;
  static const std::regex path(
      R"re(<path style="fill:none;stroke:#ff0000;stroke-width:0.025" d="([^"]*)"/>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator();
       ++it) {
    d += (*it)[1].str() + " ";
  }
  std::string filled = std::regex_replace(svg, path, "");
  const std::string layer = "inkscape:label=\"CUT\" inkscape:groupmode=\"layer\">";
  const std::size_t at = filled.find(layer);
  EXPECT_NE(at, std::string::npos);
  filled.insert(at + layer.size(),
                "<path style=\"fill:#ff0000;fill-rule:evenodd;stroke:none\" d=\"" + d + "\"/>");
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(s);
  GError* error = nullptr;
  RsvgHandle* handle = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(filled.data()),
                                                 filled.size(), &error);
  EXPECT_NE(handle, nullptr) << (error ? error->message : "");
  const RsvgRectangle viewport{0, 0, static_cast<double>(w), static_cast<double>(h)};
  EXPECT_TRUE(rsvg_handle_render_document(handle, cr, &viewport, &error));
  g_object_unref(handle);
  cairo_destroy(cr);
  cairo_surface_flush(s);
  std::vector<double> out(static_cast<std::size_t>(w) * h);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < h; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(s) + y * stride);
    for (int x = 0; x < w; ++x) out[static_cast<std::size_t>(y) * w + x] = (row[x] >> 24) / 255.0;
  }
  cairo_surface_destroy(s);
  return out;
}

// The cut file drawn by librsvg at 1 px per 0.1 mm lies on the ornament drawn at the same
// size: the ink outside what the red outline encloses, and what it encloses beyond the ink,
// are each under half a percent of the ink (1.5 % for elements a millimetre across).
TEST(Cut, TheCutFileDrawnByLibrsvgEnclosesTheInk) {
  for (const std::string name : {"garland.json", "laser-lace.json", "balanced-border.json"}) {
    SCOPED_TRACE(name);
    Scene scene = load_scene(kExamples / name);
    scene.cut.mode = CutMode::pieces;
    scene.cut.min_feature = 0.0;
    scene.cut.min_area = 0.0;
    scene.cut.kerf = 0.0;
    scene.cut.curve = false;
    const Plan plan = Plan::from_scene(scene, name, kExamples);
    const SceneLayout laid_out = plan.lay_out();
    Drawing d = plan.drawing(laid_out);
    d.show.curve = false;
    int w = 0, h = 0;
    const std::vector<double> ink = coverage_of_drawing(d, 254.0, w, h);
    const std::vector<double> cut = coverage_of_cut_file(cut_svg(plan.cut(laid_out), name), w, h);
    double total = 0.0, outside = 0.0, beyond = 0.0;
    for (std::size_t k = 0; k < ink.size(); ++k) {
      total += ink[k];
      outside += std::max(0.0, ink[k] - cut[k]);
      beyond += std::max(0.0, cut[k] - ink[k]);
    }
    ASSERT_GT(total, 1000.0);
    // Chords within 0.01 mm of the curves lie inside them where they bulge: on elements a
    // millimetre across (the border's smallest) that is up to a percent of their ink.
    const double tolerance = name == "balanced-border.json" ? 0.015 : 0.005;
    EXPECT_LT(outside / total, tolerance);
    EXPECT_LT(beyond / total, tolerance);
  }
}

// The outline is the elements' union: the area the cut encloses is the area their ink covers,
// each rasterised on its own (the cut by Cairo from the file's contours, the ornament by
// flourish's render through librsvg), within half a percent.
TEST(Cut, TheOutlineEnclosesWhatTheElementsCover) {
  for (const std::string name : {"garland.json", "figure-e-floral.json", "balanced-border.json"}) {
    SCOPED_TRACE(name);
    Scene scene = load_scene(kExamples / name);
    scene.cut.min_feature = 0.0;  // nothing removed: the outline alone
    scene.cut.min_area = 0.0;
    scene.cut.curve = false;
    const Plan plan = Plan::from_scene(scene, name, kExamples);
    const SceneLayout laid_out = plan.lay_out();
    const Cut cut = plan.cut(laid_out);
    Drawing d = plan.drawing(laid_out);
    d.show.curve = false;
    const double dpi = 254.0;  // 10 px per mm
    int w = 0, h = 0;
    const double drawn = ink_of_drawing(d, dpi, w, h);
    const double cut_ink = ink_of_cut(cut, w, h, dpi / 25.4);
    ASSERT_GT(drawn, 0.02 * w * h);
    EXPECT_NEAR(cut_ink / drawn, 1.0, 0.005) << "drawn " << drawn << ", cut " << cut_ink;
  }
}

// A scene of one motif of our own, in a folder of its own.
fs::path scene_of(const TempDir& dir, const std::string& motif, const std::string& cut) {
  dir.write("m.svg", motif);
  return dir.write("scene.json", R"({"flourish": 1, "seed": 3,
    "canvas": {"width": 200, "height": 120, "unit": "mm"},
    "curves": [{"points": [[20, 60], [80, 30], [120, 90], [180, 60]], "width": 1}],
    "seeding": {"sample_distance": 12}, "radius": {"min": 4, "max": 12},
    "motifs": {"list": [{"file": "m.svg", "min": 4, "max": 12}]}, "cut": )" +
                                     cut + "}");
}

constexpr const char* kBlob =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
    "<path d='M50 5 C80 5 95 30 95 50 C95 80 70 95 50 95 C20 95 5 70 5 50 C5 25 25 5 50 5 Z' "
    "fill='#336699'/></svg>";

// A cut that the cleaning leaves empty is refused, naming the setting that took it all, not
// written as an empty file.
TEST(Cut, NothingLeftToCutIsAnError) {
  TempDir dir;
  // Hairline rings, 0.2 mm at the largest element: under a 0.5 mm minimum feature.
  const std::string rings =
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
      "<circle cx='50' cy='50' r='45' fill='none' stroke='#000' stroke-width='0.8'/></svg>";
  const Plan plan = Plan::open(scene_of(dir, rings, R"({"curve": false})"));
  try {
    (void)plan.cut(plan.lay_out());
    FAIL() << "an empty cut was made";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/cut/min_feature");
    EXPECT_NE(std::string(e.what()).find("nothing is left to cut"), std::string::npos) << e.what();
  }
  // Nor is a stencil's sheet with no hole in it written.
  const Plan stencil = Plan::open(scene_of(dir, rings, R"({"curve": false, "mode": "stencil"})"));
  EXPECT_THROW((void)stencil.cut(stencil.lay_out()), InputError);
  // A finer beam cuts them.
  const Plan fine = Plan::open(scene_of(dir, rings, R"({"curve": false, "min_feature": 0.05})"));
  EXPECT_GT(fine.cut(fine.lay_out()).cut.size(), 10u);
}

TEST(Cut, OpenStrokesSelfIntersectionsAndSliversGiveClosedOutlines) {
  TempDir dir;
  const std::string motif =
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
      // an open stroke with round caps
      "<path d='M10 90 Q50 10 90 90' fill='none' stroke='#000' stroke-width='8' "
      "stroke-linecap='round'/>"
      // a bow tie: self-intersecting, nonzero
      "<path d='M20 20 L80 60 L80 20 L20 60 Z' fill='#a00'/>"
      // a zero-area sliver
      "<path d='M10 10 L90 10 L10 10 Z' fill='#0a0'/>"
      "</svg>";
  const Plan plan = Plan::open(scene_of(dir, motif, R"({"curve": false})"));
  const Cut cut = plan.cut(plan.lay_out());
  ASSERT_GT(cut.cut.size(), 5u);
  expect_cutter_ready(cut_svg(cut, "t"), cut);
  for (const auto& c : cut.cut) EXPECT_GT(std::abs(signed_area(c)), 0.25 - 1e-9);
}

TEST(Cut, TextInAMotifIsNamedInAWarning) {
  TempDir dir;
  const std::string motif =
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
      "<circle cx='50' cy='50' r='40' fill='#369'/><text x='20' y='50'>Hi</text></svg>";
  const Plan plan = Plan::open(scene_of(dir, motif, "{}"));
  const Cut cut = plan.cut(plan.lay_out());
  const auto it = std::find_if(cut.warnings.begin(), cut.warnings.end(),
                               [](const Warning& w) { return w.code == "cut-motif-text"; });
  ASSERT_NE(it, cut.warnings.end());
  EXPECT_NE(it->message.find("m.svg"), std::string::npos) << it->message;
}

// A neck thinner than the minimum feature is opened (two pieces), and said; with none asked,
// the dumbbell stays one piece.
TEST(Cut, NecksThinnerThanTheMinimumFeatureAreRemoved) {
  const std::string dumbbell =
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
      "<circle cx='20' cy='50' r='18' fill='#000'/><circle cx='80' cy='50' r='18' fill='#000'/>"
      "<rect x='20' y='49.8' width='60' height='0.4' fill='#000'/></svg>";
  auto pieces = [&](const std::string& cut_settings, Warnings* warnings) {
    TempDir dir;
    const Plan plan = Plan::open(scene_of(dir, dumbbell, cut_settings));
    const Cut cut = plan.cut(plan.lay_out());
    if (warnings) *warnings = cut.warnings;
    return cut.cut.size();
  };
  Warnings said;
  const std::size_t kept = pieces(R"({"curve": false, "min_feature": 0})", nullptr);
  const std::size_t opened = pieces(R"({"curve": false, "min_feature": 1})", &said);
  EXPECT_EQ(opened, 2 * kept);
  EXPECT_TRUE(std::any_of(said.begin(), said.end(),
                          [](const Warning& w) { return w.code == "cut-min-feature"; }));
}

TEST(Cut, KerfGrowsEveryPieceByHalfOfIt) {
  TempDir dir;
  auto area = [&](const std::string& settings) {
    const Plan plan = Plan::open(scene_of(dir, kBlob, settings));
    const Cut cut = plan.cut(plan.lay_out());
    double a = 0.0, perimeter = 0.0;
    for (const auto& c : cut.cut) {
      a += signed_area(c);
      for (std::size_t k = 0; k < c.size(); ++k) {
        perimeter += std::hypot(c[(k + 1) % c.size()].x - c[k].x, c[(k + 1) % c.size()].y - c[k].y);
      }
    }
    return std::pair{std::abs(a), perimeter};
  };
  const auto [bare, perimeter] = area(R"({"curve": false, "kerf": 0})");
  const auto [grown, unused] = area(R"({"curve": false, "kerf": 0.4})");
  (void)unused;
  // Each piece grows by its perimeter times 0.2 mm (and a little more at convex turns).
  EXPECT_NEAR(grown - bare, perimeter * 0.2, perimeter * 0.2 * 0.05);
}

TEST(Cut, MirrorFrameAndScoreDoWhatTheySay) {
  TempDir dir;
  const Plan plain = Plan::open(scene_of(dir, kBlob, R"({"curve": false})"));
  const Cut a = plain.cut(plain.lay_out());
  const Plan mirrored =
      Plan::open(scene_of(dir, kBlob, R"({"curve": false, "mirror": true, "frame": 5,
                                          "score_curve": true})"));
  const Cut b = mirrored.cut(mirrored.lay_out());
  ASSERT_EQ(b.cut.size(), a.cut.size() + 1);
  // The frame comes last, 5 mm inside the 200 x 120 mm page.
  const auto& frame = b.cut.back();
  ASSERT_EQ(frame.size(), 4u);
  for (Vec2 v : frame) {
    EXPECT_TRUE(std::abs(v.x - 5) < 1e-9 || std::abs(v.x - 195) < 1e-9);
    EXPECT_TRUE(std::abs(v.y - 5) < 1e-9 || std::abs(v.y - 115) < 1e-9);
  }
  // Mirrored: every piece's box reflected about the page's middle.
  auto boxes = [](const Cut& c, bool mirror) {
    std::multiset<std::pair<long, long>> out;
    for (std::size_t i = 0; i < c.cut.size(); ++i) {
      if (c.cut[i].size() == 4) continue;  // the frame
      double lo = 1e9, top = 1e9;
      for (Vec2 v : c.cut[i])
        lo = std::min(lo, mirror ? 200.0 - v.x : v.x), top = std::min(top, v.y);
      out.insert({std::lround(lo * 100), std::lround(top * 100)});
    }
    return out;
  };
  EXPECT_EQ(boxes(b, false), boxes(a, true));
  ASSERT_EQ(b.score.size(), 1u);
  const std::string svg = cut_svg(b, "t");
  expect_cutter_ready(svg, b);
  EXPECT_EQ(read_layers(svg).at("SCORE").size(), 1u);
}

TEST(Cut, SettingsItCannotMakeAreRefusedNamingTheKey) {
  TempDir dir;
  for (const auto& [settings, pointer] : std::vector<std::pair<std::string, std::string>>{
           {R"({"frame": 70})", "/cut/frame"},
           {R"({"mode": "stencil", "frame": 60})", "/cut/frame"}}) {
    SCOPED_TRACE(settings);
    const Plan plan = Plan::open(scene_of(dir, kBlob, settings));
    try {
      plan.cut(plan.lay_out());
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), pointer);
      EXPECT_NE(e.file().find("scene.json"), std::string::npos);
    }
  }
  // Out of range and unknown keys: the scene reader's own errors.
  for (const auto& [settings, pointer] : std::vector<std::pair<std::string, std::string>>{
           {R"({"kerf": 3})", "/cut/kerf"},
           {R"({"bridge": 0.1})", "/cut/bridge"},
           {R"({"min_feature": -1})", "/cut/min_feature"},
           {R"({"mode": "tiles"})", "/cut/mode"},
           {R"({"kerff": 1})", "/cut/kerff"}}) {
    SCOPED_TRACE(settings);
    try {
      Plan::open(scene_of(dir, kBlob, settings));
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), pointer);
    }
  }
}

TEST(Cut, SettingsSurviveASaveAndALoad) {
  Scene s;
  s.curves.push_back({});
  s.curves[0].points = {{10, 10}, {200, 300}};
  s.cut.kerf = 0.15;
  s.cut.min_feature = 0.8;
  s.cut.frame = 3;
  s.cut.mirror = true;
  s.cut.score_curve = true;
  EXPECT_EQ(parse_scene(scene_to_json(s), "s.json"), s);
}

// Lace: the band and every element one piece, hung together by bridges: exactly one contour
// lies outside all others, and the file is as a cutter takes it.
TEST(Cut, LaceIsOnePieceInEveryExample) {
  for (const auto& [name, opened] : example_plans()) {
    SCOPED_TRACE(name);
    Scene scene = opened.scene();
    scene.cut.mode = CutMode::lace;
    const Project& project = opened.project();
    const std::string settings = project.settings_name;
    const Plan plan =
        Plan::from_scene(scene, name, settings.empty() ? project.dir : project.settings_dir);
    const Cut cut = plan.cut(plan.lay_out());
    std::size_t outer = 0;
    for (std::size_t i = 0; i < cut.cut.size(); ++i) {
      bool inside_another = false;
      for (std::size_t j = 0; j < cut.cut.size() && !inside_another; ++j) {
        inside_another = j != i && inside(cut.cut[i][0], cut.cut[j]) &&
                         std::abs(signed_area(cut.cut[i])) < std::abs(signed_area(cut.cut[j]));
      }
      outer += inside_another ? 0 : 1;
    }
    EXPECT_EQ(outer, 1u);
    expect_cutter_ready(cut_svg(cut, name), cut);
    expect_dxf_holds(cut);
  }
}

// Stencil: one sheet with the ornament as holes in it, and nothing that falls out: every
// contour but the sheet's edge lies inside the sheet and inside nothing else.
TEST(Cut, AStencilIsOneSheetWithHolesAndNoLooseIsland) {
  for (const auto& [name, opened] : example_plans()) {
    SCOPED_TRACE(name);
    Scene scene = opened.scene();
    scene.cut.mode = CutMode::stencil;
    const Project& project = opened.project();
    const Plan plan = Plan::from_scene(
        scene, name, project.settings_name.empty() ? project.dir : project.settings_dir);
    const Cut cut = plan.cut(plan.lay_out());
    ASSERT_GT(cut.cut.size(), 10u);
    std::size_t sheets = 0;
    for (std::size_t i = 0; i < cut.cut.size(); ++i) {
      std::size_t around = 0;
      for (std::size_t j = 0; j < cut.cut.size(); ++j) {
        around += j != i && inside(cut.cut[i][0], cut.cut[j]) &&
                          std::abs(signed_area(cut.cut[i])) < std::abs(signed_area(cut.cut[j]))
                      ? 1
                      : 0;
      }
      if (around == 0) ++sheets;
      EXPECT_LE(around, 1u) << "contour " << i << " is an island in a hole";
    }
    EXPECT_EQ(sheets, 1u);
    // The sheet is the page's edge, cut last.
    const auto& edge = cut.cut.back();
    EXPECT_NEAR(std::abs(signed_area(edge)), cut.width * cut.height,
                0.001 * 2.0 * (cut.width + cut.height));  // its corners on the micrometre grid
    expect_cutter_ready(cut_svg(cut, name), cut);
    expect_dxf_holds(cut);
  }
}

// For a vinyl cutter each path runs on half a millimetre past its start, along its first
// edge, so that the blade's cut closes; the weeding box comes last, round everything; slivers
// under a millimetre go (vinyl's minimum feature).
TEST(Cut, VinylPathsOverlapTheirStartAndAWeedingBoxHoldsTheDesign) {
  TempDir dir;
  const Plan plan =
      Plan::open(scene_of(dir, kBlob, R"({"curve": false, "target": "vinyl", "weed_box": true})"));
  const Cut cut = plan.cut(plan.lay_out());
  EXPECT_EQ(plan.scene().cut.feature(), 1.0);
  ASSERT_GT(cut.cut.size(), 3u);
  const std::string svg = cut_svg(cut, "vinyl");
  const auto paths = read_layers(svg).at("CUT");
  ASSERT_EQ(paths.size(), cut.cut.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Contour& c = paths[i];
    EXPECT_FALSE(c.closed);  // no Z: it runs on instead
    const std::size_t n = cut.cut[i].size();
    ASSERT_GE(c.points.size(), n + 2);
    // Back at the start, then 0.5 mm along the way it began.
    EXPECT_NEAR(c.points[n].x, c.points[0].x, 1e-9);
    EXPECT_NEAR(c.points[n].y, c.points[0].y, 1e-9);
    double run = 0.0;
    for (std::size_t k = n; k + 1 < c.points.size(); ++k) {
      run += std::hypot(c.points[k + 1].x - c.points[k].x, c.points[k + 1].y - c.points[k].y);
    }
    EXPECT_NEAR(run, kVinylOverlap, 0.002);
  }
  const auto& box = cut.cut.back();
  ASSERT_EQ(box.size(), 4u);
  for (std::size_t i = 0; i + 1 < cut.cut.size(); ++i) {
    for (Vec2 v : cut.cut[i]) EXPECT_TRUE(inside(v, box));
  }
  // The DXF: open polylines that end past their start.
  const std::string dxf = cut_dxf(cut);
  EXPECT_EQ(dxf.find("\n 70\n     1\n"), std::string::npos);  // no closed flag on a polyline
}

// A bridge is cut.bridge wide: two blobs far apart, joined, add about its width times the
// gap between them.
TEST(Cut, ALaceBridgeIsAsWideAsAsked) {
  TempDir dir;
  const std::string two =
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
      "<rect x='0' y='40' width='20' height='20'/><rect x='80' y='40' width='20' height='20'/>"
      "</svg>";
  auto area = [&](const std::string& settings) {
    const Plan plan = Plan::open(scene_of(dir, two, settings));
    const Cut cut = plan.cut(plan.lay_out());
    double a = 0.0;
    for (const auto& c : cut.cut) a += signed_area(c);
    return std::pair{std::abs(a), cut.cut.size()};
  };
  const auto [apart, pieces] = area(R"({"curve": false, "min_feature": 0})");
  const auto [one, contours] = area(R"({"curve": false, "min_feature": 0, "mode": "lace",
                                        "bridge": 2})");
  EXPECT_GT(pieces, 4u);
  EXPECT_EQ(contours, 1u);
  // Each of the pieces - 1 bridges is 2 mm wide; within a motif the rectangles are 60 % of its
  // box apart, and motifs are 8 to 24 mm, so a bridge adds at least 2 x 4.8 mm.
  EXPECT_GT(one - apart, (pieces - 1) * 2.0 * 4.0);
}

// engrave_detail: what is painted over other paint of another colour (the leaves' veins, the
// flowers' hearts) is filled black on ENGRAVE, inside the pieces; a motif of one colour has
// none.
TEST(Cut, EngravedDetailIsTheInnerPaintInsideThePieces) {
  Scene scene = load_scene(kExamples / "garland.json");
  scene.cut.engrave_detail = true;
  const Plan plan = Plan::from_scene(scene, "garland.json", kExamples);
  const Cut cut = plan.cut(plan.lay_out());
  ASSERT_GT(cut.engrave.size(), 40u);
  double engraved = 0.0, pieces = 0.0;
  for (const auto& region : cut.engrave) {
    for (const auto& c : region) engraved += std::abs(signed_area(c)) * (&c == &region[0] ? 1 : -1);
    // Inside a piece: its first point lies inside some contour of the cut.
    EXPECT_TRUE(std::any_of(cut.cut.begin(), cut.cut.end(),
                            [&](const std::vector<Vec2>& c) { return inside(region[0][0], c); }));
  }
  for (const auto& c : cut.cut) pieces += std::abs(signed_area(c));
  EXPECT_GT(engraved, 0.05 * pieces);
  EXPECT_LT(engraved, 0.6 * pieces);
  const std::string svg = cut_svg(cut, "g");
  expect_cutter_ready(svg, cut);
  EXPECT_EQ(read_layers(svg).at("ENGRAVE").size(), cut.engrave.size());
  EXPECT_NE(svg.find("fill:#000000;fill-rule:evenodd;stroke:none"), std::string::npos);

  TempDir dir;
  const Plan plain = Plan::open(scene_of(dir, kBlob, R"({"engrave_detail": true})"));
  EXPECT_TRUE(plain.cut(plain.lay_out()).engrave.empty());
}

}  // namespace
}  // namespace flourish
