// Affine maps, transform lists (SVG 1.1 section 7.6), and flattening.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "flourish/svg.hpp"
#include "svg_detail.hpp"

namespace flourish::svg {
namespace {

constexpr double kMaxCubicPieces = 65536.0;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

// Pieces of a uniform split of a cubic whose chords stay within `tolerance` of it: a piece
// of parameter length h deviates by at most (3/4) h^2 max|second difference| (the second
// derivative is 6 times the second differences of the controls). Capped, and 1 for
// coordinates that are not finite.
std::size_t cubic_pieces(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tolerance) {
  const double dd = std::max(glm::length(p0 - 2.0 * p1 + p2), glm::length(p1 - 2.0 * p2 + p3));
  const double n = std::ceil(std::sqrt(0.75 * dd / tolerance));
  if (!std::isfinite(n) || n < 1.0) return 1;
  return static_cast<std::size_t>(std::min(n, kMaxCubicPieces));
}

}  // namespace

Affine Affine::operator*(const Affine& q) const {
  return {a * q.a + c * q.b, b * q.a + d * q.b,     a * q.c + c * q.d,
          b * q.c + d * q.d, a * q.e + c * q.f + e, b * q.e + d * q.f + f};
}

double Affine::scale() const { return std::sqrt(std::abs(a * d - b * c)); }

Affine parse_transform(std::string_view text) {
  Affine m;
  std::size_t i = 0;
  auto skip = [&]() {
    while (i < text.size() && (is_space(text[i]) || text[i] == ',')) ++i;
  };
  auto fail = [&](const std::string& reason) { throw TransformError{i, reason}; };
  skip();
  while (i < text.size()) {
    const std::size_t name_start = i;
    while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
    const std::string name(text.substr(name_start, i - name_start));
    if (name.empty()) fail("expected a transform name");
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size() || text[i] != '(') fail("expected '(' after " + name);
    ++i;
    std::vector<double> args;
    for (;;) {
      // Numbers are separated by spaces and at most one comma.
      while (i < text.size() && is_space(text[i])) ++i;
      if (i < text.size() && text[i] == ',' && !args.empty()) {
        ++i;
        while (i < text.size() && is_space(text[i])) ++i;
        if (i < text.size() && (text[i] == ',' || text[i] == ')'))
          fail("expected a number after ','");
      }
      if (i < text.size() && text[i] == ')') {
        ++i;
        break;
      }
      const auto n = scan_number(text, i);
      if (!n) fail("expected a number or ')' in " + name + "(...)");
      args.push_back(*n);
      if (args.size() > 6) fail("too many numbers in " + name + "(...)");
    }
    auto want = [&](std::initializer_list<std::size_t> counts) {
      for (std::size_t c : counts) {
        if (args.size() == c) return;
      }
      std::string allowed;
      for (std::size_t c : counts) allowed += (allowed.empty() ? "" : " or ") + std::to_string(c);
      fail(name + "(...) takes " + allowed + " numbers, not " + std::to_string(args.size()));
    };
    Affine t;
    if (name == "matrix") {
      want({6});
      t = {args[0], args[1], args[2], args[3], args[4], args[5]};
    } else if (name == "translate") {
      want({1, 2});
      t.e = args[0];
      t.f = args.size() > 1 ? args[1] : 0.0;
    } else if (name == "scale") {
      want({1, 2});
      t.a = args[0];
      t.d = args.size() > 1 ? args[1] : args[0];
    } else if (name == "rotate") {
      want({1, 3});
      const double r = radians(args[0]);
      const Affine rot{std::cos(r), std::sin(r), -std::sin(r), std::cos(r), 0, 0};
      if (args.size() == 3) {
        t = Affine{1, 0, 0, 1, args[1], args[2]} * rot * Affine{1, 0, 0, 1, -args[1], -args[2]};
      } else {
        t = rot;
      }
    } else if (name == "skewX") {
      want({1});
      t.c = std::tan(radians(args[0]));
    } else if (name == "skewY") {
      want({1});
      t.b = std::tan(radians(args[0]));
    } else {
      i = name_start;
      fail("unknown transform '" + name + "'");
    }
    m = m * t;
    skip();
  }
  return m;
}

void transform(Path& path, const Affine& m) {
  for (Subpath& s : path) {
    s.start = m.apply(s.start);
    for (Segment& seg : s.segments) {
      seg.c1 = m.apply(seg.c1);
      seg.c2 = m.apply(seg.c2);
      seg.to = m.apply(seg.to);
    }
  }
}

Path transformed(const Path& path, const Affine& m) {
  Path out = path;
  transform(out, m);
  return out;
}

std::size_t flattened_size(const Path& path, double tolerance) {
  std::size_t n = 0;
  for (const Subpath& sub : path) {
    n += 2;  // the start, and the closing point
    Vec2 at = sub.start;
    for (const Segment& seg : sub.segments) {
      n += seg.line ? 1 : cubic_pieces(at, seg.c1, seg.c2, seg.to, tolerance);
      at = seg.to;
    }
  }
  return n;
}

std::vector<std::vector<Vec2>> flatten(const Path& path, double tolerance) {
  std::vector<std::vector<Vec2>> out;
  for (const Subpath& s : path) {
    std::vector<Vec2> line{s.start};
    Vec2 at = s.start;
    for (const Segment& seg : s.segments) {
      if (seg.line) {
        line.push_back(seg.to);
      } else {
        const std::size_t n = cubic_pieces(at, seg.c1, seg.c2, seg.to, tolerance);
        for (std::size_t k = 1; k < n; ++k) {
          const double t = static_cast<double>(k) / static_cast<double>(n), u = 1.0 - t;
          line.push_back(u * u * u * at + 3.0 * u * u * t * seg.c1 + 3.0 * u * t * t * seg.c2 +
                         t * t * t * seg.to);
        }
        line.push_back(seg.to);
      }
      at = seg.to;
    }
    if (s.closed && line.back() != s.start) line.push_back(s.start);
    out.push_back(std::move(line));
  }
  return out;
}

namespace {

// A straight piece, in floats, in the path's box mapped onto [0, 1) by a power of two (exact
// for coordinates of up to 24 bits, finite for any): half the memory of a path's own
// doubles, for a count that needs no more (a path of millions of segments is counted beside
// itself). Orientations of floats are exact in doubles.
struct Piece {
  glm::vec2 fa, fb;
  Vec2 a() const { return Vec2(fa); }
  Vec2 b() const { return Vec2(fb); }
};

// Twice the signed area of (p, q, r): its sign says on which side of pq r lies.
double orient(Vec2 p, Vec2 q, Vec2 r) {
  return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
}

// Where two pieces cross properly (each one's ends strictly on either side of the other):
// touching ends and collinear overlaps are no crossing.
std::optional<Vec2> crossing(const Piece& s, const Piece& t) {
  const double d1 = orient(s.a(), s.b(), t.a()), d2 = orient(s.a(), s.b(), t.b());
  if (!((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))) return std::nullopt;
  const double d3 = orient(t.a(), t.b(), s.a()), d4 = orient(t.a(), t.b(), s.b());
  if (!((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) return std::nullopt;
  return s.a() + (s.b() - s.a()) * (d3 / (d3 - d4));
}

struct Box {
  Vec2 lo, hi;
  // Half-open but for the box of everything, whose far edges hold no proper crossing.
  bool holds(Vec2 p) const { return p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y; }
};

// Whether a piece meets a box widened by a margin (so that a piece through a crossing on the
// box's edge is filed there too, whatever the rounding): their boxes overlap and the box's
// corners are not all strictly on one side of the piece's line.
constexpr double kMargin = 1e-6;  // of the path's box, which is [0, 1)
bool meets(const Piece& p, const Box& box) {
  const Box b{box.lo - kMargin, box.hi + kMargin};
  if (std::max(p.a().x, p.b().x) < b.lo.x || std::min(p.a().x, p.b().x) > b.hi.x ||
      std::max(p.a().y, p.b().y) < b.lo.y || std::min(p.a().y, p.b().y) > b.hi.y) {
    return false;
  }
  const double s0 = orient(p.a(), p.b(), b.lo), s1 = orient(p.a(), p.b(), {b.hi.x, b.lo.y}),
               s2 = orient(p.a(), p.b(), b.hi), s3 = orient(p.a(), p.b(), {b.lo.x, b.hi.y});
  return !((s0 > 0 && s1 > 0 && s2 > 0 && s3 > 0) || (s0 < 0 && s1 < 0 && s2 < 0 && s3 < 0));
}

struct Counter {
  const std::vector<Piece>& pieces;
  std::size_t limit;
  std::size_t& work;  // pieces filed and pairs tested that may still be done
  std::size_t found = 0;

  bool spend(std::size_t units) {
    if (units > work) {
      work = 0;
      return false;
    }
    work -= units;
    return true;
  }
  bool too_much() const { return work == 0; }
  bool done() const { return found >= limit || too_much(); }
  void give_up() { found = limit; }

  void count(const Box& box, const std::vector<std::uint32_t>& ids, int depth) {
    constexpr std::size_t kFew = 16;
    constexpr int kDeepest = 48;
    auto test_all = [&] {
      if (!spend(ids.size() * (ids.size() - 1) / 2)) return give_up();
      for (std::size_t u = 0; u < ids.size(); ++u) {
        for (std::size_t v = u + 1; v < ids.size(); ++v) {
          const std::optional<Vec2> x = crossing(pieces[ids[u]], pieces[ids[v]]);
          if (x && box.holds(*x) && ++found >= limit) return;
        }
      }
    };
    if (ids.size() <= kFew || depth == kDeepest) return test_all();
    // Halved across x or y, whichever files fewer pieces twice (long level strokes, a
    // hatching, are split between rows, not cut into columns).
    const Vec2 mid = 0.5 * (box.lo + box.hi);
    auto halves = [&](bool across_x) {
      std::array<Box, 2> h{box, box};
      if (across_x) {
        h[0].hi.x = h[1].lo.x = mid.x;
      } else {
        h[0].hi.y = h[1].lo.y = mid.y;
      }
      return h;
    };
    // Judged by at most 64 of the pieces, evenly spread.
    std::size_t filed_x = 0, filed_y = 0;
    const std::array<Box, 2> hx = halves(true), hy = halves(false);
    const std::size_t stride = std::max<std::size_t>(1, ids.size() / 64);
    for (std::size_t u = 0; u < ids.size(); u += stride) {
      const Piece& p = pieces[ids[u]];
      filed_x += (meets(p, hx[0]) ? 1 : 0) + (meets(p, hx[1]) ? 1 : 0);
      filed_y += (meets(p, hy[0]) ? 1 : 0) + (meets(p, hy[1]) ? 1 : 0);
    }
    const std::array<Box, 2>& chosen = filed_x <= filed_y ? hx : hy;
    std::array<std::vector<std::uint32_t>, 2> parts;
    for (std::size_t h = 0; h < 2; ++h) {
      for (const std::uint32_t k : ids) {
        if (meets(pieces[k], chosen[h])) parts[h].push_back(k);
      }
      if (!spend(parts[h].size())) return give_up();
    }
    // Pieces that halving does not part (lying on one another, or all through one point)
    // are tested as they are.
    if (parts[0].size() == ids.size() && parts[1].size() == ids.size()) return test_all();
    for (std::size_t h = 0; h < 2 && !done(); ++h) {
      if (parts[h].size() >= 2) count(chosen[h], parts[h], depth + 1);
    }
  }
};

}  // namespace

std::size_t crossings(const Path& path, std::size_t limit, std::size_t& work) {
  // The path's box, which its pieces are mapped into.
  Vec2 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  for (const Subpath& sp : path) {
    lo = glm::min(lo, sp.start), hi = glm::max(hi, sp.start);
    for (const Segment& s : sp.segments) {
      lo = glm::min(lo, glm::min(s.to, glm::min(s.c1, s.c2)));
      hi = glm::max(hi, glm::max(s.to, glm::max(s.c1, s.c2)));
    }
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(extent > 0.0)) return 0;                                  // a point, or nothing
  if (!std::isfinite(extent)) return limit;                       // beyond any count
  const double scale = std::ldexp(1.0, -std::ilogb(extent) - 1);  // extent * scale in [0.5, 1)
  // The pieces, every subpath closed as a fill closes it.
  std::vector<Piece> pieces;
  auto add = [&](Vec2 a, Vec2 b) {
    const glm::vec2 fa((a - lo) * scale), fb((b - lo) * scale);
    if (fa != fb) pieces.push_back({fa, fb});
  };
  for (const Subpath& sp : path) {
    Vec2 at = sp.start;
    for (const Segment& s : sp.segments) {
      if (s.line) {
        add(at, s.to);
      } else {
        add(at, s.c1), add(s.c1, s.c2), add(s.c2, s.to);
      }
      at = s.to;
    }
    add(at, sp.start);
  }
  const std::size_t n = pieces.size();
  if (n < 2 || limit == 0) return 0;
  Box all{pieces[0].a(), pieces[0].a()};
  for (const Piece& p : pieces) {
    all.lo = glm::min(all.lo, glm::min(p.a(), p.b()));
    all.hi = glm::max(all.hi, glm::max(p.a(), p.b()));
  }
  // A grid over the box; each piece is filed in the cells of the rows it spans, between
  // where it enters and leaves each row (with a margin). A cell of a few pieces has its
  // pairs tested; a crowded one is halved again and again (Counter). A crossing is counted
  // in the one cell or box holding it (half-open, every edge computed one way, so never
  // twice). Work is drawn from `work`: when it runs out, the pieces crowd so that drawing
  // them costs as much as `limit` crossings would.
  Counter counter{pieces, limit, work};
  const double w = all.hi.x - all.lo.x, h = all.hi.y - all.lo.y;
  // Cells as wide as a typical piece is long (the median of up to 1,025 of them), so that
  // most pieces are filed once or twice, and at most about n / 4 of them: long strokes (a
  // hatching) are left to the halving.
  std::vector<double> lengths;
  for (std::size_t k = 0; k < n; k += std::max<std::size_t>(1, n / 1024)) {
    lengths.push_back(glm::length(pieces[k].b() - pieces[k].a()));
  }
  std::nth_element(lengths.begin(),
                   lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2),
                   lengths.end());
  const double typical = std::max(lengths[lengths.size() / 2], 1e-6);
  const double cells = std::clamp(static_cast<double>(n) / 4.0, 1.0, 4194304.0);
  double cols = std::clamp(std::ceil(w / typical), 1.0, cells);
  double rows = std::clamp(std::ceil(h / typical), 1.0, cells);
  if (cols * rows > cells) {
    const double shrink = std::sqrt(cols * rows / cells);
    cols = std::max(1.0, std::floor(cols / shrink));
    rows = std::max(1.0, std::floor(rows / shrink));
    if (cols * rows > cells) (cols > rows ? cols : rows) = std::floor(cells / std::min(cols, rows));
  }
  const auto nx = static_cast<std::size_t>(cols), ny = static_cast<std::size_t>(rows);
  const double sx = std::max(w, 1e-12) / static_cast<double>(nx);
  const double sy = std::max(h, 1e-12) / static_cast<double>(ny);
  auto edge_x = [&](std::size_t c) {
    return c >= nx ? all.hi.x : all.lo.x + static_cast<double>(c) * sx;
  };
  auto edge_y = [&](std::size_t r) {
    return r >= ny ? all.hi.y : all.lo.y + static_cast<double>(r) * sy;
  };
  auto column = [&](double x) {
    return static_cast<std::size_t>(
        std::clamp(std::floor((x - all.lo.x) / sx), 0.0, static_cast<double>(nx - 1)));
  };
  auto row = [&](double y) {
    return static_cast<std::size_t>(
        std::clamp(std::floor((y - all.lo.y) / sy), 0.0, static_cast<double>(ny - 1)));
  };
  auto file = [&](std::size_t k, auto&& visit) {
    const Piece& p = pieces[k];
    const std::size_t r0 = row(std::min(p.a().y, p.b().y) - kMargin);
    const std::size_t r1 = row(std::max(p.a().y, p.b().y) + kMargin);
    const double dy = p.b().y - p.a().y;
    for (std::size_t r = r0; r <= r1; ++r) {
      // The piece's x over the row's span of y (its whole x range when it is level).
      double x0 = std::min(p.a().x, p.b().x), x1 = std::max(p.a().x, p.b().x);
      if (dy != 0.0) {
        const double ya = edge_y(r), yb = edge_y(r + 1);
        const double ta = std::clamp((ya - p.a().y) / dy, 0.0, 1.0);
        const double tb = std::clamp((yb - p.a().y) / dy, 0.0, 1.0);
        const double xa = p.a().x + (p.b().x - p.a().x) * ta,
                     xb = p.a().x + (p.b().x - p.a().x) * tb;
        x0 = std::max(x0, std::min(xa, xb) - 0.5 * sx);
        x1 = std::min(x1, std::max(xa, xb) + 0.5 * sx);
      }
      const std::size_t c1 = column(x1 + kMargin);
      for (std::size_t c = column(x0 - kMargin); c <= c1; ++c) visit(r * nx + c);
    }
  };
  std::vector<std::uint32_t> start(nx * ny + 1, 0);
  std::size_t filings = 0;
  for (std::size_t k = 0; k < n; ++k) {
    file(k, [&](std::size_t cell) {
      ++start[cell + 1];
      ++filings;
    });
    if (filings > 8 * n + 16000000) {  // its memory: as crowded as work running out
      work = 0;
      return limit;
    }
  }
  if (!counter.spend(filings)) return limit;
  for (std::size_t c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> filed(filings);
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) {
      file(k, [&](std::size_t cell) { filed[next[cell]++] = static_cast<std::uint32_t>(k); });
    }
  }
  std::vector<std::uint32_t> ids;
  for (std::size_t cell = 0; cell < nx * ny && !counter.done(); ++cell) {
    if (start[cell + 1] - start[cell] < 2) continue;
    ids.assign(filed.begin() + start[cell], filed.begin() + start[cell + 1]);
    const std::size_t c = cell % nx, r = cell / nx;
    // The last column and row end at the box's far edge, which holds no proper crossing.
    counter.count(Box{{edge_x(c), edge_y(r)}, {edge_x(c + 1), edge_y(r + 1)}}, ids, 0);
  }
  return std::min(counter.found, limit);
}

}  // namespace flourish::svg
