// Opening inputs: scene files, guide drawings and their artwork.
#include "flourish/project.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <set>
#include <system_error>

#include "../io/read_file.hpp"
#include "flourish/error.hpp"
#include "flourish/guide.hpp"
#include "flourish/motif.hpp"

namespace flourish {
namespace fs = std::filesystem;
namespace {

std::string number(double v) { return format_number(v, 6); }

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A colour the scene may give and its style may: the scene's, else the style's, else
// SCENE.md's default.
std::string colour_of(const std::optional<std::string>& own, const std::optional<Style>& style,
                      std::optional<std::string> Style::*key, const char* fallback) {
  if (own) return *own;
  if (style && (*style).*key) return *((*style).*key);
  return fallback;
}
constexpr const char* kPage = "#ffffff";
constexpr const char* kCurve = "#000000";
constexpr const char* kOutline = "#ff8800";

// Motif i of a laid-out scene, measured: its file beside whoever named it (the scene, a
// guide's settings, the style file), then in the motif library. None for an entry with no
// file (no style file: nothing to draw).
std::optional<Motif> listed_motif(const MotifEntry& m, const fs::path& dir, const fs::path& root,
                                  const std::string& source, const std::string& where,
                                  const std::string& language = "en") {
  if (m.file.empty()) return std::nullopt;
  const fs::path file =
      find_scene_file(m.file, dir, source, where, "motif file \"" + m.file + "\"", root);
  try {
    return load_motif(
        file, {.anchor = m.anchor, .up = m.up.value_or(Vec2{0.0, -1.0}), .language = language});
  } catch (const InputError& e) {
    // Name who asked for it, then what is wrong with the file.
    throw InputError(source, where, std::string("motif ") + e.what());
  }
}

std::optional<Motif> scene_motif(const SceneLayout& r, std::size_t i,
                                 const std::string& language = "en") {
  const SceneLayout::MotifOrigin& o = r.motif_origins[i];
  return listed_motif(r.motifs[i], o.dir, o.root, o.source, o.pointer + "/file", language);
}

}  // namespace

namespace {

// Who names a style's motifs in messages, and where its motif files resolve first.
std::string style_source(const Style& style) {
  return style.file.empty() ? style.name : style.file.string();
}
fs::path style_dir(const Style& style) {
  return style.file.empty() ? motif_library_dir() : style.file.parent_path();
}
std::string style_motif_pointer(std::size_t i) { return "/motifs/" + std::to_string(i) + "/file"; }

}  // namespace

fs::path style_motif_file(const Style& style, std::size_t i) {
  const fs::path dir = style_dir(style);
  return find_scene_file(style.motifs[i].file, dir, style_source(style), style_motif_pointer(i),
                         "motif file \"" + style.motifs[i].file + "\"", dir);
}

Motif style_motif(const Style& style, std::size_t i) {
  const fs::path dir = style_dir(style);
  std::optional<Motif> m =
      listed_motif(style.motifs[i], dir, dir, style_source(style), style_motif_pointer(i));
  if (!m) throw InputError(style_source(style), style_motif_pointer(i), "a motif needs a file");
  return std::move(*m);
}

Style style_option(const std::string& style, const std::string& source) {
  const bool is_path = style.ends_with(".json") || style.find('/') != std::string::npos;
  if (!is_path) return load_builtin_style(style, source, "");
  return load_style(fs::absolute(style));
}

namespace {

// The first non-blank byte of a file, to tell an SVG from JSON by content ('<' for gzip
// data, a compressed SVG).
char first_char(const fs::path& path) {
  if (!io::not_a_regular_file(path).empty()) return 0;  // refused when read, never waited on
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  if (in.peek() == 0x1f) return '<';
  while (in.get(c)) {
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n' && c != '\xef' && c != '\xbb' &&
        c != '\xbf') {
      return c;
    }
  }
  return 0;
}

bool is_guide_file(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg" || ext == ".svgz") return true;
  if (ext == ".json") return false;
  return first_char(path) == '<';
}

// "#rrggbb" for the forms a drawing gives ("#rgb", "#rrggbb", any case), else `fallback`.
std::optional<std::string> scene_colour(const std::string& paint) {
  auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
  std::string p = paint;
  std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return std::tolower(c); });
  if (p.size() == 7 && p[0] == '#' && std::all_of(p.begin() + 1, p.end(), hex)) return p;
  if (p.size() == 4 && p[0] == '#' && std::all_of(p.begin() + 1, p.end(), hex)) {
    return std::string{'#', p[1], p[1], p[2], p[2], p[3], p[3]};
  }
  if (p == "black") return "#000000";
  if (p == "white") return "#ffffff";
  return std::nullopt;
}

// One canvas unit's physical size from the guide's width and height: mm, in or pt when it is
// exactly one of them, else px at the dpi that gives it.
void set_physical_size(Canvas& canvas, const svg::Document& doc) {
  const double px_per_unit = doc.width_px / doc.width;
  auto is = [&](double v) { return std::abs(px_per_unit - v) <= 1e-9 * v; };
  canvas.unit = CanvasUnit::px;
  canvas.dpi = 96.0;
  if (is(96.0 / 25.4)) {
    canvas.unit = CanvasUnit::mm;
  } else if (is(96.0)) {
    canvas.unit = CanvasUnit::in;
  } else if (is(96.0 / 72.0)) {
    canvas.unit = CanvasUnit::pt;
  } else if (!is(1.0)) {
    canvas.dpi = std::clamp(96.0 / px_per_unit, 1e-3, 1e5);
  }
}

// The scene's imports as artwork. They resolve where the scene is: for a guide, its
// settings file.
void add_imports(Project& project, const OpenOptions& options) {
  const Scene& scene = project.scene;
  const bool settings = !project.settings_name.empty();
  const std::string& scene_name = settings ? project.settings_name : project.name;
  const fs::path& scene_dir = settings ? project.settings_dir : project.dir;
  const svg::ReadOptions reading{.strict = options.strict, .language = options.language};
  std::map<std::string, Artwork> read;
  for (std::size_t i = 0; i < scene.imports.size(); ++i) {
    const Import& im = scene.imports[i];
    const std::string where = "/imports/" + std::to_string(i) + "/file";
    const fs::path file = fs::path(im.file).is_absolute() ? fs::path(im.file) : scene_dir / im.file;
    if (!is_within(file, scene_dir)) {
      throw InputError(
          scene_name, where,
          "\"" + im.file + "\" is outside the scene's folder, which is all flourish reads");
    }
    if (std::string why = io::not_a_regular_file(file); !why.empty()) {
      throw InputError(scene_name, where, file.string() + " " + why);
    }
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      throw InputError(scene_name, where, "no such file: " + file.string());
    }
    // A file imported many times is read, checked and measured once.
    auto known = read.find(file.lexically_normal().string());
    if (known == read.end()) {
      const std::string text = svg::read_svg_text(file);
      const svg::Document doc = svg::read_svg(text, file.string(), reading);
      if (!(doc.width_px > 0.0 && doc.height_px > 0.0)) {
        throw InputError(file.string(), "",
                         "the artwork has no size: give its root a viewBox, or a width and height");
      }
      for (const Warning& w : doc.warnings) project.warnings.push_back(w);
      Artwork art;
      art.name = file.string();
      art.svg = svg::normalized_svg(text, art.name, reading);
      // (A file in the working folder has no parent: "." is where its images are.)
      art.base_dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
      art.references = svg::referenced_files(art.svg, art.name, art.base_dir);
      art.width = doc.width_px;
      art.height = doc.height_px;
      known = read.emplace(file.lexically_normal().string(), std::move(art)).first;
    }
    Artwork art = known->second;
    const double r = im.rotate * std::numbers::pi / 180.0;
    const svg::Affine place{1, 0, 0, 1, im.at.x, im.at.y};
    const svg::Affine turn{std::cos(r), std::sin(r), -std::sin(r), std::cos(r), 0, 0};
    const svg::Affine size{im.scale, 0, 0, im.scale, 0, 0};
    art.to_canvas = place * turn * size;
    project.artworks.push_back(std::move(art));
  }
}

Project open_guide(const fs::path& path, const OpenOptions& options) {
  Project p;
  p.kind = InputKind::guide;
  p.name = path.string();
  p.dir = path.parent_path();
  const svg::Guide guide = svg::load_guide(
      path, {.strict = options.strict, .language = options.language}, options.selection);
  const svg::Document& doc = guide.document;
  p.origin = doc.origin;
  if (!(doc.width > 0.0 && doc.height > 0.0)) {
    throw InputError(p.name, "line 1",
                     "the guide has no size: give its root a viewBox (or a width and height)");
  }
  p.warnings = doc.warnings;

  if (options.settings) {
    p.settings_name = options.settings->string();
    p.settings_dir = options.settings->parent_path();
    p.scene = load_scene(*options.settings, {.settings_only = true});
    if (!p.scene.curves.empty() || !p.scene.no_draw.empty()) {
      p.warnings.push_back({"settings-geometry-replaced",
                            options.settings->string() +
                                ": its curves and no_draw polygons are replaced by the guide's"});
    }
    add_imports(p, options);  // against the settings file's folder
  }
  Scene& s = p.scene;
  s.canvas.width = doc.width;
  s.canvas.height = doc.height;
  set_physical_size(s.canvas, doc);
  size_default_radius(s);
  // The scene's limits, said where the drawing breaks them.
  auto element = [&](const std::string& id, int line) {
    return "line " + std::to_string(line) + (id.empty() ? "" : " <... id=\"" + id + "\">");
  };
  auto check_point = [&](Vec2 v, const std::string& id, int line) {
    if (!(std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate)) {
      throw InputError(p.name, element(id, line),
                       "a coordinate beyond " + std::to_string(static_cast<long>(kMaxCoordinate)) +
                           " units from the origin (after its transforms)");
    }
  };
  for (const svg::GuideCurve& gc : guide.curves) {
    for (const Bezier& b : gc.beziers) {
      for (Vec2 v : b) check_point(v, gc.id, gc.line);
    }
    if (!(gc.stroke_width <= kMaxStrokeWidth)) {
      throw InputError(p.name, element(gc.id, gc.line),
                       "a curve stroke " + number(gc.stroke_width) + " wide; at most " +
                           std::to_string(static_cast<long>(kMaxStrokeWidth)));
    }
  }
  for (const svg::GuidePolygon& poly : guide.no_draw) {
    for (Vec2 v : poly.points) check_point(v, poly.id, poly.line);
  }
  s.curves.clear();
  for (const svg::GuideCurve& gc : guide.curves) {
    SceneCurve c;
    c.beziers = gc.beziers;
    c.points.push_back(gc.beziers.front()[0]);
    for (const Bezier& b : gc.beziers) c.points.push_back(b[3]);
    c.closed = gc.closed;
    // Drawn without a stroke: a hidden curve, seeded along but neither drawn nor an obstacle.
    if (gc.stroke_width > 0.0) {
      c.width = gc.stroke_width;
      c.color = scene_colour(gc.stroke);
    } else {
      c.display = CurveDisplay::hidden;
    }
    s.curves.push_back(std::move(c));
  }
  s.no_draw.clear();
  for (const svg::GuidePolygon& poly : guide.no_draw) s.no_draw.push_back(poly.points);
  // The density regions: the settings name the drawing's shapes by id; a shape they do not
  // name has no settings of its own, and is said.
  for (const svg::GuidePolygon& poly : guide.regions) {
    for (Vec2 v : poly.points) check_point(v, poly.id, poly.line);
  }
  std::set<std::string, std::less<>> named;
  for (std::size_t k = 0; k < s.regions.size(); ++k) {
    SceneRegion& region = s.regions[k];
    if (region.id.empty()) continue;
    const auto shape = std::find_if(guide.regions.begin(), guide.regions.end(),
                                    [&](const svg::GuidePolygon& g) { return g.id == region.id; });
    if (shape == guide.regions.end()) {
      std::string ids;
      for (const svg::GuidePolygon& g : guide.regions) {
        if (!g.id.empty()) ids += (ids.empty() ? "" : ", ") + g.id;
      }
      throw InputError(
          p.settings_name, "/regions/" + std::to_string(k) + "/id",
          "names \"" + region.id +
              "\", but no visible shape with an area among the drawing's density regions (a "
              "layer labelled \"regions\", or --regions) has this id; " +
              (ids.empty() ? std::string("they have none") : "they are " + ids) +
              " (an id is in Object > Object Properties)");
    }
    region.polygon = shape->points;
    named.insert(region.id);
  }
  for (const svg::GuidePolygon& g : guide.regions) {
    if (named.contains(g.id)) continue;
    p.warnings.push_back(
        {"guide-region-unset",
         p.name + ": line " + std::to_string(g.line) +
             (g.id.empty() ? std::string(": a shape") : ": the shape \"" + g.id + "\"") +
             " among the density regions has no settings (name it by id in the settings' "
             "\"regions\"): not used"});
  }
  p.artwork_items = guide.artwork_items;
  p.crossings = guide.document.crossings;
  p.referenced = guide.document.referenced;
  p.elements = doc.items.size();
  p.width_px = doc.width_px;
  p.height_px = doc.height_px;
  p.text_items = guide.artwork_texts;
  if (!guide.artwork_svg.empty()) {
    Artwork art;
    art.name = p.name;
    art.svg = guide.artwork_svg;
    art.base_dir = p.dir.empty() ? fs::path(".") : p.dir;
    art.references = svg::referenced_files(art.svg, art.name, art.base_dir);
    art.width = doc.width;
    art.height = doc.height;
    p.artworks.insert(p.artworks.begin(), std::move(art));
  }
  if (options.seed) s.seed = *options.seed;
  return p;
}

}  // namespace

namespace {

Project open_project(const std::optional<fs::path>& input, const OpenOptions& options) {
  if (!(options.artwork_cell > 0.0 && std::isfinite(options.artwork_cell))) {
    throw InputError("", "", "the artwork cell size must be above zero");
  }
  if (options.settings && (!input || !is_guide_file(*input))) {
    throw InputError(options.settings->string(), "",
                     "a settings scene goes with a guide drawing (an SVG), not a scene file");
  }
  if (input && is_guide_file(*input)) return open_guide(*input, options);
  if (!options.selection.empty()) {
    throw InputError(input ? input->string() : "default scene", "",
                     "curves and no-draw regions are selected by id in a guide drawing (an SVG), "
                     "not in a scene");
  }
  Project p;
  if (input) {
    p.kind = InputKind::scene;
    p.name = input->string();
    p.dir = input->parent_path();
    p.scene = load_scene(*input);
  } else {
    p.name = "default scene";
    p.scene = default_scene();
  }
  if (options.seed) p.scene.seed = *options.seed;
  add_imports(p, options);
  return p;
}

}  // namespace

Project open_input(const std::optional<fs::path>& input, const OpenOptions& options) {
  Project p = open_project(input, options);
  p.language = options.language;
  return p;
}

Project open_scene(Scene scene, const std::string& name, const fs::path& dir,
                   const OpenOptions& options) {
  if (!(options.artwork_cell > 0.0 && std::isfinite(options.artwork_cell))) {
    throw InputError("", "", "the artwork cell size must be above zero");
  }
  Project p;
  p.kind = InputKind::scene;
  p.name = name;
  p.dir = dir;
  p.scene = std::move(scene);
  p.language = options.language;
  if (options.seed) p.scene.seed = *options.seed;
  if (!options.selection.empty()) {
    throw InputError(p.name, "",
                     "curves and no-draw regions are selected by id in a guide drawing (an SVG), "
                     "not in a scene");
  }
  check_scene(
      p.scene, p.name,
      "add one under /curves, or set /seeding/mode to \"scatter\", \"blue_noise\" or \"fill\"");
  add_imports(p, options);
  return p;
}

SceneLayout lay_out_project(const Project& project, const OpenOptions& options) {
  SceneLayout result = prepare_project(project, options);
  lay_out_prepared(result);
  return result;
}

SceneLayout prepare_project(const Project& project, const OpenOptions& options) {
  if (project.kind == InputKind::guide && project.scene.curves.empty() && !project.scene.border &&
      project.scene.seeding.mode == SeedingMode::curve) {
    throw InputError(project.name, "",
                     "no structural curve in the drawing: " + std::string(svg::kHowToMarkCurves));
  }
  if (project.kind != InputKind::guide) {
    check_scene(project.scene, project.name,
                "add one under /curves, or set /seeding/mode to \"scatter\", \"blue_noise\" or "
                "\"fill\"");
  } else {
    // A guide's canvas, curves and no-draw regions are its drawing's: no JSON pointer to
    // give. The rest came from the settings file, which is named instead.
    try {
      check_scene(project.scene, project.name, svg::kHowToMarkCurves);
    } catch (const InputError& e) {
      const std::string& w = e.where();
      if (w.starts_with("/curves") || w.starts_with("/no_draw") || w.starts_with("/canvas")) {
        throw InputError(project.name, "",
                         "the drawing's " + w.substr(1, w.find('/', 1) - 1) + ": " + e.reason());
      }
      if (!project.settings_name.empty()) throw InputError(project.settings_name, w, e.reason());
      throw;
    }
  }
  Warnings warnings = project.warnings;
  std::optional<CoverageMask> mask;
  if (!project.artworks.empty()) {
    mask = rasterize_artwork(project.artworks, project.scene.canvas.width,
                             project.scene.canvas.height, options.artwork_cell, warnings);
    // Artwork over (nearly) the whole canvas leaves the ornament no room: most often a
    // background rectangle drawn under everything. Said, since the layout is then empty.
    std::size_t inked = 0;
    for (std::uint8_t c : mask->coverage) inked += c != 0 ? 1 : 0;
    if (!mask->coverage.empty() && inked >= 0.95 * static_cast<double>(mask->coverage.size())) {
      warnings.push_back(
          {"artwork-covers-canvas",
           project.name + ": its artwork covers " +
               format_number(std::floor(100.0 * static_cast<double>(inked) /
                                        static_cast<double>(mask->coverage.size())),
                             3) +
               " % of the canvas, which leaves the ornament no room; for a background, delete "
               "the rectangle and give the colour as the canvas's (\"canvas\": {\"background\": "
               "\"#rrggbb\"} in the scene or settings)"});
    }
  }
  // Styles and motifs resolve where the settings are (for a guide, its settings file).
  SceneLayoutOptions scene_options;
  scene_options.artwork = std::move(mask);
  if (options.style) scene_options.style = style_option(*options.style);
  const Fit fit = project.scene.fit;
  scene_options.ink = [fit, &options](const SceneLayout& r) {
    std::vector<double> ink;
    for (std::size_t i = 0; i < r.motifs.size(); ++i) {
      const std::optional<Motif> m = scene_motif(r, i, options.language);
      ink.push_back(m ? element_ink(*m, fit) : 0.0);
    }
    return ink;
  };
  SceneLayout result = prepare_scene(
      project.scene, project.settings_name.empty() ? project.name : project.settings_name,
      project.settings_name.empty() ? project.dir : project.settings_dir, std::move(scene_options));
  result.name = project.name;
  result.layout.warnings.insert(result.layout.warnings.begin(), warnings.begin(), warnings.end());
  return result;
}

SceneLayout lay_out_input(const std::optional<fs::path>& input, const OpenOptions& options) {
  return lay_out_project(open_input(input, options), options);
}

std::vector<fs::path> files_read(const Project& project, const SceneLayout& result) {
  std::vector<fs::path> files;
  if (project.kind != InputKind::default_scene) files.emplace_back(project.name);
  if (!project.settings_name.empty()) files.emplace_back(project.settings_name);
  for (const Artwork& art : project.artworks) {
    files.emplace_back(art.name);
    files.insert(files.end(), art.references.begin(), art.references.end());
  }
  if (result.style && !result.style->file.empty()) files.push_back(result.style->file);
  for (std::size_t i = 0; i < result.motifs.size(); ++i) {
    if (result.motifs[i].file.empty()) continue;
    try {
      const SceneLayout::MotifOrigin& o = result.motif_origins[i];
      const fs::path file =
          find_scene_file(result.motifs[i].file, o.dir, o.source, "", "motif file", o.root);
      files.push_back(file);
      const std::vector<fs::path> named =
          svg::referenced_files(svg::read_svg_text(file), file.string(), file.parent_path());
      files.insert(files.end(), named.begin(), named.end());
    } catch (const InputError&) {
      // Missing or refused: drawing it says so; nothing there to overwrite.
    }
  }
  return files;
}

std::vector<std::optional<Motif>> measure_motifs(const Project& project,
                                                 const SceneLayout& result) {
  std::vector<std::optional<Motif>> motifs;
  for (std::size_t i = 0; i < result.motifs.size(); ++i) {
    motifs.push_back(scene_motif(result, i, project.language));
  }
  return motifs;
}

Drawing drawing_for(const Project& project, const SceneLayout& result) {
  return drawing_for(project, result, measure_motifs(project, result));
}

Drawing drawing_for(const Project& project, const SceneLayout& result,
                    std::vector<std::optional<Motif>> motifs) {
  const Scene& s = project.scene;
  const std::optional<Style>& style = result.style;
  Drawing d;
  d.width = s.canvas.width;
  d.height = s.canvas.height;
  d.origin = project.origin;
  double points_per_unit = 72.0 / s.canvas.dpi;  // px at the canvas's dpi
  if (s.canvas.unit == CanvasUnit::mm) points_per_unit = 72.0 / 25.4;
  if (s.canvas.unit == CanvasUnit::in) points_per_unit = 72.0;
  if (s.canvas.unit == CanvasUnit::pt) points_per_unit = 1.0;
  d.width_pt = d.width * points_per_unit;
  d.height_pt = d.height * points_per_unit;
  d.unit = s.canvas.unit;
  // The scene's colours where it gives them, else its style's, else SCENE.md's defaults.
  d.background = colour_of(s.canvas.background, style, &Style::background, kPage);
  d.invert = s.invert.value_or(style && style->invert);
  d.artworks = project.artworks;
  d.fit = s.fit;
  d.layout = &result.layout;
  d.no_draw = s.no_draw;
  // The document's title: the scene's or drawing's name without folder or extension.
  d.title = project.name;
  if (const fs::path named(project.name); named.has_extension()) d.title = named.stem().string();
  d.show = s.show;
  for (const SceneCurve& c : drawn_curves(s)) {
    CurveLook look;
    look.display = c.display;
    look.width = c.width;
    look.color = colour_of(c.color, style, &Style::curve_color, kCurve);
    look.outline = c.outline.show;
    look.outline_width = c.outline.width;
    look.outline_color = colour_of(c.outline.color, style, &Style::outline_color, kOutline);
    look.control_points = c.points;
    d.curves.push_back(std::move(look));
  }
  d.motifs = std::move(motifs);
  return d;
}

StyleSheet style_sheet(const Style& style) {
  constexpr double kCell = 200.0, kRadius = 78.0, kLabel = 16.0;
  constexpr std::size_t kColumns = 5;
  const std::size_t n = style.motifs.size();
  const double rows = static_cast<double>((n + kColumns - 1) / kColumns);
  const double sheet_h = rows * (kCell + kLabel + 8.0);
  // The ornament: the default scene laid out with the style, below the cells.
  const Scene scene = default_scene();
  SceneLayoutOptions options;
  options.style = style;
  SceneLayout ornament = lay_out_scene(scene, "default scene", fs::path(), std::move(options));
  const double width = kCell * static_cast<double>(kColumns),
               ox = (width - scene.canvas.width) / 2.0, oy = sheet_h;

  StyleSheet sheet;
  sheet.layout = std::make_unique<Layout>();
  Layout& l = *sheet.layout;
  std::string labels;
  auto escape = [](const std::string& text) {
    std::string out;
    for (char c : text) {
      out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    }
    return out;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double col = static_cast<double>(i % kColumns), row = static_cast<double>(i / kColumns);
    const Vec2 c{(col + 0.5) * kCell, row * (kCell + kLabel + 8.0) + kCell / 2.0};
    Proxy p;
    p.center = c;
    p.radius = kRadius;
    p.side = Side::left;
    p.foot = c + Vec2{0.0, kRadius};  // the curve would be below: standing motifs rest there
    p.motif = i;
    l.proxies.push_back(p);
    const MotifEntry& m = style.motifs[i];
    const std::string range = number(m.min) + "\u2013" + number(m.max);
    labels += "<text x='" + number(c.x) + "' y='" + number(c.y + kCell / 2.0 + kLabel / 2.0) +
              "'>" + escape(fs::path(m.file).stem().string() + "  r " + range) + "</text>";
  }
  for (Proxy p : ornament.layout.proxies) {
    p.center += Vec2{ox, oy};
    if (p.foot) *p.foot += Vec2{ox, oy};
    l.proxies.push_back(p);
  }
  for (SampledCurve c : ornament.layout.sampled) {
    for (Vec2& v : c.points) v += Vec2{ox, oy};
    for (Vec2& v : c.polyline) v += Vec2{ox, oy};
    for (Bezier& b : c.path) {
      for (Vec2& v : b) v += Vec2{ox, oy};
    }
    l.sampled.push_back(std::move(c));
  }

  Drawing& d = sheet.drawing;
  d.width = width;
  d.height = oy + scene.canvas.height;
  d.width_pt = d.width * 0.75;
  d.height_pt = d.height * 0.75;
  d.background = colour_of(std::nullopt, style, &Style::background, kPage);
  d.invert = style.invert;
  d.layout = &l;
  d.title = style.name.empty() ? "style" : style.name;
  d.show = {.elements = true, .curve = true};
  for (std::size_t i = 0; i < ornament.motifs.size(); ++i) {
    d.motifs.push_back(scene_motif(ornament, i));
  }
  for (const SceneCurve& c : scene.curves) {
    CurveLook look;
    look.width = c.width;
    look.color = colour_of(c.color, style, &Style::curve_color, kCurve);
    d.curves.push_back(look);
  }
  // The cells' curve-less proxies draw no curve; the ornament's curves are the layout's.
  // Labels are an SVG drawn in the artwork layer, by librsvg like any artwork.
  Artwork text;
  text.name = "labels";
  text.width = d.width;
  text.height = d.height;
  text.svg = "<svg xmlns='http://www.w3.org/2000/svg' width='" + number(d.width) + "' height='" +
             number(d.height) + "'><g font-family='DejaVu Sans' font-size='13' fill='" +
             std::string(style.invert ? "#dddddd" : "#555555") + "' text-anchor='middle'>" +
             labels + "</g></svg>";
  d.artworks.push_back(std::move(text));
  return sheet;
}

namespace {

// A point of a motif's box as a person reads it, in px and as fractions of the box:
// "(50, 96) = [0.5, 0.96]".
std::string box_point(Vec2 p, const Motif& m) {
  return "(" + format_number(p.x, 3) + ", " + format_number(p.y, 3) + ") = [" +
         format_number(p.x / m.width, 3) + ", " + format_number(p.y / m.height, 3) + "]";
}

// How a motif file sits in its proxy: its box and ink, its anchor and up, standing or
// centred (docs/scene-reference.md, "How an element sits in its proxy").
std::string describe_motif(const Motif& m, const MotifOptions& given) {
  std::string out = "  as a motif: a box of " + number(m.width) + " x " + number(m.height) + " px";
  if (m.radius <= 0.0) return out + ", no ink: it draws nothing\n";
  out += ", its ink from " + box_point(m.ink_min, m) + " to " + box_point(m.ink_max, m) + "\n";
  out += "    anchor " + box_point(m.anchor, m) +
         (given.anchor ? ""
                       : " (none given: the centre; a motif entry's \"anchor\": [x, y], as "
                         "fractions of the box, sets one: [0.5, 1] is the middle of the "
                         "bottom edge)") +
         "; up [" + number(m.up.x) + ", " + number(m.up.y) + "]\n";
  const ElementFit fit = contain_fit(m, 1.0);
  if (fit.standing) {
    out +=
        "    it stands on its anchor: along a curve the anchor touches it, the motif upright "
        "from there";
  } else {
    const bool on_anchor = glm::length(fit.origin - m.anchor) < 1e-9 * std::max(m.width, m.height);
    out += std::string("    it is centred on its ") + (on_anchor ? "anchor" : "box's centre") +
           (m.stand <= 0.0 ? " (its ink reaches below the anchor, so it cannot stand on it)"
                           : " (standing would draw it over 15 % smaller)");
  }
  if (!anchor_near_ink(m)) out += "; its anchor lies away from its ink, which leaves a gap";
  return out + "\n";
}

}  // namespace

std::string describe_input(const fs::path& input, const OpenOptions& options,
                           const MotifOptions& motif) {
  const Project p = open_input(input, options);
  const Scene& s = p.scene;
  std::string out;
  auto line = [&](const std::string& text) { out += text + "\n"; };
  double length = 0.0;
  for (const SceneCurve& c : s.curves) {
    length += Curve({.points = c.points,
                     .tension = c.tension,
                     .parameterization = c.parameterization,
                     .closed = c.closed,
                     .beziers = c.beziers})
                  .length();
  }
  const std::string size = number(s.canvas.width) + " x " + number(s.canvas.height);
  if (p.kind == InputKind::guide) {
    line(p.name + ": an SVG drawing, " + size + " user units, " +
         plural(p.elements, "element", "elements") + " drawn");
    if (s.curves.empty()) {
      // Most likely a motif: how it sits matters, then how to make a guide of it.
      MotifOptions given = motif;
      given.language = options.language;
      out += describe_motif(load_motif(input, given), given);
      line("  as a guide: no curves marked: " + std::string(svg::kHowToMarkCurves));
    } else {
      line("  as a guide: " + plural(s.curves.size(), "curve", "curves") + " (" + number(length) +
           " units long), " + plural(s.no_draw.size(), "no-draw polygon", "no-draw polygons") +
           ", " + plural(p.artwork_items, "artwork element", "artwork elements") +
           (p.text_items ? " (" + plural(p.text_items, "text", "texts") + ")" : ""));
    }
  } else {
    line(p.name + ": a scene, canvas " + size);
    line("  " + plural(s.curves.size(), "curve", "curves") +
         (s.curves.empty() ? "" : " (" + number(length) + " units long)") + ", " +
         plural(s.no_draw.size(), "no-draw polygon", "no-draw polygons") + ", " +
         plural(s.imports.size(), "import", "imports"));
    static const char* const kModes[] = {"curve", "scatter", "blue_noise", "fill"};
    line("  seeding " + std::string(kModes[static_cast<int>(s.seeding.mode)]) + ", radius " +
         number(s.min_radius) + " to " + number(s.max_radius) + ", style " + s.style);
  }
  // How near the input is to the hard limits a person meets first.
  std::string limits = "  limits: " + std::to_string(s.curves.size()) + " of " +
                       std::to_string(kMaxCurves) + " curves";
  if (s.seeding.mode == SeedingMode::curve && s.seeding.sample_distance > 0.0) {
    const double samples = length / s.seeding.sample_distance * (s.seeding.interpolate ? 2.0 : 1.0);
    limits += ", about " + number(std::round(samples)) + " of " + number(kMaxSamples) + " samples";
    if (!s.regions.empty()) limits += " at the scene's distance (the density regions' own apart)";
  }
  limits += ", " + std::to_string(s.no_draw.size()) + " of " + std::to_string(kMaxPolygons) +
            " no-draw polygons";
  if (!s.regions.empty()) {
    limits += ", " + std::to_string(s.regions.size()) + " of " + std::to_string(kMaxPolygons) +
              " density regions";
  }
  if (p.kind == InputKind::guide) {
    limits += ", " + std::to_string(p.crossings) + " of " + std::to_string(svg::kMaxPathCrossings) +
              " path crossings, " + std::to_string(p.referenced) + " of " +
              std::to_string(svg::kMaxReferencedWork) + " elements drawn by reference";
  } else {
    limits +=
        ", " + std::to_string(s.imports.size()) + " of " + std::to_string(kMaxImports) + " imports";
  }
  line(limits + " (every limit: docs/scene-reference.md, \"Limits\")");
  for (const Warning& w : p.warnings) line("  warning: " + w.message);
  // What layout, render and cut would refuse on opening it (its style, motif files,
  // imports) is refused here too: the same plan is made, without a layout or a drawing. A
  // drawing with no curves marked is not a guide yet (it may be a motif): nothing to plan.
  if (p.kind != InputKind::guide || !s.curves.empty()) {
    const SceneLayout prepared = prepare_project(p, options);
    if (options.measure_motifs) measure_motifs(p, prepared);
    for (const Warning& w : prepared.layout.warnings) line("  warning: " + w.message);
  }
  return out;
}

}  // namespace flourish
