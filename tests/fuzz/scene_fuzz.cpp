// libFuzzer target: the scene loader and the style reader. Any input loads or is refused
// with an InputError; a scene or style that loads writes out as JSON that loads back equal.
// Its mutator also makes JSON deep (a value wrapped in many arrays or objects) and wide (an
// array's element repeated many times), the shapes that cost a parser time and memory.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <string_view>

#include "flourish/error.hpp"
#include "flourish/scene.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {

// The end of the JSON value starting at text[start] (a container to its matching bracket, a
// scalar to the next ',', ']' or '}'), as far as the text is well formed.
std::size_t value_end(const std::string& text, std::size_t start) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{')
      ++depth;
    else if (c == ']' || c == '}') {
      if (depth == 0) return i;
      if (--depth == 0) return i + 1;
    } else if (c == ',' && depth == 0) {
      return i;
    }
  }
  return text.size();
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned seed) {
  std::minstd_rand rng(seed);
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t choice = rng() % 8;
  if (choice >= 2 || text.empty()) return LLVMFuzzerMutate(data, size, max_size);
  // A value: where a container or a scalar starts.
  std::size_t start = rng() % text.size();
  while (start < text.size() && std::strchr("[{\"-0123456789tfn", text[start]) == nullptr) ++start;
  if (start >= text.size()) return LLVMFuzzerMutate(data, size, max_size);
  const std::size_t end = std::max(start + 1, value_end(text, start));
  const std::string value = text.substr(start, end - start);
  std::string grown;
  if (choice == 0) {  // deep: wrapped in up to 100 arrays or objects
    const std::size_t levels = 1 + rng() % 100;
    const bool object = rng() % 2 == 0;
    std::string open, close;
    for (std::size_t i = 0; i < levels; ++i) {
      open += object ? "{\"k\":" : "[";
      close += object ? "}" : "]";
    }
    grown = open + value + close;
  } else {  // wide: the value repeated, comma-separated, up to 10,000 times
    const std::size_t copies = 1 + rng() % 10000;
    grown = value;
    for (std::size_t i = 1; i < copies && grown.size() + value.size() + 1 < max_size; ++i) {
      grown += "," + value;
    }
  }
  text.replace(start, end - start, grown);
  if (text.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, text.data(), text.size());
  return text.size();
}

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
