// flourish against the thesis's pixel-buffer algorithm (tests/reference/), side by side in one
// run, plus flourish's dense fill and the occupancy grid's query cost.
//
//   along_curve/*  a 50-point curve wandering across a 2048 x 2048 canvas, radius 2 to 40,
//                  groups 1:1, sample distance 1 and 10: flourish::layout against
//                  reference::layout (both include sampling and loading their grid/buffer);
//                  flourish's sampling alone and its grid and seeding alone, to show the split
//   scatter/*      10,000 seeds on the same scene: flourish's scatter and blue noise, and the
//                  reference's scatter
//   fill/*         flourish's dense fill asked for 1k, 10k and 100k proxies on the same canvas
//                  and curve, radius 2 to 3 and (a lattice four times as fine) 1 to 3; the
//                  counter `proxies` says how many it placed
//   clearance/*    one OccupancyGrid::clearance(p, 40) query among 10 to 1M circles on a
//                  20000 x 20000 canvas (20-unit buckets), building the grid excluded
//
// When the output goes to the console, a table of speedups (reference time / flourish time)
// follows the results.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "flourish/layout.hpp"
#include "flourish/occupancy.hpp"
#include "splitmix.hpp"
#include "thesis_reference.hpp"

namespace {

using flourish::Vec2;

using BenchRandom = flourish::testing::SplitMix;

constexpr double kCanvas = 2048.0;

// A smooth random walk of `count` control points: steps of 150 to 300 units whose heading
// turns by at most 0.8 radians, turned back toward the middle near the edges.
std::vector<Vec2> wandering_curve(int count, std::uint64_t seed) {
  BenchRandom rng(seed);
  const double margin = 120.0;
  std::vector<Vec2> points{{kCanvas * 0.2, kCanvas * 0.5}};
  double heading = rng.uniform(-0.5, 0.5);
  while (static_cast<int>(points.size()) < count) {
    const double step = rng.uniform(150.0, 300.0);
    heading += rng.uniform(-0.8, 0.8);
    Vec2 next = points.back() + step * Vec2{std::cos(heading), std::sin(heading)};
    if (next.x < margin || next.y < margin || next.x > kCanvas - margin ||
        next.y > kCanvas - margin) {
      const Vec2 to_middle = Vec2{kCanvas / 2, kCanvas / 2} - points.back();
      heading = std::atan2(to_middle.y, to_middle.x) + rng.uniform(-0.6, 0.6);
      next = points.back() + step * Vec2{std::cos(heading), std::sin(heading)};
    }
    points.push_back(next);
  }
  return points;
}

flourish::LayoutInput scene(flourish::SeedingMode mode) {
  flourish::LayoutInput in;
  in.width = in.height = kCanvas;
  flourish::LayoutCurve curve;
  curve.shape.points = wandering_curve(50, 2007);
  curve.half_width = 1.5;
  in.curves.push_back(curve);
  in.seeding.mode = mode;
  in.seeding.group_sizes = {1, 1};
  in.seeding.hug_curve = true;
  in.min_radius = 2.0;
  in.max_radius = 40.0;
  in.seed = 7;
  return in;
}

void set_counters(benchmark::State& state, std::size_t proxies) {
  state.counters["proxies"] = static_cast<double>(proxies);
}

// Times a whole layout of `in` by flourish, or by the reference.
void time_flourish(benchmark::State& state, const flourish::LayoutInput& in) {
  std::size_t n = 0;
  for (auto _ : state) {
    n = flourish::layout(in).proxies.size();
    benchmark::DoNotOptimize(n);
  }
  set_counters(state, n);
}

void time_reference(benchmark::State& state, const flourish::LayoutInput& in) {
  std::size_t n = 0;
  for (auto _ : state) {
    n = flourish::reference::layout(in).size();
    benchmark::DoNotOptimize(n);
  }
  set_counters(state, n);
}

void along_curve_flourish(benchmark::State& state, double sample_distance) {
  flourish::LayoutInput in = scene(flourish::SeedingMode::curve);
  in.seeding.sample_distance = sample_distance;
  time_flourish(state, in);
}

// The same layout run again and again by one flourish::Layouter, as an editor laying out on
// every change does: its memory is kept between runs, so the fresh pages a one-shot layout
// touches (expensive on some virtual machines) are not paid again.
void along_curve_layouter(benchmark::State& state, double sample_distance) {
  flourish::LayoutInput in = scene(flourish::SeedingMode::curve);
  in.seeding.sample_distance = sample_distance;
  flourish::Layouter layouter;
  std::size_t n = 0;
  for (auto _ : state) {
    n = layouter.run(in).proxies.size();
    benchmark::DoNotOptimize(n);
  }
  set_counters(state, n);
}

// The two halves of flourish's along-curve layout: sampling the curve (samples, feet and the
// obstacle polyline), and building the grid and seeding.
void along_curve_sampling(benchmark::State& state, double sample_distance) {
  flourish::LayoutInput in = scene(flourish::SeedingMode::curve);
  in.seeding.sample_distance = sample_distance;
  std::size_t n = 0;
  for (auto _ : state) {
    const std::vector<flourish::SampledCurve> sampled = flourish::sample_curves(in);
    n = sampled[0].size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["samples"] = static_cast<double>(n);
}

void along_curve_seeding(benchmark::State& state, double sample_distance) {
  flourish::LayoutInput in = scene(flourish::SeedingMode::curve);
  in.seeding.sample_distance = sample_distance;
  const std::vector<flourish::SampledCurve> sampled = flourish::sample_curves(in);
  std::size_t n = 0;
  for (auto _ : state) {
    flourish::OccupancyGrid grid = flourish::make_grid(in, sampled);
    n = flourish::seed_along_curves(in, sampled, grid).size();
    benchmark::DoNotOptimize(n);
  }
  set_counters(state, n);
}

void along_curve_reference(benchmark::State& state, double sample_distance) {
  flourish::LayoutInput in = scene(flourish::SeedingMode::curve);
  in.seeding.sample_distance = sample_distance;
  time_reference(state, in);
}

void scatter_flourish(benchmark::State& state, flourish::SeedingMode mode) {
  flourish::LayoutInput in = scene(mode);
  in.seeding.scatter_count = 10000;
  time_flourish(state, in);
}

void scatter_reference(benchmark::State& state) {
  flourish::LayoutInput in = scene(flourish::SeedingMode::scatter);
  in.seeding.scatter_count = 10000;
  time_reference(state, in);
}

void fill_flourish(benchmark::State& state, double min_radius, double max_radius) {
  flourish::LayoutInput in = scene(flourish::SeedingMode::fill);
  in.min_radius = min_radius;
  in.max_radius = max_radius;
  in.seeding.scatter_count = static_cast<int>(state.range(0));
  time_flourish(state, in);
  state.counters["requested"] = static_cast<double>(state.range(0));
}

// Circles at random on a 20000 x 20000 canvas, radius 1 to 5, built once per count.
const flourish::OccupancyGrid& circle_grid(std::size_t count) {
  static std::map<std::size_t, std::unique_ptr<flourish::OccupancyGrid>> grids;
  auto& slot = grids[count];
  if (!slot) {
    slot = std::make_unique<flourish::OccupancyGrid>(20000.0, 20000.0, 20.0);
    BenchRandom rng(count);
    for (std::size_t k = 0; k < count; ++k) {
      const Vec2 c{rng.uniform(0.0, 20000.0), rng.uniform(0.0, 20000.0)};
      slot->add_circle(c, rng.uniform(1.0, 5.0));
    }
  }
  return *slot;
}

void clearance_query(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const flourish::OccupancyGrid& grid = circle_grid(count);
  BenchRandom rng(99);
  std::vector<Vec2> queries(4096);
  for (Vec2& q : queries) q = {rng.uniform(0.0, 20000.0), rng.uniform(0.0, 20000.0)};
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(grid.clearance(queries[k], 40.0));
    k = (k + 1) & (queries.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["circles"] = static_cast<double>(grid.obstacle_count());
}

// The console reporter, and then the speedup of each flourish run over its reference run.
class SpeedupReporter : public benchmark::ConsoleReporter {
 public:
  explicit SpeedupReporter(OutputOptions options) : ConsoleReporter(options) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && run.iterations > 0 && !run.error_occurred) {
        // The name without the suffixes that Iterations() or MinTime() add.
        std::string name = run.benchmark_name();
        name = name.substr(0, name.find("/iterations:"));
        name = name.substr(0, name.find("/min_time:"));
        const auto n = static_cast<double>(run.iterations);
        seconds_[name] = {run.real_accumulated_time / n, run.cpu_accumulated_time / n};
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    const std::pair<const char*, const char*> pairs[] = {
        {"along_curve/flourish/sample_distance:1", "along_curve/reference/sample_distance:1"},
        {"along_curve/flourish_layouter/sample_distance:1",
         "along_curve/reference/sample_distance:1"},
        {"along_curve/flourish/sample_distance:10", "along_curve/reference/sample_distance:10"},
        {"along_curve/flourish_layouter/sample_distance:10",
         "along_curve/reference/sample_distance:10"},
        {"scatter/flourish_scatter/seeds:10000", "scatter/reference/seeds:10000"},
        {"scatter/flourish_blue_noise/seeds:10000", "scatter/reference/seeds:10000"},
    };
    bool header = false;
    for (const auto& [ours, theirs] : pairs) {
      const auto a = seconds_.find(ours), b = seconds_.find(theirs);
      if (a == seconds_.end() || b == seconds_.end()) continue;
      const Times& f = a->second;
      const Times& r = b->second;
      if (f.real <= 0.0 || f.cpu <= 0.0) continue;
      if (!header) {
        std::fprintf(stdout,
                     "\nspeedup (reference time / flourish time; CPU time is the steadier on a "
                     "busy machine):\n");
        header = true;
      }
      std::fprintf(stdout,
                   "  %-40s real %9.3f ms vs %9.3f ms %6.1fx | cpu %9.3f ms vs %9.3f ms %6.1fx\n",
                   ours, 1e3 * f.real, 1e3 * r.real, r.real / f.real, 1e3 * f.cpu, 1e3 * r.cpu,
                   r.cpu / f.cpu);
    }
    ConsoleReporter::Finalize();
  }

 private:
  struct Times {
    double real = 0.0, cpu = 0.0;  // seconds per iteration
  };
  std::map<std::string, Times> seconds_;
};

void register_benchmarks() {
  using flourish::SeedingMode;
  for (const double sd : {1.0, 10.0}) {
    const std::string suffix = "/sample_distance:" + std::to_string(static_cast<int>(sd));
    benchmark::RegisterBenchmark(("along_curve/flourish" + suffix).c_str(), along_curve_flourish,
                                 sd)
        ->Unit(benchmark::kMillisecond);
    auto* ref = benchmark::RegisterBenchmark(("along_curve/reference" + suffix).c_str(),
                                             along_curve_reference, sd)
                    ->Unit(benchmark::kMillisecond);
    if (sd < 2.0) ref->Iterations(1);  // a few hundred milliseconds or more per run
    benchmark::RegisterBenchmark(("along_curve/flourish_layouter" + suffix).c_str(),
                                 along_curve_layouter, sd)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("along_curve/flourish_sampling_only" + suffix).c_str(),
                                 along_curve_sampling, sd)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("along_curve/flourish_grid_and_seeding_only" + suffix).c_str(),
                                 along_curve_seeding, sd)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("scatter/flourish_scatter/seeds:10000", scatter_flourish,
                               SeedingMode::scatter)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("scatter/flourish_blue_noise/seeds:10000", scatter_flourish,
                               SeedingMode::blue_noise)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("scatter/reference/seeds:10000", scatter_reference)
      ->Unit(benchmark::kMillisecond);
  // Candidates are half the minimum radius apart: 2048 x 2048 of them at radius 2 (the
  // headline case), 4096 x 4096 at radius 1.
  for (auto [lo, hi, name] : {std::tuple{2.0, 3.0, "fill/flourish/radius:2-3"},
                              std::tuple{1.0, 3.0, "fill/flourish/radius:1-3"}}) {
    benchmark::RegisterBenchmark(name, fill_flourish, lo, hi)
        ->ArgName("proxies")
        ->Arg(1000)
        ->Arg(10000)
        ->Arg(100000)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("clearance", clearance_query)
      ->ArgName("circles")
      ->Arg(10)
      ->Arg(1000)
      ->Arg(100000)
      ->Arg(1000000)
      ->Unit(benchmark::kNanosecond);
}

}  // namespace

int main(int argc, char** argv) {
  // Read before Initialize(), which takes the benchmark flags out of argv.
  bool console = true, color = isatty(fileno(stdout)) != 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.starts_with("--benchmark_format=") && arg != "--benchmark_format=console") {
      console = false;
    }
    if (arg.starts_with("--benchmark_color=")) {
      const std::string value = arg.substr(18);
      color = value == "true" || value == "yes" || value == "1" ||
              (value == "auto" && isatty(fileno(stdout)) != 0);
    }
  }
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (console) {
    SpeedupReporter reporter(color ? benchmark::ConsoleReporter::OO_ColorTabular
                                   : benchmark::ConsoleReporter::OO_Tabular);
    benchmark::RunSpecifiedBenchmarks(&reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}
