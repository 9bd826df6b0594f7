// Motifs: any SVG file, measured as the layout and the composer need it. librsvg draws it
// (gradients, strokes, groups, CSS, text, as librsvg draws them) into an A8 surface, and
// its ink there gives the motif's bounding circle and its coverage. No Cairo or librsvg
// type appears here.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "flourish/geometry.hpp"

namespace flourish {

struct MotifOptions {
  // The point that touches the curve, as fractions of the motif's box from its top-left
  // ([0.5, 1] is the middle of the bottom edge): the base of a leaf's stem, say. Default: the
  // box's centre.
  std::optional<Vec2> anchor{};
  Vec2 up{0.0, -1.0};           // the motif's up direction in its box (unit); default: up the page
  std::string language = "en";  // for its <switch> elements (svg::ReadOptions::language)
};

struct Motif {
  std::string name;                // the file, for messages
  std::string svg;                 // the document as librsvg reads it (no DOCTYPE)
  std::filesystem::path base_dir;  // where its own images may be
  double width = 0.0;              // its box in CSS px: its viewport, the viewBox fitted
  double height = 0.0;
  Vec2 anchor{};  // in the box
  Vec2 up{0.0, -1.0};
  // The circle about the anchor that holds all its ink (to within a measuring cell of 1/512
  // of the box's longer side, on the outside); 0 when it has none.
  double radius = 0.0;
  // The same about the box's centre.
  double centre_radius = 0.0;
  // The diameter of the smallest circle resting on the anchor (its centre straight up from
  // there) that holds all its ink to within kStandTolerance, but for ink within three times
  // that of the anchor (a stem's foot): the size of the motif standing on its anchor. 0 when
  // ink lies below the anchor beyond that (it cannot stand).
  double stand = 0.0;
  // The box of its ink, in its box's units (to within a measuring cell); all 0 without ink.
  Vec2 ink_min{};
  Vec2 ink_max{};
  // The fraction of its box its ink covers, partly covered pixels counting by their alpha.
  double coverage = 0.0;
};

// How far ink may reach beyond the circle a motif stands in, as a fraction of its ink's
// longer side: a stem drawn a little past the anchor, its width at the anchor, antialiasing.
inline constexpr double kStandTolerance = 0.02;

// Whether the anchor lies on or near the motif's ink (within 6 % of its box of the ink's
// box): an anchor away from it leaves a gap between the curve and a standing element.
bool anchor_near_ink(const Motif& motif);

// Measures the SVG at `file`; `base_dir` for its images is its folder. Throws InputError for
// a file that is missing, not SVG, or has no size. Each distinct motif (its bytes, base_dir,
// anchor and up) is measured once in a process: asked again, from any thread, the
// measurement is reused (the file is still read, so an edited file is measured anew; an
// image file the motif draws is not part of the key: a program that edits one calls
// clear_motif_cache()).
Motif load_motif(const std::filesystem::path& file, const MotifOptions& options = {});
// The same for a document in memory, named `name` in messages.
Motif read_motif(std::string_view text, const std::string& name,
                 const std::filesystem::path& base_dir, const MotifOptions& options = {});

// What the process's motif measurements cost so far: motifs measured (librsvg drawing them),
// measurements reused, and distinct motifs held.
struct MotifCacheStats {
  std::size_t measured = 0;
  std::size_t reused = 0;
  std::size_t entries = 0;
};
MotifCacheStats motif_cache_stats();
// Forgets every measurement (and the counts).
void clear_motif_cache();

}  // namespace flourish
