// Repeats and symmetries: each group as its cosets on the canvas's rectangle, composed with
// the lattice's shifts near the canvas; what they add to the grid; the images in the result.
#include "symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <span>
#include <string_view>

#include "flourish/limits.hpp"
#include "regions.hpp"

namespace flourish {
namespace {

// A coset representative on the canvas's rectangle: x -> sx x + tx W, y -> sy y + ty H. Every
// group here has a rectangular lattice, so each linear part is diagonal.
struct Op {
  int sx, sy;
  double tx, ty;
};

struct GroupInfo {
  SymmetryGroup group;
  const char* name;
  bool frieze, wallpaper;
  std::vector<Op> ops;  // the identity first
};

// Wallpaper groups in the International Tables' standard setting (fractions of the cell);
// frieze groups with their horizontal mirror or glide axis on the band's middle line
// (y -> H - y) and their vertical mirrors and half turns at x = 0 and W / 4 or W / 2.
const std::vector<GroupInfo>& groups() {
  static const std::vector<GroupInfo> table = {
      {SymmetryGroup::p1, "p1", true, true, {{1, 1, 0, 0}}},
      {SymmetryGroup::p2, "p2", true, true, {{1, 1, 0, 0}, {-1, -1, 0, 0}}},
      {SymmetryGroup::pm, "pm", false, true, {{1, 1, 0, 0}, {-1, 1, 0, 0}}},
      {SymmetryGroup::pg, "pg", false, true, {{1, 1, 0, 0}, {-1, 1, 0, 0.5}}},
      {SymmetryGroup::cm,
       "cm",
       false,
       true,
       {{1, 1, 0, 0}, {-1, 1, 0, 0}, {1, 1, 0.5, 0.5}, {-1, 1, 0.5, 0.5}}},
      {SymmetryGroup::pmm,
       "pmm",
       false,
       true,
       {{1, 1, 0, 0}, {-1, -1, 0, 0}, {-1, 1, 0, 0}, {1, -1, 0, 0}}},
      {SymmetryGroup::pmg,
       "pmg",
       false,
       true,
       {{1, 1, 0, 0}, {-1, -1, 0, 0}, {-1, 1, 0.5, 0}, {1, -1, 0.5, 0}}},
      {SymmetryGroup::pgg,
       "pgg",
       false,
       true,
       {{1, 1, 0, 0}, {-1, -1, 0, 0}, {-1, 1, 0.5, 0.5}, {1, -1, 0.5, 0.5}}},
      {SymmetryGroup::cmm,
       "cmm",
       false,
       true,
       {{1, 1, 0, 0},
        {-1, -1, 0, 0},
        {-1, 1, 0, 0},
        {1, -1, 0, 0},
        {1, 1, 0.5, 0.5},
        {-1, -1, 0.5, 0.5},
        {-1, 1, 0.5, 0.5},
        {1, -1, 0.5, 0.5}}},
      {SymmetryGroup::p11g, "p11g", true, false, {{1, 1, 0, 0}, {1, -1, 0.5, 1}}},
      {SymmetryGroup::p1m1, "p1m1", true, false, {{1, 1, 0, 0}, {-1, 1, 0, 0}}},
      {SymmetryGroup::p11m, "p11m", true, false, {{1, 1, 0, 0}, {1, -1, 0, 1}}},
      {SymmetryGroup::p2mg,
       "p2mg",
       true,
       false,
       {{1, 1, 0, 0}, {-1, -1, 0, 1}, {-1, 1, 0.5, 0}, {1, -1, 0.5, 1}}},
      {SymmetryGroup::p2mm,
       "p2mm",
       true,
       false,
       {{1, 1, 0, 0}, {-1, 1, 0, 0}, {1, -1, 0, 1}, {-1, -1, 0, 1}}},
  };
  return table;
}

const GroupInfo& info(SymmetryGroup g) {
  for (const GroupInfo& i : groups()) {
    if (i.group == g) return i;
  }
  return groups().front();
}

// A frieze group's p2 turns about the band's middle: (x, y) -> (-x, H - y).
std::vector<Op> frieze_ops(SymmetryGroup g) {
  if (g == SymmetryGroup::p2) return {{1, 1, 0, 0}, {-1, -1, 0, 1}};
  return info(g).ops;
}

double normalised(double degrees) {
  double a = std::fmod(degrees, 360.0);
  if (a < 0.0) a += 360.0;
  if (a >= 360.0) a -= 360.0;
  return a;
}

struct Box {
  Vec2 lo, hi;
  bool meets(Vec2 a, Vec2 b) const {  // the box of a and b
    return std::max(a.x, b.x) >= lo.x && std::min(a.x, b.x) <= hi.x && std::max(a.y, b.y) >= lo.y &&
           std::min(a.y, b.y) <= hi.y;
  }
};

}  // namespace

const char* symmetry_group_name(SymmetryGroup group) { return info(group).name; }

std::optional<SymmetryGroup> symmetry_group_named(std::string_view name) {
  for (const GroupInfo& i : groups()) {
    if (name == i.name) return i.group;
  }
  return std::nullopt;
}

bool is_frieze_group(SymmetryGroup group) { return info(group).frieze; }
bool is_wallpaper_group(SymmetryGroup group) { return info(group).wallpaper; }

namespace detail {

Symmetry::Symmetry(const LayoutInput& in) : width_(in.width), height_(in.height) {
  const SymmetryOptions& s = in.symmetry;
  if (!s.any()) return;
  double half_width = 0.0;
  for (const LayoutCurve& c : in.curves) {
    if (c.obstacle) half_width = std::max(half_width, c.half_width);
  }
  const double reach = greatest_radius(in) + in.seeding.gap;  // a region's may be larger
  margin_ = 2.0 * reach + half_width + 1.0;
  std::vector<Op> ops;
  int shifts_x = 0, shifts_y = 0;
  if (s.repeat == Repeat::band) {
    ops = frieze_ops(s.group);
    shifts_x = 2;
    open_ = {.x = true, .y = false, .margin = margin_};
  } else if (s.repeat == Repeat::plane) {
    ops = info(s.group).ops;
    shifts_x = shifts_y = 2;
    open_ = {.x = true, .y = true, .margin = margin_};
  } else {
    const Vec2 c = s.center.value_or(Vec2{in.width / 2.0, in.height / 2.0});
    // Offsets of the mirrors as fractions of the canvas, so that one Op form serves.
    const double tx = 2.0 * c.x / in.width, ty = 2.0 * c.y / in.height;
    ops.push_back({1, 1, 0, 0});
    if (s.mirror == Mirror::vertical || s.mirror == Mirror::both) ops.push_back({-1, 1, tx, 0});
    if (s.mirror == Mirror::horizontal || s.mirror == Mirror::both) ops.push_back({1, -1, 0, ty});
    if (s.mirror == Mirror::both) ops.push_back({-1, -1, tx, ty});
  }
  const double mx = open_.x ? margin_ : 0.0, my = open_.y ? margin_ : 0.0;
  const Box near{{-mx, -my}, {in.width + mx, in.height + my}};
  for (const Op& op : ops) {
    for (int kx = -shifts_x; kx <= shifts_x; ++kx) {
      for (int ky = -shifts_y; ky <= shifts_y; ++ky) {
        Isometry g;
        g.linear = glm::dmat2(op.sx, 0.0, 0.0, op.sy);
        g.offset = {(op.tx + kx) * in.width, (op.ty + ky) * in.height};
        if (op.sx == 1 && op.sy == 1 && g.offset == Vec2{0.0, 0.0}) continue;
        const Vec2 a = g({0.0, 0.0}), b = g({in.width, in.height});
        // Images that only touch the near box matter as little as those beyond it.
        const Box image{glm::min(a, b), glm::max(a, b)};
        // (A mirror's image is the canvas reflected: always kept, even where it only touches.)
        if (s.repeat != Repeat::none && !(image.hi.x > near.lo.x && image.lo.x < near.hi.x &&
                                          image.hi.y > near.lo.y && image.lo.y < near.hi.y)) {
          continue;
        }
        maps_.push_back(g);
        const double pad = half_width + 1.0;
        if (s.repeat == Repeat::none || (image.hi.x > -pad && image.lo.x < in.width + pad &&
                                         image.hi.y > -pad && image.lo.y < in.height + pad)) {
          drawn_.push_back(g);
        }
        // What the map leaves in place: a mirror's line, a half turn's centre; a glide too
        // short to carry the largest proxy clear of itself keeps it off its axis too.
        const bool flips_x = op.sx < 0, flips_y = op.sy < 0;
        if (flips_x && flips_y) {
          const Vec2 c = g.offset / 2.0;
          if (c.x >= near.lo.x && c.x <= near.hi.x && c.y >= near.lo.y && c.y <= near.hi.y) {
            points_.push_back(c);
          }
        } else if (flips_x || flips_y) {
          const double along = flips_x ? g.offset.y : g.offset.x;
          if (std::abs(along) < 2.0 * reach + 1e-9) {
            if (flips_x) {
              const double x = g.offset.x / 2.0;
              if (x >= near.lo.x && x <= near.hi.x)
                lines_.push_back({{{x, near.lo.y}, {x, near.hi.y}}});
            } else {
              const double y = g.offset.y / 2.0;
              if (y >= near.lo.y && y <= near.hi.y)
                lines_.push_back({{{near.lo.x, y}, {near.hi.x, y}}});
            }
          }
        }
        // A mirror off the centre sends part of the canvas off the page: keep out of it.
        if (s.repeat == Repeat::none) {
          auto strip = [&](double x0, double y0, double x1, double y1) {
            if (!(x1 > x0 && y1 > y0)) return;
            std::vector<Vec2> r{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
            if (std::find(blocked_.begin(), blocked_.end(), r) == blocked_.end()) {
              blocked_.push_back(std::move(r));
            }
          };
          if (flips_x) {  // x -> ox - x stays on the canvas for x in [ox - W, ox]
            strip(0.0, 0.0, g.offset.x - in.width, in.height);
            strip(g.offset.x, 0.0, in.width, in.height);
          }
          if (flips_y) {
            strip(0.0, 0.0, in.width, g.offset.y - in.height);
            strip(0.0, g.offset.y, in.width, in.height);
          }
        }
      }
    }
  }
}

double Symmetry::distance_to_canvas(Vec2 p) const {
  const double dx = std::max({0.0, -p.x, p.x - width_});
  const double dy = std::max({0.0, -p.y, p.y - height_});
  return std::hypot(dx, dy);
}

Vec2 Symmetry::wrap(Vec2 p) const {
  Vec2 shift{};
  if (open_.x && std::isfinite(p.x)) shift.x = -std::floor(p.x / width_) * width_;
  if (open_.y && std::isfinite(p.y)) shift.y = -std::floor(p.y / height_) * height_;
  return shift;
}

void Symmetry::add_disc(OccupancyGrid& grid, Vec2 center, double radius) const {
  grid.add_circle(center, radius);
  for_each_image(center, margin_ + radius,
                 [&](Vec2 q, const Isometry&) { grid.add_circle(q, radius); });
}

std::vector<std::vector<Vec2>> Symmetry::polyline_images(const std::vector<Vec2>& polyline,
                                                         double half_width) const {
  std::vector<std::vector<Vec2>> out;
  const double pad = margin_ + half_width;
  const Box near{{-pad, -pad}, {width_ + pad, height_ + pad}};
  std::vector<Vec2> image;
  for (const Isometry& g : maps_) {
    image.resize(polyline.size());
    for (std::size_t k = 0; k < polyline.size(); ++k) image[k] = g(polyline[k]);
    std::vector<Vec2>* run = nullptr;
    for (std::size_t k = 0; k + 1 < image.size(); ++k) {
      if (!near.meets(image[k], image[k + 1])) {
        run = nullptr;
        continue;
      }
      if (!run) {
        run = &out.emplace_back();
        run->push_back(image[k]);
      }
      run->push_back(image[k + 1]);
    }
    if (image.size() == 1 && near.meets(image[0], image[0])) out.push_back(image);
  }
  return out;
}

std::vector<std::vector<Vec2>> Symmetry::polygon_images(
    const std::vector<std::vector<Vec2>>& polygons) const {
  std::vector<std::vector<Vec2>> out;
  const Box near{{-margin_, -margin_}, {width_ + margin_, height_ + margin_}};
  for (const Isometry& g : maps_) {
    for (const auto& polygon : polygons) {
      if (polygon.size() < 3) continue;
      std::vector<Vec2> image(polygon.size());
      Vec2 lo{std::numeric_limits<double>::infinity()}, hi{-lo};
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        image[k] = g(polygon[k]);
        lo = glm::min(lo, image[k]);
        hi = glm::max(hi, image[k]);
      }
      if (near.meets(lo, hi)) out.push_back(std::move(image));
    }
  }
  return out;
}

std::vector<std::vector<Vec2>> Symmetry::panel_outlines(
    const LayoutInput& in, const std::vector<SampledCurve>& sampled) const {
  std::vector<std::vector<Vec2>> out;
  if (!in.panel || *in.panel >= sampled.size()) return out;
  const std::vector<Vec2>& outline = sampled[*in.panel].polyline;
  out.push_back(outline);
  for (const Isometry& g : maps_) {
    std::vector<Vec2>& image = out.emplace_back(outline);
    for (Vec2& v : image) v = g(v);
  }
  return out;
}

void Symmetry::add_obstacles(const LayoutInput& in, const std::vector<SampledCurve>& sampled,
                             OccupancyGrid& grid) const {
  for (const auto& line : lines_) grid.add_polyline(line, 0.0);
  for (Vec2 p : points_) grid.add_circle(p, 0.0);
  for (const auto& r : blocked_) grid.add_polygon(r);
  for (std::size_t i = 0; i < in.curves.size() && i < sampled.size(); ++i) {
    if (!in.curves[i].obstacle) continue;
    for (const auto& run : polyline_images(sampled[i].polyline, in.curves[i].half_width)) {
      grid.add_polyline(run, in.curves[i].half_width);
    }
  }
  if (in.no_draw_active) {
    for (const auto& polygon : polygon_images(in.no_draw)) grid.add_polygon(polygon);
  }
  // A focal element's images keep clear too, even one that overlaps it (it stands across a
  // mirror line and is drawn once): what grows there would land on it in the mirror.
  for (const FocalElement& f : in.focal) {
    for_each_image(f.center, margin_ + f.radius,
                   [&](Vec2 q, const Isometry&) { grid.add_circle(q, f.radius); });
  }
  if (!in.raster) return;
  // The raster made symmetric: a cell is taken where any image of its centre is (and, for
  // the images, its neighbours too, since an image's cell is found by its centre alone).
  const CoverageMask& m = *in.raster;
  // Over the grid's margin too on the axes that repeat, where the artwork's images beyond the
  // edges lie (unless that would pass the raster's size limit: then the canvas alone).
  const int ex = open_.x ? static_cast<int>(std::ceil(margin_ / m.cell)) : 0;
  const int ey = open_.y ? static_cast<int>(std::ceil(margin_ / m.cell)) : 0;
  const bool extend = double(m.width + 2 * ex) * double(m.height + 2 * ey) <= kMaxRasterCells;
  CoverageMask sym;
  sym.cell = m.cell;
  sym.width = m.width + (extend ? 2 * ex : 0);
  sym.height = m.height + (extend ? 2 * ey : 0);
  sym.origin = m.origin - Vec2{extend ? ex : 0, extend ? ey : 0} * m.cell;
  sym.coverage.assign(static_cast<std::size_t>(sym.width) * static_cast<std::size_t>(sym.height),
                      0);
  const std::size_t sw = static_cast<std::size_t>(sym.width);
  std::vector<std::uint8_t> hit(sym.coverage.size(), 0);
  auto taken = [&](Vec2 q) {
    const double fi = std::floor((q.x - m.origin.x) / m.cell);
    const double fj = std::floor((q.y - m.origin.y) / m.cell);
    if (!(fi >= 0.0 && fj >= 0.0 && fi < m.width && fj < m.height)) return false;
    return m.coverage[static_cast<std::size_t>(fj) * static_cast<std::size_t>(m.width) +
                      static_cast<std::size_t>(fi)] != 0;
  };
  for (int j = 0; j < sym.height; ++j) {
    for (int i = 0; i < sym.width; ++i) {
      const Vec2 p = sym.origin + Vec2{i + 0.5, j + 0.5} * m.cell;
      const std::size_t k = static_cast<std::size_t>(j) * sw + static_cast<std::size_t>(i);
      if (taken(p)) sym.coverage[k] = 255;  // the artwork itself, exactly
      for (const Isometry& g : maps_) {
        if (taken(g(p))) {
          hit[k] = 1;
          break;
        }
      }
    }
  }
  for (int j = 0; j < sym.height; ++j) {
    for (int i = 0; i < sym.width; ++i) {
      if (!hit[static_cast<std::size_t>(j) * sw + static_cast<std::size_t>(i)]) continue;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= sym.width || b >= sym.height) continue;
          sym.coverage[static_cast<std::size_t>(b) * sw + static_cast<std::size_t>(a)] = 255;
        }
      }
    }
  }
  grid.set_raster(sym);
}

void Symmetry::expand(std::vector<Proxy>& proxies) const {
  if (maps_.empty()) return;
  const bool repeat = open_.x || open_.y;
  std::vector<Proxy> images;
  for (const Proxy& p : proxies) {
    for (const Isometry& g : maps_) {
      const Vec2 q = g(p.center);
      if (!shows(q, p.radius)) continue;
      if (p.place == Place::focal && glm::length(q - p.center) < 2.0 * p.radius) continue;
      Proxy image = p;
      image.center = q;
      if (p.foot) image.foot = g(*p.foot);
      // The element's map is rotate(angle) after flip; the image's is g's linear part after
      // it: a turn adds its angle, a mirror (a turn after a flip) reverses the angle.
      const glm::dmat2& l = g.linear;
      if (g.mirrors()) {
        const double phi = std::atan2(-l[0][1], -l[0][0]) * 180.0 / std::numbers::pi;
        image.angle = normalised(phi - p.angle);
        image.flip = !p.flip;
        // Mirrored, the curve's left is its image's right.
        if (p.side == Side::left)
          image.side = Side::right;
        else if (p.side == Side::right)
          image.side = Side::left;
      } else {
        const double theta = std::atan2(l[0][1], l[0][0]) * 180.0 / std::numbers::pi;
        image.angle = normalised(p.angle + theta);
      }
      image.place = Place::image;
      images.push_back(image);
    }
  }
  if (repeat) {
    std::erase_if(proxies, [&](const Proxy& p) { return !shows(p.center, p.radius); });
  }
  proxies.insert(proxies.end(), images.begin(), images.end());
}

}  // namespace detail
}  // namespace flourish
