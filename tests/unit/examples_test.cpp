// Every example scene a person is pointed to must lay out, and keep its promise.
#include <gtest/gtest.h>

#include <filesystem>

#include "flourish/scene.hpp"

namespace flourish {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(FLOURISH_SOURCE_DIR) / "examples";

SceneLayout example(const std::string& name) { return lay_out_scene_file(kExamples / name); }

TEST(Examples, EveryExampleSceneLaysOut) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const SceneLayout result = lay_out_scene_file(entry.path());
    EXPECT_GT(result.layout.proxies.size(), 20u);
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(Examples, SpiralIsLeftOnly) {
  const SceneLayout r = example("spiral-left.json");
  for (const Proxy& p : r.layout.proxies) EXPECT_EQ(p.side, Side::left);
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
