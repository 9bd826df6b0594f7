// Seeding without the curve: the thesis's random scattering (5.2.3), best-candidate blue
// noise, and a dense fill that always places the largest free circle next.
#include <algorithm>
#include <cmath>
#include <limits>

#include "flourish/layout.hpp"
#include "random.hpp"
#include "tolerance.hpp"

namespace flourish {
namespace {

constexpr int kScatterRetries = 50;                 // thesis: fifty chances per seed
constexpr std::size_t kMaxLattice = std::size_t{1} << 24;  // fill candidates, at most

Vec2 random_point(detail::Random& rng, const LayoutInput& in) {
  const double x = rng.uniform(0.0, in.width);
  return {x, rng.uniform(0.0, in.height)};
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
      found = grid.stroke_clearance(p, 0.0) >= 0.0;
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

// A max tree over the candidate lattice: the largest value and where it is, kept up to
// date as values fall.
class MaxTree {
 public:
  explicit MaxTree(std::size_t n) : size_(1) {
    while (size_ < n) size_ <<= 1;
    t_.assign(2 * size_, -std::numeric_limits<float>::infinity());
  }
  float& leaf(std::size_t i) { return t_[size_ + i]; }
  float leaf(std::size_t i) const { return t_[size_ + i]; }
  void build() {
    for (std::size_t i = size_ - 1; i >= 1; --i) t_[i] = std::max(t_[2 * i], t_[2 * i + 1]);
  }
  // Recomputes the ancestors of leaves [lo, hi].
  void refresh(std::size_t lo, std::size_t hi) {
    lo += size_;
    hi += size_;
    while (lo > 1) {
      lo >>= 1;
      hi >>= 1;
      for (std::size_t i = lo; i <= hi; ++i) t_[i] = std::max(t_[2 * i], t_[2 * i + 1]);
    }
  }
  float top() const { return t_[1]; }
  std::size_t argmax() const {
    std::size_t i = 1;
    while (i < size_) i = t_[2 * i] >= t_[2 * i + 1] ? 2 * i : 2 * i + 1;
    return i - size_;
  }

 private:
  std::size_t size_;
  std::vector<float> t_;
};

// Dense fill: the largest free circle next, until none of the minimum radius fits.
// Candidates sit on a lattice no coarser than half the minimum radius. A candidate's
// value is an upper bound of its clearance (canvas, raster and placed circles are exact;
// curves and polygons are measured the first time the candidate comes to the top), and a
// placed circle lowers the values around it directly, so a query is needed only when a
// candidate reaches the top for the first time.
std::vector<Proxy> fill(const LayoutInput& in, OccupancyGrid& grid, std::vector<std::string>& warnings) {
  const double gap = in.seeding.gap;
  const double cap = in.max_radius + gap;
  const double need = in.min_radius + gap;
  double h = in.min_radius / 2.0;
  auto lattice = [&](double step) {
    return std::max(1.0, std::floor(in.width / step)) * std::max(1.0, std::floor(in.height / step));
  };
  if (lattice(h) > static_cast<double>(kMaxLattice)) {
    while (lattice(h) > static_cast<double>(kMaxLattice)) h *= 1.25;
    warnings.push_back("fill: the canvas is large for radius " + std::to_string(in.min_radius) +
                       ": candidates are " + std::to_string(h) + " apart instead of " +
                       std::to_string(in.min_radius / 2.0));
  }
  const auto nx = static_cast<std::size_t>(std::max(1.0, std::floor(in.width / h)));
  const auto ny = static_cast<std::size_t>(std::max(1.0, std::floor(in.height / h)));
  const double hx = in.width / static_cast<double>(nx), hy = in.height / static_cast<double>(ny);
  auto point = [&](std::size_t i, std::size_t j) {
    return Vec2{(static_cast<double>(i) + 0.5) * hx, (static_cast<double>(j) + 0.5) * hy};
  };

  MaxTree tree(nx * ny);
  std::vector<std::uint8_t> measured(nx * ny, 0);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const Vec2 p = point(i, j);
      const double canvas = std::min({p.x, in.width - p.x, p.y, in.height - p.y});
      tree.leaf(j * nx + i) = static_cast<float>(std::min(cap, canvas));
    }
  }
  tree.build();

  const double tol = detail::touch_tolerance(std::max({in.width, in.height, in.max_radius}));
  // A circle of the minimum radius may fit between lattice points: candidates down to
  // this value are searched around before they are given up.
  const double marginal = need - 0.7072 * std::max(hx, hy);
  auto value = [&](std::size_t a, std::size_t b) { return static_cast<double>(tree.leaf(b * nx + a)); };
  auto set_value = [&](std::size_t k, double v) {
    tree.leaf(k) = static_cast<float>(v);
    tree.refresh(k, k);
  };
  std::vector<Proxy> out;
  while (out.size() < static_cast<std::size_t>(in.seeding.scatter_count)) {
    if (static_cast<double>(tree.top()) < marginal) break;
    const std::size_t k = tree.argmax();
    const std::size_t i = k % nx, j = k / nx;
    if (!measured[k]) {
      measured[k] = 1;
      set_value(k, std::min<double>(tree.leaf(k), grid.clearance(point(i, j), cap)));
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
    } else {
      // Marginal: a pattern search around the lattice point for room of the minimum.
      static constexpr Vec2 kDirections[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                              {0.7071067811865476, 0.7071067811865476},
                                              {-0.7071067811865476, 0.7071067811865476},
                                              {0.7071067811865476, -0.7071067811865476},
                                              {-0.7071067811865476, -0.7071067811865476}};
      for (double step = 0.5 * std::max(hx, hy); step > 0.05 * std::max(hx, hy) && room < need;
           step *= 0.5) {
        for (bool moved = true; moved && room < need;) {
          moved = false;
          for (const Vec2& d : kDirections) {
            const Vec2 c2 = c + d * step;
            const double room2 = grid.clearance(c2, cap);
            if (room2 > room) {
              c = c2;
              room = room2;
              moved = true;
              break;
            }
          }
        }
      }
    }
    const double r = std::min(in.max_radius, room - gap);
    if (r < in.min_radius - tol) {  // no room here after all: give the candidate up
      set_value(k, -std::numeric_limits<double>::infinity());
      continue;
    }
    const Proxy proxy = scattered(c, std::max(r, in.min_radius));
    grid.add_circle(proxy.center, proxy.radius);
    out.push_back(proxy);
    // Lower the candidates this circle now limits: only those within cap of its edge.
    // Values are at most `room` now, so only candidates within room of its edge can fall.
    const double reach = proxy.radius + std::min(cap, room);
    const auto i0 = static_cast<std::size_t>(std::max(0.0, std::floor((c.x - reach) / hx)));
    const auto i1 = std::min(nx - 1, static_cast<std::size_t>(std::max(0.0, std::ceil((c.x + reach) / hx))));
    const auto j0 = static_cast<std::size_t>(std::max(0.0, std::floor((c.y - reach) / hy)));
    const auto j1 = std::min(ny - 1, static_cast<std::size_t>(std::max(0.0, std::ceil((c.y + reach) / hy))));
    for (std::size_t b = j0; b <= j1; ++b) {
      const double dy = (static_cast<double>(b) + 0.5) * hy - c.y;
      for (std::size_t a = i0; a <= i1; ++a) {
        float& v = tree.leaf(b * nx + a);
        if (static_cast<double>(v) < need) continue;
        const double dx = (static_cast<double>(a) + 0.5) * hx - c.x;
        const double lim = static_cast<double>(v) + proxy.radius;
        const double d2 = dx * dx + dy * dy;
        if (d2 >= lim * lim) continue;
        v = static_cast<float>(std::sqrt(d2) - proxy.radius);
      }
      tree.refresh(b * nx + i0, b * nx + i1);
    }
  }
  return out;
}

}  // namespace

std::vector<Proxy> scatter(const LayoutInput& input, OccupancyGrid& grid,
                           std::vector<std::string>& warnings) {
  detail::Random rng(input.seed ^ detail::kScatterStream);
  switch (input.seeding.mode) {
    case SeedingMode::scatter:
      return scatter_thesis(input, grid, rng);
    case SeedingMode::blue_noise:
      return scatter_blue_noise(input, grid, rng);
    case SeedingMode::fill:
      return fill(input, grid, warnings);
    case SeedingMode::curve:
      break;
  }
  return {};
}

}  // namespace flourish
