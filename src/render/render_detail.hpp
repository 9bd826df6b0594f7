// Helpers shared by the render sources; not part of the public API.
#pragma once

#include <cairo.h>

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "flourish/artwork.hpp"

namespace flourish::detail {

// Documents librsvg has read, by their text and folder, so that one drawn many times (a
// drawing imported a thousand times) is read once. Owns the handles.
class SvgHandles {
 public:
  SvgHandles();
  ~SvgHandles();
  SvgHandles(const SvgHandles&) = delete;
  SvgHandles& operator=(const SvgHandles&) = delete;
  // The handle for `art`, read now if it is new; throws InputError when librsvg cannot.
  void* handle(const Artwork& art);

 private:
  std::map<std::pair<std::string, std::string>, void*> handles_;
};

// Draws an SVG document with librsvg into `cr`: its viewport [0, width] x [0, height] mapped
// by art.to_canvas. Throws InputError when librsvg cannot read or draw it. With `handles`,
// a document already read there is not read again.
void draw_svg(const Artwork& art, cairo_t* cr, SvgHandles* handles = nullptr);

}  // namespace flourish::detail
