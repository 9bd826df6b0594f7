// Composition: N elements of one small motif (a bud of three filled paths, as the built-in
// fillers are) on a grid, drawn into SVG, PDF and PNG by flourish::render. The counter
// `bytes` is the file's size. Each motif is recorded once and reused by every element.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "flourish/motif.hpp"
#include "flourish/render.hpp"

namespace {

constexpr const char* kBud = R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <path fill="#3f8a3c" d="M50 96C46 80 30 70 30 50C30 30 42 14 50 4C58 14 70 30 70 50C70 70 54 80 50 96Z"/>
  <path fill="#d0495c" d="M50 70C40 62 36 52 36 42C36 30 44 22 50 16C56 22 64 30 64 42C64 52 60 62 50 70Z"/>
  <path fill="#f2c14e" d="M50 50C46 46 45 42 45 38C45 34 47 31 50 29C53 31 55 34 55 38C55 42 54 46 50 50Z"/>
</svg>)";

struct Scene {
  flourish::Layout layout;
  flourish::Drawing drawing;
};

// n elements of radius 6 on a square grid, turned and flipped as a layout would.
const Scene& scene_of(int n) {
  static std::map<int, std::unique_ptr<Scene>> scenes;
  auto& s = scenes[n];
  if (s) return *s;
  s = std::make_unique<Scene>();
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i) {
    flourish::Proxy p;
    p.center = {14.0 * (i % side) + 7.0, 14.0 * (i / side) + 7.0};
    p.radius = 6.0;
    p.motif = 0;
    p.angle = (i * 37) % 360;
    p.flip = (i % 3) == 0;
    s->layout.proxies.push_back(p);
  }
  flourish::Drawing& d = s->drawing;
  d.width = d.height = 14.0 * side;
  d.width_pt = d.height_pt = d.width * 0.75;
  d.layout = &s->layout;
  d.motifs.push_back(
      flourish::read_motif(kBud, "bud.svg", {}, {.anchor = flourish::Vec2{0.5, 0.96}}));
  d.show = {.elements = true, .curve = false};
  return *s;
}

void compose(benchmark::State& state, flourish::RenderFormat format) {
  const Scene& s = scene_of(static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string out = flourish::render(s.drawing, format, {.dpi = 96.0});
    bytes = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

void register_compose() {
  for (auto [format, name] : {std::pair{flourish::RenderFormat::svg, "compose/svg"},
                              std::pair{flourish::RenderFormat::pdf, "compose/pdf"},
                              std::pair{flourish::RenderFormat::png, "compose/png"}}) {
    benchmark::RegisterBenchmark(name, compose, format)
        ->ArgName("elements")
        ->Arg(1000)
        ->Arg(10000)
        ->Unit(benchmark::kMillisecond);
  }
}

const bool registered = (register_compose(), true);

}  // namespace
