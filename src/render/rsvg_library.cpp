#include "rsvg_library.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace flourish::detail {
namespace {

RsvgLibrary load() {
  // Never closed: GLib's type system cannot be unloaded.
  void* lib = dlopen("librsvg-2.so.2", RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("cannot load librsvg (librsvg-2.so.2), which draws "
                                         "motifs and artwork: ") +
                             (why ? why : "not found"));
  }
  // Each symbol is found in librsvg or in what it links (GObject, GIO, GLib).
  auto find = [&](auto& fn, const char* name) {
    void* symbol = dlsym(lib, name);
    if (!symbol) {
      throw std::runtime_error(std::string("librsvg-2.so.2 has no ") + name +
                               " (librsvg 2.52 or later is needed)");
    }
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(symbol);
  };
  RsvgLibrary r{};
  find(r.handle_new_with_flags, "rsvg_handle_new_with_flags");
  find(r.handle_set_dpi, "rsvg_handle_set_dpi");
  find(r.handle_set_base_gfile, "rsvg_handle_set_base_gfile");
  find(r.handle_read_stream_sync, "rsvg_handle_read_stream_sync");
  find(r.handle_render_document, "rsvg_handle_render_document");
  find(r.object_unref, "g_object_unref");
  find(r.file_new_for_path, "g_file_new_for_path");
  find(r.memory_input_stream_new_from_data, "g_memory_input_stream_new_from_data");
  find(r.clear_error, "g_clear_error");
  return r;
}

}  // namespace

const RsvgLibrary& rsvg_library() {
  static const RsvgLibrary library = load();
  return library;
}

}  // namespace flourish::detail
