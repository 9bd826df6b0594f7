// The cut, in steps: each motif's outline once, in its own coordinates (outline_motif: its
// filled regions by their fill rule and its strokes outlined at their width, joins and caps,
// all united); the elements' outlines placed on the page in millimetres, with the curves'
// bands, united and clipped to the page in one Clipper pass (unite); cleaned (clean: the
// opening that removes slivers and necks, the kerf, small islands and holes); ordered for
// the head (order). Clipper works in integers: a micrometre each.
#include "flourish/cut.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <polyclipping/clipper.hpp>
#include <string>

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

// The union of `paths` (any orientation, by `rule`), as Clipper's simple polygons.
Paths united(const Paths& paths, ClipperLib::PolyFillType rule) {
  ClipperLib::Clipper c;
  c.StrictlySimple(true);
  c.AddPaths(paths, ClipperLib::ptSubject, true);
  Paths out;
  c.Execute(ClipperLib::ctUnion, out, rule, rule);
  return out;
}

// Paths grown (or shrunk, delta < 0) by delta, corners rounded.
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

MotifOutline outline_motif(const CutMotif& motif, double largest_mm_per_unit, Warnings& warnings) {
  MotifOutline out;
  // Clipper units per box unit such that a box unit of the largest element is kPerMm per mm.
  out.per_unit = std::max(largest_mm_per_unit, 1e-9) * kPerMm;
  const double box_scale = motif.to_box.scale();
  const double tolerance = kTolerance / std::max(largest_mm_per_unit * box_scale, 1e-12);
  Paths all;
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
      for (const Path& region : united(lines, rule)) all.push_back(region);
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
    }
  }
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

// How far the head at `p` is from a contour's box: what chooses the next contour.
double box_distance(const Path& path, Vec2 p) {
  ClipperLib::cInt x0 = std::numeric_limits<ClipperLib::cInt>::max(), y0 = x0;
  ClipperLib::cInt x1 = std::numeric_limits<ClipperLib::cInt>::min(), y1 = x1;
  for (const IntPoint& ip : path) {
    x0 = std::min(x0, ip.X), x1 = std::max(x1, ip.X);
    y0 = std::min(y0, ip.Y), y1 = std::max(y1, ip.Y);
  }
  const Vec2 lo = to_mm({x0, y0}), hi = to_mm({x1, y1});
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  return dx * dx + dy * dy;
}

// The contours under `node` (its children's, then its own): what lies inside a contour is cut
// before it, so that a piece does not move before its holes are cut. Siblings go nearest
// (by their boxes) first from where the head stands.
void emit(const ClipperLib::PolyNode& node, Vec2& head, std::vector<std::vector<Vec2>>& out) {
  std::vector<const ClipperLib::PolyNode*> left(node.Childs.begin(), node.Childs.end());
  while (!left.empty()) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < left.size() && best_d > 0.0; ++k) {
      const double d = box_distance(left[k]->Contour, head);
      if (d < best_d) best_d = d, best = k;
    }
    const ClipperLib::PolyNode* next = left[best];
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

Path rectangle(double x0, double y0, double x1, double y1) {
  return {to_int({x0, y0}), to_int({x1, y0}), to_int({x1, y1}), to_int({x0, y1})};
}

}  // namespace

Cut make_cut(const CutInput& in) {
  const CutSettings& s = in.settings;
  if (s.mode != CutMode::pieces) {
    throw InputError(in.name, "/cut/mode",
                     std::string("\"") + (s.mode == CutMode::lace ? "lace" : "stencil") +
                         "\" is not made by this version of flourish yet; use \"pieces\"");
  }
  if (s.target == CutTarget::vinyl || s.engrave_detail || s.weed_box) {
    throw InputError(in.name,
                     s.target == CutTarget::vinyl ? "/cut/target"
                     : s.engrave_detail           ? "/cut/engrave_detail"
                                                  : "/cut/weed_box",
                     "not made by this version of flourish yet");
  }
  Cut out;
  out.width = in.width * in.mm_per_unit;
  out.height = in.height * in.mm_per_unit;
  if (2.0 * s.frame >= std::min(out.width, out.height) && s.frame > 0.0) {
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
    if (largest[k] > 0.0) outlines[k] = outline_motif(in.motifs[k], largest[k], out.warnings);
  }

  // Every element's outline on the page, a flipped one turned back to positive.
  Paths shapes;
  for (const CutElement& e : in.elements) {
    if (e.motif >= outlines.size()) continue;
    const MotifOutline& o = outlines[e.motif];
    const svg::Affine& t = e.transform;
    const bool mirrored = t.a * t.d - t.b * t.c < 0.0;
    for (const Path& p : o.paths) {
      Path placed;
      placed.reserve(p.size());
      for (const IntPoint& ip : p) {
        const Vec2 box{static_cast<double>(ip.X) / o.per_unit,
                       static_cast<double>(ip.Y) / o.per_unit};
        placed.push_back(to_int(t.apply(box) * in.mm_per_unit));
      }
      if (mirrored) std::reverse(placed.begin(), placed.end());
      shapes.push_back(std::move(placed));
    }
  }
  // The curves' bands, and their centre lines to score.
  for (const CutCurve& c : in.curves) {
    if (!c.drawn || c.polyline.size() < 2) continue;
    Path line;
    for (Vec2 v : c.polyline) line.push_back(to_int(v * in.mm_per_unit));
    if (s.curve && c.width > 0.0) {
      ClipperLib::ClipperOffset o;
      o.ArcTolerance = kTolerance * kPerMm;
      o.AddPath(line, ClipperLib::jtRound,
                c.closed ? ClipperLib::etClosedLine : ClipperLib::etOpenRound);
      Paths band;
      o.Execute(band, 0.5 * c.width * in.mm_per_unit * kPerMm);
      shapes.insert(shapes.end(), band.begin(), band.end());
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

  // United and cleaned: the opening removes what is thinner than min_feature (slivers, necks)
  // and rounds corners to half of it, as a beam of that width would; the kerf grows what is
  // left; all of it inside the page.
  Paths pieces = united(shapes, ClipperLib::pftNonZero);
  const double before = [&] {
    double a = 0.0;
    for (const Path& p : pieces) a += area_mm2(p);
    return a;
  }();
  const double feature = s.feature();
  if (feature > 0.0 && !pieces.empty()) {
    pieces = united(offset(offset(pieces, -feature / 2.0), feature / 2.0), ClipperLib::pftNonZero);
    double after = 0.0;
    for (const Path& p : pieces) after += area_mm2(p);
    if (before - after > 0.001 * std::max(before, 1.0)) {
      out.warnings.push_back({"cut-min-feature", "cut: " + format_number(before - after, 4) +
                                                     " mm² thinner than the minimum feature of " +
                                                     format_number(feature, 4) +
                                                     " mm removed (slivers, necks, tips)"});
    }
  }
  // Pieces closer than the tolerance become one (no beam could cut between them): closed by
  // half of it, after the opening, which would part them again.
  const double join = kTolerance / 2.0 + 0.001;  // a micrometre more, for the integer grid
  pieces = united(offset(offset(pieces, join), -join), ClipperLib::pftNonZero);
  pieces = offset(pieces, s.kerf / 2.0);

  ClipperLib::PolyTree tree;
  {
    ClipperLib::Clipper c;
    c.StrictlySimple(true);
    c.AddPaths(pieces, ClipperLib::ptSubject, true);
    c.AddPath(rectangle(0.0, 0.0, out.width, out.height), ClipperLib::ptClip, true);
    c.Execute(ClipperLib::ctIntersection, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  }
  // Islands and holes smaller than min_area are dropped (a hole with its islands).
  std::size_t dropped = 0;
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
  prune(prune, tree);

  if (dropped > 0) {
    out.warnings.push_back({"cut-min-area", "cut: " + std::to_string(dropped) +
                                                " island(s) or hole(s) under the minimum area of " +
                                                format_number(s.min_area, 4) + " mm² dropped"});
  }

  // In the union's order, for the record, then ordered for the head.
  std::vector<std::vector<Vec2>> unordered;
  in_tree_order(tree, unordered);
  out.travel_unordered = travel_of(unordered);
  Vec2 head{0.0, 0.0};
  emit(tree, head, out.cut);
  if (s.frame > 0.0) {
    const double f = s.frame;
    Path frame = rectangle(f, f, out.width - f, out.height - f);
    out.cut.push_back(started_near(frame, head));
  }
  out.travel = travel_of(out.cut);

  if (s.mirror) {
    for (auto* layer : {&out.cut, &out.score}) {
      for (auto& c : *layer) {
        for (Vec2& v : c) v.x = out.width - v.x;
      }
    }
  }
  return out;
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
      s += closed ? " Z\"/>\n" : "\"/>\n";
    }
    s += "  </g>\n";
  };
  layer("ENGRAVE", "#000000", {}, true);
  layer("SCORE", "#0000ff", cut.score, false);
  layer("CUT", "#ff0000", cut.cut, true);
  s += "</svg>\n";
  return s;
}

}  // namespace flourish
