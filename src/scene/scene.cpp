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
#include <system_error>

#include "flourish/error.hpp"
#include "scene_detail.hpp"

namespace flourish {
namespace fs = std::filesystem;

namespace {

bool same_seeding(const SeedingOptions& a, const SeedingOptions& b) {
  return a.mode == b.mode && a.sample_distance == b.sample_distance &&
         a.interpolate == b.interpolate && a.group_sizes == b.group_sizes &&
         a.swap_sides == b.swap_sides && a.hug_curve == b.hug_curve && a.gap == b.gap &&
         a.scatter_count == b.scatter_count && a.candidates == b.candidates;
}

Balance layout_balance(SceneBalance b) {
  switch (b) {
    case SceneBalance::radius:
      return Balance::radius;
    case SceneBalance::area:
      return Balance::area;
    case SceneBalance::ink:
      return Balance::ink;
    default:
      return Balance::none;
  }
}

void check_imports_drawn(const Scene& scene, const std::string& name,
                         const std::optional<CoverageMask>& artwork) {
  if (!scene.imports.empty() && !artwork) {
    throw InputError(name, "/imports",
                     "imported artwork must be drawn first: lay the scene out with "
                     "flourish::lay_out_input (project.hpp), which draws it with librsvg");
  }
}

LayoutInput make_input(const Scene& scene, const std::vector<MotifEntry>& motifs) {
  LayoutInput in;
  in.width = scene.canvas.width;
  in.height = scene.canvas.height;
  for (const SceneCurve& c : scene.curves) {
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
  in.balance = layout_balance(scene.balance);
  in.orient = scene.orient;
  in.smart_ranges = scene.smart_ranges;
  for (const MotifEntry& m : motifs) {
    in.motifs.push_back({.min = m.min, .max = m.max, .enabled = m.enabled});
  }
  in.seed = scene.seed;
  return in;
}

std::string fixed(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

bool Scene::operator==(const Scene& o) const {
  return seed == o.seed && canvas == o.canvas && curves == o.curves && no_draw == o.no_draw &&
         no_draw_active == o.no_draw_active && same_seeding(seeding, o.seeding) &&
         min_radius == o.min_radius && max_radius == o.max_radius && balance == o.balance &&
         orient == o.orient && fit == o.fit && style == o.style && smart_ranges == o.smart_ranges &&
         motifs == o.motifs && show == o.show && invert == o.invert && imports == o.imports;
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
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(dir.empty() ? "." : dir, ec), ec);
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

fs::path find_scene_file(const std::string& file, const fs::path& scene_dir,
                         const std::string& scene_name, const std::string& where,
                         const std::string& what, const fs::path& allowed_dir) {
  const fs::path library = motif_library_dir();
  const fs::path& allowed = allowed_dir.empty() ? scene_dir : allowed_dir;
  const fs::path named = file;
  std::vector<fs::path> candidates{named.is_absolute() ? named : scene_dir / named};
  if (named.is_relative()) candidates.push_back(library / named);
  std::error_code ec;
  for (const fs::path& c : candidates) {
    if (!fs::exists(c, ec)) continue;
    if (!is_within(c, allowed) && !is_within(c, library)) {
      throw InputError(
          scene_name, where,
          "the " + what + " " + c.string() + " is outside " +
              (allowed_dir.empty() || allowed_dir == scene_dir ? std::string("the scene's folder")
                                                               : allowed.string()) +
              " and the motif library, which is all flourish reads");
    }
    return c;
  }
  std::string looked;
  for (const fs::path& c : candidates) looked += (looked.empty() ? "" : ", ") + c.string();
  throw InputError(scene_name, where, what + " not found (looked for " + looked + ")");
}

fs::path motif_library_dir() {
  if (const char* env = std::getenv("FLOURISH_MOTIFS"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  std::error_code ec;
  // An installed program finds the library installed beside it, wherever the prefix was
  // moved; a program in the build tree finds the source tree's.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = (exe.parent_path() / FLOURISH_MOTIFS_BESIDE_BINARY).lexically_normal();
    if (fs::is_directory(beside, ec)) return beside;
  }
  fs::path build = FLOURISH_MOTIFS_BUILD_DIR;
  if (fs::is_directory(build, ec)) return build;
  return fs::path(FLOURISH_MOTIFS_INSTALL_DIR);
}

std::string detail::read_text_file(const fs::path& path, const std::string& name) {
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(name, "", "no such file");
  if (ec) throw InputError(name, "", "cannot be read: " + ec.message());
  if (fs::is_directory(status)) throw InputError(name, "", "is a folder, not a file");
  const std::string too_large =
      "the file is larger than " + std::to_string(kMaxSceneBytes >> 20) + " MB";
  if (fs::is_regular_file(status)) {
    auto size = fs::file_size(path, ec);
    if (!ec && size > kMaxSceneBytes) throw InputError(name, "", too_large);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name, "", std::string("cannot be read: ") + std::strerror(errno));
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxSceneBytes) throw InputError(name, "", too_large);
  }
  if (in.bad()) throw InputError(name, "", "cannot be read: read error");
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

std::optional<Style> scene_style(const Scene& scene, const std::string& scene_name,
                                 const fs::path& scene_dir) {
  if (!scene.style.ends_with(".json") && !detail::is_style_name(scene.style)) {
    // parse_scene never gives such a scene, but a scene built in code might.
    throw InputError(
        scene_name, "/style",
        "expected a built-in style name or a path ending .json, got \"" + scene.style + "\"");
  }
  if (!detail::is_style_name(scene.style)) {
    return load_style(find_scene_file(scene.style, scene_dir, scene_name, "/style", "style file"));
  }
  const fs::path file = builtin_style_file(scene.style);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;  // effective_motifs says so
  return load_style(file);
}

std::vector<MotifEntry> effective_motifs(const Scene& scene, const std::optional<Style>& style,
                                         std::vector<std::string>& warnings) {
  if (scene.motifs) return *scene.motifs;
  if (style) return style->motifs;
  std::string known;
  for (const std::string& n : builtin_style_names()) known += (known.empty() ? "" : ", ") + n;
  warnings.push_back(
      "style \"" + scene.style + "\" not found (no " + builtin_style_file(scene.style).string() +
      "): laying out with one motif covering radius " + detail::format_number(scene.min_radius) +
      "\u2013" + detail::format_number(scene.max_radius) +
      (known.empty() ? "" : " (the built-in styles are " + known + ")"));
  return {{.file = "", .min = scene.min_radius, .max = scene.max_radius, .enabled = true}};
}

namespace {

// The motif list of `scene` and where its files are, into `result`.
void resolve_motifs(const Scene& scene, const std::string& scene_name, const fs::path& scene_dir,
                    std::optional<Style> override_style, SceneLayout& result,
                    std::vector<std::string>& warnings) {
  // An override style replaces the scene's own list too.
  const bool override = override_style.has_value();
  result.style = override ? std::move(override_style) : scene_style(scene, scene_name, scene_dir);
  result.motifs = override ? result.style->motifs : effective_motifs(scene, result.style, warnings);
  if (scene.motifs && !override) {
    result.motif_dir = scene_dir;
    result.motif_root = scene_dir;
    result.motif_source = scene_name;
    result.motif_pointer = "/motifs/list";
  } else if (result.style) {
    const Style& style = *result.style;
    // A style made in code reads the library only; a style file its own folder first. The
    // files a style names lie where it does: beside the scene that names it (anywhere in
    // the scene's folder), in the library, or (given on the command line) in its folder.
    result.motif_dir = style.file.empty() ? motif_library_dir() : style.file.parent_path();
    result.motif_root = result.motif_dir;
    if (!override && !style.file.empty() && is_within(style.file, scene_dir)) {
      result.motif_root = scene_dir;
    }
    result.motif_source = style.file.empty() ? style.name : style.file.string();
    result.motif_pointer = "/motifs";
  }
}

}  // namespace

LayoutInput to_layout_input(const Scene& scene, const std::string& scene_name,
                            const fs::path& scene_dir, std::vector<std::string>& warnings) {
  if (scene.balance == SceneBalance::ink) {
    throw InputError(scene_name, "/balance",
                     "balance \"ink\" measures the motifs' ink, which needs them drawn: lay the "
                     "scene out with flourish::lay_out_input (project.hpp)");
  }
  check_imports_drawn(scene, scene_name, std::nullopt);
  SceneLayout r;
  resolve_motifs(scene, scene_name, scene_dir, std::nullopt, r, warnings);
  return make_input(scene, r.motifs);
}

SceneLayout lay_out_scene(Scene scene, const std::string& name, const fs::path& scene_dir,
                          SceneLayoutOptions options) {
  SceneLayout result;
  result.name = name;
  std::vector<std::string> warnings;
  check_imports_drawn(scene, name, options.artwork);
  if (scene.balance == SceneBalance::ink && !options.ink) {
    throw InputError(name, "/balance",
                     "balance \"ink\" measures the motifs' ink, which needs them drawn: lay the "
                     "scene out with flourish::lay_out_input (project.hpp)");
  }
  resolve_motifs(scene, name, scene_dir, std::move(options.style), result, warnings);
  result.input = make_input(scene, result.motifs);
  if (scene.balance == SceneBalance::ink) {
    const std::vector<double> ink = options.ink(result);
    for (std::size_t i = 0; i < ink.size() && i < result.input.motifs.size(); ++i) {
      result.input.motifs[i].ink = ink[i];
    }
  }
  result.input.raster = std::move(options.artwork);
  result.layout = layout(result.input);
  result.layout.warnings.insert(result.layout.warnings.begin(), warnings.begin(), warnings.end());
  result.scene = std::move(scene);
  return result;
}

SceneLayout lay_out_scene_file(const std::optional<fs::path>& path) {
  if (!path) return lay_out_scene(default_scene(), "default scene", fs::path());
  return lay_out_scene(load_scene(*path), path->string(), path->parent_path());
}

double detail::control_polygon_length(const SceneCurve& c) {
  double length = 0.0;
  if (!c.beziers.empty()) {
    for (const Bezier& b : c.beziers) {
      length += glm::length(b[1] - b[0]) + glm::length(b[2] - b[1]) + glm::length(b[3] - b[2]);
    }
    return length;
  }
  for (std::size_t k = 1; k < c.points.size(); ++k)
    length += glm::length(c.points[k] - c.points[k - 1]);
  if (c.closed && c.points.size() > 1) length += glm::length(c.points.front() - c.points.back());
  return length;
}

void detail::check_budgets(
    const Scene& s, double curve_length,
    const std::function<void(const std::string&, const std::string&)>& fail) {
  const SeedingOptions& o = s.seeding;
  const double samples = curve_length / o.sample_distance * (o.interpolate ? 2.0 : 1.0);
  if (o.mode == SeedingMode::curve && samples > kMaxSamples) {
    fail("/seeding/sample_distance",
         "the curves would need about " + format_number(std::round(samples)) +
             " samples at sample distance " + format_number(o.sample_distance) + "; at most " +
             format_number(kMaxSamples) +
             " are allowed (raise the sample distance or shorten the curves)");
  }
  const double trials = double(o.scatter_count) * double(o.candidates);
  if (o.mode == SeedingMode::blue_noise && trials > kMaxCandidateTrials) {
    fail("/seeding/candidates", "blue-noise seeding would try " + format_number(trials) +
                                    " candidates (scatter_count x candidates); at most " +
                                    format_number(kMaxCandidateTrials) + " are allowed");
  }
}

void check_scene(const Scene& s, const std::string& name, const std::string& no_curve_hint) {
  auto fail = [&](const std::string& where, const std::string& reason) {
    throw InputError(name, where, reason);
  };
  auto coordinate = [&](Vec2 p, const std::string& where) {
    if (!(std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate)) {
      fail(where, "a coordinate beyond " + detail::format_number(kMaxCoordinate) +
                      " canvas units from the origin");
    }
  };
  for (double side : {s.canvas.width, s.canvas.height}) {
    if (!(side > 0.0 && side <= kMaxCanvasSize)) {
      fail("/canvas", "the canvas is " + detail::format_number(s.canvas.width) + " x " +
                          detail::format_number(s.canvas.height) +
                          "; each side must be above 0 and at most " +
                          detail::format_number(kMaxCanvasSize));
    }
  }
  if (s.curves.size() > kMaxCurves)
    fail("/curves", "more than " + std::to_string(kMaxCurves) + " curves");
  double length = 0.0;
  for (std::size_t i = 0; i < s.curves.size(); ++i) {
    const SceneCurve& c = s.curves[i];
    const std::string where = "/curves/" + std::to_string(i);
    for (Vec2 p : c.points) coordinate(p, where);
    for (const Bezier& b : c.beziers) {
      for (Vec2 p : b) coordinate(p, where);
    }
    length += detail::control_polygon_length(c);
    if (length > kMaxCurveLength) {
      fail(where, "the curves' control polygons are longer than " +
                      detail::format_number(kMaxCurveLength) + " canvas units in all");
    }
  }
  if (s.no_draw.size() > kMaxPolygons) {
    fail("/no_draw", "more than " + std::to_string(kMaxPolygons) + " no-draw polygons");
  }
  for (std::size_t i = 0; i < s.no_draw.size(); ++i) {
    const std::string where = "/no_draw/" + std::to_string(i);
    if (s.no_draw[i].size() > kMaxPolygonPoints) {
      fail(where,
           "a no-draw polygon of more than " + std::to_string(kMaxPolygonPoints) + " points");
    }
    for (Vec2 p : s.no_draw[i]) coordinate(p, where);
  }
  const double diagonal = std::hypot(s.canvas.width, s.canvas.height);
  if (s.max_radius > diagonal) {
    fail("/radius/max", "the largest radius " + detail::format_number(s.max_radius) +
                            " is beyond the canvas diagonal " + detail::format_number(diagonal));
  }
  if (s.seeding.mode == SeedingMode::curve && s.curves.empty()) {
    fail("/curves", "seeding mode \"curve\" needs at least one curve: " + no_curve_hint);
  }
  detail::check_budgets(s, length, fail);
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
                  detail::format_number(r.input.width) + " x " +
                  detail::format_number(r.input.height) + " canvas with " +
                  count(r.input.curves.size(), "curve", "curves") + "\n";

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
  s += "proxies per motif:";
  for (std::size_t i = 0; i < r.motifs.size(); ++i) {
    const MotifEntry& m = r.motifs[i];
    std::string label = "#";  // (in steps: GCC 12 warns falsely on "#" + ... + "...")
    if (m.file.empty()) {
      label += std::to_string(i);
      label += " (no file)";
    } else {
      label = fs::path(m.file).filename().string();
    }
    s += (i == 0 ? " " : ", ") + label + " " + std::to_string(per_motif[i]);
  }
  if (r.motifs.empty()) s += " none";
  if (unmapped > 0) s += "; " + std::to_string(unmapped) + " without a motif";
  s += "\n";
  return s;
}

}  // namespace flourish
