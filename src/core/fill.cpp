// Dense fill, in four steps: the candidate lattice (lattice_for); each candidate's value, an
// upper bound of its clearance, from the canvas edge and the raster (bound_by_canvas) and from
// the strokes and no-draw polygons (bound_by_chains); then, one circle at a time, the best
// candidate's spot (best_spot: the top of a max pyramid, refined, or searched around when
// marginal) and the candidates that circle limits lowered (lower_around). Canvas, raster and
// placed circles are exact; a stroke or polygon far from a lattice tile is measured when the
// candidate first comes to the top, so a query is needed only then.
#include "fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <limits>
#include <numbers>
#include <span>

#include "distance.hpp"
#include "random.hpp"
#include "symmetry.hpp"
#include "tolerance.hpp"

namespace flourish::detail {
namespace {

constexpr std::size_t kMaxLattice = std::size_t{1} << 24;  // candidates, at most

// A candidate's value in 16 bits, an upper bound still: 0 is none (given up, or nothing
// there), 1 is no room (inside something), and above that the room rounded up to a 65,000th
// of the largest the fill asks for. Half the memory of a float, which on a 4096² canvas at
// radius 2 is 70 MB less to allocate and touch; the order is the values' order, so the
// pyramid takes the maximum of codes.
using Code = std::uint16_t;
constexpr Code kNone = 0;

class Quantum {
 public:
  explicit Quantum(double cap) : step_(cap > 0.0 ? cap / 65000.0 : 1.0) {}
  Code code(double v) const {
    if (!(v > 0.0)) return v == -std::numeric_limits<double>::infinity() ? kNone : Code{1};
    return static_cast<Code>(std::min(65535.0, 1.0 + std::ceil(v / step_)));
  }
  // No room reads as a step below zero, so that it stays below a marginal value of 0.
  double value(Code c) const {
    if (c == kNone) return -std::numeric_limits<double>::infinity();
    return c == 1 ? -step_ : (c - 1.0) * step_;
  }
  // The smallest code whose value is at least v (v >= 0).
  Code at_least(double v) const {
    return static_cast<Code>(std::min(65535.0, 2.0 + std::max(0.0, std::ceil(v / step_ - 1.0))));
  }

 private:
  double step_;
};

// A max pyramid over the candidate lattice (a max-mipmap): level 0 holds the values, each
// level above the maximum of 2 x 2 cells below. The largest value is found in one descent,
// and lowering the values of a rectangle costs about 4/3 of its area to repair.
class MaxPyramid {
 public:
  MaxPyramid(std::size_t width, std::size_t height) {
    std::size_t w = width, h = height;
    for (;;) {
      levels_.push_back({w, h, std::vector<Code>(w * h, kNone)});
      if (w == 1 && h == 1) break;
      w = (w + 1) / 2;
      h = (h + 1) / 2;
    }
  }
  Code& at(std::size_t i, std::size_t j) { return levels_[0].v[j * levels_[0].w + i]; }
  Code at(std::size_t i, std::size_t j) const { return levels_[0].v[j * levels_[0].w + i]; }
  // Repairs the levels above the rectangle [i0, i1] x [j0, j1] of level 0.
  void refresh(std::size_t i0, std::size_t j0, std::size_t i1, std::size_t j1) {
    for (std::size_t l = 1; l < levels_.size(); ++l) {
      i0 >>= 1, j0 >>= 1, i1 >>= 1, j1 >>= 1;
      const Level& below = levels_[l - 1];
      Level& here = levels_[l];
      for (std::size_t y = j0; y <= j1; ++y) {
        for (std::size_t x = i0; x <= i1; ++x) here.v[y * here.w + x] = max4(below, x, y);
      }
    }
  }
  // Builds every level above level 0 afresh: rows of whole 2 x 2 cells in a loop the
  // compiler vectorises, the odd last column and row apart.
  void refresh_all() {
    for (std::size_t l = 1; l < levels_.size(); ++l) {
      const Level& below = levels_[l - 1];
      Level& here = levels_[l];
      const std::size_t pairs = below.w / 2;
      for (std::size_t y = 0; y < here.h; ++y) {
        const Code* r0 = &below.v[2 * y * below.w];
        const Code* r1 = 2 * y + 1 < below.h ? r0 + below.w : r0;
        Code* out = &here.v[y * here.w];
        for (std::size_t x = 0; x < pairs; ++x) {
          out[x] = std::max(std::max(r0[2 * x], r0[2 * x + 1]), std::max(r1[2 * x], r1[2 * x + 1]));
        }
        if (pairs < here.w) out[pairs] = std::max(r0[2 * pairs], r1[2 * pairs]);
      }
    }
  }
  Code top() const { return levels_.back().v[0]; }
  // The largest value of the 2^l x 2^l block (x, y) of level 0 (as of the last refresh).
  Code block(std::size_t l, std::size_t x, std::size_t y) const {
    return levels_[l].v[y * levels_[l].w + x];
  }
  std::size_t levels() const { return levels_.size(); }
  // Level-0 position of the largest value; among equals, the quadrant at each level chosen
  // by `pick` (two random bits a level), so that ties (a fresh canvas is all one value) are
  // taken all over the canvas, not row by row from one corner, which left a lattice and a
  // seam of leftovers along the far edges.
  std::pair<std::size_t, std::size_t> argmax(std::uint64_t pick) const {
    std::size_t x = 0, y = 0;
    for (std::size_t l = levels_.size() - 1; l > 0; --l) {
      const Level& below = levels_[l - 1];
      const Code want = levels_[l].v[y * levels_[l].w + x];
      std::size_t bx = 2 * x, by = 2 * y;
      const std::size_t first = pick & 3u;
      pick = (pick >> 2) | (pick << 62);
      for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t q = (first + k) & 3u;
        const std::size_t cx = 2 * x + (q & 1u), cy = 2 * y + (q >> 1);
        if (cx < below.w && cy < below.h && below.v[cy * below.w + cx] == want) {
          bx = cx, by = cy;
          break;
        }
      }
      x = bx, y = by;
    }
    return {x, y};
  }

 private:
  struct Level {
    std::size_t w, h;
    std::vector<Code> v;
  };
  static Code max4(const Level& b, std::size_t x, std::size_t y) {
    Code m = kNone;
    for (std::size_t dy = 0; dy < 2; ++dy) {
      const std::size_t cy = 2 * y + dy;
      if (cy >= b.h) break;
      for (std::size_t dx = 0; dx < 2; ++dx) {
        const std::size_t cx = 2 * x + dx;
        if (cx < b.w) m = std::max(m, b.v[cy * b.w + cx]);
      }
    }
    return m;
  }
  std::vector<Level> levels_;
};

// The candidates: lattice points at the middle of nx x ny cells of hx x hy, each with its
// value (an upper bound of its clearance, up to cap) and whether that value is exact (no
// flags when all are).
struct Candidates {
  std::size_t nx = 1, ny = 1;
  double hx = 1.0, hy = 1.0;
  Quantum q{1.0};
  MaxPyramid tree{1, 1};
  std::vector<std::uint8_t> measured;

  Vec2 point(std::size_t i, std::size_t j) const {
    return Vec2{(static_cast<double>(i) + 0.5) * hx, (static_cast<double>(j) + 0.5) * hy};
  }
  double value(std::size_t a, std::size_t b) const { return q.value(tree.at(a, b)); }
  // Lowers (never raises) the value at (a, b) to v, without repairing the pyramid.
  void lower(std::size_t a, std::size_t b, double v) {
    Code& c = tree.at(a, b);
    c = std::min(c, q.code(v));
  }
  void set(std::size_t a, std::size_t b, double v) {
    tree.at(a, b) = q.code(v);
    tree.refresh(a, b, a, b);
  }
  bool is_measured(std::size_t k) const { return measured.empty() || measured[k] != 0; }
  double cell() const { return std::max(hx, hy); }
};

// Step 1: lattice points half the minimum radius apart, coarser (said in a warning) when the
// canvas would need more than kMaxLattice of them.
Candidates lattice_for(const LayoutInput& in, double cap, Warnings& warnings) {
  // check_layout_input keeps min_radius above 0; a step that still rounds to nothing would
  // never grow below, so it starts at a canvas at the least.
  const double least = least_radius(in);
  double h = least / 2.0;
  if (!(h > 0.0)) h = std::max(in.width, in.height);
  auto lattice = [&](double step) {
    return std::max(1.0, std::floor(in.width / step)) * std::max(1.0, std::floor(in.height / step));
  };
  if (lattice(h) > static_cast<double>(kMaxLattice)) {
    while (lattice(h) > static_cast<double>(kMaxLattice)) h *= 1.25;
    warnings.push_back(Warning{"fill-lattice-coarse",
                               "fill: the canvas is large for radius " + format_number(least, 6) +
                                   ": candidates are " + format_number(h, 6) +
                                   " apart instead of " + format_number(least / 2.0, 6)});
  }
  Candidates c;
  c.nx = static_cast<std::size_t>(std::max(1.0, std::floor(in.width / h)));
  c.ny = static_cast<std::size_t>(std::max(1.0, std::floor(in.height / h)));
  c.hx = in.width / static_cast<double>(c.nx);
  c.hy = in.height / static_cast<double>(c.ny);
  c.q = Quantum(cap);
  c.tree = MaxPyramid(c.nx, c.ny);
  return c;
}

// Step 2a: every value from the canvas edge and the raster, which are exact at once.
void bound_by_canvas(Candidates& c, const LayoutInput& in, const OccupancyGrid& grid, double cap,
                     OpenEdges open) {
  if (!in.raster) {
    // Only the canvas edge, whose distance is known in closed form: a row is the cap but
    // for its ends, where the side edges are nearer, so only the ends are computed. An open
    // edge (a band's or a tile's) bounds nothing.
    for (std::size_t j = 0; j < c.ny; ++j) {
      const double y = (static_cast<double>(j) + 0.5) * c.hy;
      const double row = open.y ? cap : std::min({cap, y, in.height - y});
      if (open.x) {
        std::fill(&c.tree.at(0, j), &c.tree.at(0, j) + c.nx, c.q.code(row));
        continue;
      }
      const Code inner = c.q.code(row);
      Code* out = &c.tree.at(0, j);
      std::size_t i = 0;
      auto edge = [&](std::size_t k) {
        const double x = (static_cast<double>(k) + 0.5) * c.hx;
        return c.q.code(std::min({row, x, in.width - x}));
      };
      for (; i < c.nx && (static_cast<double>(i) + 0.5) * c.hx < row; ++i) out[i] = edge(i);
      std::size_t end = c.nx;
      while (end > i && in.width - (static_cast<double>(end - 1) + 0.5) * c.hx < row) --end;
      std::fill(out + i, out + end, inner);
      for (std::size_t k = end; k < c.nx; ++k) out[k] = edge(k);
    }
    return;
  }
  for (std::size_t j = 0; j < c.ny; ++j) {
    for (std::size_t i = 0; i < c.nx; ++i) {
      const double room = grid.clearance_of(kCanvasEdge | kRaster, c.point(i, j), cap);
      c.tree.at(i, j) = c.q.code(std::min(cap, room));
    }
  }
}

// Step 2b: strokes (obstacle curves) and active no-draw polygons. Where the band they can
// reach is small against the lattice (the usual case: fill circles are small), it is
// measured now, exactly, sixteen segments at a time, and polygon insides row by row (even-odd);
// otherwise lattice tiles that no stroke or polygon can reach are marked exact, and the rest
// are measured when they first come to the top.
void bound_by_chains(Candidates& c, const LayoutInput& in, const std::vector<SampledCurve>& sampled,
                     const OccupancyGrid& grid, double cap, const detail::Symmetry& symmetry) {
  struct Chain {
    std::span<const Vec2> points;
    double half_width;
  };
  std::vector<Chain> chains;
  std::vector<std::vector<Vec2>> rings;
  // The symmetry's obstacles: the curves' images, its fixed lines; its polygons below.
  std::vector<std::vector<Vec2>> images;
  std::vector<double> image_widths;
  for (std::size_t k = 0; k < in.curves.size(); ++k) {
    if (!in.curves[k].obstacle) continue;
    chains.push_back({sampled[k].polyline, in.curves[k].half_width});
    for (auto& run : symmetry.polyline_images(sampled[k].polyline, in.curves[k].half_width)) {
      images.push_back(std::move(run));
      image_widths.push_back(in.curves[k].half_width);
    }
  }
  for (const auto& line : symmetry.fixed_lines()) {
    images.emplace_back(line.begin(), line.end());
    image_widths.push_back(0.0);
  }
  for (std::size_t k = 0; k < images.size(); ++k) chains.push_back({images[k], image_widths[k]});
  // Rings: the regions whose inside is taken, then the panel's outlines, whose outside is.
  std::vector<std::vector<Vec2>> polygons = symmetry.blocked();
  if (in.no_draw_active) {
    polygons.insert(polygons.end(), in.no_draw.begin(), in.no_draw.end());
    for (auto& image : symmetry.polygon_images(in.no_draw)) polygons.push_back(std::move(image));
  }
  std::vector<bool> is_bound;
  auto add_ring = [&](const std::vector<Vec2>& polygon, bool bound) {
    if (polygon.size() < 3) return;
    rings.emplace_back(polygon);
    rings.back().push_back(polygon.front());
    is_bound.push_back(bound);
  };
  for (const auto& polygon : polygons) add_ring(polygon, false);
  for (const auto& outline : symmetry.panel_outlines(in, sampled)) add_ring(outline, true);
  for (const auto& ring : rings) chains.push_back({ring, 0.0});
  constexpr std::size_t kChunk = 16;
  // Calls visit(chain, first, last, lo, hi) for runs of kChunk segments with their boxes.
  auto for_each_chunk = [&](auto&& visit) {
    for (const Chain& chain : chains) {
      for (std::size_t s = 0; s + 1 < chain.points.size(); s += kChunk) {
        const std::size_t e = std::min(chain.points.size() - 1, s + kChunk);
        Vec2 lo = chain.points[s], hi = lo;
        for (std::size_t v = s; v <= e; ++v) {
          lo = glm::min(lo, chain.points[v]);
          hi = glm::max(hi, chain.points[v]);
        }
        visit(chain, s, e, lo, hi);
      }
    }
  };
  const std::size_t nx = c.nx, ny = c.ny;
  const double hx = c.hx, hy = c.hy;
  double band = 0.0;  // candidate-segment distance evaluations an eager pass would take
  for_each_chunk([&](const Chain& chain, std::size_t s, std::size_t e, Vec2 lo, Vec2 hi) {
    const double pad = 2.0 * (cap + chain.half_width);
    band += (hi.x - lo.x + pad) * (hi.y - lo.y + pad) / (hx * hy) * static_cast<double>(e - s);
  });
  if (band > 8.0 * static_cast<double>(nx * ny)) {
    c.measured.assign(nx * ny, 0);
    constexpr std::size_t kTile = 8;
    for (std::size_t tj = 0; tj < ny; tj += kTile) {
      for (std::size_t ti = 0; ti < nx; ti += kTile) {
        const std::size_t i1 = std::min(nx, ti + kTile), j1 = std::min(ny, tj + kTile);
        const Vec2 lo = c.point(ti, tj), hi = c.point(i1 - 1, j1 - 1);
        const Vec2 mid = 0.5 * (lo + hi);
        const double reach = cap + 0.5 * std::hypot(hi.x - lo.x, hi.y - lo.y);
        if (grid.clearance_of(kStrokes | kPolygons, mid, reach) < reach) continue;
        for (std::size_t j = tj; j < j1; ++j) {
          std::fill(c.measured.begin() + static_cast<std::ptrdiff_t>(j * nx + ti),
                    c.measured.begin() + static_cast<std::ptrdiff_t>(j * nx + i1), 1);
        }
      }
    }
    return;
  }
  for_each_chunk([&](const Chain& chain, std::size_t s, std::size_t e, Vec2 lo, Vec2 hi) {
    const double pad = cap + chain.half_width;
    const auto i0 = static_cast<std::size_t>(
        std::clamp(std::floor((lo.x - pad) / hx - 0.5), 0.0, static_cast<double>(nx - 1)));
    const auto i1 = static_cast<std::size_t>(
        std::clamp(std::ceil((hi.x + pad) / hx - 0.5), 0.0, static_cast<double>(nx - 1)));
    const auto j0 = static_cast<std::size_t>(
        std::clamp(std::floor((lo.y - pad) / hy - 0.5), 0.0, static_cast<double>(ny - 1)));
    const auto j1 = static_cast<std::size_t>(
        std::clamp(std::ceil((hi.y + pad) / hy - 0.5), 0.0, static_cast<double>(ny - 1)));
    for (std::size_t b = j0; b <= j1; ++b) {
      for (std::size_t a = i0; a <= i1; ++a) {
        const Vec2 q = c.point(a, b);
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t v = s; v < e; ++v) {
          d = std::min(d, segment_distance(q, chain.points[v], chain.points[v + 1]));
        }
        c.lower(a, b, d - chain.half_width);
      }
    }
  });
  std::vector<double> xs;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& ring = rings[r];
    for (std::size_t b = 0; b < ny; ++b) {
      const double y = (static_cast<double>(b) + 0.5) * hy;
      xs.clear();
      for (std::size_t v = 0; v + 1 < ring.size(); ++v) {
        const Vec2 p = ring[v], q = ring[v + 1];
        if (crosses_row(p, q, y)) xs.push_back(p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y));
      }
      std::sort(xs.begin(), xs.end());
      if (is_bound[r]) {  // the spans between the insides: before, between and after them
        xs.insert(xs.begin(), -std::numeric_limits<double>::infinity());
        xs.push_back(std::numeric_limits<double>::infinity());
      }
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        const double a0 = std::max(0.0, std::ceil(xs[k] / hx - 0.5));
        const double a1 = std::min(static_cast<double>(nx) - 1.0, std::floor(xs[k + 1] / hx - 0.5));
        for (double a = a0; a <= a1; a += 1.0) c.tree.at(static_cast<std::size_t>(a), b) = 1;
      }
    }
  }
}

// Whether a circle of room `need` could fit anywhere in lattice point (i, j)'s cell, judged
// by the values around it: each is an upper bound of the clearance at its point and
// clearance is 1-Lipschitz, so value + distance bounds it anywhere. Sampled on a 5 x 5 grid
// over the cell, plus what the sampling can miss between samples.
bool may_fit_near(const Candidates& c, std::size_t i, std::size_t j, double need) {
  const Vec2 q = c.point(i, j);
  const double slack = 0.1768 * c.cell();
  for (int sy = -2; sy <= 2; ++sy) {
    for (int sx = -2; sx <= 2; ++sx) {
      const Vec2 x = q + Vec2{sx * 0.25 * c.hx, sy * 0.25 * c.hy};
      // The sample fits nowhere as soon as one neighbour's bound says so.
      bool fits = true;
      for (std::size_t b = j > 0 ? j - 1 : 0; fits && b <= std::min(c.ny - 1, j + 1); ++b) {
        for (std::size_t a = i > 0 ? i - 1 : 0; a <= std::min(c.nx - 1, i + 1); ++a) {
          const double v = c.value(a, b) + slack;
          if (v >= need) continue;  // no limit at any distance
          const Vec2 qn = c.point(a, b);
          const double dx = x.x - qn.x, dy = x.y - qn.y;
          if (v + std::sqrt(dx * dx + dy * dy) < need) {
            fits = false;
            break;
          }
        }
      }
      if (fits) return true;
    }
  }
  return false;
}

struct Spot {
  Vec2 centre{};
  double room = 0.0;
};

// Step 3: where the circle of candidate (i, j) goes. With room enough at the lattice point,
// the vertex of a parabola through its neighbours if that has more; with too little but
// some possibly near (a marginal candidate), a pattern search around it in sixteen
// directions (the room is the lower envelope of cones, its ridges at any angle, so a coarse
// compass stalls on them).
Spot best_spot(const Candidates& c, const OccupancyGrid& grid, std::size_t i, std::size_t j,
               double cap, double need) {
  Spot s{c.point(i, j), 0.0};
  s.room = grid.clearance(s.centre, cap);
  auto try_at = [&](Vec2 at) {
    const double room = grid.clearance(at, cap);
    if (room <= s.room) return false;
    s = {at, room};
    return true;
  };
  if (s.room >= need) {
    Vec2 shift{0.0, 0.0};
    if (i > 0 && i + 1 < c.nx) {
      const double l = c.value(i - 1, j), m = c.value(i, j), r = c.value(i + 1, j);
      const double d = l - 2.0 * m + r;
      if (d < 0.0 && std::isfinite(d)) shift.x = std::clamp(0.5 * (l - r) / d, -0.5, 0.5) * c.hx;
    }
    if (j > 0 && j + 1 < c.ny) {
      const double u = c.value(i, j - 1), m = c.value(i, j), b = c.value(i, j + 1);
      const double d = u - 2.0 * m + b;
      if (d < 0.0 && std::isfinite(d)) shift.y = std::clamp(0.5 * (u - b) / d, -0.5, 0.5) * c.hy;
    }
    if (shift != Vec2{0.0, 0.0}) try_at(s.centre + shift);
    return s;
  }
  if (!may_fit_near(c, i, j, need)) return s;
  static const std::array<Vec2, 16> kCompass = [] {
    std::array<Vec2, 16> out{};
    for (std::size_t d = 0; d < out.size(); ++d) {
      const double a = static_cast<double>(d) * (std::numbers::pi / 8.0);
      out[d] = Vec2{std::cos(a), std::sin(a)};
    }
    return out;
  }();
  for (double step = 0.5 * c.cell(); step > 0.01 * c.cell() && s.room < need; step *= 0.5) {
    for (int moves = 0, moved = 1; moved && s.room < need && moves < 64; ++moves) {
      moved = 0;
      for (std::size_t d = 0; d < kCompass.size() && !moved; ++d) {
        moved = try_at(s.centre + kCompass[d] * step) ? 1 : 0;
      }
    }
  }
  return s;
}

// Step 4: the candidates a new circle limits, lowered: only those within reach of its edge
// (their values are at most `room` now, so only those within room of it can fall).
void lower_around(Candidates& c, const Proxy& placed, double room, double cap, double marginal) {
  const Vec2 p = placed.center;
  const double reach = placed.radius + std::min(cap, room);
  auto index = [](double at, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(at, 0.0, static_cast<double>(n - 1)));
  };
  // Lattice point (a, b) is at ((a + 0.5) hx, (b + 0.5) hy): the candidates within reach.
  const std::size_t i0 = index(std::ceil((p.x - reach) / c.hx - 0.5), c.nx);
  const std::size_t i1 = index(std::floor((p.x + reach) / c.hx - 0.5), c.nx);
  const std::size_t j0 = index(std::ceil((p.y - reach) / c.hy - 0.5), c.ny);
  const std::size_t j1 = index(std::floor((p.y + reach) / c.hy - 0.5), c.ny);
  const Code floor = c.q.at_least(marginal);
  // Taken 4 x 4 at a time, by the pyramid's maxima: a block is passed over when nothing in
  // it is above the floor, or when even its largest value could not fall this far away
  // (a candidate falls only within its value of the new circle's edge). Late in a fill most
  // of a reach is inside circles already placed.
  const std::size_t level = std::min<std::size_t>(2, c.tree.levels() - 1);
  const std::size_t side = std::size_t{1} << level;
  std::size_t lo_a = c.nx, hi_a = 0, lo_b = c.ny, hi_b = 0;  // what changed, to repair
  for (std::size_t by = j0 / side; by <= j1 / side; ++by) {
    const std::size_t b0 = std::max(j0, by * side), b1 = std::min(j1, by * side + side - 1);
    const double y0 = (static_cast<double>(b0) + 0.5) * c.hy - p.y;
    const double y1 = (static_cast<double>(b1) + 0.5) * c.hy - p.y;
    const double near_y = y0 > 0.0 ? y0 : (y1 < 0.0 ? -y1 : 0.0);
    for (std::size_t bx = i0 / side; bx <= i1 / side; ++bx) {
      const Code top = c.tree.block(level, bx, by);
      if (top < floor) continue;
      const std::size_t a0 = std::max(i0, bx * side), a1 = std::min(i1, bx * side + side - 1);
      const double x0 = (static_cast<double>(a0) + 0.5) * c.hx - p.x;
      const double x1 = (static_cast<double>(a1) + 0.5) * c.hx - p.x;
      const double near_x = x0 > 0.0 ? x0 : (x1 < 0.0 ? -x1 : 0.0);
      const double most = c.q.value(top) + placed.radius;
      if (near_x * near_x + near_y * near_y >= most * most) continue;
      for (std::size_t b = b0; b <= b1; ++b) {
        const double dy = (static_cast<double>(b) + 0.5) * c.hy - p.y;
        for (std::size_t a = a0; a <= a1; ++a) {
          Code& code = c.tree.at(a, b);
          if (code < floor) continue;
          const double dx = (static_cast<double>(a) + 0.5) * c.hx - p.x;
          const double lim = c.q.value(code) + placed.radius;
          const double d2 = dx * dx + dy * dy;
          if (d2 >= lim * lim) continue;
          const Code lowered = c.q.code(std::sqrt(d2) - placed.radius);
          if (lowered >= code) continue;
          code = lowered;
          lo_a = std::min(lo_a, a), hi_a = std::max(hi_a, a);
          lo_b = std::min(lo_b, b), hi_b = std::max(hi_b, b);
        }
      }
    }
  }
  if (lo_a <= hi_a) c.tree.refresh(lo_a, lo_b, hi_a, hi_b);
}

}  // namespace

std::vector<Proxy> fill(const LayoutInput& in, const std::vector<SampledCurve>& sampled,
                        OccupancyGrid& grid, const Regions& regions, Warnings& warnings) {
  const double gap = in.seeding.gap;
  // The largest and the least circle anywhere; each region's own are asked where one goes.
  const double cap = greatest_radius(in) + gap;
  const double need = least_radius(in) + gap;
  Candidates c = lattice_for(in, cap, warnings);
  Random rng(in.seed);
  const Symmetry symmetry(in);
  bound_by_canvas(c, in, grid, cap, symmetry.open_edges());
  bound_by_chains(c, in, sampled, grid, cap, symmetry);
  c.tree.refresh_all();

  const double tol = touch_tolerance(std::max({in.width, in.height, greatest_radius(in)}));
  // A circle of the minimum radius may fit between lattice points: candidates down to this
  // value are searched around before they are given up. Never below zero: a candidate
  // inside something is not searched around (that matters only when a huge canvas forced
  // the lattice coarser than half the minimum radius).
  const double marginal = std::max(0.0, need - 0.7072 * c.cell());
  const auto count = static_cast<std::size_t>(in.seeding.count());
  std::vector<Proxy> out;
  // At most one proxy per lattice cell of the minimum circle's area.
  out.reserve(std::min<std::size_t>(count, c.nx * c.ny / 12 + 1));
  while (out.size() < count) {
    if (c.q.value(c.tree.top()) < marginal) break;
    const auto [i, j] = c.tree.argmax(rng.next());
    const std::size_t k = j * c.nx + i;
    // In a density region the room that matters ends at its largest circle: the queries
    // look no further, and the candidate's value is at most that.
    const double reach =
        regions.any() ? std::min(cap, regions.max_radius(regions.at(c.point(i, j))) + gap) : cap;
    if (!c.is_measured(k)) {
      c.measured[k] = 1;
      const double room = grid.clearance(c.point(i, j), reach);
      c.set(i, j, std::min(c.value(i, j), regions.any() ? std::min(room, reach) : room));
      continue;
    }
    Spot s = best_spot(c, grid, i, j, reach, need);
    int region = -1;
    if (regions.any()) {
      // Moved into a region of larger circles: its room counted as far as they reach.
      region = regions.at(s.centre);
      const double there = std::min(cap, regions.max_radius(region) + gap);
      if (there > reach) s.room = grid.clearance(s.centre, there);
    }
    const double r = std::min(regions.max_radius(region), s.room - gap);
    if (r < regions.min_radius(region) - tol) {  // no room here after all: give it up
      c.set(i, j, -std::numeric_limits<double>::infinity());
      continue;
    }
    Proxy proxy;
    proxy.center = s.centre;
    proxy.radius = std::max(r, regions.min_radius(region));
    proxy.region = region;
    grid.add_circle(proxy.center, proxy.radius);
    out.push_back(proxy);
    lower_around(c, proxy, s.room, cap, marginal);
    // Its images, as obstacles in the grid and where their reach meets the lattice.
    symmetry.for_each_image(proxy.center, symmetry.margin() + proxy.radius,
                            [&](Vec2 q, const Isometry&) {
                              grid.add_circle(q, proxy.radius);
                              if (symmetry.distance_to_canvas(q) < proxy.radius + cap) {
                                Proxy image = proxy;
                                image.center = q;
                                lower_around(c, image, cap, cap, marginal);
                              }
                            });
  }
  if (out.size() == count && c.q.value(c.tree.top()) >= need) {
    warnings.push_back(Warning{
        "fill-bound",
        in.seeding.scatter_count
            ? "fill: stopped at scatter_count = " + std::to_string(count) +
                  " proxies with room left for more (leave scatter_count out to fill the canvas)"
            : "fill: stopped at the limit of " + std::to_string(count) +
                  " proxies with room left for more (raise radius.min)"});
  }
  return out;
}

}  // namespace flourish::detail
