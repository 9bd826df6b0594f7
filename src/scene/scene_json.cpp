// Scene JSON (SCENE.md, version 1): the validating reader and the canonical writer, and the
// motif list of style files. The reader checks, in a fixed order, the version, then each
// object's keys, then its values, and throws at the first problem; a scene it returns meets
// every range of SCENE.md and docs/scene-reference.md, so a layout of it cannot fail or run away.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <span>
#include <utility>

#include "flourish/scene.hpp"
#include "json_reader.hpp"
#include "scene_detail.hpp"

namespace flourish {
namespace {

using detail::Json;
using detail::JsonReader;
using detail::pointer_to;

constexpr std::pair<std::string_view, Parameterization> kParameterizations[] = {
    {"uniform", Parameterization::uniform}, {"centripetal", Parameterization::centripetal}};
constexpr std::pair<std::string_view, CurveDisplay> kDisplays[] = {
    {"solid", CurveDisplay::solid},
    {"points", CurveDisplay::points},
    {"hidden", CurveDisplay::hidden}};
constexpr std::pair<std::string_view, CanvasUnit> kUnits[] = {
    {"px", CanvasUnit::px}, {"mm", CanvasUnit::mm}, {"in", CanvasUnit::in}, {"pt", CanvasUnit::pt}};
constexpr std::pair<std::string_view, SeedingMode> kModes[] = {
    {"curve", SeedingMode::curve},
    {"scatter", SeedingMode::scatter},
    {"blue_noise", SeedingMode::blue_noise},
    {"fill", SeedingMode::fill}};
constexpr std::pair<std::string_view, Balance> kBalances[] = {{"none", Balance::none},
                                                              {"radius", Balance::radius},
                                                              {"area", Balance::area},
                                                              {"ink", Balance::ink}};
constexpr std::pair<std::string_view, Repeat> kRepeats[] = {{"band", Repeat::band},
                                                            {"plane", Repeat::plane}};
// A template's kind: a repeat, or a panel (Repeat::none stands for it here).
constexpr std::pair<std::string_view, BranchSides> kBranchSides[] = {
    {"alternate", BranchSides::alternate},
    {"left", BranchSides::left},
    {"right", BranchSides::right},
    {"both", BranchSides::both}};
enum class TemplateKind { band, plane, panel, border };
constexpr std::pair<std::string_view, TemplateKind> kTemplates[] = {
    {"band", TemplateKind::band},
    {"plane", TemplateKind::plane},
    {"panel", TemplateKind::panel},
    {"border", TemplateKind::border}};
constexpr std::pair<std::string_view, Mirror> kMirrors[] = {
    {"vertical", Mirror::vertical}, {"horizontal", Mirror::horizontal}, {"both", Mirror::both}};
constexpr std::pair<std::string_view, SymmetryGroup> kGroups[] = {
    {"p1", SymmetryGroup::p1},     {"p2", SymmetryGroup::p2},     {"pm", SymmetryGroup::pm},
    {"pg", SymmetryGroup::pg},     {"cm", SymmetryGroup::cm},     {"pmm", SymmetryGroup::pmm},
    {"pmg", SymmetryGroup::pmg},   {"pgg", SymmetryGroup::pgg},   {"cmm", SymmetryGroup::cmm},
    {"p11g", SymmetryGroup::p11g}, {"p1m1", SymmetryGroup::p1m1}, {"p11m", SymmetryGroup::p11m},
    {"p2mg", SymmetryGroup::p2mg}, {"p2mm", SymmetryGroup::p2mm}};
constexpr std::pair<std::string_view, Fit> kFits[] = {{"contain", Fit::contain},
                                                      {"square", Fit::square}};
constexpr std::pair<std::string_view, CutMode> kCutModes[] = {
    {"pieces", CutMode::pieces}, {"lace", CutMode::lace}, {"stencil", CutMode::stencil}};
constexpr std::pair<std::string_view, CutTarget> kCutTargets[] = {{"laser", CutTarget::laser},
                                                                  {"vinyl", CutTarget::vinyl}};

template <class E, std::size_t N>
std::string_view name_of(const std::pair<std::string_view, E> (&table)[N], E value) {
  for (const auto& [name, e] : table) {
    if (e == value) return name;
  }
  return table[0].first;
}

// JsonReader::choice over one of the tables above.
template <class E, std::size_t N>
E read_choice(const JsonReader& reader, const Json& value, const std::string& pointer,
              const std::pair<std::string_view, E> (&table)[N]) {
  return reader.choice(value, pointer, std::span<const std::pair<std::string_view, E>>(table));
}

// "ends", in a scene or a style file: the motifs of the first and last samples and the
// corners, by name, and the corner angle.
SceneEnds read_ends(const JsonReader& r, const Json& v) {
  r.object(v, "/ends", {"first", "last", "corner", "corner_angle"});
  SceneEnds ends;
  if (auto m = JsonReader::member(v, "first")) ends.first = r.string(*m, "/ends/first", false);
  if (auto m = JsonReader::member(v, "last")) ends.last = r.string(*m, "/ends/last", false);
  if (auto m = JsonReader::member(v, "corner")) ends.corner = r.string(*m, "/ends/corner", false);
  if (auto a = JsonReader::member(v, "corner_angle")) {
    ends.corner_angle = r.number(*a, "/ends/corner_angle", limits::kCornerAngle);
  }
  return ends;
}

// A motif list, in a scene (motifs.list) or a style file (motifs).
std::vector<MotifEntry> read_motif_list(const JsonReader& r, const Json& v, const std::string& p) {
  r.array(v, p, kMaxMotifs, "motifs");
  std::vector<MotifEntry> list;
  const Range& radius = limits::kMotifRadius;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string mp = pointer_to(p, i);
    r.object(v[i], mp, {"file", "min", "max", "enabled", "anchor", "up"});
    MotifEntry m;
    m.file = r.string(r.required(v[i], mp, "file", "the motif's SVG file"), mp + "/file", false);
    m.min = r.number(r.required(v[i], mp, "min", "the smallest radius it is used for"), mp + "/min",
                     radius);
    m.max = r.number(r.required(v[i], mp, "max", "the largest radius it is used for"), mp + "/max",
                     radius);
    if (auto e = JsonReader::member(v[i], "enabled")) m.enabled = r.boolean(*e, mp + "/enabled");
    if (auto a = JsonReader::member(v[i], "anchor")) {
      const std::string ap = mp + "/anchor";
      if (!a->is_array() || a->size() != 2) {
        r.fail(ap, "expected [x, y] as fractions of the motif's box (0 to 1), got " +
                       detail::describe(*a));
      }
      const Range& unit = limits::kFraction;
      m.anchor = Vec2{r.number((*a)[0], pointer_to(ap, 0), unit),
                      r.number((*a)[1], pointer_to(ap, 1), unit)};
    }
    if (auto u = JsonReader::member(v[i], "up")) {
      const std::string up = mp + "/up";
      if (!u->is_array() || u->size() != 2) {
        r.fail(up, "expected a direction [x, y] in the motif's box (y down), got " +
                       detail::describe(*u));
      }
      const Range& any = limits::kDirection;
      m.up = Vec2{r.number((*u)[0], pointer_to(up, 0), any),
                  r.number((*u)[1], pointer_to(up, 1), any)};
    }
    list.push_back(std::move(m));
  }
  return list;
}

// SCENE.md's `show` keys, in its order (the layers that Show switches).
std::span<const std::string_view> show_keys() {
  static const std::array<std::string_view, kShowKeys> keys = [] {
    std::array<std::string_view, kShowKeys> k{};
    for (const LayerInfo& layer : kLayers) {
      if (layer.scene_order >= 0) k[static_cast<std::size_t>(layer.scene_order)] = layer.key;
    }
    return k;
  }();
  return keys;
}

// Reads one scene, naming the reader's file in messages.
class SceneParser {
 public:
  SceneParser(const JsonReader& reader, const SceneReadOptions& options)
      : r_(reader), options_(options) {}

  Scene parse(const Json& root) {
    if (!root.is_object()) {
      r_.fail("", "expected a scene object {\"flourish\": 1, ...}, got " + detail::describe(root));
    }
    const Json& version = r_.required(root, "", "flourish",
                                      "a scene starts with \"flourish\": 1, its format version");
    if (!version.is_number_integer() || version.get<std::int64_t>() != 1) {
      r_.fail("/flourish",
              "expected 1 (the only scene format version), got " + detail::describe(version));
    }
    r_.object(root, "", {"flourish", "seed",   "canvas",   "curves",   "no_draw", "no_draw_active",
                         "seeding",  "radius", "balance",  "elements", "style",   "motifs",
                         "show",     "invert", "imports",  "cut",      "ends",    "focal",
                         "template", "mirror", "branches", "regions"});
    if (auto v = JsonReader::member(root, "seed")) s_.seed = r_.unsigned_whole(*v, "/seed");
    if (auto v = JsonReader::member(root, "canvas")) canvas(*v);
    if (auto v = JsonReader::member(root, "curves")) curves(*v);
    if (auto v = JsonReader::member(root, "no_draw")) no_draw(*v);
    if (auto v = JsonReader::member(root, "no_draw_active")) {
      s_.no_draw_active = r_.boolean(*v, "/no_draw_active");
    }
    if (auto v = JsonReader::member(root, "seeding")) seeding(*v);
    if (auto v = JsonReader::member(root, "radius")) radius(*v);
    if (auto v = JsonReader::member(root, "balance")) {
      s_.balance = read_choice(r_, *v, "/balance", kBalances);
    }
    if (auto v = JsonReader::member(root, "elements")) elements(*v);
    if (auto v = JsonReader::member(root, "style")) style(*v);
    if (auto v = JsonReader::member(root, "motifs")) motifs(*v);
    if (auto v = JsonReader::member(root, "show")) show(*v);
    if (auto v = JsonReader::member(root, "invert")) s_.invert = r_.boolean(*v, "/invert");
    if (auto v = JsonReader::member(root, "imports")) imports(*v);
    if (auto v = JsonReader::member(root, "cut")) cut(*v);
    if (auto v = JsonReader::member(root, "ends")) s_.ends = read_ends(r_, *v);
    if (auto v = JsonReader::member(root, "focal")) focal(*v);
    if (auto v = JsonReader::member(root, "template")) repeat(*v);
    if (auto v = JsonReader::member(root, "mirror")) mirror(*v);
    if (auto v = JsonReader::member(root, "branches")) branches(*v);
    if (auto v = JsonReader::member(root, "regions")) regions(*v);
    size_default_radius(s_);

    // The ranges, for this scene as for any other (one validator: scene_problem). A file
    // with neither canvas nor curves is most likely a guide drawing's settings.
    std::string hint =
        "add one under /curves, or set /seeding/mode to \"scatter\", \"blue_noise\" or \"fill\"";
    if (!JsonReader::member(root, "canvas") && !JsonReader::member(root, "curves")) {
      const std::string file = std::filesystem::path(r_.file()).filename().string();
      hint =
          "with no canvas and no curves, this reads as a guide drawing's settings: give it "
          "with its drawing (GUIDE.svg --scene " +
          file + "), or " + hint;
    }
    if (auto e =
            scene_problem(s_, {.settings_only = options_.settings_only, .no_curve_hint = hint})) {
      r_.fail(e->pointer, e->reason);
    }
    return std::move(s_);
  }

 private:
  Range up_to_diagonal(double lo, bool lo_open) const {
    return limits::up_to_diagonal(s_.canvas.width, s_.canvas.height, lo, lo_open);
  }

  void canvas(const Json& v) {
    const std::string p = "/canvas";
    r_.object(v, p, {"width", "height", "unit", "dpi", "background"});
    const Range& size = limits::kCanvasSide;
    if (auto w = JsonReader::member(v, "width"))
      s_.canvas.width = r_.number(*w, p + "/width", size);
    if (auto h = JsonReader::member(v, "height")) {
      s_.canvas.height = r_.number(*h, p + "/height", size);
    }
    if (auto u = JsonReader::member(v, "unit"))
      s_.canvas.unit = read_choice(r_, *u, p + "/unit", kUnits);
    if (auto d = JsonReader::member(v, "dpi")) {
      s_.canvas.dpi = r_.number(*d, p + "/dpi", limits::kDpi);
    }
    if (auto b = JsonReader::member(v, "background")) {
      s_.canvas.background = r_.colour(*b, p + "/background");
    }
  }

  void curves(const Json& v) {
    r_.array(v, "/curves", kMaxCurves, "curves");
    for (std::size_t i = 0; i < v.size(); ++i) {
      s_.curves.push_back(curve(v[i], pointer_to("/curves", i)));
    }
  }

  SceneCurve curve(const Json& v, const std::string& p) {
    r_.object(v, p,
              {"points", "tension", "parameterization", "closed", "display", "width", "color",
               "outline"});
    SceneCurve c;
    c.points = r_.points(r_.required(v, p, "points", "a curve needs 2 or more control points"),
                         p + "/points", 2, kMaxCurvePoints, "control points");
    if (auto t = JsonReader::member(v, "tension")) {
      c.tension = r_.number(*t, p + "/tension", limits::kTension);
    }
    if (auto m = JsonReader::member(v, "parameterization")) {
      c.parameterization = read_choice(r_, *m, p + "/parameterization", kParameterizations);
    }
    if (auto b = JsonReader::member(v, "closed")) c.closed = r_.boolean(*b, p + "/closed");
    if (auto d = JsonReader::member(v, "display"))
      c.display = read_choice(r_, *d, p + "/display", kDisplays);
    const Range& stroke = limits::kStroke;
    if (auto w = JsonReader::member(v, "width")) c.width = r_.number(*w, p + "/width", stroke);
    if (auto col = JsonReader::member(v, "color")) c.color = r_.colour(*col, p + "/color");
    if (auto o = JsonReader::member(v, "outline")) {
      const std::string op = p + "/outline";
      r_.object(*o, op, {"show", "width", "color"});
      if (auto s = JsonReader::member(*o, "show")) c.outline.show = r_.boolean(*s, op + "/show");
      if (auto w = JsonReader::member(*o, "width"))
        c.outline.width = r_.number(*w, op + "/width", stroke);
      if (auto col = JsonReader::member(*o, "color"))
        c.outline.color = r_.colour(*col, op + "/color");
    }
    return c;
  }

  void no_draw(const Json& v) {
    r_.array(v, "/no_draw", kMaxPolygons, "no-draw regions");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = pointer_to("/no_draw", i);
      r_.object(v[i], p, {"polygon"});
      s_.no_draw.push_back(r_.points(r_.required(v[i], p, "polygon", "the region's outline"),
                                     p + "/polygon", 3, kMaxPolygonPoints, "points"));
    }
  }

  // "regions": [{"polygon": [...], "sample_distance", "radius": {"min", "max"}, "style" |
  // "motifs": [...]}], density regions.
  void regions(const Json& v) {
    r_.array(v, "/regions", kMaxPolygons, "density regions");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = pointer_to("/regions", i);
      r_.object(v[i], p, {"polygon", "id", "sample_distance", "radius", "style", "motifs"});
      SceneRegion g;
      // Its outline: drawn here, or (a guide's settings) the drawing's shape of this id.
      if (auto id = JsonReader::member(v[i], "id")) g.id = r_.string(*id, p + "/id", false);
      if (g.id.empty() || JsonReader::member(v[i], "polygon")) {
        g.polygon = r_.points(
            r_.required(
                v[i], p, "polygon",
                "the region's outline (or, in a guide's settings, the \"id\" of its shape)"),
            p + "/polygon", 3, kMaxPolygonPoints, "points");
      }
      if (auto d = JsonReader::member(v[i], "sample_distance")) {
        g.sample_distance = r_.number(*d, p + "/sample_distance", limits::kSampleDistance);
      }
      if (auto r = JsonReader::member(v[i], "radius")) {
        const std::string rp = p + "/radius";
        r_.object(*r, rp, {"min", "max"});
        if (auto m = JsonReader::member(*r, "min"))
          g.min_radius = r_.number(*m, rp + "/min", up_to_diagonal(0, true));
        if (auto m = JsonReader::member(*r, "max"))
          g.max_radius = r_.number(*m, rp + "/max", up_to_diagonal(0, true));
      }
      if (auto st = JsonReader::member(v[i], "style"))
        g.style = r_.string(*st, p + "/style", false);
      if (auto m = JsonReader::member(v[i], "motifs")) {
        g.motifs = read_motif_list(r_, *m, p + "/motifs");
      }
      s_.regions.push_back(std::move(g));
    }
  }

  void seeding(const Json& v) {
    const std::string p = "/seeding";
    SeedingOptions& o = s_.seeding;
    r_.object(v, p,
              {"mode", "sample_distance", "interpolate", "group_sizes", "swap_sides", "hug_curve",
               "gap", "taper", "scatter_count", "candidates"});
    if (auto m = JsonReader::member(v, "mode")) o.mode = read_choice(r_, *m, p + "/mode", kModes);
    if (auto d = JsonReader::member(v, "sample_distance")) {
      o.sample_distance = r_.number(*d, p + "/sample_distance", limits::kSampleDistance);
    }
    if (auto b = JsonReader::member(v, "interpolate"))
      o.interpolate = r_.boolean(*b, p + "/interpolate");
    if (auto g = JsonReader::member(v, "group_sizes")) {
      const std::string gp = p + "/group_sizes";
      if (g->is_string() && g->get<std::string>() == "both") {
        o.both_sides = true;
      } else {
        if (!g->is_array() || g->size() != 2) {
          r_.fail(gp,
                  "expected [left, right] group sizes or \"both\", got " + detail::describe(*g));
        }
        o.group_sizes = {r_.whole((*g)[0], gp + "/0", limits::kGroupSize),
                         r_.whole((*g)[1], gp + "/1", limits::kGroupSize)};
      }
    }
    if (auto b = JsonReader::member(v, "swap_sides"))
      o.swap_sides = r_.boolean(*b, p + "/swap_sides");
    if (auto b = JsonReader::member(v, "hug_curve")) o.hug_curve = r_.boolean(*b, p + "/hug_curve");
    if (auto g = JsonReader::member(v, "gap"))
      o.gap = r_.number(*g, p + "/gap", up_to_diagonal(0, false));
    if (auto t = JsonReader::member(v, "taper"))
      o.taper = r_.number(*t, p + "/taper", limits::kTaper);
    if (auto n = JsonReader::member(v, "scatter_count")) {
      o.scatter_count = r_.whole(*n, p + "/scatter_count", limits::kScatterCount);
    }
    if (auto n = JsonReader::member(v, "candidates"))
      o.candidates = r_.whole(*n, p + "/candidates", limits::kCandidates);
  }

  void radius(const Json& v) {
    const std::string p = "/radius";
    r_.object(v, p, {"min", "max"});
    s_.radius_given = true;
    if (auto m = JsonReader::member(v, "min"))
      s_.min_radius = r_.number(*m, p + "/min", up_to_diagonal(0, true));
    if (auto m = JsonReader::member(v, "max"))
      s_.max_radius = r_.number(*m, p + "/max", up_to_diagonal(0, true));
  }

  void elements(const Json& v) {
    const std::string p = "/elements";
    r_.object(v, p, {"orient", "fit"});
    if (auto o = JsonReader::member(v, "orient")) s_.orient = r_.boolean(*o, p + "/orient");
    if (auto f = JsonReader::member(v, "fit")) s_.fit = read_choice(r_, *f, p + "/fit", kFits);
  }

  void style(const Json& v) { s_.style = r_.string(v, "/style", false); }

  void focal(const Json& v) {
    r_.array(v, "/focal", limits::kMaxFocal, "focal elements");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = "/focal/" + std::to_string(i);
      r_.object(v[i], p, {"motif", "at", "radius", "rotate", "flip"});
      SceneFocal f;
      f.motif = r_.string(r_.required(v[i], p, "motif", "the motif it shows, by file"),
                          p + "/motif", false);
      f.at = r_.point(r_.required(v[i], p, "at", "where its centre is, [x, y]"), p + "/at");
      f.radius = r_.number(r_.required(v[i], p, "radius", "its radius"), p + "/radius",
                           up_to_diagonal(0, true));
      if (auto a = JsonReader::member(v[i], "rotate")) {
        f.rotate = r_.number(*a, p + "/rotate", limits::kRotation);
      }
      if (auto b = JsonReader::member(v[i], "flip")) f.flip = r_.boolean(*b, p + "/flip");
      s_.focal.push_back(std::move(f));
    }
  }

  // "template": {"kind": "band" | "plane", "group": NAME}, the pattern repeating;
  // {"kind": "panel", "curve": K}, the ornament inside a closed curve; {"kind": "border",
  // "margin": M, "width": W}, round the page.
  void repeat(const Json& v) {
    const std::string p = "/template";
    r_.object(v, p, {"kind", "group", "curve", "margin", "width", "color"});
    const TemplateKind kind = read_choice(
        r_,
        r_.required(v, p, "kind",
                    "\"band\" (repeating along x), \"plane\" (a tile), \"panel\" (inside a "
                    "closed curve) or \"border\" (round the page)"),
        p + "/kind", kTemplates);
    // Each key belongs to its kinds; another's is an error, not ignored.
    auto only = [&](const char* key, bool allowed, const char* owner) {
      if (!allowed && JsonReader::member(v, key)) {
        r_.fail(p + "/" + key, std::string("only ") + owner + " takes " + key);
      }
    };
    const bool repeats = kind == TemplateKind::band || kind == TemplateKind::plane;
    only("group", repeats, "a band or a plane");
    only("curve", kind == TemplateKind::panel, "a panel");
    only("margin", kind == TemplateKind::border, "a border");
    only("width", kind == TemplateKind::border, "a border");
    only("color", kind == TemplateKind::border, "a border");
    if (kind == TemplateKind::band) s_.symmetry.repeat = Repeat::band;
    if (kind == TemplateKind::plane) s_.symmetry.repeat = Repeat::plane;
    if (auto g = JsonReader::member(v, "group")) {
      s_.symmetry.group = read_choice(r_, *g, p + "/group", kGroups);
    }
    if (kind == TemplateKind::panel) {
      s_.panel = 0;
      if (auto c = JsonReader::member(v, "curve")) {
        const Range index{.lo = 0, .hi = static_cast<double>(kMaxCurves - 1), .whole = true};
        const double k = r_.number(*c, p + "/curve", index);
        if (!index.holds(k))
          r_.fail(p + "/curve", "expected " + expectation(index) + ", got " + format_number(k));
        s_.panel = static_cast<std::size_t>(k);
      }
    }
    if (kind == TemplateKind::border) {
      SceneBorder b;
      b.margin =
          r_.number(r_.required(v, p, "margin", "how far inside the page's edge it runs"),
                    p + "/margin", Range{.lo = 0, .hi = limits::kCanvasSide.hi, .lo_open = true});
      if (auto w = JsonReader::member(v, "width")) {
        b.width = r_.number(*w, p + "/width", limits::kStroke);
      }
      if (auto c = JsonReader::member(v, "color")) b.color = r_.colour(*c, p + "/color");
      s_.border = b;
    }
  }

  // "branches": {"every": D | "at": [fractions], "length", "angle", "curl", "sides", "width"}.
  void branches(const Json& v) {
    const std::string p = "/branches";
    r_.object(v, p, {"every", "at", "length", "angle", "curl", "sides", "width"});
    SceneBranches b;
    if (auto e = JsonReader::member(v, "every")) {
      b.every = r_.number(*e, p + "/every", Range{.lo = 1, .hi = kMaxCurveLength});
    }
    if (auto a = JsonReader::member(v, "at")) {
      r_.array(*a, p + "/at", kMaxCurves, "places");
      for (std::size_t i = 0; i < a->size(); ++i) {
        b.at.push_back(r_.number((*a)[i], p + "/at/" + std::to_string(i), limits::kFraction));
      }
    }
    if (!b.every && b.at.empty()) {
      r_.fail(p,
              "say where branches start: \"every\" (arc length between them) or \"at\" "
              "(fractions of each curve's length)");
    }
    if (b.every && !b.at.empty()) r_.fail(p + "/at", "give \"every\" or \"at\", not both");
    if (auto l = JsonReader::member(v, "length")) {
      b.length =
          r_.number(*l, p + "/length", Range{.lo = 0, .hi = kMaxCurveLength, .lo_open = true});
    }
    if (auto a = JsonReader::member(v, "angle")) {
      b.angle = r_.number(*a, p + "/angle", Range{.lo = -180, .hi = 180});
    }
    if (auto c = JsonReader::member(v, "curl")) {
      b.curl = r_.number(*c, p + "/curl", Range{.lo = -3600, .hi = 3600});
    }
    if (auto d = JsonReader::member(v, "sides")) {
      b.sides = read_choice(r_, *d, p + "/sides", kBranchSides);
    }
    if (auto w = JsonReader::member(v, "width"))
      b.width = r_.number(*w, p + "/width", limits::kStroke);
    s_.branches = std::move(b);
  }

  // "mirror": {"axis": "vertical" | "horizontal" | "both", "center": [x, y]}.
  void mirror(const Json& v) {
    const std::string p = "/mirror";
    r_.object(v, p, {"axis", "center"});
    s_.symmetry.mirror =
        read_choice(r_, r_.required(v, p, "axis", "\"vertical\", \"horizontal\" or \"both\""),
                    p + "/axis", kMirrors);
    if (auto c = JsonReader::member(v, "center")) s_.symmetry.center = r_.point(*c, p + "/center");
  }

  void cut(const Json& v) {
    const std::string p = "/cut";
    CutSettings& c = s_.cut;
    r_.object(v, p,
              {"mode", "target", "kerf", "min_feature", "min_area", "bridge", "curve", "frame",
               "mirror", "score_curve", "engrave_detail", "weed_box"});
    if (auto m = JsonReader::member(v, "mode"))
      c.mode = read_choice(r_, *m, p + "/mode", kCutModes);
    if (auto t = JsonReader::member(v, "target")) {
      c.target = read_choice(r_, *t, p + "/target", kCutTargets);
    }
    if (auto k = JsonReader::member(v, "kerf")) c.kerf = r_.number(*k, p + "/kerf", limits::kKerf);
    if (auto f = JsonReader::member(v, "min_feature")) {
      c.min_feature = r_.number(*f, p + "/min_feature", limits::kMinFeature);
    }
    if (auto a = JsonReader::member(v, "min_area")) {
      c.min_area = r_.number(*a, p + "/min_area", limits::kMinArea);
    }
    if (auto b = JsonReader::member(v, "bridge")) {
      c.bridge = r_.number(*b, p + "/bridge", limits::kBridge);
    }
    if (auto f = JsonReader::member(v, "frame"))
      c.frame = r_.number(*f, p + "/frame", limits::kFrame);
    const std::pair<const char*, bool CutSettings::*> flags[] = {
        {"curve", &CutSettings::curve},
        {"mirror", &CutSettings::mirror},
        {"score_curve", &CutSettings::score_curve},
        {"engrave_detail", &CutSettings::engrave_detail},
        {"weed_box", &CutSettings::weed_box}};
    for (const auto& [key, flag] : flags) {
      if (auto b = JsonReader::member(v, key)) c.*flag = r_.boolean(*b, pointer_to(p, key));
    }
  }

  void motifs(const Json& v) {
    const std::string p = "/motifs";
    r_.object(v, p, {"smart_ranges", "scale_ranges", "list"});
    if (auto s = JsonReader::member(v, "smart_ranges")) {
      s_.smart_ranges = r_.boolean(*s, p + "/smart_ranges");
    }
    if (auto s = JsonReader::member(v, "scale_ranges")) {
      s_.scale_ranges = r_.boolean(*s, p + "/scale_ranges");
    }
    if (auto l = JsonReader::member(v, "list")) s_.motifs = read_motif_list(r_, *l, p + "/list");
  }

  void show(const Json& v) {
    const std::string p = "/show";
    r_.object(v, p, show_keys());
    for (const LayerInfo& layer : kLayers) {
      if (layer.flag == nullptr) continue;
      if (auto b = JsonReader::member(v, layer.key)) {
        s_.show.*(layer.flag) = r_.boolean(*b, pointer_to(p, layer.key));
      }
    }
  }

  void imports(const Json& v) {
    r_.array(v, "/imports", kMaxImports, "imports");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = pointer_to("/imports", i);
      r_.object(v[i], p, {"file", "at", "scale", "rotate"});
      Import im;
      im.file = r_.string(r_.required(v[i], p, "file", "the artwork's file"), p + "/file", false);
      if (auto a = JsonReader::member(v[i], "at")) im.at = r_.point(*a, p + "/at");
      if (auto s = JsonReader::member(v[i], "scale")) {
        im.scale = r_.number(*s, p + "/scale", limits::kImportScale);
      }
      if (auto a = JsonReader::member(v[i], "rotate")) {
        im.rotate = r_.number(*a, p + "/rotate", limits::kRotation);
      }
      s_.imports.push_back(std::move(im));
    }
  }

 private:
  const JsonReader& r_;
  SceneReadOptions options_;
  Scene s_;
};

// Whole doubles are written as integers ("800", not "800.0"): scene files are read by people.
Json number(double v) {
  if (v == std::floor(v) && std::abs(v) < 9007199254740992.0) return static_cast<std::int64_t>(v);
  return v;
}

// Its JSON, the names given only; none when it says nothing but the default angle.
std::optional<Json> ends_json(const SceneEnds& e) {
  if (e == SceneEnds{}) return std::nullopt;
  Json out = Json::object();
  if (!e.first.empty()) out["first"] = e.first;
  if (!e.last.empty()) out["last"] = e.last;
  if (!e.corner.empty()) out["corner"] = e.corner;
  out["corner_angle"] = number(e.corner_angle);
  return out;
}

Json point(Vec2 p) { return Json::array({number(p.x), number(p.y)}); }

Json points(const std::vector<Vec2>& pts) {
  Json a = Json::array();
  for (Vec2 p : pts) a.push_back(point(p));
  return a;
}

Json motif_list_json(const std::vector<MotifEntry>& motifs) {
  Json list = Json::array();
  for (const MotifEntry& m : motifs) {
    Json e = {
        {"file", m.file}, {"min", number(m.min)}, {"max", number(m.max)}, {"enabled", m.enabled}};
    if (m.anchor) e["anchor"] = {number(m.anchor->x), number(m.anchor->y)};
    if (m.up) e["up"] = {number(m.up->x), number(m.up->y)};
    list.push_back(std::move(e));
  }
  return list;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& name, const SceneReadOptions& options) {
  JsonReader reader(name);
  Json root = detail::parse_json(text, name);
  return SceneParser(reader, options).parse(root);
}

Scene load_scene(const std::filesystem::path& path, const SceneReadOptions& options) {
  std::string name = path.string();
  return parse_scene(detail::read_text_file(path, name), name, options);
}

Style parse_style(std::string_view text, const std::string& name) {
  JsonReader r(name);
  Json root = detail::parse_json(text, name);
  if (!root.is_object()) {
    r.fail("", "expected a style object {\"flourish\": 1, \"motifs\": [...]}, got " +
                   detail::describe(root));
  }
  r.object(root, "",
           {"flourish", "name", "description", "motifs", "invert", "curve_color", "outline_color",
            "background", "ends"});
  if (auto v = JsonReader::member(root, "flourish")) {
    if (!v->is_number_integer() || v->get<std::int64_t>() != 1) {
      r.fail("/flourish",
             "expected 1 (the only style format version), got " + detail::describe(*v));
    }
  }
  Style style;
  if (auto v = JsonReader::member(root, "name")) style.name = r.string(*v, "/name", true);
  if (auto v = JsonReader::member(root, "description")) {
    style.description = r.string(*v, "/description", true);
  }
  if (auto v = JsonReader::member(root, "invert")) style.invert = r.boolean(*v, "/invert");
  if (auto v = JsonReader::member(root, "curve_color")) {
    style.curve_color = r.colour(*v, "/curve_color");
  }
  if (auto v = JsonReader::member(root, "outline_color")) {
    style.outline_color = r.colour(*v, "/outline_color");
  }
  if (auto v = JsonReader::member(root, "background")) {
    style.background = r.colour(*v, "/background");
  }
  style.motifs = read_motif_list(
      r, r.required(root, "", "motifs", "a style is a list of motifs with radius ranges"),
      "/motifs");
  if (auto e = detail::motif_list_problem(style.motifs, "/motifs")) r.fail(e->pointer, e->reason);
  if (auto v = JsonReader::member(root, "ends")) style.ends = read_ends(r, *v);
  return style;
}

Style load_style(const std::filesystem::path& path) {
  const std::string name = path.string();
  Style style = parse_style(detail::read_text_file(path, name), name);
  style.file = path;
  return style;
}

std::string style_to_json(const Style& style) {
  Json root;
  root["flourish"] = 1;
  root["name"] = style.name;
  root["description"] = style.description;
  root["invert"] = style.invert;
  if (style.curve_color) root["curve_color"] = *style.curve_color;
  if (style.outline_color) root["outline_color"] = *style.outline_color;
  if (style.background) root["background"] = *style.background;
  root["motifs"] = motif_list_json(style.motifs);
  if (auto e = ends_json(style.ends)) root["ends"] = *e;
  return root.dump(2) + "\n";
}

std::string scene_to_json(const Scene& s) {
  Json root;
  root["flourish"] = 1;
  root["seed"] = s.seed;
  root["canvas"] = {{"width", number(s.canvas.width)},
                    {"height", number(s.canvas.height)},
                    {"unit", name_of(kUnits, s.canvas.unit)},
                    {"dpi", number(s.canvas.dpi)}};
  if (s.canvas.background) root["canvas"]["background"] = *s.canvas.background;
  Json curves = Json::array();
  for (const SceneCurve& c : s.curves) {
    Json curve;
    curve["points"] = points(c.points);
    curve["tension"] = number(c.tension);
    curve["parameterization"] = name_of(kParameterizations, c.parameterization);
    curve["closed"] = c.closed;
    curve["display"] = name_of(kDisplays, c.display);
    curve["width"] = number(c.width);
    if (c.color) curve["color"] = *c.color;
    curve["outline"] = {{"show", c.outline.show}, {"width", number(c.outline.width)}};
    if (c.outline.color) curve["outline"]["color"] = *c.outline.color;
    curves.push_back(std::move(curve));
  }
  root["curves"] = std::move(curves);
  Json no_draw = Json::array();
  for (const auto& polygon : s.no_draw) no_draw.push_back({{"polygon", points(polygon)}});
  root["no_draw"] = std::move(no_draw);
  root["no_draw_active"] = s.no_draw_active;
  const SeedingOptions& o = s.seeding;
  root["seeding"] = {
      {"mode", name_of(kModes, o.mode)},
      {"sample_distance", number(o.sample_distance)},
      {"interpolate", o.interpolate},
      {"group_sizes", o.both_sides ? Json("both") : Json{o.group_sizes[0], o.group_sizes[1]}},
      {"swap_sides", o.swap_sides},
      {"hug_curve", o.hug_curve},
      {"gap", number(o.gap)},
      {"taper", number(o.taper)},
      {"scatter_count", o.scatter_count.value_or(0)},
      {"candidates", o.candidates}};
  // None given stays none: the mode's default (a fill fills the canvas).
  if (!o.scatter_count) root["seeding"].erase("scatter_count");
  root["radius"] = {{"min", number(s.min_radius)}, {"max", number(s.max_radius)}};
  root["balance"] = name_of(kBalances, s.balance);
  root["elements"] = {{"orient", s.orient}, {"fit", name_of(kFits, s.fit)}};
  root["style"] = s.style;
  Json motifs;
  motifs["smart_ranges"] = s.smart_ranges;
  motifs["scale_ranges"] = s.scale_ranges;
  if (s.motifs) motifs["list"] = motif_list_json(*s.motifs);
  root["motifs"] = std::move(motifs);
  Json show = Json::object();
  for (std::string_view key : show_keys()) {
    for (const LayerInfo& layer : kLayers) {
      if (layer.key == key) show[std::string(key)] = s.show.*(layer.flag);
    }
  }
  root["show"] = std::move(show);
  if (s.invert) root["invert"] = *s.invert;
  Json imports = Json::array();
  for (const Import& im : s.imports) {
    imports.push_back({{"file", im.file},
                       {"at", point(im.at)},
                       {"scale", number(im.scale)},
                       {"rotate", number(im.rotate)}});
  }
  root["imports"] = std::move(imports);
  if (auto e = ends_json(s.ends)) root["ends"] = *e;
  if (!s.focal.empty()) {
    Json focal = Json::array();
    for (const SceneFocal& f : s.focal) {
      focal.push_back({{"motif", f.motif},
                       {"at", point(f.at)},
                       {"radius", number(f.radius)},
                       {"rotate", number(f.rotate)},
                       {"flip", f.flip}});
    }
    root["focal"] = std::move(focal);
  }
  const SymmetryOptions& sym = s.symmetry;
  if (sym.repeat != Repeat::none) {
    root["template"] = {{"kind", name_of(kRepeats, sym.repeat)},
                        {"group", name_of(kGroups, sym.group)}};
  } else if (s.panel) {
    root["template"] = {{"kind", "panel"}, {"curve", *s.panel}};
  } else if (s.border) {
    root["template"] = {{"kind", "border"}, {"margin", number(s.border->margin)}};
    if (s.border->width) root["template"]["width"] = number(*s.border->width);
    if (s.border->color) root["template"]["color"] = *s.border->color;
  }
  if (s.branches) {
    const SceneBranches& b = *s.branches;
    Json j;
    if (b.every) j["every"] = number(*b.every);
    if (!b.at.empty()) {
      j["at"] = Json::array();
      for (double f : b.at) j["at"].push_back(number(f));
    }
    if (b.length) j["length"] = number(*b.length);
    j["angle"] = number(b.angle);
    j["curl"] = number(b.curl);
    j["sides"] = name_of(kBranchSides, b.sides);
    if (b.width) j["width"] = number(*b.width);
    root["branches"] = std::move(j);
  }
  if (!s.regions.empty()) {
    Json regions = Json::array();
    for (const SceneRegion& g : s.regions) {
      Json j = Json::object();
      if (!g.id.empty()) j["id"] = g.id;
      if (!g.polygon.empty() || g.id.empty()) j["polygon"] = points(g.polygon);
      if (g.sample_distance) j["sample_distance"] = number(*g.sample_distance);
      if (g.min_radius || g.max_radius) {
        j["radius"] = Json::object();
        if (g.min_radius) j["radius"]["min"] = number(*g.min_radius);
        if (g.max_radius) j["radius"]["max"] = number(*g.max_radius);
      }
      if (g.style) j["style"] = *g.style;
      if (g.motifs) j["motifs"] = motif_list_json(*g.motifs);
      regions.push_back(std::move(j));
    }
    root["regions"] = std::move(regions);
  }
  if (sym.mirror != Mirror::none) {
    root["mirror"] = {{"axis", name_of(kMirrors, sym.mirror)}};
    if (sym.center) root["mirror"]["center"] = point(*sym.center);
  }
  const CutSettings& c = s.cut;
  root["cut"] = {{"mode", name_of(kCutModes, c.mode)},
                 {"target", name_of(kCutTargets, c.target)},
                 {"kerf", number(c.kerf)},
                 {"min_area", number(c.min_area)},
                 {"bridge", number(c.bridge)},
                 {"curve", c.curve},
                 {"frame", number(c.frame)},
                 {"mirror", c.mirror},
                 {"score_curve", c.score_curve},
                 {"engrave_detail", c.engrave_detail},
                 {"weed_box", c.weed_box}};
  if (c.min_feature) root["cut"]["min_feature"] = number(*c.min_feature);
  return root.dump(2) + "\n";
}

}  // namespace flourish
