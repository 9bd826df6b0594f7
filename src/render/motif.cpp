// Motif measurement: the document drawn by librsvg into an A8 surface of 512 pixels along
// its longer side; the ink's farthest pixel corner from the anchor, the circle it needs to
// stand on its anchor, and its summed alpha.
#include "flourish/motif.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "flourish/artwork.hpp"
#include "flourish/error.hpp"
#include "flourish/svg.hpp"

namespace flourish {
namespace {

constexpr double kMeasureCells = 512.0;  // cells along the box's longer side

// The process's measured motifs, by what decides a measurement: the document's bytes, the
// folder its own images resolve in, the anchor and the up. Bounded: past kCacheBytes of
// documents it starts again (an editor swapping motifs all day must not grow for ever).
class MotifCache {
 public:
  static MotifCache& instance() {
    static MotifCache cache;
    return cache;
  }
  static std::string key(std::string_view text, const std::filesystem::path& base_dir,
                         const MotifOptions& options) {
    std::string k;
    const std::string dir = base_dir.string();
    k.reserve(text.size() + dir.size() + 64);
    const double numbers[] = {options.anchor ? 1.0 : 0.0, options.anchor.value_or(Vec2{}).x,
                              options.anchor.value_or(Vec2{}).y, options.up.x, options.up.y};
    k.append(reinterpret_cast<const char*>(numbers), sizeof numbers);
    k.append(dir).push_back('\0');
    k.append(options.language).push_back('\0');
    k.append(text);
    return k;
  }
  std::optional<Motif> find(const std::string& k) {
    std::lock_guard lock(mutex_);
    auto it = motifs_.find(k);
    if (it == motifs_.end()) return std::nullopt;
    ++stats_.reused;
    return it->second;
  }
  void store(std::string k, const Motif& m) {
    std::lock_guard lock(mutex_);
    ++stats_.measured;
    bytes_ += k.size() + m.svg.size();
    if (bytes_ > kCacheBytes) {
      motifs_.clear();
      bytes_ = k.size() + m.svg.size();
    }
    motifs_.insert_or_assign(std::move(k), m);
    stats_.entries = motifs_.size();
  }
  MotifCacheStats stats() {
    std::lock_guard lock(mutex_);
    return stats_;
  }
  void clear() {
    std::lock_guard lock(mutex_);
    motifs_.clear();
    bytes_ = 0;
    stats_ = {};
  }

 private:
  static constexpr std::size_t kCacheBytes = std::size_t{256} << 20;
  std::mutex mutex_;
  std::unordered_map<std::string, Motif> motifs_;
  std::size_t bytes_ = 0;
  MotifCacheStats stats_;
};

Motif measure_motif(std::string_view text, const std::string& name,
                    const std::filesystem::path& base_dir, const MotifOptions& options);

}  // namespace

MotifCacheStats motif_cache_stats() { return MotifCache::instance().stats(); }
void clear_motif_cache() { MotifCache::instance().clear(); }

Motif read_motif(std::string_view text, const std::string& name,
                 const std::filesystem::path& base_dir, const MotifOptions& options) {
  if (svg::is_gzip(text)) {
    return read_motif(svg::svg_text(std::string(text), name), name, base_dir, options);
  }
  MotifCache& cache = MotifCache::instance();
  std::string k = MotifCache::key(text, base_dir, options);
  if (std::optional<Motif> m = cache.find(k)) {
    m->name = name;
    return std::move(*m);
  }
  Motif m = measure_motif(text, name, base_dir, options);
  cache.store(std::move(k), m);
  return m;
}

namespace {

Motif measure_motif(std::string_view text, const std::string& name,
                    const std::filesystem::path& base_dir, const MotifOptions& options) {
  const svg::ReadOptions read{.language = options.language};
  const svg::Document doc = svg::read_svg(text, name, read);
  if (!(doc.width_px > 0.0 && doc.height_px > 0.0)) {
    throw InputError(name, "",
                     "the motif has no size: give its root a viewBox, or a width and height");
  }
  Motif m;
  m.name = name;
  m.svg = svg::normalized_svg(text, name, read);
  m.base_dir = base_dir;
  svg::referenced_files(m.svg, name, base_dir);  // refuses a pipe before librsvg waits on it
  m.width = doc.width_px;
  m.height = doc.height_px;
  const Vec2 fraction = options.anchor.value_or(Vec2{0.5, 0.5});
  m.anchor = Vec2{fraction.x * m.width, fraction.y * m.height};
  const double up_len = glm::length(options.up);
  m.up = up_len > 0.0 ? options.up / up_len : Vec2{0.0, -1.0};

  // Draw it at its own size scaled so that the longer side has kMeasureCells cells: the
  // mask's cell is then box units per cell.
  const double cell = std::max(m.width, m.height) / kMeasureCells;
  Artwork art;
  art.name = name;
  art.svg = m.svg;
  art.base_dir = base_dir;
  art.width = m.width;
  art.height = m.height;
  Warnings warnings;
  const CoverageMask mask = rasterize_artwork({art}, m.width, m.height, cell, warnings);
  double ink = 0.0, far2 = 0.0, centre2 = 0.0;
  bool any = false;
  auto each_inked_cell = [&](auto&& visit) {
    for (int j = 0; j < mask.height; ++j) {
      for (int i = 0; i < mask.width; ++i) {
        const std::uint8_t a =
            mask.coverage[static_cast<std::size_t>(j) * static_cast<std::size_t>(mask.width) +
                          static_cast<std::size_t>(i)];
        if (a != 0) visit(Vec2{i * mask.cell, j * mask.cell}, mask.cell, a);
      }
    }
  };
  // The farthest corner of any inked cell from the anchor and from the centre (every point
  // of the cell is nearer), the ink's box and its sum.
  auto farthest2 = [](Vec2 lo, Vec2 hi, Vec2 from) {
    const double dx = std::max(std::abs(lo.x - from.x), std::abs(hi.x - from.x));
    const double dy = std::max(std::abs(lo.y - from.y), std::abs(hi.y - from.y));
    return dx * dx + dy * dy;
  };
  each_inked_cell([&](Vec2 lo, double size, std::uint8_t a) {
    const Vec2 hi = lo + Vec2{size, size};
    ink += a / 255.0;
    m.ink_min = any ? glm::min(m.ink_min, lo) : lo;
    m.ink_max = any ? glm::max(m.ink_max, hi) : hi;
    any = true;
    far2 = std::max(far2, farthest2(lo, hi, m.anchor));
    centre2 = std::max(centre2, farthest2(lo, hi, Vec2{m.width / 2.0, m.height / 2.0}));
  });
  // Standing: the diameter each ink corner q (from the anchor) asks of a circle resting on the
  // anchor, its centre up from there, widened by e: |q - (D/2) up| <= D/2 + e, that is
  // D >= (|q|^2 - e^2) / (q . up + e). Ink within 3e of the anchor (the foot of a stem, drawn
  // a little past it) is where the curve is, and asks nothing. e is a fraction of the ink's
  // own size, so that a small drawing on a large page is judged as itself.
  const Vec2 extent = m.ink_max - m.ink_min;
  const double e = kStandTolerance * std::max(extent.x, extent.y);
  double stand = 0.0;
  bool can_stand = any;
  each_inked_cell([&](Vec2 lo, double size, std::uint8_t) {
    for (Vec2 corner : {lo, lo + Vec2{size, 0.0}, lo + Vec2{0.0, size}, lo + Vec2{size, size}}) {
      const Vec2 q = corner - m.anchor;
      const double q2 = glm::dot(q, q);
      if (q2 <= 9.0 * e * e) continue;
      const double along = glm::dot(q, m.up) + e;
      if (along <= 0.0) {
        can_stand = false;  // below the anchor: no circle resting there holds it
      } else {
        stand = std::max(stand, (q2 - e * e) / along);
      }
    }
  });
  m.radius = std::sqrt(far2);
  m.centre_radius = std::sqrt(centre2);
  m.stand = can_stand ? stand : 0.0;
  m.coverage = ink * mask.cell * mask.cell / (m.width * m.height);
  return m;
}

}  // namespace

bool anchor_near_ink(const Motif& m) {
  const double slack = 0.06 * std::max(m.width, m.height);
  const Vec2 a = m.anchor;
  return a.x >= m.ink_min.x - slack && a.x <= m.ink_max.x + slack && a.y >= m.ink_min.y - slack &&
         a.y <= m.ink_max.y + slack;
}

Motif load_motif(const std::filesystem::path& file, const MotifOptions& options) {
  const std::string name = file.string();
  return read_motif(svg::read_svg_text(file), name, file.parent_path(), options);
}

}  // namespace flourish
