// Helpers shared by the scene layer's files; not part of the public API.
// No JSON library types appear here, so that only scene_json.cpp and layout_json.cpp see one.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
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

// The known key nearest to `key`, when it is close enough to be a likely typo; else empty.
std::string_view nearest_key(std::string_view key, std::span<const std::string_view> known);

// The first problem of a motif list (a scene's /motifs/list or a style's /motifs), or none.
std::optional<InputProblem> motif_list_problem(const std::vector<MotifEntry>& list,
                                               const std::string& pointer);

}  // namespace flourish::detail
