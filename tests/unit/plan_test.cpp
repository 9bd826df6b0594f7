// The engine's plan: everything wrong with an input is found when the plan is made; a plan
// then lays out the same way every time and draws without reading or measuring again.
#include "flourish/plan.hpp"

#include <gtest/gtest.h>

#include "flourish/error.hpp"
#include "temp_dir.hpp"

namespace flourish {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

constexpr const char* kDot =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>"
    "<circle cx='5' cy='5' r='4' fill='#336699'/></svg>";

fs::path scene_with_motif(const TempDir& dir, const std::string& motif_file) {
  return dir.write("scene.json", R"({"flourish": 1,
    "curves": [{"points": [[40, 400], [300, 200], [500, 500], [760, 300]]}],
    "radius": {"min": 4, "max": 30},
    "motifs": {"list": [{"file": ")" +
                                     motif_file + R"(", "min": 4, "max": 30}]}})");
}

TEST(Plan, MeasuresWhenOpenedAndDrawsWithoutMeasuringAgain) {
  TempDir dir;
  dir.write("dot.svg", kDot);
  clear_motif_cache();
  const Plan plan = Plan::open(scene_with_motif(dir, "dot.svg"));
  EXPECT_EQ(motif_cache_stats().measured, 1u);
  ASSERT_EQ(plan.motifs().size(), 1u);
  ASSERT_TRUE(plan.motifs()[0].has_value());
  // The file can go: the plan holds what it read.
  fs::remove(dir.path() / "dot.svg");
  const SceneLayout a = plan.lay_out();
  const SceneLayout b = plan.lay_out();
  ASSERT_GT(a.layout.proxies.size(), 20u);
  EXPECT_EQ(layout_to_json(a.layout, a.input), layout_to_json(b.layout, b.input));
  const Drawing d = plan.drawing(a);
  EXPECT_EQ(render(d, RenderFormat::pdf, {}), render(plan.drawing(b), RenderFormat::pdf, {}));
  EXPECT_EQ(motif_cache_stats().measured, 1u);
  EXPECT_EQ(motif_cache_stats().reused, 0u);
}

TEST(Plan, AMissingOrBrokenMotifIsRefusedWhenThePlanIsMade) {
  TempDir dir;
  try {
    (void)Plan::open(scene_with_motif(dir, "gone.svg"));
    FAIL() << "opened";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/motifs/list/0/file") << e.what();
  }
  dir.write("broken.svg", "<svg xmlns='http://www.w3.org/2000/svg'><circle r='4'");
  EXPECT_THROW((void)Plan::open(scene_with_motif(dir, "broken.svg")), InputError);
}

TEST(Plan, ALayoutIntoReusedMemoryIsTheSame) {
  const Plan plan = Plan::open(std::nullopt);
  Layouter layouter;
  SceneLayout out;
  for (int run = 0; run < 3; ++run) {
    plan.lay_out(layouter, out);
    const SceneLayout fresh = plan.lay_out();
    EXPECT_EQ(layout_to_json(out.layout, out.input), layout_to_json(fresh.layout, fresh.input));
    EXPECT_EQ(out.layout.warnings, fresh.layout.warnings);
  }
}

TEST(Plan, ASceneMadeInCodeIsCheckedLikeAFile) {
  TempDir dir;
  dir.write("dot.svg", kDot);
  Scene s = default_scene();
  s.motifs = std::vector<MotifEntry>{{.file = "dot.svg", .min = 4, .max = 36}};
  const Plan plan = Plan::from_scene(s, "code", dir.path());
  EXPECT_GT(plan.lay_out().layout.proxies.size(), 20u);
  s.seeding.sample_distance = 0;
  try {
    (void)Plan::from_scene(s, "code", dir.path());
    FAIL() << "opened";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "code");
    EXPECT_EQ(e.where(), "/seeding/sample_distance");
  }
}

TEST(Plan, WithoutMeasuringMotifsItStillDraws) {
  TempDir dir;
  dir.write("dot.svg", kDot);
  clear_motif_cache();
  const Plan plan = Plan::open(scene_with_motif(dir, "dot.svg"), {.measure_motifs = false});
  EXPECT_TRUE(plan.motifs().empty());
  EXPECT_EQ(motif_cache_stats().measured, 0u);
  const SceneLayout r = plan.lay_out();
  const Drawing d = plan.drawing(r);
  ASSERT_TRUE(d.motifs.at(0).has_value());
  EXPECT_EQ(motif_cache_stats().measured, 1u);
}

}  // namespace
}  // namespace flourish
