// Bounded work on hostile input: each case runs the flourish command as an attacker would
// meet it, under a memory limit (ulimit -v) and a CPU limit, and checks that it answers (or
// refuses, naming the limit it passed, exit 2) within its own bounds of time and memory;
// scaling cases double the input and check that the time does not more than roughly double.
// Times are CPU seconds of the child process, bounds generous enough for a loaded machine:
// they catch a quadratic or a hang, not a slow commit (scripts/bench measures speed).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using flourish::testing::TempDir;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
// Sanitized builds run several times slower and reserve terabytes of address space: their
// time bounds are scaled and their memory is not limited (nor its peak checked).
constexpr double kSlowdown = kSanitized ? 6.0 : 1.0;

struct Bounds {
  double cpu_seconds = 2.0;  // at most this much CPU time (before kSlowdown)
  double memory_mb = 1024;   // address space limit, and the peak resident size allowed
};

struct Outcome {
  int status = -1;  // exit status, or -1 when killed by a signal
  std::string err;
  double cpu = 0.0;      // user + system seconds
  double peak_mb = 0.0;  // peak resident set
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs flourish `args` in `dir` with an empty motif library, or the built-in one.
Outcome run(const fs::path& dir, const std::vector<std::string>& args, const Bounds& bounds,
            bool builtin_motifs = false) {
  const fs::path err_file = dir / ".stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) _exit(127);
    const rlim_t cpu = static_cast<rlim_t>(std::ceil(bounds.cpu_seconds * kSlowdown * 3 + 5));
    rlimit limit{cpu, cpu + 2};
    ::setrlimit(RLIMIT_CPU, &limit);
    if (!kSanitized) {
      const auto bytes = static_cast<rlim_t>(bounds.memory_mb * 1024 * 1024);
      limit = {bytes, bytes};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    const fs::path library =
        builtin_motifs ? fs::path(FLOURISH_SOURCE_DIR) / "motifs" : dir / ".no-motifs";
    ::setenv("FLOURISH_MOTIFS", library.c_str(), 1);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen(err_file.c_str(), "w", stderr)) {
      _exit(127);
    }
    std::vector<char*> argv{const_cast<char*>(FLOURISH_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(FLOURISH_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Outcome o;
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.err = read(err_file);
  o.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  o.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return o;
}

// Checks the time and memory of `o` against `bounds`.
void expect_within(const Outcome& o, const Bounds& bounds) {
  EXPECT_LE(o.cpu, bounds.cpu_seconds * kSlowdown) << o.err;
  if (!kSanitized) {
    EXPECT_LE(o.peak_mb, bounds.memory_mb) << o.err;
  }
}

// A refusal: exit 2 and one error line, the last of stderr (after any warnings), holding
// `says`, within `bounds`.
void expect_refused(const Outcome& o, const std::string& says, const Bounds& bounds) {
  EXPECT_EQ(o.status, 2) << o.err;
  const std::size_t error = o.err.find("error: ");
  ASSERT_NE(error, std::string::npos) << o.err;
  EXPECT_TRUE(error == 0 || o.err[error - 1] == '\n') << o.err;
  const std::string line = o.err.substr(error);
  EXPECT_NE(line.find(says), std::string::npos) << o.err;
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << o.err;
  EXPECT_EQ(line.back(), '\n') << o.err;
  expect_within(o, bounds);
}

// Doubling the input (make(n) then make(2n)) at most about doubles the CPU time.
void expect_linear(const TempDir& dir, const std::function<std::vector<std::string>(int)>& make,
                   int n, const Bounds& bounds, bool builtin_motifs = false) {
  // Each timed twice, the faster kept: a busy machine only ever adds time.
  auto timed = [&](int size) {
    const std::vector<std::string> args = make(size);
    Outcome first = run(dir.path(), args, bounds, builtin_motifs);
    const Outcome second = run(dir.path(), args, bounds, builtin_motifs);
    first.cpu = std::min(first.cpu, second.cpu);
    return first;
  };
  const Outcome small = timed(n);
  const Outcome large = timed(2 * n);
  expect_within(large, bounds);
  EXPECT_EQ(small.status, large.status) << large.err;
  // Quadratic work would take four times as long; 20 ms allow for the start-up.
  EXPECT_LE(large.cpu, 2.6 * small.cpu + 0.02 * kSlowdown)
      << "n = " << n << ": " << small.cpu << " s, 2n: " << large.cpu << " s";
}

std::string repeat(std::string_view s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// --- JSON ---------------------------------------------------------------------------------

TEST(Hostile, JsonObjectsParseInLinearTime) {
  TempDir dir;
  auto make = [&](int n) -> std::vector<std::string> {
    const std::string name = "objects" + std::to_string(n) + ".json";
    dir.write(name, "{\"flourish\":1,\"seed\":[" + repeat("{},", n - 1) + "{}]}");
    return {"check", name};
  };
  expect_linear(dir, make, 300000, {.cpu_seconds = 2, .memory_mb = 1024});
  const Outcome o = run(dir.path(), make(300000), {});
  expect_refused(o, "objects300000.json: /seed: expected a whole number", {});
}

TEST(Hostile, ManyEmptyArraysAreRefusedAtTheValueLimit) {
  TempDir dir;
  dir.write("arrays.json", "{\"flourish\":1,\"seed\":[" + repeat("[],", 20999999) + "[]]}");
  const Outcome o =
      run(dir.path(), {"check", "arrays.json"}, {.cpu_seconds = 8, .memory_mb = 1200});
  expect_refused(o, "arrays.json: /seed/7999997: more than 8000000 values",
                 {.cpu_seconds = 8, .memory_mb = 1200});
}

TEST(Hostile, AHugeUnknownKeyIsNamedShortly) {
  TempDir dir;
  dir.write("key.json", "{\"flourish\":1,\"" + std::string(63000000, 'k') + "\":1}");
  const Bounds bounds{.cpu_seconds = 8, .memory_mb = 1200};
  const Outcome o = run(dir.path(), {"check", "key.json"}, bounds);
  expect_refused(o, "unknown key 'kkkkkkkkkk", bounds);
  EXPECT_LT(o.err.size(), 400u) << o.err.substr(0, 400);
  EXPECT_NE(o.err.find("(63000000 bytes)"), std::string::npos) << o.err.substr(0, 400);
}

TEST(Hostile, ControlCharactersInKeysAreShownEscaped) {
  TempDir dir;
  dir.write("nul.json", R"({"flourish":1,"se\u0000ed":1})");
  Outcome o = run(dir.path(), {"check", "nul.json"}, {});
  expect_refused(o, "nul.json: /se\\u0000ed: unknown key 'se\\u0000ed' (did you mean 'seed'?)", {});
  dir.write("escape.json", R"({"flourish":1,"\u001b[2J\u001b]0;owned\u0007":1})");
  o = run(dir.path(), {"check", "escape.json"}, {});
  expect_refused(o, "unknown key '\\u001b[2J\\u001b]0;owned\\u0007'", {});
  EXPECT_EQ(o.err.find('\x1b'), std::string::npos);
}

TEST(Hostile, ANumberTooLargeIsPlacedAtItsOwnColumn) {
  TempDir dir;
  dir.write("big.json", R"({"flourish":1,"note":"1e400","seed":1e400})");
  const Outcome o = run(dir.path(), {"check", "big.json"}, {});
  expect_refused(o, "big.json: line 1:37: number 1e400 is too large", {});
}

// --- Files --------------------------------------------------------------------------------

const std::string kCurve = R"("curves":[{"points":[[100,300],[700,300]]}])";
const std::string kGuideStart =
    R"(<svg xmlns="http://www.w3.org/2000/svg" width="400" height="300">)"
    R"(<g id="curves"><path d="M 20 150 C 100 50 300 250 380 150" stroke="black" fill="none"/></g>)";

void make_fifo(const TempDir& dir, const std::string& name) {
  ASSERT_EQ(::mkfifo((dir.path() / name).c_str(), 0644), 0) << name;
}

// A named pipe in any place an input is read is refused at once, by name: never waited on.
TEST(Hostile, NamedPipesAreRefusedWhereverAFileIsRead) {
  TempDir dir;
  for (const char* name : {"pipe.json", "pipe.svg", "pipe.png", "pipe.css", "pipe"}) {
    make_fifo(dir, name);
  }
  dir.write("scene.json", "{\"flourish\":1," + kCurve + "}");
  dir.write("styled.json", "{\"flourish\":1," + kCurve + ",\"style\":\"pipe.json\"}");
  dir.write("motif.json", "{\"flourish\":1," + kCurve +
                              R"(,"motifs":{"list":[{"file":"pipe.svg","min":4,"max":30}]}})");
  dir.write("import.json", "{\"flourish\":1," + kCurve + R"(,"imports":[{"file":"pipe.svg"}]})");
  dir.write("image.svg", kGuideStart + R"(<image href="pipe.png" width="50" height="50"/></svg>)");
  dir.write(
      "css.svg",
      kGuideStart + R"(<style>@import url("pipe.css");</style><rect width="9" height="9"/></svg>)");
  dir.write("nested.svg",
            kGuideStart + R"(<image href="image.svg" width="50" height="50"/></svg>)");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"check", "pipe"}, "pipe: is a named pipe (FIFO), not a file"},
      {{"layout", "pipe.json"}, "pipe.json: is a named pipe (FIFO), not a file"},
      {{"layout", "pipe.svg"}, "pipe.svg: is a named pipe (FIFO), not a file"},
      {{"layout", "image.svg", "--scene", "pipe.json"}, "pipe.json: is a named pipe"},
      {{"layout", "scene.json", "--style", "pipe.json"}, "pipe.json: is a named pipe"},
      {{"layout", "styled.json"}, "pipe.json: is a named pipe"},
      {{"render", "motif.json", "-o", "out.svg"}, "motif pipe.svg: is a named pipe"},
      {{"layout", "import.json"}, "/imports/0/file: pipe.svg is a named pipe"},
      {{"layout", "image.svg"}, "image.svg: it names \"pipe.png\", which is a named pipe"},
      {{"layout", "css.svg"}, "css.svg: it names \"pipe.css\", which is a named pipe"},
      {{"layout", "nested.svg"}, "image.svg: it names \"pipe.png\", which is a named pipe"},
      {{"render", "scene.json", "-o", "pipe.png"},
       "pipe.png: is a named pipe (FIFO) that no "
       "program reads: nothing written"},
  };
  for (const auto& [args, says] : cases) {
    SCOPED_TRACE(args[0] + " " + args[1]);
    expect_refused(run(dir.path(), args, {.cpu_seconds = 2}), says, {.cpu_seconds = 2});
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out.svg"));
  // The same reference in the forms a URL parser and a CSS reader accept.
  const std::vector<std::string> spelled{
      R"(<image href="file:pipe.svg" width="9" height="9"/>)",
      R"(<image href="FILE://localhost)" + dir.path().string() +
          R"(/pipe.svg" width="9" height="9"/>)",
      R"(<image href=".\pipe.svg" width="9" height="9"/>)",
      R"(<image href="pipe.s&#9;vg" width="9" height="9"/>)",
      R"(<style>/* a */<![CDATA[@import "pipe.css";]]></style><rect width="5" height="5"/>)",
      R"(<style>@IMPORT URL(pipe.css);</style><rect width="5" height="5"/>)",
      R"(<style>@import "pipe\2e css";</style><rect width="5" height="5"/>)"};
  for (std::size_t i = 0; i < spelled.size(); ++i) {
    SCOPED_TRACE(spelled[i]);
    dir.write("spelled.svg", kGuideStart + spelled[i] + "</svg>");
    expect_refused(run(dir.path(), {"layout", "spelled.svg"}, {}),
                   "which is a named pipe (FIFO), not a file", {});
  }
  // A link to a folder is no file librsvg opens: drawn as ever.
  fs::create_directories(dir.path() / "sub");
  dir.write("link.svg", kGuideStart + R"(<a href="sub/"><rect width="5" height="5"/></a></svg>)");
  EXPECT_EQ(run(dir.path(), {"layout", "link.svg"}, {}).status, 0);
}

// Several outputs change together or not at all: a full disk behind one leaves the others.
TEST(Hostile, AFailedOutputReplacesNoOther) {
  TempDir dir;
  dir.write("scene.json", "{\"flourish\":1," + kCurve + "}");
  dir.write("keep.svg", "old");
  fs::create_symlink("/dev/full", dir.path() / "full.svg");
  const Outcome o =
      run(dir.path(), {"render", "scene.json", "-o", "keep.svg", "-o", "full.svg"}, {});
  EXPECT_EQ(o.status, 1) << o.err;
  EXPECT_NE(o.err.find("cannot write full.svg: No space left on device"), std::string::npos)
      << o.err;
  EXPECT_EQ(read(dir.path() / "keep.svg"), "old");
}

// Every file a run reads, at any depth (an image a guide's artwork shows, one an imported
// drawing shows), is protected from its outputs as the scene is.
TEST(Hostile, FilesReadThroughArtworkAreNeverOverwritten) {
  TempDir dir;
  const std::string png = read(fs::path(FLOURISH_SOURCE_DIR) / "docs/gallery/figure-a-celtic.png");
  ASSERT_FALSE(png.empty());
  dir.write("pic.png", png);
  dir.write("art/inner.png", png);
  dir.write("guide.svg", kGuideStart + R"(<image href="pic.png" width="50" height="50"/></svg>)");
  dir.write("art/drawing.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="50" height="50">)"
                               R"(<image href="inner.png" width="50" height="50"/></svg>)");
  dir.write("import.json",
            "{\"flourish\":1," + kCurve + R"(,"imports":[{"file":"art/drawing.svg"}]})");
  Outcome o = run(dir.path(), {"render", "guide.svg", "-o", "pic.png"}, {});
  expect_refused(o, "pic.png: is a file this run reads", {});
  o = run(dir.path(), {"render", "import.json", "-o", "art/inner.png"}, {});
  expect_refused(o, "art/inner.png: is a file this run reads", {});
  o = run(dir.path(), {"layout", "guide.svg", "-o", "pic.png"}, {});
  expect_refused(o, "pic.png: is a file this run reads", {});
  EXPECT_EQ(read(dir.path() / "pic.png"), png);
  EXPECT_EQ(read(dir.path() / "art/inner.png"), png);
}

TEST(Hostile, ALongOutputNameIsWritten) {
  TempDir dir;
  dir.write("scene.json", "{\"flourish\":1," + kCurve + "}");
  const std::string name = std::string(240, 'a') + ".svg";  // 244 bytes: a legal name
  const Outcome o = run(dir.path(), {"render", "scene.json", "-o", name}, {});
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir.path() / name));
}

// Outside the scene's folder is refused the same whether something is there or not.
TEST(Hostile, OutsideTheFolderSaysNothingOfWhatIsThere) {
  TempDir dir;
  dir.write("a.json", "{\"flourish\":1," + kCurve +
                          R"(,"motifs":{"list":[{"file":"/etc/passwd","min":4,"max":30}]}})");
  dir.write("b.json", "{\"flourish\":1," + kCurve +
                          R"(,"motifs":{"list":[{"file":"/etc/no-such-file","min":4,"max":30}]}})");
  const Outcome a = run(dir.path(), {"render", "a.json", "-o", "a.svg"}, {});
  const Outcome b = run(dir.path(), {"render", "b.json", "-o", "b.svg"}, {});
  expect_refused(a, "motif file \"/etc/passwd\" (/etc/passwd) is outside the scene's folder", {});
  expect_refused(b, "motif file \"/etc/no-such-file\" (/etc/no-such-file) is outside the scene's",
                 {});
}

// --- The command line ---------------------------------------------------------------------

TEST(Hostile, OptionsHoldTheScenesRanges) {
  TempDir dir;
  dir.write("scene.json", "{\"flourish\":1," + kCurve + "}");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"layout", "scene.json", "--seed", "-1"}, "--seed: expected a whole number from 0 to "},
      {{"layout", "scene.json", "--seed", "12345678901234567890123"}, "--seed: expected a whole"},
      {{"render", "scene.json", "-o", "x.png", "--dpi", "nan"},
       "--dpi: expected a number from 1 to 10000, got nan"},
      {{"layout", "scene.json", "--artwork-cell", "nan"}, "--artwork-cell: expected a number > 0"},
      {{"layout", "scene.json", "--artwork-cell", "inf"}, "--artwork-cell: expected a number > 0"},
  };
  for (const auto& [args, says] : cases) {
    SCOPED_TRACE(args[2] + " " + args[3]);
    expect_refused(run(dir.path(), args, {}), says, {});
  }
  EXPECT_FALSE(fs::exists(dir.path() / "x.png"));
  // A seed is decimal as written: 010 is ten.
  dir.write("scatter.json", R"({"flourish":1,"seeding":{"mode":"scatter"}})");
  run(dir.path(), {"layout", "scatter.json", "--seed", "010", "-o", "a.json"}, {});
  run(dir.path(), {"layout", "scatter.json", "--seed", "10", "-o", "b.json"}, {});
  run(dir.path(), {"layout", "scatter.json", "--seed", "8", "-o", "c.json"}, {});
  EXPECT_TRUE(read(dir.path() / "a.json") == read(dir.path() / "b.json"));
  EXPECT_FALSE(read(dir.path() / "a.json") == read(dir.path() / "c.json"));
  EXPECT_FALSE(read(dir.path() / "a.json").empty());
}

// --- Messages and values --------------------------------------------------------------------

TEST(Hostile, ValuesBeyondWhatCanBeDrawnAreNamed) {
  TempDir dir;
  dir.write("huge.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="1e308in" height="1in">)"
                        R"(<circle cx="5" cy="5" r="4"/></svg>)");
  dir.write("motif.json", "{\"flourish\":1," + kCurve +
                              R"(,"motifs":{"list":[{"file":"huge.svg","min":4,"max":30}]}})");
  Outcome o = run(dir.path(), {"render", "motif.json", "-o", "x.svg"}, {});
  expect_refused(
      o, "huge.svg: line 1:2 <svg>: attribute width: the length \"1e308in\" is too large", {});
  dir.write("big.json",
            "{\"flourish\":1,\"canvas\":{\"width\":100000,\"height\":100000}," + kCurve + "}");
  o = run(dir.path(), {"render", "big.json", "-o", "x.png"}, {});
  expect_refused(o, "x.png: a PNG of 100000 x 100000 pixels is too large", {});
  EXPECT_FALSE(fs::exists(dir.path() / "x.png"));
  dir.write("tiny.json", R"({"flourish":1,"canvas":{"width":1e-300,"height":1e-300},)"
                         R"("seeding":{"mode":"scatter"},"radius":{"min":1e-302,"max":1e-301}})");
  o = run(dir.path(), {"render", "tiny.json", "-o", "x.pdf"}, {}, true);
  expect_refused(o, "x.pdf: cannot be drawn: its canvas is too small", {});
  EXPECT_FALSE(fs::exists(dir.path() / "x.pdf"));
}

// A drawing in ISO-8859-1 or UTF-16 (as older tools write them) is read and drawn; a place
// in it is named in the file as written, not in flourish's rewrite of it.
TEST(Hostile, DrawingsInOtherEncodingsAreReadAtTheirOwnPlaces) {
  TempDir dir;
  dir.write("latin1.svg", "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + kGuideStart +
                              "<text x=\"9\" y=\"90\">Zo\xeb</text></svg>");
  std::string utf16 = "\xff\xfe";  // UTF-16LE: its byte-order mark, then each byte and a zero
  for (char c : kGuideStart + "<circle cx=\"50\" cy=\"50\" r=\"9\"/></svg>") {
    utf16 += c;
    utf16 += '\0';
  }
  dir.write("utf16.svg", utf16);
  Outcome o = run(dir.path(), {"render", "latin1.svg", "-o", "a.png"}, {});
  EXPECT_EQ(o.status, 0) << o.err;
  o = run(dir.path(), {"render", "utf16.svg", "-o", "b.png"}, {});
  EXPECT_EQ(o.status, 0) << o.err;
  dir.write("twice.svg",
            kGuideStart + "\n\n<rect x=\"1\" x=\"2\" width=\"5\" height=\"5\"/></svg>");
  expect_refused(run(dir.path(), {"layout", "twice.svg"}, {}),
                 "twice.svg: line 3:2: <rect>: attribute x given twice", {});
}

// librsvg ends the process on text past Pango's size range: such text is refused first.
TEST(Hostile, TextTooLargeToDrawIsRefusedNotCrashed) {
  TempDir dir;
  dir.write("big.svg", kGuideStart + R"(<g font-size="1000"><text x="9" y="9" font-size="3000em">)"
                                     R"(Hi</text></g></svg>)");
  dir.write("use.svg", kGuideStart + R"(<defs><text id="t" font-size="1em">Hi</text></defs>)"
                                     R"(<g style="font-size:5e6px"><use href="#t"/></g></svg>)");
  expect_refused(run(dir.path(), {"layout", "big.svg"}, {}),
                 "<text>: font-size of 3000000 px: librsvg cannot draw text larger", {});
  expect_refused(run(dir.path(), {"layout", "use.svg"}, {}), "font-size of 5000000 px", {});
  // Selectors the reader does not model, !important and @media are judged by the largest
  // size their sheets give.
  for (const char* sheet :
       {"svg text { font-size: 3000000px }", "text { font-size: 3000000px !important }",
        "@media all { text { font: bold 3000000px serif } }"}) {
    SCOPED_TRACE(sheet);
    dir.write("sheet.svg", kGuideStart + "<style>" + sheet +
                               R"(</style><text style="font-size:1px">Hi</text></svg>)");
    expect_refused(run(dir.path(), {"layout", "sheet.svg"}, {}),
                   "its style sheets could make this text's font-size 3000000 px", {});
  }
  dir.write("weight.svg", kGuideStart + R"(<text style="font: 700 2em serif">Hi</text></svg>)");
  EXPECT_EQ(run(dir.path(), {"layout", "weight.svg"}, {}).status, 0);
}

// What librsvg and Pango log never reaches stderr: flourish's own one line, or nothing.
TEST(Hostile, LibraryLogsStayOffStderr) {
  TempDir dir;
  dir.write("font.svg", kGuideStart + R"(<text x="9" y="90" font-size="1000000">Hi</text></svg>)");
  const Outcome o = run(dir.path(), {"render", "font.svg", "-o", "x.png", "--dpi", "10"}, {});
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err.find("Pango-"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("(process:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("warning: font.svg: drawing it, Pango: failed to create cairo scaled font"),
            std::string::npos)
      << o.err;
}

// The largest canvas, drawn with every layer to PDF and PNG, as pixman once complained of
// it ("*** BUG *** In pixman_region32_init_rect"): nothing but flourish's own lines.
TEST(Hostile, TheLargestCanvasDrawsWithoutLibraryComplaints) {
  TempDir dir;
  dir.write("huge.json", R"({"flourish":1,"canvas":{"width":100000,"height":100000},)"
                         R"("curves":[{"points":[[10,10],[50000,90000],[99990,99990]]}],)"
                         R"("no_draw":[{"polygon":[[0,0],[50000,0],[0,50000]]}]})");
  const Outcome o = run(dir.path(),
                        {"render", "huge.json", "--show",
                         "elements,curve,no-draw,proxies,normals,control-points,grid", "-o",
                         "huge.pdf", "-o", "huge.png", "--dpi", "2"},
                        {.cpu_seconds = 20}, true);
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err.find("BUG"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("pixman"), std::string::npos) << o.err;
  EXPECT_GT(fs::file_size(dir.path() / "huge.pdf"), 10000u);
}

// --- Time and memory from small inputs -------------------------------------------------------

// 1,000 rules of 1,000 classes each, matched against elements carrying them all.
TEST(Hostile, StyleSheetMatchingIsBounded) {
  TempDir dir;
  auto make = [&](int rects) -> std::vector<std::string> {
    std::string classes, selector;
    for (int i = 0; i < 1000; ++i) {
      classes += " c" + std::to_string(i);
      selector += ".c" + std::to_string(i);
    }
    std::string svg = kGuideStart + "<style>";
    for (int i = 0; i < 1000; ++i) svg += selector + "{fill:red}\n";
    svg += "</style>";
    for (int i = 0; i < rects; ++i) {
      svg += "<rect class=\"" + classes + "\" x=\"" + std::to_string(i % 300) +
             "\" y=\"10\" width=\"5\" height=\"5\"/>";
    }
    const std::string name = "css" + std::to_string(rects) + ".svg";
    dir.write(name, svg + "</svg>");
    return {"check", name};
  };
  expect_linear(dir, make, 10, {.cpu_seconds = 4});
  // librsvg compares each class of a rule with each of an element's: 10^10 comparisons here,
  // which took it 35 s to lay out. Refused, by layout as by check.
  const Bounds quick{.cpu_seconds = 1};
  expect_refused(run(dir.path(), {"layout", "css10.svg"}, quick),
                 "its style sheets would take librsvg too long to apply: 1000 selectors of "
                 "1000000 classes in all against 13 elements of 10003 class names",
                 quick);
}

// An illustrator's file: 1,300 class rules and 40,000 elements, each of one class, is read
// in time (only the rules filed under an element's classes are looked at).
TEST(Hostile, ManyClassRulesAndElementsAreRead) {
  TempDir dir;
  auto make = [&](int elements) -> std::vector<std::string> {
    std::string svg = kGuideStart + "<style>";
    for (int i = 0; i < 1300; ++i) svg += ".st" + std::to_string(i) + "{fill:#a04040}\n";
    svg += "</style>";
    for (int i = 0; i < elements; ++i) {
      svg += "<rect class=\"st" + std::to_string(i % 1300) + "\" x=\"" + std::to_string(i % 390) +
             "\" y=\"" + std::to_string((i / 390) % 290) + "\" width=\"2\" height=\"2\"/>";
    }
    const std::string name = "classes" + std::to_string(elements) + ".svg";
    dir.write(name, svg + "</svg>");
    return {"check", name};
  };
  expect_linear(dir, make, 20000, {.cpu_seconds = 4});
  EXPECT_EQ(run(dir.path(), make(40000), {.cpu_seconds = 4}).status, 0);
}

// One drawing imported 1,000 times is read and checked once.
TEST(Hostile, AnImportRepeatedIsReadOnce) {
  TempDir dir;
  std::string art = R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">)";
  for (int i = 0; i < 200; ++i) {
    art += "<circle cx=\"" + std::to_string(10 + i % 80) + "\" cy=\"" + std::to_string(10 + i / 3) +
           "\" r=\"2\"/>";
  }
  dir.write("art.svg", art + "</svg>");
  auto make = [&](int n) -> std::vector<std::string> {
    std::string imports;
    for (int i = 0; i < n; ++i) {
      imports += std::string(i ? "," : "") + R"({"file":"art.svg","at":[)" +
                 std::to_string(i % 700) + "," + std::to_string(i % 500) + "]}";
    }
    const std::string name = "imports" + std::to_string(n) + ".json";
    dir.write(name, "{\"flourish\":1," + kCurve + ",\"imports\":[" + imports + "]}");
    return {"layout", name};
  };
  expect_linear(dir, make, 500, {.cpu_seconds = 6});
}

// A guide's artwork of `strokes` random strokes in one path, a curve above it, `wrap` around
// the path ("" or "mask" or "pattern", in <defs>, used by a rect).
std::string scribble_guide(int strokes, unsigned seed, const std::string& wrap = "") {
  std::string d = "M 500 500";
  for (int i = 0; i < strokes; ++i) {
    seed = seed * 1103515245u + 12345u;
    const unsigned x = (seed >> 8) % 1000;
    seed = seed * 1103515245u + 12345u;
    d += " L " + std::to_string(x) + " " + std::to_string((seed >> 8) % 1000);
  }
  const std::string path = R"(<path fill="none" stroke="black" d=")" + d + R"("/>)";
  std::string art = path;
  if (!wrap.empty()) {
    art = "<defs><" + wrap +
          R"( id="w" width="1000" height="1000" patternUnits="userSpaceOnUse">)" + path + "</" +
          wrap + "></defs>" + R"(<rect width="1000" height="1000" )" +
          (wrap == "mask" ? "mask" : "fill") + R"x(="url(#w)"/>)x";
  }
  return R"(<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="1000">)"
         R"(<path id="curve" stroke="red" fill="none" d="M 100 500 C 300 100 700 900 900 500"/>)" +
         art + "</svg>";
}

// A scribble of random strokes crosses itself ~n²/9 times, and librsvg has Cairo tessellate
// every path it draws: 10,000 strokes (150 KB) took seconds. Past the crossings limit it is
// refused at once, wherever it is drawn from; a long random walk, which crosses itself far
// less for its size, is laid out in time in proportion.
TEST(Hostile, APathCrossingItselfTooOftenIsRefused) {
  TempDir dir;
  dir.write("scribble.svg", scribble_guide(10000, 1));
  const Bounds quick{.cpu_seconds = 0.6, .memory_mb = 512};
  expect_refused(run(dir.path(), {"layout", "scribble.svg"}, quick),
                 "scribble.svg: line 1:", quick);
  expect_refused(run(dir.path(), {"layout", "scribble.svg"}, quick),
                 "paths cross themselves more than 250,000 times", quick);
  for (const std::string wrap : {"mask", "pattern"}) {
    dir.write(wrap + ".svg", scribble_guide(3000, 2, wrap));
    expect_refused(run(dir.path(), {"check", wrap + ".svg"}, quick),
                   "paths cross themselves more than 250,000 times", quick);
  }
  // An SVG the guide shows as an <image> is drawn by librsvg as the guide is: held to the
  // same limit, and named.
  dir.write("framed.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="1000">)"
                          R"(<path id="curve" stroke="red" fill="none" d="M 100 500 H 900"/>)"
                          R"(<image href="scribble.svg" width="1000" height="1000"/></svg>)");
  expect_refused(run(dir.path(), {"layout", "framed.svg"}, quick), "scribble.svg: line 1:", quick);
  // ... even when the scribble's path data ends in an error (librsvg draws it up to there)
  // and another element of it is malformed (librsvg skips that one).
  std::string broken = scribble_guide(10000, 1);
  broken.insert(broken.rfind("\"/>"), " L 5 x");
  broken.insert(broken.find("<path"), R"(<rect transform="rotate(" width="5" height="5"/>)");
  dir.write("broken.svg", broken);
  dir.write("framed2.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="1000">)"
                           R"(<path id="curve" stroke="red" fill="none" d="M 100 500 H 900"/>)"
                           R"(<image href="broken.svg" width="1000" height="1000"/></svg>)");
  expect_refused(run(dir.path(), {"layout", "framed2.svg"}, quick),
                 "paths cross themselves more than 250,000 times", quick);
  // Under the limit, a scribble is drawn: 1,000 strokes cross about 110,000 times.
  dir.write("small.svg", scribble_guide(1000, 3));
  const Outcome small =
      run(dir.path(), {"render", "small.svg", "-o", "small.png"}, {.cpu_seconds = 3}, true);
  EXPECT_EQ(small.status, 0) << small.err;
  auto make = [&](int n) -> std::vector<std::string> {
    std::string d = "M 500 500";
    unsigned seed = 7;
    for (int i = 0; i < n; ++i) {
      seed = seed * 1103515245u + 12345u;
      d += " l " + std::to_string(static_cast<int>((seed >> 8) % 11) - 5) + " " +
           std::to_string(static_cast<int>((seed >> 16) % 11) - 5);
    }
    const std::string name = "walk" + std::to_string(n) + ".svg";
    dir.write(name, R"(<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="1000">)"
                    R"(<path id="curve" stroke="red" fill="none" d="M 100 500 L 900 500"/>)"
                    R"(<path fill="none" stroke="black" d=")" +
                        d + R"("/></svg>)");
    return {"layout", name};
  };
  expect_linear(dir, make, 20000, {.cpu_seconds = 4});
}

// A marker, a mask or a pattern is drawn each time it is named, a marker at every vertex:
// a 2,000-segment marker on a 20,000-point polyline (230 KB) took librsvg 67 s to draw.
TEST(Hostile, MarkersAndPatternsDrawnManyTimesAreRefused) {
  TempDir dir;
  auto guide = [](const std::string& defs, const std::string& body) {
    return R"(<svg xmlns="http://www.w3.org/2000/svg" width="800" height="500"><defs>)" + defs +
           R"(</defs><path id="curve" stroke="red" fill="none" d="M 10 10 C 100 100 300 0 700 )"
           R"(400"/>)" +
           body + "</svg>";
  };
  std::string zigzag = "M 0 0";
  for (int i = 1; i < 2000; ++i)
    zigzag += " L " + std::to_string(i * 0.001) + " " + (i % 2 ? "1" : "0");
  std::string points;
  for (int i = 0; i < 20000; ++i) points += std::to_string(i * 0.04) + (i % 2 ? ",105 " : ",100 ");
  dir.write("marker.svg", guide(R"(<marker id="m"><path stroke="black" fill="none" d=")" + zigzag +
                                    R"("/></marker>)",
                                R"x(<g style="marker-mid: url(#m)"><polyline fill="none" )x"
                                R"(stroke="red" points=")" +
                                    points + R"("/></g>)"));
  const Bounds quick{.cpu_seconds = 0.6, .memory_mb = 512};
  const std::string says = "draw more than 1,000,000 elements and path segments";
  expect_refused(run(dir.path(), {"render", "marker.svg", "-o", "m.png"}, quick),
                 "marker.svg: line 1:", quick);
  expect_refused(run(dir.path(), {"check", "marker.svg"}, quick), says, quick);
  EXPECT_FALSE(fs::exists(dir.path() / "m.png"));
  // A pattern of 100 strokes filling 20,000 rectangles; with 100 of them it is drawn.
  std::string strokes;
  for (int i = 0; i < 100; ++i) {
    strokes += R"(<path stroke="black" d="M 0 )" + std::to_string(i * 0.1) + R"( H 10"/>)";
  }
  auto rects = [](int n) {
    std::string out;
    for (int i = 0; i < n; ++i) {
      out += R"x(<rect width="7" height="7" fill="url(#p)" x=")x" + std::to_string(i % 100 * 8) +
             R"(" y=")" + std::to_string(i / 100 * 5 % 500) + R"("/>)";
    }
    return out;
  };
  const std::string pattern =
      R"(<pattern id="p" width="10" height="10" patternUnits="userSpaceOnUse">)" + strokes +
      "</pattern>";
  dir.write("hatched.svg", guide(pattern, rects(20000)));
  expect_refused(run(dir.path(), {"render", "hatched.svg", "-o", "h.png"}, quick), says, quick);
  dir.write("few.svg", guide(pattern, rects(100)));
  const Outcome few = run(dir.path(), {"render", "few.svg", "-o", "few.png"}, {.cpu_seconds = 3});
  EXPECT_EQ(few.status, 0) << few.err;
}

std::string polygon_json(const std::vector<std::pair<double, double>>& points) {
  std::string out = "{\"polygon\":[";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += (i ? ",[" : "[") + std::to_string(points[i].first) + "," +
           std::to_string(points[i].second) + "]";
  }
  return out + "]}";
}

std::string fine_scene(const std::vector<std::string>& no_draw) {
  std::string list;
  for (const std::string& p : no_draw) list += (list.empty() ? "" : ",") + p;
  return R"({"flourish":1,"canvas":{"width":1000,"height":1000},)"
         R"("curves":[{"points":[[100,500],[900,500]]}],"seeding":{"mode":"scatter",)"
         R"("scatter_count":1},"radius":{"min":0.1,"max":0.2},"no_draw":[)" +
         list + "]}";
}

// Canvas-covering regions at a fine grid: each holds every cell. Many are refused at once,
// naming the limit; a few are laid out in time and memory in proportion.
TEST(Hostile, OverlappingNoDrawRegionsAreBounded) {
  TempDir dir;
  const std::string cover = polygon_json({{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}});
  dir.write("many.json", fine_scene(std::vector<std::string>(1000, cover)));
  expect_refused(run(dir.path(), {"layout", "many.json"}, {}),
                 "many.json: /no_draw: the no-draw regions would take", {.cpu_seconds = 0.5});
  auto make = [&](int n) -> std::vector<std::string> {
    const std::string name = "cover" + std::to_string(n) + ".json";
    dir.write(name, fine_scene(std::vector<std::string>(static_cast<std::size_t>(n), cover)));
    return {"layout", name};
  };
  expect_linear(dir, make, 12, {.cpu_seconds = 3, .memory_mb = 1024});
}

// A zigzag whose edges run along the grid's rows of reference points, with three circles of
// 10,000 points under it: every point it passes moves, and is measured against its row alone.
TEST(Hostile, EdgesThroughTheGridsReferencePointsAreCheap) {
  TempDir dir;
  const double bucket = std::hypot(1000.0, 1000.0) / 1024.0;
  auto circle = [](double r) {
    std::vector<std::pair<double, double>> pts;
    for (int k = 0; k < 10000; ++k) {
      const double t = 2.0 * M_PI * k / 10000.0;
      pts.push_back({500 + r * std::cos(t), 500 + r * std::sin(t)});
    }
    return polygon_json(pts);
  };
  auto make = [&](int rows) -> std::vector<std::string> {
    std::vector<std::pair<double, double>> zigzag;
    for (int j = 0; j < rows; ++j) {
      const double y = (j + 0.5419) * bucket;
      zigzag.push_back({j % 2 ? 999.5 : 0.5, y});
      zigzag.push_back({j % 2 ? 0.5 : 999.5, y});
    }
    const std::string name = "zigzag" + std::to_string(rows) + ".json";
    dir.write(name, fine_scene({circle(490), circle(300), circle(100), polygon_json(zigzag)}));
    return {"layout", name};
  };
  expect_linear(dir, make, 300, {.cpu_seconds = 3});
}

// A guide whose curve is 4.9 million segments of 0.0001 (54 MB): refused at the scene's limit
// for one curve before the curve is copied.
TEST(Hostile, AGuideCurveOfMillionsOfSegmentsIsRefusedEarly) {
  TempDir dir;
  std::string d = "M 0 0";
  d.reserve(4900000 * 11 + 16);
  for (int i = 0; i < 4900000; ++i) d += " l 0.0001 0";
  dir.write("tiny.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" width="800" height="500">)"
                        R"(<g id="curves"><path stroke="black" fill="none" d=")" +
                            d + R"("/></g></svg>)");
  const Bounds bounds{.cpu_seconds = 12, .memory_mb = 1100};
  expect_refused(run(dir.path(), {"layout", "tiny.svg"}, bounds),
                 "tiny.svg: line 1: a curve of more than 1000000 segments", bounds);
}

// Drawing many elements to SVG and PDF takes time in proportion to them.
TEST(Hostile, DrawingManyElementsIsLinear) {
  TempDir dir;
  auto make = [&](int n, const char* out) -> std::vector<std::string> {
    const std::string name = "fill" + std::to_string(n) + ".json";
    dir.write(name, R"({"flourish":1,"canvas":{"width":3000,"height":3000},)"
                    R"("seeding":{"mode":"scatter","scatter_count":)" +
                        std::to_string(n) + R"(},"radius":{"min":3,"max":6}})");
    return {"render", name, "-o", out};
  };
  expect_linear(
      dir, [&](int n) { return make(n, "out.svg"); }, 10000, {.cpu_seconds = 6}, true);
  expect_linear(
      dir, [&](int n) { return make(n, "out.pdf"); }, 10000, {.cpu_seconds = 6}, true);
  // The elements were drawn: the PDF holds the motifs' forms.
  EXPECT_GT(fs::file_size(dir.path() / "out.pdf"), 100000u);
}

// An SVG of 200,000 elements (a <use> and two <circle>s each, 40 MB) is written as text:
// its peak memory is a small multiple of the file, not a document tree's tens of times.
TEST(Hostile, ManyElementsToSvgTakeMemoryInProportionToTheFile) {
  TempDir dir;
  dir.write("many.json", R"({"flourish":1,"canvas":{"width":20000,"height":20000},)"
                         R"("seeding":{"mode":"scatter","scatter_count":200000},)"
                         R"("radius":{"min":3,"max":6}})");
  const Bounds bounds{.cpu_seconds = 4, .memory_mb = 300};
  const Outcome o = run(dir.path(), {"render", "many.json", "-o", "many.svg"}, bounds, true);
  ASSERT_EQ(o.status, 0) << o.err;
  expect_within(o, bounds);
  const std::string svg = read(dir.path() / "many.svg");
  std::size_t uses = 0;
  for (std::size_t at = svg.find("<use "); at != std::string::npos;
       at = svg.find("<use ", at + 1)) {
    ++uses;
  }
  EXPECT_GT(uses, 150000u);
  if (!kSanitized) {
    EXPECT_LE(o.peak_mb, 5.0 * static_cast<double>(svg.size()) / (1 << 20));
  }
}

}  // namespace
