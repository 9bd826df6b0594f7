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

import json
import math
import os
import re
import shutil
import subprocess
import tempfile

import inkex

# Where `cmake --install` put the command (filled in when the build configures this file).
INSTALLED_COMMAND = "@FLOURISH_INSTALLED_COMMAND@"

# The attribute that marks a result, holding the selection it was made from.
MARK = "data-flourish-selection"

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
CONTAINERS = ("g", "a", "switch")
NOT_DRAWN = ("defs", "title", "desc", "metadata", "namedview", "style", "script")


def local_name(element):
    """The element's tag without its namespace."""
    tag = element.tag
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def inside_result(element):
    """Whether the element is (or is inside) a result of this effect."""
    while element is not None:
        if element.get(MARK) is not None:
            return True
        element = element.getparent()
    return False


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
        pars.add_argument("--shapes", default="keep-clear")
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
        if not selected and element.style.get("display") == "none":
            return []
        if name in CONTAINERS:
            found = []
            for child in element:
                found += self.leaves(child, selected=False)
            return found
        return [element]

    def classify(self):
        """The selection as (top-level ids, curve ids, no-draw ids)."""
        chosen = [e for e in self.svg.selection.values() if not inside_result(e)]
        curves, no_draw = [], []
        for element in chosen:
            for leaf in self.leaves(element):
                if inside_result(leaf):
                    continue
                if leaf.get("id") is None:
                    leaf.set_random_id("flourish")
                name = local_name(leaf)
                is_curve = name == "path" or (name in SHAPES and self.options.shapes == "curves")
                (curves if is_curve else no_draw).append(leaf.get("id"))
        return chosen, curves, no_draw

    # --- the settings ------------------------------------------------------------------

    def user_units(self, value):
        """A length of the dialog (in its unit) in the document's user units."""
        return self.svg.viewport_to_unit(f"{value}{self.options.unit}")

    def settings(self):
        o = self.options
        seeding = {"mode": o.placement, "group_sizes": SIDES.get(o.sides, [1, 1])}
        if o.placement == "curve":
            seeding["sample_distance"] = round(self.user_units(o.sample_distance), 6)
            seeding["taper"] = round(self.user_units(o.taper), 6)
        if o.placement != "curve" and o.count > 0:
            seeding["scatter_count"] = o.count
        return {
            "flourish": 1,
            "seed": o.seed,
            "seeding": seeding,
            "radius": {
                "min": round(self.user_units(o.radius_min), 6),
                "max": round(self.user_units(o.radius_max), 6),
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
        text = lines[-1][len("error: "):] if lines else (stderr.strip() or "flourish failed")
        for path, name in names.items():
            text = text.replace(path + ": ", name + ": ").replace(path, name)
        for pointer, label in sorted(LABELS.items(), key=lambda kv: -len(kv[0])):
            text = text.replace("the dialog: " + pointer + ":", label + ":")
        text = text[0].upper() + text[1:] if text else text
        return text if text.endswith(".") else text + "."

    def run_flourish(self, curves, no_draw, folder):
        drawing = os.path.join(folder, "drawing.svg")
        copy = inkex.load_svg(self.svg.tostring())
        root = copy.getroot()
        # A guide hidden by an earlier run is read again (flourish reads what is visible).
        for element_id in curves:
            element = root.getElementById(element_id)
            if element is not None and element.style.get("display") == "none":
                element.style["display"] = "inline"
        if self.options.guide == "hide":
            # A hidden guide is no obstacle: the elements grow up to the line itself.
            for element_id in curves:
                element = root.getElementById(element_id)
                if element is not None:
                    element.style["stroke"] = "none"
        with open(drawing, "wb") as stream:
            copy.write(stream)
        settings = os.path.join(folder, "settings.json")
        with open(settings, "w", encoding="utf-8") as stream:
            json.dump(self.settings(), stream)
        output = os.path.join(folder, "ornament.svg")
        # The ink of what keeps clear (text, images) read at a quarter of a millimetre, or at
        # a 2500th of the page's diagonal where that is coarser (a poster).
        width = self.svg.viewbox_width or self.svg.viewport_width
        height = self.svg.viewbox_height or self.svg.viewport_height
        cell = max(self.svg.viewport_to_unit("0.25mm"), math.hypot(width, height) / 2500)
        style = self.options.style_file or self.options.style
        args = [
            self.command(), "render", drawing, "--scene", settings, "--style", style,
            "--curves", ",".join(curves) if curves else "", "--elements-only",
            "--artwork-cell", repr(cell), "-o", output,
        ]
        if no_draw:
            args += ["--no-draw", ",".join(no_draw)]
        try:
            done = subprocess.run(args, capture_output=True, text=True, timeout=600, check=False)
        except (OSError, subprocess.TimeoutExpired) as error:
            raise inkex.AbortExtension(f"Flourish could not run flourish: {error}.") from error
        document = self.svg.get(inkex.addNS("docname", "sodipodi")) or "the drawing"
        names = {drawing: document, settings: "the dialog", output: "the result"}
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
        ornament = fragment.find("{http://www.w3.org/2000/svg}g")
        if ornament is not None and ornament.get("id", "").endswith("-ornament"):
            holder.set("id", ornament.get("id")[: -len("-ornament")])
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

    def top_level(self, element):
        """The child of the root that holds `element`."""
        while element.getparent() is not None and element.getparent() != self.svg:
            element = element.getparent()
        return element

    def place(self, holder, chosen, previous):
        """Puts the result above the selection (or where the previous one was)."""
        if previous is not None:
            parent = previous.getparent()
            parent.replace(previous, holder)
        elif self.options.insert_as == "layer":
            anchor = self.top_level(chosen[-1]) if chosen else None
            if anchor is None or anchor == self.svg:
                self.svg.append(holder)
            else:
                anchor.addnext(holder)
        else:
            anchor = chosen[-1] if chosen else None
            if anchor is None:
                self.svg.get_current_layer().append(holder)
            else:
                anchor.addnext(holder)
        parent = holder.getparent()
        if parent is not None and parent != self.svg:
            # The elements are in the root's user units: undo what the parents do.
            holder.transform = -parent.composed_transform()

    def effect(self):
        chosen, curves, no_draw = self.classify()
        if self.options.placement == "curve" and not curves:
            raise inkex.AbortExtension(
                "Select one or more paths for the ornament to grow along (other selected "
                "objects are kept clear)."
            )
        order = {id(e): i for i, e in enumerate(self.svg.iter())}
        chosen.sort(key=lambda e: order.get(id(e), 0))
        key = " ".join(sorted(e.get("id") for e in chosen))
        with tempfile.TemporaryDirectory(prefix="flourish-") as folder:
            fragment = self.run_flourish(curves, no_draw, folder)
        previous = None
        for element in self.svg.iter():
            if isinstance(element.tag, str) and element.get(MARK) == key:
                previous = element
                break
        as_layer = self.options.insert_as == "layer"
        if previous is not None and (previous.get(GROUPMODE) == "layer") != as_layer:
            previous.getparent().remove(previous)  # made as the other kind: put anew
            previous = None
        holder = self.result_element(fragment, key)
        self.place(holder, chosen, previous)
        if self.options.guide == "hide":
            for element_id in curves:
                element = self.svg.getElementById(element_id)
                if element is not None:
                    element.style["display"] = "none"


if __name__ == "__main__":
    Flourish().run()
