"""Helpers every motif generator uses: 2-D vectors, SVG numbers and documents, and writing
motifs/<style>/*.svg with motifs/styles/<style>.json."""

import json
import math
import os
import sys

# The repository root (scripts/motifs/motiflib/common.py is four levels down).
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

# ---------------------------------------------------------------------------------------
# 2-D vectors (tuples)


def add(a, b):
    return (a[0] + b[0], a[1] + b[1])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def mul(a, s):
    return (a[0] * s, a[1] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def length(a):
    return math.hypot(a[0], a[1])


def unit(a):
    """a scaled to length 1; a (near) zero vector gives (0, 0)."""
    n = length(a)
    return (a[0] / n, a[1] / n) if n > 1e-12 else (0.0, 0.0)


def lerp(a, b, t):
    return (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)


def rot(v, deg):
    """v turned by deg degrees about the origin (from +x towards +y)."""
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return (v[0] * c - v[1] * s, v[0] * s + v[1] * c)


def polar(r, deg):
    """The point at distance r from the origin, at deg degrees from +x towards +y."""
    a = math.radians(deg)
    return (r * math.cos(a), r * math.sin(a))


def resample_even(pts, n=None, step=None):
    """n + 1 points evenly spaced by arc length along an open polyline, keeping both ends;
    given `step` instead of n, as many as space them at most step apart (n >= 2)."""
    cum = [0.0]
    for a, b in zip(pts, pts[1:]):
        cum.append(cum[-1] + length(sub(b, a)))
    total = cum[-1]
    if n is None:
        n = max(2, int(math.ceil(total / step)))
    out = []
    j = 0
    for i in range(n + 1):
        s = total * i / n
        while j < len(cum) - 2 and cum[j + 1] < s:
            j += 1
        seg = cum[j + 1] - cum[j]
        t = 0.0 if seg <= 0 else (s - cum[j]) / seg
        out.append(lerp(pts[j], pts[j + 1], min(1.0, max(0.0, t))))
    return out


def area(poly):
    """Signed area (positive when the polygon turns from +x towards +y)."""
    s = 0.0
    for i in range(len(poly)):
        s += cross(poly[i - 1], poly[i])
    return s / 2.0


# ---------------------------------------------------------------------------------------
# SVG path data and documents (viewBox 0 0 100 100)


def num(v):
    """A coordinate with at most two decimals and no trailing zeros ("-0" is "0")."""
    s = "%.2f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def pt(p):
    return num(p[0]) + " " + num(p[1])


def poly_d(pts):
    """A closed polygon as path data, "M x y L x y ... Z"."""
    return "M" + " L".join(pt(p) for p in pts) + "Z"


def poly_cmds(pts):
    """A closed polygon as a command list [(op, [points])]."""
    return [("M", [pts[0]])] + [("L", [p]) for p in pts[1:]] + [("Z", [])]


SVG_OPEN = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100" width="100" height="100">'


def path_element(fill, d, rule=None):
    return '<path fill="%s"%s d="%s"/>' % (fill, ' fill-rule="%s"' % rule if rule else "", d)


def svg_doc(comment, elements, sep="\n"):
    """The SVG document: the opening tag, the comment, the elements and the closing tag,
    joined by sep, with a final newline."""
    return sep.join([SVG_OPEN, "<!-- %s -->" % comment] + list(elements) + ["</svg>"]) + "\n"


# ---------------------------------------------------------------------------------------
# A style's files


def cli_root(default):
    """The output root: `default`, or DIR when the script is given `--root DIR` (draft
    output elsewhere, for previews)."""
    if len(sys.argv) == 3 and sys.argv[1] == "--root":
        return sys.argv[2]
    return default


def write_style(path, style, motif_rows=True):
    """Writes the style file: two-space indented with one motif entry a line, or (with
    motif_rows False) plain json indent 2. The "motifs" key comes last."""
    with open(path, "w") as f:
        if not motif_rows:
            json.dump(style, f, indent=2)
            f.write("\n")
            return
        lines = ["{"]
        for k, v in style.items():
            if k != "motifs":
                lines.append("  %s: %s," % (json.dumps(k), json.dumps(v)))
        lines.append('  "motifs": [')
        lines.append(",\n".join("    " + json.dumps(e) for e in style["motifs"]))
        lines.append("  ]")
        lines.append("}")
        f.write("\n".join(lines) + "\n")


def publish(root, name, description, curve_color, outline_color, background, motifs,
            keep=None, motif_rows=True):
    """Writes root/motifs/<name>/<stem>.svg for each (stem, svg text, min, max, anchor or
    None) that `motifs` yields (it may be a generator, drawing each motif as it is asked
    for), then root/motifs/styles/<name>.json. With `keep` (the motif stems), other .svg
    files in motifs/<name>/ are removed first: that folder holds this generator's output
    only."""
    out_dir = os.path.join(root, "motifs", name)
    styles_dir = os.path.join(root, "motifs", "styles")
    os.makedirs(out_dir, exist_ok=True)
    os.makedirs(styles_dir, exist_ok=True)
    if keep is not None:
        keep = {stem + ".svg" for stem in keep}
        for old in os.listdir(out_dir):
            if old.endswith(".svg") and old not in keep:
                os.remove(os.path.join(out_dir, old))
    entries = []
    for stem, text, lo, hi, anchor in motifs:
        with open(os.path.join(out_dir, stem + ".svg"), "w") as f:
            f.write(text)
        e = {"file": "%s/%s.svg" % (name, stem), "min": lo, "max": hi}
        if anchor is not None:
            e["anchor"] = list(anchor)
        entries.append(e)
    style = {
        "flourish": 1,
        "name": name,
        "description": description,
        "invert": False,
        "curve_color": curve_color,
        "outline_color": outline_color,
        "background": background,
        "motifs": entries,
    }
    write_style(os.path.join(styles_dir, name + ".json"), style, motif_rows)
