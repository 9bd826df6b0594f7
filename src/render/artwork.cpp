// Artwork coverage with librsvg and Cairo: each document drawn into one A8 surface.
#include "flourish/artwork.hpp"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "flourish/error.hpp"
#include "flourish/limits.hpp"
#include "render_detail.hpp"
#include "rsvg_library.hpp"

namespace flourish {
namespace {

struct GObjectFree {
  void operator()(void* p) const { detail::rsvg_library().object_unref(p); }
};
struct SurfaceFree {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

std::string format_cell(double v) { return format_number(v, 3); }

}  // namespace

namespace {

// A new handle holding `art`'s document, read.
RsvgHandle* read_handle(const Artwork& art) {
  const detail::RsvgLibrary& rsvg = detail::rsvg_library();
  std::unique_ptr<RsvgHandle, GObjectFree> handle(
      rsvg.handle_new_with_flags(RSVG_HANDLE_FLAGS_NONE));
  // CSS's 96 px an inch, as flourish's reader measures lengths (librsvg's default is 90).
  rsvg.handle_set_dpi(handle.get(), 96.0);
  if (!art.base_dir.empty()) {
    // librsvg then loads only files in this folder or below it.
    std::unique_ptr<GFile, GObjectFree> base(
        rsvg.file_new_for_path((art.base_dir / "artwork.svg").c_str()));
    rsvg.handle_set_base_gfile(handle.get(), base.get());
  }
  std::unique_ptr<GInputStream, GObjectFree> stream(rsvg.memory_input_stream_new_from_data(
      art.svg.data(), static_cast<gssize>(art.svg.size()), nullptr));
  GError* error = nullptr;
  if (!rsvg.handle_read_stream_sync(handle.get(), stream.get(), nullptr, &error)) {
    const std::string reason = error ? error->message : "unknown error";
    rsvg.clear_error(&error);
    throw InputError(art.name, "", "librsvg cannot read it: " + reason);
  }
  return handle.release();
}

}  // namespace

detail::SvgHandles::SvgHandles() = default;

detail::SvgHandles::~SvgHandles() {
  for (auto& [key, handle] : handles_) rsvg_library().object_unref(handle);
}

void* detail::SvgHandles::handle(const Artwork& art) {
  auto key = std::pair{art.svg, art.base_dir.string()};
  if (const auto it = handles_.find(key); it != handles_.end()) return it->second;
  RsvgHandle* h = read_handle(art);
  handles_.emplace(std::move(key), h);
  return h;
}

void detail::draw_svg(const Artwork& art, cairo_t* cr, SvgHandles* handles) {
  const RsvgLibrary& rsvg = rsvg_library();
  std::unique_ptr<RsvgHandle, GObjectFree> own;
  RsvgHandle* handle = nullptr;
  if (handles != nullptr) {
    handle = static_cast<RsvgHandle*>(handles->handle(art));
  } else {
    own.reset(read_handle(art));
    handle = own.get();
  }
  GError* error = nullptr;
  cairo_save(cr);
  const svg::Affine& m = art.to_canvas;
  cairo_matrix_t cm;
  cairo_matrix_init(&cm, m.a, m.b, m.c, m.d, m.e, m.f);
  cairo_transform(cr, &cm);
  const RsvgRectangle viewport{0.0, 0.0, art.width, art.height};
  if (!rsvg.handle_render_document(handle, cr, &viewport, &error)) {
    const std::string reason = error ? error->message : "unknown error";
    rsvg.clear_error(&error);
    cairo_restore(cr);
    throw InputError(art.name, "", "librsvg cannot draw it: " + reason);
  }
  cairo_restore(cr);
}

CoverageMask rasterize_artwork(const std::vector<Artwork>& artworks, double width, double height,
                               double cell, Warnings& warnings) {
  CoverageMask mask;
  if (artworks.empty()) return mask;
  // Cairo's image surfaces are at most 32767 pixels a side.
  constexpr double kMaxSide = 32767.0;
  const double asked = cell;
  cell = std::max({cell, width / kMaxSide, height / kMaxSide});
  if (std::ceil(width / cell) * std::ceil(height / cell) > kMaxArtworkCells) {
    cell = std::max(cell, std::sqrt(width * height / kMaxArtworkCells));
  }
  while (std::ceil(width / cell) > kMaxSide || std::ceil(height / cell) > kMaxSide ||
         std::ceil(width / cell) * std::ceil(height / cell) > kMaxArtworkCells) {
    cell *= 1.001;
  }
  if (cell != asked) {
    warnings.push_back(
        {"artwork-mask-coarse", "artwork mask coarsened from " + format_cell(asked) + " to " +
                                    format_cell(cell) + " canvas units a cell (at most " +
                                    format_cell(kMaxArtworkCells) + " cells, 32767 a side)"});
  }
  mask.cell = cell;
  mask.width = static_cast<int>(std::ceil(width / cell));
  mask.height = static_cast<int>(std::ceil(height / cell));
  std::unique_ptr<cairo_surface_t, SurfaceFree> surface(
      cairo_image_surface_create(CAIRO_FORMAT_A8, mask.width, mask.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot make a " + std::to_string(mask.width) + " x " +
                             std::to_string(mask.height) + " artwork mask");
  }
  {
    std::unique_ptr<cairo_t, ContextFree> cr(cairo_create(surface.get()));
    cairo_scale(cr.get(), 1.0 / cell, 1.0 / cell);
    detail::take_library_messages();  // what came before is not these documents'
    detail::SvgHandles handles;
    for (const Artwork& art : artworks) {
      detail::draw_svg(art, cr.get(), &handles);
      const std::vector<std::string> said = detail::take_library_messages();
      if (!said.empty()) {
        warnings.push_back(
            {"artwork-drawing", art.name + ": drawing it, " + printable(said.front(), 300) +
                                    (said.size() > 1 ? " (and " + std::to_string(said.size() - 1) +
                                                           " more such messages)"
                                                     : "")});
      }
    }
  }
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  mask.coverage.resize(static_cast<std::size_t>(mask.width) *
                       static_cast<std::size_t>(mask.height));
  for (int j = 0; j < mask.height; ++j) {
    const unsigned char* row = data + static_cast<std::ptrdiff_t>(j) * stride;
    std::copy(row, row + mask.width,
              mask.coverage.begin() + static_cast<std::ptrdiff_t>(j) * mask.width);
  }
  return mask;
}

}  // namespace flourish
