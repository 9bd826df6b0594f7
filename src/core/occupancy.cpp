// Occupancy grid: analytic obstacles in a uniform bucket index, plus a raster layer.
//
// Strokes and polygon outlines are stored as runs of up to kRunLength segments, each run
// bounded by a capsule around its chord: a query tests the capsule first and the segments
// only when the capsule could hold the answer. Every obstacle is registered in each bucket
// its bounding box meets, so after searching the buckets within distance d of a point, any
// obstacle not yet seen is at least d away: the search grows ring by ring and stops as
// soon as that bound reaches the best answer (or the caller's limit).
//
// Polygons are even-odd. Each bucket stores which polygons hold its centre; a point's
// parity is the centre's, flipped by each polygon edge in the bucket that crosses the
// segment from the centre to the point.
//
// The raster layer keeps, on the lattice of half-cell points, the exact distance to the
// union of taken cells (a lattice point's nearest point on a lattice-aligned square is a
// lattice point, so a Euclidean distance transform over lattice points is exact there).
// A query subtracts its distance to the nearest lattice point: a lower bound, at most
// sqrt(2)/2 cells below the truth.
#include "flourish/occupancy.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <iterator>
#include <limits>
#include <optional>
#include <tuple>

#include "distance.hpp"
#include "flourish/error.hpp"
#include "flourish/limits.hpp"
#include "grid.hpp"

namespace flourish {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kRunLength = 16;
constexpr std::size_t kMaxBuckets = static_cast<std::size_t>(detail::kMaxGridBuckets);

using detail::segment_distance;

double orient(Vec2 a, Vec2 b, Vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether segment c-p crosses segment a-b, with half-open rules on both so that parity
// stays consistent where the path passes through a vertex.
bool crosses(Vec2 c, Vec2 p, Vec2 a, Vec2 b) {
  if ((orient(c, p, a) > 0.0) == (orient(c, p, b) > 0.0)) return false;
  return (orient(a, b, c) > 0.0) != (orient(a, b, p) > 0.0);
}

// Squared Euclidean distance transform of one line (Felzenszwalb & Huttenlocher).
void edt_1d(const float* f, float* d, int n, std::vector<int>& v, std::vector<float>& z) {
  v.resize(static_cast<std::size_t>(n));
  z.resize(static_cast<std::size_t>(n) + 1);
  int k = 0;
  const float big = std::numeric_limits<float>::max();
  int first = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] < big) {
      first = q;
      break;
    }
  }
  if (first < 0) {
    for (int q = 0; q < n; ++q) d[q] = big;
    return;
  }
  v[0] = first;
  z[0] = -big;
  z[1] = big;
  for (int q = first + 1; q < n; ++q) {
    if (!(f[q] < big)) continue;
    float s;
    for (;;) {
      const int r = v[static_cast<std::size_t>(k)];
      s = ((f[q] + static_cast<float>(q) * q) - (f[r] + static_cast<float>(r) * r)) /
          (2.0f * static_cast<float>(q - r));
      if (s <= z[static_cast<std::size_t>(k)] && k > 0) {
        --k;
      } else {
        break;
      }
    }
    if (s <= z[static_cast<std::size_t>(k)]) {  // k == 0 and the new parabola wins everywhere
      v[0] = q;
      z[0] = -big;
      z[1] = big;
      continue;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
    z[static_cast<std::size_t>(k) + 1] = big;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(k) + 1] < static_cast<float>(q)) ++k;
    const int r = v[static_cast<std::size_t>(k)];
    d[q] = static_cast<float>(q - r) * static_cast<float>(q - r) + f[r];
  }
}

// Growth bounds: the disc of radius r + k about a + n r (unit n) is clear of a point q for
// every r up to the returned value (|a - q|^2 - k^2 >= 2 r (k - (a - q).n)), negative if not
// even r = 0 is, infinite if no r ever reaches it.
// Within rounding of touching is touching.
double touch_slack(double k) { return 1e-10 * (1.0 + k); }

double point_growth(Vec2 a, Vec2 n, Vec2 q, double k) {
  const Vec2 d = a - q;
  if (glm::length(d) < k - touch_slack(k)) return -1.0;
  const double room = std::max(0.0, glm::dot(d, d) - k * k);
  const double closing = k - glm::dot(d, n);
  // Not approaching (q stays on or outside every disc, as the curve's own foot does).
  if (closing <= touch_slack(k)) return kInf;
  return room / (2.0 * closing);
}

// The same for segment p0-p1 inflated by k: first contact is at an end, or tangent to the
// segment's line at an inner point.
double segment_growth(Vec2 a, Vec2 n, Vec2 p0, Vec2 p1, double k) {
  if (segment_distance(a, p0, p1) < k - touch_slack(k)) return -1.0;
  double best = std::min(point_growth(a, n, p0, k), point_growth(a, n, p1, k));
  const Vec2 e = p1 - p0;
  const double len = glm::length(e);
  if (len == 0.0) return best;
  Vec2 m{-e.y / len, e.x / len};  // unit normal, turned toward a
  double side = glm::dot(m, a - p0);
  if (std::abs(side) <= touch_slack(k) && k <= touch_slack(k)) {
    // a lies on the segment's line and the segment is not inflated: the disc about a + n r
    // of radius r covers the line from a toward the side n leans to, at once, unless n is
    // square to the line.
    const double lean = glm::dot(e, n) / len;
    if (std::abs(lean) <= 1e-6) return best;  // grazing: overlap at most r * 1e-12
    const double t = glm::dot(a - p0, e) / (len * len);
    const double slack = 1e-12;
    const bool enters =
        lean > 0.0 ? (t >= -slack && t < 1.0 - slack) : (t > slack && t <= 1.0 + slack);
    return enters ? 0.0 : best;
  }
  if (side < 0.0) {
    m = -m;
    side = -side;
  }
  const double closing = 1.0 - glm::dot(m, n);
  const double room = side - k;
  // Parallel (or moving away): the line is never reached; within rounding of touching at
  // r = 0 (the disc growing along the segment's own normal) counts as parallel too.
  if (closing <= 1e-12 || room < 0.0) return best;
  const double r = room / closing;
  if (r >= best) return best;
  const Vec2 touch = a + n * r - m * (r + k);
  const double t = glm::dot(touch - p0, e) / (len * len);
  return (t >= 0.0 && t <= 1.0) ? r : best;
}

}  // namespace

struct OccupancyGrid::Impl {
  struct Run {
    Vec2 a{}, b{};       // chord from the first to the last vertex
    double bound = 0.0;  // every point of the run's shape is within `bound` of the chord
    double half_width = 0.0;
    std::uint32_t first = 0, last = 0;  // vertex range in `points`
    std::int32_t polygon = -1;          // -1 for strokes
  };
  struct Circle {
    Vec2 c{};
    double r = 0.0;
  };
  struct Raster {
    int lw = 0, lh = 0;  // lattice size: 2w+1 by 2h+1
    double step = 0.5;   // lattice spacing in canvas units
    Vec2 origin{};
    std::vector<float> dist;  // canvas units; +inf where nothing is taken
  };

  // Inside, everything is held shifted by `shift` (the margin beyond the open edges), so that
  // the buckets start at 0: the canvas is [shift, shift + size] there.
  double width = 0.0, height = 0.0, bucket = 1.0;
  Vec2 shift{};
  bool open_x = false, open_y = false;
  int nx = 1, ny = 1;
  std::vector<Vec2> points;
  std::vector<Run> runs;
  std::vector<Circle> circles;
  std::vector<std::vector<std::uint32_t>> buckets;  // (index << 1) | is_circle
  // Polygon parity: each bucket's reference point (its centre, nudged off any polygon edge)
  // and the polygons that hold it.
  std::vector<std::vector<Vec2>> polygons;
  std::vector<Vec2> reference;
  std::vector<std::uint8_t> nudged;
  std::vector<std::vector<std::uint32_t>> centre_inside;
  std::size_t polygon_count = 0;
  std::optional<Raster> raster;

  Impl(double w, double h, double bucket_size) { reset(w, h, bucket_size, {}); }

  void reset(double w, double h, double bucket_size, OpenEdges open) {
    if (!(w > 0.0 && h > 0.0 && bucket_size > 0.0 && std::isfinite(w) && std::isfinite(h) &&
          std::isfinite(bucket_size) && w <= 1e7 && h <= 1e7)) {
      throw InputError("occupancy grid", "",
                       "expected a width and height above 0 and at most 10000000, and a bucket "
                       "size above 0");
    }
    if (!(open.margin >= 0.0 && open.margin <= 1e7)) {
      throw InputError("occupancy grid", "open edges", "expected a margin from 0 to 10000000");
    }
    width = w;
    height = h;
    open_x = open.x;
    open_y = open.y;
    shift = Vec2{open.x ? open.margin : 0.0, open.y ? open.margin : 0.0};
    const double gw = w + 2.0 * shift.x, gh = h + 2.0 * shift.y;
    bucket = bucket_size;
    while ((std::ceil(gw / bucket) * std::ceil(gh / bucket)) > static_cast<double>(kMaxBuckets)) {
      bucket *= 2.0;
    }
    nx = std::max(1, static_cast<int>(std::ceil(gw / bucket)));
    ny = std::max(1, static_cast<int>(std::ceil(gh / bucket)));
    // Emptied lists keep their capacity.
    buckets.resize(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
    for (auto& list : buckets) list.clear();
    points.clear();
    runs.clear();
    circles.clear();
    polygons.clear();
    reference.clear();
    nudged.clear();
    centre_inside.clear();
    polygon_count = 0;
    raster.reset();
  }

  // `pts` in the grid's coordinates: the same span when nothing is shifted, else a copy
  // (valid until the next call in this thread).
  std::span<const Vec2> shifted(std::span<const Vec2> pts) const {
    if (shift == Vec2{0.0, 0.0}) return pts;
    thread_local std::vector<Vec2> copy;
    copy.assign(pts.begin(), pts.end());
    for (Vec2& v : copy) v += shift;
    return copy;
  }

  int bucket_x(double x) const { return clamped_index(std::floor(x / bucket), nx); }
  int bucket_y(double y) const { return clamped_index(std::floor(y / bucket), ny); }
  // An index in [0, n) for any double, NaN and infinities too (0 for NaN), never casting one
  // that an int cannot hold.
  static int clamped_index(double v, int n) {
    if (!(v >= 0.0)) return 0;
    return v < static_cast<double>(n - 1) ? static_cast<int>(v) : n - 1;
  }

  // Registers `entry` in every bucket meeting the box, unless the box misses the canvas.
  void insert(Vec2 lo, Vec2 hi, std::uint32_t entry) {
    // Against the buckets' extent, not the canvas: the last row and column reach past it,
    // and their reference points may lie in that strip.
    if (hi.x < 0.0 || hi.y < 0.0 || lo.x > nx * bucket || lo.y > ny * bucket) return;
    const int x0 = bucket_x(lo.x), x1 = bucket_x(hi.x);
    const int y0 = bucket_y(lo.y), y1 = bucket_y(hi.y);
    for (int j = y0; j <= y1; ++j) {
      for (int i = x0; i <= x1; ++i) {
        buckets[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                static_cast<std::size_t>(i)]
            .push_back(entry);
      }
    }
  }

  // Calls visit(i, j) for the buckets that segment a-b inflated by `pad` may meet: those of
  // boxes around points at most half a bucket apart, so a long edge costs only where it
  // passes. A bucket may be visited more than once.
  template <class Visit>
  void for_each_bucket_along(Vec2 a, Vec2 b, double pad, Visit&& visit) const {
    // Only the part of the segment within reach of the buckets matters: clipped to them
    // first (Liang-Barsky), so that a segment far longer than the grid costs what its part
    // over the grid costs, and no step count can overflow.
    const double reach0 = pad + 0.25 * bucket;
    const Vec2 box_lo{-reach0, -reach0}, box_hi{nx * bucket + reach0, ny * bucket + reach0};
    double t0 = 0.0, t1 = 1.0;
    const Vec2 d = b - a;
    for (int axis = 0; axis < 2; ++axis) {
      const double p0 = axis == 0 ? a.x : a.y, dp = axis == 0 ? d.x : d.y;
      const double lo = axis == 0 ? box_lo.x : box_lo.y, hi = axis == 0 ? box_hi.x : box_hi.y;
      if (dp == 0.0) {
        if (p0 < lo || p0 > hi) return;
        continue;
      }
      double ta = (lo - p0) / dp, tb = (hi - p0) / dp;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (!(t0 <= t1)) return;
    }
    const Vec2 start = a + d * t0, end = a + d * t1;
    a = start;
    b = end;
    const double len = glm::length(b - a);
    const auto steps = static_cast<std::size_t>(std::min(1e9, std::ceil(len / (0.5 * bucket))));
    const double reach = pad + 0.25 * bucket;
    for (std::size_t k = 0; k <= steps; ++k) {
      const Vec2 q =
          steps == 0 ? a : a + (b - a) * (static_cast<double>(k) / static_cast<double>(steps));
      const Vec2 lo = q - reach, hi = q + reach;
      if (hi.x < 0.0 || hi.y < 0.0 || lo.x > nx * bucket || lo.y > ny * bucket) continue;
      for (int j = bucket_y(lo.y); j <= bucket_y(hi.y); ++j) {
        for (int i = bucket_x(lo.x); i <= bucket_x(hi.x); ++i) visit(i, j);
      }
    }
  }

  void insert_along(Vec2 a, Vec2 b, double pad, std::uint32_t entry) {
    for_each_bucket_along(a, b, pad, [&](int i, int j) {
      auto& list = buckets[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                           static_cast<std::size_t>(i)];
      if (list.empty() || list.back() != entry) list.push_back(entry);
    });
  }

  // Runs of up to `run_length` segments; a run is listed in a bucket when any of its
  // segments (inflated by the half-width) may meet it.
  void add_runs(std::span<const Vec2> pts, double half_width, std::int32_t polygon,
                std::size_t run_length) {
    if (pts.size() < 2) return;
    const auto base = static_cast<std::uint32_t>(points.size());
    points.insert(points.end(), pts.begin(), pts.end());
    const std::size_t segs = pts.size() - 1;
    for (std::size_t s = 0; s < segs; s += run_length) {
      Run run;
      run.first = base + static_cast<std::uint32_t>(s);
      run.last = base + static_cast<std::uint32_t>(std::min(segs, s + run_length));
      run.a = points[run.first];
      run.b = points[run.last];
      run.half_width = half_width;
      run.polygon = polygon;
      double dev = 0.0;
      Vec2 lo = run.a, hi = run.a;
      for (std::uint32_t i = run.first; i <= run.last; ++i) {
        dev = std::max(dev, segment_distance(points[i], run.a, run.b));
        lo = glm::min(lo, points[i]);
        hi = glm::max(hi, points[i]);
      }
      run.bound = dev + half_width;
      const auto id = static_cast<std::uint32_t>(runs.size());
      runs.push_back(run);
      const Vec2 extent = hi - lo + 2.0 * half_width;
      if (extent.x <= 2.0 * bucket && extent.y <= 2.0 * bucket) {
        insert(lo - half_width, hi + half_width, id << 1);  // small: its box is as good
      } else {
        for (std::uint32_t i = run.first; i < run.last; ++i) {
          insert_along(points[i], points[i + 1], half_width, id << 1);
        }
      }
    }
  }

  double run_distance(const Run& run, Vec2 p) const {
    double d = kInf;
    for (std::uint32_t i = run.first; i < run.last; ++i) {
      d = std::min(d, segment_distance(p, points[i], points[i + 1]));
    }
    return d - run.half_width;
  }

  double canvas_clearance(Vec2 p) const {
    const Vec2 q = p - shift;  // canvas coordinates
    double inside = kInf, dx = 0.0, dy = 0.0;
    if (!open_x) {
      inside = std::min(q.x, width - q.x);
      dx = std::max(-q.x, q.x - width);
    }
    if (!open_y) {
      inside = std::min({inside, q.y, height - q.y});
      dy = std::max(-q.y, q.y - height);
    }
    if (dx <= 0.0 && dy <= 0.0) return inside;
    return -std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
  }

  double raster_clearance(Vec2 p) const {
    const Raster& r = *raster;
    // Outside the mask, measure from the nearest point v of its box: every taken point q is
    // in the box, so |p - q|^2 >= |p - v|^2 + |v - q|^2 (v is p's projection on a convex set).
    const Vec2 top = r.origin + Vec2{r.lw - 1, r.lh - 1} * r.step;
    const Vec2 v = glm::clamp(p, r.origin, top);
    const int i =
        std::clamp(static_cast<int>(std::lround((v.x - r.origin.x) / r.step)), 0, r.lw - 1);
    const int j =
        std::clamp(static_cast<int>(std::lround((v.y - r.origin.y) / r.step)), 0, r.lh - 1);
    const float d = r.dist[static_cast<std::size_t>(j) * static_cast<std::size_t>(r.lw) +
                           static_cast<std::size_t>(i)];
    if (!(d < std::numeric_limits<float>::max())) return kInf;
    const Vec2 lattice = r.origin + Vec2{i, j} * r.step;
    // float storage: step down by its rounding so the bound stays a lower bound.
    const double at_v = static_cast<double>(d) * (1.0 - 1e-6) - glm::length(v - lattice);
    if (v == p) return at_v;
    const double out = glm::length(p - v), in = std::max(0.0, at_v);
    return std::sqrt(out * out + in * in);
  }

  // Polygons (indices, increasing) whose even-odd inside holds p: those holding the bucket's
  // reference point, each flipped by every one of its edges in the bucket that the segment
  // from there to p crosses. One pass over the bucket's edges, however many polygons meet
  // there.
  void polygons_holding(Vec2 p, int bx, int by, std::vector<std::uint32_t>& out) const {
    out.clear();
    if (polygon_count == 0) return;
    const std::size_t b =
        static_cast<std::size_t>(by) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(bx);
    const Vec2 c = reference[b];
    thread_local std::vector<std::uint32_t> flips;
    flips.clear();
    for (std::uint32_t e : buckets[b]) {
      if ((e & 1u) != 0) continue;
      const Run& run = runs[e >> 1];
      if (run.polygon < 0) continue;
      for (std::uint32_t i = run.first; i < run.last; ++i) {
        if (crosses(c, p, points[i], points[i + 1])) {
          flips.push_back(static_cast<std::uint32_t>(run.polygon));
        }
      }
    }
    // The polygons crossed an odd number of times change sides.
    std::sort(flips.begin(), flips.end());
    std::size_t odd = 0;
    for (std::size_t i = 0; i < flips.size();) {
      std::size_t j = i;
      while (j < flips.size() && flips[j] == flips[i]) ++j;
      if ((j - i) % 2 == 1) flips[odd++] = flips[i];
      i = j;
    }
    flips.resize(odd);
    static const std::vector<std::uint32_t> kNone;
    const std::vector<std::uint32_t>& held = centre_inside.empty() ? kNone : centre_inside[b];
    std::set_symmetric_difference(held.begin(), held.end(), flips.begin(), flips.end(),
                                  std::back_inserter(out));
  }

  double growth(Vec2 a, Vec2 n, double gap, double limit, double floor) const {
    // The canvas: four half-planes m.p >= d, with the disc's distance m.(a + n r) - d - (r + gap).
    double best = limit;
    auto half_plane = [&](Vec2 m, double d) {
      const double room = glm::dot(m, a) - d - gap;
      if (room < -touch_slack(gap + std::abs(d))) {
        best = -1.0;
        return;
      }
      const double closing = 1.0 - glm::dot(m, n);
      if (closing > 0.0) best = std::min(best, std::max(0.0, room) / closing);
    };
    if (!open_x) {
      half_plane({1, 0}, shift.x);
      half_plane({-1, 0}, -(shift.x + width));
    }
    if (!open_y) {
      half_plane({0, 1}, shift.y);
      half_plane({0, -1}, -(shift.y + height));
    }
    if (best < 0.0) return -1.0;
    const int bx = bucket_x(a.x), by = bucket_y(a.y);
    thread_local std::vector<std::uint32_t> holding;
    polygons_holding(a, bx, by, holding);
    if (!holding.empty()) return -1.0;

    // The latest circles first: along a curve they are the neighbours, and a tight bound
    // early makes the region searched below small.
    const std::size_t recent = std::min<std::size_t>(circles.size(), 8);
    for (std::size_t i = circles.size() - recent; i < circles.size(); ++i) {
      best = std::min(best, point_growth(a, n, circles[i].c, circles[i].r + gap));
      if (best < floor) return std::min(best, floor - 1.0);
    }
    // Every disc up to `best` lies in the largest one: search the buckets it meets, and
    // shrink the region as the bound falls.
    auto disc = [&]() { return std::pair{a + n * best, best + gap}; };
    auto [centre, radius] = disc();
    const int x0 = bucket_x(centre.x - radius), x1 = bucket_x(centre.x + radius);
    const int y0 = bucket_y(centre.y - radius), y1 = bucket_y(centre.y + radius);
    for (int j = y0; j <= y1; ++j) {
      for (int i = x0; i <= x1; ++i) {
        std::tie(centre, radius) = disc();
        const double dx = std::max({i * bucket - centre.x, centre.x - (i + 1) * bucket, 0.0});
        const double dy = std::max({j * bucket - centre.y, centre.y - (j + 1) * bucket, 0.0});
        const double reach = radius + touch_slack(radius);  // a disc of radius 0 still has a bucket
        if (dx * dx + dy * dy > reach * reach) continue;
        for (std::uint32_t e : buckets[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                                       static_cast<std::size_t>(i)]) {
          // Only what meets the largest disc still possible can lower the bound; a
          // distance test tells that more cheaply than the bound itself.
          if ((e & 1u) != 0) {
            const Circle& c = circles[e >> 1];
            if (glm::length(c.c - centre) - c.r >= radius) continue;
            best = std::min(best, point_growth(a, n, c.c, c.r + gap));
            std::tie(centre, radius) = disc();
          } else {
            const Run& run = runs[e >> 1];
            if (segment_distance(centre, run.a, run.b) - run.bound >= radius) continue;
            for (std::uint32_t v = run.first; v < run.last && best >= floor; ++v) {
              if (segment_distance(centre, points[v], points[v + 1]) - run.half_width >= radius) {
                continue;
              }
              best = std::min(best,
                              segment_growth(a, n, points[v], points[v + 1], run.half_width + gap));
              std::tie(centre, radius) = disc();
            }
          }
          if (best < floor) return std::min(best, floor - 1.0);
        }
      }
    }
    if (raster) {
      // No closed form for the raster: come down from above by half the violation (the
      // raster's bound is nearly 1-Lipschitz and the discs nest, so this rarely passes a
      // radius that fits, and never reports one that does not).
      if (raster_clearance(a) < gap - touch_slack(gap)) return -1.0;
      bool fits = false;
      for (int iter = 0; iter < 200 && best >= floor; ++iter) {
        const double violation = best + gap - raster_clearance(a + n * best);
        if (violation <= 0.0) {
          fits = true;
          break;
        }
        best -= std::max(0.5 * violation, 1e-3 * (1.0 + best));
      }
      if (!fits) return std::min(best, floor - 1.0);
    }
    return best;
  }

  double query(Vec2 p, double limit, unsigned kinds) const {
    double best = kInf;
    if (kinds & kCanvasEdge) best = canvas_clearance(p);
    if (raster && (kinds & kRaster)) best = std::min(best, raster_clearance(p));
    if (!(kinds & (kStrokes | kCircles | kPolygons))) return best;
    const int bx = bucket_x(p.x), by = bucket_y(p.y);
    thread_local std::vector<std::uint32_t> holding;
    thread_local std::vector<double> holding_dist;
    if (kinds & kPolygons) {
      polygons_holding(p, bx, by, holding);
    } else {
      holding.clear();
    }
    holding_dist.assign(holding.size(), kInf);
    auto holding_index = [&](std::int32_t polygon) -> int {
      for (std::size_t k = 0; k < holding.size(); ++k) {
        if (holding[k] == static_cast<std::uint32_t>(polygon)) return static_cast<int>(k);
      }
      return -1;
    };
    // How far the search must reach: to the nearest obstacle or the limit; inside a polygon,
    // to its boundary, but never past the limit (the answer is negative either way, and a
    // depth that is only a lower bound keeps every use safe).
    auto needed = [&]() {
      if (holding.empty()) return std::min(limit, best);
      return std::min(limit, *std::max_element(holding_dist.begin(), holding_dist.end()));
    };
    for (int ring = 0;; ++ring) {
      const int x0 = bx - ring, x1 = bx + ring, y0 = by - ring, y1 = by + ring;
      for (int j = std::max(0, y0); j <= std::min(ny - 1, y1); ++j) {
        const bool edge_row = (j == y0 || j == y1);
        for (int i = std::max(0, x0); i <= std::min(nx - 1, x1); ++i) {
          if (!edge_row && i != x0 && i != x1) continue;
          // Skip buckets that cannot hold anything nearer than what is needed.
          const double dx = std::max({i * bucket - p.x, p.x - (i + 1) * bucket, 0.0});
          const double dy = std::max({j * bucket - p.y, p.y - (j + 1) * bucket, 0.0});
          const double need = needed();
          if (need >= 0.0 && dx * dx + dy * dy > need * need) continue;
          for (std::uint32_t e :
               buckets[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                       static_cast<std::size_t>(i)]) {
            if ((e & 1u) != 0) {
              if (!(kinds & kCircles)) continue;
              const Circle& c = circles[e >> 1];
              best = std::min(best, glm::length(p - c.c) - c.r);
              continue;
            }
            const Run& run = runs[e >> 1];
            if (!(kinds & (run.polygon >= 0 ? kPolygons : kStrokes))) continue;
            const double lower = segment_distance(p, run.a, run.b) - run.bound;
            const int h = run.polygon >= 0 ? holding_index(run.polygon) : -1;
            double& target = h >= 0 ? holding_dist[static_cast<std::size_t>(h)] : best;
            if (lower < target) target = std::min(target, run_distance(run, p));
          }
        }
      }
      // Distance from p to the edge of the searched square, on the sides still open.
      double reach = kInf;
      if (x0 > 0) reach = std::min(reach, p.x - x0 * bucket);
      if (x1 < nx - 1) reach = std::min(reach, (x1 + 1) * bucket - p.x);
      if (y0 > 0) reach = std::min(reach, p.y - y0 * bucket);
      if (y1 < ny - 1) reach = std::min(reach, (y1 + 1) * bucket - p.y);
      if (reach == kInf || reach >= needed()) break;
    }
    // Unseen edges are at least `limit` away (buckets beyond it were skipped, the square
    // searched reaches at least that far), so the depth is at least min(seen, limit).
    for (double d : holding_dist) best = std::min(best, -std::min(d, std::max(limit, 0.0)));
    return best;
  }
};

OccupancyGrid::OccupancyGrid(double width, double height, double bucket_size)
    : impl_(std::make_unique<Impl>(width, height, bucket_size)) {}
OccupancyGrid::~OccupancyGrid() = default;
void OccupancyGrid::reset(double width, double height, double bucket_size) {
  impl_->reset(width, height, bucket_size, {});
}
void OccupancyGrid::reset(double width, double height, double bucket_size, OpenEdges open) {
  impl_->reset(width, height, bucket_size, open);
}
OccupancyGrid::OccupancyGrid(OccupancyGrid&&) noexcept = default;
OccupancyGrid& OccupancyGrid::operator=(OccupancyGrid&&) noexcept = default;

void OccupancyGrid::add_polyline(std::span<const Vec2> points, double half_width) {
  if (!(half_width >= 0.0 && std::isfinite(half_width))) {
    throw InputError("occupancy grid", "add_polyline", "expected a finite half-width >= 0");
  }
  for (Vec2 p : points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y))) {
      throw InputError("occupancy grid", "add_polyline", "a point is not a finite number");
    }
  }
  if (points.size() == 1) {
    add_circle(points[0], half_width);
    return;
  }
  impl_->add_runs(impl_->shifted(points), half_width, -1, kRunLength);
}

void OccupancyGrid::add_circle(Vec2 center, double radius) {
  if (!(radius >= 0.0 && std::isfinite(radius) && std::isfinite(center.x) &&
        std::isfinite(center.y))) {
    throw InputError("occupancy grid", "add_circle", "expected a finite centre and radius >= 0");
  }
  Impl& m = *impl_;
  const auto id = static_cast<std::uint32_t>(m.circles.size());
  const Vec2 c = center + m.shift;
  m.circles.push_back({c, radius});
  m.insert(c - radius, c + radius, (id << 1) | 1u);
}

namespace {

// Reference points sit off the centre (detail::kReferenceOffset); when an edge does pass
// through one, it moves.
using detail::kReferenceOffset;

}  // namespace

void OccupancyGrid::add_polygon(std::span<const Vec2> points) { add_region(points, false); }
void OccupancyGrid::add_boundary(std::span<const Vec2> points) { add_region(points, true); }

void OccupancyGrid::add_region(std::span<const Vec2> points, bool outside) {
  for (Vec2 p : points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y))) {
      throw InputError("occupancy grid", outside ? "add_boundary" : "add_polygon",
                       "a point is not a finite number");
    }
  }
  Impl& m = *impl_;
  if (points.size() < 3) return;
  const auto k = static_cast<std::uint32_t>(m.polygon_count++);
  m.polygons.emplace_back(points.begin(), points.end());
  for (Vec2& v : m.polygons.back()) v += m.shift;
  const std::vector<Vec2>& poly = m.polygons.back();
  std::vector<Vec2> ring(poly.begin(), poly.end());
  ring.push_back(poly.front());
  m.add_runs(ring, 0.0, static_cast<std::int32_t>(k), 1);  // edges may be long: one a run

  const std::size_t nbuckets = m.buckets.size();
  const auto nx = static_cast<std::size_t>(m.nx);
  if (m.reference.empty()) {
    m.centre_inside.resize(nbuckets);
    m.nudged.assign(nbuckets, 0);
    m.reference.resize(nbuckets);
    for (std::size_t b = 0; b < nbuckets; ++b) {
      m.reference[b] = {(static_cast<double>(b % nx) + 0.5 + kReferenceOffset[0]) * m.bucket,
                        (static_cast<double>(b / nx) + 0.5 + kReferenceOffset[1]) * m.bucket};
    }
  }
  // Move reference points that this polygon's edges pass through (or nearly).
  const double eps = 1e-9 * m.bucket;
  for (std::size_t e = 0; e + 1 < ring.size(); ++e) {
    const Vec2 a = ring[e], b = ring[e + 1];
    m.for_each_bucket_along(a, b, eps, [&](int i, int j) {
      const std::size_t bi = static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i);
      if (segment_distance(m.reference[bi], a, b) > eps) return;
      const Vec2 corner{i * m.bucket, j * m.bucket};
      for (int attempt = 1;; ++attempt) {
        // Walk a irrational-ish spiral inside the bucket until clear of every edge there.
        const double t = attempt * 2.399963229728653;
        const double rad = 0.05 + 0.4 * std::fmod(attempt * 0.618033988749895, 1.0);
        const Vec2 q = corner + m.bucket * Vec2{0.5 + rad * std::cos(t), 0.5 + rad * std::sin(t)};
        bool clear = true;
        for (std::uint32_t entry : m.buckets[bi]) {
          if ((entry & 1u) != 0 || m.runs[entry >> 1].polygon < 0) continue;
          const auto& run = m.runs[entry >> 1];
          for (std::uint32_t v = run.first; v < run.last && clear; ++v) {
            clear = segment_distance(q, m.points[v], m.points[v + 1]) > eps;
          }
          if (!clear) break;
        }
        if (clear || attempt > 64) {
          // The earlier polygons that hold the point change only where one of their edges
          // lies between the old point and the new, both in this bucket and clear of them:
          // those edges are in the bucket's list (as polygons_holding finds them too).
          const Vec2 from = m.reference[bi];
          std::vector<std::uint32_t> flipped;
          for (std::uint32_t entry : m.buckets[bi]) {
            if ((entry & 1u) != 0) continue;
            const auto& run = m.runs[entry >> 1];
            if (run.polygon < 0 || run.polygon >= static_cast<std::int32_t>(k)) continue;
            for (std::uint32_t v = run.first; v < run.last; ++v) {
              if (crosses(from, q, m.points[v], m.points[v + 1])) {
                flipped.push_back(static_cast<std::uint32_t>(run.polygon));
              }
            }
          }
          if (!flipped.empty()) {
            std::sort(flipped.begin(), flipped.end());
            auto& list = m.centre_inside[bi];
            std::vector<std::uint32_t> now;
            // An edge counted twice (in two runs, or crossed twice) flips back.
            std::vector<std::uint32_t> odd;
            for (std::size_t f = 0; f < flipped.size();) {
              std::size_t g = f;
              while (g < flipped.size() && flipped[g] == flipped[f]) ++g;
              if ((g - f) % 2 == 1) odd.push_back(flipped[f]);
              f = g;
            }
            std::set_symmetric_difference(list.begin(), list.end(), odd.begin(), odd.end(),
                                          std::back_inserter(now));
            list = std::move(now);
          }
          m.reference[bi] = q;
          break;
        }
      }
      m.nudged[bi] = 1;
    });
  }
  // This polygon's even-odd parity at a nudged point: a ray of its own to +x, half-open in y
  // so that vertices count once, against only the edges that meet its row of buckets
  // (indexed once, when first needed).
  std::vector<std::vector<std::uint32_t>> band;
  auto parity_at = [&](Vec2 q) {
    if (band.empty()) {
      band.resize(static_cast<std::size_t>(m.ny));
      for (std::size_t e = 0; e + 1 < ring.size(); ++e) {
        const int j0 = m.bucket_y(std::min(ring[e].y, ring[e + 1].y));
        const int j1 = m.bucket_y(std::max(ring[e].y, ring[e + 1].y));
        for (int j = j0; j <= j1; ++j) {
          band[static_cast<std::size_t>(j)].push_back(static_cast<std::uint32_t>(e));
        }
      }
    }
    bool in = false;
    for (std::uint32_t e : band[static_cast<std::size_t>(m.bucket_y(q.y))]) {
      const Vec2 a = ring[e + 1], b = ring[e];
      if ((a.y > q.y) != (b.y > q.y) && a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y) > q.x) {
        in = !in;
      }
    }
    return in;
  };
  // Parity of this polygon at each reference point: a sweep along each row's reference line
  // for the points still where they started, a ray of their own for the nudged ones.
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(m.ny));
  const double row_offset = 0.5 + kReferenceOffset[1];
  for (std::size_t e = 0; e + 1 < ring.size(); ++e) {
    const Vec2 a = ring[e], b = ring[e + 1];
    const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
    const int j0 =
        std::max(0, Impl::clamped_index(std::ceil(lo / m.bucket - row_offset), m.ny) - 1);
    const int j1 =
        std::min(m.ny - 1, Impl::clamped_index(std::floor(hi / m.bucket - row_offset), m.ny) + 1);
    for (int j = j0; j <= j1; ++j) {
      const double yc = (j + row_offset) * m.bucket;
      if ((a.y > yc) == (b.y > yc)) continue;
      rows[static_cast<std::size_t>(j)].push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
  }
  // Outside the polygon's box every reference point is outside it.
  Vec2 plo = poly.front(), phi = plo;
  for (const Vec2& v : poly) {
    plo = glm::min(plo, v);
    phi = glm::max(phi, v);
  }
  // A boundary holds the points outside its ring: every bucket beyond the ring's box too.
  const int i_lo = outside ? 0 : m.bucket_x(plo.x), i_hi = outside ? m.nx - 1 : m.bucket_x(phi.x);
  const int j_lo = outside ? 0 : m.bucket_y(plo.y), j_hi = outside ? m.ny - 1 : m.bucket_y(phi.y);
  for (int j = j_lo; j <= j_hi; ++j) {
    auto& xs = rows[static_cast<std::size_t>(j)];
    std::sort(xs.begin(), xs.end());
    std::size_t next = 0;  // first crossing right of the reference point, moving right
    for (int i = i_lo; i <= i_hi; ++i) {
      const std::size_t bi = static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i);
      bool inside;
      if (m.nudged[bi]) {
        inside = parity_at(m.reference[bi]);
      } else {
        while (next < xs.size() && xs[next] <= m.reference[bi].x) ++next;
        inside = (xs.size() - next) % 2 == 1;
      }
      // ids grow, so each list stays sorted
      if (inside != outside) m.centre_inside[bi].push_back(k);
    }
  }
}

void OccupancyGrid::set_raster(const CoverageMask& mask) {
  if (!(mask.width >= 0 && mask.height >= 0 && mask.cell > 0.0 && std::isfinite(mask.cell) &&
        std::isfinite(mask.origin.x) && std::isfinite(mask.origin.y) &&
        double(mask.width) * double(mask.height) <= kMaxRasterCells &&
        mask.coverage.size() ==
            static_cast<std::size_t>(mask.width) * static_cast<std::size_t>(mask.height))) {
    throw InputError("occupancy grid", "set_raster",
                     "the mask's size, cell, origin and coverage do not agree");
  }
  Impl& m = *impl_;
  m.raster.reset();
  if (mask.width == 0 || mask.height == 0) return;
  Impl::Raster r;
  r.lw = 2 * mask.width + 1;
  r.lh = 2 * mask.height + 1;
  r.step = mask.cell / 2.0;
  r.origin = mask.origin + m.shift;
  const float big = std::numeric_limits<float>::max();
  std::vector<float> f(static_cast<std::size_t>(r.lw) * static_cast<std::size_t>(r.lh), big);
  bool any = false;
  for (int j = 0; j < mask.height; ++j) {
    for (int i = 0; i < mask.width; ++i) {
      if (mask.coverage[static_cast<std::size_t>(j) * static_cast<std::size_t>(mask.width) +
                        static_cast<std::size_t>(i)] == 0) {
        continue;
      }
      any = true;
      for (int dj = 0; dj <= 2; ++dj) {
        for (int di = 0; di <= 2; ++di) {
          f[static_cast<std::size_t>(2 * j + dj) * static_cast<std::size_t>(r.lw) +
            static_cast<std::size_t>(2 * i + di)] = 0.0f;
        }
      }
    }
  }
  if (!any) return;
  // Columns, then rows.
  std::vector<float> in(static_cast<std::size_t>(std::max(r.lw, r.lh)));
  std::vector<float> out(in.size());
  std::vector<int> v;
  std::vector<float> z;
  for (int i = 0; i < r.lw; ++i) {
    for (int j = 0; j < r.lh; ++j)
      in[static_cast<std::size_t>(j)] =
          f[static_cast<std::size_t>(j) * static_cast<std::size_t>(r.lw) +
            static_cast<std::size_t>(i)];
    edt_1d(in.data(), out.data(), r.lh, v, z);
    for (int j = 0; j < r.lh; ++j)
      f[static_cast<std::size_t>(j) * static_cast<std::size_t>(r.lw) +
        static_cast<std::size_t>(i)] = out[static_cast<std::size_t>(j)];
  }
  for (int j = 0; j < r.lh; ++j) {
    float* row = f.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(r.lw);
    std::copy(row, row + r.lw, in.begin());
    edt_1d(in.data(), row, r.lw, v, z);
  }
  r.dist.resize(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    r.dist[k] =
        f[k] < big ? static_cast<float>(std::sqrt(static_cast<double>(f[k])) * r.step) : big;
  }
  m.raster = std::move(r);
}

double OccupancyGrid::clearance(Vec2 p) const {
  return impl_->query(p + impl_->shift, kInf, kAllObstacles);
}
double OccupancyGrid::clearance(Vec2 p, double limit) const {
  return impl_->query(p + impl_->shift, limit, kAllObstacles);
}
bool OccupancyGrid::is_free(Vec2 center, double radius) const {
  return impl_->query(center + impl_->shift, radius, kAllObstacles) >= radius;
}
double OccupancyGrid::growth_limit(Vec2 base, Vec2 direction, double gap, double limit,
                                   double floor) const {
  return impl_->growth(base + impl_->shift, direction, gap, limit, floor);
}
double OccupancyGrid::clearance_of(unsigned kinds, Vec2 p, double limit) const {
  return impl_->query(p + impl_->shift, limit, kinds);
}
void OccupancyGrid::polygons_at(Vec2 p, std::vector<std::uint32_t>& out) const {
  if (!(std::isfinite(p.x) && std::isfinite(p.y))) {
    throw InputError("occupancy grid", "polygons_at", "a point is not a finite number");
  }
  const Vec2 q = p + impl_->shift;
  impl_->polygons_holding(q, impl_->bucket_x(q.x), impl_->bucket_y(q.y), out);
}
std::size_t OccupancyGrid::obstacle_count() const {
  return impl_->runs.size() + impl_->circles.size();
}

}  // namespace flourish
