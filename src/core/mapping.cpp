// Radius-to-motif mapping (thesis 6.2). With smart ranges the enabled motifs' ranges are
// made to tile [min, max] in list order: the first starts at the minimum, each starts where
// the previous enabled one ends, the last ends at the maximum; so disabling a motif widens
// its neighbour and every proxy gets a motif. Without, ranges are as given and the lowest
// index wins an overlap.
#include <algorithm>

#include "flourish/layout.hpp"
#include "regions.hpp"

namespace flourish {

std::vector<MotifRange> effective_ranges(const std::vector<MotifRange>& motifs, bool smart_ranges,
                                         double min_radius, double max_radius) {
  std::vector<MotifRange> out = motifs;
  if (!smart_ranges) return out;
  double lower = min_radius;
  std::ptrdiff_t last = -1;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out[i].enabled) continue;
    out[i].min = lower;
    out[i].max = std::clamp(out[i].max, lower, max_radius);
    lower = out[i].max;
    last = static_cast<std::ptrdiff_t>(i);
  }
  if (last >= 0) out[static_cast<std::size_t>(last)].max = max_radius;
  return out;
}

std::optional<std::size_t> motif_for_radius(const std::vector<MotifRange>& ranges, double r) {
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (ranges[i].enabled && r >= ranges[i].min && r <= ranges[i].max) return i;
  }
  return std::nullopt;
}

namespace {

// Sets each proxy's motif: the one `ends` names for its place, else by its radius in the
// ranges ranges_of(proxy) gives; counts the unmapped in a warning.
template <class RangesOf>
void map_each(std::vector<Proxy>& proxies, std::size_t motif_count, const EndMotifs& ends,
              Warnings& warnings, RangesOf&& ranges_of) {
  auto named = [&](Place place) -> std::optional<std::size_t> {
    switch (place) {
      case Place::first:
        return ends.first;
      case Place::last:
        return ends.last;
      case Place::corner:
        return ends.corner;
      default:
        return std::nullopt;
    }
  };
  std::size_t unmapped = 0;
  for (Proxy& p : proxies) {
    if (p.place == Place::focal) continue;  // its motif is the one placed
    const std::optional<std::size_t> own = named(p.place);
    p.motif = own && *own < motif_count ? own : motif_for_radius(ranges_of(p), p.radius);
    if (!p.motif) ++unmapped;
  }
  if (unmapped > 0) {
    warnings.push_back(
        Warning{"motif-unmapped", std::to_string(unmapped) +
                                      (unmapped == 1 ? " proxy has" : " proxies have") +
                                      " no motif: no enabled motif's range holds " +
                                      (unmapped == 1 ? "its radius" : "their radii")});
  }
}

}  // namespace

void map_motifs(std::vector<Proxy>& proxies, const std::vector<MotifRange>& motifs,
                bool smart_ranges, double min_radius, double max_radius, Warnings& warnings,
                const EndMotifs& ends) {
  const std::vector<MotifRange> ranges =
      effective_ranges(motifs, smart_ranges, min_radius, max_radius);
  map_each(proxies, motifs.size(), ends, warnings,
           [&](const Proxy&) -> const std::vector<MotifRange>& { return ranges; });
}

void detail::map_motifs(std::vector<Proxy>& proxies, const LayoutInput& input,
                        const Regions& regions, Warnings& warnings) {
  map_each(
      proxies, input.motifs.size(), input.ends, warnings,
      [&](const Proxy& p) -> const std::vector<MotifRange>& { return regions.ranges(p.region); });
}

}  // namespace flourish
