// The ranges of every value a layout takes (SCENE.md's, and the hard limits of
// docs/scene-reference.md that keep any input from hanging a layout or exhausting memory), written
// once: the scene validator and the core's own input check both test against these, with the same
// words. Also the one number formatter of flourish's messages and outputs.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace flourish {

// A closed or half-open interval of numbers. `note` explains a bound that is not a constant,
// e.g. " (the canvas diagonal)".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo itself is excluded
  bool whole = false;    // whole numbers only
  std::string note{};

  // Whether `v` is a number in the interval (NaN never is).
  bool holds(double v) const {
    if (!(v >= lo && v <= hi)) return false;
    if (lo_open && v == lo) return false;
    return !whole || v == std::floor(v);
  }
};

// "a number from 1 to 100", "a whole number ≥ 0", "a number > 0, at most 100000".
std::string expectation(const Range& range);

// The shortest text that reads back as `value`, in fixed notation where people expect it
// ("5", "0.1", "1000000", "1131.3708498984761"; "1e-07" for tiny magnitudes). Independent of
// the locale.
std::string format_number(double value);
// The same rounded to `significant` digits first, for people ("1234.57", "0.333", "1000000").
std::string format_number(double value, int significant);
// With exactly `decimals` digits after the point ("812.5" at 1), for totals in summaries.
std::string format_fixed(double value, int decimals);

// Hard limits. A scene file holds at most kMaxSceneBytes; every coordinate lies within
// kMaxCoordinate of the origin; the curves' control polygons together are at most
// kMaxCurveLength long (the obstacle polyline has a vertex per canvas unit) and give at most
// kMaxSamples samples at the scene's sample distance; blue-noise seeding tries at most
// kMaxCandidateTrials candidates in all (scatter_count x candidates).
inline constexpr std::size_t kMaxSceneBytes = 64u << 20;
inline constexpr double kMaxCanvasSize = 100000.0;
inline constexpr double kMaxCoordinate = 1000000.0;
inline constexpr double kMaxCurveLength = 1000000.0;
inline constexpr double kMaxStrokeWidth = 1000.0;
inline constexpr std::size_t kMaxCurvePoints = 10000;
inline constexpr std::size_t kMaxCurves = 1000;
inline constexpr std::size_t kMaxPolygons = 1000;
inline constexpr std::size_t kMaxPolygonPoints = 10000;
inline constexpr std::size_t kMaxImports = 1000;
inline constexpr std::size_t kMaxMotifs = 1000;
inline constexpr double kMaxSamples = 100000.0;
inline constexpr double kMaxCandidateTrials = 20000000.0;
// The no-draw regions' index in the layout's grid: at most this many entries (each edge in the
// rows it spans, each region in the cells it holds; about 4 bytes each).
inline constexpr double kMaxPolygonWork = 30000000.0;
// The artwork raster a layout takes: at most this many cells.
inline constexpr double kMaxRasterCells = 400000000.0;

// SCENE.md's ranges.
namespace limits {
inline const Range kCanvasSide{.lo = 0, .hi = kMaxCanvasSize, .lo_open = true};
// Cut settings, in millimetres (SCENE.md "Cut settings").
inline const Range kKerf{.lo = 0, .hi = 2};
inline const Range kMinFeature{.lo = 0, .hi = 5};
inline const Range kMinArea{.lo = 0, .hi = 1000000};
inline const Range kBridge{.lo = 0.2, .hi = 10};
inline const Range kFrame{.lo = 0, .hi = 10000};
inline const Range kDpi{.lo = 0, .hi = 100000, .lo_open = true};
inline const Range kCoordinate{.lo = -kMaxCoordinate, .hi = kMaxCoordinate};
inline const Range kTension{.lo = 0, .hi = 1};
inline const Range kStroke{.lo = 0, .hi = kMaxStrokeWidth};
inline const Range kSampleDistance{.lo = 1, .hi = 100};
// focal[]: motifs placed by hand.
inline constexpr std::size_t kMaxFocal = 1000;
// ends.corner_angle: degrees a curve turns at a corner.
inline const Range kCornerAngle{.lo = 0, .hi = 180, .lo_open = true};
// seeding.taper: an arc length, at most all the curves' length.
inline const Range kTaper{.lo = 0, .hi = kMaxCurveLength};
inline const Range kGroupSize{.lo = 0, .hi = 100, .whole = true};
inline const Range kScatterCount{.lo = 1, .hi = 1000000, .whole = true};
inline const Range kCandidates{.lo = 1, .hi = 1000, .whole = true};
inline const Range kMotifRadius{.lo = 0, .hi = kMaxCoordinate};
inline const Range kFraction{.lo = 0, .hi = 1};
inline const Range kDirection{.lo = -1e6, .hi = 1e6};
inline const Range kImportScale{.lo = 0, .hi = 1000, .lo_open = true};
inline const Range kRotation{.lo = -360, .hi = 360};
// Radii and the gap reach at most the canvas diagonal.
Range up_to_diagonal(double width, double height, double lo, bool lo_open);
}  // namespace limits

}  // namespace flourish
