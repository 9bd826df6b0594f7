// Affine maps, transform lists (SVG 1.1 section 7.6), and flattening.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>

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

}  // namespace flourish::svg
