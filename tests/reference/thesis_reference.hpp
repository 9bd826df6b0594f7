// The thesis's own algorithm (Anderson 2007, 5.2.2 and 5.2.3), kept under tests/ as an oracle
// for flourish's layout and as the baseline of its benchmarks. Never part of the library.
//
// Everything is tested against a pixel image buffer, one byte per pixel, as the thesis tested
// against pixels read back from its OpenGL window: the curve stroke, the no-draw regions and
// every placed proxy are drawn into it, and a proxy intersects when any pixel whose centre it
// covers is taken (or lies outside the canvas). Seeding along the curve shrinks a proxy one
// pixel at a time from the largest radius; scattering grows one from the smallest radius one
// pixel at a time. The curve geometry (samples, feet, foot normals, obstacle polyline) is
// flourish's own, from flourish::sample_curves, so both see the same curve.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "flourish/curve.hpp"
#include "flourish/geometry.hpp"
#include "flourish/layout.hpp"

namespace flourish::reference {

enum class Pixel : std::uint8_t { empty = 0, curve = 1, proxy = 2, nodraw = 3 };

// Pixel (i, j) covers [i, i+1) x [j, j+1) in canvas units; its centre is (i + 0.5, j + 0.5).
class ImageBuffer {
 public:
  ImageBuffer(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // Pixels outside the canvas read as taken (Pixel::nodraw).
  Pixel at(int i, int j) const;
  std::size_t count(Pixel value) const;

  // Every pixel whose centre is within `half_width` of the polyline becomes a curve pixel.
  void draw_stroke(std::span<const Vec2> polyline, double half_width);
  // Every pixel whose centre is inside the polygon (even-odd, closed implicitly) is no-draw.
  void draw_polygon(std::span<const Vec2> polygon);
  // Every pixel whose centre p has |p - centre| < radius becomes a proxy pixel.
  void draw_disc(Vec2 centre, double radius);

  // Whether any pixel whose centre p has |p - centre| < reach is taken or off the canvas.
  bool intersects(Vec2 centre, double reach) const;

 private:
  // The pixel columns [lo, hi] of row j whose centres are within `reach` of `centre`;
  // false when the row has none.
  static bool row_span(Vec2 centre, double reach, int j, int& lo, int& hi);

  int width_, height_;
  std::vector<std::uint8_t> pixels_;  // row-major
};

// The buffer loaded as in 5.2.2: the stroke of every curve that is an obstacle, and the
// no-draw polygons when they are active. The canvas is ceil(width) x ceil(height) pixels.
ImageBuffer load_buffer(const LayoutInput& input, const std::vector<SampledCurve>& sampled);

// Seeding along the curve (5.2.3): for each sample in order, a proxy starts at max_radius,
// its centre max_radius (plus the curve's half-width and the gap) from the sample's foot
// along the foot normal of its side; while it intersects, its radius drops by one pixel and
// (hug_curve) its centre moves back along the normal to stay tangent, or (not hug_curve)
// stays put. A proxy whose radius falls below min_radius is skipped. Placed proxies are drawn.
std::vector<Proxy> seed_along_curve(const LayoutInput& input,
                                    const std::vector<SampledCurve>& sampled, ImageBuffer& buffer);

// Scattering (5.2.3): scatter_count seeds at random pixels, each drawn again up to fifty
// times while it lands on a curve pixel; a proxy of min_radius at the pixel's centre is
// skipped if it intersects, else grows one pixel at a time while the next radius is free, up
// to max_radius. The random generator is the reference's own (seeded by input.seed).
std::vector<Proxy> scatter(const LayoutInput& input, ImageBuffer& buffer);

// The whole reference layout for input.seeding.mode curve or scatter (other modes have no
// thesis counterpart and give no proxies): samples, buffer, seeding. No balancing or mapping.
std::vector<Proxy> layout(const LayoutInput& input);

}  // namespace flourish::reference
