#!/usr/bin/env python3
# flourish for Inkscape: Extensions > Render > Flourish... ornaments the selected paths.
#
# Inkscape hands the effect its document and the selection's ids; this script writes the
# document and the dialog's settings to a temporary folder, runs
#   flourish render DRAWING.svg --scene SETTINGS.json --curves IDS --no-draw IDS --elements-only
# and splices the group of elements it writes back into the document, as a layer (or a
# group) above the selection, in the document's own user units. Running it again on the
# same selection replaces that result. Selected paths are the curves; other selected objects
# keep the ornament clear (shapes by their area, text and images by their ink). Any failure
# is one sentence in Inkscape's message box and leaves the document as it was.
#
# It needs Inkscape's own inkex and nothing else; the flourish command is found in
# FLOURISH_COMMAND, then where `cmake --install` put it, then on the PATH.
"""Ornament the selected paths with flourish."""

import base64
import hashlib
import json
import math
import os
import re
import shutil
import signal
import subprocess
import tempfile

import inkex

# Where `cmake --install` put the command (filled in when the build configures this file).
INSTALLED_COMMAND = "@FLOURISH_INSTALLED_COMMAND@"

# The attribute that marks a result, holding the selection it was made from; and the one
# that marks a guide the effect hid ("hide the guide"), which is still the guide next time.
MARK = "data-flourish-selection"
HIDDEN_GUIDE = "data-flourish-guide"
# The ids of the ornament flourish writes begin with this and 8 hex digits.
PREFIX = re.compile(r"flourish-[0-9a-f]{8}-")
# A fill of the page takes at most this many elements when no count is given: more would
# make a document Inkscape cannot handle.
FILL_LIMIT = 20000
# What the image types a drawing links are, to embed them in the copy flourish reads.
IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg",
               ".gif": "image/gif", ".webp": "image/webp", ".svg": "image/svg+xml"}

# What the dialog calls the settings the scene reader names by JSON pointer.
LABELS = {
    "/seeding/sample_distance": "Sample distance",
    "/seeding/group_sizes": "Sides",
    "/seeding/mode": "Placement",
    "/seeding/scatter_count": "Count",
    "/seeding/taper": "Taper the ends over",
    "/radius/min": "Smallest radius",
    "/radius/max": "Largest radius",
    "/radius": "Radius",
    "/balance": "Balance",
    "/elements/orient": "Face the curve",
    "/invert": "Invert colours",
    "/seed": "Random seed",
    "/template/group": "Band or tile group",
    "/template": "Symmetry",
    "/mirror": "Symmetry",
    "/canvas/width": "Symmetry",
    "/canvas/height": "Symmetry",
    "/regions/0/sample_distance": "Sample distance inside",
    "/regions/0/radius/min": "Smallest radius inside",
    "/regions/0/radius/max": "Largest radius inside",
    "/regions/0/radius": "Radius inside",
    "/regions/0/style": "Style inside",
    "/regions/0/id": "Regions",
    "/regions": "Regions",
}

SIDES = {
    "1:1": [1, 1],
    "2:1": [2, 1],
    "1:2": [1, 2],
    "3:1": [3, 1],
    "left": [1, 0],
    "right": [0, 1],
    "both": "both",
}

GROUPMODE = inkex.addNS("groupmode", "inkscape")
SHAPES = ("rect", "circle", "ellipse", "line", "polyline", "polygon")
# Inkscape's own shapes, drawn as paths: stars and polygons, arcs, spirals stay paths.
SHAPE_TYPES = ("star", "arc")
CONTAINERS = ("g", "a", "switch")
NOT_DRAWN = ("defs", "title", "desc", "metadata", "namedview", "style", "script")


def local_name(element):
    """The element's tag without its namespace."""
    tag = element.tag
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def is_result_part(element):
    """Whether the element is a result's own: its definitions or its ornament group."""
    parent = element.getparent()
    return parent is not None and parent.get(MARK) is not None and (
        local_name(element) == "defs" or PREFIX.match(element.get("id") or "")
    )


def inside_result(element):
    """Whether the element is (or is inside) what a result of this effect drew. Whatever
    else a result's layer holds (a path drawn while it was the current layer) is the
    person's own."""
    while element is not None:
        if element.get(MARK) is not None or is_result_part(element):
            return True
        element = element.getparent()
    return False


def composed_below_root(element):
    """The transform from `element`'s coordinates to the root's user units: its own and
    its ancestors' below the root (whose transform, as Inkscape, flourish ignores)."""
    transform = inkex.Transform()
    while element is not None and element.getparent() is not None:
        transform = inkex.Transform(element.get("transform")) @ transform
        element = element.getparent()
    return transform


class Flourish(inkex.EffectExtension):
    """Ornament the selected paths."""

    def add_arguments(self, pars):
        pars.add_argument("--tab", default="ornament")
        pars.add_argument("--style", default="floral")
        pars.add_argument("--style_file", default="")
        pars.add_argument("--placement", default="curve")
        pars.add_argument("--sample_distance", type=float, default=4.0)
        pars.add_argument("--radius_min", type=float, default=1.5)
        pars.add_argument("--radius_max", type=float, default=9.0)
        pars.add_argument("--taper", type=float, default=20.0)
        pars.add_argument("--count", type=int, default=0)
        pars.add_argument("--unit", default="mm")
        pars.add_argument("--sides", default="1:1")
        pars.add_argument("--balance", default="radius")
        pars.add_argument("--orient", type=inkex.Boolean, default=True)
        pars.add_argument("--invert", type=inkex.Boolean, default=False)
        pars.add_argument("--seed", type=int, default=1)
        pars.add_argument("--symmetry", default="none")
        pars.add_argument("--group", default="p1")
        pars.add_argument("--shapes", default="keep-clear")
        pars.add_argument("--region_sample_distance", type=float, default=1.5)
        pars.add_argument("--region_radius_min", type=float, default=0.6)
        pars.add_argument("--region_radius_max", type=float, default=3.0)
        pars.add_argument("--region_style", default="same")
        pars.add_argument("--insert_as", default="layer")
        pars.add_argument("--guide", default="keep")

    # --- what was selected -------------------------------------------------------------

    def leaves(self, element, selected=True):
        """The drawn elements a selected element stands for: itself, or what a group (or a
        layer) holds, its hidden ones left out (a selected path hidden by an earlier run,
        "hide the guide", is still the guide)."""
        name = local_name(element)
        if name in NOT_DRAWN or not isinstance(element.tag, str):
            return []
        hidden = element.specified_style().get("display") == "none"
        if not selected and hidden and element.get(HIDDEN_GUIDE) is None:
            return []
        if name in CONTAINERS:
            found = []
            for child in element:
                found += self.leaves(child, selected=False)
            return found
        return [element]

    def classify(self):
        """The selection as (top-level ids, curve ids, no-draw ids, density region ids)."""
        chosen = [e for e in self.svg.selection.values() if not inside_result(e)]
        curves, no_draw, regions = [], [], []
        for element in chosen:
            for leaf in self.leaves(element):
                if inside_result(leaf):
                    continue
                if leaf.get("id") is None:
                    leaf.set_random_id("flourish")
                # A clone is what it clones: of a path a curve, of a shape a shape.
                drawn = leaf.href if local_name(leaf) == "use" else leaf
                name = local_name(drawn) if drawn is not None else "use"
                shape = name in SHAPES or (
                    name == "path" and drawn.get(inkex.addNS("type", "sodipodi")) in SHAPE_TYPES
                )
                is_curve = (name == "path" and not shape) or (
                    shape and self.options.shapes == "curves"
                )
                if shape and self.options.shapes == "regions":
                    regions.append(leaf.get("id"))
                else:
                    (curves if is_curve else no_draw).append(leaf.get("id"))
        return chosen, curves, no_draw, regions

    # --- the settings ------------------------------------------------------------------

    def diagonal(self):
        """The canvas's diagonal in user units (flourish's canvas is the viewBox)."""
        width = self.svg.viewbox_width or self.svg.viewport_width
        height = self.svg.viewbox_height or self.svg.viewport_height
        return math.hypot(width, height)

    def user_units(self, value):
        """A length of the dialog (in its unit) in the document's user units."""
        return self.svg.viewport_to_unit(f"{value}{self.options.unit}")

    def length(self, label, value, lo, hi):
        """A dialog length in user units, refused in the dialog's own unit when flourish's
        range for it (lo to hi user units) does not hold it."""
        units = self.user_units(value)
        if lo <= units <= hi:
            return round(units, 6)
        per = self.user_units(1.0)  # user units a dialog unit
        unit = self.options.unit
        raise inkex.AbortExtension(
            f"{label}: expected {lo / per:.4g} to {hi / per:.4g} {unit} in this drawing, "
            f"got {value:g} {unit}."
        )

    def region_settings(self, regions):
        """The density regions' entries: each selected shape, by id, with the Regions tab's
        settings."""
        o = self.options
        diagonal = self.diagonal()
        entries = []
        for element_id in regions:
            entry = {
                "id": element_id,
                "radius": {
                    "min": self.length("Smallest radius inside", o.region_radius_min, 1e-9,
                                       diagonal),
                    "max": self.length("Largest radius inside", o.region_radius_max, 1e-9,
                                       diagonal),
                },
            }
            if o.placement == "curve":
                entry["sample_distance"] = self.length(
                    "Sample distance inside", o.region_sample_distance, 1, 100)
            # The same style is the whole style at the region's sizes (a style file of one's
            # own, which lies outside the settings' folder, keeps the outside's motifs).
            style = o.style if o.region_style == "same" else o.region_style
            if o.region_style != "same" or not o.style_file:
                entry["style"] = style
            entries.append(entry)
        return {"regions": entries} if entries else {}

    def settings(self, regions=()):
        o = self.options
        diagonal = self.diagonal()
        seeding = {"mode": o.placement, "group_sizes": SIDES.get(o.sides, [1, 1])}
        if o.placement == "curve":
            seeding["sample_distance"] = self.length("Sample distance", o.sample_distance, 1, 100)
            seeding["taper"] = self.length("Taper the ends over", o.taper, 0, 1e6)
        if o.placement != "curve" and o.count > 0:
            seeding["scatter_count"] = o.count
        elif o.placement == "fill":
            seeding["scatter_count"] = FILL_LIMIT
        symmetry = {}
        if o.symmetry in ("vertical", "horizontal", "both"):
            symmetry["mirror"] = {"axis": o.symmetry}
        elif o.symmetry in ("band", "plane"):
            symmetry["template"] = {"kind": o.symmetry, "group": o.group}
        return {
            **symmetry,
            **self.region_settings(regions),
            "flourish": 1,
            "seed": o.seed,
            "seeding": seeding,
            "radius": {
                "min": self.length("Smallest radius", o.radius_min, 1e-9, diagonal),
                "max": self.length("Largest radius", o.radius_max, 1e-9, diagonal),
            },
            "balance": o.balance,
            "elements": {"orient": o.orient},
            "invert": o.invert,
        }

    # --- running flourish --------------------------------------------------------------

    def command(self):
        for candidate in (os.environ.get("FLOURISH_COMMAND"), INSTALLED_COMMAND):
            if candidate and not candidate.startswith("@") and os.access(candidate, os.X_OK):
                return candidate
        found = shutil.which("flourish")
        if found:
            return found
        raise inkex.AbortExtension(
            "Flourish cannot find the flourish command: install flourish (cmake --install) "
            "or set FLOURISH_COMMAND to its path."
        )

    def explained(self, stderr, names):
        """flourish's error as one sentence about the drawing and the dialog."""
        lines = [l for l in stderr.splitlines() if l.startswith("error: ")]
        text = lines[-1][len("error: "):] if lines else ""
        if not text:
            return "Flourish failed without saying why."
        for path, name in names.items():
            text = text.replace(path + ": ", name + ": ").replace(path, name)
        # Every region has the Regions tab's settings: the first stands for them all.
        text = re.sub(r"the dialog: /regions/\d+", "the dialog: /regions/0", text)
        for pointer, label in sorted(LABELS.items(), key=lambda kv: -len(kv[0])):
            text = text.replace("the dialog: " + pointer + ":", label + ":")
        # Lines and columns are those of the copy flourish read, not of the drawing.
        text = re.sub(r"line \d+(:\d+)? ", "", text)
        if not any(text.startswith(name) for name in names.values()):
            text = text[0].upper() + text[1:]
        return text if text.endswith(".") else text + "."

    def embed_images(self, root):
        """Images the drawing links, embedded in the copy (which lies elsewhere, where
        flourish, reading only its own folder, would not find them)."""
        for image in root.iter("{http://www.w3.org/2000/svg}image"):
            key = "{http://www.w3.org/1999/xlink}href"
            href = image.get(key) or image.get("href") or ""
            if not href or href.startswith("data:"):
                continue
            path = self.absolute_href(href[len("file://"):] if href.startswith("file://") else href)
            kind = IMAGE_TYPES.get(os.path.splitext(path)[1].lower())
            if kind is None or not os.path.isfile(path) or os.path.getsize(path) > 64 << 20:
                continue
            with open(path, "rb") as stream:
                data = base64.b64encode(stream.read()).decode("ascii")
            image.set(key, f"data:{kind};base64,{data}")
            image.attrib.pop("href", None)

    def run_flourish(self, curves, no_draw, folder, regions=()):
        drawing = os.path.join(folder, "drawing.svg")
        copy = inkex.load_svg(self.svg.tostring())
        root = copy.getroot()
        # Earlier results take no part: left out, so that a large one costs nothing.
        for result in [e for e in root.iter() if isinstance(e.tag, str) and e.get(MARK)]:
            for part in [c for c in result if is_result_part(c)]:
                result.remove(part)
        self.embed_images(root)
        # A guide hidden by an earlier run is read again (flourish reads what is visible).
        for element_id in list(curves) + list(regions):
            element = root.getElementById(element_id)
            if element is not None and element.style.get("display") == "none":
                element.style["display"] = "inline"
            if element is not None and self.options.guide == "hide":
                # A hidden guide is no obstacle: the elements grow up to the line itself.
                element.style["stroke"] = "none"
        with open(drawing, "wb") as stream:
            copy.write(stream)
        settings = os.path.join(folder, "settings.json")
        with open(settings, "w", encoding="utf-8") as stream:
            json.dump(self.settings(regions), stream)
        output = os.path.join(folder, "ornament.svg")
        # The ink of what keeps clear (text, images) read at a quarter of a millimetre, or at
        # a 2500th of the page's diagonal where that is coarser (a poster).
        cell = max(self.svg.viewport_to_unit("0.25mm"), self.diagonal() / 2500)
        style = self.options.style_file or self.options.style
        args = [
            self.command(), "render", drawing, "--scene", settings, "--style", style,
            "--curves", ",".join(curves) if curves else "", "--elements-only",
            "--artwork-cell", repr(cell), "-o", output,
        ]
        if no_draw:
            args += ["--no-draw", ",".join(no_draw)]
        if regions:
            args += ["--regions", ",".join(regions)]
        try:
            done = subprocess.run(args, capture_output=True, text=True, timeout=600, check=False)
        except subprocess.TimeoutExpired as error:
            raise inkex.AbortExtension(
                "Flourish took more than ten minutes and was stopped: try a larger smallest "
                "radius or sample distance."
            ) from error
        except OSError as error:
            raise inkex.AbortExtension(
                f"Flourish could not run the flourish command: {error.strerror}."
            ) from error
        document = self.svg.get(inkex.addNS("docname", "sodipodi")) or "the drawing"
        names = {drawing: document, settings: "the dialog", output: "the result"}
        if done.returncode < 0:
            name = signal.Signals(-done.returncode).name if -done.returncode in signal.valid_signals() else str(-done.returncode)
            raise inkex.AbortExtension(
                f"The flourish command stopped unexpectedly ({name}): please report it."
            )
        if done.returncode != 0:
            raise inkex.AbortExtension(self.explained(done.stderr, names))
        fragment = inkex.load_svg(output).getroot()
        if not any(True for _ in fragment.iter("{http://www.w3.org/2000/svg}use")):
            # Nothing grew: say why (flourish's warnings) rather than add an empty layer. The
            # warnings of a run that placed elements (an element of the drawing the reader
            # skips, say) are left unsaid: Inkscape would show them on every preview.
            said = [
                self.explained("error: " + line[len("warning: "):], names).rstrip(".")
                for line in done.stderr.splitlines()
                if line.startswith("warning: ")
            ]
            reason = ("; ".join(said) + ".") if said else (
                "there is no room beside the selected paths at these radii."
            )
            raise inkex.AbortExtension("Flourish placed no element: " + reason[0].lower() + reason[1:])
        return fragment

    # --- splicing the result back ------------------------------------------------------

    def result_element(self, fragment, key):
        o = self.options
        style = os.path.splitext(os.path.basename(o.style_file))[0] if o.style_file else o.style
        holder = inkex.Group()
        # Ids of the selection's own (its key), so that results of different selections never
        # share one, even where their curves are the same (a group and the path it holds).
        prefix = "flourish-" + hashlib.sha1(key.encode("utf-8")).hexdigest()[:8] + "-"
        for element in fragment.iter():
            if not isinstance(element.tag, str):
                continue
            for name in ("id", "{http://www.w3.org/1999/xlink}href", "href", "clip-path",
                         "mask", "filter", "fill", "stroke", "style"):
                value = element.get(name)
                if value is not None and PREFIX.search(value):
                    element.set(name, PREFIX.sub(prefix, value))
        holder.set("id", prefix + "result")
        holder.set(MARK, key)
        holder.label = f"Flourish ({style})"
        if o.insert_as == "layer":
            holder.set(GROUPMODE, "layer")
        defs = inkex.Defs()
        for definition in fragment.findall("{http://www.w3.org/2000/svg}defs/*"):
            defs.append(definition)
        holder.append(defs)
        for group in fragment.findall("{http://www.w3.org/2000/svg}g"):
            holder.append(group)
        return holder

    def clone_curves(self, holder, curves):
        """A symmetric ornament's paths drawn again under each of its maps (a mirrored half,
        a band's or a tile's neighbours), as clones that follow the person's edits."""
        for group in holder.findall("{http://www.w3.org/2000/svg}g"):
            maps = group.attrib.pop("data-flourish-symmetry", None)
            if not maps:
                continue
            # The group draws in flourish's canvas coordinates, the viewBox's origin at 0.
            x, y = self.svg.get_viewbox()[:2]
            to_canvas = inkex.Transform(translate=(-x, -y))
            for element_id in curves:
                path = self.svg.getElementById(element_id)
                if path is None or path.getparent() is None:
                    continue
                placed = to_canvas @ composed_below_root(path.getparent())
                for text in maps.split(";"):
                    a, b, c, d, e, f = (float(v) for v in text.split())
                    clone = inkex.Use()
                    clone.set("xlink:href", "#" + element_id)
                    clone.transform = inkex.Transform((a, b, c, d, e, f)) @ placed
                    group.append(clone)

    def top_level(self, element):
        """The child of the root that holds `element`."""
        while element.getparent() is not None and element.getparent() != self.svg:
            element = element.getparent()
        return element

    @staticmethod
    def outside_viewports(element):
        """`element`, or the outermost nested <svg>, <switch>, <symbol> or clone holding it:
        a group put beside it draws in the coordinates of its parent alone."""
        anchor, node = element, element.getparent()
        while node is not None and node.getparent() is not None:
            if local_name(node) in ("svg", "switch", "symbol", "use", "a", "clipPath", "mask"):
                anchor = node
            node = node.getparent()
        return anchor

    def place(self, holder, chosen, previous):
        """Puts the result above the selection (or where the previous one was, with what the
        person added to that one's layer)."""
        if previous is not None:
            for own in [c for c in previous if not is_result_part(c)]:
                holder.append(own)
            previous.getparent().replace(previous, holder)
        elif self.options.insert_as == "layer":
            anchor = self.top_level(chosen[-1]) if chosen else None
            if anchor is None or anchor == self.svg:
                self.svg.append(holder)
            else:
                anchor.addnext(holder)
        else:
            anchor = self.outside_viewports(chosen[-1]) if chosen else None
            if anchor is None:
                self.svg.get_current_layer().append(holder)
            else:
                anchor.addnext(holder)
        parent = holder.getparent()
        # The elements are in the root's user units: undo what the parents below it do.
        inverse = -composed_below_root(parent) if parent is not None else inkex.Transform()
        if inverse == inkex.Transform():
            holder.attrib.pop("transform", None)
        else:
            holder.transform = inverse

    def effect(self):
        chosen, curves, no_draw, regions = self.classify()
        if self.options.placement == "curve" and not curves:
            raise inkex.AbortExtension(
                "Select one or more paths for the ornament to grow along (other selected "
                "objects are kept clear)."
            )
        order = {id(e): i for i, e in enumerate(self.svg.iter())}
        chosen.sort(key=lambda e: order.get(id(e), 0))
        key = " ".join(sorted(e.get("id") for e in chosen))
        with tempfile.TemporaryDirectory(prefix="flourish-") as folder:
            fragment = self.run_flourish(curves, no_draw, folder, regions)
        previous = None
        for element in self.svg.iter():
            if isinstance(element.tag, str) and element.get(MARK) == key:
                previous = element
                break
        as_layer = self.options.insert_as == "layer"
        if previous is not None and (previous.get(GROUPMODE) == "layer") != as_layer:
            for own in [c for c in previous if not is_result_part(c)]:
                previous.addprevious(own)  # the person's own, kept where they were drawn
            previous.getparent().remove(previous)  # made as the other kind: put anew
            previous = None
        holder = self.result_element(fragment, key)
        self.clone_curves(holder, curves)
        self.place(holder, chosen, previous)
        if self.options.guide == "hide":
            for element_id in curves:
                element = self.svg.getElementById(element_id)
                if element is not None:
                    element.style["display"] = "none"
                    element.set(HIDDEN_GUIDE, "hidden")
        else:
            for element_id in curves:
                element = self.svg.getElementById(element_id)
                if element is not None and element.get(HIDDEN_GUIDE) is not None:
                    element.style["display"] = "inline"
                    element.attrib.pop(HIDDEN_GUIDE, None)


if __name__ == "__main__":
    Flourish().run()
