// The flourish command. Each command parses its options, makes one library call and prints the
// result; this file alone prints and chooses exit statuses: 0 done, 1 a failure of the machine
// (I/O, memory), 2 bad input (a message naming the file and place, on one line of stderr).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "flourish/error.hpp"
#include "flourish/limits.hpp"
#include "flourish/plan.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// Messages are one line whatever a file name holds.
void print_error(const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << "error: " << line << '\n';
}

[[noreturn]] void throw_errno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

void write_all(int fd, const std::string& text, const std::function<void()>& fail) {
  for (std::size_t done = 0; done < text.size();) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail();
    done += static_cast<std::size_t>(n);
  }
}

// Writes `text` to `path` so that a regular file there is either untouched or complete: the
// text goes to a new file beside it (with its permissions), which is then renamed over it.
// A symbolic link is followed, so the link stays and its target is replaced. Anything else
// that exists and is not a regular file (a pipe, /dev/stdout) is simply written to.
// A file written in two steps, so that several outputs change together or not at all: the
// text first goes to a new file beside the target (with its permissions), then commit()
// renames it over the target. A symbolic link is followed, so the link stays and its target
// is replaced. Anything else that exists and is not a regular file (a pipe, /dev/stdout) is
// simply written to, at commit.
class StagedFile {
 public:
  StagedFile(const fs::path& requested, std::string text)
      : requested_(requested), path_(requested), text_(std::move(text)) {
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(path_, ec))) {
      const fs::path target = fs::weakly_canonical(path_, ec);
      if (!ec) path_ = target;
    }
    const fs::file_status status = fs::status(path_, ec);
    if (fs::exists(status) && !fs::is_regular_file(status)) {
      open_direct(status);
      return;
    }
    const mode_t mode = fs::exists(status) ? static_cast<mode_t>(status.permissions()) : 0666;
    const fs::path dir = path_.parent_path().empty() ? fs::path(".") : path_.parent_path();
    int fd = -1;
    for (int attempt = 0; fd < 0; ++attempt) {
      // Beside the target, within a name's 255 bytes whatever the target's length.
      temp_ = dir / ("." + path_.filename().string().substr(0, 200) + ".tmp" +
                     std::to_string(getpid()) + "-" + std::to_string(attempt));
      fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd < 0 && (errno != EEXIST || attempt > 100)) throw_errno("cannot write " + name());
    }
    auto fail = [&]() {
      int saved = errno;
      ::close(fd);
      discard();
      errno = saved;
      throw_errno("cannot write " + name());
    };
    write_all(fd, text_, fail);
    if (fs::exists(status) && ::fchmod(fd, mode) != 0) fail();
    if (::fsync(fd) != 0) fail();
    if (::close(fd) != 0) {
      discard();
      throw_errno("cannot write " + name());
    }
  }
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile() { discard(); }

  // Whether commit() writes straight to the target (a pipe, a device), which may fail
  // half-way, rather than renaming a finished file over it.
  bool direct() const { return direct_target_; }

  void commit() {
    if (direct()) {
      const int fd = direct_;
      direct_ = -1;
      write_all(fd, text_, [&] {
        int saved = errno;
        ::close(fd);
        errno = saved;
        throw_errno("cannot write " + name());
      });
      if (::close(fd) != 0) throw_errno("cannot write " + name());
      return;
    }
    if (::rename(temp_.c_str(), path_.c_str()) != 0) throw_errno("cannot write " + name());
    temp_.clear();
  }

 private:
  std::string name() const { return requested_.string(); }
  void discard() {
    if (!temp_.empty()) ::unlink(temp_.c_str());
    temp_.clear();
    if (direct_ >= 0) ::close(direct_);
    direct_ = -1;
  }
  // A target that is not a regular file: a character device (/dev/null, a terminal) or a
  // pipe some program reads (`-o /dev/stdout | ...`) is opened now, without waiting, and
  // written at commit; a pipe nobody reads, a socket or anything else is refused at once.
  void open_direct(const fs::file_status& status) {
    switch (status.type()) {
      case fs::file_type::directory:
        throw flourish::InputError(name(), "", "is a folder: name a file to write");
      case fs::file_type::character:
      case fs::file_type::fifo:
        break;
      default:
        throw flourish::InputError(name(), "",
                                   "cannot be written: not a file, a pipe or a terminal");
    }
    direct_target_ = true;
    direct_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (direct_ < 0 && errno == ENXIO) {
      throw flourish::InputError(name(), "",
                                 "is a named pipe (FIFO) that no program reads: nothing written");
    }
    if (direct_ < 0) throw_errno("cannot write " + name());
    const int flags = ::fcntl(direct_, F_GETFL);
    if (flags < 0 || ::fcntl(direct_, F_SETFL, flags & ~O_NONBLOCK) != 0) {
      discard();
      throw_errno("cannot write " + name());
    }
  }

  fs::path requested_, path_, temp_;
  std::string text_;
  bool direct_target_ = false;  // written directly, not renamed
  int direct_ = -1;             // the open target, until commit()
};

void write_file_atomically(const fs::path& requested, const std::string& text) {
  StagedFile(requested, text).commit();
}

void print(const std::string& text) {
  std::cout << text << std::flush;
  if (!std::cout) throw std::runtime_error("cannot write to standard output");
}

// "rendering out.pdf  42%" on stderr, redrawn in place, once a render has taken a second,
// and only when stderr is a terminal; cleared when the render is done.
class ProgressLine {
 public:
  explicit ProgressLine(std::string what)
      : what_(std::move(what)), start_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() {
    if (shown_) std::cerr << '\r' << std::string(what_.size() + 16, ' ') << '\r' << std::flush;
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  std::function<void(double)> callback() {
    if (!::isatty(STDERR_FILENO)) return {};
    return [this](double fraction) {
      if (std::chrono::steady_clock::now() - start_ < std::chrono::seconds(1)) return;
      shown_ = true;
      std::cerr << "\rrendering " << what_ << "  " << static_cast<int>(fraction * 100.0 + 0.5)
                << "%" << std::flush;
    };
  }

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  bool shown_ = false;
};

// A subcommand and what it does once its options are parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// The options every command that opens an input shares: a scene or a guide drawing, the
// guide's settings, and what may override them.
struct InputOptions {
  std::string input;
  std::string settings;
  bool strict = false;
  std::optional<std::uint64_t> seed;
  std::string style;
  double artwork_cell = 1.0;
  std::string language = "en";
  std::vector<std::string> curves;   // --curves: a guide's curves by id
  std::vector<std::string> no_draw;  // --no-draw: what keeps clear, by id
  std::vector<std::string> regions;  // --regions: density regions' outlines, by id

  flourish::OpenOptions open() const {
    flourish::OpenOptions o;
    if (!settings.empty()) o.settings = settings;
    o.strict = strict;
    o.seed = seed;
    if (!style.empty()) o.style = style;
    o.artwork_cell = artwork_cell;
    o.language = language;
    // An empty id (--curves "") chooses by id with nothing named: nothing of the drawing
    // takes part unless the other list names it.
    auto named = [](std::vector<std::string> ids) {
      std::erase(ids, std::string());
      return ids;
    };
    o.selection = {named(curves), named(no_draw), !curves.empty() || !no_draw.empty(),
                   named(regions)};
    return o;
  }
  std::optional<fs::path> path() const {
    if (input.empty()) return std::nullopt;
    return fs::path(input);
  }
};

// An output never replaces a file the run reads.
void refuse_read_files(const std::vector<fs::path>& read, const std::string& output) {
  std::error_code ec;
  for (const fs::path& source : read) {
    if (fs::equivalent(source, output, ec)) {
      throw flourish::InputError(
          output, "", "is a file this run reads (" + source.string() + "); name another output");
    }
  }
}

// An output never replaces a file named on the command line, checked before any work (the
// files the inputs name are checked once they are known, with refuse_read_files).
void refuse_input_as_output(const InputOptions& in, const std::string& output) {
  std::vector<fs::path> named;
  for (const std::string& source : {in.input, in.settings, in.style}) {
    if (!source.empty()) named.emplace_back(source);
  }
  refuse_read_files(named, output);
}

// A number option's check, in the words of the scene file's messages: a finite number in
// `range` ("expected a number from 1 to 10000, got nan"), read as the scene reader reads
// numbers, whatever the locale.
CLI::Validator number_in(const flourish::Range& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        double v = 0.0;
        const char* begin = text.data() + (text.starts_with('+') ? 1 : 0);
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(begin, end, v);
        if (error == std::errc() && stop == end && std::isfinite(v) && range.holds(v)) return {};
        return "expected " + flourish::expectation(range) + ", got " +
               flourish::printable(text, 40);
      },
      "");
}

// A whole number from 0 to 2^64 - 1, written in digits, as the scene's "seed".
CLI::Validator unsigned_whole() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, v);
        if (error == std::errc() && stop == end && !text.empty()) {
          text = std::to_string(v);  // decimal, as written ("010" is ten, not CLI11's eight)
          return {};
        }
        return "expected a whole number from 0 to 18446744073709551615, got " +
               flourish::printable(text, 40);
      },
      "");
}

// --dpi, for the commands that draw PNGs.
void add_dpi_option(CLI::App* sub, double& dpi) {
  sub->add_option("--dpi", dpi, "PNG pixels per inch (default 96)")
      ->type_name("N")
      ->check(number_in({.lo = 1, .hi = 10000}));
}

// --language: the languages SVG <switch> elements choose by; never the process's locale.
void add_language_option(CLI::App* sub, InputOptions& o) {
  sub->add_option("--language", o.language,
                  "Languages by which SVG <switch> elements choose (systemLanguage), e.g. fr or "
                  "\"de, en\"; default en, whatever the locale")
      ->type_name("LANG")
      ->check([](const std::string& v) -> std::string {
        const bool ok =
            !v.empty() && v.size() <= 200 && std::all_of(v.begin(), v.end(), [](char c) {
              return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                     c == ',' || c == ' ';
            });
        return ok ? "" : "expected language tags such as en or \"fr-CA, en\", got \"" + v + "\"";
      });
}

// INPUT, for the commands that lay out.
void add_input_argument(CLI::App* sub, InputOptions& o) {
  sub->add_option("INPUT", o.input,
                  "Scene file (JSON) or guide drawing (SVG); the built-in default scene when "
                  "omitted");
}

void add_input_options(CLI::App* sub, InputOptions& o) {
  sub->add_option("--scene", o.settings,
                  "Settings for a guide drawing: a scene file whose canvas, curves and no-draw "
                  "polygons the guide replaces")
      ->type_name("FILE");
  sub->add_option("--seed", o.seed, "Random seed, replacing the scene's")
      ->type_name("N")
      ->transform(unsigned_whole());
  sub->add_option("--style", o.style,
                  "Draw with this style instead of the scene's: its motifs, and its colours and "
                  "inversion where the scene gives none; a built-in name (see flourish styles) "
                  "or a style file")
      ->type_name("NAME|FILE");
  sub->add_option("--artwork-cell", o.artwork_cell,
                  "Canvas units per cell of the artwork mask (imported artwork, a guide's "
                  "drawing); default 1")
      ->type_name("UNITS")
      ->check(number_in({.lo = 0, .hi = flourish::kMaxCoordinate, .lo_open = true}));
  sub->add_flag("--strict", o.strict,
                "Treat warnings about the SVG input (unsupported elements skipped) as errors");
  add_language_option(sub, o);
  sub->add_option("--curves", o.curves,
                  "A guide drawing's curves by id instead of by its layers' names (a selection "
                  "in Inkscape): these paths, or the paths a group or clone of this id holds; "
                  "the rest of the drawing takes no part unless --no-draw names it")
      ->type_name("ID,...")
      ->delimiter(',');
  sub->add_option("--no-draw", o.no_draw,
                  "What the ornament keeps clear of, by id (with or without --curves): what "
                  "each draws (a stroke, text, an image, a clone), and a filled shape's area")
      ->type_name("ID,...")
      ->delimiter(',');
  sub->add_option("--regions", o.regions,
                  "Shapes of a guide drawing that are density regions' outlines, by id (as its "
                  "regions layer's are), named by the settings' \"regions\"")
      ->type_name("ID,...")
      ->delimiter(',');
}

// flourish layout [INPUT] [--scene FILE] [--seed N] [--json] [-o FILE] ...
struct LayoutOptions {
  InputOptions in;
  bool json = false;
  std::string output;
};

int run_layout(const LayoutOptions& o) {
  const std::optional<fs::path> input = o.in.path();
  if (!o.output.empty()) refuse_input_as_output(o.in, o.output);
  flourish::OpenOptions open = o.in.open();
  open.measure_motifs = false;  // a layout draws nothing (ink balance measures regardless)
  const flourish::Plan plan = flourish::Plan::open(input, open);
  const flourish::SceneLayout result = plan.lay_out();
  if (!o.output.empty()) refuse_read_files(plan.files_read(), o.output);
  for (const flourish::Warning& w : result.layout.warnings) {
    std::cerr << "warning: " << w.message << '\n';
  }
  std::string json;
  if (o.json || !o.output.empty()) json = flourish::layout_to_json(result.layout, result.input);
  if (!o.output.empty()) write_file_atomically(o.output, json);
  if (o.json) {
    print(json);
  } else {
    print(flourish::layout_summary(result) + (o.output.empty() ? "" : "wrote " + o.output + "\n"));
  }
  return kExitOk;
}

Command add_layout(CLI::App& app) {
  auto o = std::make_shared<LayoutOptions>();
  CLI::App* sub = app.add_subcommand(
      "layout",
      "Lay out a scene or a guide drawing: seed proxies, balance them and map motifs. Prints a "
      "summary, or the layout as JSON (SCENE.md, \"Layout output\") with --json.");
  sub->add_option("INPUT", o->in.input,
                  "Scene file (JSON, SCENE.md) or guide drawing (SVG); the built-in default "
                  "scene when omitted");
  add_input_options(sub, o->in);
  sub->add_flag("--json", o->json, "Print the layout JSON instead of a summary");
  sub->add_option("-o,--output", o->output, "Also write the layout JSON to FILE (atomically)")
      ->type_name("FILE");
  return {sub, [o] { return run_layout(*o); }};
}

// flourish render [INPUT] -o OUT.pdf|OUT.png [-o ...] [--dpi N] [--show LAYERS] ...
struct RenderCommandOptions {
  InputOptions in;
  std::vector<std::string> outputs;
  std::vector<std::string> cuts;
  double dpi = 96.0;
  std::vector<std::string> show;
  bool elements_only = false;
};

// The ids --elements-only gives its elements begin with this: "flourish-" and a hash of the
// selection (FNV-1a), so that results of different selections spliced into one drawing do
// not collide and the same selection gives the same ids.
std::string elements_prefix(const InputOptions& in) {
  std::uint32_t h = 2166136261u;
  auto mix = [&](std::string_view text) {
    for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    h = (h ^ 0xffu) * 16777619u;  // a separator no id holds
  };
  for (const std::string& id : in.curves) mix(id);
  mix("--no-draw");
  for (const std::string& id : in.no_draw) mix(id);
  if (!in.regions.empty()) mix("--regions");
  for (const std::string& id : in.regions) mix(id);
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(h));
  return std::string("flourish-") + hex + "-";
}

// --show names layers to show, and with a leading '-' to hide, over the scene's own choice.
void apply_show(const std::vector<std::string>& names, flourish::Show& show) {
  std::string known;
  for (const flourish::LayerInfo& layer : flourish::kLayers) {
    if (layer.flag == nullptr) continue;
    std::string key(layer.key);
    std::replace(key.begin(), key.end(), '_', '-');
    known += (known.empty() ? "" : ", ") + key;
  }
  for (std::string name : names) {
    const bool on = name.empty() || name[0] != '-';
    if (!on) name.erase(0, 1);
    std::replace(name.begin(), name.end(), '-', '_');
    bool flourish::Show::*flag = nullptr;
    for (const flourish::LayerInfo& layer : flourish::kLayers) {
      if (layer.flag != nullptr && layer.key == name) flag = layer.flag;
    }
    if (flag == nullptr) {
      std::replace(name.begin(), name.end(), '_', '-');
      throw flourish::InputError("--show", "", "unknown layer \"" + name + "\" (" + known + ")");
    }
    show.*flag = on;
  }
}

// The render's format from a file's extension.
flourish::RenderFormat format_of(const std::string& out) {
  std::string ext = fs::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pdf") return flourish::RenderFormat::pdf;
  if (ext == ".png") return flourish::RenderFormat::png;
  if (ext == ".svg") return flourish::RenderFormat::svg;
  throw flourish::InputError(out, "", "unknown output type \"" + ext + "\" (.svg, .pdf or .png)");
}

// A cut file's type from its extension: SVG or DXF, or a PNG proof (the ornament with the
// cut's lines over it).
enum class CutFile { svg, dxf, png };
CutFile cut_file_of(const std::string& out) {
  std::string ext = fs::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg") return CutFile::svg;
  if (ext == ".dxf") return CutFile::dxf;
  if (ext == ".png") return CutFile::png;
  throw flourish::InputError(
      out, "", "unknown cut file type \"" + ext + "\" (.svg, .dxf, or .png for a proof)");
}
void check_cut_output(const std::string& out) { cut_file_of(out); }

// The drawing with the cut's contours over it, back in canvas units.
flourish::Drawing proof_of(const flourish::Drawing& drawing, const flourish::Cut& cut) {
  flourish::Drawing d = drawing;
  const double per_mm = cut.width > 0.0 ? drawing.width / cut.width : 1.0;
  for (const auto& contour : cut.cut) {
    std::vector<flourish::Vec2> line;
    for (flourish::Vec2 v : contour) {
      line.push_back({(cut.mirrored ? cut.width - v.x : v.x) * per_mm, v.y * per_mm});
    }
    d.cut_lines.push_back(std::move(line));
  }
  return d;
}

// What a cut says: its contours and the head's travel.
std::string cut_summary(const flourish::Cut& cut) {
  return "cut: " + std::to_string(cut.cut.size()) + " contour" + (cut.cut.size() == 1 ? "" : "s") +
         (cut.score.empty() ? "" : ", " + std::to_string(cut.score.size()) + " to score") +
         " on a " + flourish::format_number(cut.width, 6) + " x " +
         flourish::format_number(cut.height, 6) + " mm page; travel " +
         flourish::format_fixed(cut.travel, 0) + " mm (" +
         flourish::format_fixed(cut.travel_unordered, 0) + " mm unordered)\n";
}

// The date a PDF says it was made: $SOURCE_DATE_EPOCH (reproducible builds' convention, a
// whole number of seconds since 1970) when set, else none.
std::optional<std::int64_t> source_date() {
  const char* env = std::getenv("SOURCE_DATE_EPOCH");
  if (env == nullptr || *env == '\0') return std::nullopt;
  const std::string_view text(env);
  std::int64_t seconds = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  // Up to the last second of 9999, as a PDF date can hold.
  if (ec != std::errc{} || end != text.data() + text.size() || seconds < 0 ||
      seconds > flourish::kLastPdfSecond) {
    throw flourish::InputError("SOURCE_DATE_EPOCH", "",
                               "expected a whole number of seconds since 1970 (at most "
                               "253402300799), got \"" +
                                   std::string(text.substr(0, 40)) + "\"");
  }
  return seconds;
}

// Draws `drawing` into every output and cuts into every cut file, then writes them: each
// staged beside its target before any replaces it, so that a failure on the way leaves
// every output as it was. Returns a "wrote FILE" line for each.
std::string write_outputs(const flourish::Drawing& drawing, const std::vector<std::string>& outputs,
                          double dpi, const flourish::Cut* cut,
                          const std::vector<std::string>& cuts,
                          const std::optional<std::string>& elements_only = std::nullopt) {
  std::vector<std::unique_ptr<StagedFile>> staged;
  const std::optional<std::int64_t> created = source_date();
  for (const std::string& out : outputs) {
    const flourish::RenderFormat format = format_of(out);
    ProgressLine progress(out);
    std::string bytes;
    try {
      bytes =
          elements_only
              ? flourish::render_elements(drawing, *elements_only)
              : flourish::render(drawing, format,
                                 {.dpi = dpi, .progress = progress.callback(), .created = created});
    } catch (const flourish::InputError& e) {
      if (!e.file().empty()) throw;
      throw flourish::InputError(out, e.where(), e.reason());  // "a PNG ... is too large"
    }
    staged.push_back(std::make_unique<StagedFile>(out, std::move(bytes)));
  }
  for (const std::string& out : cuts) {
    std::string bytes;
    switch (cut_file_of(out)) {
      case CutFile::dxf:
        bytes = flourish::cut_dxf(*cut);
        break;
      case CutFile::png:
        bytes =
            flourish::render(proof_of(drawing, *cut), flourish::RenderFormat::png, {.dpi = dpi});
        break;
      default:
        bytes = flourish::cut_svg(*cut, drawing.title);
    }
    staged.push_back(std::make_unique<StagedFile>(out, std::move(bytes)));
  }
  // Pipes and devices first, which may fail on the way (a full disk behind /dev/full):
  // then no file has been replaced yet. Renames last, which do not fail but for the machine.
  std::string said;
  for (const bool direct : {true, false}) {
    for (std::size_t i = 0; i < staged.size(); ++i) {
      if (staged[i]->direct() != direct) continue;
      staged[i]->commit();
      said += "wrote " + (i < outputs.size() ? outputs[i] : cuts[i - outputs.size()]) + "\n";
    }
  }
  return said;
}

// A style's contact sheet into every output, none of which may be a file it reads.
int draw_style_sheet(const flourish::Style& style, const std::vector<fs::path>& read,
                     const std::vector<std::string>& outputs, double dpi) {
  for (const std::string& out : outputs) {
    format_of(out);
    refuse_read_files(read, out);
  }
  const flourish::StyleSheet sheet = flourish::style_sheet(style);
  print(write_outputs(sheet.drawing, outputs, dpi, nullptr, {}));
  return kExitOk;
}

// flourish check FILE [--scene FILE] [--strict] [--anchor X,Y] [--up X,Y] [-o PREVIEW]
struct CheckOptions {
  InputOptions in;
  std::vector<double> anchor, up;
  std::vector<std::string> outputs;
  double dpi = 96.0;
};

// A motif file drawn as `flourish styles NAME -o` draws a style: upright on its proxy circle,
// then along the default S-curve, with the anchor and up given.
int run_motif_preview(const CheckOptions& o, const flourish::MotifOptions& motif) {
  const fs::path file = fs::absolute(o.in.input);
  flourish::Style style;
  style.name = file.stem().string();
  style.description = "the motif " + o.in.input;
  style.motifs = {{.file = file.filename().string(),
                   .min = 8,
                   .max = 36,
                   .anchor = motif.anchor,
                   .up = o.up.empty() ? std::nullopt : std::optional(motif.up)}};
  style.file = file.parent_path() / (style.name + ".preview.json");  // its motif beside it
  return draw_style_sheet(style, {file}, o.outputs, o.dpi);
}

Command add_check(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Say what a scene, guide drawing or motif file holds (canvas, curves, no-draw regions, "
      "artwork; a motif's box, anchor and how it sits), or why it is wrong.");
  sub->add_option("FILE", o->in.input, "Scene (JSON) or SVG file")->required();
  sub->add_option("--scene", o->in.settings, "Settings scene for a guide drawing")
      ->type_name("FILE");
  sub->add_flag("--strict", o->in.strict, "Treat warnings about the SVG input as errors");
  sub->add_option("--anchor", o->anchor,
                  "A motif's anchor, as fractions of its box (0.5,1: the middle of its bottom "
                  "edge), as a motif entry's \"anchor\"")
      ->delimiter(',')
      ->expected(2)
      ->type_name("X,Y")
      ->check(number_in(flourish::limits::kFraction));
  sub->add_option("--up", o->up, "A motif's up in its box (y down), as a motif entry's \"up\"")
      ->delimiter(',')
      ->expected(2)
      ->type_name("X,Y")
      ->check(number_in(flourish::limits::kDirection));
  sub->add_option("-o,--output", o->outputs,
                  "A motif's preview (.png, .svg or .pdf): upright on its proxy, and along a "
                  "curve")
      ->type_name("FILE");
  sub->add_option("--dpi", o->dpi, "Pixels per inch of a PNG preview")
      ->check(number_in(flourish::limits::kDpi));
  add_language_option(sub, o->in);
  return {sub, [o] {
            flourish::MotifOptions motif{.language = o->in.language};
            if (!o->anchor.empty()) motif.anchor = flourish::Vec2{o->anchor[0], o->anchor[1]};
            if (!o->up.empty()) {
              if (o->up[0] == 0.0 && o->up[1] == 0.0) {
                throw flourish::InputError("--up", "", "expected a direction, got 0,0");
              }
              const double length = std::hypot(o->up[0], o->up[1]);
              motif.up = flourish::Vec2{o->up[0] / length, o->up[1] / length};
            }
            if (!o->outputs.empty()) {  // said before any work
              for (const std::string& out : o->outputs) format_of(out);
              const flourish::Project p = flourish::open_input(o->in.path(), o->in.open());
              if (p.kind != flourish::InputKind::guide || !p.scene.curves.empty()) {
                throw flourish::InputError("-o", "",
                                           "a preview is of a motif: an SVG with no curves "
                                           "marked (render draws a scene or a guide)");
              }
            }
            print(flourish::describe_input(o->in.input, o->in.open(), motif));
            if (o->outputs.empty()) return kExitOk;
            return run_motif_preview(*o, motif);
          }};
}

int run_render(const RenderCommandOptions& o) {
  for (const std::string& out : o.outputs) {
    // An unknown extension is said before any work.
    if (format_of(out) != flourish::RenderFormat::svg && o.elements_only) {
      throw flourish::InputError(out, "", "--elements-only writes SVG; name an .svg output");
    }
    refuse_input_as_output(o.in, out);
  }
  for (const std::string& out : o.cuts) {
    check_cut_output(out);
    refuse_input_as_output(o.in, out);
  }
  const flourish::Plan plan = flourish::Plan::open(o.in.path(), o.in.open());
  const flourish::SceneLayout result = plan.lay_out();
  const std::vector<fs::path> read = plan.files_read();
  for (const std::string& out : o.outputs) refuse_read_files(read, out);
  for (const std::string& out : o.cuts) refuse_read_files(read, out);
  flourish::Drawing drawing = plan.drawing(result);
  apply_show(o.show, drawing.show);
  std::optional<flourish::Cut> cut;
  if (!o.cuts.empty()) cut = plan.cut(result);
  for (const flourish::Warning& w : result.layout.warnings) {
    std::cerr << "warning: " << w.message << '\n';
  }
  if (cut) {
    for (const flourish::Warning& w : cut->warnings) std::cerr << "warning: " << w.message << '\n';
  }
  // Everything is drawn before anything is written.
  const std::string wrote =
      write_outputs(drawing, o.outputs, o.dpi, cut ? &*cut : nullptr, o.cuts,
                    o.elements_only ? std::optional(elements_prefix(o.in)) : std::nullopt);
  print(flourish::layout_summary(result) + (cut ? cut_summary(*cut) : "") + wrote);
  return kExitOk;
}

Command add_render(CLI::App& app) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Lay out a scene or a guide drawing and draw it: SVG (Inkscape layers) and PDF at its "
      "physical size, PNG at --dpi. Several -o share one layout.");
  add_input_argument(sub, o->in);
  sub->add_option("-o,--output", o->outputs, "Output file, .svg, .pdf or .png (repeatable)")
      ->type_name("FILE")
      ->required();
  sub->add_option("--cut", o->cuts,
                  "Also write a cut file (.svg or .dxf, or .png: a proof, the cut's lines over the "
                  "drawing) of the same layout, by the scene's cut settings "
                  "(repeatable)")
      ->type_name("FILE");
  add_dpi_option(sub, o->dpi);
  CLI::Option* show =
      sub->add_option("--show", o->show,
                      "Layers to show (elements, curve, no-draw, proxies, normals, control-points, "
                      "grid); a leading '-' hides one")
          ->type_name("LAYER,...")
          ->delimiter(',');
  sub->add_flag("--elements-only", o->elements_only,
                "Write only the elements, as one group in the guide drawing's own coordinates and "
                "units (ids beginning flourish-), for splicing into the drawing: what the "
                "Inkscape effect inserts")
      ->excludes(show);
  add_input_options(sub, o->in);
  return {sub, [o] { return run_render(*o); }};
}

// flourish cut [INPUT] -o OUT.svg ...: the cut files alone, as render --cut writes them.
Command add_cut(CLI::App& app) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "cut",
      "Lay out a scene or a guide drawing and write a cut file for a laser or vinyl cutter: "
      "closed outlines of the elements (and the curve's band), unioned so that nothing is cut "
      "twice, in millimetres, by the scene's cut settings. Several -o share one layout.");
  add_input_argument(sub, o->in);
  sub->add_option("-o,--output", o->cuts,
                  "Cut file, .svg or .dxf, or .png for a proof: the ornament with the cut's "
                  "lines over it (repeatable)")
      ->type_name("FILE")
      ->required();
  add_dpi_option(sub, o->dpi);
  add_input_options(sub, o->in);
  return {sub, [o] { return run_render(*o); }};
}

// flourish styles [STYLE -o SHEET.png|.svg|.pdf]
struct StylesOptions {
  std::string style;
  std::vector<std::string> outputs;
  double dpi = 96.0;
};

int run_styles(const StylesOptions& o) {
  if (o.style.empty()) {
    if (!o.outputs.empty()) {
      throw flourish::InputError("-o", "",
                                 "a contact sheet needs a style: flourish styles NAME -o FILE");
    }
    const std::vector<std::string> names = flourish::builtin_style_names();
    if (names.empty()) {
      print("no built-in styles in " + flourish::motif_library_dir().string() + "\n");
      return kExitOk;
    }
    std::size_t wide = 0;
    for (const std::string& n : names) wide = std::max(wide, n.size());
    std::string out;
    for (const std::string& n : names) {
      const flourish::Style s = flourish::style_option(n);
      out += n + std::string(wide + 2 - n.size(), ' ') + s.description + " (" +
             std::to_string(s.motifs.size()) + " motifs)\n";
    }
    print(out + "(in " + flourish::motif_library_dir().string() + ")\n");
    return kExitOk;
  }
  const flourish::Style style = flourish::style_option(o.style, "styles");
  if (o.outputs.empty()) {
    std::string out = (style.name.empty() ? o.style : style.name) + ": " + style.description + "\n";
    std::size_t wide = 0;
    for (const flourish::MotifEntry& m : style.motifs) wide = std::max(wide, m.file.size());
    // Both: the style's own ranges, and where they fall on a scene's radius range (they
    // scale onto it unless the scene sets motifs.scale_ranges false).
    const flourish::Scene defaults;
    const std::vector<flourish::MotifEntry> scaled =
        flourish::style_ranges_for(style.motifs, defaults.min_radius, defaults.max_radius);
    auto range = [](double lo, double hi) {
      return flourish::format_number(lo, 3) + "\u2013" + flourish::format_number(hi, 3);
    };
    out += "  ranges of the style's own radii, and as they scale onto a scene's radius range (" +
           range(defaults.min_radius, defaults.max_radius) + " when none is given):\n";
    for (std::size_t i = 0; i < style.motifs.size(); ++i) {
      const flourish::MotifEntry& m = style.motifs[i];
      const flourish::Motif motif = flourish::style_motif(style, i);
      const bool stands = flourish::contain_fit(motif, 1.0).standing;
      std::ostringstream line;
      line << "  " << m.file << std::string(wide + 2 - m.file.size(), ' ') << "radius "
           << range(m.min, m.max) << " (" << range(scaled[i].min, scaled[i].max) << ")"
           << (m.enabled ? "" : " (disabled)") << (stands ? ", stands on its anchor" : ", centred");
      if (!flourish::anchor_near_ink(motif)) {
        line << " (its anchor lies outside its ink's box: the element will not touch the curve)";
      }
      line << "\n";
      out += line.str();
    }
    print(out);
    return kExitOk;
  }
  std::vector<fs::path> read;
  if (!style.file.empty()) read.push_back(style.file);
  for (std::size_t i = 0; i < style.motifs.size(); ++i) {
    read.push_back(flourish::style_motif_file(style, i));
  }
  return draw_style_sheet(style, read, o.outputs, o.dpi);
}

Command add_styles(CLI::App& app) {
  auto o = std::make_shared<StylesOptions>();
  CLI::App* sub = app.add_subcommand(
      "styles",
      "List the built-in styles; with a STYLE, its motifs; with -o, draw its contact sheet "
      "(every motif, then the default curve ornamented with it).");
  sub->add_option("STYLE", o->style, "A built-in style name or a style file")
      ->type_name("NAME|FILE");
  sub->add_option("-o,--output", o->outputs, "Contact sheet file, .svg, .pdf or .png (repeatable)")
      ->type_name("FILE");
  add_dpi_option(sub, o->dpi);
  return {sub, [o] { return run_styles(*o); }};
}

int run(const Command& command) {
  try {
    return command.run();
  } catch (const flourish::InputError& e) {
    print_error(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_error(e.what());
    return kExitFailure;
  }
}

}  // namespace

// The motif library: $FLOURISH_MOTIFS when set; else, for a program installed with flourish,
// the library installed beside it (wherever the prefix was moved); else the library's own
// default (the source tree's for a build-tree program). The library itself reads no
// environment: the program decides here and tells it.
void choose_motif_library() {
  if (const char* env = std::getenv("FLOURISH_MOTIFS"); env != nullptr && *env != '\0') {
    flourish::set_motif_library_dir(env);
    return;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = flourish::motif_library_beside(exe);
    if (fs::is_directory(beside, ec)) flourish::set_motif_library_dir(beside);
  }
}

int main(int argc, char** argv) {
  // A reader of -o /dev/stdout that goes away is a failed write (EPIPE), said and cleaned
  // up after, not the end of the process with temporary files left behind.
  std::signal(SIGPIPE, SIG_IGN);
  choose_motif_library();
  flourish::keep_library_logs();  // flourish's own one line, never GLib's
  CLI::App app{"flourish: ornament laid out along curves, after Anderson (2007).", "flourish"};
  app.set_version_flag("--version", std::string("flourish ") + FLOURISH_VERSION);
  app.require_subcommand(1);
  std::vector<Command> commands{add_layout(app), add_render(app), add_cut(app), add_check(app),
                                add_styles(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(std::string(e.what()) + " (see flourish --help)");
    return kExitBadInput;
  }
  for (const Command& command : commands) {
    if (command.app->parsed()) return run(command);
  }
  return kExitOk;
}
