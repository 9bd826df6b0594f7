// Layer documents (one SVG per layer, as Cairo writes them) merged into one SVG with an
// Inkscape layer each.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "../io/read_file.hpp"
#include "../io/utf8.hpp"
#include "flourish/error.hpp"
#include "flourish/limits.hpp"
#include "flourish/svg.hpp"
#include "svg_detail.hpp"
#include "svg_xml.hpp"

namespace flourish::svg {
namespace {

using Names = std::map<std::string, std::string>;  // old id -> new id

// `value` with each reference to an id of `names` ("#id" as a whole href, "url(#id)"
// anywhere) renamed.
std::string renamed_references(std::string_view value, bool href, const Names& names) {
  if (href) {
    if (value.starts_with("#")) {
      if (const auto it = names.find(std::string(value.substr(1))); it != names.end()) {
        return "#" + it->second;
      }
    }
    return std::string(value);
  }
  std::string out;
  std::size_t i = 0;
  while (i < value.size()) {
    const std::size_t at = value.find("url(#", i);
    if (at == std::string_view::npos) break;
    const std::size_t close = value.find(')', at);
    if (close == std::string_view::npos) break;
    const std::string id(value.substr(at + 5, close - at - 5));
    out.append(value.substr(i, at + 5 - i));
    const auto it = names.find(id);
    out += it != names.end() ? it->second : id;
    i = close;
  }
  out.append(value.substr(i));
  return out;
}

// New names for the ids of a layer's document, in document order: the layer's prefix, the
// id's letters, a counter. Cairo numbers its ids across a whole process; these depend on
// the document alone, so the same drawing gives the same bytes.
void name_ids(const pugi::xml_node& node, const std::string& prefix, Names& names) {
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (const pugi::xml_attribute id = c.attribute("id")) {
      std::string base = id.value();
      while (!base.empty() &&
             (std::isdigit(static_cast<unsigned char>(base.back())) || base.back() == '-')) {
        base.pop_back();
      }
      names.emplace(id.value(), prefix + base + std::to_string(names.size() + 1));
    }
    name_ids(c, prefix, names);
  }
}

void rename(pugi::xml_node node, const Names& names) {
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    for (pugi::xml_attribute a : c.attributes()) {
      const std::string_view name = a.name();
      if (name == "id") {
        if (const auto it = names.find(a.value()); it != names.end())
          a.set_value(it->second.c_str());
      } else {
        const bool href = name == "href" || name.ends_with(":href");
        const std::string v = renamed_references(a.value(), href, names);
        if (v != a.value()) a.set_value(v.c_str());
      }
    }
    rename(c, names);
  }
}

pugi::xml_node svg_root(pugi::xml_document& out) {
  pugi::xml_node root = out.append_child("svg");
  root.append_attribute("xmlns") = xml::kSvgNs;
  root.append_attribute("xmlns:xlink") = xml::kXlinkNs;
  root.append_attribute("version") = "1.1";
  return root;
}

// An element and what it holds, as saved() writes them, without the XML declaration.
std::string printed(const pugi::xml_node& node) {
  std::ostringstream text;
  node.print(text, "", pugi::format_raw);
  return text.str();
}

std::string saved(const pugi::xml_document& doc) {
  std::ostringstream text;
  doc.save(text, "", pugi::format_raw);
  return text.str();
}

// Text written apart from a document tree (a layer's pieces) stands in it as a comment
// "piece K" until the tree is saved (spliced). pugixml keeps no comment of what it
// parses (parse_default), so these are the only comments a saved tree holds.
constexpr std::string_view kPieceMark = "<!--piece ";

void mark_piece(pugi::xml_node parent, std::size_t k) {
  parent.append_child(pugi::node_comment).set_value(("piece " + std::to_string(k)).c_str());
}

// Saved `text`, each of its piece marks replaced by its piece of text.
std::string spliced(const std::string& text, const std::vector<const std::string*>& pieces) {
  std::size_t found = 0;
  std::size_t size = text.size();
  for (const std::string* p : pieces) size += p->size();
  std::string out;
  out.reserve(size);
  std::size_t i = 0;
  for (std::size_t at; (at = text.find(kPieceMark, i)) != std::string::npos;) {
    const std::size_t k = std::stoul(text.substr(at + kPieceMark.size()));
    out.append(text, i, at - i);
    out += *pieces.at(k);
    i = text.find("-->", at) + 3;
    ++found;
  }
  if (found != pieces.size()) throw std::logic_error("spliced: a piece mark is missing");
  out.append(text, i);
  return out;
}

// Numbers as a drawing needs them: seven significant digits, a hundredth of a micrometre on
// a metre-wide page.
std::string number(double v) { return format_number(v, 7); }

// Each id of a parsed document (`doc`) given `prefix` first, so that none collides with
// another document's; then what it draws copied into `group` and its definitions into
// `defs`.
void take_document(const pugi::xml_node& doc, const std::string& prefix, pugi::xml_node defs,
                   pugi::xml_node group) {
  Names names;
  name_ids(doc, prefix, names);
  rename(doc, names);
  for (pugi::xml_node c = doc.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (xml::local_name(c) == "defs") {
      for (pugi::xml_node d = c.first_child(); d; d = d.next_sibling()) defs.append_copy(d);
    } else {
      group.append_copy(c);
    }
  }
}

// Text as XML 1.0 may hold it, for names a drawing carries (a title, a label): a control
// character or a byte that is not UTF-8 becomes U+FFFD (pugixml writes "&#01;", which no
// XML reader takes).
std::string xml_text(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = io::utf8_sequence(s, i);
    if (n == 0 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r')) {
      out += "\uFFFD";
      i += std::max<std::size_t>(n, 1);
      continue;
    }
    out.append(s, i, n);
    i += n;
  }
  return out;
}

std::string layer_id(const std::string& label) {
  std::string id = "layer-";
  for (char c : label) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return id;
}

// A clip path of the rectangle 0 0 width height, as `id`, in `defs`.
void clip_rectangle(pugi::xml_node defs, const std::string& id, double width, double height) {
  pugi::xml_node clip = defs.append_child("clipPath");
  clip.append_attribute("id") = id.c_str();
  pugi::xml_node rect = clip.append_child("rect");
  rect.append_attribute("width") = number(width).c_str();
  rect.append_attribute("height") = number(height).c_str();
}

// RFC 4648 base64, for data: URLs.
std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return out;
}

// The media type of an image file by its first bytes (what librsvg goes by too); empty for
// what is no image (a text file named as one is not embedded).
std::string media_type(std::string_view bytes) {
  if (bytes.starts_with("\x89PNG")) return "image/png";
  if (bytes.starts_with("\xff\xd8")) return "image/jpeg";
  if (bytes.starts_with("GIF8")) return "image/gif";
  if (bytes.starts_with("RIFF") && bytes.size() >= 12 && bytes.substr(8, 4) == "WEBP")
    return "image/webp";
  if (bytes.starts_with("BM")) return "image/bmp";
  if (is_gzip(bytes)) return "image/svg+xml";  // .svgz
  const std::string_view head = bytes.substr(0, 4096);
  const std::size_t start = head.find_first_not_of(" \t\r\n\xef\xbb\xbf");
  if (start != std::string_view::npos && head[start] == '<' &&
      head.find("<svg") != std::string_view::npos)
    return "image/svg+xml";
  return {};
}

bool starts_with_lower(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  }
  return true;
}

// A URL's scheme in lower case ("javascript", "https"; "" for a relative one or a fragment),
// as a browser reads it: spaces and control characters dropped.
std::string scheme_of(std::string_view url) {
  std::string plain;
  for (char c : url) {
    if (static_cast<unsigned char>(c) > 0x20)
      plain += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  const std::size_t colon = plain.find(':');
  if (colon == std::string::npos || colon == 0) return {};
  for (std::size_t i = 0; i < colon; ++i) {
    const char c = plain[i];
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return {};
  }
  return plain.substr(0, colon);
}

// `value` with every url(...) that is not a fragment of this document ("#id") made "none":
// nothing in a copied drawing reaches for another file or the network.
std::string local_urls_only(std::string_view value) {
  std::string out;
  std::size_t i = 0;
  for (std::size_t at; (at = value.find("url(", i)) != std::string_view::npos;) {
    const std::size_t close = value.find(')', at);
    if (close == std::string_view::npos) break;
    std::string_view inner = value.substr(at + 4, close - at - 4);
    while (!inner.empty() &&
           (inner.front() == ' ' || inner.front() == '"' || inner.front() == '\''))
      inner.remove_prefix(1);
    out.append(value.substr(i, at - i));
    if (inner.starts_with('#')) {
      out.append(value.substr(at, close + 1 - at));
    } else {
      out += "none";
    }
    i = close + 1;
  }
  out.append(value.substr(i));
  return out;
}

// What a copy of a person's drawing must not carry into the composed one (artwork_layer).
struct Sanitiser {
  std::filesystem::path base;  // the folder its images may come from
  std::filesystem::path canonical;
  std::size_t* budget = nullptr;                  // embedded bytes left, for all artworks
  std::map<std::string, std::string> embedded{};  // file -> data: URL

  // The data: URL of the image file `file` names, or empty: outside the folder, missing, not
  // an image, or past the budget.
  std::string data_url(const std::string& file) {
    if (base.empty()) return {};
    const std::filesystem::path path =
        std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base / file;
    if (!io::within_canonical(path, canonical)) return {};
    auto [it, fresh] = embedded.emplace(path.lexically_normal().string(), "");
    if (fresh) {
      try {
        const std::string bytes =
            io::read_regular_file(path, path.string(), kMaxSvgBytes, "too large");
        if (const std::string type = media_type(bytes); !type.empty())
          it->second = "data:" + type + ";base64," + base64(bytes);
      } catch (const InputError&) {
      }
    }
    if (it->second.size() > *budget) return {};
    *budget -= it->second.size();
    return it->second;
  }

  // Scripts, event attributes, animation (which may set either), foreign content and
  // Inkscape's page settings go; a link that runs script loses its target; an image of a file
  // in the folder is embedded, any other image (remote, missing, past the budget) goes, as
  // librsvg would not draw it either; a reference to another file or the network goes.
  void clean(pugi::xml_node node) {
    static const std::set<std::string_view> kDropped{
        "script",        "handler",      "namedview",        "foreignObject", "set",    "animate",
        "animateMotion", "animateColor", "animateTransform", "discard",       "iframe", "listener"};
    for (pugi::xml_node c = node.first_child(); c;) {
      const pugi::xml_node next = c.next_sibling();
      if (c.type() != pugi::node_element) {
        c = next;
        continue;
      }
      const std::string_view tag = xml::local_name(c);
      bool drop = kDropped.count(tag) != 0;
      for (pugi::xml_attribute a = c.first_attribute(); a && !drop;) {
        const pugi::xml_attribute after = a.next_attribute();
        const std::string_view name = a.name();
        const std::string_view value = a.value();
        if (starts_with_lower(name, "on")) {
          c.remove_attribute(a);
        } else if (name == "href" || name.ends_with(":href")) {
          const std::string scheme = scheme_of(value);
          const std::size_t at = value.find_first_not_of(" \t\r\n");
          const bool fragment = at != std::string_view::npos && value[at] == '#';
          if (tag == "image" || tag == "feImage") {
            if (scheme == "data" || fragment) {
              // kept: in the document already
            } else if (const std::string file = url_file(value); !file.empty()) {
              const std::string url = data_url(file);
              if (url.empty()) {
                drop = true;
              } else {
                a.set_value(url.c_str());
              }
            } else {
              drop = true;  // another scheme: nothing is fetched
            }
          } else if (tag == "a") {
            if (scheme == "javascript" || scheme == "vbscript" || scheme == "data")
              c.remove_attribute(a);
          } else if (!fragment) {
            drop = tag == "use" || tag == "tref";  // of another file: not drawn here
            if (!drop) c.remove_attribute(a);
          }
        } else if (value.find("url(") != std::string_view::npos) {
          const std::string local = local_urls_only(value);
          if (local != value) a.set_value(local.c_str());
        }
        a = after;
      }
      if (drop) {
        node.remove_child(c);
      } else {
        // The guide's curves and no-draw regions stay, hidden as Inkscape hides a layer.
        if (pugi::xml_attribute style = c.attribute("style")) {
          const std::string_view v = style.value();
          if (v.ends_with(xml::kHiddenGeometry)) {
            style.set_value(
                (std::string(v.substr(0, v.size() - std::strlen(xml::kHiddenGeometry))) +
                 ";display:none")
                    .c_str());
          }
        }
        clean(c);
      }
      c = next;
    }
  }
};

// Whether the document holds a style sheet (which, copied, would apply to all the drawing).
bool has_style_sheet(const pugi::xml_node& node) {
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (xml::local_name(c) == "style" || has_style_sheet(c)) return true;
  }
  return false;
}

// Whether `id` is one the composed drawing gives its own elements: "layer-..." or "l<k>-...".
bool composed_id(std::string_view id) {
  if (id.starts_with("layer-")) return true;
  if (!id.starts_with('l')) return false;
  std::size_t i = 1;
  while (i < id.size() && std::isdigit(static_cast<unsigned char>(id[i]))) ++i;
  return i > 1 && i < id.size() && id[i] == '-';
}

// New names for the ids of `node` that are taken (by an earlier artwork, or as composed_id):
// `prefix` first; every id, new or kept, then taken.
void claim_ids(const pugi::xml_node& node, const std::string& prefix, std::set<std::string>& taken,
               Names& names) {
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (const pugi::xml_attribute id = c.attribute("id")) {
      std::string name = id.value();
      if (taken.count(name) != 0 || composed_id(name)) {
        std::string renamed = prefix + name;
        for (int k = 2; taken.count(renamed) != 0; ++k)
          renamed = prefix + name + "-" + std::to_string(k);
        names.emplace(name, renamed);
        name = renamed;
      }
      taken.insert(name);
    }
    claim_ids(c, prefix, taken, names);
  }
}

// The children of `node` saved one after another.
std::string saved_children(const pugi::xml_node& node) {
  std::string out;
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) out += printed(c);
  return out;
}

}  // namespace

std::string layer_prefix(std::size_t index) {
  std::string prefix = "l";  // (appended in steps: GCC 12 warns falsely on "l" + ... + "-")
  prefix += std::to_string(index);
  prefix += '-';
  return prefix;
}

std::string merge_layers(const std::vector<LayerDocument>& layers, const std::string& title) {
  pugi::xml_document out;
  pugi::xml_node root = svg_root(out);
  root.append_attribute("xmlns:inkscape") = xml::kInkscapeNs;
  if (!title.empty()) root.append_child("title").text() = xml_text(title).c_str();
  pugi::xml_node defs = root.append_child("defs");
  std::vector<const std::string*> pieces;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const LayerDocument& layer = layers[k];
    pugi::xml_node group = root.append_child("g");
    group.append_attribute("id") = layer_id(layer.label).c_str();
    group.append_attribute("inkscape:groupmode") = "layer";
    group.append_attribute("inkscape:label") = xml_text(layer.label).c_str();
    if (!layer.visible) group.append_attribute("style") = "display:none";
    if (layer.svg.empty()) {
      mark_piece(defs, pieces.size());
      pieces.push_back(&layer.pieces.defs);
      mark_piece(group, pieces.size());
      pieces.push_back(&layer.pieces.body);
      continue;
    }
    xml::Parsed parsed = xml::parse(layer.svg, "layer " + layer.label);
    const pugi::xml_node doc = parsed.doc.document_element();
    if (k == 0) {
      for (const char* a : {"width", "height", "viewBox"}) {
        if (const pugi::xml_attribute v = doc.attribute(a)) root.append_attribute(a) = v.value();
      }
    }
    take_document(doc, layer_prefix(k), defs, group);
  }
  return spliced(saved(out), pieces);
}

LayerPieces instances_layer(const std::vector<MotifDocument>& motifs,
                            const std::vector<Instance>& instances, double width, double height,
                            const std::string& prefix, bool clip) {
  pugi::xml_document tree;
  pugi::xml_node defs = tree.append_child("defs");
  std::vector<std::string> hrefs(motifs.size());
  for (std::size_t k = 0; k < motifs.size(); ++k) {
    const MotifDocument& m = motifs[k];
    if (m.svg.empty()) continue;
    const std::string id = prefix + "motif" + std::to_string(k);
    hrefs[k] = "<use xlink:href=\"#" + id + "\" transform=\"matrix(";
    xml::Parsed parsed = xml::parse(m.svg, "motif " + m.name);
    // Cairo leaves out a clip as large as its page, so the box is clipped here, as PDF and
    // PNG clip each motif to its box.
    clip_rectangle(defs, id + "-box", m.width, m.height);
    pugi::xml_node group = defs.append_child("g");
    group.append_attribute("id") = id.c_str();
    // The file alone: the output names no folder of the machine that made it.
    group.append_attribute("inkscape:label") =
        xml_text(std::filesystem::path(m.name).filename().string()).c_str();
    group.append_attribute("clip-path") = ("url(#" + id + "-box)").c_str();
    take_document(parsed.doc.document_element(), id + "-", defs, group);
  }
  if (clip) clip_rectangle(defs, prefix + "canvas", width, height);
  LayerPieces out{saved_children(defs), {}};

  std::string& body = out.body;
  body.reserve(instances.size() * 96 + 64);
  if (clip) body += "<g clip-path=\"url(#" + prefix + "canvas)\">";
  for (const Instance& e : instances) {
    if (hrefs.at(e.motif).empty()) {
      throw std::invalid_argument("instances_layer: an instance of a motif with no drawing");
    }
    body += hrefs.at(e.motif);
    for (std::size_t i = 0; i < e.matrix.size(); ++i) {
      if (i > 0) body += ',';
      body += number(e.matrix[i]);
    }
    body += ")\"/>";
  }
  if (clip) body += "</g>";
  return out;
}

std::string group_document(const LayerPieces& pieces, Vec2 origin, double width, double height,
                           double width_pt, double height_pt, const std::string& prefix,
                           const std::vector<Isometry>& symmetry) {
  pugi::xml_document out;
  pugi::xml_node root = svg_root(out);
  root.append_attribute("xmlns:inkscape") = xml::kInkscapeNs;
  root.append_attribute("width") = (number(width_pt) + "pt").c_str();
  root.append_attribute("height") = (number(height_pt) + "pt").c_str();
  root.append_attribute("viewBox") =
      (number(origin.x) + " " + number(origin.y) + " " + number(width) + " " + number(height))
          .c_str();
  mark_piece(root.append_child("defs"), 0);
  pugi::xml_node group = root.append_child("g");
  group.append_attribute("id") = (prefix + "ornament").c_str();
  group.append_attribute("inkscape:label") = "ornament";
  if (origin != Vec2{}) {
    group.append_attribute("transform") =
        ("translate(" + number(origin.x) + "," + number(origin.y) + ")").c_str();
  }
  if (!symmetry.empty()) {
    std::string maps;
    for (const Isometry& g : symmetry) {
      if (!maps.empty()) maps += ";";
      maps += number(g.linear[0][0]) + " " + number(g.linear[0][1]) + " " + number(g.linear[1][0]) +
              " " + number(g.linear[1][1]) + " " + number(g.offset.x) + " " + number(g.offset.y);
    }
    group.append_attribute("data-flourish-symmetry") = maps.c_str();
  }
  mark_piece(group, 1);
  return spliced(saved(out), {&pieces.defs, &pieces.body});
}

LayerPieces artwork_layer(const std::vector<ArtworkCopy>& artworks, const std::string& prefix) {
  LayerPieces out;
  std::set<std::string> taken;
  std::size_t budget = kMaxSvgBytes;  // of embedded images, in all
  for (std::size_t k = 0; k < artworks.size(); ++k) {
    const ArtworkCopy& art = artworks[k];
    const std::string own = prefix + "a" + std::to_string(k + 1) + "-";
    const std::string label = xml_text(std::filesystem::path(art.name).filename().string());
    xml::Parsed parsed = xml::parse(art.svg, art.name);
    pugi::xml_node root = parsed.doc.document_element();
    pugi::xml_document holder;
    pugi::xml_node group = holder.append_child("g");
    group.append_attribute("inkscape:label") = label.c_str();
    if (has_style_sheet(parsed.doc) && art.drawn) {
      // A sheet would style the whole composed drawing (and its selectors name classes and
      // ids of this document alone): this one is drawn instead, as PDF and PNG draw it.
      xml::Parsed drawn = xml::parse(art.drawn(), art.name);
      pugi::xml_document defs_holder;
      pugi::xml_node defs = defs_holder.append_child("defs");
      take_document(drawn.doc.document_element(), own, defs, group);
      out.defs += saved_children(defs);
      out.body += printed(group);
      continue;
    }
    Sanitiser clean{art.base_dir,
                    art.base_dir.empty() ? std::filesystem::path()
                                         : std::filesystem::weakly_canonical(
                                               std::filesystem::absolute(art.base_dir)),
                    &budget};
    clean.clean(parsed.doc);
    Names names;
    claim_ids(parsed.doc, own, taken, names);
    if (!names.empty()) rename(parsed.doc, names);
    // The root as a nested viewport: its viewBox fitted to it as when it was drawn alone, and
    // nothing clipped (overflow).
    for (const char* a : {"x", "y", "width", "height", "overflow"}) root.remove_attribute(a);
    root.append_attribute("x") = "0";
    root.append_attribute("y") = "0";
    root.append_attribute("width") = number(art.width).c_str();
    root.append_attribute("height") = number(art.height).c_str();
    root.append_attribute("overflow") = "visible";
    std::string m;
    for (std::size_t i = 0; i < 6; ++i) m += (i ? " " : "") + number(art.matrix[i]);
    group.append_attribute("transform") = ("matrix(" + m + ")").c_str();
    group.append_copy(root);
    out.body += printed(group);
  }
  return out;
}

LayerPieces circles_layer(const std::vector<Circle>& circles, double line_width,
                          const std::string& colour, double opacity, double width, double height,
                          const std::string& prefix) {
  pugi::xml_document tree;
  pugi::xml_node defs = tree.append_child("defs");
  clip_rectangle(defs, prefix + "canvas", width, height);
  pugi::xml_node body = tree.append_child("g");
  body.append_attribute("clip-path") = ("url(#" + prefix + "canvas)").c_str();
  pugi::xml_node rings = body.append_child("g");
  rings.append_attribute("style") =
      ("fill:none;stroke:" + colour + ";stroke-opacity:" + number(opacity) +
       ";stroke-width:" + number(line_width))
          .c_str();
  mark_piece(rings, 0);
  pugi::xml_node dots = body.append_child("g");
  dots.append_attribute("style") =
      ("fill:" + colour + ";fill-opacity:" + number(opacity) + ";stroke:none").c_str();
  mark_piece(dots, 1);

  std::string ring_text, dot_text;
  ring_text.reserve(circles.size() * 48);
  dot_text.reserve(circles.size() * 48);
  // As pugixml writes an element: <circle cx="1" cy="2" r="3"/>.
  const std::string dot = number(1.5 * line_width) + "\"/>";
  std::string at;
  for (const Circle& c : circles) {
    at = "<circle cx=\"" + number(c.centre.x) + "\" cy=\"" + number(c.centre.y) + "\" r=\"";
    ring_text += at + number(c.radius) + "\"/>";
    dot_text += at + dot;
  }
  return {saved_children(defs), spliced(printed(body), {&ring_text, &dot_text})};
}

}  // namespace flourish::svg
