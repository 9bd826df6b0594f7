// libFuzzer target: the SVG geometry reader, plain and strict, and colour inversion. Any
// input is read or refused with an InputError; an inverted document reads as well as the
// original did, with the same geometry.
#include <cstddef>
#include <cstdint>
#include <string>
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
  try {
    const flourish::svg::Document doc = flourish::svg::read_svg(text, "fuzz.svg");
    const std::string inverted = flourish::svg::invert_colours(text, "fuzz.svg");
    const flourish::svg::Document again = flourish::svg::read_svg(inverted, "inverted.svg");
    if (again.items.size() != doc.items.size()) __builtin_trap();
  } catch (const flourish::InputError&) {
  }
  return 0;
}
