// Layout: proxies seeded along curves or scattered, balanced, and mapped to motifs
// (thesis 5.2.3, 5.2.5, 6.2). Pure computation on GLM values: no I/O, never throws on hard
// cases; what could not be placed or balanced is said in Layout::warnings. An input with a
// value outside limits.hpp is refused (InputError) before any work, so that no value given
// through the API can hang, assert or crash a layout.
// The same input (and seed) always gives a bit-identical layout.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flourish/curve.hpp"
#include "flourish/geometry.hpp"
#include "flourish/limits.hpp"
#include "flourish/occupancy.hpp"
#include "flourish/warning.hpp"

namespace flourish {

enum class SeedingMode { curve, scatter, blue_noise, fill };
// How a side is weighed: the sum of radii, of areas, or of the ink its elements cover
// (MotifRange::ink times radius squared, by the motif each radius maps to).
enum class Balance { none, radius, area, ink };
// "none", "radius", "area" or "ink", as the scene and the layout output spell them.
const char* balance_name(Balance by);

struct LayoutCurve {
  CurveShape shape;
  double half_width = 1.5;  // obstacle half-width: half the stroke plus any outline
  bool obstacle = true;     // false for hidden curves: seeded along, not an obstacle
};

struct SeedingOptions {
  SeedingMode mode = SeedingMode::curve;
  double sample_distance = 10.0;  // [1, 100]
  bool interpolate = false;
  std::array<int, 2> group_sizes{1, 1};  // [left, right], 0..100, not both 0
  // Every sample seeds both sides (group_sizes is then not used): the two sides grow from
  // the same samples and look alike, where alternating runs may lock into a different
  // pattern on each (a scene file's "group_sizes": "both").
  bool both_sides = false;
  bool swap_sides = false;  // exchange left and right (with both_sides: the right listed first)
  bool hug_curve = true;    // shrink toward the curve (true) or in place
  double gap = 0.0;         // space kept between a proxy and anything else, >= 0
  // Open curves taper: within this arc length of either end the largest radius a proxy may
  // grow to rises from min_radius (at the end) to max_radius, in proportion; 0: no taper.
  double taper = 0.0;
  // Seeds for scatter/blue_noise; an upper bound for fill. None given: 50 seeds for
  // scatter and blue_noise, and a fill fills the canvas (count()).
  std::optional<int> scatter_count;
  int candidates = 12;  // best-candidate count for blue_noise

  // scatter_count, or its default for the mode.
  int count() const;
};

struct MotifRange {
  double min = 0.0;
  double max = 0.0;
  bool enabled = true;
  // For ink balance: the ink area of this motif's element on a proxy of radius r is
  // ink * r * r (its coverage at the size it is drawn). 0 for a motif that draws nothing.
  double ink = 0.0;
};

// Motifs for the places a pattern brush has tiles of its own: the first and the last sample
// of each open curve, and the samples where a curve turns sharply. Each is an index into
// LayoutInput::motifs (a disabled one too: it is drawn, never chosen by radius); none: the
// element there is chosen by its radius as any other.
struct EndMotifs {
  std::optional<std::size_t> first, last, corner;
  // A sample is a corner where the curve turns by more than this (degrees, in (0, 180])
  // between the feet on either side of it, within one sample distance; its proxies grow on
  // both sides (each side the group sizes use) and show `corner`.
  double corner_angle = 60.0;

  bool any() const { return first || last || corner; }
};

// What a proxy is: one of the run, at a place EndMotifs names, a focal element, or the image
// of one of these under the layout's symmetry (Layout::symmetry).
enum class Place : std::uint8_t { run, first, last, corner, focal, image };

// Repeats and symmetries (thesis 7.3 and chapter 3's contexts, past them). Every proxy the
// layout grows is placed together with its images under the symmetry, which are obstacles to
// what grows after it and are proxies of their own in the result, each showing its original's
// motif mirrored or turned as the map says: the ornament is symmetric by construction, and no
// element meets another's image.
//
// `band`: the pattern repeats along x, the canvas's width its period, so that tiles laid side
// by side join without a seam (the left and right edges are open: what grows near one sees
// the images from the other). `plane`: along both axes, a wallpaper tile. `group` is the
// frieze group of a band (p1, p11g, p1m1, p2, p2mg, p11m, p2mm: mirrors and half turns about
// the band's middle line) or the wallpaper group of a plane (p1, p2, pm, pg, cm, pmm, pmg,
// pgg, cmm, in the International Tables' standard setting on the canvas's rectangle).
enum class Repeat : std::uint8_t { none, band, plane };
enum class SymmetryGroup : std::uint8_t {
  p1,
  p2,
  pm,
  pg,
  cm,
  pmm,
  pmg,
  pgg,
  cmm,  // wallpaper (p1 and p2 are frieze groups too)
  p11g,
  p1m1,
  p11m,
  p2mg,
  p2mm  // frieze
};
// Bilateral symmetry without repeat: one half the mirror image of the other about a vertical
// or a horizontal axis, or both (four quarters).
enum class Mirror : std::uint8_t { none, vertical, horizontal, both };

struct SymmetryOptions {
  Repeat repeat = Repeat::none;
  SymmetryGroup group = SymmetryGroup::p1;
  Mirror mirror = Mirror::none;  // only with Repeat::none
  std::optional<Vec2> center;    // where the mirror axes cross; none: the canvas's centre

  bool operator==(const SymmetryOptions&) const = default;
  bool any() const { return repeat != Repeat::none || mirror != Mirror::none; }
};
// The group's name as scenes write it ("p2mg"), and the group a name stands for.
const char* symmetry_group_name(SymmetryGroup group);
std::optional<SymmetryGroup> symmetry_group_named(std::string_view name);
// Whether `group` is one a band (a frieze group) or a plane (a wallpaper group) may take.
bool is_frieze_group(SymmetryGroup group);
bool is_wallpaper_group(SymmetryGroup group);

// A motif placed by hand (thesis 7.3): drawn where it is, at its size and turn, and an
// obstacle to everything the layout grows.
struct FocalElement {
  Vec2 center{};
  double radius = 1.0;    // its proxy's, > 0
  std::size_t motif = 0;  // an index into LayoutInput::motifs
  double angle = 0.0;     // degrees clockwise, as Proxy::angle
  bool flip = false;
};

// A density region (thesis 7.3, "Area Alterations"): an even-odd polygon inside which the
// ornament takes settings of its own. A proxy belongs to the region its foot lies in (its
// centre when it has no foot: scattered, filled); where regions overlap, the one listed
// last. Along a curve, a sample in a region is followed by the next at the region's sample
// distance; a proxy grows between the region's radii and is given a motif by the region's
// ranges. A setting left out is the input's.
struct DensityRegion {
  std::vector<Vec2> polygon;  // 3 or more points, even-odd
  std::optional<double> sample_distance;
  std::optional<double> min_radius, max_radius;
  // The region's own motif ranges, one per LayoutInput::motifs (the motifs it does not use
  // disabled), tiled onto its radii by smart ranges as the input's are. Empty: the input's
  // motifs and ranges, smart ranges stretching the first and last over the region's radii.
  std::vector<MotifRange> motifs;
};

struct LayoutInput {
  double width = 800.0;
  double height = 800.0;
  std::vector<LayoutCurve> curves;
  std::vector<std::vector<Vec2>> no_draw;  // even-odd polygons
  bool no_draw_active = true;
  std::optional<CoverageMask> raster;  // imported artwork's coverage, if any
  SeedingOptions seeding;
  double min_radius = 5.0;
  double max_radius = 40.0;
  Balance balance = Balance::none;
  bool orient = true;
  bool smart_ranges = true;
  std::vector<MotifRange> motifs;
  EndMotifs ends;
  std::vector<FocalElement> focal;  // first in Layout::proxies, side none, Place::focal
  // A panel (thesis 7.3, "Constrain to Region"): the index of a closed curve whose inside is
  // the only place the ornament grows, instead of the whole canvas (a heart, a shield, a
  // label). Its outside is an obstacle as the canvas edge is; the curve is drawn as any other.
  std::optional<std::size_t> panel;
  SymmetryOptions symmetry;
  std::vector<DensityRegion> regions;
  std::uint64_t seed = 1;
};

struct Proxy {
  Vec2 center{};
  double radius = 0.0;
  Side side = Side::none;
  int curve = -1;                    // index of the curve it grew from; -1 when scattered
  std::optional<Vec2> foot;          // curve point it grew from (along-curve only)
  bool tangent = false;              // touches its curve at `foot` (false when shrunk in place)
  std::optional<std::size_t> motif;  // index into LayoutInput::motifs, or none
  double angle = 0.0;                // degrees clockwise, 0 = motif upright
  bool flip = false;                 // mirrored about the motif's vertical axis before rotation
  Place place = Place::run;          // where on its curve (EndMotifs)
  int region = -1;                   // index into LayoutInput::regions; -1 when in none
};

struct Totals {
  Balance by = Balance::none;
  double left = 0.0;
  double right = 0.0;
  double before_left = 0.0;
  double before_right = 0.0;
  bool balanced = false;  // the totals are equal after balancing
};

struct Layout {
  // What grew (focal elements first), then the images of those under `symmetry` (Place::image)
  // whose elements may show on the canvas (within half their radius of it). With a repeat, a
  // proxy whose element cannot show there is left out, its images given (a curve drawn past
  // the canvas's edge grows at its image on the canvas).
  std::vector<Proxy> proxies;
  std::vector<SampledCurve> sampled;  // per curve: samples (with sides), obstacle polyline
  // The symmetry's maps, the identity left out, whose image of the canvas comes within a
  // curve's stroke of it: each curve is drawn under each of them too. Empty without one.
  std::vector<Isometry> symmetry;
  Totals totals;
  Warnings warnings;
};

// A value of a LayoutInput outside its range: the JSON pointer of the scene key it comes from
// (SCENE.md: /seeding/sample_distance, /curves/2/points, /motifs/list/0/min) and why, in the
// words the scene reader uses ("expected a number from 1 to 100, got 0").
struct InputProblem {
  std::string pointer;
  std::string reason;
};
// The first value of `input` outside limits.hpp (ranges, counts, coordinates, curves with no
// length, the work budgets), or none. Linear in the input's size.
std::optional<InputProblem> check_layout_input(const LayoutInput& input);
// `value` against `range` at `pointer`: none, or "expected <range>, got <value>" (the one
// wording of a range problem, for the scene's own checks too).
std::optional<InputProblem> range_problem(const Range& range, double value,
                                          const std::string& pointer);

// Runs the whole pipeline: grid, seeding, balancing, mapping, element transforms.
// Throws InputError (file "layout input", the problem's pointer and reason) when
// check_layout_input finds a problem; otherwise never throws but for memory. Safe to call
// from several threads at once: each thread keeps its own working grid between calls (freed
// when the thread ends); the result owns all its memory. Layouter keeps the rest too.
Layout layout(const LayoutInput& input);

// Lays out one input after another, keeping its working memory (samples, polylines, the
// grid, proxies) from run to run, so that an editor laying out on every change stops
// allocating once warm. Each run gives what layout(input) gives, bit for bit.
class Layouter {
 public:
  Layouter();
  // The layout of `input`, valid until the next run (or until this Layouter goes). Throws
  // InputError as layout() does.
  const Layout& run(const LayoutInput& input);

 private:
  Layout layout_;
  OccupancyGrid grid_;
};

// The stages, for tests and front ends that need them apart.

// Builds the grid of everything but proxies: curves that are obstacles, active no-draw
// polygons, the raster mask and the canvas edge.
OccupancyGrid make_grid(const LayoutInput& input, const std::vector<SampledCurve>& sampled);
// The same into `grid`, reusing its memory.
void make_grid(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
               OccupancyGrid& grid);
// Samples every curve and assigns sides by the group sizes.
std::vector<SampledCurve> sample_curves(const LayoutInput& input);
// The same into `out`, reusing its memory.
void sample_curves(const LayoutInput& input, std::vector<SampledCurve>& out);

// Seeds along every curve in order, all sharing `grid` (proxies are added to it; `grid` is
// make_grid's). A closed curve's first samples, within two of the largest proxies of its
// start, grow again once the loop is closed (the grid made anew without them), so that
// none is larger at the seam than the loop's end lets it be.
std::vector<Proxy> seed_along_curves(const LayoutInput& input,
                                     const std::vector<SampledCurve>& sampled, OccupancyGrid& grid);
// The same into `out` (emptied first), reusing its memory.
void seed_along_curves(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                       OccupancyGrid& grid, std::vector<Proxy>& out);
// Seeds without the curve (scatter, blue_noise or fill), sharing `grid` as above.
std::vector<Proxy> scatter(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                           OccupancyGrid& grid, Warnings& warnings);

// Balances left against right in place (thesis 5.2.5). Returns the totals. For ink, `ranges`
// are the effective motif ranges (effective_ranges) with their ink: a proxy weighs what the
// motif its radius maps to covers, so a shrinking proxy may change motif and weight; the
// heavier side shrinks in turn as for area, and the last proxy takes a radius that makes the
// totals equal where one exists.
Totals balance_proxies(std::vector<Proxy>& proxies, Balance by, double min_radius, double gap,
                       const std::vector<LayoutCurve>& curves, Warnings& warnings,
                       const std::vector<MotifRange>& ranges = {});

// The effective ranges after smart ranges (thesis 6.2), one per motif, in list order.
std::vector<MotifRange> effective_ranges(const std::vector<MotifRange>& motifs, bool smart_ranges,
                                         double min_radius, double max_radius);
// The one radius-to-motif rule (thesis 6.2): the first enabled range of `ranges` (effective
// ranges) that holds radius r, or none. Mapping and ink balancing both ask it.
std::optional<std::size_t> motif_for_radius(const std::vector<MotifRange>& ranges, double r);
// Sets Proxy::motif for every proxy: the one `ends` names for its place, else by its radius;
// counts the unmapped in a warning.
void map_motifs(std::vector<Proxy>& proxies, const std::vector<MotifRange>& motifs,
                bool smart_ranges, double min_radius, double max_radius, Warnings& warnings,
                const EndMotifs& ends = {});

}  // namespace flourish
