#include "rsvg_library.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace flourish::detail {
namespace {

// What librsvg and the libraries it draws with (Pango, GLib, GdkPixbuf) have logged on this
// thread since it was last taken: kept off stderr, for the caller to turn into a warning.
constexpr std::size_t kKeptMessages = 20;
thread_local std::vector<std::string> library_messages;

// Warnings and criticals are kept; messages, information and debugging output dropped.
bool worth_keeping(GLogLevelFlags level) {
  return (level & (G_LOG_LEVEL_CRITICAL | G_LOG_LEVEL_WARNING)) != 0;
}

void (*default_handler)(const gchar*, GLogLevelFlags, const gchar*, gpointer) = nullptr;

void keep_message(const gchar* domain, GLogLevelFlags level, const gchar* message, gpointer data) {
  if ((level & (G_LOG_LEVEL_ERROR | G_LOG_FLAG_FATAL)) != 0) {
    default_handler(domain, level, message, data);  // the process ends: say why, as GLib does
    return;
  }
  if (!worth_keeping(level) || library_messages.size() >= kKeptMessages) return;
  library_messages.push_back(std::string(domain ? domain : "GLib") + ": " +
                             (message ? message : ""));
}

// The log domains of librsvg and the libraries it draws with.
constexpr const char* kDomains[] = {"librsvg",  "Rsvg",      "Pango", "GLib",     "GLib-GObject",
                                    "GLib-GIO", "GdkPixbuf", "Gdk",   "HarfBuzz", "Fontconfig"};

bool keep_domain(std::string_view domain) {
  return std::any_of(std::begin(kDomains), std::end(kDomains),
                     [&](const char* d) { return domain == d; });
}

std::atomic<bool> keep_structured{false};
GLogWriterOutput (*default_writer)(GLogLevelFlags, const GLogField*, gsize, gpointer) = nullptr;

// GLib's structured log writer: these libraries' messages kept, others as GLib writes them.
GLogWriterOutput keep_structured_message(GLogLevelFlags level, const GLogField* fields, gsize n,
                                         gpointer data) {
  std::string_view domain, message;
  for (gsize i = 0; i < n; ++i) {
    const std::string_view key = fields[i].key;
    if (fields[i].length >= 0 || fields[i].value == nullptr) continue;  // not text
    if (key == "GLIB_DOMAIN") domain = static_cast<const char*>(fields[i].value);
    if (key == "MESSAGE") message = static_cast<const char*>(fields[i].value);
  }
  if (keep_domain(domain) && (level & (G_LOG_LEVEL_ERROR | G_LOG_FLAG_FATAL)) == 0) {
    if (worth_keeping(level) && library_messages.size() < kKeptMessages) {
      library_messages.push_back(std::string(domain) + ": " + std::string(message));
    }
    return G_LOG_WRITER_HANDLED;
  }
  return default_writer(level, fields, n, data);
}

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
  // The library never prints: these libraries' log messages (g_warning, g_critical) for
  // their own domains are kept, not written to stderr.
  guint (*set_handler)(const gchar*, GLogLevelFlags, GLogFunc, gpointer) = nullptr;
  find(set_handler, "g_log_set_handler");
  find(default_handler, "g_log_default_handler");
  const auto levels = static_cast<GLogLevelFlags>(G_LOG_LEVEL_MASK | G_LOG_FLAG_RECURSION);
  for (const char* domain : kDomains) set_handler(domain, levels, keep_message, nullptr);
  if (keep_structured) {
    void (*set_writer)(GLogWriterFunc, gpointer, GDestroyNotify) = nullptr;
    find(set_writer, "g_log_set_writer_func");
    find(default_writer, "g_log_writer_default");
    set_writer(keep_structured_message, nullptr, nullptr);
  }
  return r;
}

}  // namespace

const RsvgLibrary& rsvg_library() {
  static const RsvgLibrary library = load();
  return library;
}

void keep_structured_logs() { keep_structured = true; }

std::vector<std::string> take_library_messages() {
  std::vector<std::string> taken;
  taken.swap(library_messages);
  return taken;
}

}  // namespace flourish::detail
