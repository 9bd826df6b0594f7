// Opens the built-in default scene, and a guide drawing written here, through the installed
// library's engine (flourish::Plan), lays both out and draws the guide to PDF; exits 0 when
// both layouts have proxies and the PDF was drawn.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "flourish/plan.hpp"

int main() {
  const flourish::Plan scene = flourish::Plan::open(std::nullopt);
  const flourish::SceneLayout laid = scene.lay_out();
  const std::filesystem::path guide = std::filesystem::temp_directory_path() / "consumer-guide.svg";
  std::ofstream(guide) << R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 300">
  <path id="curve" d="M20 250 C 120 0 280 300 380 50" fill="none" stroke="#000"/>
  <text x="150" y="160" font-size="40">Pam</text></svg>)";
  const flourish::Plan drawing = flourish::Plan::open(guide);
  std::filesystem::remove(guide);
  const flourish::SceneLayout drawn = drawing.lay_out();
  const std::string pdf = flourish::render(drawing.drawing(drawn), flourish::RenderFormat::pdf, {});
  std::printf(
      "install consumer: %zu proxies in the default scene, %zu along the guide, a %zu-byte PDF\n",
      laid.layout.proxies.size(), drawn.layout.proxies.size(), pdf.size());
  return laid.layout.proxies.empty() || drawn.layout.proxies.empty() || pdf.size() < 1000 ? 1 : 0;
}
