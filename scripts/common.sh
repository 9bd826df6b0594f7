# Sourced by the scripts in this folder: the repository root and small helpers.
# shellcheck shell=bash

FLOURISH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$FLOURISH_ROOT" || exit 1

# Parallel jobs for builds: one per core.
FLOURISH_JOBS="$(nproc 2>/dev/null || echo 2)"

# configure DIR [CMAKE ARGS...]: configures the build folder DIR. Ninja for a new folder;
# an existing folder keeps the generator it was made with (CMake refuses to switch).
configure() {
  local dir="$1"
  shift
  local generator=()
  if [[ ! -f "$dir/CMakeCache.txt" ]]; then
    generator=(-G Ninja)
  fi
  cmake -S "$FLOURISH_ROOT" -B "$dir" "${generator[@]}" "$@"
}

# build DIR [ARGS...]: builds in DIR with one job per core.
build() {
  local dir="$1"
  shift
  cmake --build "$dir" --parallel "$FLOURISH_JOBS" "$@"
}

# The C++ sources that clang-format checks and formats.
format_sources() {
  find src include tests -type f \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) -print | LC_ALL=C sort
}
