// SVG path data (SVG 1.1 section 8.3 and its implementation notes, appendix F.6) and
// transform lists (section 7.6), parsed into absolute lines and cubics.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <optional>

#include "flourish/svg.hpp"
#include "svg_detail.hpp"

namespace flourish::svg {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

// A cursor over path data: numbers, flags and separators as the grammar has them.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::size_t pos() const { return pos_; }
  bool done() {
    skip_space();
    return pos_ >= text_.size();
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void advance() { ++pos_; }

  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }
  // Whitespace and at most one comma.
  void skip_separator() {
    skip_space();
    if (peek() == ',') {
      ++pos_;
      skip_space();
    }
  }
  // Whether a number can start here (after separators).
  bool at_number() {
    skip_space();
    const char c = peek();
    return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
  }

  double number() {
    skip_space();
    const auto n = scan_number(text_, pos_);
    if (!n) fail("expected a number");
    skip_separator();
    return *n;
  }

  // An arc flag: a single 0 or 1, which need not be followed by a separator.
  bool flag() {
    skip_space();
    const char c = peek();
    if (c != '0' && c != '1') fail("expected an arc flag (0 or 1)");
    ++pos_;
    skip_separator();
    return c == '1';
  }

  [[noreturn]] void fail(const std::string& reason) const { throw PathDataError{pos_, reason}; }
  [[noreturn]] void fail_limit(const std::string& reason) const {
    throw PathDataError{pos_, reason, true};
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

// Cubic control points of a circular arc of `sweep` radians (at most a quarter turn) on the
// unit circle from angle t0, mapped by the ellipse's axes.
void append_arc(Subpath& sub, Vec2 centre, double rx, double ry, double phi, double theta,
                double delta, Vec2 end) {
  const int pieces =
      std::max(1, static_cast<int>(std::ceil(std::abs(delta) / (std::numbers::pi / 2.0) - 1e-9)));
  const double step = delta / pieces;
  const double k = 4.0 / 3.0 * std::tan(step / 4.0);
  const double cp = std::cos(phi), sp = std::sin(phi);
  auto map = [&](double x, double y) {
    return centre + Vec2{cp * rx * x - sp * ry * y, sp * rx * x + cp * ry * y};
  };
  double t = theta;
  for (int i = 0; i < pieces; ++i) {
    const double t1 = t + step;
    const double c0 = std::cos(t), s0 = std::sin(t), c1 = std::cos(t1), s1 = std::sin(t1);
    Segment seg;
    seg.c1 = map(c0 - k * s0, s0 + k * c0);
    seg.c2 = map(c1 + k * s1, s1 - k * c1);
    seg.to = i + 1 == pieces ? end : map(c1, s1);
    sub.segments.push_back(seg);
    t = t1;
  }
}

// Endpoint to centre parameterisation (F.6.5), with out-of-range radii corrected (F.6.6).
void arc_to(Subpath& sub, Vec2 from, double rx, double ry, double angle_deg, bool large, bool sweep,
            Vec2 to) {
  if (from == to) return;  // F.6.2: omitted
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0.0 || ry == 0.0) {
    sub.segments.push_back(line_segment(from, to));
    return;
  }
  const double phi = std::fmod(angle_deg, 360.0) * std::numbers::pi / 180.0;
  const double cp = std::cos(phi), sp = std::sin(phi);
  const Vec2 h = 0.5 * (from - to);
  const Vec2 p{cp * h.x + sp * h.y, -sp * h.x + cp * h.y};
  const double lambda = (p.x * p.x) / (rx * rx) + (p.y * p.y) / (ry * ry);
  if (lambda > 1.0) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double rx2 = rx * rx, ry2 = ry * ry;
  const double num = rx2 * ry2 - rx2 * p.y * p.y - ry2 * p.x * p.x;
  const double den = rx2 * p.y * p.y + ry2 * p.x * p.x;
  double coef = den > 0.0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
  if (large == sweep) coef = -coef;
  const Vec2 cprime{coef * rx * p.y / ry, -coef * ry * p.x / rx};
  const Vec2 mid = 0.5 * (from + to);
  const Vec2 centre{cp * cprime.x - sp * cprime.y + mid.x, sp * cprime.x + cp * cprime.y + mid.y};
  auto angle = [](Vec2 u, Vec2 v) {
    const double a = std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y);
    return a;
  };
  const Vec2 u{(p.x - cprime.x) / rx, (p.y - cprime.y) / ry};
  const Vec2 v{(-p.x - cprime.x) / rx, (-p.y - cprime.y) / ry};
  const double theta = angle({1.0, 0.0}, u);
  double delta = angle(u, v);
  if (!sweep && delta > 0.0) delta -= 2.0 * std::numbers::pi;
  if (sweep && delta < 0.0) delta += 2.0 * std::numbers::pi;
  // Numbers so large that the arithmetic overflows leave no arc to draw: the chord stands in.
  if (!std::isfinite(delta) || !std::isfinite(theta) || !std::isfinite(rx) || !std::isfinite(ry) ||
      !std::isfinite(centre.x) || !std::isfinite(centre.y)) {
    sub.segments.push_back(line_segment(from, to));
    return;
  }
  append_arc(sub, centre, rx, ry, phi, theta, delta, to);
}

}  // namespace

Segment line_segment(Vec2 from, Vec2 to) {
  return {from + (to - from) / 3.0, from + (to - from) * (2.0 / 3.0), to, true};
}

std::optional<double> scan_number(std::string_view text, std::size_t& pos) {
  // sign? (digits (. digits?)? | . digits) ([eE] sign? digits)?
  std::size_t i = pos;
  auto digit = [&](std::size_t k) { return k < text.size() && text[k] >= '0' && text[k] <= '9'; };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  const std::size_t mantissa = i;
  while (digit(i)) ++i;
  bool any = i > mantissa;
  if (i < text.size() && text[i] == '.') {
    ++i;
    const std::size_t frac = i;
    while (digit(i)) ++i;
    any = any || i > frac;
  }
  if (!any) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    if (digit(j)) {  // "1em" or "2ex" is a number and a unit, not an exponent
      while (digit(j)) ++j;
      i = j;
    }
  }
  const std::string token(text.substr(pos, i - pos));
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || !std::isfinite(value)) return std::nullopt;
  pos = i;
  return value;
}

namespace {

// Parses `d` into `path`, which holds what was read when it throws.
void parse_into(std::string_view d, Path& path) {
  Scanner in(d);
  Vec2 current{}, start{};
  Vec2 last_cubic{}, last_quad{};  // reflected controls for S and T
  char previous = 0;               // the previous command, upper case
  std::size_t segments = 0;
  bool reserved = false;
  auto sub = [&]() -> Subpath& {
    if (path.empty()) in.fail("path data must begin with a moveto (M or m)");
    return path.back();
  };
  auto add = [&](const Segment& s) {
    if (++segments > kMaxPathSegments) in.fail_limit("more than 5,000,000 path segments");
    std::vector<Segment>& v = sub().segments;
    if (!reserved && v.size() == v.capacity() && v.size() >= 4096) {
      // The first long subpath: room at once for as many more as the rest of the text holds
      // at 8 bytes a segment, so that it is not copied as it grows (a copy briefly holds it
      // twice; room reserved and never written takes no memory). Once a path.
      reserved = true;
      v.reserve(v.size() + std::max(v.size(), (d.size() - in.pos()) / 8));
    }
    v.push_back(s);
    current = s.to;
  };
  // A drawing command after Z starts a new subpath at the closed one's start.
  auto ensure_open = [&]() {
    if (!path.empty() && path.back().closed) {
      path.push_back({current, {}, false});
    }
  };

  while (!in.done()) {
    const char cmd = in.peek();
    const bool letter = (cmd >= 'A' && cmd <= 'Z') || (cmd >= 'a' && cmd <= 'z');
    if (!letter) {
      in.fail(previous ? "expected a command letter"
                       : "path data must begin with a moveto (M or m)");
    }
    const bool rel = cmd >= 'a' && cmd <= 'z';
    const char up = static_cast<char>(rel ? cmd - 'a' + 'A' : cmd);
    if (std::string_view("MZLHVCSQTA").find(up) == std::string_view::npos) {
      in.fail(std::string("unknown path command '") + cmd + "'");
    }
    if (up != 'M' && path.empty()) in.fail("path data must begin with a moveto (M or m)");
    in.advance();
    if (up == 'Z') {
      sub().closed = true;
      current = start;
      previous = 'Z';
      in.skip_separator();
      continue;
    }
    bool first = true;
    // Each command takes one or more argument groups (implicit repeats).
    do {
      const Vec2 base = rel ? current : Vec2{};
      switch (up) {
        case 'M': {
          const double x = in.number(), y = in.number();
          const Vec2 p = base + Vec2{x, y};
          if (first) {
            path.push_back({p, {}, false});
            current = start = p;
          } else {  // later pairs are implicit lineto commands
            ensure_open();
            add(line_segment(current, p));
          }
          break;
        }
        case 'L': {
          const double x = in.number(), y = in.number();
          ensure_open();
          add(line_segment(current, base + Vec2{x, y}));
          break;
        }
        case 'H': {
          const double x = in.number();
          ensure_open();
          add(line_segment(current, {rel ? current.x + x : x, current.y}));
          break;
        }
        case 'V': {
          const double y = in.number();
          ensure_open();
          add(line_segment(current, {current.x, rel ? current.y + y : y}));
          break;
        }
        case 'C': {
          const double x1 = in.number(), y1 = in.number(), x2 = in.number(), y2 = in.number();
          const double x = in.number(), y = in.number();
          ensure_open();
          const Segment s{base + Vec2{x1, y1}, base + Vec2{x2, y2}, base + Vec2{x, y}, false};
          last_cubic = s.c2;
          add(s);
          break;
        }
        case 'S': {
          const double x2 = in.number(), y2 = in.number(), x = in.number(), y = in.number();
          ensure_open();
          const char prev = first ? previous : 'S';
          const Vec2 c1 = (prev == 'C' || prev == 'S') ? 2.0 * current - last_cubic : current;
          const Segment s{c1, base + Vec2{x2, y2}, base + Vec2{x, y}, false};
          last_cubic = s.c2;
          add(s);
          break;
        }
        case 'Q': {
          const double x1 = in.number(), y1 = in.number(), x = in.number(), y = in.number();
          ensure_open();
          const Vec2 q = base + Vec2{x1, y1}, to = base + Vec2{x, y};
          last_quad = q;
          add({current + (q - current) * (2.0 / 3.0), to + (q - to) * (2.0 / 3.0), to, false});
          break;
        }
        case 'T': {
          const double x = in.number(), y = in.number();
          ensure_open();
          const char prev = first ? previous : 'T';
          const Vec2 q = (prev == 'Q' || prev == 'T') ? 2.0 * current - last_quad : current;
          const Vec2 to = base + Vec2{x, y};
          last_quad = q;
          add({current + (q - current) * (2.0 / 3.0), to + (q - to) * (2.0 / 3.0), to, false});
          break;
        }
        case 'A': {
          const double rx = in.number(), ry = in.number(), angle = in.number();
          const bool large = in.flag(), sweep = in.flag();
          const double x = in.number(), y = in.number();
          ensure_open();
          const Vec2 to = base + Vec2{x, y};
          const std::size_t before = sub().segments.size();
          arc_to(sub(), current, rx, ry, angle, large, sweep, to);
          segments += sub().segments.size() - before;
          if (segments > kMaxPathSegments) in.fail_limit("more than 5,000,000 path segments");
          current = to;
          break;
        }
        default:
          break;
      }
      previous = up;
      first = false;
    } while (in.at_number());
  }
}

}  // namespace

Path parse_path_data(std::string_view d) {
  Path path;
  parse_into(d, path);
  return path;
}

Path parse_path_prefix(std::string_view d) {
  Path path;
  try {
    parse_into(d, path);
  } catch (const PathDataError&) {
    // What was read: at the segment limit, all of it that a drawing could hold.
  }
  return path;
}

}  // namespace flourish::svg
