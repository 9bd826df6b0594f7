// The occupancy grid: what is already taken on the canvas, as a signed distance.
// Analytic obstacles (curve strokes, placed circles, even-odd no-draw polygons, the canvas
// rectangle) are answered exactly; a raster coverage mask (imported artwork) is answered
// conservatively, never reporting more room than there is and at most one raster cell less.
// Queries cost the same with ten obstacles or a million: obstacles live in a uniform bucket
// grid and a query only looks at buckets that can hold its answer. GLM only, no I/O.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "flourish/geometry.hpp"

namespace flourish {

// A coverage mask laid over the canvas: cell (i, j) covers
// [origin.x + i*cell, origin.x + (i+1)*cell) x [origin.y + j*cell, ...). Any cell with
// coverage above zero is taken whole.
struct CoverageMask {
  int width = 0;
  int height = 0;
  double cell = 1.0;  // canvas units per cell, > 0
  Vec2 origin{};
  std::vector<std::uint8_t> coverage;  // row-major, width * height, 0 = empty
};

// Kinds of obstacle, to ask about some of them only.
enum ObstacleKind : unsigned {
  kStrokes = 1u,
  kCircles = 2u,
  kPolygons = 4u,
  kRaster = 8u,
  kCanvasEdge = 16u,
  kAllObstacles = 31u,
};

// Canvas edges that are not obstacles: a band's left and right (x), or all four of a
// wallpaper tile's, across which the ornament repeats. The grid then also holds what lies
// up to `margin` beyond them (the images of what is near the other edge).
struct OpenEdges {
  bool x = false;
  bool y = false;
  double margin = 0.0;  // >= 0, canvas units
};

class OccupancyGrid {
 public:
  // `bucket_size` is the side of one index bucket in canvas units: a size near the typical
  // query radius is fastest; any positive value gives the same answers. Every function that
  // takes geometry throws InputError (file "occupancy grid") for a size, radius or point that
  // is not finite and in range, rather than indexing with it.
  OccupancyGrid(double width, double height, double bucket_size);
  ~OccupancyGrid();
  OccupancyGrid(OccupancyGrid&&) noexcept;
  OccupancyGrid& operator=(OccupancyGrid&&) noexcept;

  // Empties the grid and gives it a new canvas and bucket size, keeping its memory for what
  // is added next: the same grid as OccupancyGrid(width, height, bucket_size).
  void reset(double width, double height, double bucket_size);
  // The same with open edges: the canvas edge is an obstacle only on the axes not open.
  void reset(double width, double height, double bucket_size, OpenEdges open);

  // A stroke: every point within `half_width` of the polyline is taken.
  void add_polyline(std::span<const Vec2> points, double half_width);
  void add_circle(Vec2 center, double radius);
  // An even-odd polygon (self-intersections allowed); its inside is taken. Closed implicitly.
  void add_polygon(std::span<const Vec2> points);
  // A boundary: everything outside the even-odd polygon is taken, so that the ornament grows
  // inside a shape (a panel: a heart, a shield, a label) instead of the canvas rectangle.
  void add_boundary(std::span<const Vec2> points);
  void set_raster(const CoverageMask& mask);

  // Signed distance from p to the nearest taken point: negative inside an obstacle or
  // outside the canvas. Exact for analytic obstacles (to rounding).
  double clearance(Vec2 p) const;
  // The same, but only looks as far as `limit`: the answer is exact when it is below
  // `limit`, and otherwise some value >= limit. Deep inside a polygon (farther than `limit`
  // from its edges) it is negative but may be nearer zero than the truth. This is what makes
  // queries local.
  double clearance(Vec2 p, double limit) const;
  // Whether a circle fits without overlapping anything: clearance(center) >= radius.
  bool is_free(Vec2 center, double radius) const;
  // How far a disc can grow from a point: the largest r in [0, limit] such that the disc of
  // radius r + gap centred at base + direction * r (unit direction) overlaps nothing.
  // These discs are nested (each holds the smaller ones), so everything below the answer
  // fits too. Exact for analytic obstacles; with a raster, conservative as clearance is.
  // Negative when not even r = 0 fits. Once the answer is known to be below `floor` the
  // search stops and returns some value below it.
  double growth_limit(Vec2 base, Vec2 direction, double gap, double limit,
                      double floor = 0.0) const;

  // The same as clearance(p, limit), counting only the obstacles of the given kinds (an
  // ObstacleKind bit set); +infinity when none is within `limit`.
  double clearance_of(unsigned kinds, Vec2 p, double limit) const;

  // The polygons whose even-odd inside holds p, into `out` in increasing order: add_polygon's
  // and add_boundary's (of three points or more), numbered from 0 in the order added. Exact
  // (to rounding) for p on the canvas or within its open edges' margin.
  void polygons_at(Vec2 p, std::vector<std::uint32_t>& out) const;

  std::size_t obstacle_count() const;

 private:
  void add_region(std::span<const Vec2> points, bool outside);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flourish
