// Motifs: any SVG file, measured as the layout and the composer need it. librsvg draws it
// (gradients, strokes, groups, CSS, text, as librsvg draws them) into an A8 surface, and
// its ink there gives the motif's bounding circle and its coverage. No Cairo or librsvg
// type appears here.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "flourish/geometry.hpp"

namespace flourish {

struct MotifOptions {
  // The point that touches the curve, in the motif's box (CSS px from its top-left): the
  // base of a leaf's stem, say. Default: the box's centre.
  std::optional<Vec2> anchor{};
  Vec2 up{0.0, -1.0};  // the motif's up direction in its box (unit); default: up the page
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
  // The fraction of its box its ink covers, partly covered pixels counting by their alpha.
  double coverage = 0.0;
};

// Measures the SVG at `file`; `base_dir` for its images is its folder. Throws InputError for
// a file that is missing, not SVG, or has no size.
Motif load_motif(const std::filesystem::path& file, const MotifOptions& options = {});
// The same for a document in memory, named `name` in messages.
Motif read_motif(std::string_view text, const std::string& name,
                 const std::filesystem::path& base_dir, const MotifOptions& options = {});

}  // namespace flourish
