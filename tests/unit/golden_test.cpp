// Golden images: each case under tests/golden/<case>/ names an input (an example, or a scene
// of its own) in case.json and holds the PNG it must render to, expected.png. Images are
// compared un-premultiplied, per channel within a tolerance, allowing a small fraction of
// pixels to differ (antialiasing); a failure writes actual, expected and diff PNGs under
// the build folder. FLOURISH_UPDATE_GOLDENS=1 rewrites the references, for review in git.
#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "flourish/project.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;
const fs::path kGolden = FLOURISH_GOLDEN_DIR;
const fs::path kSource = FLOURISH_SOURCE_DIR;
const fs::path kFailures = FLOURISH_GOLDEN_OUT;

// The comparison's tolerances, the same for every case.
constexpr int kChannelTolerance = 16;          // of 255, per channel
constexpr double kDifferingFraction = 0.0005;  // of all pixels: less than one small element

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // un-premultiplied, row by row
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* in = static_cast<std::istringstream*>(closure);
  in->read(reinterpret_cast<char*>(data), length);
  return in->gcount() == static_cast<std::streamsize>(length) ? CAIRO_STATUS_SUCCESS
                                                              : CAIRO_STATUS_READ_ERROR;
}

cairo_status_t write_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

Image decode(const std::string& png) {
  std::istringstream in(png);
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_bytes, &in);
  Image image;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_t* argb = cairo_image_surface_create(
        CAIRO_FORMAT_ARGB32, cairo_image_surface_get_width(s), cairo_image_surface_get_height(s));
    cairo_t* cr = cairo_create(argb);
    cairo_set_source_surface(cr, s, 0, 0);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_flush(argb);
    image.width = cairo_image_surface_get_width(argb);
    image.height = cairo_image_surface_get_height(argb);
    const int stride = cairo_image_surface_get_stride(argb);
    const unsigned char* data = cairo_image_surface_get_data(argb);
    for (int y = 0; y < image.height; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
      for (int x = 0; x < image.width; ++x) {
        const std::uint32_t p = row[x];
        const int a = static_cast<int>(p >> 24);
        auto un = [&](int c) { return a == 0 ? 0 : std::min(255, (c * 255 + a / 2) / a); };
        image.rgba.push_back(static_cast<std::uint8_t>(un((p >> 16) & 255)));
        image.rgba.push_back(static_cast<std::uint8_t>(un((p >> 8) & 255)));
        image.rgba.push_back(static_cast<std::uint8_t>(un(p & 255)));
        image.rgba.push_back(static_cast<std::uint8_t>(a));
      }
    }
    cairo_surface_destroy(argb);
  }
  cairo_surface_destroy(s);
  return image;
}

std::string encode(const Image& image) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  const int stride = cairo_image_surface_get_stride(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + y * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
      const unsigned a = p[3];
      auto pre = [&](unsigned c) { return (c * a + 127) / 255; };
      row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
    }
  }
  cairo_surface_mark_dirty(s);
  std::string out;
  cairo_surface_write_to_png_stream(s, write_bytes, &out);
  cairo_surface_destroy(s);
  return out;
}

struct Comparison {
  bool same = false;
  std::string why;
  Image diff;  // red where pixels differ beyond the tolerance
};

Comparison compare(const Image& actual, const Image& expected) {
  Comparison c;
  if (actual.width != expected.width || actual.height != expected.height) {
    c.why = "size " + std::to_string(actual.width) + " x " + std::to_string(actual.height) +
            ", expected " + std::to_string(expected.width) + " x " +
            std::to_string(expected.height);
    return c;
  }
  c.diff = expected;
  std::size_t differing = 0;
  const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int k = 0; k < 4; ++k) {
      worst =
          std::max(worst, std::abs(int(actual.rgba[i * 4 + k]) - int(expected.rgba[i * 4 + k])));
    }
    std::uint8_t* d = &c.diff.rgba[i * 4];
    if (worst > kChannelTolerance) {
      ++differing;
      d[0] = 255, d[1] = 0, d[2] = 0, d[3] = 255;
    } else {
      d[0] = d[1] = d[2] = static_cast<std::uint8_t>(200 + d[0] / 5), d[3] = 255;
    }
  }
  const double fraction = static_cast<double>(differing) / static_cast<double>(pixels);
  c.same = fraction <= kDifferingFraction;
  c.why = std::to_string(differing) + " of " + std::to_string(pixels) +
          " pixels differ by more than " + std::to_string(kChannelTolerance) + " (at most " +
          std::to_string(kDifferingFraction * 100.0) + "% may)";
  return c;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

// The PNG a case renders to: its input (a scene or a guide with settings), laid out and drawn
// as `flourish render` does, at the case's dpi.
std::string render_case(const fs::path& dir) {
  const nlohmann::json c = nlohmann::json::parse(read(dir / "case.json"));
  OpenOptions options;
  if (c.contains("settings")) options.settings = kSource / c["settings"].get<std::string>();
  if (c.contains("style")) options.style = c["style"].get<std::string>();
  const Project project = open_input(kSource / c["input"].get<std::string>(), options);
  const SceneLayout result = lay_out_project(project, options);
  return render(drawing_for(project, result), RenderFormat::png, {.dpi = c.value("dpi", 48.0)});
}

std::vector<std::string> cases() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kGolden)) {
    if (fs::exists(e.path() / "case.json")) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class Golden : public testing::TestWithParam<std::string> {};

TEST_P(Golden, RendersAsItsReference) {
  const fs::path dir = kGolden / GetParam();
  const std::string actual = render_case(dir);
  const char* update = std::getenv("FLOURISH_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    write(dir / "expected.png", actual);
    GTEST_SKIP() << "reference rewritten: " << (dir / "expected.png").string();
  }
  ASSERT_TRUE(fs::exists(dir / "expected.png"))
      << "no reference; run with FLOURISH_UPDATE_GOLDENS=1 to make one";
  const Comparison c = compare(decode(actual), decode(read(dir / "expected.png")));
  if (!c.same) {
    const fs::path out = kFailures / GetParam();
    write(out / "actual.png", actual);
    write(out / "expected.png", read(dir / "expected.png"));
    if (c.diff.width > 0) write(out / "diff.png", encode(c.diff));
    ADD_FAILURE() << GetParam() << ": " << c.why << "; see " << out.string();
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// What a person checks by eye, in pixels: a mirrored ornament reads the same in a mirror,
// and a tile's opposite edges continue each other as its inner columns do.
Image rendered(const std::string& input, double dpi) {
  OpenOptions options;
  const Project project = open_input(kSource / input, options);
  const SceneLayout result = lay_out_project(project, options);
  return decode(render(drawing_for(project, result), RenderFormat::png, {.dpi = dpi}));
}

int channel_gap(const Image& im, int x0, int y0, int x1, int y1) {
  const std::uint8_t* a = &im.rgba[(static_cast<std::size_t>(y0) * im.width + x0) * 4];
  const std::uint8_t* b = &im.rgba[(static_cast<std::size_t>(y1) * im.width + x1) * 4];
  int worst = 0;
  for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(int(a[k]) - int(b[k])));
  return worst;
}

TEST(GoldenSymmetry, AMirroredHeadpieceReadsTheSameInAMirror) {
  const Image im = rendered("examples/mirrored-headpiece.json", 96);
  ASSERT_GT(im.width, 100);
  std::size_t differing = 0, pixels = 0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width / 2; ++x) {
      // The centrepiece, a rose on the axis, is drawn once as it is: not compared.
      if (std::abs(x - im.width / 2) < 60 && y < 300) continue;
      ++pixels;
      if (channel_gap(im, x, y, im.width - 1 - x, y) > kChannelTolerance) ++differing;
    }
  }
  EXPECT_LT(static_cast<double>(differing) / static_cast<double>(pixels), 0.002)
      << differing << " of " << pixels << " pixels differ from their mirror image";
}

// The image turned on its diagonal: its rows as columns.
Image transposed(const Image& im) {
  Image t;
  t.width = im.height;
  t.height = im.width;
  t.rgba.resize(im.rgba.size());
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      std::memcpy(&t.rgba[(static_cast<std::size_t>(x) * t.width + y) * 4],
                  &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4], 4);
    }
  }
  return t;
}

// Across the seam from the last column to the first the picture changes no more than between
// neighbouring columns inside it, and the strips either side of it hold as much ink as the
// tile does on the whole (a layout that keeps off its edges leaves an empty band there when
// tiled). With `rows_too`, the same from the last row to the first.
void expect_seamless_png(const Image& im, bool rows_too) {
  std::map<std::uint32_t, std::size_t> counts;
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) {
    std::uint32_t v;
    std::memcpy(&v, &im.rgba[i], 4);
    ++counts[v];
  }
  const std::uint32_t page =
      std::max_element(counts.begin(), counts.end(), [](const auto& a, const auto& b) {
        return a.second < b.second;
      })->first;
  auto ink = [&](int x, int y) {
    std::uint32_t v;
    std::memcpy(&v, &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4], 4);
    return v != page;
  };
  double all = 0.0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) all += ink(x, y);
  }
  all /= static_cast<double>(im.width) * im.height;
  const int strip = 24;
  double seam = 0.0;
  for (int y = 0; y < im.height; ++y) {
    for (int k = 0; k < strip; ++k) seam += ink(k, y) + ink(im.width - 1 - k, y);
  }
  seam /= 2.0 * strip * im.height;
  EXPECT_GT(seam, 0.6 * all) << "the strips along two opposite edges are nearly empty";
  auto mean_gap = [&](int x0, int x1) {  // columns
    double sum = 0.0;
    for (int y = 0; y < im.height; ++y) sum += channel_gap(im, x0, y, x1, y);
    return sum / im.height;
  };
  double inner = 0.0;
  for (int x = 1; x < im.width; ++x) inner += mean_gap(x - 1, x);
  inner /= im.width - 1;
  EXPECT_LT(mean_gap(im.width - 1, 0), 2.0 * inner + 1.0) << "a seam along the tile's edge";
  if (rows_too) expect_seamless_png(transposed(im), false);
}

TEST(GoldenSymmetry, BandsAndTilesHaveNoSeamInPixels) {
  expect_seamless_png(rendered("examples/seamless-band.json", 96), false);
  expect_seamless_png(rendered("examples/wallpaper-tile.json", 96), true);
}

TEST(GoldenComparison, NoticesACorruptedReference) {
  const std::vector<std::string> names = cases();
  ASSERT_FALSE(names.empty());
  const Image reference = decode(read(kGolden / names.front() / "expected.png"));
  ASSERT_GT(reference.width, 40);
  EXPECT_TRUE(compare(reference, reference).same);
  // A small blot, 1% of the picture, in the middle: more than antialiasing ever changes.
  Image corrupted = reference;
  const int side = std::max(4, static_cast<int>(0.1 * std::min(reference.width, reference.height)));
  for (int y = reference.height / 2; y < reference.height / 2 + side; ++y) {
    for (int x = reference.width / 2; x < reference.width / 2 + side; ++x) {
      std::uint8_t* p = &corrupted.rgba[(static_cast<std::size_t>(y) * reference.width + x) * 4];
      p[0] = static_cast<std::uint8_t>(255 - p[0]);
      p[1] = static_cast<std::uint8_t>(p[1] ^ 0x80);
      p[3] = 255;
    }
  }
  const Comparison c = compare(corrupted, reference);
  EXPECT_FALSE(c.same) << c.why;
  // A change within the tolerance (a channel off by a little everywhere) is not a failure.
  Image nudged = reference;
  for (std::size_t i = 0; i < nudged.rgba.size(); i += 4) {
    nudged.rgba[i] = static_cast<std::uint8_t>(std::min(255, nudged.rgba[i] + 3));
  }
  EXPECT_TRUE(compare(nudged, reference).same);
  // Nor does the encoding round trip change a picture.
  EXPECT_TRUE(compare(decode(encode(reference)), reference).same);
  // A different size always is.
  Image smaller = reference;
  smaller.height -= 1;
  smaller.rgba.resize(static_cast<std::size_t>(smaller.width) * smaller.height * 4);
  EXPECT_FALSE(compare(smaller, reference).same);
}

}  // namespace
}  // namespace flourish
