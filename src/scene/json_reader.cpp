#include "json_reader.hpp"

#include <charconv>
#include <cstdio>
#include <optional>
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

// Builds the document from nlohmann's SAX events, in time and memory linear in the text
// (nlohmann's callback parser searches an array's elements after each object it closes, which
// is quadratic in their number), naming duplicate keys and bounding the nesting depth and
// the number of values.
class DocumentBuilder {
 public:
  using Event = nlohmann::json_sax<Json>;
  DocumentBuilder(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool v) { return add(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return add(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return add(Json(v)); }
  bool number_float(Json::number_float_t v, const std::string&) { return add(Json(v)); }
  bool string(Json::string_t& v) { return add(Json(std::move(v))); }
  bool binary(Json::binary_t& v) { return add(Json(Json::binary_t(std::move(v)))); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool key(Json::string_t& k) {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(k).second) {
      throw InputError(file_, pointer_with(k), "duplicate key '" + shown_key(k) + "'");
    }
    frame.key = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) {
    if (e.id == 406) {
      // A number beyond a double ("1e400"): at the start of its own literal.
      const std::size_t start = position >= token.size() ? position - token.size() + 1 : 1;
      throw InputError(file_, line_and_column(text_, start),
                       "number " + shown_key(token) + " is too large");
    }
    throw InputError(file_, line_and_column(text_, position), parse_reason(e.what()));
  }

  Json result() { return std::move(root_); }

 private:
  struct Frame {
    Json* value = nullptr;
    std::string key{};      // objects: the key being read
    std::size_t index = 0;  // arrays: the element being read
    std::set<std::string> keys{};
  };

  // Places `v` where the parser is and returns where it now lives.
  Json* place(Json&& v) {
    if (++values_ > kMaxJsonValues) {
      throw InputError(file_, pointer_with({}),
                       "more than " + std::to_string(kMaxJsonValues) + " values");
    }
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& frame = frames_.back();
    if (frame.value->is_array()) {
      ++frame.index;
      return &frame.value->get_ref<Json::array_t&>().emplace_back(std::move(v));
    }
    // Keys are already known to be new: appended without the ordered map's linear search.
    auto& members =
        static_cast<Json::object_t::Container&>(frame.value->get_ref<Json::object_t&>());
    return &members.emplace_back(frame.key, std::move(v)).second;
  }
  bool add(Json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(Json&& container) {
    if (frames_.size() >= kMaxJsonDepth) {
      throw InputError(file_, pointer_with({}),
                       "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    Json* at = place(std::move(container));
    frames_.push_back({.value = at});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  // The pointer of the value being read (with `key` as the innermost object's key when given).
  std::string pointer_with(std::optional<std::string_view> key) const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool last = i + 1 == frames_.size();
      if (f.value->is_object()) {
        p = pointer_to(p, last && key ? *key : std::string_view(f.key));
      } else {
        // An array's index counts the elements placed: the one being read, when it is a
        // container still open below, is the last of them.
        p = pointer_to(p, last || f.index == 0 ? f.index : f.index - 1);
      }
    }
    return p;
  }

  std::string_view text_;
  const std::string& file_;
  Json root_;
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

}  // namespace

Json parse_json(std::string_view text, const std::string& name) {
  DocumentBuilder builder(text, name);
  try {
    Json::sax_parse(text.begin(), text.end(), &builder);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name, "", std::string("unreadable JSON: ") + e.what());
  }
  return builder.result();
}

// The first 40 bytes of `text` or fewer, cut where a UTF-8 sequence starts.
constexpr std::size_t kShown = 40;
std::string_view shown_part(std::string_view text) {
  if (text.size() <= kShown) return text;
  std::size_t cut = kShown;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut);
}

std::string shown_key(std::string_view key) {
  if (key.size() <= kShown) return std::string(key);
  return std::string(shown_part(key)) + "... (" + std::to_string(key.size()) + " bytes)";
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
  switch (value.type()) {
    case Json::value_t::string: {
      const std::string& s = value.get_ref<const std::string&>();
      const std::string shown = std::string(shown_part(s)) + (s.size() > kShown ? "..." : "");
      return Json(shown).dump(-1, ' ', false, Json::error_handler_t::replace);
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
  // Levenshtein distance, case-insensitive, one row at a time; past kFar only a bound (the
  // difference in length), so that a long key costs no more than a short one.
  constexpr std::size_t kFar = 16;
  if (a.size() > b.size() + kFar || b.size() > a.size() + kFar) {
    return a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
  }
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
    std::string reason = "unknown key '" + shown_key(key) + "'";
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
