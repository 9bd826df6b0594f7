// splitmix64: a tiny deterministic generator for test scenes, the reference and benchmarks
// (deliberately not flourish's own, so that nothing here leans on the library's streams).
#pragma once

#include <algorithm>
#include <cstdint>

namespace flourish::testing {

class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  int below(int n) { return std::min(n - 1, static_cast<int>(uniform() * n)); }  // [0, n)

 private:
  std::uint64_t state_;
};

}  // namespace flourish::testing
