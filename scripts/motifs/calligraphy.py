#!/usr/bin/env python3
"""Generates flourish's built-in "calligraphy" style: Western penwork, the flourishes a
writing master draws with a broad-edged pen round a title or an initial.

Run from the repository root:  python3 scripts/motifs/calligraphy.py

Writes motifs/calligraphy/*.svg and motifs/styles/calligraphy.json. Standard library only.

Every mark is made with one pen: a broad nib held at a fixed angle, so that a stroke is thick
where it moves across the nib's edge and a hairline where it moves along it (the contrast of
italic and chancery hands). A stroke is a centreline through a few points, with the nib's
size along it (entries and exits taper to the nib's corner); the strokes of a motif are
merged into one outline and fitted with smooth cubic Beziers. The shapes are the penman's
stock: a rubricated lozenge (the pen set down square, in red), a comma hook, a pen leaf of
two strokes, S and C scrolls with curled ends, a spiral tendril, a sprig of leaves, and a
swash of loop and spiral.
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import ROOT, add, mul, cli_root  # noqa: E402
from motiflib.pen import stroke, place, ink_loops, path_d, publish_set  # noqa: E402

STYLE = "calligraphy"

INK = "#1d1a17"
RED = "#b3261e"  # rubric: the red of a manuscript's initials
PAPER = "#f6f0e2"

# The nib: a broad edge held at 35 degrees; its imprint a thin ellipse (semi-axes along and
# across the edge).
NIB = (35.0, 1.0, 0.16)


def spiral(c, r0, r1, a0, a1, n=14):
    """Points on a spiral about c from radius r0 at angle a0 to r1 at a1 (degrees, y down:
    growing angles turn clockwise on the page)."""
    out = []
    for k in range(n + 1):
        t = k / n
        a = math.radians(a0 + (a1 - a0) * t)
        r = r0 + (r1 - r0) * t
        out.append((c[0] + r * math.cos(a), c[1] + r * math.sin(a)))
    return out


def pen(points, w, head=0.35, tail=0.25):
    """A stroke of the nib `w` wide through `points`, tapering at its ends."""
    n = len(points)
    radii = [w] * n
    radii[0] = w * head
    radii[-1] = w * tail
    if n > 3:
        radii[1] = w * (0.5 + head / 2)
    return stroke(points, radii, NIB)


def rubric():
    # The pen set down and drawn a short way square to its edge: a lozenge, in red.
    return [stroke([(50, 30), (50, 50), (50, 70)], [0.5, 9.0, 0.5], (35.0, 1.0, 0.5))]


def hook():
    # A comma: a full downstroke curling into a hairline hook.
    return [pen([(58, 12), (62, 34), (58, 58), (46, 76), (30, 80), (24, 70), (32, 62)], 4.2,
                head=0.6, tail=0.2)]


def pen_leaf():
    # Two curved strokes meeting at the tip and the stem: a leaf, and its rib as a hairline.
    left = pen([(50, 92), (30, 70), (28, 40), (50, 8)], 3.60, head=0.2, tail=0.15)
    right = pen([(50, 92), (70, 70), (72, 40), (50, 8)], 3.60, head=0.2, tail=0.15)
    rib = pen([(50, 90), (50, 60), (49, 30)], 0.99, head=0.5, tail=0.1)
    return [left, right, rib]


def s_scroll():
    # Out of the upper eye anticlockwise, down across, into the lower eye: the lower half is
    # the upper turned about the middle.
    line = spiral((36, 28), 4, 18, 0, -270, 12) + spiral((64, 72), 18, 4, -90, 180, 12)
    return [pen(line, 3.6, head=0.2, tail=0.2)]


def c_scroll():
    top = spiral((62, 24), 6, 18, 330, 180, 8)[::-1]
    body = [(36, 40), (28, 56), (34, 74)]
    bottom = spiral((60, 78), 20, 6, 180, 30, 8)
    return [pen(top + body + bottom, 3.6, head=0.2, tail=0.2)]


def tendril():
    # A stroke rising from the base line that winds into a spiral.
    rise = [(30, 94), (34, 76), (46, 60)]
    curl = spiral((60, 40), 22, 4, 135, -300, 20)
    return [pen(rise + curl, 3.4, head=0.3, tail=0.15)]


def sprig():
    stem = pen([(50, 96), (48, 74), (52, 50), (58, 26), (66, 10)], 2.25, head=0.4, tail=0.2)
    leaves = []
    for (x, y, a, s) in [(48, 70, 200, 1.0), (52, 54, -20, 0.95), (56, 36, 210, 0.8),
                         (60, 22, -30, 0.7)]:
        ang = math.radians(a)
        d = (math.cos(ang), math.sin(ang))
        n = (-d[1], d[0])
        L = 30 * s
        tip = add((x, y), mul(d, L))
        b1 = add(add((x, y), mul(d, L * 0.5)), mul(n, L * 0.28))
        b2 = add(add((x, y), mul(d, L * 0.5)), mul(n, -L * 0.28))
        leaves.append(pen([(x, y), b1, tip], 2.6 * s, head=0.2, tail=0.1))
        leaves.append(pen([(x, y), b2, tip], 2.6 * s, head=0.2, tail=0.1))
    return [stem] + leaves


def swash():
    # The writing master's flourish: a hairline rising from the lower left that swells as it
    # sweeps up and over to the right, and winds back into a closing spiral; a dot to begin.
    entry = [(6, 94), (38, 86), (66, 68), (82, 44), (80, 22)]
    curl = spiral((56, 30), 25, 5, -20, -380, 18)
    return [pen(entry + curl[1:], 3.8, head=0.15, tail=0.2),
            stroke([(8, 82), (11, 79), (14, 76)], [0.4, 3.0, 0.4], NIB)]


MOTIFS = [
    # file, comment, builder, placement, radius range
    ("rubric", "penwork: a red lozenge, the pen set down square", rubric, "centre", 3, 7),
    ("hook", "penwork: a comma hook, a full downstroke curling into a hairline", hook, "bottom", 7, 9),
    ("pen-leaf", "penwork: a leaf of two strokes meeting at its tip, a hairline rib", pen_leaf,
     "bottom", 9, 11.5),
    ("s-scroll", "penwork: an S scroll, both ends curled", s_scroll, "bottom", 11.5, 14),
    ("c-scroll", "penwork: a C scroll, both ends curled", c_scroll, "bottom", 14, 18),
    ("tendril", "penwork: a stroke rising from the line, winding into a spiral", tendril, "bottom",
     18, 25),
    ("sprig", "penwork: a stem with four pen leaves", sprig, "bottom", 25, 34),
    ("swash", "penwork: a rising swash, a loop over it and a closing spiral", swash, "bottom", 34, 48),
]


def draw(name, fn, where):
    polys = place(fn(), where)
    return [(RED if name == "rubric" else INK, path_d(ink_loops(polys, name)))]


def build(root):
    publish_set(root, STYLE, "Western penwork: broad-pen flourishes, scrolls and leaves, with a red rubric",
                INK, RED, PAPER, MOTIFS, draw)


if __name__ == "__main__":
    build(cli_root(ROOT))
