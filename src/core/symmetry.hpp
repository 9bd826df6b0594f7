// A layout's symmetry (SymmetryOptions) as the seeding uses it: the maps whose images of the
// canvas come near it, the obstacles they add, and the images of a placed disc. Private to
// src/core/.
#pragma once

#include <array>
#include <vector>

#include "flourish/layout.hpp"

namespace flourish::detail {

class Symmetry {
 public:
  explicit Symmetry(const LayoutInput& input);

  bool active() const { return !maps_.empty() || !blocked_.empty(); }
  // The maps (no identity) whose image of the canvas comes within margin() of it.
  const std::vector<Isometry>& maps() const { return maps_; }
  // Those whose image of the canvas comes within a curve's stroke of it: what the curves are
  // drawn under (Layout::symmetry).
  const std::vector<Isometry>& drawn_maps() const { return drawn_; }
  // The canvas edges across which the pattern repeats, and how far beyond them the grid
  // must hold images.
  OpenEdges open_edges() const { return open_; }
  double margin() const { return margin_; }

  // Where a proxy's own image would meet it: mirror lines (a proxy may touch them, its image
  // then touches it), segments within the margin. (Half-turn centres too, in the grid only.)
  const std::vector<std::array<Vec2, 2>>& fixed_lines() const { return lines_; }
  // Parts of the canvas whose images fall outside it (a mirror off the canvas's centre):
  // nothing may grow there, or its image would be cut off by the page. Rectangles.
  const std::vector<std::vector<Vec2>>& blocked() const { return blocked_; }

  // Calls f(image) for each image of p under maps() that lies within `reach` of the canvas.
  template <class F>
  void for_each_image(Vec2 p, double reach, F&& f) const {
    for (const Isometry& g : maps_) {
      const Vec2 q = g(p);
      if (distance_to_canvas(q) <= reach) f(q, g);
    }
  }
  // Adds the disc and its images (those the grid can need) to `grid`.
  void add_disc(OccupancyGrid& grid, Vec2 center, double radius) const;
  // Everything the symmetry adds to a grid before seeding: the images of the obstacle curves,
  // of the active no-draw polygons and of the focal elements, the fixed lines and points,
  // the blocked parts; and the raster, made symmetric (call instead of grid.set_raster). The
  // panel's outlines are panel_outlines().
  void add_obstacles(const LayoutInput& input, const std::vector<SampledCurve>& sampled,
                     OccupancyGrid& grid) const;
  // The images of the no-draw polygons that come near the canvas, for the fill's lattice and
  // the polygon budget.
  std::vector<std::vector<Vec2>> polygon_images(
      const std::vector<std::vector<Vec2>>& polygons) const;
  // A panel's outline (LayoutInput::panel) and its images under every map: the ornament stays
  // inside each. None without a panel (or with an index past `sampled`).
  std::vector<std::vector<Vec2>> panel_outlines(const LayoutInput& input,
                                                const std::vector<SampledCurve>& sampled) const;
  // Runs of `polyline`'s image under g that come within the margin of the canvas.
  std::vector<std::vector<Vec2>> polyline_images(const std::vector<Vec2>& polyline,
                                                 double half_width) const;

  // Appends to `proxies` the images of each (under every map) that meet the canvas, and with
  // a repeat drops those of the originals that do not. A focal element's image that would
  // overlap it (it stands across a mirror line) is left out.
  void expand(std::vector<Proxy>& proxies) const;

  // Distance from p to the canvas rectangle (0 inside).
  double distance_to_canvas(Vec2 p) const;
  // Whether an element on a proxy at `center` of radius r may show on the canvas: its
  // drawing reaches past the proxy (a square fit's corners, a standing stem), so up to half
  // its radius beyond it. With a repeat, expand() keeps what shows and only that.
  bool shows(Vec2 center, double r) const { return distance_to_canvas(center) < 1.5 * r; }
  // The shift of the repeat's lattice that brings p onto the canvas (none without a repeat,
  // or on an axis that does not repeat).
  Vec2 wrap(Vec2 p) const;

 private:
  double width_, height_;
  double margin_ = 0.0;
  OpenEdges open_;
  std::vector<Isometry> maps_;
  std::vector<Isometry> drawn_;
  std::vector<std::array<Vec2, 2>> lines_;
  std::vector<Vec2> points_;
  std::vector<std::vector<Vec2>> blocked_;
};

}  // namespace flourish::detail
