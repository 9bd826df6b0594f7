// The thesis's pixel-buffer layout (5.2.2, 5.2.3). Straightforward on purpose: one pixel
// per radius step, every covered pixel tested at every step. Only the scan itself is done
// row by row (the covered columns of a row are found directly rather than by testing every
// pixel of the bounding box), which gives exactly the same answer.
#include "thesis_reference.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "splitmix.hpp"

namespace flourish::reference {
namespace {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  double t = len2 > 0.0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ab.x), p.y - (a.y + t * ab.y));
}

// The reference's own generator; it need not match flourish's.
using Random = testing::SplitMix;

constexpr int kScatterRetries = 50;  // thesis: fifty chances per seed

}  // namespace

ImageBuffer::ImageBuffer(int width, int height)
    : width_(width),
      height_(height),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0) {
  assert(width > 0 && height > 0);
}

Pixel ImageBuffer::at(int i, int j) const {
  if (i < 0 || j < 0 || i >= width_ || j >= height_) return Pixel::nodraw;
  return static_cast<Pixel>(pixels_[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
                                    static_cast<std::size_t>(i)]);
}

std::size_t ImageBuffer::count(Pixel value) const {
  return static_cast<std::size_t>(
      std::count(pixels_.begin(), pixels_.end(), static_cast<std::uint8_t>(value)));
}

void ImageBuffer::draw_stroke(std::span<const Vec2> polyline, double half_width) {
  if (polyline.empty()) return;
  const std::size_t segments = polyline.size() == 1 ? 1 : polyline.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2 a = polyline[s];
    const Vec2 b = polyline.size() == 1 ? a : polyline[s + 1];
    const double x0 = std::min(a.x, b.x) - half_width, x1 = std::max(a.x, b.x) + half_width;
    const double y0 = std::min(a.y, b.y) - half_width, y1 = std::max(a.y, b.y) + half_width;
    // Pixels whose centres lie in the box: i + 0.5 in [x0, x1].
    const int i0 = std::max(0, static_cast<int>(std::ceil(x0 - 0.5)));
    const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(x1 - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil(y0 - 0.5)));
    const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(y1 - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        if (segment_distance({i + 0.5, j + 0.5}, a, b) <= half_width) {
          pixels_[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
                  static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(Pixel::curve);
        }
      }
    }
  }
}

void ImageBuffer::draw_polygon(std::span<const Vec2> polygon) {
  if (polygon.size() < 3) return;
  std::vector<double> xs;
  for (int j = 0; j < height_; ++j) {
    const double yc = j + 0.5;
    xs.clear();
    for (std::size_t e = 0; e < polygon.size(); ++e) {
      const Vec2 a = polygon[e], b = polygon[(e + 1) % polygon.size()];
      if ((a.y > yc) == (b.y > yc)) continue;  // half-open: each vertex counted once
      xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Centres i + 0.5 in [xs[k], xs[k+1]).
      const int i0 = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int i1 = std::min(width_ - 1, static_cast<int>(std::ceil(xs[k + 1] - 0.5)) - 1);
      for (int i = i0; i <= i1; ++i) {
        auto& p = pixels_[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
                          static_cast<std::size_t>(i)];
        if (p == static_cast<std::uint8_t>(Pixel::empty)) {
          p = static_cast<std::uint8_t>(Pixel::nodraw);
        }
      }
    }
  }
}

bool ImageBuffer::row_span(Vec2 centre, double reach, int j, int& lo, int& hi) {
  const double dy = j + 0.5 - centre.y;
  const double r2 = reach * reach;
  if (dy * dy >= r2) return false;
  auto inside = [&](int i) {
    const double dx = i + 0.5 - centre.x;
    return dx * dx + dy * dy < r2;
  };
  const double half = std::sqrt(r2 - dy * dy);
  lo = static_cast<int>(std::floor(centre.x - half - 0.5)) + 1;
  hi = static_cast<int>(std::ceil(centre.x + half - 0.5)) - 1;
  // The square root may be off by rounding: settle the ends with the exact test.
  while (inside(lo - 1)) --lo;
  while (lo <= hi && !inside(lo)) ++lo;
  while (inside(hi + 1)) ++hi;
  while (hi >= lo && !inside(hi)) --hi;
  return lo <= hi;
}

void ImageBuffer::draw_disc(Vec2 centre, double radius) {
  const int j0 = std::max(0, static_cast<int>(std::floor(centre.y - radius - 0.5)));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::ceil(centre.y + radius - 0.5)));
  for (int j = j0; j <= j1; ++j) {
    int lo = 0, hi = -1;
    if (!row_span(centre, radius, j, lo, hi)) continue;
    lo = std::max(lo, 0);
    hi = std::min(hi, width_ - 1);
    for (int i = lo; i <= hi; ++i) {
      pixels_[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) +
              static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(Pixel::proxy);
    }
  }
}

bool ImageBuffer::intersects(Vec2 centre, double reach) const {
  const int j0 = static_cast<int>(std::floor(centre.y - reach - 0.5));
  const int j1 = static_cast<int>(std::ceil(centre.y + reach - 0.5));
  for (int j = j0; j <= j1; ++j) {
    int lo = 0, hi = -1;
    if (!row_span(centre, reach, j, lo, hi)) continue;
    if (j < 0 || j >= height_ || lo < 0 || hi >= width_) return true;  // off the canvas
    const std::uint8_t* row = pixels_.data() + static_cast<std::size_t>(j) * width_;
    for (int i = lo; i <= hi; ++i) {
      if (row[i] != 0) return true;
    }
  }
  return false;
}

ImageBuffer load_buffer(const LayoutInput& input, const std::vector<SampledCurve>& sampled) {
  ImageBuffer buffer(static_cast<int>(std::ceil(input.width)),
                     static_cast<int>(std::ceil(input.height)));
  for (std::size_t c = 0; c < input.curves.size() && c < sampled.size(); ++c) {
    if (input.curves[c].obstacle) {
      buffer.draw_stroke(sampled[c].polyline, input.curves[c].half_width);
    }
  }
  if (input.no_draw_active) {
    for (const auto& polygon : input.no_draw) buffer.draw_polygon(polygon);
  }
  return buffer;
}

std::vector<Proxy> seed_along_curve(const LayoutInput& input,
                                    const std::vector<SampledCurve>& sampled, ImageBuffer& buffer) {
  const double gap = input.seeding.gap;
  const bool hug = input.seeding.hug_curve;
  std::vector<Proxy> proxies;
  for (std::size_t ci = 0; ci < input.curves.size() && ci < sampled.size(); ++ci) {
    // A hidden curve is no obstacle: its proxies grow from the curve line itself.
    const double hw = input.curves[ci].obstacle ? input.curves[ci].half_width : 0.0;
    for (std::size_t i = 0; i < sampled[ci].size(); ++i) {
      const Sample s = sampled[ci].sample(i);
      const Vec2 n = s.side == Side::left ? s.foot_normal : -s.foot_normal;
      double r = input.max_radius;
      Vec2 c = s.foot + n * (r + hw + gap);
      bool placed = false;
      while (r >= input.min_radius) {
        if (!buffer.intersects(c, r + gap)) {
          placed = true;
          break;
        }
        r -= 1.0;
        if (hug) c = s.foot + n * (r + hw + gap);
      }
      if (!placed) continue;
      buffer.draw_disc(c, r);
      Proxy p;
      p.center = c;
      p.radius = r;
      p.side = s.side;
      p.curve = static_cast<int>(ci);
      p.foot = s.foot;
      p.tangent = hug || r == input.max_radius;
      proxies.push_back(p);
    }
  }
  return proxies;
}

std::vector<Proxy> scatter(const LayoutInput& input, ImageBuffer& buffer) {
  const double gap = input.seeding.gap;
  const double min_r = input.min_radius, max_r = input.max_radius;
  Random rng(input.seed);
  std::vector<Proxy> proxies;
  for (int k = 0; k < input.seeding.count(); ++k) {
    int x = 0, y = 0;
    bool found = false;
    for (int attempt = 0; attempt <= kScatterRetries && !found; ++attempt) {
      x = rng.below(buffer.width());
      y = rng.below(buffer.height());
      found = buffer.at(x, y) != Pixel::curve;
    }
    if (!found) continue;
    const Vec2 c{x + 0.5, y + 0.5};
    double r = min_r;
    if (buffer.intersects(c, r + gap)) continue;
    while (r < max_r) {
      const double next = std::min(r + 1.0, max_r);
      if (buffer.intersects(c, next + gap)) break;
      r = next;
    }
    buffer.draw_disc(c, r);
    Proxy p;
    p.center = c;
    p.radius = r;
    proxies.push_back(p);
  }
  return proxies;
}

std::vector<Proxy> layout(const LayoutInput& input) {
  const std::vector<SampledCurve> sampled = sample_curves(input);
  ImageBuffer buffer = load_buffer(input, sampled);
  switch (input.seeding.mode) {
    case SeedingMode::curve:
      return seed_along_curve(input, sampled, buffer);
    case SeedingMode::scatter:
      return scatter(input, buffer);
    case SeedingMode::blue_noise:
    case SeedingMode::fill:
      break;
  }
  return {};
}

}  // namespace flourish::reference
