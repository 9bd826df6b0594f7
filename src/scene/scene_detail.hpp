// Helpers shared by the scene layer's files; not part of the public API.
// No JSON library types appear here, so that only scene_json.cpp and layout_json.cpp see one.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "flourish/scene.hpp"

namespace flourish::detail {

// The whole of a regular file of at most kMaxSceneBytes. Throws InputError naming the file
// as `name` when it is missing, a folder, too large or unreadable.
std::string read_text_file(const std::filesystem::path& path, const std::string& name);

// Whether `style` is a built-in style name: letters, digits, '-' and '_', so that a name can
// never reach outside the styles folder.
bool is_style_name(std::string_view style);

// The work budgets of docs/scene.md for a scene whose curves' control polygons are
// `curve_length` long: samples for curve seeding, candidates for blue noise. Calls
// fail(pointer, reason), which must throw, on the first one exceeded.
void check_budgets(const Scene& scene, double curve_length,
                   const std::function<void(const std::string&, const std::string&)>& fail);

// The length of a curve's control polygon (of its Bezier controls for a guide's curve).
double control_polygon_length(const SceneCurve& curve);

// The shortest text that reads back as `value` ("5", "0.1", "1131.3708498984761").
std::string format_number(double value);

}  // namespace flourish::detail
