// SVG geometry: what flourish reads from an SVG file, as plain geometry.
//
// Every Document that read_svg() gives holds to these:
// - Coordinates are absolute, in the user units of the root element's viewBox, measured
//   from the viewBox's top-left corner (so the canvas is [0, width] x [0, height]); every
//   transform (element, group, nested svg, use, symbol) is applied.
// - Paths hold line and cubic Bezier segments only: quadratics are raised to cubics (exact)
//   and elliptical arcs are split into cubics of at most a quarter turn each (within 3e-4 of
//   the radius).
// - flatten() turns a path into polylines whose chords stay within the tolerance given.
// - Each item keeps its element's id, tag and line, the layers and named groups holding it
//   (Document::layer_of gives the innermost layer's label), and its paint (fill, stroke,
//   stroke width in document units, fill rule, opacity).
// - Reading is bounded: a file of at most 64 MB, 256 levels of nesting, 5,000,000 elements
//   drawn (counting each use), 5,000,000 path segments, 512 MB of geometry.
// No pugixml type appears here. Bad input is an InputError naming the file and the place
// (line:column, element id, character index in path data).
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "flourish/geometry.hpp"
#include "flourish/warning.hpp"

namespace flourish::svg {

// One segment from the current point: a cubic with controls c1, c2 ending at `to`; a line
// has its controls at a third and two thirds of the way.
struct Segment {
  Vec2 c1{}, c2{}, to{};
  bool line = false;
};

struct Subpath {
  Vec2 start{};
  std::vector<Segment> segments;
  bool closed = false;  // ends with Z: a line back to `start` is implied (not in segments)
};

using Path = std::vector<Subpath>;

// An affine map p -> (a x + c y + e, b x + d y + f), as SVG's matrix(a b c d e f).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // This map after `inner`: (*this * inner)(p) = this(inner(p)).
  Affine operator*(const Affine& inner) const;
  // How much the map scales lengths on average (sqrt of |det|), for stroke widths.
  double scale() const;
};

// Parses SVG path data (a `d` attribute) in the coordinates it is written in. Throws
// PathDataError with the character index of the first problem.
Path parse_path_data(std::string_view d);

struct PathDataError {
  std::size_t index = 0;  // character index into the path data
  std::string reason;
  bool limit = false;  // refused for its size (kMaxPathSegments), not as malformed
};

// Parses a transform list ("translate(10 20) rotate(45, 5, 5) ..."); the maps compose from
// left to right as SVG says (the rightmost applies first). Throws TransformError.
Affine parse_transform(std::string_view text);

struct TransformError {
  std::size_t index = 0;
  std::string reason;
};

Path transformed(const Path& path, const Affine& m);
// The same, in place.
void transform(Path& path, const Affine& m);

// Polylines, one per subpath (a closed one repeats its first point at the end), whose
// chords are within `tolerance` of the curve (each cubic split evenly, into at most 65,536
// pieces). Precondition: tolerance > 0.
std::vector<std::vector<Vec2>> flatten(const Path& path, double tolerance);
// How many points flatten() gives, at most, without making them: to refuse a path before
// flattening it costs too much.
std::size_t flattened_size(const Path& path, double tolerance);

enum class FillRule { nonzero, evenodd };
enum class LineJoin { miter, round, bevel };
enum class LineCap { butt, round, square };

// A group that names what it holds: an Inkscape layer (named by its label, or its id when
// it has none), or a g, nested svg or use with an id (Illustrator writes layers as groups
// named by id).
struct Group {
  std::size_t parent;  // the group holding it, or kNoGroup
  std::string name;
  bool layer = false;
  std::string id;       // its element's id (a layer's too), or empty
  bool cloned = false;  // drawn through a <use>: a clone's copy of the group, not the group
};

inline constexpr std::size_t kNoGroup = static_cast<std::size_t>(-1);

struct Item {
  std::string id;         // the element's id (a clone of one shape: the use element's), or empty
  std::string source_id;  // the id of the element that drew it (a clone's: the original's)
  std::string tag;        // path, rect, circle, ellipse, line, polyline, polygon, text, image, ...
  std::size_t group = kNoGroup;  // the innermost group holding it (Document::groups)
  int line = 0;                  // line of the element in the file (1-based)
  // Drawn through a <use>: a copy of the element where the clone is (its id is the use's
  // when the clone is of this one element, else the original's), not the element itself.
  bool cloned = false;
  Path path;         // empty for text and images, which librsvg draws
  std::string fill;  // the resolved paint as written ("#ff0000", "none", "url(#g)"...)
  std::string stroke;
  double stroke_width = 1.0;  // document units
  FillRule fill_rule = FillRule::nonzero;
  LineJoin line_join = LineJoin::miter;  // how the stroke turns at corners
  LineCap line_cap = LineCap::butt;      // how it ends on an open subpath
  double miter_limit = 4.0;              // stroke-miterlimit, at least 1
  double opacity = 1.0;  // opacity times fill-opacity, through the groups holding it

  bool filled() const { return fill != "none"; }
  bool stroked() const { return stroke != "none" && stroke_width > 0.0; }
};

struct Document {
  Vec2 origin{};     // the viewBox's top-left corner in the file's own user units
  double width = 0;  // the viewBox's size in user units
  double height = 0;
  double width_px = 0;  // the physical size in CSS px (96 per inch)
  double height_px = 0;
  std::vector<Item> items;     // visible elements in document order
  std::vector<Group> groups;   // the named groups holding them
  Warnings warnings;           // e.g. unsupported elements skipped (codes svg-*, guide-*)
  std::size_t crossings = 0;   // the paths' crossings with themselves (kMaxPathCrossings)
  std::size_t referenced = 0;  // what markers, masks, patterns... draw (kMaxReferencedWork)

  // The label of the innermost layer holding `item`, or empty.
  std::string layer_of(const Item& item) const;
};

struct ReadOptions {
  bool strict = false;  // warnings are errors
  // The user's languages, by which a <switch> chooses among children with systemLanguage:
  // tags as systemLanguage writes them ("fr", "fr-CA, en"). Never the process's locale, so
  // that a file reads the same wherever it is read.
  std::string language = "en";
  // Read as librsvg draws: path data up to its first error, an element malformed otherwise
  // skipped, instead of refused (the limits hold all the same). For documents that flourish
  // only hands to librsvg, such as an SVG shown as an <image>.
  bool lenient = false;
};

// Limits beyond which a file is refused (so no file can hang or exhaust the reader).
inline constexpr std::size_t kMaxSvgBytes = 64u << 20;
inline constexpr int kMaxSvgDepth = 256;
inline constexpr std::size_t kMaxPathSegments = 5000000;
// Crossings of a path with itself, over all the paths of a file (each as often as it is
// drawn): librsvg has Cairo tessellate every path it draws, which costs about a microsecond
// a crossing, so that a 150 KB scribble of 10,000 random strokes (11 million crossings) took
// seconds. A drawing's outlines cross themselves rarely; a 100,000-point random walk
// crosses itself about 200,000 times.
inline constexpr std::size_t kMaxPathCrossings = 250000;
// Elements and path segments of masks, markers, patterns, gradients and clip paths, counted
// each time librsvg draws them (a marker at every vertex that names it), over a file. One
// takes about 2 microseconds to draw to PNG, 8 to PDF and 12 to SVG: a 230 KB file of a
// 2,000-segment marker on a 20,000-point polyline took 67 s.
inline constexpr std::size_t kMaxReferencedWork = 1000000;

// Reads an SVG document's geometry (gzip data is decompressed first). `name` is the file as
// messages name it.
Document read_svg(std::string_view text, const std::string& name, const ReadOptions& options = {});
// Reads a file (at most kMaxSvgBytes); a missing or unreadable file is an InputError.
// Every function here that reads a file reads a gzip-compressed one (.svgz, Inkscape's
// "Compressed SVG") as well, told by its first two bytes; decompressed, it is held to the
// same kMaxSvgBytes.
Document load_svg(const std::filesystem::path& path, const ReadOptions& options = {});
// The text of an SVG file, read under the same limits (decompressed when it is gzip).
std::string read_svg_text(const std::filesystem::path& path);
// Whether bytes are gzip data (they start 1f 8b).
bool is_gzip(std::string_view bytes);
// The SVG text of bytes in memory, in UTF-8: decompressed when they are gzip, converted from
// UTF-16 (told by its byte-order mark) or ISO-8859-1 (told by the XML declaration). Throws
// InputError naming `name` for corrupt or truncated data, data that inflates past
// kMaxSvgBytes (a gzip bomb), or another declared encoding.
std::string svg_text(std::string bytes, const std::string& name);

// A layer written as two pieces of XML text, for layers of many elements (which a document
// tree would hold at tens of times their size): its definitions, and what it draws. Every id
// they hold starts with their layer's layer_prefix().
struct LayerPieces {
  std::string defs;
  std::string body;
};

// One layer of a composed drawing: an SVG document (as Cairo writes them), or, when `svg` is
// empty, `pieces`.
struct LayerDocument {
  std::string label;
  bool visible = true;
  std::string svg;
  LayerPieces pieces{};
};

// The prefix merge_layers gives every id of the layer at `index`: "l2-".
std::string layer_prefix(std::size_t index);

// One SVG of the layers in order: the first layer's size and viewBox (the first must be a
// document); each layer's drawing in a <g inkscape:groupmode="layer" inkscape:label="...">
// (style="display:none" when not visible); their defs merged, every id of a document given
// its layer's prefix so none collide. `title` becomes the document's <title>. Pieces are
// copied as they are, once: the time and memory are linear in the output.
std::string merge_layers(const std::vector<LayerDocument>& layers, const std::string& title);

// One copy of a motif in a drawing: which motif, and the SVG matrix(a b c d e f) that takes
// the motif's own coordinates to the drawing's.
struct Instance {
  std::size_t motif = 0;
  std::array<double, 6> matrix{1.0, 0.0, 0.0, 1.0, 0.0, 0.0};
};

// A motif as instances_layer takes it: its name, what it draws (an SVG document as Cairo
// writes it; empty for a motif no instance uses) and its box, 0 0 width height.
struct MotifDocument {
  std::string name;
  std::string svg;
  double width = 0.0, height = 0.0;
};

// A layer holding each motif once, in its defs, as a group (`prefix` "motif" and its index;
// labelled with the motif's name, clipped to its box) of what its document draws, and a
// <use> of it for every instance, in order, clipped to the canvas (0 0 width height) unless
// `clip` is false: the file says each motif once however many elements show it. `prefix` is
// the layer's layer_prefix(). Throws std::invalid_argument for an instance of a motif with no
// document.
LayerPieces instances_layer(const std::vector<MotifDocument>& motifs,
                            const std::vector<Instance>& instances, double width, double height,
                            const std::string& prefix, bool clip = true);

// A document of one group, <g id="PREFIXornament">, holding `pieces` (an instances_layer) at
// `origin`: the elements in the coordinates of a drawing whose viewBox is `origin`, `width` x
// `height`, and whose size is `width_pt` x `height_pt` points. The maps of a symmetric layout
// (Layout::symmetry), in the group's coordinates, go in its data-flourish-symmetry attribute,
// "a b c d e f" each (SVG's matrix order), separated by ";": what draws the curves again
// (the Inkscape effect clones the selected paths under each).
std::string group_document(const LayerPieces& pieces, Vec2 origin, double width, double height,
                           double width_pt, double height_pt, const std::string& prefix,
                           const std::vector<Isometry>& symmetry = {});

// A person's own drawing as the artwork layer keeps it: the document (as normalized_svg
// writes it), its viewport (0 0 width height, where its viewBox is fitted) and the matrix
// from that viewport to the drawing, and the folder its images are read from.
struct ArtworkCopy {
  std::string name;  // the file, for labels
  std::string svg;
  double width = 0.0, height = 0.0;
  std::array<double, 6> matrix{1.0, 0.0, 0.0, 1.0, 0.0, 0.0};
  std::filesystem::path base_dir;
  // The artwork drawn (an SVG document of the whole drawing's size, as Cairo writes it), for
  // one that holds a style sheet: copied, the sheet would style the whole drawing.
  std::function<std::string()> drawn{};
};

// A layer of each artwork as its person drew it, to go on editing (text stays text, in its
// font): the document's root as a nested <svg> of its viewport, under a group of the
// matrix. Scripts, event attributes, animation, foreign objects and Inkscape's page
// settings are dropped, and links to script; an image of a file in `base_dir` (or below) is
// embedded as a data: URL (64 MB of them in all), any other (remote, missing, not an image)
// is dropped, as librsvg would not draw it either, and so is any reference to another file.
// A document holding a style sheet is `drawn` instead (its ids given `prefix`) when that is
// given; without it, copied like the rest, its sheet styling the whole drawing. Ids stay as drawn
// unless an earlier artwork or the composed drawing (`layer-…`, `l<k>-…`) holds them: then they
// take `prefix` and the artwork's number, and so do the references to them.
LayerPieces artwork_layer(const std::vector<ArtworkCopy>& artworks, const std::string& prefix);

struct Circle {
  Vec2 centre{};
  double radius = 0.0;
};

// A layer of circles, each stroked `line_width` wide with a dot of 1.5 line widths at its
// centre, in `colour` ("rgb(...)") at `opacity`, clipped to the canvas (0 0 width height):
// the proxies as the buffer window shows them, as <circle> elements.
LayerPieces circles_layer(const std::vector<Circle>& circles, double line_width,
                          const std::string& colour, double opacity, double width, double height,
                          const std::string& prefix);

// The document as pugixml writes it back: well-formed, without its DOCTYPE (so that no
// entity is ever declared, let alone expanded, when librsvg reads it), every <switch>
// reduced to the child options.language chooses (so that librsvg, which would choose by the
// process's locale, draws what the reader read). Throws InputError for malformed XML.
std::string normalized_svg(std::string_view text, const std::string& name,
                           const ReadOptions& options = {});

// The files librsvg may open when it draws `text` (`name` in messages) from the folder
// `base_dir`: what its href attributes, url() references and CSS @import rules name, and
// what those documents and style sheets name in turn, at any depth, as far as they lie in
// `base_dir` (librsvg opens nothing outside it). Throws InputError when one exists and is not
// a regular file (a named pipe would stall the drawing), or beyond 100 documents or 10,000
// files named.
std::vector<std::filesystem::path> referenced_files(std::string_view text, const std::string& name,
                                                    const std::filesystem::path& base_dir);

// The document with every paint colour inverted (255 - each channel, alpha kept): in
// presentation attributes (fill, stroke, stop-color, flood-color, lighting-color, color),
// style attributes and <style> sheets, paint fallbacks after url(); the initial black fill
// and color become white, as does a gradient stop without a colour. Gradients, patterns and
// everything else stay vector. Throws InputError naming `name` on malformed XML.
std::string invert_colours(std::string_view text, const std::string& name);

}  // namespace flourish::svg
