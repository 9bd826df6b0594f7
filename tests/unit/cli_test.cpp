// The flourish command as a user meets it: exit statuses, the one-line error, the output file
// that a failed run never creates or clobbers, and the layout JSON of SCENE.md.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::size_t line_count(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::size_t occurrences(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("flourish_cli_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }

  // Runs flourish with `args` (already quoted) and an empty motif library, so that the
  // result does not depend on which styles exist yet.
  Result flourish(const std::string& args, const fs::path& library = {}) {
    fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const fs::path motifs = library.empty() ? dir_ / "no-motifs" : library;
    std::string command = "FLOURISH_MOTIFS=" + quote(motifs.string()) + " " +
                          quote(FLOURISH_BINARY) + " " + args + " >" + quote(out.string()) + " 2>" +
                          quote(err.string()) + " </dev/null";
    int raw = std::system(command.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read(out);
    r.err = read(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  // Files in the test folder, other than those the test wrote itself.
  std::size_t stray_files(std::initializer_list<std::string> known) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      std::string name = e.path().filename().string();
      if (std::find(known.begin(), known.end(), name) == known.end()) ++n;
    }
    return n;
  }

  fs::path dir_;
};

const char* kBadScene =
    R"({"flourish": 1, "curves": [{"points": [[100, 100], [700, 600]]}],
        "seeding": {"group_sizes": [1, -2]}})";
const char* kGoodScene =
    R"({"flourish": 1, "curves": [{"points": [[100, 100], [400, 300], [700, 600]]}],
        "radius": {"min": 5, "max": 30}})";

// A motif library of two styles, for the styles command and --style.
fs::path two_style_library(const fs::path& dir) {
  fs::create_directories(dir / "styles");
  fs::create_directories(dir / "dots");
  std::ofstream(dir / "dots" / "dot.svg")
      << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'><circle cx='5' cy='5' "
         "r='4' fill='#336699'/></svg>";
  std::ofstream(dir / "styles" / "dots.json")
      << R"({"name": "dots", "description": "Blue dots", "background": "#102030",
             "motifs": [{"file": "dots/dot.svg", "min": 2, "max": 50}]})";
  std::ofstream(dir / "styles" / "bare.json")
      << R"({"description": "Nothing but a range", "motifs": [{"file": "dots/dot.svg",
             "min": 1, "max": 9, "anchor": [0.5, 1]}]})";
  return dir;
}

TEST_F(Cli, StylesListsTheLibraryAndDrawsAContactSheet) {
  const fs::path library = two_style_library(dir_ / "lib");
  Result r = flourish("styles", library);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "bare  Nothing but a range (1 motifs)\ndots  Blue dots (1 motifs)\n(in " +
                       library.string() + ")\n");
  r = flourish("styles dots", library);
  EXPECT_EQ(r.status, 0) << r.err;
  // The style's own range, and where it falls on a scene's (here its whole span: 5-40).
  EXPECT_EQ(r.out,
            "dots: Blue dots\n  ranges of the style's own radii, and as they scale onto a "
            "scene's radius range (5\u201340 when none is given):\n  dots/dot.svg  radius "
            "2\u201350 (5\u201340), centred\n");
  // bare's dot is anchored at its bottom edge, below its ink: it stands, with a gap.
  r = flourish("styles bare", library);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("dots/dot.svg  radius 1\u20139 (5\u201340), stands on its anchor (its "
                       "anchor lies "
                       "outside its ink's box"),
            std::string::npos)
      << r.out;
  const fs::path sheet = dir_ / "sheet.png";
  r = flourish("styles dots -o " + quote(sheet.string()), library);
  EXPECT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(sheet));
  EXPECT_EQ(read(sheet).substr(1, 3), "PNG");
  r = flourish("styles nothing -o " + quote((dir_ / "none.png").string()), library);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: styles: no such built-in style \"nothing\"; the built-in styles are "
                       "bare, dots"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "none.png"));
}

TEST_F(Cli, ABadMotifIsOneErrorNamingItsStyleAndNoOutput) {
  fs::create_directories(dir_ / "st");
  std::ofstream(dir_ / "st" / "png.svg", std::ios::binary) << "\x89PNG\r\n\x1a\n not svg";
  std::ofstream(dir_ / "st" / "torn.svg")
      << "<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0";
  fs::path scene = write("scene.json", kGoodScene);
  const fs::path out = write("out.png", "precious");
  for (const std::string motif : {"gone.svg", "png.svg", "torn.svg"}) {
    const fs::path style =
        write("st/s.json", R"({"motifs": [{"file": ")" + motif + R"(", "min": 1, "max": 50}]})");
    Result r = flourish("render " + quote(scene.string()) + " --style " + quote(style.string()) +
                        " -o " + quote(out.string()));
    EXPECT_EQ(r.status, 2) << motif;
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("error: " + style.string() + ": /motifs/0/file: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(motif), std::string::npos) << r.err;
    EXPECT_EQ(read(out), "precious");
  }
}

TEST_F(Cli, NoOutputReplacesAStyleOrMotifTheRunReads) {
  const std::string dot =
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'><circle cx='5' cy='5' "
      "r='4'/></svg>";
  const fs::path motif = write("dot.svg", dot);
  const fs::path style =
      write("st.json", R"({"motifs": [{"file": "dot.svg", "min": 1, "max": 50}]})");
  fs::path scene =
      write("scene.json", std::string(kGoodScene).insert(1, "\"style\": \"st.json\", "));
  Result r = flourish("layout " + quote(scene.string()) + " -o " + quote(style.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a file this run reads"), std::string::npos) << r.err;
  r = flourish("render " + quote(scene.string()) + " -o " + quote(motif.string()));
  EXPECT_EQ(r.status, 2);
  r = flourish("styles " + quote(style.string()) + " -o " + quote(motif.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(read(motif), dot);
  EXPECT_EQ(read(style), R"({"motifs": [{"file": "dot.svg", "min": 1, "max": 50}]})");
}

TEST_F(Cli, StyleOptionReplacesTheScenesStyle) {
  const fs::path library = two_style_library(dir_ / "lib");
  fs::path scene = write("scene.json", kGoodScene);
  Result r = flourish("layout " + quote(scene.string()) + " --style dots", library);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // the scene's floral is not in this library, but dots replaces it
  EXPECT_NE(r.out.find("proxies per motif: dot.svg 77"), std::string::npos) << r.out;
  // A style file by its path, wherever it is.
  fs::create_directories(dir_ / "elsewhere" / "m");
  std::ofstream(dir_ / "elsewhere" / "m" / "sq.svg")
      << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'><rect width='10' "
         "height='10'/></svg>";
  const fs::path mine =
      write("elsewhere/mine.json", R"({"motifs": [{"file": "m/sq.svg", "min": 5, "max": 30}]})");
  const fs::path png = dir_ / "out.png";
  r = flourish("render " + quote(scene.string()) + " --style " + quote(mine.string()) + " -o " +
                   quote(png.string()),
               library);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(png));
  r = flourish("layout " + quote(scene.string()) + " --style waves", library);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.err,
      "error: --style: no such built-in style \"waves\"; the built-in styles are bare, dots; or "
      "give a style file's path ending .json\n");
  // The same in the scene, as an error, a likely typo named.
  const fs::path typo =
      write("typo.json",
            R"({"flourish": 1, "style": "dost", "curves": [{"points": [[9, 9], [90, 90]]}]})");
  r = flourish("render " + quote(typo.string()) + " -o " + quote((dir_ / "typo.png").string()),
               library);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: " + typo.string() +
                ": /style: no such built-in style \"dost\" (did you mean 'dots'?); the "
                "built-in styles are bare, dots; or give a style file's path ending .json\n");
  EXPECT_FALSE(fs::exists(dir_ / "typo.png"));
}

// A PDF is titled by its scene's name and dated only by SOURCE_DATE_EPOCH (reproducible
// builds' convention): without it, the same scene gives the same bytes on any day.
TEST_F(Cli, PdfDateComesFromSourceDateEpochOnly) {
  const fs::path scene = write("frame.json", kGoodScene);
  const fs::path pdf = dir_ / "frame.pdf";
  const std::string render = "render " + quote(scene.string()) + " -o " + quote(pdf.string());
  ASSERT_EQ(flourish(render).status, 0);
  std::string bytes = read(pdf);
  EXPECT_EQ(bytes.find("/CreationDate"), std::string::npos);
  EXPECT_NE(bytes.find("/Title (frame)"), std::string::npos);
  ::setenv("SOURCE_DATE_EPOCH", "1766398620", 1);
  const Result dated = flourish(render);
  ::setenv("SOURCE_DATE_EPOCH", "next tuesday", 1);
  const Result bad =
      flourish("render " + quote(scene.string()) + " -o " + quote((dir_ / "bad.pdf").string()));
  ::unsetenv("SOURCE_DATE_EPOCH");
  ASSERT_EQ(dated.status, 0) << dated.err;
  EXPECT_NE(read(pdf).find("/CreationDate (20251222101700Z)"), std::string::npos);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("error: SOURCE_DATE_EPOCH: expected a whole number of seconds"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.pdf"));
}

// `check` on a motif says how it sits (anchor, up, standing or centred), tries an anchor, and
// draws a preview of it upright and along a curve.
TEST_F(Cli, CheckDescribesAMotifAndDrawsItsPreview) {
  const fs::path stem = write("stem.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" )"
                                          R"(viewBox="0 0 100 100" width="100" height="100">)"
                                          R"(<path d="M 45 100 H 55 V 20 H 45 Z"/></svg>)");
  Result r = flourish("check " + quote(stem.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("as a motif: a box of 100 x 100 px"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("anchor (50, 50) = [0.5, 0.5] (none given: the centre"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("it is centred on its anchor (its ink reaches below the anchor"),
            std::string::npos)
      << r.out;
  const fs::path png = dir_ / "preview.png";
  r = flourish("check " + quote(stem.string()) + " --anchor 0.5,1 -o " + quote(png.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("anchor (50, 100) = [0.5, 1]; up [0, -1]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("it stands on its anchor"), std::string::npos) << r.out;
  EXPECT_EQ(read(png).substr(1, 3), "PNG");
  // A scene has no preview; an anchor outside the box is refused.
  const fs::path scene = write("scene.json", kGoodScene);
  r = flourish("check " + quote(scene.string()) + " -o " + quote((dir_ / "s.png").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a preview is of a motif"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
  r = flourish("check " + quote(stem.string()) + " --anchor 0.5,2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("expected a number from 0 to 1, got 2"), std::string::npos) << r.err;
}

TEST_F(Cli, VersionAndHelp) {
  Result v = flourish("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("flourish ", 0), 0u) << v.out;
  Result h = flourish("--help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("layout"), std::string::npos) << h.out;
  Result lh = flourish("layout --help");
  EXPECT_EQ(lh.status, 0);
  EXPECT_NE(lh.out.find("--json"), std::string::npos) << lh.out;
  EXPECT_NE(lh.out.find("-o"), std::string::npos) << lh.out;
}

// --elements-only writes the elements as one group in the drawing's own coordinates (its
// viewBox need not start at 0), for the Inkscape effect to splice back: no layers, no clip,
// every id under a prefix that the selection decides.
TEST_F(Cli, ElementsOnlyIsOneGroupInTheDrawingsCoordinates) {
  const fs::path guide = write("guide.svg", R"x(<svg xmlns="http://www.w3.org/2000/svg"
      width="100mm" height="50mm" viewBox="-20 10 100 50">
    <g transform="translate(5 0)"><path id="vine" d="M -15 35 C 10 15 40 55 70 35" fill="none"
      stroke="#000" stroke-width="0.5"/></g>
    <text id="note" x="0" y="20" font-size="6">note</text></svg>)x");
  const fs::path out = dir_ / "elements.svg";
  Result r = flourish("render " + quote(guide.string()) + " --curves vine --no-draw note " +
                          "--elements-only -o " + quote(out.string()),
                      fs::path(FLOURISH_SOURCE_DIR) / "motifs");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = read(out);
  EXPECT_NE(svg.find("viewBox=\"-20 10 100 50\""), std::string::npos);
  const std::size_t group = svg.find("<g id=\"flourish-");
  ASSERT_NE(group, std::string::npos);
  EXPECT_NE(
      svg.find("-ornament\" inkscape:label=\"ornament\" transform=\"translate(-20,10)\">", group),
      std::string::npos);
  EXPECT_EQ(svg.find("groupmode"), std::string::npos);    // no layers
  EXPECT_EQ(svg.find("canvas)"), std::string::npos);      // not clipped to the canvas
  EXPECT_EQ(svg.find("note</text>"), std::string::npos);  // no artwork
  EXPECT_GT(occurrences(svg, "<use "), 5u);
  // Every id under one prefix, the same for the same selection.
  const std::string prefix = svg.substr(group + 7, std::string("flourish-00000000-").size());
  for (std::size_t at = svg.find(" id=\""); at != std::string::npos;
       at = svg.find(" id=\"", at + 1)) {
    EXPECT_EQ(svg.compare(at + 5, prefix.size(), prefix), 0) << svg.substr(at, 40);
  }
  Result again = flourish("render " + quote(guide.string()) + " --curves vine --no-draw note " +
                              "--elements-only -o " + quote((dir_ / "again.svg").string()),
                          fs::path(FLOURISH_SOURCE_DIR) / "motifs");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(read(dir_ / "again.svg"), svg);
  Result other = flourish("render " + quote(guide.string()) + " --curves vine --elements-only " +
                              "-o " + quote((dir_ / "other.svg").string()),
                          fs::path(FLOURISH_SOURCE_DIR) / "motifs");
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_EQ(read(dir_ / "other.svg").find(prefix), std::string::npos);

  // Only SVG; not with --show; a selection only in a guide.
  for (const std::string& args : std::vector<std::string>{
           "render " + quote(guide.string()) + " --curves vine --elements-only -o x.png",
           "render " + quote(guide.string()) + " --elements-only --show proxies -o x.svg",
           "render --curves vine -o x.svg"}) {
    Result bad = flourish(args);
    EXPECT_EQ(bad.status, 2) << args;
    EXPECT_EQ(line_count(bad.err), 1u) << bad.err;
  }
}

TEST_F(Cli, UsageErrorsExitTwoWithOneLine) {
  for (const char* args : {"", "frobnicate", "layout --bogus", "layout a.json b.json"}) {
    Result r = flourish(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(line_count(r.err), 1u) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
}

TEST_F(Cli, BadSceneExitsTwoWithExactlyOneErrorLine) {
  fs::path scene = write("bad.json", kBadScene);
  fs::path output = dir_ / "layout.json";
  Result r = flourish("layout " + quote(scene.string()) + " --json -o " + quote(output.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: " + scene.string() +
                       ": /seeding/group_sizes/1: expected a whole number from 0 to 100, got -2\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(output));
  EXPECT_EQ(stray_files({"bad.json"}), 0u);  // no temporary file left behind
}

TEST_F(Cli, FailedRunDoesNotClobberTheOutput) {
  fs::path scene = write("bad.json", kBadScene);
  fs::path output = write("layout.json", "precious");
  Result r = flourish("layout " + quote(scene.string()) + " -o " + quote(output.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(read(output), "precious");

  // Ink balance measures motif files: a missing one fails before anything is written.
  fs::path ink =
      write("ink.json", std::string(kGoodScene)
                            .insert(1,
                                    "\"balance\": \"ink\", \"motifs\": {\"list\": [{\"file\": "
                                    "\"gone.svg\", \"min\": 1, \"max\": 50}]}, "));
  r = flourish("layout " + quote(ink.string()) + " -o " + quote(output.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("error: " + ink.string() + ": /motifs/list/0/file: motif file \"gone.svg\""),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read(output), "precious");

  // The scene itself is never the output.
  r = flourish("layout " + quote(ink.string()) + " -o " + quote(ink.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(read(ink).find("\"ink\""), std::string::npos);
  EXPECT_EQ(stray_files({"bad.json", "layout.json", "ink.json"}), 0u);
}

TEST_F(Cli, OutputThroughASymlinkKeepsTheLinkAndTheTargetsPermissions) {
  fs::path scene = write("good.json", kGoodScene);
  fs::path target = write("target.json", "old");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("target.json", dir_ / "link.json");
  Result r =
      flourish("layout " + quote(scene.string()) + " -o " + quote((dir_ / "link.json").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_NE(read(target).find("\"proxies\""), std::string::npos);
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(stray_files({"good.json", "target.json", "link.json"}), 0u);
}

TEST_F(Cli, MissingSceneExitsTwo) {
  fs::path missing = dir_ / "nowhere.json";
  Result r = flourish("layout " + quote(missing.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: " + missing.string() + ": no such file\n");
}

TEST_F(Cli, UnwritableOutputExitsOne) {
  fs::path scene = write("good.json", kGoodScene);
  fs::path output = dir_ / "no-such-folder" / "layout.json";
  Result r = flourish("layout " + quote(scene.string()) + " -o " + quote(output.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(line_count(r.err.substr(r.err.find("error: "))), 1u) << r.err;
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(Cli, WarningsGoToStderr) {
  fs::path scene = write("good.json", kGoodScene);
  Result r = flourish("layout " + quote(scene.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: style \"floral\" not found"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.rfind("warning: ", 0), 0u) << line;
  }
}

TEST_F(Cli, SummaryWithoutJson) {
  fs::path scene = write("good.json", kGoodScene);
  fs::path output = dir_ / "out.json";
  Result r = flourish("layout " + quote(scene.string()) + " -o " + quote(output.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(" proxies ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" left, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("proxies per motif:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + output.string()), std::string::npos) << r.out;
  EXPECT_TRUE(json::accept(read(output)));
  EXPECT_EQ(stray_files({"good.json", "out.json"}), 0u);
}

TEST_F(Cli, JsonOutputHoldsTheSceneMdKeys) {
  fs::path output = dir_ / "default.json";
  Result r = flourish("layout --json -o " + quote(output.string()));  // the default scene
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read(output), r.out);  // the file and stdout are the same layout
  json j = json::parse(r.out);
  EXPECT_EQ(j.at("flourish"), 1);
  EXPECT_TRUE(j.at("canvas").at("width").is_number());
  EXPECT_TRUE(j.at("canvas").at("height").is_number());
  ASSERT_EQ(j.at("curves").size(), 1u);
  const json& curve = j.at("curves")[0];
  EXPECT_GT(curve.at("polyline").size(), 100u);
  EXPECT_EQ(curve.at("polyline")[0].size(), 2u);
  EXPECT_TRUE(curve.at("half_width").is_number());
  EXPECT_TRUE(curve.at("obstacle").get<bool>());
  EXPECT_TRUE(j.at("no_draw").is_array());
  ASSERT_FALSE(j.at("proxies").empty());
  for (const json& p : j.at("proxies")) {
    for (const char* key : {"x", "y", "r", "angle"}) EXPECT_TRUE(p.at(key).is_number()) << key;
    EXPECT_TRUE(p.at("side") == "left" || p.at("side") == "right") << p;
    EXPECT_EQ(p.at("curve"), 0);
    EXPECT_EQ(p.at("foot").size(), 2u);
    EXPECT_TRUE(p.at("motif").is_number_unsigned() || p.at("motif").is_null());
    EXPECT_TRUE(p.at("flip").is_boolean());
  }
  const json& totals = j.at("totals");
  EXPECT_EQ(totals.at("by"), "none");
  EXPECT_TRUE(totals.at("left").is_number());
  EXPECT_TRUE(totals.at("right").is_number());
  EXPECT_TRUE(totals.at("before").at("left").is_number());
  EXPECT_TRUE(totals.at("before").at("right").is_number());
  EXPECT_TRUE(totals.at("balanced").is_boolean());
  ASSERT_TRUE(j.at("warnings").is_array());
  EXPECT_FALSE(j.at("warnings").empty());  // the missing style, at least
}

TEST_F(Cli, ScatteredProxiesHaveNoCurveOrFoot) {
  fs::path scene = write("scatter.json", R"({"flourish": 1, "seed": 3,
      "seeding": {"mode": "scatter", "scatter_count": 20},
      "no_draw": [{"polygon": [[300, 300], [380, 300], [380, 380], [300, 380]]}],
      "no_draw_active": false})");
  Result r = flourish("layout --json " + quote(scene.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_TRUE(j.at("curves").empty());
  ASSERT_EQ(j.at("no_draw").size(), 1u);
  EXPECT_EQ(j.at("no_draw")[0].at("active"), false);
  EXPECT_EQ(j.at("no_draw")[0].at("polygon").size(), 4u);
  ASSERT_FALSE(j.at("proxies").empty());
  for (const json& p : j.at("proxies")) {
    EXPECT_EQ(p.at("side"), "none");
    EXPECT_FALSE(p.contains("curve")) << p;
    EXPECT_FALSE(p.contains("foot")) << p;
  }
  // Same scene, same seed: the same bytes.
  EXPECT_EQ(flourish("layout --json " + quote(scene.string())).out, r.out);
}

// A guide drawing is laid out like a scene; its settings come from --scene; a bad guide
// exits 2 with one line and writes nothing.
TEST_F(Cli, GuideDrawingsAndTheirSettings) {
  const std::string guide =
      (fs::path(FLOURISH_TEST_DATA) / "guides" / "inkscape-name.svg").string();
  fs::path settings = write("settings.json", R"({"flourish": 1, "radius": {"min": 2, "max": 10}})");
  fs::path output = dir_ / "layout.json";
  Result r = flourish("layout " + quote(guide) + " --scene " + quote(settings.string()) +
                      " --seed 9 -o " + quote(output.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("on a 200 x 120 canvas with 1 curve"), std::string::npos) << r.out;
  const std::string json = read(output);
  EXPECT_NE(json.find("\"canvas\": {\"width\":200.0,\"height\":120.0}"), std::string::npos) << json;

  fs::path bad = write("bad.svg",
                       "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>\n"
                       "<path id='curve' d='M1 1 L'/></svg>");
  fs::path kept = write("kept.json", "precious");
  r = flourish("layout " + quote(bad.string()) + " -o " + quote(kept.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: " + bad.string() +
                ": line 2:2 <path id=\"curve\">: attribute d, character 6: expected a number\n");
  EXPECT_EQ(read(kept), "precious");
  // --strict turns a skipped element into an error.
  fs::path odd = write("odd.svg",
                       "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>"
                       "<path id='curve' d='M10 10 L90 90'/><foreignObject/></svg>");
  EXPECT_EQ(flourish("layout " + quote(odd.string())).status, 0);
  r = flourish("layout --strict " + quote(odd.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
}

TEST_F(Cli, CheckSaysWhatAFileHolds) {
  const fs::path guides = fs::path(FLOURISH_TEST_DATA) / "guides";
  Result r = flourish("check " + quote((guides / "inkscape-name.svg").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("200 x 120 user units"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 curve ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 no-draw polygons, 1 artwork element (1 text)"), std::string::npos)
      << r.out;
  r = flourish("check " + quote((guides / "no-curve.svg").string()));
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("no curves marked"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("100 x 100 user units, 1 element drawn\n  as a motif: a box of 100 x 100 px"),
      std::string::npos)
      << r.out;
  fs::path scene = write("s.json", kGoodScene);
  r = flourish("check " + quote(scene.string()));
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("a scene, canvas"), std::string::npos) << r.out;
  // What render would refuse on opening the scene, check refuses too: a motif file missing.
  fs::path missing = write("missing.json", R"({"flourish": 1, "curves": [{"points": [[9, 9],
      [90, 90]]}], "motifs": {"list": [{"file": "nope.svg", "min": 1, "max": 50}]}})");
  r = flourish("check " + quote(missing.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/motifs/list/0/file: motif file \"nope.svg\" not found"), std::string::npos)
      << r.err;
  fs::path bad = write("bad.json", kBadScene);
  r = flourish("check " + quote(bad.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1u);
  EXPECT_EQ(flourish("check").status, 2);  // FILE is required
}

// render draws every -o from one layout; a bad output name, layer or motif exits 2 and
// leaves every output as it was.
TEST_F(Cli, RenderWritesEachOutputOrNone) {
  write("bud.svg",
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>"
        "<circle cx='5' cy='5' r='4'/></svg>");
  fs::path scene =
      write("s.json", R"({"flourish": 1, "curves": [{"points": [[50, 700], [700, 100]]}],
    "motifs": {"list": [{"file": "bud.svg", "min": 5, "max": 40}]}})");
  const fs::path png = dir_ / "out.png", pdf = dir_ / "out.pdf", svg = dir_ / "out.svg";
  Result r = flourish("render " + quote(scene.string()) + " -o " + quote(png.string()) + " -o " +
                      quote(pdf.string()) + " -o " + quote(svg.string()) +
                      " --dpi 48 --show proxies,-curve");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read(png).substr(1, 3), "PNG");
  EXPECT_EQ(read(pdf).substr(0, 5), "%PDF-");
  EXPECT_NE(read(svg).find("inkscape:label=\"proxies\""), std::string::npos);
  EXPECT_NE(r.out.find("wrote " + png.string()), std::string::npos);

  fs::path kept = write("kept.png", "precious");
  r = flourish("render " + quote(scene.string()) + " -o " + quote(kept.string()) +
               " --show nothing");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  r = flourish("render " + quote(scene.string()) + " -o " + quote(kept.string()) + " -o " +
               quote((dir_ / "x.bmp").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown output type \".bmp\""), std::string::npos) << r.err;
  fs::path missing =
      write("m.json", R"({"flourish": 1, "curves": [{"points": [[50, 700], [700, 100]]}],
    "motifs": {"list": [{"file": "gone.svg", "min": 5, "max": 40}]}})");
  r = flourish("render " + quote(missing.string()) + " -o " + quote(kept.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_EQ(read(kept), "precious");
  // An output that cannot be written: the others are not written either.
  fs::path first = write("first.png", "old");
  r = flourish("render " + quote(scene.string()) + " -o " + quote(first.string()) + " -o " +
               quote((dir_ / "no-such-folder" / "x.pdf").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(read(first), "old");
  EXPECT_EQ(stray_files({"bud.svg", "s.json", "out.png", "out.pdf", "out.svg", "kept.png", "m.json",
                         "first.png"}),
            0u);
}

// flourish cut and render --cut: one layout, the cut file beside the drawing; a cut file type
// it cannot write is refused before any work, and nothing is written.
TEST_F(Cli, CutWritesACutFileOrNone) {
  write("bud.svg",
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>"
        "<circle cx='5' cy='5' r='4'/></svg>");
  fs::path scene = write("s.json", R"({"flourish": 1, "canvas": {"width": 200, "height": 150,
    "unit": "mm"}, "curves": [{"points": [[20, 130], [180, 20]], "width": 1}],
    "radius": {"min": 3, "max": 12},
    "motifs": {"list": [{"file": "bud.svg", "min": 3, "max": 12}]}, "cut": {"frame": 4}})");
  const fs::path cut = dir_ / "cut.svg", png = dir_ / "out.png", both = dir_ / "both.svg";
  Result r = flourish("cut " + quote(scene.string()) + " -o " + quote(cut.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string file = read(cut);
  EXPECT_NE(file.find("width=\"200mm\" height=\"150mm\" viewBox=\"0 0 200 150\""),
            std::string::npos);
  EXPECT_NE(file.find("inkscape:label=\"CUT\""), std::string::npos);
  EXPECT_NE(r.out.find("cut: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + cut.string()), std::string::npos) << r.out;

  r = flourish("render " + quote(scene.string()) + " -o " + quote(png.string()) + " --cut " +
               quote(both.string()) + " --dpi 24");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read(png).substr(1, 3), "PNG");
  EXPECT_EQ(read(both), file);  // the same layout, the same cut
  const fs::path dxf = dir_ / "cut.dxf";
  r = flourish("cut " + quote(scene.string()) + " -o " + quote(dxf.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read(dxf).find("AC1009"), std::string::npos);

  fs::path kept = write("kept.svg", "precious");
  for (const std::string& args :
       {"cut " + quote(scene.string()) + " -o " + quote((dir_ / "x.cdr").string()),
        "cut " + quote(scene.string()) + " -o " + quote(kept.string()) + " -o " +
            quote((dir_ / "x.eps").string()),
        "render " + quote(scene.string()) + " -o " + quote(kept.string()) + " --cut " +
            quote((dir_ / "x.ai").string())}) {
    SCOPED_TRACE(args);
    r = flourish(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
  }
  fs::path too_wide = write("w.json", R"({"flourish": 1, "canvas": {"width": 200, "height": 150,
    "unit": "mm"}, "curves": [{"points": [[20, 130], [180, 20]]}],
    "motifs": {"list": [{"file": "bud.svg", "min": 3, "max": 12}]}, "cut": {"frame": 80}})");
  r = flourish("render " + quote(too_wide.string()) + " -o " + quote(kept.string()) + " --cut " +
               quote((dir_ / "c.svg").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/cut/frame"), std::string::npos) << r.err;
  EXPECT_EQ(read(kept), "precious");
  EXPECT_EQ(stray_files({"bud.svg", "s.json", "w.json", "cut.svg", "cut.dxf", "out.png", "both.svg",
                         "kept.svg"}),
            0u);
}

}  // namespace

namespace {

// A guide whose curve and artwork each hold a <switch> with a French and a default child.
const char* kSwitchGuide = R"(<svg xmlns="http://www.w3.org/2000/svg"
     xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="400" height="400">
  <g inkscape:groupmode="layer" inkscape:label="curves">
    <switch>
      <path systemLanguage="fr" d="M 20 20 C 150 60 250 340 380 380" stroke="#000" fill="none"/>
      <path d="M 20 380 C 150 340 250 60 380 20" stroke="#000" fill="none"/>
    </switch>
  </g>
  <switch>
    <rect systemLanguage="fr" x="40" y="160" width="60" height="80"/>
    <circle cx="300" cy="200" r="40"/>
  </switch>
</svg>)";

// The same guide under two locales gives the same bytes: the library never reads the
// process's locale; --language chooses the switch's child.
TEST_F(Cli, TheLocaleChangesNothingAndLanguageChoosesTheSwitch) {
  const fs::path guide = write("switch.svg", kSwitchGuide);
  const std::string args = "layout " + quote(guide.string()) + " --json";
  auto run_under = [&](const std::string& env, const std::string& extra) {
    fs::path out = dir_ / "out.txt";
    const fs::path svg = dir_ / "out.svg";
    std::string command = env + " FLOURISH_MOTIFS=" + quote((dir_ / "no-motifs").string()) + " " +
                          quote(FLOURISH_BINARY) + " " + args + extra + " >" + quote(out.string()) +
                          " 2>/dev/null && " + env + " " + quote(FLOURISH_BINARY) + " render " +
                          quote(guide.string()) + extra + " -o " + quote(svg.string());
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return read(out) + "\n---\n" + read(svg);
  };
  const std::string c = run_under("LANG=C LC_ALL=C LANGUAGE=", "");
  const std::string fr = run_under("LANG=fr_FR.UTF-8 LC_ALL=fr_FR.UTF-8 LANGUAGE=fr", "");
  EXPECT_GT(c.size(), 1000u);
  EXPECT_EQ(c, fr);
  // The default curve rises to the right: its first polyline point is bottom left.
  EXPECT_NE(c.find("\"polyline\":[[20.0,380.0]"), std::string::npos) << c.substr(0, 400);
  const std::string french = run_under("LANG=C", " --language fr");
  EXPECT_NE(french.find("\"polyline\":[[20.0,20.0]"), std::string::npos) << french.substr(0, 400);
  EXPECT_NE(french, c);
  // The artwork drawn is the chosen child too: librsvg is told, not left to the locale.
  EXPECT_EQ(run_under("LANG=C LANGUAGE=fr", " --language fr"), french);
}

}  // namespace
