// Compressed SVG (.svgz, Inkscape's "Compressed SVG") is read wherever an SVG is: guides,
// motifs, imports and `flourish check`, giving what the plain file gives; corrupt, truncated
// and bomb-sized gzip data is refused with a clear message.
#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <sstream>
#include <string>

#include "flourish/error.hpp"
#include "flourish/guide.hpp"
#include "flourish/motif.hpp"
#include "flourish/project.hpp"
#include "flourish/svg.hpp"
#include "temp_dir.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const fs::path kData = FLOURISH_TEST_DATA;
const fs::path kExamples = fs::path(FLOURISH_SOURCE_DIR) / "examples";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Gzip of `repeat` copies of `text`, streamed, as gzip(1) writes it.
std::string gzip(const std::string& text, std::size_t repeat = 1, int level = 9) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, level, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out;
  char buffer[1 << 16];
  for (std::size_t i = 0; i < repeat; ++i) {
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
    z.avail_in = static_cast<uInt>(text.size());
    const int flush = i + 1 == repeat ? Z_FINISH : Z_NO_FLUSH;
    int status;
    do {
      z.next_out = reinterpret_cast<Bytef*>(buffer);
      z.avail_out = sizeof buffer;
      status = deflate(&z, flush);
      out.append(buffer, sizeof buffer - z.avail_out);
    } while (z.avail_out == 0 || (flush == Z_FINISH && status != Z_STREAM_END));
  }
  deflateEnd(&z);
  return out;
}

TEST(Svgz, AGuideReadsAsItsPlainFile) {
  TempDir dir;
  const fs::path plain = kExamples / "zoe.svg";
  const fs::path packed = dir.write("zoe.svgz", gzip(slurp(plain)));
  ASSERT_EQ(static_cast<unsigned char>(slurp(packed)[0]), 0x1f);
  const OpenOptions options{.settings = kExamples / "zoe.settings.json"};
  const SceneLayout a = lay_out_input(plain, options);
  const SceneLayout b = lay_out_input(packed, options);
  ASSERT_GT(a.layout.proxies.size(), 20u);
  EXPECT_EQ(layout_to_json(a.layout, a.input), layout_to_json(b.layout, b.input));
  // Told by its bytes as well as by its name.
  const fs::path unnamed = dir.write("zoe.drawing", gzip(slurp(plain)));
  EXPECT_EQ(open_input(unnamed, {}).kind, InputKind::guide);
  // And `flourish check` describes it.
  EXPECT_NE(describe_input(packed, {}).find("an SVG drawing"), std::string::npos);
}

TEST(Svgz, AMotifMeasuresAsItsPlainFile) {
  TempDir dir;
  const fs::path plain = fs::path(FLOURISH_SOURCE_DIR) / "motifs/floral/rose.svg";
  const fs::path packed = dir.write("rose.svgz", gzip(slurp(plain)));
  const Motif a = load_motif(plain, {.anchor = Vec2{0.5, 1.0}});
  const Motif b = load_motif(packed, {.anchor = Vec2{0.5, 1.0}});
  EXPECT_GT(a.radius, 0.0);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.stand, b.stand);
  EXPECT_EQ(a.coverage, b.coverage);
  EXPECT_EQ(a.svg, b.svg);  // librsvg draws the decompressed document
  // A scene may name it, and it draws.
  const fs::path scene = dir.write("scene.json", R"({"flourish": 1,
    "curves": [{"points": [[40, 400], [300, 200], [760, 300]]}],
    "motifs": {"list": [{"file": "rose.svgz", "min": 5, "max": 40}]}})");
  const Project p = open_input(scene, {});
  const SceneLayout l = lay_out_project(p, {});
  const Drawing d = drawing_for(p, l);
  ASSERT_TRUE(d.motifs.at(0).has_value());
  EXPECT_FALSE(render(d, RenderFormat::png, {}).empty());
}

TEST(Svgz, AnImportReadsAsItsPlainFile) {
  TempDir dir;
  const std::string logo =
      "<svg xmlns='http://www.w3.org/2000/svg' width='200' height='120'>"
      "<rect x='20' y='20' width='160' height='80'/></svg>";
  dir.write("logo.svg", logo);
  dir.write("logo.svgz", gzip(logo));
  auto scene = [&](const std::string& file) {
    return dir.write(file + ".json", R"({"flourish": 1,
      "curves": [{"points": [[40, 400], [300, 200], [760, 300]]}],
      "imports": [{"file": ")" + file + R"(", "at": [250, 250]}]})");
  };
  const SceneLayout a = lay_out_input(scene("logo.svg"), {});
  const SceneLayout b = lay_out_input(scene("logo.svgz"), {});
  ASSERT_TRUE(b.input.raster.has_value());
  EXPECT_EQ(a.input.raster->coverage, b.input.raster->coverage);
  EXPECT_EQ(layout_to_json(a.layout, a.input), layout_to_json(b.layout, b.input));
}

TEST(Svgz, AGzipBombIsRefused) {
  TempDir dir;
  // 80 MB of spaces, compressed (quickly) to well under a megabyte.
  const std::string bomb = gzip(std::string(1 << 20, ' '), 80, 1);
  ASSERT_LT(bomb.size(), 1000000u);
  const fs::path file = dir.write("bomb.svgz", bomb);
  try {
    (void)svg::load_svg(file);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(e.reason().find("inflates to more than 64 MB"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)open_input(file, {}), InputError);
  EXPECT_THROW((void)load_motif(file), InputError);
}

// Data compressed twice is refused, not inflated layer after layer.
TEST(Svgz, CompressedTwiceIsRefused) {
  TempDir dir;
  const fs::path twice = dir.write("twice.svgz", gzip(gzip(slurp(kData / "guides/curve-ids.svg"))));
  try {
    (void)svg::load_svg(twice);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("compressed twice"), std::string::npos) << e.what();
  }
}

// gzip -d reads concatenated members as one file (cat a.gz b.gz), and so does flourish.
TEST(Svgz, ConcatenatedMembersAreOneFile) {
  TempDir dir;
  const std::string plain = slurp(kData / "guides/curve-ids.svg");
  const std::size_t half = plain.size() / 2;
  const fs::path joined =
      dir.write("joined.svgz", gzip(plain.substr(0, half)) + gzip(plain.substr(half)));
  EXPECT_EQ(svg::read_svg_text(joined), plain);
  EXPECT_EQ(svg::svg_text(gzip(plain) + std::string(16, '\0'), "padded"), plain);
}

TEST(Svgz, CorruptAndTruncatedDataAreRefused) {
  TempDir dir;
  const std::string good = gzip(slurp(kData / "guides/curve-ids.svg"));
  const fs::path truncated = dir.write("cut.svgz", good.substr(0, good.size() / 2));
  try {
    (void)svg::load_guide(truncated);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("truncated"), std::string::npos) << e.what();
  }
  std::string corrupt = good;
  for (std::size_t i = 20; i < corrupt.size() && i < 60; ++i) corrupt[i] = '\x55';
  const fs::path bad = dir.write("bad.svgz", corrupt);
  try {
    (void)svg::load_guide(bad);
    FAIL() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("cannot decompress"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flourish
