// Seeding without the curve: the thesis's random scattering (5.2.3), best-candidate blue
// noise, and a dense fill that always places the largest free circle next.
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <limits>
#include <numbers>
#include <span>

#include "flourish/layout.hpp"
#include "random.hpp"
#include "tolerance.hpp"

namespace flourish {
namespace {

constexpr int kScatterRetries = 50;                        // thesis: fifty chances per seed
constexpr std::size_t kMaxLattice = std::size_t{1} << 24;  // fill candidates, at most

Vec2 random_point(detail::Random& rng, const LayoutInput& in) {
  const double x = rng.uniform(0.0, in.width);
  return {x, rng.uniform(0.0, in.height)};
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t = len2 > 0.0 ? std::clamp((ap.x * ab.x + ap.y * ab.y) / len2, 0.0, 1.0) : 0.0;
  const double dx = ap.x - t * ab.x, dy = ap.y - t * ab.y;
  return std::sqrt(dx * dx + dy * dy);
}

Proxy scattered(Vec2 c, double r) {
  Proxy p;
  p.center = c;
  p.radius = r;
  return p;
}

// Thesis scattering: a seed on the curve is drawn again (up to fifty times); a seed whose
// minimum-radius proxy does not fit is not drawn; otherwise it grows until it touches.
std::vector<Proxy> scatter_thesis(const LayoutInput& in, OccupancyGrid& grid, detail::Random& rng) {
  const double gap = in.seeding.gap;
  std::vector<Proxy> out;
  for (int k = 0; k < in.seeding.scatter_count; ++k) {
    Vec2 p{};
    bool found = false;
    for (int attempt = 0; attempt <= kScatterRetries && !found; ++attempt) {
      p = random_point(rng, in);
      found = grid.clearance_of(kStrokes, p, 0.0) >= 0.0;
    }
    if (!found) continue;
    const double room = grid.clearance(p, in.max_radius + gap) - gap;
    if (room < in.min_radius) continue;
    const Proxy proxy = scattered(p, std::min(in.max_radius, room));
    grid.add_circle(proxy.center, proxy.radius);
    out.push_back(proxy);
  }
  return out;
}

// Mitchell's best candidate: of `candidates` random points, keep the one farthest from
// everything placed so far.
std::vector<Proxy> scatter_blue_noise(const LayoutInput& in, OccupancyGrid& grid,
                                      detail::Random& rng) {
  const double gap = in.seeding.gap;
  const double reach = 4.0 * in.max_radius + gap;  // far enough to tell candidates apart
  std::vector<Proxy> out;
  for (int k = 0; k < in.seeding.scatter_count; ++k) {
    Vec2 best{};
    double best_room = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < in.seeding.candidates; ++j) {
      const Vec2 p = random_point(rng, in);
      const double room = grid.clearance(p, reach);
      if (room > best_room) {
        best_room = room;
        best = p;
      }
    }
    const double r = std::min(in.max_radius, best_room - gap);
    if (r < in.min_radius) continue;
    const Proxy proxy = scattered(best, r);
    grid.add_circle(proxy.center, proxy.radius);
    out.push_back(proxy);
  }
  return out;
}

// A max pyramid over the candidate lattice (a max-mipmap): level 0 holds the values, each
// level above the maximum of 2 x 2 cells below. The largest value is found in one descent,
// and lowering the values of a rectangle costs about 4/3 of its area to repair.
class MaxPyramid {
 public:
  MaxPyramid(std::size_t width, std::size_t height) {
    std::size_t w = width, h = height;
    for (;;) {
      levels_.push_back({w, h, std::vector<float>(w * h, -std::numeric_limits<float>::infinity())});
      if (w == 1 && h == 1) break;
      w = (w + 1) / 2;
      h = (h + 1) / 2;
    }
  }
  float& at(std::size_t i, std::size_t j) { return levels_[0].v[j * levels_[0].w + i]; }
  float at(std::size_t i, std::size_t j) const { return levels_[0].v[j * levels_[0].w + i]; }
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
  void refresh_all() { refresh(0, 0, levels_[0].w - 1, levels_[0].h - 1); }
  float top() const { return levels_.back().v[0]; }
  // Level-0 position of the largest value (the first in scan order among equals).
  std::pair<std::size_t, std::size_t> argmax() const {
    std::size_t x = 0, y = 0;
    for (std::size_t l = levels_.size() - 1; l > 0; --l) {
      const Level& below = levels_[l - 1];
      const float want = levels_[l].v[y * levels_[l].w + x];
      std::size_t bx = 2 * x, by = 2 * y;
      bool found = false;
      for (std::size_t dy = 0; dy < 2 && !found; ++dy) {
        for (std::size_t dx = 0; dx < 2 && !found; ++dx) {
          const std::size_t cx = 2 * x + dx, cy = 2 * y + dy;
          if (cx < below.w && cy < below.h && below.v[cy * below.w + cx] == want) {
            bx = cx, by = cy, found = true;
          }
        }
      }
      x = bx, y = by;
    }
    return {x, y};
  }

 private:
  struct Level {
    std::size_t w, h;
    std::vector<float> v;
  };
  static float max4(const Level& b, std::size_t x, std::size_t y) {
    float m = -std::numeric_limits<float>::infinity();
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

// Dense fill: the largest free circle next, until none of the minimum radius fits.
// Candidates sit on a lattice no coarser than half the minimum radius. A candidate's
// value is an upper bound of its clearance (canvas, raster and placed circles are exact;
// curves and polygons are measured the first time the candidate comes to the top), and a
// placed circle lowers the values around it directly, so a query is needed only when a
// candidate reaches the top for the first time.
std::vector<Proxy> fill(const LayoutInput& in, const std::vector<SampledCurve>& sampled,
                        OccupancyGrid& grid, Warnings& warnings) {
  const double gap = in.seeding.gap;
  const double cap = in.max_radius + gap;
  const double need = in.min_radius + gap;
  // check_layout_input keeps min_radius above 0; a step that still rounds to nothing would
  // never grow below, so it starts at a canvas at the least.
  double h = in.min_radius / 2.0;
  if (!(h > 0.0)) h = std::max(in.width, in.height);
  auto lattice = [&](double step) {
    return std::max(1.0, std::floor(in.width / step)) * std::max(1.0, std::floor(in.height / step));
  };
  if (lattice(h) > static_cast<double>(kMaxLattice)) {
    while (lattice(h) > static_cast<double>(kMaxLattice)) h *= 1.25;
    warnings.push_back(
        Warning{"fill-lattice-coarse", "fill: the canvas is large for radius " +
                                           format_number(in.min_radius, 6) + ": candidates are " +
                                           format_number(h, 6) + " apart instead of " +
                                           format_number(in.min_radius / 2.0, 6)});
  }
  const auto nx = static_cast<std::size_t>(std::max(1.0, std::floor(in.width / h)));
  const auto ny = static_cast<std::size_t>(std::max(1.0, std::floor(in.height / h)));
  const double hx = in.width / static_cast<double>(nx), hy = in.height / static_cast<double>(ny);
  auto point = [&](std::size_t i, std::size_t j) {
    return Vec2{(static_cast<double>(i) + 0.5) * hx, (static_cast<double>(j) + 0.5) * hy};
  };

  MaxPyramid tree(nx, ny);
  std::vector<std::uint8_t> measured(nx * ny, 0);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const Vec2 p = point(i, j);
      const double room = grid.clearance_of(kCanvasEdge | kRaster, p, cap);
      tree.at(i, j) = static_cast<float>(std::min(cap, room));
    }
  }
  // Strokes and polygons. Where the band they can reach is small against the lattice (the
  // usual case: fill circles are small), measure it now, exactly, run by run; otherwise
  // candidates are measured when they first come to the top, and tiles that no stroke or
  // polygon can reach are exact already.
  struct Chain {
    std::span<const Vec2> points;
    double half_width;
  };
  std::vector<Chain> chains;
  std::vector<std::vector<Vec2>> rings;
  for (std::size_t c = 0; c < in.curves.size(); ++c) {
    if (in.curves[c].obstacle) chains.push_back({sampled[c].polyline, in.curves[c].half_width});
  }
  if (in.no_draw_active) {
    for (const auto& polygon : in.no_draw) {
      if (polygon.size() < 3) continue;
      rings.emplace_back(polygon);
      rings.back().push_back(polygon.front());
    }
    for (const auto& ring : rings) chains.push_back({ring, 0.0});
  }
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
  double band = 0.0;  // candidate-segment distance evaluations an eager pass would take
  for_each_chunk([&](const Chain& chain, std::size_t s, std::size_t e, Vec2 lo, Vec2 hi) {
    const double pad = 2.0 * (cap + chain.half_width);
    band += (hi.x - lo.x + pad) * (hi.y - lo.y + pad) / (hx * hy) * static_cast<double>(e - s);
  });
  if (band <= 8.0 * static_cast<double>(nx * ny)) {
    std::fill(measured.begin(), measured.end(), 1);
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
          const Vec2 q = point(a, b);
          double d = std::numeric_limits<double>::infinity();
          for (std::size_t v = s; v < e; ++v)
            d = std::min(d, segment_distance(q, chain.points[v], chain.points[v + 1]));
          float& value = tree.at(a, b);
          value = std::min(value, static_cast<float>(d - chain.half_width));
        }
      }
    });
    // Polygon insides (even-odd), row by row.
    std::vector<double> xs;
    for (const auto& ring : rings) {
      for (std::size_t b = 0; b < ny; ++b) {
        const double y = (static_cast<double>(b) + 0.5) * hy;
        xs.clear();
        for (std::size_t v = 0; v + 1 < ring.size(); ++v) {
          const Vec2 p = ring[v], q = ring[v + 1];
          if ((p.y > y) != (q.y > y)) xs.push_back(p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y));
        }
        std::sort(xs.begin(), xs.end());
        for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
          const double a0 = std::max(0.0, std::ceil(xs[k] / hx - 0.5));
          const double a1 =
              std::min(static_cast<double>(nx) - 1.0, std::floor(xs[k + 1] / hx - 0.5));
          for (double a = a0; a <= a1; a += 1.0) tree.at(static_cast<std::size_t>(a), b) = -1.0f;
        }
      }
    }
  } else {
    constexpr std::size_t kTile = 8;
    for (std::size_t tj = 0; tj < ny; tj += kTile) {
      for (std::size_t ti = 0; ti < nx; ti += kTile) {
        const std::size_t i1 = std::min(nx, ti + kTile), j1 = std::min(ny, tj + kTile);
        const Vec2 lo = point(ti, tj), hi = point(i1 - 1, j1 - 1);
        const Vec2 mid = 0.5 * (lo + hi);
        const double reach = cap + 0.5 * std::hypot(hi.x - lo.x, hi.y - lo.y);
        if (grid.clearance_of(kStrokes | kPolygons, mid, reach) < reach) continue;
        for (std::size_t j = tj; j < j1; ++j) {
          std::fill(measured.begin() + static_cast<std::ptrdiff_t>(j * nx + ti),
                    measured.begin() + static_cast<std::ptrdiff_t>(j * nx + i1), 1);
        }
      }
    }
  }
  tree.refresh_all();

  const double tol = detail::touch_tolerance(std::max({in.width, in.height, in.max_radius}));
  // A circle of the minimum radius may fit between lattice points: candidates down to
  // this value are searched around before they are given up.
  // Never below zero: a candidate inside something is not searched around (that matters only
  // when a huge canvas forced the lattice coarser than half the minimum radius).
  const double marginal = std::max(0.0, need - 0.7072 * std::max(hx, hy));
  auto value = [&](std::size_t a, std::size_t b) { return static_cast<double>(tree.at(a, b)); };
  auto set_value = [&](std::size_t a, std::size_t b, double v) {
    tree.at(a, b) = static_cast<float>(v);
    tree.refresh(a, b, a, b);
  };
  // Whether a circle of the minimum radius could fit anywhere in lattice point (i, j)'s
  // cell, judged by the values around it: each is an upper bound of the clearance at its
  // point and clearance is 1-Lipschitz, so value + distance bounds it anywhere. Sampled on
  // a 5 x 5 grid over the cell, plus what the sampling can miss between samples.
  auto may_fit_near = [&](std::size_t i, std::size_t j) {
    const Vec2 q = point(i, j);
    const double slack = 0.1768 * std::max(hx, hy);
    for (int sy = -2; sy <= 2; ++sy) {
      for (int sx = -2; sx <= 2; ++sx) {
        const Vec2 x = q + Vec2{sx * 0.25 * hx, sy * 0.25 * hy};
        double bound = std::numeric_limits<double>::infinity();
        for (std::size_t b = j > 0 ? j - 1 : 0; b <= std::min(ny - 1, j + 1); ++b) {
          for (std::size_t a = i > 0 ? i - 1 : 0; a <= std::min(nx - 1, i + 1); ++a) {
            const Vec2 qn = point(a, b);
            const double dx = x.x - qn.x, dy = x.y - qn.y;
            bound = std::min(bound, value(a, b) + std::sqrt(dx * dx + dy * dy));
          }
        }
        if (bound + slack >= need) return true;
      }
    }
    return false;
  };
  std::vector<Proxy> out;
  // At most one proxy per lattice cell of the minimum circle's area.
  out.reserve(
      std::min<std::size_t>(static_cast<std::size_t>(in.seeding.scatter_count), nx * ny / 12 + 1));
  while (out.size() < static_cast<std::size_t>(in.seeding.scatter_count)) {
    if (static_cast<double>(tree.top()) < marginal) break;
    const auto [i, j] = tree.argmax();
    const std::size_t k = j * nx + i;
    if (!measured[k]) {
      measured[k] = 1;
      set_value(i, j, std::min<double>(tree.at(i, j), grid.clearance(point(i, j), cap)));
      continue;
    }
    Vec2 c = point(i, j);
    double room = grid.clearance(c, cap);
    if (room >= need) {
      // Refine: the vertex of a parabola through the neighbours, if it has more room.
      Vec2 shift{0.0, 0.0};
      if (i > 0 && i + 1 < nx) {
        const double l = value(i - 1, j), m = value(i, j), r = value(i + 1, j);
        const double d = l - 2.0 * m + r;
        if (d < 0.0) shift.x = std::clamp(0.5 * (l - r) / d, -0.5, 0.5) * hx;
      }
      if (j > 0 && j + 1 < ny) {
        const double u = value(i, j - 1), m = value(i, j), b = value(i, j + 1);
        const double d = u - 2.0 * m + b;
        if (d < 0.0) shift.y = std::clamp(0.5 * (u - b) / d, -0.5, 0.5) * hy;
      }
      if (shift != Vec2{0.0, 0.0}) {
        const Vec2 c2 = c + shift;
        const double room2 = grid.clearance(c2, cap);
        if (room2 > room) {
          c = c2;
          room = room2;
        }
      }
    } else if (may_fit_near(i, j)) {
      // Marginal: a pattern search around the lattice point for room of the minimum.
      // Sixteen directions: the room is the lower envelope of cones, and its ridges run
      // at any angle, so a coarse compass stalls on them.
      for (double step = 0.5 * std::max(hx, hy); step > 0.01 * std::max(hx, hy) && room < need;
           step *= 0.5) {
        for (int moves = 0, moved = 1; moved && room < need && moves < 64; ++moves) {
          moved = 0;
          for (int d = 0; d < 16; ++d) {
            const double a = d * (std::numbers::pi / 8.0);
            const Vec2 c2 = c + Vec2{std::cos(a), std::sin(a)} * step;
            const double room2 = grid.clearance(c2, cap);
            if (room2 > room) {
              c = c2;
              room = room2;
              moved = 1;
              break;
            }
          }
        }
      }
    }
    const double r = std::min(in.max_radius, room - gap);
    if (r < in.min_radius - tol) {  // no room here after all: give the candidate up
      set_value(i, j, -std::numeric_limits<double>::infinity());
      continue;
    }
    const Proxy proxy = scattered(c, std::max(r, in.min_radius));
    grid.add_circle(proxy.center, proxy.radius);
    out.push_back(proxy);
    // Lower the candidates this circle now limits: only those within cap of its edge.
    // Values are at most `room` now, so only candidates within room of its edge can fall.
    const double reach = proxy.radius + std::min(cap, room);
    const auto i0 = static_cast<std::size_t>(std::max(0.0, std::floor((c.x - reach) / hx)));
    const auto i1 =
        std::min(nx - 1, static_cast<std::size_t>(std::max(0.0, std::ceil((c.x + reach) / hx))));
    const auto j0 = static_cast<std::size_t>(std::max(0.0, std::floor((c.y - reach) / hy)));
    const auto j1 =
        std::min(ny - 1, static_cast<std::size_t>(std::max(0.0, std::ceil((c.y + reach) / hy))));
    for (std::size_t b = j0; b <= j1; ++b) {
      const double dy = (static_cast<double>(b) + 0.5) * hy - c.y;
      for (std::size_t a = i0; a <= i1; ++a) {
        float& v = tree.at(a, b);
        if (static_cast<double>(v) < marginal) continue;
        const double dx = (static_cast<double>(a) + 0.5) * hx - c.x;
        const double lim = static_cast<double>(v) + proxy.radius;
        const double d2 = dx * dx + dy * dy;
        if (d2 >= lim * lim) continue;
        v = static_cast<float>(std::sqrt(d2) - proxy.radius);
      }
    }
    tree.refresh(i0, j0, i1, j1);
  }
  return out;
}

}  // namespace

std::vector<Proxy> scatter(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                           OccupancyGrid& grid, Warnings& warnings) {
  detail::Random rng(input.seed ^ detail::kScatterStream);
  switch (input.seeding.mode) {
    case SeedingMode::scatter:
      return scatter_thesis(input, grid, rng);
    case SeedingMode::blue_noise:
      return scatter_blue_noise(input, grid, rng);
    case SeedingMode::fill:
      return fill(input, sampled, grid, warnings);
    case SeedingMode::curve:
      break;
  }
  return {};
}

}  // namespace flourish
