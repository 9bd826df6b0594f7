// libFuzzer target: the scene loader and the style reader. Any input loads or is refused
// with an InputError; a scene or style that loads writes out as JSON that loads back equal.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "flourish/error.hpp"
#include "flourish/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool settings : {false, true}) {
    try {
      const flourish::Scene scene =
          flourish::parse_scene(text, "fuzz.json", {.settings_only = settings});
      const std::string json = flourish::scene_to_json(scene);
      const flourish::Scene again =
          flourish::parse_scene(json, "again.json", {.settings_only = settings});
      if (!(again == scene)) __builtin_trap();
    } catch (const flourish::InputError&) {
    }
  }
  // The same bytes as a style file: read or refused, and written back equal.
  try {
    const flourish::Style style = flourish::parse_style(text, "fuzz.json");
    if (!(flourish::parse_style(flourish::style_to_json(style), "again.json") == style)) {
      __builtin_trap();
    }
  } catch (const flourish::InputError&) {
  }
  return 0;
}
