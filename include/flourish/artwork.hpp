// Imported artwork as coverage: SVG documents drawn by librsvg (shapes, strokes, text,
// images, as librsvg draws them) into an A8 mask over the canvas, for the occupancy grid's
// raster layer. No Cairo or librsvg type appears here.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flourish/occupancy.hpp"
#include "flourish/svg.hpp"

namespace flourish {

struct Artwork {
  std::string name;  // the file, for messages
  std::string svg;   // the document (re-serialized by flourish: no DOCTYPE, no entities)
  // The folder it may read images from (librsvg reads nothing outside it); empty: none.
  std::filesystem::path base_dir;
  // The files it names that librsvg may open (svg::referenced_files), checked.
  std::vector<std::filesystem::path> references{};
  // The document is drawn into the viewport [0, width] x [0, height] (its viewBox fitted
  // as SVG says), then mapped onto the canvas by `to_canvas`.
  double width = 0.0;
  double height = 0.0;
  svg::Affine to_canvas;
};

// Cells of the mask: at most this many, coarser than asked when the canvas is large.
inline constexpr double kMaxArtworkCells = 4.0 * 1024 * 1024;

// The union of the artworks' coverage over a width x height canvas, `cell` canvas units a
// cell (made coarser, with a warning, to stay within kMaxArtworkCells). Throws InputError
// when librsvg cannot read a document.
CoverageMask rasterize_artwork(const std::vector<Artwork>& artworks, double width, double height,
                               double cell, Warnings& warnings);

}  // namespace flourish
