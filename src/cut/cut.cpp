// The cut, in steps: each motif's outline once, in its own coordinates (outline_motif: its
// filled regions by their fill rule and its strokes outlined at their width, joins and caps,
// all united); the elements' outlines placed on the page in millimetres, with the curves'
// bands in short runs; the shapes grouped by whether their boxes meet (groups_of), and each
// group united, cleaned (the opening that removes slivers and necks, the joining of what is
// closer than the tolerance, the kerf, the page, small islands and holes) on its own; then
// every contour ordered for the head (emit). Clipper works in integers: a micrometre each.
#include "flourish/cut.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <limits>
#include <memory>
#include <polyclipping/clipper.hpp>
#include <set>
#include <string>
#include <unordered_map>

#include "flourish/error.hpp"
#include "flourish/limits.hpp"

namespace flourish {
namespace {

using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

constexpr double kPerMm = 1000.0;    // Clipper units per millimetre
constexpr double kTolerance = 0.01;  // mm: curves flattened, arcs of offsets drawn, this close

IntPoint to_int(Vec2 mm) {
  return {static_cast<ClipperLib::cInt>(std::llround(mm.x * kPerMm)),
          static_cast<ClipperLib::cInt>(std::llround(mm.y * kPerMm))};
}
Vec2 to_mm(const IntPoint& p) {
  return {static_cast<double>(p.X) / kPerMm, static_cast<double>(p.Y) / kPerMm};
}

double area_mm2(const Path& path) { return ClipperLib::Area(path) / (kPerMm * kPerMm); }

// The union of `paths` (any orientation, by `rule`). Never asked to be strictly simple:
// Clipper 6 does that in time quadratic in a polygon's points (minutes for a lace of
// thousands of elements); the joining of what is closer than the tolerance leaves no
// vertex touching another in its place.
Paths united(const Paths& paths, ClipperLib::PolyFillType rule) {
  ClipperLib::Clipper c;
  c.AddPaths(paths, ClipperLib::ptSubject, true);
  Paths out;
  c.Execute(ClipperLib::ctUnion, out, rule, rule);
  return out;
}

// Paths grown (or shrunk, delta < 0) by delta, corners rounded: a union, as Clipper's offset
// unites what it makes.
Paths offset(const Paths& paths, double delta_mm) {
  if (delta_mm == 0.0 || paths.empty()) return paths;
  ClipperLib::ClipperOffset o;
  // Arcs within a tenth of the offset (down to a micrometre), the tolerance at most.
  o.ArcTolerance = std::clamp(std::abs(delta_mm) / 10.0, 0.001, kTolerance) * kPerMm;
  o.AddPaths(paths, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  Paths out;
  o.Execute(out, delta_mm * kPerMm);
  return out;
}

// A motif's outline: what it paints, as polygons in its box's units times `per_unit` (Clipper
// units per box unit), flattened so that the largest element of it is within kTolerance.
struct MotifOutline {
  Paths paths;
  Paths detail;  // what is painted over other paint of another colour, still to be seen
  double per_unit = 1.0;
};

ClipperLib::JoinType join_of(svg::LineJoin j) {
  switch (j) {
    case svg::LineJoin::round:
      return ClipperLib::jtRound;
    case svg::LineJoin::bevel:
      return ClipperLib::jtSquare;
    default:
      return ClipperLib::jtMiter;
  }
}

ClipperLib::EndType end_of(svg::LineCap c) {
  switch (c) {
    case svg::LineCap::round:
      return ClipperLib::etOpenRound;
    case svg::LineCap::square:
      return ClipperLib::etOpenSquare;
    default:
      return ClipperLib::etOpenButt;
  }
}

// The difference a - b, or the intersection, of two sets of oriented regions, into paths or
// into a tree of contours and their holes.
template <typename Out>
void clip_into(const Paths& a, const Paths& b, ClipperLib::ClipType type, Out& out) {
  ClipperLib::Clipper c;
  c.AddPaths(a, ClipperLib::ptSubject, true);
  c.AddPaths(b, ClipperLib::ptClip, true);
  c.Execute(type, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
}
Paths clipped(const Paths& a, const Paths& b, ClipperLib::ClipType type) {
  Paths out;
  clip_into(a, b, type, out);
  return out;
}

// `paths` (a union, nonzero) with no two of its contours closer than `apart` (`changed` says
// whether any was): where a vertex
// of one comes that close to another's edge (two corners meeting at a point, which the
// joining by offsets cannot close, since it shrinks back from a point), the space between
// them is filled by a round-ended bar `apart` wide when it is a gap (the two become one), or
// cut out when it is a thin wall of what they hold (the two become one contour). Either is
// what the beam would do to it.
Paths separated_once(const Paths& paths, double apart, bool& changed) {
  changed = false;
  const ClipperLib::cInt cell = 500;  // half a millimetre, far more than `apart`
  auto cell_of = [&](ClipperLib::cInt v) { return v >= 0 ? v / cell : (v - cell + 1) / cell; };
  auto key = [](ClipperLib::cInt x, ClipperLib::cInt y) {
    return (static_cast<std::uint64_t>(y) << 32) ^ static_cast<std::uint32_t>(x);
  };
  // Each edge in the cells along it and their neighbours (a vertex within `apart` of an edge
  // is in one of them): work in proportion to the edges' length, not their boxes' area.
  std::unordered_map<std::uint64_t, std::vector<std::pair<std::size_t, std::size_t>>> grid;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Path& p = paths[i];
    for (std::size_t k = 0; k < p.size(); ++k) {
      const IntPoint a = p[k], b = p[(k + 1) % p.size()];
      const double length = std::hypot(double(b.X - a.X), double(b.Y - a.Y));
      const auto steps = static_cast<std::size_t>(length / double(cell)) + 1;
      std::uint64_t last = ~std::uint64_t{0};
      for (std::size_t s = 0; s <= steps; ++s) {
        const double t = double(s) / double(steps);
        const ClipperLib::cInt cx =
            cell_of(a.X + static_cast<ClipperLib::cInt>(t * double(b.X - a.X)));
        const ClipperLib::cInt cy =
            cell_of(a.Y + static_cast<ClipperLib::cInt>(t * double(b.Y - a.Y)));
        if (key(cx, cy) == last) continue;
        last = key(cx, cy);
        for (ClipperLib::cInt x = cx - 1; x <= cx + 1; ++x) {
          for (ClipperLib::cInt y = cy - 1; y <= cy + 1; ++y) {
            auto& here = grid[key(x, y)];
            if (here.empty() || here.back() != std::pair{i, k}) here.push_back({i, k});
          }
        }
      }
    }
  }
  Paths gaps, walls;
  const double limit = apart * kPerMm;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (const IntPoint& v : paths[i]) {
      const auto it = grid.find(key(cell_of(v.X), cell_of(v.Y)));
      if (it == grid.end()) continue;
      // The nearest edge of another contour, if within `apart`.
      double best = limit;
      IntPoint near{};
      bool wall = false;
      for (const auto& [j, k] : it->second) {
        if (j == i) continue;
        const Path& q = paths[j];
        const IntPoint a = q[k], b = q[(k + 1) % q.size()];
        const double dx = double(b.X - a.X), dy = double(b.Y - a.Y);
        const double len2 = dx * dx + dy * dy;
        const double t =
            len2 > 0.0
                ? std::clamp((double(v.X - a.X) * dx + double(v.Y - a.Y) * dy) / len2, 0.0, 1.0)
                : 0.0;
        const double cx = double(a.X) + t * dx, cy = double(a.Y) + t * dy;
        const double d = std::hypot(double(v.X) - cx, double(v.Y) - cy);
        if (d >= best) continue;
        best = d;
        near = {static_cast<ClipperLib::cInt>(std::llround(cx)),
                static_cast<ClipperLib::cInt>(std::llround(cy))};
        // A union's contours hold what they enclose on their left (outer ones turn one way,
        // holes the other): v on the left of the edge is in a thin wall of it, else the two
        // face each other across a gap.
        wall = dx * double(v.Y - a.Y) - dy * double(v.X - a.X) > 0.0;
      }
      if (best >= limit) continue;
      ClipperLib::ClipperOffset bar;
      bar.ArcTolerance = 1.0;
      bar.AddPath({v, near}, ClipperLib::jtRound, ClipperLib::etOpenRound);
      Paths made;
      bar.Execute(made, limit);
      Paths& into = wall ? walls : gaps;
      into.insert(into.end(), made.begin(), made.end());
    }
  }
  if (gaps.empty() && walls.empty()) return paths;
  changed = true;
  Paths out = paths;
  out.insert(out.end(), gaps.begin(), gaps.end());
  out = united(out, ClipperLib::pftNonZero);
  return walls.empty() ? out : clipped(out, walls, ClipperLib::ctDifference);
}

// separated_once until nothing is that close: joining two at one point may leave another
// pair close (an island joined to its hole's edge where it nearly touched twice splits the
// hole, by a wall that thin). A few passes settle what occurs; each only joins or cuts.
Paths separated(const Paths& paths, double apart) {
  constexpr int kPasses = 6;
  Paths out = paths;
  bool changed = true;
  for (int pass = 0; pass < kPasses && changed; ++pass) out = separated_once(out, apart, changed);
  return out;
}

MotifOutline outline_motif(const CutMotif& motif, double largest_mm_per_unit, bool detail,
                           Warnings& warnings) {
  MotifOutline out;
  // Clipper units per box unit such that a box unit of the largest element is kPerMm per mm.
  out.per_unit = std::max(largest_mm_per_unit, 1e-9) * kPerMm;
  const double box_scale = motif.to_box.scale();
  const double tolerance = kTolerance / std::max(largest_mm_per_unit * box_scale, 1e-12);
  Paths all;
  std::vector<std::pair<Paths, std::string>> painted;  // each fill and stroke, in paint order
  std::size_t text = 0;
  for (const svg::Item& item : motif.geometry.items) {
    if (item.tag == "text" || item.tag == "image") {
      ++text;
      continue;
    }
    if (!(item.opacity > 0.0) || (!item.filled() && !item.stroked())) continue;
    const svg::Path path = svg::transformed(item.path, motif.to_box);
    if (svg::flattened_size(path, tolerance) > 4000000) {
      throw InputError(motif.name, "line " + std::to_string(item.line),
                       "a path too detailed to cut (over 4 million points at 0.01 mm)");
    }
    Paths lines;
    for (const auto& polyline : svg::flatten(path, tolerance)) {
      Path p;
      p.reserve(polyline.size());
      for (Vec2 v : polyline) {
        p.push_back({static_cast<ClipperLib::cInt>(std::llround(v.x * out.per_unit)),
                     static_cast<ClipperLib::cInt>(std::llround(v.y * out.per_unit))});
      }
      if (p.size() > 1 && p.front() == p.back()) p.pop_back();
      lines.push_back(std::move(p));
    }
    if (item.filled()) {
      const auto rule = item.fill_rule == svg::FillRule::evenodd ? ClipperLib::pftEvenOdd
                                                                 : ClipperLib::pftNonZero;
      Paths region = united(lines, rule);
      all.insert(all.end(), region.begin(), region.end());
      if (detail) painted.emplace_back(std::move(region), item.fill);
    }
    if (item.stroked()) {
      ClipperLib::ClipperOffset o(std::max(2.0, item.miter_limit), 0.25);
      o.ArcTolerance = kTolerance * kPerMm;
      for (std::size_t k = 0; k < lines.size(); ++k) {
        const bool closed = k < path.size() && path[k].closed;
        o.AddPath(lines[k], join_of(item.line_join),
                  closed ? ClipperLib::etClosedLine : end_of(item.line_cap));
      }
      Paths band;
      o.Execute(band, 0.5 * item.stroke_width * box_scale * out.per_unit);
      all.insert(all.end(), band.begin(), band.end());
      if (detail) painted.emplace_back(united(band, ClipperLib::pftNonZero), item.stroke);
    }
  }
  // The detail to engrave: each paint's part that is seen (nothing later covers it) and lies
  // over earlier paint of another colour (a leaf's veins, a flower's heart; not a petal over
  // a petal of its own colour).
  Paths covered;
  for (std::size_t k = painted.size(); k-- > 0;) {
    const auto& [region, paint] = painted[k];
    Paths beneath;
    for (std::size_t j = 0; j < k; ++j) {
      if (painted[j].second != paint) {
        beneath.insert(beneath.end(), painted[j].first.begin(), painted[j].first.end());
      }
    }
    if (!beneath.empty()) {
      const Paths seen =
          covered.empty() ? region : clipped(region, covered, ClipperLib::ctDifference);
      const Paths over =
          clipped(seen, united(beneath, ClipperLib::pftNonZero), ClipperLib::ctIntersection);
      out.detail.insert(out.detail.end(), over.begin(), over.end());
    }
    covered.insert(covered.end(), region.begin(), region.end());
    covered = united(covered, ClipperLib::pftNonZero);
  }
  out.detail = united(out.detail, ClipperLib::pftNonZero);
  if (text > 0) {
    warnings.push_back({"cut-motif-text", motif.name + ": " + std::to_string(text) +
                                              " text or image element(s) not cut (convert "
                                              "text to paths in the motif to cut it)"});
  }
  // Each region is oriented (outside positive, holes negative), so a point's winding is the
  // number of regions holding it: the union is where it is not zero.
  out.paths = united(all, ClipperLib::pftNonZero);
  return out;
}

// The head's travel: from the origin to each contour's first point and round it, in order.
double travel_of(const std::vector<std::vector<Vec2>>& contours) {
  double t = 0.0;
  Vec2 head{0.0, 0.0};
  for (const auto& c : contours) {
    if (c.empty()) continue;
    t += std::hypot(c.front().x - head.x, c.front().y - head.y);
    head = c.front();
  }
  return t;
}

// A closed contour started at its point nearest `head`.
std::vector<Vec2> started_near(const Path& path, Vec2 head) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Vec2 p = to_mm(path[k]);
    const double d = (p.x - head.x) * (p.x - head.x) + (p.y - head.y) * (p.y - head.y);
    if (d < best_d) best_d = d, best = k;
  }
  std::vector<Vec2> out;
  out.reserve(path.size());
  for (std::size_t k = 0; k < path.size(); ++k)
    out.push_back(to_mm(path[(best + k) % path.size()]));
  return out;
}

// A contour's box in mm, and how far the head at `p` is from it (squared): what chooses the
// next contour.
struct Box {
  Vec2 lo{}, hi{};
  double distance2(Vec2 p) const {
    const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
    const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
    return dx * dx + dy * dy;
  }
};

Box box_of(const Path& path) {
  ClipperLib::cInt x0 = std::numeric_limits<ClipperLib::cInt>::max(), y0 = x0;
  ClipperLib::cInt x1 = std::numeric_limits<ClipperLib::cInt>::min(), y1 = x1;
  for (const IntPoint& ip : path) {
    x0 = std::min(x0, ip.X), x1 = std::max(x1, ip.X);
    y0 = std::min(y0, ip.Y), y1 = std::max(y1, ip.Y);
  }
  return {to_mm({x0, y0}), to_mm({x1, y1})};
}

// The contours under `node` (its children's, then its own): what lies inside a contour is cut
// before it, so that a piece does not move before its holes are cut. Siblings go nearest
// (by their boxes) first from where the head stands.
void emit(const ClipperLib::PolyNode& node, Vec2& head, std::vector<std::vector<Vec2>>& out) {
  std::vector<std::pair<const ClipperLib::PolyNode*, Box>> left;
  left.reserve(node.Childs.size());
  for (const ClipperLib::PolyNode* k : node.Childs) left.emplace_back(k, box_of(k->Contour));
  while (!left.empty()) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < left.size() && best_d > 0.0; ++k) {
      const double d = left[k].second.distance2(head);
      if (d < best_d) best_d = d, best = k;
    }
    const ClipperLib::PolyNode* next = left[best].first;
    left[best] = left.back();
    left.pop_back();
    emit(*next, head, out);
  }
  if (node.Contour.size() >= 3) {
    out.push_back(started_near(node.Contour, head));
    head = out.back().front();
  }
}

// Every contour under `node`, parents first, in the union's order.
void in_tree_order(const ClipperLib::PolyNode& node, std::vector<std::vector<Vec2>>& out) {
  if (node.Contour.size() >= 3) {
    std::vector<Vec2> c;
    for (const IntPoint& ip : node.Contour) c.push_back(to_mm(ip));
    out.push_back(std::move(c));
  }
  for (const ClipperLib::PolyNode* k : node.Childs) in_tree_order(*k, out);
}

// The shapes in groups whose boxes, grown by `margin` mm, meet (transitively): union-find
// over the pairs found in a grid of cells about the size of the typical box.
std::vector<std::vector<std::size_t>> groups_of(const std::vector<Paths>& shapes, double margin) {
  std::vector<Box> boxes;
  boxes.reserve(shapes.size());
  std::vector<double> sizes;
  for (const Paths& shape : shapes) {
    Box b{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
          {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
    for (const Path& p : shape) {
      if (p.empty()) continue;
      const Box q = box_of(p);
      b.lo = glm::min(b.lo, q.lo);
      b.hi = glm::max(b.hi, q.hi);
    }
    b.lo -= Vec2{margin, margin};
    b.hi += Vec2{margin, margin};
    boxes.push_back(b);
    if (b.hi.x >= b.lo.x) sizes.push_back(std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y));
  }
  std::vector<std::size_t> parent(shapes.size());
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
  auto find = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  if (!sizes.empty()) {
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2),
                     sizes.end());
    const double cell = std::max(sizes[sizes.size() / 2], 0.1);
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
    auto cell_of = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const Box& b = boxes[k];
      if (!(b.hi.x >= b.lo.x)) continue;
      // A box over many cells (a huge element) is compared with everything in them.
      for (std::int64_t y = cell_of(b.lo.y); y <= cell_of(b.hi.y); ++y) {
        for (std::int64_t x = cell_of(b.lo.x); x <= cell_of(b.hi.x); ++x) {
          auto& here = grid[(static_cast<std::uint64_t>(y) << 32) ^ static_cast<std::uint32_t>(x)];
          for (std::size_t j : here) {
            const Box& o = boxes[j];
            if (b.lo.x <= o.hi.x && o.lo.x <= b.hi.x && b.lo.y <= o.hi.y && o.lo.y <= b.hi.y) {
              parent[find(k)] = find(j);
            }
          }
          here.push_back(k);
        }
      }
    }
  }
  std::unordered_map<std::size_t, std::size_t> index;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    if (shapes[k].empty()) continue;
    const std::size_t r = find(k);
    auto [it, fresh] = index.try_emplace(r, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(k);
  }
  return groups;
}

// A strip `width` wide from a to b, reaching half its width past each end (into the pieces it
// joins).
Path strip(Vec2 a, Vec2 b, double width) {
  Vec2 d = b - a;
  const double len = std::hypot(d.x, d.y);
  d = len > 0.0 ? d / len : Vec2{1.0, 0.0};
  const Vec2 n{-d.y * width / 2.0, d.x * width / 2.0};
  a -= d * (width / 2.0);
  b += d * (width / 2.0);
  Path out{to_int(a + n), to_int(b + n), to_int(b - n), to_int(a - n)};
  // Turning as the pieces' outer contours do, so that it adds to them in the nonzero union.
  if (!ClipperLib::Orientation(out)) std::reverse(out.begin(), out.end());
  return out;
}

// Lace: every piece under `tree` (an outer contour with its holes, at any depth) joined into
// one by strips `width` wide, each along the shortest way between two pieces' points (taken
// at most a quarter of a millimetre apart along their contours): Borůvka's spanning tree,
// each group of joined pieces joining the group nearest to it, round after round, so that
// the ornament hangs together by the shortest bridges. Returns the union.
Paths bridged(const ClipperLib::PolyTree& tree, double width) {
  Paths all;
  std::vector<Vec2> points;        // every piece's points
  std::vector<std::size_t> owner;  // the piece of each point
  std::size_t pieces = 0;
  // Every contour, outer ones before their holes, by the children lists: the tree has been
  // pruned (prune), which leaves Clipper's GetNext, led by sibling indices, astray.
  std::vector<const ClipperLib::PolyNode*> nodes;
  auto walk = [&](auto&& self, const ClipperLib::PolyNode& node) -> void {
    for (const ClipperLib::PolyNode* k : node.Childs) {
      nodes.push_back(k);
      self(self, *k);
    }
  };
  walk(walk, tree);
  for (const ClipperLib::PolyNode* n : nodes) {
    all.push_back(n->Contour);
    if (n->IsHole()) continue;
    auto take = [&](const Path& contour) {
      Vec2 last{std::numeric_limits<double>::infinity(), 0.0};
      for (const IntPoint& ip : contour) {
        const Vec2 p = to_mm(ip);
        if (std::hypot(p.x - last.x, p.y - last.y) < 0.25) continue;
        points.push_back(p);
        owner.push_back(pieces);
        last = p;
      }
    };
    take(n->Contour);
    for (const ClipperLib::PolyNode* h : n->Childs) take(h->Contour);
    ++pieces;
  }
  if (pieces < 2) return all;

  // The points in cells of a millimetre.
  constexpr double kCell = 1.0;
  auto cell_of = [](double v) { return static_cast<std::int64_t>(std::floor(v / kCell)); };
  auto key = [](std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(y) << 32) ^ static_cast<std::uint32_t>(x);
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  std::int64_t x0 = std::numeric_limits<std::int64_t>::max(),
               x1 = std::numeric_limits<std::int64_t>::min();
  std::int64_t y0 = x0, y1 = x1;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::int64_t cx = cell_of(points[k].x), cy = cell_of(points[k].y);
    grid[key(cx, cy)].push_back(k);
    x0 = std::min(x0, cx), x1 = std::max(x1, cx), y0 = std::min(y0, cy), y1 = std::max(y1, cy);
  }
  const std::int64_t rings = std::max(x1 - x0, y1 - y0) + 1;

  std::vector<std::size_t> parent(pieces);
  for (std::size_t k = 0; k < pieces; ++k) parent[k] = k;
  auto find = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  struct Way {
    double d2 = std::numeric_limits<double>::infinity();
    std::size_t from = 0, to = 0;  // points
  };
  for (std::size_t groups = pieces; groups > 1;) {
    // Each group's nearest point of another group, searched ring by ring of cells round each
    // of its points, no farther than the best found for the group so far.
    std::unordered_map<std::size_t, Way> best;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::size_t g = find(owner[k]);
      Way& w = best[g];
      const Vec2 p = points[k];
      const std::int64_t cx = cell_of(p.x), cy = cell_of(p.y);
      for (std::int64_t r = 0; r <= rings; ++r) {
        // Cells of ring r are at least (r - 1) cells away.
        const double near = std::max<double>(0.0, static_cast<double>(r - 1)) * kCell;
        if (near * near >= w.d2) break;
        for (std::int64_t y = cy - r; y <= cy + r; ++y) {
          const bool edge_row = y == cy - r || y == cy + r;
          for (std::int64_t x = cx - r; x <= cx + r; x += edge_row ? 1 : 2 * r) {
            const auto it = grid.find(key(x, y));
            if (it != grid.end()) {
              for (std::size_t j : it->second) {
                if (find(owner[j]) == g) continue;
                const double d2 = (points[j].x - p.x) * (points[j].x - p.x) +
                                  (points[j].y - p.y) * (points[j].y - p.y);
                if (d2 < w.d2) w = {d2, k, j};
              }
            }
            if (r == 0) break;
          }
        }
      }
    }
    // Each group joins its nearest; the shortest ways first, so that no cycle forms.
    std::vector<Way> ways;
    for (const auto& [g, w] : best) {
      if (std::isfinite(w.d2)) ways.push_back(w);
    }
    std::sort(ways.begin(), ways.end(), [](const Way& a, const Way& b) { return a.d2 < b.d2; });
    std::size_t joined = 0;
    for (const Way& w : ways) {
      const std::size_t a = find(owner[w.from]), b = find(owner[w.to]);
      if (a == b) continue;
      parent[a] = b;
      all.push_back(strip(points[w.from], points[w.to], width));
      ++joined;
    }
    if (joined == 0) break;
    groups -= joined;
  }
  return united(all, ClipperLib::pftNonZero);
}

Path rectangle(double x0, double y0, double x1, double y1) {
  return {to_int({x0, y0}), to_int({x1, y0}), to_int({x1, y1}), to_int({x0, y1})};
}

}  // namespace

Cut make_cut(const CutInput& in) {
  const CutSettings& s = in.settings;

  Cut out;
  out.width = in.width * in.mm_per_unit;
  out.height = in.height * in.mm_per_unit;
  const double edge = s.frame + (s.mode == CutMode::stencil ? 2.0 * s.bridge : 0.0);
  if (2.0 * edge >= std::min(out.width, out.height) && edge > 0.0) {
    throw InputError(in.name, "/cut/frame",
                     "a frame " + format_number(s.frame, 6) +
                         " mm inside the edge does not fit a " + format_number(out.width, 6) +
                         " x " + format_number(out.height, 6) + " mm page");
  }

  // Each motif's outline once, at the scale of its largest element.
  std::vector<double> largest(in.motifs.size(), 0.0);
  for (const CutElement& e : in.elements) {
    if (e.motif < largest.size()) {
      largest[e.motif] = std::max(largest[e.motif], e.transform.scale() * in.mm_per_unit);
    }
  }
  std::vector<MotifOutline> outlines(in.motifs.size());
  for (std::size_t k = 0; k < in.motifs.size(); ++k) {
    if (largest[k] > 0.0) {
      outlines[k] = outline_motif(in.motifs[k], largest[k], s.engrave_detail, out.warnings);
    }
  }

  // Every element's outline on the page, a flipped one turned back to positive; each a shape
  // of its own, so that only shapes near each other are united together.
  std::vector<Paths> shapes;
  Paths details;  // engrave_detail: every element's detail, placed
  for (const CutElement& e : in.elements) {
    if (e.motif >= outlines.size()) continue;
    const MotifOutline& o = outlines[e.motif];
    const svg::Affine& t = e.transform;
    const bool mirrored = t.a * t.d - t.b * t.c < 0.0;
    // A contour of the motif's box, on the page in millimetres (turned back to its winding
    // when the element is mirrored).
    auto place = [&](const Path& p) {
      Path placed;
      placed.reserve(p.size());
      for (const IntPoint& ip : p) {
        const Vec2 box{static_cast<double>(ip.X) / o.per_unit,
                       static_cast<double>(ip.Y) / o.per_unit};
        placed.push_back(to_int(t.apply(box) * in.mm_per_unit));
      }
      if (mirrored) std::reverse(placed.begin(), placed.end());
      return placed;
    };
    Paths& shape = shapes.emplace_back();
    for (const Path& p : o.paths) shape.push_back(place(p));
    for (const Path& p : o.detail) details.push_back(place(p));
  }
  // The curves' bands, and their centre lines to score.
  for (const CutCurve& c : in.curves) {
    if (!c.drawn || c.polyline.size() < 2) continue;
    if (s.curve && c.width > 0.0) {
      // In runs of 64 segments (overlapping by one), each a shape with a small box.
      constexpr std::size_t kRun = 64;
      for (std::size_t first = 0; first + 1 < c.polyline.size(); first += kRun) {
        const std::size_t last = std::min(c.polyline.size() - 1, first + kRun);
        Path line;
        for (std::size_t k = first; k <= last; ++k)
          line.push_back(to_int(c.polyline[k] * in.mm_per_unit));
        ClipperLib::ClipperOffset o;
        o.ArcTolerance = kTolerance * kPerMm;
        o.AddPath(line, ClipperLib::jtRound, ClipperLib::etOpenRound);
        o.Execute(shapes.emplace_back(), 0.5 * c.width * in.mm_per_unit * kPerMm);
      }
    }
    if (s.score_curve) {
      std::vector<Vec2> centre;
      for (Vec2 v : c.polyline) {
        centre.push_back({std::clamp(v.x * in.mm_per_unit, 0.0, out.width),
                          std::clamp(v.y * in.mm_per_unit, 0.0, out.height)});
      }
      out.score.push_back(std::move(centre));
    }
  }

  // United and cleaned, group by group: shapes whose boxes (grown by what the cleaning may
  // grow) do not meet cannot meet after it, so each group is cleaned on its own, and the
  // sweep of each union holds only what is near.
  const double feature = s.feature();
  const double join = kTolerance / 2.0 + 0.001;  // a micrometre more, for the integer grid
  const double reach = join + s.kerf / 2.0 + 0.01;
  std::vector<std::unique_ptr<ClipperLib::PolyTree>> trees;
  double removed = 0.0;
  std::size_t trimmed = 0;  // pieces the opening took something from
  std::size_t dropped = 0;
  // The page on the micrometre grid, its far edges rounded down: nothing reaches past it.
  const Path page = [&] {
    const auto w = static_cast<ClipperLib::cInt>(std::floor(out.width * kPerMm));
    const auto h = static_cast<ClipperLib::cInt>(std::floor(out.height * kPerMm));
    return Path{{0, 0}, {w, 0}, {w, h}, {0, h}};
  }();
  const auto groups = groups_of(shapes, reach);
  Paths laced;  // lace: every group's pieces, cleaned
  // Islands and holes smaller than min_area are dropped (a hole with its islands).
  // (Erasing children leaves their sibling indices stale: a pruned tree is walked by its
  // children lists, never by GetNext.)
  auto prune = [&](auto&& self, ClipperLib::PolyNode& node) -> void {
    auto& kids = node.Childs;
    kids.erase(std::remove_if(kids.begin(), kids.end(),
                              [&](ClipperLib::PolyNode* k) {
                                const bool small = std::abs(area_mm2(k->Contour)) < s.min_area ||
                                                   k->Contour.size() < 3;
                                dropped += small ? 1 : 0;
                                return small;
                              }),
               kids.end());
    for (ClipperLib::PolyNode* k : kids) self(self, *k);
  };
  // Paths clipped to the page as a tree of contours, islands and holes under min_area dropped.
  auto on_page = [&](const Paths& paths) {
    auto tree = std::make_unique<ClipperLib::PolyTree>();
    clip_into(paths, {page}, ClipperLib::ctIntersection, *tree);
    prune(prune, *tree);
    return tree;
  };

  for (const std::vector<std::size_t>& group : groups) {
    Paths all;
    for (std::size_t k : group) all.insert(all.end(), shapes[k].begin(), shapes[k].end());
    Paths pieces = united(all, ClipperLib::pftNonZero);
    // The opening removes what is thinner than min_feature (slivers, necks) and rounds
    // corners to half of it, as a beam of that width would.
    if (feature > 0.0 && !pieces.empty()) {
      double before = 0.0, after = 0.0;
      for (const Path& p : pieces) before += area_mm2(p);
      pieces = offset(offset(pieces, -feature / 2.0), feature / 2.0);
      for (const Path& p : pieces) after += area_mm2(p);
      removed += std::max(0.0, before - after);
      // More than a square micrometre per millimetre of the group's size: not rounding.
      if (before - after > 1e-3 * std::max(1.0, std::sqrt(before))) ++trimmed;
    }
    // Pieces closer than the tolerance become one (no beam could cut between them): closed by
    // half of it, after the opening, which would part them again. Then the kerf, the page.
    pieces = separated(offset(offset(pieces, join), -join), kTolerance);
    if (s.mode != CutMode::pieces) {  // joined into one piece below, then grown by the kerf
      laced.insert(laced.end(), pieces.begin(), pieces.end());
      continue;
    }
    trees.push_back(on_page(offset(pieces, s.kerf / 2.0)));
  }
  // Lace and stencil: the parts (small islands dropped) bridged into one, joined within the
  // tolerance again (a bridge may pass that close to a part), grown by the kerf (for a
  // stencil the sheet is the piece kept: its holes shrink), clipped to the page.
  auto hang_together = [&](ClipperLib::PolyTree& parts) {
    prune(prune, parts);
    const Paths whole = offset(
        separated(offset(offset(bridged(parts, s.bridge), join), -join), kTolerance), s.kerf / 2.0);
    trees.push_back(on_page(whole));
  };
  if (s.mode == CutMode::stencil) {
    // The sheet (the page, or the frame), the ornament cut out of it a margin of two bridge
    // widths inside its edge; what would fall out of a hole (the middle of an O) hangs by
    // bridges from the sheet round it: the sheet's parts are laced into one.
    const double f = s.frame;
    const Path sheet = f > 0.0 ? rectangle(f, f, out.width - f, out.height - f) : page;
    const double m = f + 2.0 * s.bridge;
    const Path inner = rectangle(m, m, out.width - m, out.height - m);
    ClipperLib::PolyTree material;
    clip_into({sheet}, clipped(laced, {inner}, ClipperLib::ctIntersection),
              ClipperLib::ctDifference, material);
    hang_together(material);
  }
  if (s.mode == CutMode::lace && !laced.empty()) {
    // The pieces inside the page, then bridged into one.
    ClipperLib::PolyTree inside;
    clip_into(laced, {page}, ClipperLib::ctIntersection, inside);
    hang_together(inside);
  }
  double total = 0.0;
  for (const Paths& shape : shapes) {
    for (const Path& p : shape) total += area_mm2(p);
  }
  if (removed > 0.001 * std::max(total, 1.0)) {
    out.warnings.push_back(
        {"cut-min-feature", "cut: " + format_number(removed, 4) + " mm² in " +
                                std::to_string(trimmed) +
                                " piece(s) thinner than the minimum feature of " +
                                format_number(feature, 4) + " mm removed (slivers, necks, tips)"});
  }
  if (dropped > 0) {
    out.warnings.push_back({"cut-min-area", "cut: " + std::to_string(dropped) +
                                                " island(s) or hole(s) under the minimum area of " +
                                                format_number(s.min_area, 4) + " mm² dropped"});
  }
  if (!details.empty()) {
    // Engraved where material stays: the detail inside the cut's pieces (none in a hole).
    Paths material;
    for (const auto& tree : trees) {
      Paths closed;
      ClipperLib::ClosedPathsFromPolyTree(*tree, closed);
      material.insert(material.end(), closed.begin(), closed.end());
    }
    ClipperLib::PolyTree engraved;
    clip_into(united(details, ClipperLib::pftNonZero), material, ClipperLib::ctIntersection,
              engraved);
    for (const ClipperLib::PolyNode* n = engraved.GetFirst(); n != nullptr; n = n->GetNext()) {
      if (n->IsHole() || std::abs(area_mm2(n->Contour)) < 0.01) continue;
      std::vector<std::vector<Vec2>> region;
      region.push_back(started_near(n->Contour, {0.0, 0.0}));
      for (const ClipperLib::PolyNode* h : n->Childs) {
        if (std::abs(area_mm2(h->Contour)) >= 0.01)
          region.push_back(started_near(h->Contour, {0.0, 0.0}));
      }
      out.engrave.push_back(std::move(region));
    }
  }
  // The pieces of every group under one root (no Clipper type owns them), each piece that
  // lies in another group's hole (an element inside a closed curve's band) moved into it, so
  // that it is cut before the hole, as an island of its own group is.
  ClipperLib::PolyNode root;
  struct Hole {
    ClipperLib::PolyNode* node;
    Box box;
    double area;
  };
  std::vector<Hole> holes;
  auto collect = [&](auto&& self, ClipperLib::PolyNode& node) -> void {
    for (ClipperLib::PolyNode* k : node.Childs) {
      if (k->IsHole() && k->Contour.size() >= 3)
        holes.push_back({k, box_of(k->Contour), std::abs(ClipperLib::Area(k->Contour))});
      self(self, *k);
    }
  };
  for (const auto& tree : trees) collect(collect, *tree);
  std::sort(holes.begin(), holes.end(),
            [](const Hole& a, const Hole& b) { return a.area < b.area; });
  for (const auto& tree : trees) {
    for (ClipperLib::PolyNode* k : tree->Childs) {
      ClipperLib::PolyNode* into = &root;
      if (!holes.empty() && k->Contour.size() >= 3) {
        const Box b = box_of(k->Contour);
        const double area = std::abs(ClipperLib::Area(k->Contour));
        for (const Hole& h : holes) {  // the smallest that holds it
          if (h.area <= area) continue;
          if (b.lo.x < h.box.lo.x || b.hi.x > h.box.hi.x || b.lo.y < h.box.lo.y ||
              b.hi.y > h.box.hi.y)
            continue;
          if (ClipperLib::PointInPolygon(k->Contour[0], h.node->Contour) != 1) continue;
          into = h.node;
          break;
        }
      }
      into->Childs.push_back(k);
    }
  }

  // In the union's order, for the record, then ordered for the head.
  std::vector<std::vector<Vec2>> unordered;
  in_tree_order(root, unordered);
  out.travel_unordered = travel_of(unordered);
  Vec2 head{0.0, 0.0};
  emit(root, head, out.cut);
  root.Childs.clear();  // the trees own them
  // A file with nothing to cut is no file (a stencil's sheet with no hole in it either; score
  // lines alone are something): say what took it all.
  const std::size_t sheet = s.mode == CutMode::stencil ? 1 : 0;
  if (out.cut.size() <= sheet && out.score.empty()) {
    throw InputError(in.name,
                     shapes.empty()  ? "/cut"
                     : removed > 0.0 ? "/cut/min_feature"
                                     : "/cut/min_area",
                     shapes.empty()
                         ? std::string("nothing to cut: no element and no curve band on the page")
                         : "nothing is left to cut: every piece is thinner than the minimum "
                           "feature of " +
                               format_number(feature, 4) + " mm or under the minimum area of " +
                               format_number(s.min_area, 4) +
                               " mm² (lower cut.min_feature, or draw the ornament larger)");
  }
  if (s.frame > 0.0 && s.mode != CutMode::stencil) {  // a stencil's sheet is the frame
    const double f = s.frame;
    Path frame = rectangle(f, f, out.width - f, out.height - f);
    out.cut.push_back(started_near(frame, head));
  }
  if (s.weed_box && s.mode != CutMode::stencil && !out.cut.empty()) {  // a stencil has its sheet
    // A rectangle round the design, 3 mm out (within the page), cut last: the vinyl outside
    // it peels away in one piece, and weeding starts from its edge.
    constexpr double kFar = std::numeric_limits<double>::infinity();
    Box all{{kFar, kFar}, {-kFar, -kFar}};
    for (const auto& c : out.cut) {
      for (Vec2 v : c) all.lo = glm::min(all.lo, v), all.hi = glm::max(all.hi, v);
    }
    constexpr double kWeedMargin = 3.0;
    const Path box =
        rectangle(std::max(0.0, all.lo.x - kWeedMargin), std::max(0.0, all.lo.y - kWeedMargin),
                  std::min(std::floor(out.width * kPerMm) / kPerMm, all.hi.x + kWeedMargin),
                  std::min(std::floor(out.height * kPerMm) / kPerMm, all.hi.y + kWeedMargin));
    out.cut.push_back(started_near(box, head));
  }
  out.travel = travel_of(out.cut);
  if (s.target == CutTarget::vinyl) out.overlap = kVinylOverlap;

  out.mirrored = s.mirror;
  if (s.mirror) {
    for (auto* layer : {&out.cut, &out.score}) {
      for (auto& c : *layer) {
        for (Vec2& v : c) v.x = out.width - v.x;
      }
    }
    for (auto& region : out.engrave) {
      for (auto& c : region) {
        for (Vec2& v : c) v.x = out.width - v.x;
      }
    }
  }
  return out;
}

std::vector<Vec2> overlap_tail(const std::vector<Vec2>& contour, double length) {
  std::vector<Vec2> tail;
  double left = length;
  for (std::size_t k = 0; k < contour.size() && left > 0.0; ++k) {
    const Vec2 a = contour[k], b = contour[(k + 1) % contour.size()];
    const double edge = std::hypot(b.x - a.x, b.y - a.y);
    if (edge >= left) {
      tail.push_back(a + (b - a) * (left / edge));
      break;
    }
    tail.push_back(b);
    left -= edge;
  }
  return tail;
}

std::string cut_svg(const Cut& cut, const std::string& title) {
  // Micrometres, as the cut is computed: the shortest text of the rounded value.
  auto num = [](double v) { return format_number(std::round(v * kPerMm) / kPerMm + 0.0); };
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\"" +
       num(cut.width) + "mm\" height=\"" + num(cut.height) + "mm\" viewBox=\"0 0 " +
       num(cut.width) + " " + num(cut.height) + "\">\n";
  std::string escaped;
  for (char c : title) {
    escaped += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  }
  s += "  <title>" + escaped + "</title>\n";
  auto layer = [&](const char* name, const char* colour,
                   const std::vector<std::vector<Vec2>>& paths, bool closed) {
    s += std::string("  <g id=\"") + name + "\" inkscape:label=\"" + name +
         "\" inkscape:groupmode=\"layer\">\n";
    for (const auto& p : paths) {
      if (p.size() < 2) continue;
      s += std::string("    <path style=\"fill:none;stroke:") + colour +
           ";stroke-width:0.025\" d=\"M";
      for (std::size_t k = 0; k < p.size(); ++k) {
        s += (k == 0 ? "" : k == 1 ? " L" : " ") + num(p[k].x) + "," + num(p[k].y);
      }
      if (closed && cut.overlap > 0.0) {
        // Back to the start and on along the first edges: no Z, the blade runs on.
        s += " " + num(p[0].x) + "," + num(p[0].y);
        for (Vec2 v : overlap_tail(p, cut.overlap)) s += " " + num(v.x) + "," + num(v.y);
        s += "\"/>\n";
      } else {
        s += closed ? " Z\"/>\n" : "\"/>\n";
      }
    }
    s += "  </g>\n";
  };
  s += "  <g id=\"ENGRAVE\" inkscape:label=\"ENGRAVE\" inkscape:groupmode=\"layer\">\n";
  for (const auto& region : cut.engrave) {
    s += "    <path style=\"fill:#000000;fill-rule:evenodd;stroke:none\" d=\"";
    for (const auto& c : region) {
      s += "M";
      for (std::size_t k = 0; k < c.size(); ++k) {
        s += (k == 0 ? "" : k == 1 ? " L" : " ") + num(c[k].x) + "," + num(c[k].y);
      }
      s += " Z ";
    }
    s.pop_back();
    s += "\"/>\n";
  }
  s += "  </g>\n";
  layer("SCORE", "#0000ff", cut.score, false);
  layer("CUT", "#ff0000", cut.cut, true);
  s += "</svg>\n";
  return s;
}

}  // namespace flourish
