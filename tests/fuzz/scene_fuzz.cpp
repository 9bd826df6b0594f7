// libFuzzer target: the scene loader. Any input loads or is refused with an InputError; a
// scene that loads writes out as JSON that loads back as an equal scene.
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
  return 0;
}
