// The engine: an input opened once into a plan, which then lays out and draws as often as a
// program needs (the command once, an editor on every change, the cut output from the same
// placement). This is the entry point to use; the functions of project.hpp and scene.hpp
// are its stages, kept for programs that need one of them alone.
//
// What a Plan guarantees once Plan::open or Plan::from_scene has returned (they throw one
// InputError naming the file and place for every bad input, and read nothing more after):
// - every value is in range: scene_problem() and check_layout_input() find nothing;
// - the style is resolved; with OpenOptions::measure_motifs (the default) every motif file is
//   resolved where flourish may read it, loaded and measured, once in the process (later
//   plans of the same bytes reuse the measurement), its document normalized for librsvg (no
//   DOCTYPE, <switch> resolved by OpenOptions::language); without it, that happens when the
//   plan is first drawn (or at once for ink balance), and drawing() may throw InputError;
// - a guide's artwork and a scene's imports are drawn into the layout's coverage mask, and
//   ink balance has each motif's ink.
// So lay_out() cannot fail (but for memory), and drawing() gives what render() draws
// without reading a file; render() of it fails only on the machine, or for a PNG too large
// for its dpi.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flourish/cut.hpp"
#include "flourish/project.hpp"

namespace flourish {

class Plan {
 public:
  // The input as the command opens it: nothing (the default scene), a scene file, or a guide
  // drawing with OpenOptions::settings.
  static Plan open(const std::optional<std::filesystem::path>& input,
                   const OpenOptions& options = {});
  // A scene made in code; its relative paths (style, motifs, imports) resolve against `dir`.
  static Plan from_scene(Scene scene, const std::string& name, const std::filesystem::path& dir,
                         const OpenOptions& options = {});

  const Project& project() const { return project_; }
  const Scene& scene() const { return project_.scene; }
  // The resolved scene: effective motif list, style, LayoutInput (layout empty).
  const SceneLayout& resolved() const { return prepared_; }
  const LayoutInput& input() const { return prepared_.input; }
  // What opening it said (SVG elements skipped, a style not found), before any layout's own.
  const Warnings& warnings() const { return prepared_.layout.warnings; }
  // Each motif of the effective list measured, none for an entry with no file; empty when
  // the plan was opened without measure_motifs.
  const std::vector<std::optional<Motif>>& motifs() const { return motifs_; }

  // The layout, with the plan's warnings before its own. Bit-identical each time.
  SceneLayout lay_out() const;
  // The same into `out`, reusing its memory and `layouter`'s (an editor's loop).
  void lay_out(Layouter& layouter, SceneLayout& out) const;
  // What render() draws for `laid_out` (a result of lay_out(), which must outlive it). A
  // plan opened without measure_motifs measures its motifs here, which may throw InputError.
  Drawing drawing(const SceneLayout& laid_out) const;
  Drawing drawing(const SceneLayout&& laid_out) const = delete;  // it would dangle
  // The cut of `laid_out` (a result of lay_out()) by the scene's cut settings: the same
  // elements render() draws, outlined. Throws InputError for settings the page cannot hold or
  // a motif that cannot be outlined (and, opened without measure_motifs, as drawing() does).
  Cut cut(const SceneLayout& laid_out) const;
  // Every file the plan read: an output must be none of them.
  std::vector<std::filesystem::path> files_read() const;

 private:
  Plan() = default;
  void finish(const OpenOptions& options);
  Project project_;
  SceneLayout prepared_;
  std::vector<std::optional<Motif>> motifs_;
};

}  // namespace flourish
