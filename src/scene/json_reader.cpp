#include "json_reader.hpp"

#include <charconv>
#include <cstdio>
#include <set>

namespace flourish::detail {
namespace {

// "line L:C" of the 1-based byte position `byte` (nlohmann's parse_error::byte).
std::string line_and_column(std::string_view text, std::size_t byte) {
  std::size_t end = std::min(byte == 0 ? 0 : byte - 1, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') ++line, line_start = i + 1;
  }
  return "line " + std::to_string(line) + ":" + std::to_string(end - line_start + 1);
}

// nlohmann's parse message without its own prefix and position, and without the "last read"
// excerpt (raw input bytes, perhaps not even UTF-8): "syntax error while parsing value -
// unexpected ','; expected '[', '{', or a literal".
std::string parse_reason(std::string what) {
  if (auto column = what.find(", column "); column != std::string::npos) {
    if (auto colon = what.find(": ", column); colon != std::string::npos) {
      what.erase(0, colon + 2);
    }
  }
  if (auto last = what.find("; last read: "); last != std::string::npos) {
    auto expected = what.find("; expected ", last);
    what.erase(last, expected == std::string::npos ? std::string::npos : expected - last);
  }
  return what;
}

// Tracks where the parser is, to name duplicate keys and bound the nesting depth.
class PathTracker {
 public:
  PathTracker(const std::string& file) : file_(file) {}

  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, Json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        if (frames_.size() >= kMaxJsonDepth) {
          throw InputError(file_, pointer(),
                           "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        }
        frames_.push_back({.object = event == Event::object_start});
        break;
      case Event::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second) {
          throw InputError(file_, pointer(), "duplicate key '" + frame.key + "'");
        }
        break;
      }
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        element_done();
        break;
      case Event::value:
        element_done();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object = false;
    std::string key{};      // objects: the key being read
    std::size_t index = 0;  // arrays: the element being read
    std::set<std::string> keys{};
  };
  void element_done() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  std::string pointer() const {
    std::string p;
    for (const Frame& f : frames_) p = f.object ? pointer_to(p, f.key) : pointer_to(p, f.index);
    return p;
  }

  const std::string& file_;
  std::vector<Frame> frames_;
};

}  // namespace

Json parse_json(std::string_view text, const std::string& name) {
  PathTracker tracker(name);
  try {
    return Json::parse(text.begin(), text.end(), std::ref(tracker));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(name, line_and_column(text, e.byte), parse_reason(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // Number overflow ("1e400"): nlohmann gives no position, so find the literal.
    std::string what = e.what(), where, literal;
    if (auto open = what.find('\''); open != std::string::npos) {
      literal = what.substr(open + 1, what.find('\'', open + 1) - open - 1);
      if (auto at = text.find(literal); at != std::string_view::npos) {
        where = line_and_column(text, at + 1);
      }
    }
    throw InputError(
        name, where,
        literal.empty() ? "a number is too large" : "number " + literal + " is too large");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name, "", std::string("unreadable JSON: ") + e.what());
  }
}

std::string pointer_to(const std::string& pointer, std::string_view key) {
  std::string p = pointer + "/";
  for (char c : key) {
    if (c == '~') {
      p += "~0";
    } else if (c == '/') {
      p += "~1";
    } else {
      p += c;
    }
  }
  return p;
}

std::string pointer_to(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string describe(const Json& value) {
  constexpr std::size_t kShown = 40;
  switch (value.type()) {
    case Json::value_t::string: {
      std::string s = value.get<std::string>();
      if (s.size() > kShown) {
        std::size_t cut = kShown;
        while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
        s = s.substr(0, cut) + "...";
      }
      return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
    }
    case Json::value_t::array: {
      std::size_t n = value.size();
      if (n == 0) return "an empty array";
      return "an array of " + std::to_string(n) + (n == 1 ? " value" : " values");
    }
    case Json::value_t::object:
      return value.empty() ? "an empty object" : "an object";
    default:
      return value.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
}

std::size_t JsonReader::edit_distance(std::string_view a, std::string_view b) {
  // Levenshtein distance, case-insensitive, one row at a time.
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      std::size_t substitute = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string_view nearest_key(std::string_view key, std::span<const std::string_view> known) {
  std::string_view best;
  std::size_t best_distance = std::string::npos;
  for (std::string_view k : known) {
    std::size_t d = JsonReader::edit_distance(key, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  return best_distance <= JsonReader::close_enough(best) ? best : std::string_view{};
}

bool is_style_name(std::string_view s) {
  if (s.empty() || s.size() > 64) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_';
  });
}

void JsonReader::object(const Json& value, const std::string& pointer,
                        std::span<const std::string_view> known) const {
  if (!value.is_object()) fail(pointer, "expected an object, got " + describe(value));
  for (const auto& [key, member] : value.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string reason = "unknown key '" + key + "'";
    if (auto near = nearest_key(key, known); !near.empty()) {
      reason += " (did you mean '" + std::string(near) + "'?)";
    }
    fail(pointer_to(pointer, key), reason);
  }
}

const Json* JsonReader::member(const Json& object, std::string_view key) {
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const Json& JsonReader::required(const Json& object, const std::string& pointer,
                                 std::string_view key, std::string_view why) const {
  if (const Json* value = member(object, key)) return *value;
  fail(pointer, "missing key '" + std::string(key) + "' (" + std::string(why) + ")");
}

double JsonReader::number(const Json& value, const std::string& pointer, const Range& r) const {
  auto reject = [&] { fail(pointer, "expected " + expectation(r) + ", got " + describe(value)); };
  if (!value.is_number()) reject();
  double d = value.get<double>();
  if (!std::isfinite(d)) reject();
  if (r.whole && d != std::floor(d)) reject();
  return d;
}

int JsonReader::whole(const Json& value, const std::string& pointer, const Range& r) const {
  Range whole = r;
  whole.whole = true;
  const double d = number(value, pointer, whole);
  // Beyond an int it cannot be held to be checked: said here, in the range's words.
  if (!(d >= -2147483648.0 && d <= 2147483647.0)) {
    fail(pointer, "expected " + expectation(whole) + ", got " + describe(value));
  }
  return static_cast<int>(d);
}

std::uint64_t JsonReader::unsigned_whole(const Json& value, const std::string& pointer) const {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() == 0) return 0;  // written -0
  Range r{.lo = 0, .whole = true};
  if (value.is_number_float()) {
    // 2^64 is exact in a double; every whole double below it fits.
    double d = number(value, pointer, r);
    if (d >= 0.0 && d < 18446744073709551616.0) return static_cast<std::uint64_t>(d);
  }
  fail(pointer, "expected " + expectation(r) + ", got " + describe(value));
}

bool JsonReader::boolean(const Json& value, const std::string& pointer) const {
  if (!value.is_boolean()) fail(pointer, "expected true or false, got " + describe(value));
  return value.get<bool>();
}

std::string JsonReader::string(const Json& value, const std::string& pointer,
                               bool allow_empty) const {
  if (!value.is_string()) fail(pointer, "expected a string, got " + describe(value));
  std::string s = value.get<std::string>();
  if (s.empty() && !allow_empty) fail(pointer, "expected a non-empty string, got \"\"");
  return s;
}

std::string JsonReader::colour(const Json& value, const std::string& pointer) const {
  auto reject = [&] { fail(pointer, "expected a colour \"#rrggbb\", got " + describe(value)); };
  if (!value.is_string()) reject();
  std::string s = value.get<std::string>();
  if (s.size() != 7 || s[0] != '#') reject();
  for (std::size_t i = 1; i < s.size(); ++i) {
    char& c = s[i];
    if (c >= 'A' && c <= 'F') c = static_cast<char>(c - 'A' + 'a');
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) reject();
  }
  return s;
}

Vec2 JsonReader::point(const Json& value, const std::string& pointer) const {
  if (!value.is_array() || value.size() != 2) {
    fail(pointer, "expected a point [x, y], got " + describe(value));
  }
  const Range& r = limits::kCoordinate;
  return {number(value[0], pointer_to(pointer, 0), r), number(value[1], pointer_to(pointer, 1), r)};
}

std::vector<Vec2> JsonReader::points(const Json& value, const std::string& pointer, std::size_t lo,
                                     std::size_t hi, std::string_view what) const {
  std::string expected = "expected an array of " + std::to_string(lo) + " to " +
                         std::to_string(hi) + " " + std::string(what) + " [x, y]";
  if (!value.is_array()) fail(pointer, expected + ", got " + describe(value));
  std::vector<Vec2> result;
  result.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    result.push_back(point(value[i], pointer_to(pointer, i)));
  }
  return result;
}

const Json& JsonReader::array(const Json& value, const std::string& pointer, std::size_t hi,
                              std::string_view what) const {
  std::string expected =
      "expected an array of at most " + std::to_string(hi) + " " + std::string(what);
  if (!value.is_array()) fail(pointer, expected + ", got " + describe(value));
  return value;
}

}  // namespace flourish::detail
