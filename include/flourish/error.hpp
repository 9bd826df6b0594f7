// The one error type of flourish's readers: a file, a place in it and a reason.
// Readers (scene JSON, later SVG and style files) throw it; core geometry never does.
#pragma once

#include <stdexcept>
#include <string>

namespace flourish {

class InputError : public std::runtime_error {
 public:
  // `where` is a JSON pointer, "line 3:14", an element id, or empty.
  InputError(std::string file, std::string where, std::string reason)
      : std::runtime_error(compose(file, where, reason)),
        file_(std::move(file)),
        where_(std::move(where)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string compose(const std::string& file, const std::string& where,
                             const std::string& reason) {
    std::string s = file;
    if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
    return s + (s.empty() ? "" : ": ") + reason;
  }
  std::string file_, where_, reason_;
};

}  // namespace flourish
