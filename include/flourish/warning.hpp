// Warnings: what a run could not do as asked, and went on without. Each has a stable code, for
// programs and tests to act on, beside its message, for people (whose wording may change).
// The codes are listed in docs/scene-reference.md, "Warnings".
#pragma once

#include <string>
#include <vector>

namespace flourish {

struct Warning {
  std::string code;     // e.g. "balance-partial"; never changes for the same condition
  std::string message;  // one line for people
  bool operator==(const Warning&) const = default;
};

using Warnings = std::vector<Warning>;

}  // namespace flourish
