// Lays out the built-in default scene through the installed library; exits 0 when the
// layout has proxies.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "flourish/layout.hpp"
#include "flourish/scene.hpp"

int main() {
  std::vector<std::string> warnings;
  const flourish::LayoutInput input = flourish::to_layout_input(
      flourish::default_scene(), "default", std::filesystem::current_path(), warnings);
  const flourish::Layout result = flourish::layout(input);
  std::printf("install consumer: %zu proxies\n", result.proxies.size());
  return result.proxies.empty() ? 1 : 0;
}
