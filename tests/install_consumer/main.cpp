// Lays out the built-in default scene, and a guide drawing written here, through the
// installed library; exits 0 when both layouts have proxies.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "flourish/project.hpp"

int main() {
  const flourish::SceneLayout scene = flourish::lay_out_input(std::nullopt, {});
  const std::filesystem::path guide = std::filesystem::temp_directory_path() / "consumer-guide.svg";
  std::ofstream(guide) << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 300">
  <path id="curve" d="M20 250 C 120 0 280 300 380 50" fill="none" stroke="#000"/>
  <text x="150" y="160" font-size="40">Pam</text></svg>)";
  const flourish::SceneLayout drawn = flourish::lay_out_input(guide, {});
  std::filesystem::remove(guide);
  std::printf("install consumer: %zu proxies in the default scene, %zu along the guide\n",
              scene.layout.proxies.size(), drawn.layout.proxies.size());
  return scene.layout.proxies.empty() || drawn.layout.proxies.empty() ? 1 : 0;
}
