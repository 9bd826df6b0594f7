#!/usr/bin/env python3
"""Generates flourish's built-in "calligraphy" style: invented brush-stroke signs and a seal.

Run from the repository root:  python3 scripts/motifs/calligraphy.py

Writes motifs/calligraphy/*.svg and motifs/styles/calligraphy.json. Standard library only.

The signs are NOT characters of any script: each is an invented composition of 2-6 brush
strokes (dots, horizontals, verticals, sweeps, hooks) in the manner of a brush hand. A
stroke is a centreline through a few points with a pressure (half-width) profile along it;
its outline is the envelope of the brush's discs along the centreline (rounded, slightly
pressed entries; tapering or pressed exits). The strokes of a sign are merged into one
outline (polygon union), and every outline is fitted with smooth cubic Beziers.
The seal is a vermilion square whose carving is traced from a small grid of cut cells.
"""

import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import (ROOT, add, sub, mul, dot, cross, length, unit, area,  # noqa: E402
                             rot, pt, cli_root)
from motiflib.pen import stroke, place, ink_loops, path_d, publish_set  # noqa: E402

STYLE = "calligraphy"

INK = "#1c1917"
VERMILION = "#c8341f"
PAPER = "#f6f0e2"

# The brush's imprint: an ellipse whose long axis runs from upper left to lower right (the
# brush held slanted), the same for every stroke. Sweeping it gives the hand its contrast:
# strokes falling to the left are full, strokes falling to the right lighter.
BRUSH = (45.0, 1.2, 0.75)  # angle (degrees), semi-axes along and across it


# ---------------------------------------------------------------------------------------
# The brush: stroke kinds, all in one hand. `w` is the stroke's nominal half-width; every
# stroke enters with a rounded, slightly pressed head and leaves by a taper or a press.


def frame(a, b):
    """Unit direction a->b and its normal turned a quarter to the left on the page."""
    d = unit(sub(b, a))
    return d, (d[1], -d[0])


def heng(a, b, w, arch=1.5, end="press"):
    """Horizontal: the brush comes down from the upper left into a pressed head, runs light
    and slightly arched, lifts and presses down to the right at the end (or tapers off)."""
    d, n = frame(a, b)
    L = length(sub(b, a))
    p = lambda s, h: add(a, add(mul(d, s), mul(n, h)))
    pts = [p(0, 0), p(0.75 * w, -0.34 * w), p(L / 2, arch)]
    rad = [0.62 * w, 0.98 * w, 0.6 * w]
    if end == "press":
        pts += [p(L - 1.2 * w, 0.2 * w), p(L - 0.3 * w, -0.3 * w)]
        rad += [0.66 * w, 0.92 * w]
    else:
        pts += [p(L, arch * 0.3)]
        rad += [0.0]
    return stroke(pts, rad, BRUSH)


def shu(a, b, w, end="needle", bow=1.0):
    """Vertical: pressed head entered from the upper left; a slight waist; ends in a hanging
    needle (taper) or a dewdrop (a press, rounded)."""
    d, n = frame(a, b)
    L = length(sub(b, a))
    p = lambda s, h: add(a, add(mul(d, s), mul(n, h)))
    pts = [p(0, 0), p(0.7 * w, 0.25 * w), p(L * 0.5, -bow)]
    rad = [0.62 * w, 0.98 * w, 0.72 * w]
    if end == "needle":
        pts += [p(L * 0.72, -bow * 0.7), p(L, 0)]
        rad += [0.64 * w, 0.0]
    elif end == "hook":  # a dewdrop foot, and from its heel a flick up to the left
        foot = shu(a, b, w, end="dew", bow=bow)
        flick = stroke([p(L - 0.5 * w, 0.1 * w), p(L - 1.45 * w, -1.2 * w), p(L - 2.15 * w, -2.35 * w)],
                       [0.85 * w, 0.55 * w, 0.0], BRUSH)
        return [foot, flick]
    else:
        pts += [p(L - 0.9 * w, 0), p(L, 0.25 * w)]
        rad += [0.8 * w, 0.95 * w]
    return stroke(pts, rad, BRUSH)


def pie(a, b, w, bend=0.18):
    """Left-falling sweep: pressed head, curving away and tapering to a point at b."""
    d, n = frame(a, b)
    L = length(sub(b, a))
    p = lambda s, h: add(a, add(mul(d, s), mul(n, h)))
    pts = [p(-0.6 * w, -0.55 * w), p(0.2 * w, 0.1 * w), p(0.3 * L, bend * L * 0.9),
           p(0.64 * L, bend * L * 0.72), p(L, 0)]
    rad = [0.5 * w, 1.06 * w, 0.8 * w, 0.58 * w, 0.0]
    return stroke(pts, rad, BRUSH)


def na(a, b, w, bend=0.12, foot=0.3):
    """Right-falling sweep: light entry, swelling to a heavy press, then a flat foot that
    turns towards the horizontal and tapers to a point."""
    d, n = frame(a, b)
    L = length(sub(b, a))
    p = lambda s, h: add(a, add(mul(d, s), mul(n, h)))
    pts = [p(0, 0), p(0.38 * L, -bend * L * 0.45), p(0.7 * L, -bend * L * 0.3),
           p(L, foot * L * 0.3)]
    rad = [0.38 * w, 0.7 * w, 1.2 * w, 0.0]
    return stroke(pts, rad, BRUSH)


def dian(c, w, angle=40.0, size=1.0):
    """Dot: a light touch pressing down into a heavy rounded drop, along `angle` (deg)."""
    d = rot((1, 0), angle)
    L = 1.55 * w * size
    a = sub(c, mul(d, L * 0.6))
    pts = [a, add(a, add(mul(d, L * 0.62), mul(rot(d, -90), 0.1 * L))), add(a, mul(d, L))]
    rad = [0.3 * w * size, 1.0 * w * size, 0.92 * w * size]
    return stroke(pts, rad, BRUSH)


def ti(a, b, w):
    """Rising flick: heavy rounded press at a, tapering up to b."""
    d, n = frame(a, b)
    L = length(sub(b, a))
    p = lambda s, h: add(a, add(mul(d, s), mul(n, h)))
    pts = [p(-0.4 * w, 0.6 * w), p(0.3 * w, -0.2 * w), p(L * 0.6, 0.03 * L), p(L, 0)]
    rad = [0.5 * w, 1.05 * w, 0.55 * w, 0.0]
    return stroke(pts, rad, BRUSH)


# ---------------------------------------------------------------------------------------
# The seal: a vermilion square, its carving traced from a grid of cut cells


def trace_cells(cells, x0, y0, cell):
    """Boundary loops (corner points) of the union of grid cells, all turning the same way."""
    nxt = {}
    for (i, j) in cells:
        if (i, j - 1) not in cells:
            nxt[(i, j)] = (i + 1, j)
        if (i + 1, j) not in cells:
            nxt[(i + 1, j)] = (i + 1, j + 1)
        if (i, j + 1) not in cells:
            nxt[(i + 1, j + 1)] = (i, j + 1)
        if (i - 1, j) not in cells:
            nxt[(i, j + 1)] = (i, j)
    loops, used = [], set()
    for start in sorted(nxt):
        if start in used:
            continue
        loop, k = [], start
        while k not in used:
            used.add(k)
            loop.append(k)
            k = nxt[k]
        # keep only the turning points
        pts = [loop[m] for m in range(len(loop))
               if cross(sub(loop[m], loop[m - 1]), sub(loop[(m + 1) % len(loop)], loop[m])) != 0]
        loops.append([(x0 + i * cell, y0 + j * cell) for (i, j) in pts])
    return loops


def rounded_poly_d(P, rc):
    """A closed path through polygon corners, each corner rounded with radius rc."""
    k = 0.5523
    n = len(P)
    s = ""
    for m in range(n):
        a, b, c = P[m - 1], P[m], P[(m + 1) % n]
        din, dout = unit(sub(b, a)), unit(sub(c, b))
        r = min(rc, length(sub(b, a)) / 2.01, length(sub(c, b)) / 2.01)
        p0, p3 = sub(b, mul(din, r)), add(b, mul(dout, r))
        s += ("M" if m == 0 else "L") + pt(p0)
        s += "C" + pt(sub(b, mul(din, r * (1 - k)))) + " " + pt(add(b, mul(dout, r * (1 - k)))) + " " + pt(p3)
    return s + "Z"


def seal(pattern):
    """A square seal: vermilion stone face, the design cut in (white, the paper showing)."""
    rows = [r.split() for r in pattern.strip().splitlines()]
    n = len(rows)
    cells = {(i, j) for j, r in enumerate(rows) for i, c in enumerate(r) if c == "#"}
    for (i, j) in cells:  # cells touching only by a corner would make an ambiguous outline
        for di, dj in ((1, 1), (1, -1)):
            if (i + di, j + dj) in cells and (i + di, j) not in cells and (i, j + dj) not in cells:
                raise RuntimeError("seal: cells touch at a corner")
    side = 86.0
    x0 = 50 - side / 2
    cell = side / n
    loops = trace_cells(cells, x0, x0, cell)
    # The stone: a square with softened corners and faintly swelling sides.
    q = [(x0, x0), (x0 + side, x0), (x0 + side, x0 + side), (x0, x0 + side)]
    sgn = -1 if area(loops[0]) > 0 else 1  # wind the stone against the cut's outer loops
    if (area(q) > 0) != (sgn > 0):
        q.reverse()
    rc, k, bulge = 7.0, 0.5523, 0.9
    d = ""
    for m in range(4):
        a, b, c = q[m - 1], q[m], q[(m + 1) % 4]
        din, dout = unit(sub(b, a)), unit(sub(c, b))
        p0, p3 = sub(b, mul(din, rc)), add(b, mul(dout, rc))
        if m == 0:
            d += "M" + pt(p0)
        d += "C" + pt(sub(b, mul(din, rc * (1 - k)))) + " " + pt(add(b, mul(dout, rc * (1 - k)))) + " " + pt(p3)
        # the side to the next corner, bowed out a little
        e = add(c, mul(dout, -rc))
        out = (dout[1], -dout[0])
        if dot(out, sub(mul(add(p3, e), 0.5), (50.0, 50.0))) < 0:
            out = mul(out, -1)
        mid1 = add(add(p3, mul(sub(e, p3), 1 / 3)), mul(out, bulge))
        mid2 = add(add(p3, mul(sub(e, p3), 2 / 3)), mul(out, bulge))
        d += "C" + pt(mid1) + " " + pt(mid2) + " " + pt(e)
    d += "Z"
    for P in loops:
        d += rounded_poly_d(P, cell * 0.22)
    return d

# ---------------------------------------------------------------------------------------
# The set. Each sign is drawn in the 100 box (y down) and then placed standing on the base
# line; its anchor is the base line's centre. Smaller signs have fewer, heavier strokes.

SEAL = """
. . . . . . . .
. # . # # # # .
. # . . # . . .
. # . . # # # .
. # . . # . . .
. # . # # . # .
. # . . . . # .
. . . . . . . .
"""


def sign_twin():
    w = 12
    return [dian((28, 30), w, angle=55, size=1.0), dian((72, 28), w, angle=115, size=0.95),
            dian((50, 72), w, angle=70, size=1.1)]


def sign_wisp():
    w = 10.5
    return [pie((66, 8), (14, 62), w, bend=0.16), dian((26, 18), w, angle=62, size=0.9),
            ti((30, 88), (88, 64), w)]


def sign_reed():
    w = 10
    return [shu((56, 8), (56, 88), w, end="hook"), ti((12, 70), (90, 44), w),
            dian((26, 20), w, angle=62)]


def sign_fan():
    w = 9
    return [heng((10, 22), (86, 16), w), pie((46, 22), (10, 86), w, bend=0.14),
            dian((70, 46), w, angle=65), dian((72, 78), w, angle=60, size=1.05)]


def sign_gate():
    w = 7.8
    return [shu((24, 14), (24, 62), w, end="dew", bow=0.8), shu((50, 20), (50, 58), w, end="dew"),
            heng((40, 14), (88, 11), w, end="taper"), na((10, 52), (94, 90), w, bend=0.08),
            dian((80, 36), w, angle=62)]


def sign_spring():
    w = 7.2
    return [dian((14, 22), w, angle=62, size=0.95), ti((8, 74), (30, 58), w),
            heng((38, 18), (92, 13), w), shu((66, 18), (66, 90), w, end="hook"),
            pie((60, 42), (34, 82), w, bend=0.16), dian((86, 56), w, angle=64)]


def sign_grand():
    w = 6.5
    return [pie((40, 8), (8, 88), w, bend=0.12), dian((50, 44), w, angle=62, size=0.9),
            dian((55, 64), w, angle=64, size=0.95), dian((61, 85), w, angle=66),
            heng((58, 24), (94, 20), w), shu((82, 26), (82, 76), w, end="hook")]


MOTIFS = [
    # file, comment, builder, placement, radius range
    ("seal", "vermilion square seal (chop) with a carved sign", None, "centre", 3, 7),
    ("sign-twin", "brush sign: three heavy dots", sign_twin, "bottom", 7, 9),
    ("sign-wisp", "brush sign: a left sweep, a dot and a rising flick", sign_wisp, "bottom", 9, 11.5),
    ("sign-reed", "brush sign: a hooked vertical crossed low by a rising flick, and a dot", sign_reed,
     "bottom", 11.5, 14),
    ("sign-fan", "brush sign: a horizontal, a left sweep and two dots", sign_fan, "bottom", 14, 18),
    ("sign-gate", "brush sign: two short verticals, a tapering horizontal, a long right sweep and a dot",
     sign_gate, "bottom", 18, 25),
    ("sign-spring", "brush sign: a dot and a flick beside a horizontal, hooked vertical, sweep and dot",
     sign_spring, "bottom", 25, 34),
    ("sign-grand", "brush sign: a long left sweep with three dots beside a horizontal over a hooked vertical",
     sign_grand, "bottom", 34, 48),
]


def draw(name, fn, where):
    if fn is None:
        return [(VERMILION, seal(SEAL))]
    polys = place(fn(), where)
    return [(INK, path_d(ink_loops(polys, name)))]


def build(root):
    publish_set(root, STYLE, "Invented brush-stroke signs in ink black, with a vermilion seal",
                INK, VERMILION, PAPER, MOTIFS, draw)


if __name__ == "__main__":
    build(cli_root(ROOT))
