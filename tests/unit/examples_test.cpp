// Every example a person is pointed to (scenes, and guide drawings with their settings) must
// lay out, and keep its promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "flourish/plan.hpp"
#include "flourish/project.hpp"

namespace flourish {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(FLOURISH_SOURCE_DIR) / "examples";

SceneLayout example(const std::string& name) { return lay_out_scene_file(kExamples / name); }

// A guide NAME.svg with its settings NAME.settings.json, as examples/README.md runs it.
SceneLayout guide(const std::string& name) {
  OpenOptions o;
  o.settings = kExamples / (name + ".settings.json");
  return lay_out_input(kExamples / (name + ".svg"), o);
}

bool is_settings(const std::filesystem::path& p) {
  return p.filename().string().ends_with(".settings.json");
}

TEST(Examples, EveryExampleLaysOut) {
  int scenes = 0, guides = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    const std::filesystem::path& p = entry.path();
    SCOPED_TRACE(p.filename().string());
    if (p.extension() == ".json" && !is_settings(p)) {
      EXPECT_GT(lay_out_scene_file(p).layout.proxies.size(), 20u);
      ++scenes;
    } else if (p.extension() == ".svg") {
      EXPECT_GT(guide(p.stem().string()).layout.proxies.size(), 20u);
      ++guides;
    }
  }
  EXPECT_GE(scenes, 3);
  EXPECT_GE(guides, 2);
}

// An element that stands touches its curve: its anchor within half a pixel (at 96 dpi) of
// the curve's stroke, in every example (no stem floats off the line).
TEST(Examples, StandingElementsTouchTheirCurve) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    const std::filesystem::path& p = entry.path();
    OpenOptions o;
    if (p.extension() == ".svg") {
      o.settings = kExamples / (p.stem().string() + ".settings.json");
    } else if (p.extension() != ".json" || is_settings(p)) {
      continue;
    }
    SCOPED_TRACE(p.filename().string());
    const Plan plan = Plan::open(p, o);
    const SceneLayout r = plan.lay_out();
    const Drawing d = plan.drawing(r);
    const double half_px = 0.5 * d.width / (d.width_pt * 96.0 / 72.0);
    int loose = 0, standing = 0;
    for (const Proxy& proxy : r.layout.proxies) {
      if (proxy.curve < 0 || !proxy.motif || !d.motifs[*proxy.motif]) continue;
      const Motif& m = *d.motifs[*proxy.motif];
      if (!element_fit(d, proxy).standing) continue;
      const std::optional<svg::Affine> t = element_transform(d, proxy);
      if (!t) continue;
      ++standing;
      const Vec2 at = t->apply(m.anchor);
      const auto c = static_cast<std::size_t>(proxy.curve);
      // The curve as drawn: itself and its images under the layout's symmetry (an image
      // stands on the curve's image).
      std::vector<Isometry> maps{Isometry{}};
      maps.insert(maps.end(), r.layout.symmetry.begin(), r.layout.symmetry.end());
      double best = std::numeric_limits<double>::infinity();
      for (const Isometry& g : maps) {
        std::vector<Vec2> line = r.layout.sampled[c].polyline;
        for (Vec2& v : line) v = g(v);
        for (std::size_t k = 0; k + 1 < line.size(); ++k) {
          const Vec2 a = line[k], b = line[k + 1], ab = b - a;
          const double len2 = ab.x * ab.x + ab.y * ab.y;
          const double u =
              len2 > 0 ? std::clamp(((at.x - a.x) * ab.x + (at.y - a.y) * ab.y) / len2, 0.0, 1.0)
                       : 0.0;
          best = std::min(best, std::hypot(at.x - (a.x + u * ab.x), at.y - (a.y + u * ab.y)));
        }
      }
      const double off = best - r.input.curves[c].half_width;
      if (off > half_px) {
        ++loose;
        ADD_FAILURE() << "element at (" << proxy.center.x << ", " << proxy.center.y << ") r "
                      << proxy.radius << " stands " << off << " from its curve";
        if (loose > 5) break;
      }
    }
    checked += standing;
  }
  EXPECT_GT(checked, 100);
}

// The chapter divider seeds both sides at every sample: the two sides hold the same motifs
// in the same numbers and sizes (alternating groups lock each side into its own rhythm).
TEST(Examples, ChapterDividerSidesLookAlike) {
  const Plan plan = Plan::open(kExamples / "chapter-divider.json");
  const SceneLayout r = plan.lay_out();
  std::map<std::size_t, int> left, right;
  double left_sum = 0.0, right_sum = 0.0;
  int n_left = 0, n_right = 0;
  for (const Proxy& p : r.layout.proxies) {
    ASSERT_TRUE(p.motif);
    if (p.side == Side::left) {
      ++left[*p.motif], left_sum += p.radius, ++n_left;
    } else {
      ++right[*p.motif], right_sum += p.radius, ++n_right;
    }
  }
  ASSERT_GT(n_left, 50);
  EXPECT_EQ(n_left, n_right);
  EXPECT_EQ(left, right);
  EXPECT_NEAR(left_sum, right_sum, 1e-9 * left_sum);
  EXPECT_GE(left.size(), 2u);  // a rhythm of more than one motif
}

// A checkout on macOS or Windows (case-insensitive file systems) holds every file: no two
// tracked paths are the same but for case (docs/SCENE.md and docs/scene.md once were).
TEST(Repository, NoTwoTrackedPathsDifferOnlyByCase) {
  const std::string command =
      "git -C '" + std::string(FLOURISH_SOURCE_DIR) + "' ls-files 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::map<std::string, std::string> seen;  // lower case -> as tracked
  std::size_t files = 0;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::string path(line);
    if (!path.empty() && path.back() == '\n') path.pop_back();
    std::string lower = path;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    // Each folder on the way too: "Docs/a" and "docs/b" collide as folders.
    for (std::size_t at = 0; (at = lower.find('/', at + 1)) != std::string::npos;) {
      const auto [it, fresh] = seen.emplace(lower.substr(0, at) + "/", path.substr(0, at) + "/");
      EXPECT_TRUE(fresh || it->second == path.substr(0, at) + "/")
          << it->second << " and " << path.substr(0, at) << "/";
    }
    const auto [it, fresh] = seen.emplace(lower, path);
    EXPECT_TRUE(fresh) << it->second << " and " << path;
    ++files;
  }
  if (pclose(pipe) != 0 || files == 0) GTEST_SKIP() << "not a git checkout";
  EXPECT_GT(files, 100u);
}

// The garland names its own motifs: every proxy gets one, and it renders.
TEST(Examples, GarlandRendersItsMotifs) {
  const std::filesystem::path scene = kExamples / "garland.json";
  const Project p = open_input(scene, {});
  const SceneLayout r = lay_out_project(p, {});
  for (const Proxy& q : r.layout.proxies) EXPECT_TRUE(q.motif.has_value());
  const Drawing d = drawing_for(p, r);
  ASSERT_EQ(d.motifs.size(), 3u);
  for (const auto& m : d.motifs) ASSERT_TRUE(m.has_value());
  const std::string png = render(d, RenderFormat::png, {.dpi = 48});
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

// Figure 7.1 D: the name is artwork, so no proxy covers its letters; groups of five left
// to one right.
TEST(Examples, ZoeGrowsAroundTheName) {
  const SceneLayout r = guide("zoe");
  ASSERT_TRUE(r.input.raster.has_value());
  const CoverageMask& m = *r.input.raster;
  for (const Proxy& p : r.layout.proxies) {
    const int i = static_cast<int>(p.center.x / m.cell), j = static_cast<int>(p.center.y / m.cell);
    EXPECT_EQ(m.coverage[static_cast<std::size_t>(j * m.width + i)], 0);
  }
  std::size_t left = 0;
  for (const Proxy& p : r.layout.proxies) left += p.side == Side::left ? 1 : 0;
  EXPECT_GT(left, 2 * (r.layout.proxies.size() - left));
}

// Figure 7.1 I: a hidden curve (drawn without a stroke) is no obstacle, and only one side
// is seeded.
TEST(Examples, PamFollowsAHiddenCurveOnOneSide) {
  const SceneLayout r = guide("pam");
  ASSERT_EQ(r.input.curves.size(), 1u);
  EXPECT_FALSE(r.input.curves[0].obstacle);
  ASSERT_GT(r.layout.proxies.size(), 40u);  // a flurry, not an empty page
  for (const Proxy& p : r.layout.proxies) EXPECT_EQ(p.side, Side::right);
}

TEST(Examples, SpiralIsLeftOnly) {
  const SceneLayout r = example("spiral-left.json");
  ASSERT_GT(r.layout.proxies.size(), 50u);
  for (const Proxy& p : r.layout.proxies) EXPECT_EQ(p.side, Side::left);
}

// The layout JSON of every example, committed in tests/golden/layouts/, is what this process
// computes, byte for byte: a drift of platform, compiler flags or locale fails here.
// FLOURISH_UPDATE_GOLDENS=1 writes them anew, for review in git diff.
TEST(Examples, LayoutJsonOfEveryExampleIsTheCommittedOne) {
  const std::filesystem::path stored = std::filesystem::path(FLOURISH_GOLDEN_DIR) / "layouts";
  const char* update = std::getenv("FLOURISH_UPDATE_GOLDENS");
  const bool rewrite = update != nullptr && std::string(update) == "1";
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    const std::filesystem::path& p = entry.path();
    std::optional<SceneLayout> r;
    if (p.extension() == ".json" && !is_settings(p)) r = lay_out_scene_file(p);
    if (p.extension() == ".svg") r = guide(p.stem().string());
    if (!r) continue;
    SCOPED_TRACE(p.filename().string());
    const std::string json = layout_to_json(r->layout, r->input);
    const std::filesystem::path file = stored / (p.stem().string() + ".json");
    if (rewrite) {
      std::filesystem::create_directories(stored);
      std::ofstream(file, std::ios::binary) << json;
    }
    std::ifstream in(file, std::ios::binary);
    ASSERT_TRUE(in) << "no stored layout " << file << " (FLOURISH_UPDATE_GOLDENS=1 writes it)";
    std::stringstream committed;
    committed << in.rdbuf();
    EXPECT_TRUE(committed.str() == json)
        << file << " differs from this layout (" << committed.str().size() << " against "
        << json.size() << " bytes); FLOURISH_UPDATE_GOLDENS=1 rewrites it if the change is meant";
    ++compared;
  }
  EXPECT_GE(compared, 14);
}

TEST(Examples, BorderIsBalancedByArea) {
  const SceneLayout r = example("balanced-border.json");
  EXPECT_EQ(r.layout.totals.by, Balance::area);
  EXPECT_TRUE(r.layout.totals.balanced);
  EXPECT_NEAR(r.layout.totals.left, r.layout.totals.right, 1e-9 * r.layout.totals.left);
}

TEST(Examples, FillPlacesLargestFirst) {
  const SceneLayout r = example("scattered-fill.json");
  ASSERT_GT(r.layout.proxies.size(), 100u);
  EXPECT_NEAR(r.layout.proxies.front().radius, 60.0, 1e-9);
  EXPECT_LT(r.layout.proxies.back().radius, 5.0);
}

}  // namespace
}  // namespace flourish
