// libFuzzer target: the SVG geometry reader, plain and strict. Any input is read or refused
// with an InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "flourish/error.hpp"
#include "flourish/svg.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool strict : {false, true}) {
    try {
      const flourish::svg::Document doc =
          flourish::svg::read_svg(text, "fuzz.svg", {.strict = strict});
      for (const flourish::svg::Item& item : doc.items) {
        if (flourish::svg::flattened_size(item.path, 1.0) < 100000)
          flourish::svg::flatten(item.path, 1.0);
      }
    } catch (const flourish::InputError&) {
    }
  }
  return 0;
}
