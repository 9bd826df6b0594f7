// What the flourish command and the editor open: nothing (the built-in default scene), a
// scene file, or a guide drawing with an optional settings scene; its artwork (a guide's
// own, a scene's imports) drawn by librsvg into the occupancy grid's raster. This is where
// the scene, SVG and render layers meet; it reads files but never prints or exits.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flourish/artwork.hpp"
#include "flourish/guide.hpp"
#include "flourish/motif.hpp"
#include "flourish/render.hpp"
#include "flourish/scene.hpp"

namespace flourish {

struct OpenOptions {
  // Settings for a guide (SCENE.md keys; the guide brings canvas, curves and no-draw).
  std::optional<std::filesystem::path> settings{};
  bool strict = false;        // an SVG warning (an unsupported element skipped) is an error
  double artwork_cell = 1.0;  // canvas units per cell of the artwork mask, > 0
  std::optional<std::uint64_t> seed{};  // replaces the scene's seed
  // Draw with this style instead of the scene's (and instead of its own motifs.list): a
  // built-in style name, or a style file's path (read where it is: the person named it).
  std::optional<std::string> style{};
  // The user's languages, by which SVG <switch> elements choose (svg::ReadOptions::language):
  // the reader never looks at the process's locale.
  std::string language = "en";
  // Load and measure every motif when a Plan is made (so that drawing it cannot fail); off,
  // they are measured when first drawn (ink balance measures them regardless).
  bool measure_motifs = true;
  // A guide's curves and no-draw regions chosen by id instead of by its layers' names (an
  // Inkscape selection); an InputError for a scene.
  svg::GuideSelection selection{};
};

enum class InputKind { default_scene, scene, guide };

struct Project {
  InputKind kind = InputKind::default_scene;
  std::string name;           // the input as messages name it
  std::filesystem::path dir;  // where its relative paths resolve
  // A guide's settings file, where its style and imports resolve; empty without one.
  std::string settings_name;
  std::filesystem::path settings_dir;
  Scene scene;                    // complete: a guide's canvas, curves and no-draw are in it
  std::vector<Artwork> artworks;  // a guide's own artwork, then the scene's imports
  std::size_t artwork_items = 0;  // a guide's artwork elements
  std::size_t text_items = 0;     // ... of which text
  std::size_t crossings = 0;      // a guide's paths' crossings with themselves
  std::size_t referenced = 0;     // ... and what its markers, masks and patterns draw
  std::size_t elements = 0;       // an SVG's visible elements, all told
  double width_px = 0.0;          // an SVG's physical size in CSS px
  double height_px = 0.0;
  // The canvas's top-left corner in the user units of the drawing it is: a guide's viewBox
  // origin, (0, 0) for a scene.
  Vec2 origin{};
  Warnings warnings;
  std::string language = "en";  // OpenOptions::language, for the motifs it draws
};

// Guides are told from scenes by their extension (.svg, .json), else by their first
// character ('<' or '{'). Throws InputError for every bad input, naming the file and place.
Project open_input(const std::optional<std::filesystem::path>& input, const OpenOptions& options);

// A scene made in code as open_input opens a scene file: named `name` in messages, its
// relative paths resolving against `dir`, its imports read.
Project open_scene(Scene scene, const std::string& name, const std::filesystem::path& dir,
                   const OpenOptions& options);

// Draws the artwork, checks the scene and lays it out. Throws InputError as above.
SceneLayout lay_out_project(const Project& project, const OpenOptions& options);
// All of it but the layout (prepare_scene for a project): what Plan holds.
SceneLayout prepare_project(const Project& project, const OpenOptions& options);

// open_input, then lay_out_project: what `flourish layout` does.
SceneLayout lay_out_input(const std::optional<std::filesystem::path>& input,
                          const OpenOptions& options);

// Every file a laid-out project reads, as found: the input, a guide's settings, imported
// artwork, the style file and the motif files that exist. An output must be none of them.
std::vector<std::filesystem::path> files_read(const Project& project, const SceneLayout& result);

// What render() needs to draw a laid-out project: its canvas at its physical size, its
// artwork, each effective motif loaded (a motif file resolves against the scene's folder —
// a guide's settings' — then the motif library, and must lie in one of them; an entry with
// no file draws no element), the curves as the scene shows them, its layers. Throws
// InputError for a motif file that is missing or bad.
Drawing drawing_for(const Project& project, const SceneLayout& result);
// The same with the motifs given (measure_motifs), so nothing is read or measured.
Drawing drawing_for(const Project& project, const SceneLayout& result,
                    std::vector<std::optional<Motif>> motifs);
// Each effective motif of a laid-out (or prepared) project loaded and measured, in list order;
// none for an entry with no file. Throws InputError as drawing_for.
std::vector<std::optional<Motif>> measure_motifs(const Project& project, const SceneLayout& result);

// The style --style (OpenOptions::style) names: a built-in name (motif_library_dir()/styles),
// or a style file's path, read where it is. Throws InputError naming it, or for a built-in
// name the library lacks, `source` (the option or command that named it).
Style style_option(const std::string& style, const std::string& source = "--style");

// Motif i of a style, measured (its file beside the style file, then in the library), and
// the file alone. Throw InputError naming the style file and /motifs/i/file.
Motif style_motif(const Style& style, std::size_t i);
std::filesystem::path style_motif_file(const Style& style, std::size_t i);

// A style's contact sheet: each motif upright in a cell on its largest proxy (the circle
// shown), its file name under it, then the default scene's S-curve laid out with the style,
// on the style's page colour. `layout` holds the proxies the drawing points to.
struct StyleSheet {
  std::unique_ptr<Layout> layout;
  Drawing drawing;
};
// Throws InputError for a motif that is missing or bad, naming the style file.
StyleSheet style_sheet(const Style& style);

// A few lines for people on what a file holds: for a scene its canvas, curves, no-draw
// regions, seeding and imports; for an SVG its size, layers, and the curves, no-draw
// regions and artwork it would give as a guide (or, with none marked, how to mark them).
// Throws InputError when the file is wrong, or when layout, render or cut would refuse it on
// opening it (a style or motif file missing or malformed, an import that cannot be read).
// An SVG with no curves marked is described as a motif, with `motif`'s anchor and up.
std::string describe_input(const std::filesystem::path& input, const OpenOptions& options,
                           const MotifOptions& motif = {});

}  // namespace flourish
