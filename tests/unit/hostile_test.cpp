// Bounded work on hostile input: each case runs the flourish command as an attacker would
// meet it, under a memory limit (ulimit -v) and a CPU limit, and checks that it answers (or
// refuses, naming the limit it passed, exit 2) within its own bounds of time and memory;
// scaling cases double the input and check that the time does not more than roughly double.
// Times are CPU seconds of the child process, bounds generous enough for a loaded machine:
// they catch a quadratic or a hang, not a slow commit (scripts/bench measures speed).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using flourish::testing::TempDir;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
// Sanitized builds run several times slower and reserve terabytes of address space: their
// time bounds are scaled and their memory is not limited (nor its peak checked).
constexpr double kSlowdown = kSanitized ? 6.0 : 1.0;

struct Bounds {
  double cpu_seconds = 2.0;  // at most this much CPU time (before kSlowdown)
  double memory_mb = 1024;   // address space limit, and the peak resident size allowed
};

struct Outcome {
  int status = -1;  // exit status, or -1 when killed by a signal
  std::string err;
  double cpu = 0.0;      // user + system seconds
  double peak_mb = 0.0;  // peak resident set
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs flourish `args` in `dir` with an empty motif library.
Outcome run(const fs::path& dir, const std::vector<std::string>& args, const Bounds& bounds) {
  const fs::path err_file = dir / ".stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) _exit(127);
    const rlim_t cpu = static_cast<rlim_t>(std::ceil(bounds.cpu_seconds * kSlowdown * 3 + 5));
    rlimit limit{cpu, cpu + 2};
    ::setrlimit(RLIMIT_CPU, &limit);
    if (!kSanitized) {
      const auto bytes = static_cast<rlim_t>(bounds.memory_mb * 1024 * 1024);
      limit = {bytes, bytes};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    ::setenv("FLOURISH_MOTIFS", (dir / ".no-motifs").c_str(), 1);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen(err_file.c_str(), "w", stderr)) {
      _exit(127);
    }
    std::vector<char*> argv{const_cast<char*>(FLOURISH_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(FLOURISH_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Outcome o;
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.err = read(err_file);
  o.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  o.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return o;
}

// Checks the time and memory of `o` against `bounds`.
void expect_within(const Outcome& o, const Bounds& bounds) {
  EXPECT_LE(o.cpu, bounds.cpu_seconds * kSlowdown) << o.err;
  if (!kSanitized) EXPECT_LE(o.peak_mb, bounds.memory_mb) << o.err;
}

// A refusal: exit 2 and one line of stderr holding `says`, within `bounds`.
void expect_refused(const Outcome& o, const std::string& says, const Bounds& bounds) {
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find(says), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  expect_within(o, bounds);
}

// Doubling the input (make(n) then make(2n)) at most about doubles the CPU time.
void expect_linear(const TempDir& dir, const std::function<std::vector<std::string>(int)>& make,
                   int n, const Bounds& bounds) {
  const Outcome small = run(dir.path(), make(n), bounds);
  const Outcome large = run(dir.path(), make(2 * n), bounds);
  expect_within(large, bounds);
  EXPECT_EQ(small.status, large.status) << large.err;
  // Quadratic work would take four times as long; 20 ms allow for the start-up.
  EXPECT_LE(large.cpu, 2.6 * small.cpu + 0.02 * kSlowdown)
      << "n = " << n << ": " << small.cpu << " s, 2n: " << large.cpu << " s";
}

std::string repeat(std::string_view s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// --- JSON ---------------------------------------------------------------------------------

TEST(Hostile, JsonObjectsParseInLinearTime) {
  TempDir dir;
  auto make = [&](int n) -> std::vector<std::string> {
    const std::string name = "objects" + std::to_string(n) + ".json";
    dir.write(name, "{\"flourish\":1,\"seed\":[" + repeat("{},", n - 1) + "{}]}");
    return {"check", name};
  };
  expect_linear(dir, make, 300000, {.cpu_seconds = 2, .memory_mb = 1024});
  const Outcome o = run(dir.path(), make(300000), {});
  expect_refused(o, "objects300000.json: /seed: expected a whole number", {});
}

TEST(Hostile, ManyEmptyArraysAreRefusedAtTheValueLimit) {
  TempDir dir;
  dir.write("arrays.json", "{\"flourish\":1,\"seed\":[" + repeat("[],", 20999999) + "[]]}");
  const Outcome o =
      run(dir.path(), {"check", "arrays.json"}, {.cpu_seconds = 8, .memory_mb = 1200});
  expect_refused(o, "arrays.json: /seed/7999997: more than 8000000 values",
                 {.cpu_seconds = 8, .memory_mb = 1200});
}

TEST(Hostile, AHugeUnknownKeyIsNamedShortly) {
  TempDir dir;
  dir.write("key.json", "{\"flourish\":1,\"" + std::string(63000000, 'k') + "\":1}");
  const Bounds bounds{.cpu_seconds = 8, .memory_mb = 1200};
  const Outcome o = run(dir.path(), {"check", "key.json"}, bounds);
  expect_refused(o, "unknown key 'kkkkkkkkkk", bounds);
  EXPECT_LT(o.err.size(), 400u) << o.err.substr(0, 400);
  EXPECT_NE(o.err.find("(63000000 bytes)"), std::string::npos) << o.err.substr(0, 400);
}

TEST(Hostile, ControlCharactersInKeysAreShownEscaped) {
  TempDir dir;
  dir.write("nul.json", R"({"flourish":1,"se\u0000ed":1})");
  Outcome o = run(dir.path(), {"check", "nul.json"}, {});
  expect_refused(o, "nul.json: /se\\u0000ed: unknown key 'se\\u0000ed' (did you mean 'seed'?)", {});
  dir.write("escape.json", R"({"flourish":1,"\u001b[2J\u001b]0;owned\u0007":1})");
  o = run(dir.path(), {"check", "escape.json"}, {});
  expect_refused(o, "unknown key '\\u001b[2J\\u001b]0;owned\\u0007'", {});
  EXPECT_EQ(o.err.find('\x1b'), std::string::npos);
}

TEST(Hostile, ANumberTooLargeIsPlacedAtItsOwnColumn) {
  TempDir dir;
  dir.write("big.json", R"({"flourish":1,"note":"1e400","seed":1e400})");
  const Outcome o = run(dir.path(), {"check", "big.json"}, {});
  expect_refused(o, "big.json: line 1:37: number 1e400 is too large", {});
}

}  // namespace
