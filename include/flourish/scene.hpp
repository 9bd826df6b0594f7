// The scene: everything a person decides about one ornament (SCENE.md, version 1), and its
// JSON form. Loading validates every key and value and throws InputError naming the file
// and the JSON pointer of the first problem; saving and loading back gives an equal scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flourish/curve.hpp"
#include "flourish/layout.hpp"
#include "flourish/look.hpp"

namespace flourish {

struct Canvas {
  double width = 800.0;
  double height = 800.0;
  CanvasUnit unit = CanvasUnit::px;
  double dpi = 96.0;
  std::optional<std::string> background{};  // absent: the style's, else white
  bool operator==(const Canvas&) const = default;
};

struct Outline {
  bool show = false;
  double width = 2.0;
  std::optional<std::string> color{};  // absent: the style's outline colour, else #ff8800
  bool operator==(const Outline&) const = default;
};

struct SceneCurve {
  std::vector<Vec2> points;
  double tension = 0.5;
  Parameterization parameterization = Parameterization::uniform;
  bool closed = false;
  CurveDisplay display = CurveDisplay::solid;
  double width = 3.0;
  std::optional<std::string> color{};  // absent: the style's curve colour, else black
  Outline outline;
  // A guide's curve as drawn (Bezier segments); when set, `points` holds their end points
  // and the curve follows the segments. Scene files cannot hold it: guides only.
  std::vector<Bezier> beziers{};
  bool operator==(const SceneCurve&) const = default;
  // Obstacle half-width: half the stroke plus the outline on each side when shown.
  double half_width() const { return width / 2.0 + (outline.show ? outline.width : 0.0); }
};

struct MotifEntry {
  std::string file;
  double min = 0.0;
  double max = 0.0;
  bool enabled = true;
  // The point that touches the curve, as fractions of the motif's box ([0.5, 1] is the
  // middle of its bottom edge); absent: the box's centre.
  std::optional<Vec2> anchor{};
  // The motif's up in its box (y down); absent: up the page, [0, -1].
  std::optional<Vec2> up{};
  bool operator==(const MotifEntry&) const = default;
};

// The motifs of the places a pattern brush has tiles of its own (EndMotifs), by file: the
// first and last sample of each open curve, its sharp corners. A name is a motif of the
// effective list (a style's, or motifs.list; a disabled one too): its file as written, its
// file name, or its name without ".svg"; empty: chosen by radius as any other.
struct SceneEnds {
  std::string first, last, corner;
  double corner_angle = 60.0;  // degrees, (0, 180]
  bool operator==(const SceneEnds&) const = default;
};

// A motif placed by hand: `motif` named as SceneEnds names one, its proxy's centre at `at`
// with `radius`, turned `rotate` degrees clockwise, mirrored with `flip`.
struct SceneFocal {
  std::string motif;
  Vec2 at{};
  double radius = 10.0;
  double rotate = 0.0;
  bool flip = false;
  bool operator==(const SceneFocal&) const = default;
};

// "template": {"kind": "border", "margin": M, "width": W, "color": C}: the ornament runs
// round the page on a rectangle M inside its edge, its corners the curve's corners
// (ends.corner shows a corner piece there; none named: the list's largest motif), drawn W wide
// (absent: the page's shorter side / 350, as a printed rule is) in C (absent: the style's).
struct SceneBorder {
  double margin = 0.0;
  std::optional<double> width{};
  std::optional<std::string> color{};
  bool operator==(const SceneBorder&) const = default;
};

// "branches" (thesis 7.3, "Multiple Curves"; gesture-based strokes): secondary curves that
// sprout from every structural curve, each leaving at `angle` degrees off the curve's
// direction towards its side, growing `length` units and curling `curl` degrees in all, ever
// tighter towards its tip (a tendril, an acanthus scroll), bending forward along the curve.
// They start every `every` units of arc length (the first half of that from the start) or
// at the fractions `at` of each curve's length; on the left, the right, both, or alternating
// sides. Each is a curve of its own, drawn like its parent at `width` (default 0.6 of the
// parent's), seeded like any curve. `length` absent: five of the largest radius.
enum class BranchSides { alternate, left, right, both };
struct SceneBranches {
  std::optional<double> every{};
  std::vector<double> at{};
  std::optional<double> length{};
  double angle = 40.0;
  double curl = 270.0;
  BranchSides sides = BranchSides::alternate;
  std::optional<double> width{};
  bool operator==(const SceneBranches&) const = default;
};

// "regions" (thesis 7.3, "Area Alterations"): a density region, inside `polygon` (even-odd)
// the ornament's own settings (DensityRegion): the sample distance, the radii, and the motifs,
// from a style (a built-in name or a path ending .json, its ranges mapped onto the region's
// radii as the scene's style is onto the scene's) or a list of its own (as motifs.list, as
// given). Anything left out is the scene's: a region with radii only shows the scene's motifs.
// A guide's settings may give `id` instead of the polygon: the outline is then the drawing's
// shape of that id in its regions layer (replacing any polygon given).
struct SceneRegion {
  std::vector<Vec2> polygon;
  std::string id{};
  std::optional<double> sample_distance{};
  std::optional<double> min_radius{}, max_radius{};
  std::optional<std::string> style{};
  std::optional<std::vector<MotifEntry>> motifs{};
  bool operator==(const SceneRegion&) const = default;
};

struct Import {
  std::string file;
  Vec2 at{};
  double scale = 1.0;
  double rotate = 0.0;  // degrees clockwise
  bool operator==(const Import&) const = default;
};

// What the cut output makes (SCENE.md "Cut settings"); lengths in millimetres whatever the
// canvas unit, because cutters think in millimetres.
enum class CutMode { pieces, lace, stencil };
enum class CutTarget { laser, vinyl };

struct CutSettings {
  CutMode mode = CutMode::pieces;
  CutTarget target = CutTarget::laser;
  double kerf = 0.0;                    // outlines offset outward by half of it, 0 to 2
  std::optional<double> min_feature{};  // 0 to 5; absent: 0.5 for a laser, 1 for vinyl
  double min_area = 0.25;               // mm², islands and holes smaller are dropped
  double bridge = 1.5;                  // bridges' width in lace and stencil, 0.2 to 10
  bool curve = true;                    // the structural curve cut as a band
  double frame = 0.0;                   // a frame this far inside the page's edge; 0: none
  bool mirror = false;                  // mirrored left to right (heat-transfer vinyl)
  bool score_curve = false;             // the curve's centre line on the SCORE layer
  bool engrave_detail = false;          // the elements' inner detail on the ENGRAVE layer
  bool weed_box = false;                // a rectangle round the design for weeding
  bool operator==(const CutSettings&) const = default;
  double feature() const { return min_feature.value_or(target == CutTarget::vinyl ? 1.0 : 0.5); }
};

struct Scene {
  std::uint64_t seed = 1;
  Canvas canvas;
  std::vector<SceneCurve> curves;
  std::vector<std::vector<Vec2>> no_draw;
  bool no_draw_active = true;
  SeedingOptions seeding;
  double min_radius = 5.0;
  double max_radius = 40.0;
  // Whether the radii were given (a scene file's "radius"). Not given, a canvas in physical
  // units takes radii in proportion to its size (size_default_radius). Not compared: the
  // same radii are the same scene.
  bool radius_given = false;
  Balance balance = Balance::none;
  bool orient = true;
  Fit fit = Fit::contain;
  std::string style = "floral";
  bool smart_ranges = true;
  // A style's motif ranges scaled onto [min_radius, max_radius] (style_ranges_for); false:
  // taken as the style gives them, in canvas units. A scene's own motifs.list is as given.
  bool scale_ranges = true;
  std::optional<std::vector<MotifEntry>> motifs;  // absent: the style's list
  SceneEnds ends;                                 // names given here replace the style's
  std::vector<SceneFocal> focal;                  // motifs placed by hand
  // "template" (band or plane, with its group) and "mirror": the symmetry the layout keeps.
  SymmetryOptions symmetry;
  // "template": {"kind": "panel", "curve": K}: the closed curve inside which all grows.
  std::optional<std::size_t> panel;
  std::optional<SceneBorder> border;  // "template": {"kind": "border", ...}
  std::optional<SceneBranches> branches;
  std::vector<SceneRegion> regions;  // density regions, the last listed on top
  Show show;
  std::optional<bool> invert{};  // absent: the style's, else false
  std::vector<Import> imports;
  CutSettings cut;

  bool operator==(const Scene&) const;
};

// The curves a scene lays out and draws: its own, then a border template's rectangle, then
// the branches that sprout from these.
std::vector<SceneCurve> drawn_curves(const Scene& scene);

struct SceneReadOptions {
  // The settings for a guide drawing, which brings the canvas, curves and no-draw regions:
  // a curve-seeded scene needs no curves here, and the work budgets wait for check_scene()
  // on the scene the guide completes.
  bool settings_only = false;
};

// Parses and validates scene JSON. `name` is the file name used in messages.
// Throws InputError (file `name`, a JSON pointer or "line L:C", a reason) on the first problem.
Scene parse_scene(std::string_view text, const std::string& name,
                  const SceneReadOptions& options = {});
// Reads and parses a file; a missing or unreadable file is an InputError too. Messages name
// the file as `path` is spelled.
Scene load_scene(const std::filesystem::path& path, const SceneReadOptions& options = {});

// The one validator of scenes, whether read from a file, completed by a guide or built in
// code: every value in its range (SCENE.md, limits.hpp), colours and names well formed,
// curves with length, curves for curve seeding, the work budgets. parse_scene, lay_out_scene
// and to_layout_input all call it; the first problem is given as a JSON pointer and a reason
// in the reader's words. Linear in the scene's size.
struct SceneCheck {
  // A guide's settings: no curves needed, the samples budget waits for the guide.
  bool settings_only = false;
  // How to add a curve, said when curve seeding has none.
  std::string no_curve_hint{};
};
std::optional<InputProblem> scene_problem(const Scene& scene, const SceneCheck& check = {});
// The same, thrown as InputError naming `name`.
void check_scene(const Scene& scene, const std::string& name, const std::string& no_curve_hint);
// Canonical JSON of a scene: every key written (motifs.list only when the scene has its own
// list), two-space indented, SCENE.md's key order, ending in a newline.
std::string scene_to_json(const Scene& scene);

// Whether `path` lies in `dir` or below it, both made absolute and normal first (symbolic
// links followed): the rule for every file a scene names (styles, imports).
bool is_within(const std::filesystem::path& path, const std::filesystem::path& dir);

// A file a scene names (a style file, a motif): an absolute path as it is; a relative one in
// `scene_dir`, then in the motif library (which a path may name by its folder: "motifs/floral/
// bud.svg" is floral/bud.svg there). It must lie in `allowed_dir` (default `scene_dir`)
// or the library. Throws InputError (`scene_name`, `where`) when it is missing or lies
// elsewhere; `what` names it in messages.
std::filesystem::path find_scene_file(const std::string& file,
                                      const std::filesystem::path& scene_dir,
                                      const std::string& scene_name, const std::string& where,
                                      const std::string& what,
                                      const std::filesystem::path& allowed_dir = {});

// The built-in default scene: an S-shaped flourish of 13 points across the 800 x 800
// canvas, radius 4 to 36, sample distance 10.
Scene default_scene();

// The folder of the built-in motif library (motifs/<style>/*.svg, motifs/styles/*.json):
// the one the program set with set_motif_library_dir, else default_motif_library_dir().
// The library reads no environment variable: the flourish command decides
// ($FLOURISH_MOTIFS, else the library installed beside it) and sets it. The folder need not
// exist. Safe from any thread.
std::filesystem::path motif_library_dir();
// Sets it for the whole process (a program does so once, at start-up).
void set_motif_library_dir(const std::filesystem::path& dir);
// The source tree's motifs/ when it exists (a build-tree program), else the install
// prefix's <prefix>/share/flourish/motifs.
std::filesystem::path default_motif_library_dir();
// Where a program installed with flourish finds the library installed beside it:
// <prefix>/share/flourish/motifs for <prefix>/bin/flourish, wherever the prefix now is.
std::filesystem::path motif_library_beside(const std::filesystem::path& program);

// A style (thesis 5.2.4, 6.4): a set of motifs with their radius ranges, colour inversion,
// curve and outline colour and a page colour. The built-in ones are
// motif_library_dir()/styles/<name>.json; docs/scene-reference.md, "Style files", has the format.
struct Style {
  std::string name;
  std::string description;
  bool invert = false;
  std::optional<std::string> curve_color{};
  std::optional<std::string> outline_color{};
  std::optional<std::string> background{};
  std::vector<MotifEntry> motifs;
  SceneEnds ends;  // a scene's own names replace these, one by one
  // The file it was read from: its motif files resolve against this file's folder, then
  // the motif library. Empty for a style made in code (the library only).
  std::filesystem::path file{};
  bool operator==(const Style&) const = default;
};

// Parses and validates a style file's JSON; throws InputError naming `name` and the pointer.
Style parse_style(std::string_view text, const std::string& name);
// Reads one (Style::file is set to `path`).
Style load_style(const std::filesystem::path& path);
// Its JSON, every key it has written.
std::string style_to_json(const Style& style);
// Where the built-in style `name` is (or would be): motif_library_dir()/styles/<name>.json.
std::filesystem::path builtin_style_file(std::string_view name);
// The built-in style names (the styles/*.json of the motif library), sorted.
std::vector<std::string> builtin_style_names();
// The built-in style `name`, loaded. Throws InputError(source, where, ...) when the library
// has no such style, naming the nearest (a likely typo) and every one it has: the same
// message for a scene's /style and the command's --style.
Style load_builtin_style(std::string_view name, const std::string& source,
                         const std::string& where);

// The style a scene names: a built-in name is motif_library_dir()/styles/<name>.json; a path
// ending .json resolves against `scene_dir`, then the motif library (find_scene_file). None
// when a built-in name has no file (effective_motifs then warns). Throws InputError for a style
// file that is missing (a path) or invalid; messages name the style file.
std::optional<Style> scene_style(const Scene& scene, const std::string& scene_name,
                                 const std::filesystem::path& scene_dir);

// For a scene whose radii were not given on a canvas in mm, in or pt: radii from 1/160 to
// 1/20 of the canvas's shorter side (5 to 40 on SCENE.md's 800 px canvas), not 5 to 40 mm.
void size_default_radius(Scene& scene);

// A style's motifs with their ranges mapped onto [min_radius, max_radius]: the style's own
// span (its least min to its greatest max) onto the scene's, by ratio (a motif spanning a
// doubling of the style's radii spans the same share of the scene's doublings: sizes grow
// and are seen multiplicatively, and a pure change of scale maps each range by that scale),
// or linearly when either span starts at 0. A style whose span is a point maps every range
// onto the whole of the scene's.
std::vector<MotifEntry> style_ranges_for(const std::vector<MotifEntry>& motifs, double min_radius,
                                         double max_radius);

// The effective motif list of a scene, in order: motifs.list when given; else `style`'s list
// (scaled onto the scene's radius range unless scale_ranges is off); else (no style file)
// one motif with no file covering [radius.min, radius.max], with a warning.
std::vector<MotifEntry> effective_motifs(const Scene& scene, const std::optional<Style>& style,
                                         Warnings& warnings);

// What a layout needs from a scene, its motif ranges from effective_motifs() (so that a
// proxy's motif indexes that list). `scene_dir` is where relative paths resolve.
// Throws InputError for what the scene library alone cannot do (imports and ink balance
// need their files drawn: lay_out_input in project.hpp does). Warnings (for example, no
// style file found) are appended to `warnings`.
LayoutInput to_layout_input(const Scene& scene, const std::string& scene_name,
                            const std::filesystem::path& scene_dir, Warnings& warnings);

// The layout output of SCENE.md as JSON text: one key per line at the top level, one array
// element (curve, polygon, proxy, warning) per line, numbers as they round-trip. Uses
// layout.warnings as the "warnings" list.
std::string layout_to_json(const Layout& layout, const LayoutInput& input);

// One scene laid out: what `flourish layout` computes.
struct SceneLayout {
  std::string name;  // the scene as messages name it
  Scene scene;
  // The effective motif list; Proxy::motif indexes it. The scene's (or its style's) first,
  // then the density regions' own, region by region (disabled in LayoutInput::motifs, enabled
  // in their region's ranges).
  std::vector<MotifEntry> motifs;
  std::optional<Style> style;  // the style it draws with (colours, inversion), if any
  // Where a motif's relative file resolves first (the scene's folder, or the style file's
  // when the list is a style's; then the motif library), the folder it must lie in (or the
  // library), and who named it, for messages: the scene and its entry's JSON pointer
  // ("/motifs/list/2", "/regions/0/motifs/1"), or the style file and "/motifs/2".
  struct MotifOrigin {
    std::filesystem::path dir;
    std::filesystem::path root;
    std::string source;
    std::string pointer;
    int region = -1;  // the density region whose own motif it is; -1: the scene's
  };
  std::vector<MotifOrigin> motif_origins;  // one per motif
  LayoutInput input;
  Layout layout;  // warnings: the scene's (style lookup) first, then the layout's
};

// Loads the scene file at `path` (the default scene when empty), resolves its motifs and lays
// it out. Throws InputError for every bad input; never prints.
SceneLayout lay_out_scene_file(const std::optional<std::filesystem::path>& path);
// What the scene library cannot compute itself, for lay_out_scene: flourish::lay_out_input
// (project.hpp) supplies it with librsvg.
struct SceneLayoutOptions {
  // The coverage of the scene's imports (and a guide's artwork). A scene with imports and
  // none given is an InputError.
  std::optional<CoverageMask> artwork{};
  // Draw with this style instead of the one the scene names (its own motifs.list too).
  std::optional<Style> style{};
  // For ink balance: MotifRange::ink of each motif of the effective list, given the result so
  // far (motifs, style, motif_origins). A scene balanced by ink without it is an InputError.
  std::function<std::vector<double>(const SceneLayout&)> ink{};
};

// Lays out a scene already in memory; relative paths resolve against `scene_dir`:
// prepare_scene, then lay_out_prepared.
SceneLayout lay_out_scene(Scene scene, const std::string& name,
                          const std::filesystem::path& scene_dir, SceneLayoutOptions options = {});
// All of lay_out_scene but the layout: the scene validated, its style and motif list
// resolved, the LayoutInput complete and accepted (check_layout_input finds nothing in it),
// so that laying it out cannot fail. `layout` is empty but for its warnings: what resolving
// said (a style not found).
SceneLayout prepare_scene(Scene scene, const std::string& name,
                          const std::filesystem::path& scene_dir, SceneLayoutOptions options = {});
// Lays a prepared scene out (into its `layout`, after the warnings resolving gave). Never
// throws but for memory.
void lay_out_prepared(SceneLayout& prepared);

// A few lines for people: proxies per side and curve, totals, proxies per motif.
std::string layout_summary(const SceneLayout& result);

}  // namespace flourish
