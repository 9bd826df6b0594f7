// The scene model beyond its JSON: equality, the default scene, motif and style lookup, and the
// mapping to the core's LayoutInput. The only file reads are the scene and its style file.
#include "flourish/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <mutex>
#include <numbers>
#include <system_error>

#include "../io/read_file.hpp"
#include "flourish/error.hpp"
#include "scene_detail.hpp"

namespace flourish {
namespace fs = std::filesystem;

namespace {

bool same_seeding(const SeedingOptions& a, const SeedingOptions& b) {
  return a.mode == b.mode && a.sample_distance == b.sample_distance &&
         a.interpolate == b.interpolate && a.group_sizes == b.group_sizes &&
         a.both_sides == b.both_sides && a.swap_sides == b.swap_sides &&
         a.hug_curve == b.hug_curve && a.gap == b.gap && a.taper == b.taper &&
         a.scatter_count == b.scatter_count && a.candidates == b.candidates;
}

void check_imports_drawn(const Scene& scene, const std::string& name,
                         const std::optional<CoverageMask>& artwork) {
  if (!scene.imports.empty() && !artwork) {
    throw InputError(name, "/imports",
                     "imported artwork must be drawn first: lay the scene out with "
                     "flourish::lay_out_input (project.hpp), which draws it with librsvg");
  }
}

constexpr const char* kAddACurve =
    "add one under /curves, or set /seeding/mode to \"scatter\", \"blue_noise\" or \"fill\"";

LayoutInput make_input(const Scene& scene, const std::vector<MotifEntry>& motifs) {
  LayoutInput in;
  in.width = scene.canvas.width;
  in.height = scene.canvas.height;
  for (const SceneCurve& c : drawn_curves(scene)) {
    in.curves.push_back({.shape = {.points = c.points,
                                   .tension = c.tension,
                                   .parameterization = c.parameterization,
                                   .closed = c.closed,
                                   .beziers = c.beziers},
                         .half_width = c.half_width(),
                         .obstacle = c.display != CurveDisplay::hidden});
  }
  in.no_draw = scene.no_draw;
  in.no_draw_active = scene.no_draw_active;
  in.seeding = scene.seeding;
  in.min_radius = scene.min_radius;
  in.max_radius = scene.max_radius;
  in.balance = scene.balance;
  in.orient = scene.orient;
  in.smart_ranges = scene.smart_ranges;
  for (const MotifEntry& m : motifs) {
    in.motifs.push_back({.min = m.min, .max = m.max, .enabled = m.enabled});
  }
  in.ends.corner_angle = scene.ends.corner_angle;
  // The focal elements' places and sizes; their motifs are named (focal_motifs resolves them).
  for (const SceneFocal& f : scene.focal) {
    in.focal.push_back(
        {.center = f.at, .radius = f.radius, .motif = 0, .angle = f.rotate, .flip = f.flip});
  }
  in.symmetry = scene.symmetry;
  in.panel = scene.panel;
  // The regions' outlines and settings; their own motifs are appended to the list and given
  // ranges by region_motifs.
  for (const SceneRegion& g : scene.regions) {
    in.regions.push_back({.polygon = g.polygon,
                          .sample_distance = g.sample_distance,
                          .min_radius = g.min_radius,
                          .max_radius = g.max_radius,
                          .motifs = {}});
  }
  in.seed = scene.seed;
  return in;
}

// The branches of `parent` (SceneBranches), appended to `out`.
void add_branches(const SceneCurve& parent, const SceneBranches& b, double max_radius,
                  std::vector<SceneCurve>& out) {
  // A curve the layout will refuse (no length) is refused there, by its own pointer.
  const bool usable = parent.beziers.empty() ? usable_points(parent.points, parent.closed).size() >=
                                                   (parent.closed ? 3u : 2u)
                                             : !usable_beziers(parent.beziers).empty();
  if (!usable) return;
  for (Vec2 v : parent.points) {
    if (!(std::abs(v.x) <= limits::kCoordinate.hi && std::abs(v.y) <= limits::kCoordinate.hi))
      return;
  }
  const Curve curve({.points = parent.points,
                     .tension = parent.tension,
                     .parameterization = parent.parameterization,
                     .closed = parent.closed,
                     .beziers = parent.beziers});
  const double length = curve.length();
  std::vector<double> where;
  if (!b.at.empty()) {
    for (double f : b.at) where.push_back(f * length);
  } else if (b.every) {
    for (double s = *b.every / 2.0; s <= length - *b.every / 4.0 && where.size() < kMaxCurves;
         s += *b.every) {
      where.push_back(s);
    }
  }
  constexpr int kSteps = 24;  // control points along a branch
  for (std::size_t k = 0; k < where.size() && out.size() < kMaxCurves; ++k) {
    const double s = std::clamp(where[k], 0.0, length);
    std::vector<double> signs;  // +1 left, -1 right
    switch (b.sides) {
      case BranchSides::alternate:
        signs = {k % 2 == 0 ? 1.0 : -1.0};
        break;
      case BranchSides::left:
        signs = {1.0};
        break;
      case BranchSides::right:
        signs = {-1.0};
        break;
      case BranchSides::both:
        signs = {1.0, -1.0};
        break;
    }
    const Vec2 start = curve.point_at_length(s);
    const Vec2 t = curve.tangent_at_length(s);
    // Headings on screen (y down): the left normal is (t.y, -t.x), a turn towards it is a
    // negative angle.
    const double along = std::atan2(t.y, t.x);
    for (const double sign : signs) {
      if (out.size() >= kMaxCurves) break;
      const double rad = std::numbers::pi / 180.0;
      const double off = -sign * b.angle * rad;
      // Curling on towards the side it left to: the scroll's eye lies away from the parent.
      const double turn = -sign * b.curl * rad;
      SceneCurve c;
      c.display = parent.display;
      c.width = b.width.value_or(0.6 * parent.width);
      c.color = parent.color;
      c.outline = parent.outline;
      Vec2 p = start;
      c.points.push_back(p);
      const double step = b.length.value_or(5.0 * max_radius) / kSteps;
      for (int i = 0; i < kSteps; ++i) {
        // The heading turns ever faster towards the tip: its turn grows as the square of the
        // length grown, `curl` in all.
        const double u = (i + 0.5) / kSteps;
        const double heading = along + off + turn * u * u;
        p += step * Vec2{std::cos(heading), std::sin(heading)};
        c.points.push_back(p);
      }
      out.push_back(std::move(c));
    }
  }
}

}  // namespace

std::vector<SceneCurve> drawn_curves(const Scene& scene) {
  std::vector<SceneCurve> curves = scene.curves;
  if (scene.border) {
    const double w = scene.canvas.width, h = scene.canvas.height, m = scene.border->margin;
    SceneCurve c;
    c.points = {{m, m}, {w - m, m}, {w - m, h - m}, {m, h - m}};
    c.closed = true;
    c.tension = 0.0;  // straight sides, sharp corners
    c.width = scene.border->width.value_or(std::min(w, h) / 350.0);
    c.color = scene.border->color;
    curves.push_back(std::move(c));
  }
  if (scene.branches) {
    const std::size_t parents = curves.size();
    for (std::size_t k = 0; k < parents; ++k) {
      const SceneCurve parent = curves[k];  // a copy: the branches are added to the same list
      add_branches(parent, *scene.branches, scene.max_radius, curves);
    }
  }
  return curves;
}

namespace {

// The motif of `motifs` that `name` names: its file as written, its file name, or its stem.
std::optional<std::size_t> motif_named(const std::vector<MotifEntry>& motifs,
                                       const std::string& name) {
  for (std::size_t i = 0; i < motifs.size(); ++i) {
    const fs::path file(motifs[i].file);
    if (motifs[i].file == name || file.filename() == name || file.stem() == name) return i;
  }
  return std::nullopt;
}

std::string motif_files(const std::vector<MotifEntry>& motifs) {
  std::string known;
  for (const MotifEntry& m : motifs) {
    known += (known.empty() ? "" : ", ") + fs::path(m.file).filename().string();
  }
  return known;
}

// The focal elements' motifs, by name, into `in`. Throws InputError for one the list lacks.
void focal_motifs(const Scene& scene, const std::vector<MotifEntry>& motifs,
                  const std::string& scene_name, LayoutInput& in) {
  for (std::size_t k = 0; k < scene.focal.size(); ++k) {
    const std::optional<std::size_t> m = motif_named(motifs, scene.focal[k].motif);
    if (!m) {
      throw InputError(scene_name, "/focal/" + std::to_string(k) + "/motif",
                       "names \"" + scene.focal[k].motif +
                           "\", which is not a motif of the list (" + motif_files(motifs) + ")");
    }
    in.focal[k].motif = *m;
  }
}

// The scene's (else its style's) end and corner motifs as indices into `motifs`, the
// effective list. Throws InputError for a name the list lacks.
EndMotifs end_motifs(const Scene& scene, const std::optional<Style>& style,
                     const std::vector<MotifEntry>& motifs, const std::string& scene_name) {
  EndMotifs ends;
  ends.corner_angle = scene.ends.corner_angle;
  const std::pair<std::string SceneEnds::*, std::optional<std::size_t> EndMotifs::*> keys[] = {
      {&SceneEnds::first, &EndMotifs::first},
      {&SceneEnds::last, &EndMotifs::last},
      {&SceneEnds::corner, &EndMotifs::corner}};
  const char* pointers[] = {"/ends/first", "/ends/last", "/ends/corner"};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto [name_of, index_of] = keys[k];
    const bool own = !(scene.ends.*name_of).empty();
    const std::string& name = own ? scene.ends.*name_of : style ? style->ends.*name_of : "";
    if (name.empty()) {
      // A border's corners show a corner piece: none named, the list's largest motif.
      if (index_of == &EndMotifs::corner && scene.border) {
        for (std::size_t i = 0; i < motifs.size(); ++i) {
          if (motifs[i].enabled && (!ends.corner || motifs[i].max > motifs[*ends.corner].max)) {
            ends.corner = i;
          }
        }
      }
      continue;
    }
    ends.*index_of = motif_named(motifs, name);
    if (!(ends.*index_of)) {
      throw InputError(
          own || !style || style->file.empty() ? scene_name : style->file.string(), pointers[k],
          "names \"" + name + "\", which is not a motif of the list (" + motif_files(motifs) + ")");
    }
  }
  return ends;
}

std::string fixed(double v) { return format_fixed(v, 1); }

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

bool Scene::operator==(const Scene& o) const {
  return seed == o.seed && canvas == o.canvas && curves == o.curves && no_draw == o.no_draw &&
         no_draw_active == o.no_draw_active && same_seeding(seeding, o.seeding) &&
         min_radius == o.min_radius && max_radius == o.max_radius && balance == o.balance &&
         orient == o.orient && fit == o.fit && style == o.style && smart_ranges == o.smart_ranges &&
         scale_ranges == o.scale_ranges && motifs == o.motifs && show == o.show &&
         invert == o.invert && imports == o.imports && cut == o.cut && ends == o.ends &&
         focal == o.focal && symmetry == o.symmetry && panel == o.panel && border == o.border &&
         branches == o.branches && regions == o.regions;
}

Scene default_scene() {
  Scene s;
  // An S-scroll: a volute at each end, turning opposite ways, joined by a long diagonal.
  SceneCurve curve;
  curve.points = {{345, 596}, {308, 665}, {224, 678}, {154, 616}, {152, 509},
                  {233, 430}, {400, 400}, {567, 370}, {648, 291}, {646, 184},
                  {576, 122}, {492, 135}, {455, 204}};
  s.curves.push_back(std::move(curve));
  s.min_radius = 4.0;
  s.max_radius = 36.0;
  s.seeding.sample_distance = 10.0;
  return s;
}

bool is_within(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  return io::within_canonical(path,
                              fs::weakly_canonical(fs::absolute(dir.empty() ? "." : dir, ec), ec));
}

fs::path find_scene_file(const std::string& file, const fs::path& scene_dir,
                         const std::string& scene_name, const std::string& where,
                         const std::string& what, const fs::path& allowed_dir) {
  const fs::path library = motif_library_dir();
  const fs::path& allowed = allowed_dir.empty() ? scene_dir : allowed_dir;
  const fs::path named = file;
  std::vector<fs::path> candidates{named.is_absolute() ? named : scene_dir / named};
  if (named.is_relative()) {
    candidates.push_back(library / named);
    // "motifs/floral/bud.svg", as SCENE.md's example writes it: the library by its own name.
    if (auto first = named.begin(); first != named.end() && *first == "motifs") {
      fs::path rest;
      for (auto it = std::next(first); it != named.end(); ++it) rest /= *it;
      if (!rest.empty()) candidates.push_back(library / rest);
    }
  }
  // A place outside both folders is refused without looking at it, so that the message
  // does not tell whether something exists there.
  std::vector<fs::path> inside;
  for (const fs::path& c : candidates) {
    if (is_within(c, allowed) || is_within(c, library)) inside.push_back(c);
  }
  if (inside.empty()) {
    throw InputError(
        scene_name, where,
        "the " + what + " (" + candidates.front().string() + ") is outside " +
            (allowed_dir.empty() || allowed_dir == scene_dir ? std::string("the scene's folder")
                                                             : allowed.string()) +
            " and the motif library, which is all flourish reads");
  }
  std::error_code ec;
  for (const fs::path& c : inside) {
    if (fs::exists(c, ec)) return c;
  }
  std::string looked;
  for (const fs::path& c : inside) looked += (looked.empty() ? "" : ", ") + c.string();
  throw InputError(scene_name, where, what + " not found (looked for " + looked + ")");
}

namespace {

std::mutex library_mutex;
std::optional<fs::path> library_dir;  // set by the program; else the built-in default

}  // namespace

fs::path default_motif_library_dir() {
  std::error_code ec;
  fs::path build = FLOURISH_MOTIFS_BUILD_DIR;
  if (fs::is_directory(build, ec)) return build;
  return fs::path(FLOURISH_MOTIFS_INSTALL_DIR);
}

fs::path motif_library_beside(const fs::path& program) {
  return (program.parent_path() / FLOURISH_MOTIFS_BESIDE_BINARY).lexically_normal();
}

void set_motif_library_dir(const fs::path& dir) {
  std::lock_guard lock(library_mutex);
  library_dir = dir;
}

fs::path motif_library_dir() {
  {
    std::lock_guard lock(library_mutex);
    if (library_dir) return *library_dir;
  }
  return default_motif_library_dir();
}

std::string detail::read_text_file(const fs::path& path, const std::string& name) {
  std::string text = io::read_regular_file(
      path, name, kMaxSceneBytes,
      "the file is larger than " + std::to_string(kMaxSceneBytes >> 20) + " MB");
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(name, "byte " + std::to_string(nul), "a NUL byte: this is not a text file");
  }
  return text;
}

fs::path builtin_style_file(std::string_view name) {
  return motif_library_dir() / "styles" / (std::string(name) + ".json");
}

std::vector<std::string> builtin_style_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(motif_library_dir() / "styles", ec), end; !ec && it != end;
       it.increment(ec)) {
    const fs::path& f = it->path();
    if (f.extension() == ".json" && detail::is_style_name(f.stem().string())) {
      names.push_back(f.stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

Style load_builtin_style(std::string_view name, const std::string& source,
                         const std::string& where) {
  const fs::path file = builtin_style_file(name);
  std::error_code ec;
  if (fs::exists(file, ec)) return load_style(file);
  const std::vector<std::string> names = builtin_style_names();
  std::string reason = "no such built-in style \"" + std::string(name) + "\"";
  if (names.empty()) {
    reason += " (the motif library at " + motif_library_dir().string() + " has none)";
  } else {
    const std::vector<std::string_view> known(names.begin(), names.end());
    if (const std::string_view near = detail::nearest_key(name, known); !near.empty()) {
      reason += " (did you mean '" + std::string(near) + "'?)";
    }
    reason += "; the built-in styles are ";
    for (std::size_t k = 0; k < names.size(); ++k) reason += (k ? ", " : "") + names[k];
  }
  throw InputError(source, where, reason + "; or give a style file's path ending .json");
}

namespace {

// The style `name` names at `pointer` of a scene (its own, or a density region's).
std::optional<Style> named_style(const std::string& name, const std::string& scene_name,
                                 const fs::path& scene_dir, const std::string& pointer) {
  if (!name.ends_with(".json") && !detail::is_style_name(name)) {
    // parse_scene never gives such a scene, but a scene built in code might.
    throw InputError(scene_name, pointer,
                     "expected a built-in style name or a path ending .json, got \"" + name + "\"");
  }
  if (!detail::is_style_name(name)) {
    return load_style(find_scene_file(name, scene_dir, scene_name, pointer, "style file"));
  }
  // A library without styles (not installed) lays out with one motif and a warning
  // (effective_motifs); a style the library lacks is a typo, and an error.
  std::error_code ec;
  if (!fs::exists(builtin_style_file(name), ec) && builtin_style_names().empty()) {
    return std::nullopt;
  }
  return load_builtin_style(name, scene_name, pointer);
}

}  // namespace

std::optional<Style> scene_style(const Scene& scene, const std::string& scene_name,
                                 const fs::path& scene_dir) {
  return named_style(scene.style, scene_name, scene_dir, "/style");
}

void size_default_radius(Scene& scene) {
  if (scene.radius_given || scene.canvas.unit == CanvasUnit::px) return;
  const double shorter = std::min(scene.canvas.width, scene.canvas.height);
  scene.min_radius = shorter / 160.0;
  scene.max_radius = shorter / 20.0;
}

std::vector<MotifEntry> style_ranges_for(const std::vector<MotifEntry>& motifs, double min_radius,
                                         double max_radius) {
  if (motifs.empty()) return motifs;
  double lo = motifs.front().min, hi = motifs.front().max;
  for (const MotifEntry& m : motifs) lo = std::min(lo, m.min), hi = std::max(hi, m.max);
  const bool ratio = lo > 0.0 && min_radius > 0.0 && hi > lo;
  const double k = ratio ? std::log(max_radius / min_radius) / std::log(hi / lo) : 0.0;
  // The span's ends map to the scene's exactly, so that its range is covered as the
  // style's was.
  auto map = [&](double r) {
    if (!(hi > lo)) return r > lo ? max_radius : min_radius;
    if (r <= lo) return min_radius;
    if (r >= hi) return max_radius;
    const double v = ratio ? min_radius * std::pow(r / lo, k)
                           : min_radius + (r - lo) * (max_radius - min_radius) / (hi - lo);
    return std::clamp(v, min_radius, max_radius);
  };
  std::vector<MotifEntry> out = motifs;
  for (MotifEntry& m : out) {
    m.min = hi > lo ? map(m.min) : min_radius;
    m.max = hi > lo ? map(m.max) : max_radius;
  }
  return out;
}

std::vector<MotifEntry> effective_motifs(const Scene& scene, const std::optional<Style>& style,
                                         Warnings& warnings) {
  if (scene.motifs) return *scene.motifs;
  if (style) {
    return scene.scale_ranges ? style_ranges_for(style->motifs, scene.min_radius, scene.max_radius)
                              : style->motifs;
  }
  std::string known;
  for (const std::string& n : builtin_style_names()) known += (known.empty() ? "" : ", ") + n;
  warnings.push_back(Warning{
      "style-not-found",
      "style \"" + scene.style + "\" not found (no " + builtin_style_file(scene.style).string() +
          "): laying out with one motif covering radius " + format_number(scene.min_radius) +
          "\u2013" + format_number(scene.max_radius) +
          (known.empty() ? "" : " (the built-in styles are " + known + ")")});
  return {{.file = "", .min = scene.min_radius, .max = scene.max_radius, .enabled = true}};
}

namespace {

// Where a style's motif files resolve: a style made in code reads the library only; a style
// file its own folder first. The files a style names lie where it does: beside the scene that
// names it (anywhere in the scene's folder), in the library, or (given on the command line)
// in its folder.
SceneLayout::MotifOrigin style_origin(const Style& style, const fs::path& scene_dir,
                                      bool given_by_scene) {
  SceneLayout::MotifOrigin o;
  o.dir = style.file.empty() ? motif_library_dir() : style.file.parent_path();
  o.root = o.dir;
  if (given_by_scene && !style.file.empty() && is_within(style.file, scene_dir)) o.root = scene_dir;
  o.source = style.file.empty() ? style.name : style.file.string();
  o.pointer = "/motifs";
  return o;
}

// The motif list of `scene` and where its files are, into `result`: the scene's own (or its
// style's), then each density region's (MotifOrigin::region says whose).
void resolve_motifs(const Scene& scene, const std::string& scene_name, const fs::path& scene_dir,
                    std::optional<Style> override_style, SceneLayout& result, Warnings& warnings) {
  // An override style replaces the scene's own list too.
  const bool override = override_style.has_value();
  result.style = override ? std::move(override_style) : scene_style(scene, scene_name, scene_dir);
  result.motifs = !override ? effective_motifs(scene, result.style, warnings)
                  : scene.scale_ranges
                      ? style_ranges_for(result.style->motifs, scene.min_radius, scene.max_radius)
                      : result.style->motifs;
  SceneLayout::MotifOrigin origin;
  if (scene.motifs && !override) {
    origin = {scene_dir, scene_dir, scene_name, "/motifs/list"};
  } else if (result.style) {
    origin = style_origin(*result.style, scene_dir, !override);
  }
  result.motif_origins.clear();
  for (std::size_t i = 0; i < result.motifs.size(); ++i) {
    SceneLayout::MotifOrigin o = origin;
    o.pointer += "/" + std::to_string(i);
    result.motif_origins.push_back(std::move(o));
  }
  // The regions' own lists, after the scene's.
  for (std::size_t k = 0; k < scene.regions.size(); ++k) {
    const SceneRegion& g = scene.regions[k];
    const std::string p = "/regions/" + std::to_string(k);
    std::vector<MotifEntry> own;
    SceneLayout::MotifOrigin o;
    if (g.motifs) {
      own = *g.motifs;
      o = {scene_dir, scene_dir, scene_name, p + "/motifs"};
    } else if (g.style) {
      // (No style in the library, as for the scene's: the scene's motifs.)
      if (const auto style = named_style(*g.style, scene_name, scene_dir, p + "/style")) {
        const double lo = g.min_radius.value_or(scene.min_radius);
        const double hi = g.max_radius.value_or(scene.max_radius);
        own = scene.scale_ranges ? style_ranges_for(style->motifs, lo, hi) : style->motifs;
        o = style_origin(*style, scene_dir, true);
      }
    }
    for (std::size_t i = 0; i < own.size(); ++i) {
      result.motifs.push_back(own[i]);
      SceneLayout::MotifOrigin oi = o;
      oi.pointer += "/" + std::to_string(i);
      oi.region = static_cast<int>(k);
      result.motif_origins.push_back(std::move(oi));
    }
  }
}

// The density regions' motif ranges into `in` (made by make_input from the list
// resolve_motifs gave, their ink measured): a region with motifs of its own (by `origins`)
// maps by those only, which the rest of the ornament does not use.
void region_motifs(const std::vector<SceneLayout::MotifOrigin>& origins, LayoutInput& in) {
  const std::size_t n = std::min(origins.size(), in.motifs.size());
  for (std::size_t k = 0; k < in.regions.size(); ++k) {
    const auto region = static_cast<int>(k);
    const bool owns =
        std::any_of(origins.begin(), origins.begin() + static_cast<std::ptrdiff_t>(n),
                    [&](const SceneLayout::MotifOrigin& o) { return o.region == region; });
    if (!owns) continue;
    std::vector<MotifRange>& own = in.regions[k].motifs;
    own = in.motifs;
    for (std::size_t i = 0; i < own.size(); ++i)
      own[i].enabled &= i < n && origins[i].region == region;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (origins[i].region >= 0) in.motifs[i].enabled = false;
  }
}

}  // namespace

LayoutInput to_layout_input(const Scene& scene, const std::string& scene_name,
                            const fs::path& scene_dir, Warnings& warnings) {
  if (scene.balance == Balance::ink) {
    throw InputError(scene_name, "/balance",
                     "balance \"ink\" measures the motifs' ink, which needs them drawn: lay the "
                     "scene out with flourish::lay_out_input (project.hpp)");
  }
  check_scene(scene, scene_name, kAddACurve);
  check_imports_drawn(scene, scene_name, std::nullopt);
  SceneLayout r;
  resolve_motifs(scene, scene_name, scene_dir, std::nullopt, r, warnings);
  LayoutInput in = make_input(scene, r.motifs);
  region_motifs(r.motif_origins, in);
  in.ends = end_motifs(scene, r.style, r.motifs, scene_name);
  focal_motifs(scene, r.motifs, scene_name, in);
  return in;
}

SceneLayout lay_out_scene(Scene scene, const std::string& name, const fs::path& scene_dir,
                          SceneLayoutOptions options) {
  SceneLayout result = prepare_scene(std::move(scene), name, scene_dir, std::move(options));
  lay_out_prepared(result);
  return result;
}

void lay_out_prepared(SceneLayout& prepared) {
  Warnings resolving = std::move(prepared.layout.warnings);
  prepared.layout = layout(prepared.input);
  prepared.layout.warnings.insert(prepared.layout.warnings.begin(), resolving.begin(),
                                  resolving.end());
}

SceneLayout prepare_scene(Scene scene, const std::string& name, const fs::path& scene_dir,
                          SceneLayoutOptions options) {
  SceneLayout result;
  result.name = name;
  Warnings warnings;
  check_scene(scene, name, kAddACurve);
  check_imports_drawn(scene, name, options.artwork);
  if (scene.balance == Balance::ink && !options.ink) {
    throw InputError(name, "/balance",
                     "balance \"ink\" measures the motifs' ink, which needs them drawn: lay the "
                     "scene out with flourish::lay_out_input (project.hpp)");
  }
  resolve_motifs(scene, name, scene_dir, std::move(options.style), result, warnings);
  result.input = make_input(scene, result.motifs);
  result.input.ends = end_motifs(scene, result.style, result.motifs, name);
  focal_motifs(scene, result.motifs, name, result.input);
  if (scene.balance == Balance::ink) {
    const std::vector<double> ink = options.ink(result);
    for (std::size_t i = 0; i < ink.size() && i < result.input.motifs.size(); ++i) {
      result.input.motifs[i].ink = ink[i];
    }
  }
  region_motifs(result.motif_origins, result.input);
  result.input.raster = std::move(options.artwork);
  // Accepted: layout() of this input cannot refuse it.
  if (auto problem = check_layout_input(result.input)) {
    throw InputError(name, problem->pointer, problem->reason);
  }
  result.layout.warnings = std::move(warnings);
  result.scene = std::move(scene);
  return result;
}

SceneLayout lay_out_scene_file(const std::optional<fs::path>& path) {
  if (!path) return lay_out_scene(default_scene(), "default scene", fs::path());
  return lay_out_scene(load_scene(*path), path->string(), path->parent_path());
}

namespace {

bool is_colour(const std::string& c) {
  if (c.size() != 7 || c[0] != '#') return false;
  return std::all_of(c.begin() + 1, c.end(), [](char h) {
    return (h >= '0' && h <= '9') || (h >= 'a' && h <= 'f') || (h >= 'A' && h <= 'F');
  });
}

using Problem = std::optional<InputProblem>;

Problem colour_problem(const std::optional<std::string>& colour, const std::string& pointer) {
  if (!colour || is_colour(*colour)) return std::nullopt;
  return InputProblem{pointer, "expected a colour \"#rrggbb\", got \"" + *colour + "\""};
}

Problem point_problem(Vec2 v, const std::string& pointer) {
  if (auto e = range_problem(limits::kCoordinate, v.x, pointer + "/0")) return e;
  return range_problem(limits::kCoordinate, v.y, pointer + "/1");
}

// A style as a scene names one: a built-in name or a path ending .json.
Problem style_name_problem(const std::string& style, const std::string& pointer) {
  if (detail::is_style_name(style) || (style.size() > 5 && style.ends_with(".json"))) {
    return std::nullopt;
  }
  return InputProblem{pointer,
                      "expected a built-in style name (letters, digits, '-', '_') or a path "
                      "ending .json, got \"" +
                          style.substr(0, 40) + (style.size() > 40 ? "...\"" : "\"")};
}

// What the scene has beyond the layout's values: units, colours, displays, the style's name,
// the motif list, imports.
Problem scene_only_problem(const Scene& s) {
  if (static_cast<unsigned>(s.canvas.unit) > static_cast<unsigned>(CanvasUnit::pt)) {
    return InputProblem{"/canvas/unit", "not a canvas unit"};
  }
  if (auto e = range_problem(limits::kDpi, s.canvas.dpi, "/canvas/dpi")) return e;
  if (auto e = colour_problem(s.canvas.background, "/canvas/background")) return e;
  for (std::size_t i = 0; i < s.curves.size() && i < kMaxCurves; ++i) {
    const SceneCurve& c = s.curves[i];
    const std::string p = "/curves/" + std::to_string(i);
    if (static_cast<unsigned>(c.parameterization) >
        static_cast<unsigned>(Parameterization::centripetal)) {
      return InputProblem{p + "/parameterization", "not a parameterization"};
    }
    if (static_cast<unsigned>(c.display) > static_cast<unsigned>(CurveDisplay::hidden)) {
      return InputProblem{p + "/display", "not a curve display"};
    }
    if (auto e = range_problem(limits::kStroke, c.width, p + "/width")) return e;
    if (auto e = colour_problem(c.color, p + "/color")) return e;
    if (auto e = range_problem(limits::kStroke, c.outline.width, p + "/outline/width")) return e;
    if (auto e = colour_problem(c.outline.color, p + "/outline/color")) return e;
  }
  if (static_cast<unsigned>(s.balance) > static_cast<unsigned>(Balance::ink)) {
    return InputProblem{"/balance", "not a balance"};
  }
  if (static_cast<unsigned>(s.fit) > static_cast<unsigned>(Fit::square)) {
    return InputProblem{"/elements/fit", "not a fit"};
  }
  if (auto e = style_name_problem(s.style, "/style")) return e;
  if (s.motifs) {
    if (auto e = detail::motif_list_problem(*s.motifs, "/motifs/list")) return e;
  }
  for (std::size_t k = 0; k < s.regions.size() && k < kMaxPolygons; ++k) {
    const SceneRegion& g = s.regions[k];
    const std::string p = "/regions/" + std::to_string(k);
    if (g.style && g.motifs) {
      return InputProblem{p, "give a region a style or a list of motifs, not both"};
    }
    if (g.style) {
      if (auto e = style_name_problem(*g.style, p + "/style")) return e;
    }
    if (g.motifs) {
      if (auto e = detail::motif_list_problem(*g.motifs, p + "/motifs")) return e;
    }
  }
  if (s.imports.size() > kMaxImports) {
    return InputProblem{"/imports", "expected an array of at most " + std::to_string(kMaxImports) +
                                        " imports, got " + std::to_string(s.imports.size())};
  }
  const CutSettings& cut = s.cut;
  if (static_cast<unsigned>(cut.mode) > static_cast<unsigned>(CutMode::stencil)) {
    return InputProblem{"/cut/mode", "not a cut mode"};
  }
  if (static_cast<unsigned>(cut.target) > static_cast<unsigned>(CutTarget::vinyl)) {
    return InputProblem{"/cut/target", "not a cut target"};
  }
  if (auto e = range_problem(limits::kKerf, cut.kerf, "/cut/kerf")) return e;
  if (cut.min_feature) {
    if (auto e = range_problem(limits::kMinFeature, *cut.min_feature, "/cut/min_feature")) return e;
  }
  if (auto e = range_problem(limits::kMinArea, cut.min_area, "/cut/min_area")) return e;
  if (auto e = range_problem(limits::kBridge, cut.bridge, "/cut/bridge")) return e;
  if (auto e = range_problem(limits::kFrame, cut.frame, "/cut/frame")) return e;
  for (std::size_t i = 0; i < s.imports.size(); ++i) {
    const Import& im = s.imports[i];
    const std::string p = "/imports/" + std::to_string(i);
    if (im.file.empty()) return InputProblem{p + "/file", "expected a non-empty string, got \"\""};
    if (auto e = point_problem(im.at, p + "/at")) return e;
    if (auto e = range_problem(limits::kImportScale, im.scale, p + "/scale")) return e;
    if (auto e = range_problem(limits::kRotation, im.rotate, p + "/rotate")) return e;
  }
  return std::nullopt;
}

}  // namespace

std::optional<InputProblem> detail::motif_list_problem(const std::vector<MotifEntry>& list,
                                                       const std::string& p) {
  if (list.empty()) return InputProblem{p, "expected at least one motif, got an empty array"};
  if (list.size() > kMaxMotifs) {
    return InputProblem{p, "expected an array of at most " + std::to_string(kMaxMotifs) +
                               " motifs, got " + std::to_string(list.size())};
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const MotifEntry& m = list[i];
    const std::string mp = p + "/" + std::to_string(i);
    if (m.file.empty()) return InputProblem{mp + "/file", "expected a non-empty string, got \"\""};
    if (auto e = range_problem(limits::kMotifRadius, m.min, mp + "/min")) return e;
    if (auto e = range_problem(limits::kMotifRadius, m.max, mp + "/max")) return e;
    if (m.min > m.max) {
      return InputProblem{mp, "expected min \u2264 max, got min " + format_number(m.min) +
                                  " and max " + format_number(m.max)};
    }
    if (m.anchor) {
      if (auto e = range_problem(limits::kFraction, m.anchor->x, mp + "/anchor/0")) return e;
      if (auto e = range_problem(limits::kFraction, m.anchor->y, mp + "/anchor/1")) return e;
    }
    if (m.up) {
      if (auto e = range_problem(limits::kDirection, m.up->x, mp + "/up/0")) return e;
      if (auto e = range_problem(limits::kDirection, m.up->y, mp + "/up/1")) return e;
      if (m.up->x == 0.0 && m.up->y == 0.0) {
        return InputProblem{mp + "/up", "expected a direction, got [0, 0]"};
      }
    }
  }
  return std::nullopt;
}

std::optional<InputProblem> scene_problem(const Scene& s, const SceneCheck& check) {
  if (auto e = scene_only_problem(s)) return e;
  if (s.border && !check.settings_only) {
    // A guide's settings wait for the drawing's page.
    const double most = std::min(s.canvas.width, s.canvas.height) / 2.0;
    if (!(s.border->margin > 0.0 && s.border->margin < most)) {
      return InputProblem{"/template/margin",
                          "expected a margin above 0 and under half the "
                          "page's shorter side (" +
                              format_number(most, 6) + "), got " + format_number(s.border->margin)};
    }
  }
  if (s.border && s.border->width) {
    if (auto e = range_problem(limits::kStroke, *s.border->width, "/template/width")) return e;
  }
  if (s.border) {
    if (auto e = colour_problem(s.border->color, "/template/color")) return e;
  }
  if (s.branches) {
    const SceneBranches& b = *s.branches;
    const std::string p = "/branches";
    if (b.every) {
      if (auto e = range_problem(Range{.lo = 1, .hi = kMaxCurveLength}, *b.every, p + "/every")) {
        return e;
      }
    }
    if (b.at.size() > kMaxCurves) {
      return InputProblem{p + "/at", "expected at most " + std::to_string(kMaxCurves) +
                                         " places, got " + std::to_string(b.at.size())};
    }
    for (std::size_t i = 0; i < b.at.size(); ++i) {
      if (auto e = range_problem(limits::kFraction, b.at[i], p + "/at/" + std::to_string(i))) {
        return e;
      }
    }
    if (!b.every && b.at.empty()) {
      return InputProblem{p, "say where branches start: \"every\" or \"at\""};
    }
    if (b.length) {
      if (auto e = range_problem(Range{.lo = 0, .hi = kMaxCurveLength, .lo_open = true}, *b.length,
                                 p + "/length")) {
        return e;
      }
    }
    if (auto e = range_problem(Range{.lo = -180, .hi = 180}, b.angle, p + "/angle")) return e;
    if (auto e = range_problem(Range{.lo = -3600, .hi = 3600}, b.curl, p + "/curl")) return e;
    if (b.width) {
      if (auto e = range_problem(limits::kStroke, *b.width, p + "/width")) return e;
    }
    if (static_cast<unsigned>(b.sides) > static_cast<unsigned>(BranchSides::both)) {
      return InputProblem{p + "/sides", "not a choice of sides"};
    }
  }
  const bool has_curves = !s.curves.empty() || s.border;
  if (!check.settings_only && s.seeding.mode == SeedingMode::curve && !has_curves) {
    return InputProblem{
        "/curves", "seeding mode \"curve\" needs at least one curve" +
                       (check.no_curve_hint.empty() ? std::string() : ": " + check.no_curve_hint)};
  }
  // Every value the layout takes, by the core's own check (limits.hpp).
  LayoutInput input = make_input(s, s.motifs.value_or(std::vector<MotifEntry>{}));
  // The focal elements' motifs are named, and resolved against the effective list once it is
  // known (focal_motifs): their places and sizes are checked here.
  for (FocalElement& f : input.focal) f.motif = 0;
  if (input.motifs.empty() && !input.focal.empty()) input.motifs.push_back({});
  // A guide's settings bring no curves and no page: a panel's curve is the guide's, and what
  // a symmetry asks of the page (a mirror's centre on it, a period wide enough) is checked
  // with the guide's page.
  if (check.settings_only) {
    input.panel.reset();
    input.symmetry.center.reset();
    if (input.symmetry.repeat != Repeat::none) {
      double largest = input.max_radius;
      for (const DensityRegion& g : input.regions) {
        largest = std::max(largest, g.max_radius.value_or(largest));
      }
      const double least = 4.0 * (largest + input.seeding.gap);
      input.width = std::max(input.width, least);
      input.height = std::max(input.height, least);
    }
  }
  for (std::size_t k = 0; k < s.regions.size() && k < input.regions.size(); ++k) {
    if (s.regions[k].id.empty() || !s.regions[k].polygon.empty()) continue;
    if (!check.settings_only) {
      return InputProblem{"/regions/" + std::to_string(k) + "/id",
                          "names the shape \"" + s.regions[k].id +
                              "\" of a guide drawing, but there is none: give the region a "
                              "polygon"};
    }
    // A guide's settings: the drawing brings the outline.
    input.regions[k].polygon = {{0, 0}, {1, 0}, {0, 1}};
  }
  if (check.settings_only && input.seeding.mode == SeedingMode::curve) {
    // A guide's settings bring no curves: the samples budget waits for the guide's.
    input.seeding.mode = SeedingMode::fill;
  }
  return check_layout_input(input);
}

void check_scene(const Scene& s, const std::string& name, const std::string& no_curve_hint) {
  if (auto e = scene_problem(s, {.no_curve_hint = no_curve_hint})) {
    throw InputError(name, e->pointer, e->reason);
  }
}

std::string layout_summary(const SceneLayout& r) {
  const Layout& l = r.layout;
  std::size_t left = 0, right = 0, scattered = 0, unmapped = 0;
  std::vector<std::size_t> per_motif(r.motifs.size(), 0);
  for (const Proxy& p : l.proxies) {
    (p.side == Side::left ? left : p.side == Side::right ? right : scattered) += 1;
    if (p.motif && *p.motif < per_motif.size()) {
      ++per_motif[*p.motif];
    } else {
      ++unmapped;
    }
  }
  std::string sides;
  bool along = r.input.seeding.mode == SeedingMode::curve;
  if (along || left + right > 0) {
    sides = std::to_string(left) + " left, " + std::to_string(right) + " right";
  }
  if (scattered > 0)
    sides += (sides.empty() ? "" : ", ") + std::to_string(scattered) + " scattered";
  std::string s = r.name + ": " + count(l.proxies.size(), "proxy", "proxies") +
                  (sides.empty() ? "" : " (" + sides + ")") + " on a " +
                  format_number(r.input.width) + " x " + format_number(r.input.height) +
                  " canvas with " + count(r.input.curves.size(), "curve", "curves") + "\n";

  const Totals& t = l.totals;
  if (t.by == Balance::none) {
    s += "balance: none\n";
  } else if (left + right == 0) {
    s += "balance: nothing to balance (no proxy is on a side of a curve)\n";
  } else {
    s += std::string("balanced by ") + balance_name(t.by) + ": left " + fixed(t.left) + ", right " +
         fixed(t.right) + " (before: left " + fixed(t.before_left) + ", right " +
         fixed(t.before_right) + ")" + (t.balanced ? "" : ", not fully balanced") + "\n";
  }
  // The scene's motifs, then each density region's own.
  auto list = [&](int region) {
    std::string line;
    for (std::size_t i = 0; i < r.motifs.size(); ++i) {
      if ((i < r.motif_origins.size() ? r.motif_origins[i].region : -1) != region) continue;
      const MotifEntry& m = r.motifs[i];
      std::string label = "#";  // (in steps: GCC 12 warns falsely on "#" + ... + "...")
      if (m.file.empty()) {
        label += std::to_string(i);
        label += " (no file)";
      } else {
        label = fs::path(m.file).filename().string();
      }
      line += (line.empty() ? " " : ", ") + label + " " + std::to_string(per_motif[i]);
    }
    return line;
  };
  s += "proxies per motif:";
  const std::string scene_motifs = list(-1);
  s += scene_motifs.empty() ? " none" : scene_motifs;
  for (std::size_t k = 0; k < r.scene.regions.size(); ++k) {
    const std::string own = list(static_cast<int>(k));
    if (!own.empty()) s += "; region " + std::to_string(k) + "'s own:" + own;
  }
  if (unmapped > 0) s += "; " + std::to_string(unmapped) + " without a motif";
  s += "\n";
  return s;
}

}  // namespace flourish
