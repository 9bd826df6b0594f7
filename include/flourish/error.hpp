// The one error type of flourish's readers: a file, a place in it and a reason.
// Readers (scene JSON, SVG and style files) throw it; core geometry never does.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace flourish {

// `text` as a message may show it, whatever an input put in it: control characters (a NUL, a
// terminal's escape sequences, line breaks) written as \u001b, bytes that are not UTF-8 as
// \xff, and beyond `limit` bytes cut short with "...".
std::string printable(std::string_view text, std::size_t limit);

class InputError : public std::runtime_error {
 public:
  // `where` is a JSON pointer, "line 3:14", an element id, or empty. Each part is kept
  // printable (printable()) and of a size a message can hold.
  InputError(std::string file, std::string where, std::string reason)
      : InputError(Parts{printable(file, kFileLimit), printable(where, kWhereLimit),
                         printable(reason, kReasonLimit)}) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  static constexpr std::size_t kFileLimit = 4096, kWhereLimit = 200, kReasonLimit = 2000;
  struct Parts {
    std::string file, where, reason;
  };
  explicit InputError(Parts p)
      : std::runtime_error(compose(p.file, p.where, p.reason)),
        file_(std::move(p.file)),
        where_(std::move(p.where)),
        reason_(std::move(p.reason)) {}
  static std::string compose(const std::string& file, const std::string& where,
                             const std::string& reason) {
    std::string s = file;
    if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
    return s + (s.empty() ? "" : ": ") + reason;
  }
  std::string file_, where_, reason_;
};

// An SVG refused by the reader for the work or memory reading or drawing it would take (its
// size, nesting, a use or style-sheet fan-out, path segments or crossings, text too large
// for librsvg) rather than for being malformed. The scene's limits are plain InputErrors.
class LimitError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace flourish
