// libFuzzer target: SVG path data. Any input either parses (and then flattens to finite
// point counts) or gives a PathDataError; nothing else may happen.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "flourish/svg.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const flourish::svg::Path path = flourish::svg::parse_path_data(text);
    if (flourish::svg::flattened_size(path, 0.5) < 1000000) {
      const auto lines = flourish::svg::flatten(path, 0.5);
      if (lines.size() != path.size()) __builtin_trap();
    }
  } catch (const flourish::svg::PathDataError& e) {
    if (e.index > size) __builtin_trap();  // the index points into the input
  }
  return 0;
}
