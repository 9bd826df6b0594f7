// librsvg, loaded when a first SVG is drawn rather than when the program starts. librsvg
// brings GLib, GIO, Pango, HarfBuzz, fontconfig and libxml2 with it, about 30 shared
// libraries that took 12 of the 23 ms every flourish process spent starting, whether or
// not it drew anything (a layout, a check, a style listing do not). The functions flourish
// calls are looked up once, in the library the system's loader finds as librsvg-2.so.2.
#pragma once

#include <librsvg/rsvg.h>

#include <string>
#include <vector>

namespace flourish::detail {

struct RsvgLibrary {
  RsvgHandle* (*handle_new_with_flags)(RsvgHandleFlags);
  void (*handle_set_dpi)(RsvgHandle*, double);
  void (*handle_set_base_gfile)(RsvgHandle*, GFile*);
  gboolean (*handle_read_stream_sync)(RsvgHandle*, GInputStream*, GCancellable*, GError**);
  gboolean (*handle_render_document)(RsvgHandle*, cairo_t*, const RsvgRectangle*, GError**);
  void (*object_unref)(gpointer);
  GFile* (*file_new_for_path)(const char*);
  GInputStream* (*memory_input_stream_new_from_data)(const void*, gssize, GDestroyNotify);
  void (*clear_error)(GError**);
};

// The library, loaded on the first call (thread-safe). Throws std::runtime_error saying
// what is missing when librsvg cannot be loaded.
const RsvgLibrary& rsvg_library();

// Asks the loading to set GLib's structured log writer too (keep_library_logs()); only
// before the first rsvg_library() call has any effect.
void keep_structured_logs();

// The messages librsvg, Pango and GLib logged on this thread since the last call ("Pango:
// failed to create cairo scaled font ..."), at most 20: they never reach stderr.
std::vector<std::string> take_library_messages();

}  // namespace flourish::detail
