// Helpers shared by the render sources; not part of the public API.
#pragma once

#include <cairo.h>

#include "flourish/artwork.hpp"

namespace flourish::detail {

// Draws an SVG document with librsvg into `cr`: its viewport [0, width] x [0, height] mapped
// by art.to_canvas. Throws InputError when librsvg cannot read or draw it.
void draw_svg(const Artwork& art, cairo_t* cr);

}  // namespace flourish::detail
