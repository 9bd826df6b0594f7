// A validating reader over parsed JSON, for the scene and style files. Every check either
// returns a value in range or throws one InputError naming the file, the JSON pointer of the
// value and what was expected ("expected a whole number from 0 to 100, got -2").
// Private to src/scene/: the only place besides layout_json.cpp that sees nlohmann types.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flourish/error.hpp"
#include "flourish/geometry.hpp"
#include "scene_detail.hpp"

namespace flourish::detail {

// ordered_json keeps document order, so that the first unknown key reported is the first
// one written.
using Json = nlohmann::ordered_json;

// Parses JSON text, rejecting duplicate keys, nesting deeper than kMaxJsonDepth and more than
// kMaxJsonValues values (numbers, strings, arrays, ...: 2.6 million points; the document at most
// about 500 MB in memory), in time linear in the text. Syntax errors are reported as "line L:C".
inline constexpr std::size_t kMaxJsonDepth = 64;
inline constexpr std::size_t kMaxJsonValues = 8000000;
Json parse_json(std::string_view text, const std::string& name);

// A key or literal as a message quotes it: at most 40 bytes, then "... (N bytes)".
std::string shown_key(std::string_view key);

// `pointer` extended by one object key or array index (RFC 6901 escaping).
std::string pointer_to(const std::string& pointer, std::string_view key);
std::string pointer_to(const std::string& pointer, std::size_t index);

// A value as a message shows it: numbers and short strings as written, containers by size.
std::string describe(const Json& value);

using flourish::Range;

class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& pointer, const std::string& reason) const {
    throw InputError(file_, pointer, reason);
  }

  // Checks that `value` is an object whose keys are all in `known`.
  void object(const Json& value, const std::string& pointer,
              std::span<const std::string_view> known) const;
  void object(const Json& value, const std::string& pointer,
              std::initializer_list<std::string_view> known) const {
    object(value, pointer, std::span<const std::string_view>(known.begin(), known.size()));
  }
  // A member of an object, or nullptr when absent.
  static const Json* member(const Json& object, std::string_view key);
  // A member that must be present; `why` says what it is for.
  const Json& required(const Json& object, const std::string& pointer, std::string_view key,
                       std::string_view why) const;

  // A finite number (whole when `range` says so). The range names what is expected in the
  // message when the value is not a number; whether it lies in the range is the scene
  // validator's check (scene_problem), made once for every scene however it was made.
  double number(const Json& value, const std::string& pointer, const Range& range) const;
  // A whole number that fits an int; `range` as for number().
  int whole(const Json& value, const std::string& pointer, const Range& range) const;
  std::uint64_t unsigned_whole(const Json& value, const std::string& pointer) const;
  bool boolean(const Json& value, const std::string& pointer) const;
  std::string string(const Json& value, const std::string& pointer, bool allow_empty) const;
  // "#rrggbb", any case; returned in lower case.
  std::string colour(const Json& value, const std::string& pointer) const;
  // [x, y] of two numbers.
  Vec2 point(const Json& value, const std::string& pointer) const;
  // An array of points; `lo`, `hi` and `what` ("control points") name what is expected.
  std::vector<Vec2> points(const Json& value, const std::string& pointer, std::size_t lo,
                           std::size_t hi, std::string_view what) const;
  // An array (its elements are checked by the caller); `hi` and `what` name what is expected.
  const Json& array(const Json& value, const std::string& pointer, std::size_t hi,
                    std::string_view what) const;

  // One of a fixed set of names.
  template <class E>
  E choice(const Json& value, const std::string& pointer,
           std::span<const std::pair<std::string_view, E>> options) const {
    std::string list;
    for (const auto& [name, e] : options) {
      list += (list.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    }
    if (value.is_string()) {
      const auto& text = value.get_ref<const std::string&>();
      for (const auto& [name, e] : options) {
        if (text == name) return e;
      }
      std::string reason = "expected one of " + list + ", got " + describe(value);
      std::string_view best;
      std::size_t best_distance = std::string::npos;
      for (const auto& [name, e] : options) {
        std::size_t d = edit_distance(text, name);
        if (d < best_distance) best_distance = d, best = name;
      }
      if (best_distance <= close_enough(best))
        reason += " (did you mean '" + std::string(best) + "'?)";
      fail(pointer, reason);
    }
    fail(pointer, "expected one of " + list + ", got " + describe(value));
  }

  static std::size_t edit_distance(std::string_view a, std::string_view b);
  static std::size_t close_enough(std::string_view known) {
    return std::max<std::size_t>(2, known.size() / 3);
  }

 private:
  std::string file_;
};

}  // namespace flourish::detail
