#!/usr/bin/env python3
"""Generates flourish's built-in "alchemic" style: alchemical-looking signs in a quick pen hand.

Run from the repository root:  python3 scripts/motifs/alchemic.py

Writes motifs/alchemic/*.svg and motifs/styles/alchemic.json. Standard library only.

After the thesis's "alchemic scribbles": the sun (circle and point), the crescent moon, the
element triangles (fire; earth with its bar), sulfur (triangle over a cross), mercury (horns,
circle and cross), a star spark and dots as fillers. Each sign is a few pen strokes of one
weight: a centreline through a few points, the pen's slightly oval nib swept along it (the
outline is the nib's envelope), starting with a small landing blob or a clean touch and
leaving with a quick lift or a flick. The strokes are merged into one outline (polygon
union) and fitted with smooth cubic Beziers. A seeded random wobble keeps the hand alive but
the output fixed.
"""

import math
import os
import random
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import ROOT, add, sub, mul, length, unit, area, cli_root  # noqa: E402
from motiflib.pen import stroke, place_groups, ink_loops, path_d, publish_set  # noqa: E402

STYLE = "alchemic"

INK = "#2e2015"      # iron-gall ink, brown-black
RED = "#8c2a1d"      # blood red accent
PARCHMENT = "#efe3c5"
CURVE = "#4a3221"

# The pen's imprint: a slightly oval nib held slanted, the same for every stroke, so the line
# swells a little in strokes falling to the left and thins a little in those falling right.
NIB = (40.0, 1.12, 0.88)  # angle (degrees), semi-axes along and across it


# ---------------------------------------------------------------------------------------
# The pen. `r` is the line's half-width; every stroke has the same few ends: a small landing
# blob or a clean touch at the start, a quick lift (thinning, rounded) or a flick at the end.


def polyline_len(pts):
    return sum(length(sub(pts[i], pts[i - 1])) for i in range(1, len(pts)))


def pen(pts, r, rng, start="blob", end="lift", wobble=0.035):
    """A pen stroke along the polyline `pts` (a dozen or more points)."""
    # a faint sideways tremor, low in frequency, and a faint swell and thinning of the line
    ph1, ph2 = rng.uniform(0, 6.3), rng.uniform(0, 6.3)
    total = polyline_len(pts)
    out, rad = [], []
    s = 0.0
    for i, p in enumerate(pts):
        if i:
            s += length(sub(p, pts[i - 1]))
        a = pts[max(i - 1, 0)]
        b = pts[min(i + 1, len(pts) - 1)]
        t = unit(sub(b, a))
        nrm = (-t[1], t[0])
        u = s / total if total else 0
        shift = 0.25 * math.sin(2 * math.pi * 1.3 * u + ph1) * min(1.0, 4 * u, 4 * (1 - u))
        out.append(add(p, mul(nrm, shift)))
        d0, d1 = s, total - s
        k = 1 + wobble * math.sin(2 * math.pi * 1.7 * u + ph2)
        if start == "blob":
            k *= 1 + 0.16 * math.exp(-(d0 / (2.2 * r)) ** 2)
        elif start == "touch":
            k *= 1 - 0.3 * math.exp(-(d0 / (1.8 * r)) ** 2)
        if end == "lift":
            k *= 1 - 0.36 * math.exp(-(d1 / (2.6 * r)) ** 2)
        elif end == "flick":
            k *= 1 - 0.62 * math.exp(-(d1 / (3.0 * r)) ** 2)
        elif end == "blob":
            k *= 1 + 0.12 * math.exp(-(d1 / (2.2 * r)) ** 2)
        rad.append(r * k)
    return stroke(out, rad, NIB)


def seg_pts(a, b, bow=0.0, n=14):
    """Points along a straight line a->b bowed sideways by `bow` at its middle."""
    d, nrm = unit(sub(b, a)), None
    nrm = (-d[1], d[0])
    return [add(add(a, mul(sub(b, a), i / n)), mul(nrm, bow * 4 * (i / n) * (1 - i / n)))
            for i in range(n + 1)]


def arc_pts(c, R, a0, a1, n=None, r_end=None, drift_from=0.0):
    """Points along a circle (angles in degrees, y down); the radius may drift to r_end, the
    drift starting at the fraction `drift_from` of the way."""
    n = n or max(8, int(abs(a1 - a0) / 6))
    r_end = R if r_end is None else r_end
    out = []
    for i in range(n + 1):
        f = i / n
        a = math.radians(a0 + (a1 - a0) * f)
        g = max(0.0, (f - drift_from) / (1 - drift_from))
        rr = R + (r_end - R) * g * g
        out.append((c[0] + rr * math.cos(a), c[1] + rr * math.sin(a)))
    return out


def blob(c, r, rng, squash=0.93):
    """A dot: the pen set down and turned a little; round, faintly uneven."""
    a = rng.uniform(0, math.pi)
    p1, p2 = rng.uniform(0, 6.3), rng.uniform(0, 6.3)
    out = []
    for k in range(72):
        t = 2 * math.pi * k / 72
        rr = r * (1 + 0.02 * math.sin(2 * t + p1) + 0.015 * math.sin(3 * t + p2))
        x, y = rr * math.cos(t), rr * squash * math.sin(t)
        out.append((c[0] + x * math.cos(a) - y * math.sin(a), c[1] + x * math.sin(a) + y * math.cos(a)))
    if area(out) < 0:
        out.reverse()
    return out


# ---------------------------------------------------------------------------------------
# The signs. Each returns (ink polygons, red polygons), drawn in the 100 box (y down); they
# are then placed (standing on the base line, or centred). Small signs have a heavier line.


def sign_dots(rng):
    r = 15.0
    return [], [blob((50, 27), r, rng), blob((27, 67), r, rng), blob((73, 67), r, rng)]


def sign_spark(rng):
    r = 6.0
    ink = []
    for k, (ang, L) in enumerate(((92, 44), (30, 40), (148, 42))):
        a = math.radians(ang + rng.uniform(-4, 4))
        d = (math.cos(a), math.sin(a))
        p0 = add((50, 50), mul(d, -L))
        p1 = add((50, 50), mul(d, L * rng.uniform(0.9, 1.0)))
        ink.append(pen(seg_pts(p0, p1, bow=rng.uniform(-2, 2)), r, rng, start="touch", end="lift",
                       wobble=0.0))
    return ink, [blob((50, 50), 8.5, rng)]


def sign_moon(rng):
    r = 5.0
    c, R = (46, 50), 40.0
    top, bot = -62.0, 62.0                     # the horns, in degrees from the open side
    ht = (c[0] + R * math.cos(math.radians(top)), c[1] + R * math.sin(math.radians(top)))
    hb = (c[0] + R * math.cos(math.radians(bot)), c[1] + R * math.sin(math.radians(bot)))
    # the inner edge: a circle through both horns, centred further to the open side
    ci = (c[0] + 15.0, c[1])
    Ri = length(sub(ht, ci))
    ai_t = math.degrees(math.atan2(ht[1] - ci[1], ht[0] - ci[0]))
    ai_b = math.degrees(math.atan2(hb[1] - ci[1], hb[0] - ci[0]))
    # the back of the moon, from the upper horn round through the left to the lower horn
    outer = pen(arc_pts(c, R, 360 + top, bot, 40), r, rng, start="blob", end="none")
    # the inner edge, from the lower horn back up to the upper one, running on a little
    inner = pen(arc_pts(ci, Ri, ai_b, ai_t + 360 - 4, 36), r, rng, start="none", end="flick")
    return [outer, inner], []


def triangle(pts3, r, rng, overshoot=None, bows=(1.2, -0.8, 1.0)):
    """Three pen strokes round a triangle: a blob where the pen lands, each side ending a
    little past its corner, the last one running on past the first corner and lifting."""
    a, b, c = pts3
    s1 = pen(seg_pts(a, b, bows[0]), r, rng, start="blob", end="none")
    s2 = pen(seg_pts(b, c, bows[1]), r, rng, start="none", end="none")
    d = unit(sub(a, c))
    overshoot = 1.2 * r if overshoot is None else overshoot
    s3 = pen(seg_pts(c, add(a, mul(d, overshoot)), bows[2]), r, rng, start="none", end="lift")
    return [s1, s2, s3]


def sign_fire(rng):
    r = 5.3
    h = 84 * math.sqrt(3) / 2
    return triangle([(50, 92 - h), (8, 92), (92, 92)], r, rng), []


def sign_earth(rng):
    r = 4.9
    h = 84 * math.sqrt(3) / 2
    top = 92 - h
    ink = triangle([(8, top), (50, 92), (92, top)], r, rng, bows=(-1.0, 1.0, 0.8))
    y = top + 0.42 * h
    half = 42 * (1 - 0.42) + 5
    ink.append(pen(seg_pts((50 - half, y + 0.6), (50 + half, y - 0.6), -0.8), r, rng, start="blob",
                   end="lift"))
    return ink, []


def sign_sun(rng):
    r = 4.4
    c, R = (50, 50), 40.5
    a0 = 205 + rng.uniform(-5, 5)
    # the second stroke runs on over the first one's light start, so the ring closes cleanly
    s1 = pen(arc_pts(c, R, a0, a0 + 200), r, rng, start="touch", end="none")
    s2 = pen(arc_pts(c, R, a0 + 196, a0 + 372), r, rng, start="none", end="none")
    return [s1, s2], [blob(c, 9.5, rng)]


def pen_cross(top, bottom, bar_y, half, r, rng):
    x = (top[0] + bottom[0]) / 2
    v = pen(seg_pts(top, bottom, 0.8), r, rng, start="touch", end="lift")
    h = pen(seg_pts((x - half, bar_y + 0.5), (x + half, bar_y - 0.5), -0.7), r, rng, start="blob",
            end="lift")
    return [v, h]


def sign_sulfur(rng):
    r = 3.7
    w = 66
    h = w * math.sqrt(3) / 2
    base = 6 + h
    ink = triangle([(50, 6), (50 - w / 2, base), (50 + w / 2, base)], r, rng)
    ink += pen_cross((50, base + 1), (50, 94), base + 0.45 * (94 - base), 22, r, rng)
    return ink, []


def sign_mercury(rng):
    r = 3.4
    cc, R = (50, 46), 19.0
    ring = [pen(arc_pts(cc, R, 200, 400), r, rng, start="touch", end="none"),
            pen(arc_pts(cc, R, 396, 572), r, rng, start="none", end="none")]
    # the horns: a crescent cup resting on the circle
    hc, hR = (50, cc[1] - R - 16), 20.0
    horns = pen(arc_pts(hc, hR, 10, 170, 30), r, rng, start="touch", end="lift")
    ink = ring + [horns]
    ink += pen_cross((50, cc[1] + R + 1), (50, 94), 80, 15, r, rng)
    return ink, []


MOTIFS = [
    # file, comment, builder, placement, radius range
    ("dots", "three dots in blood red, a filler", sign_dots, "centre", 3, 7),
    ("spark", "a star spark: three quick crossing strokes round a red point", sign_spark, "centre", 7, 9.5),
    ("moon", "the crescent moon, drawn in two pen strokes", sign_moon, "centre", 9.5, 12),
    ("fire", "the fire triangle, pointing up", sign_fire, "bottom", 12, 15),
    ("earth", "the earth triangle, pointing down, with its bar", sign_earth, "bottom", 15, 19),
    ("sun", "the sun: a circle round a red point", sign_sun, "centre", 19, 26),
    ("sulfur", "sulfur: a triangle over a cross", sign_sulfur, "bottom", 26, 35),
    ("mercury", "mercury: horns over a circle over a cross", sign_mercury, "bottom", 35, 48),
]


def draw(name, fn, where):
    rng = random.Random(name)
    ink, red = fn(rng)
    ink, red = place_groups([ink, red], where)
    body = []
    if ink:
        body.append((INK, path_d(ink_loops(ink, name))))
    if red:
        body.append((RED, path_d(ink_loops(red, name + " (red)"))))
    return body


def build(root):
    publish_set(root, STYLE, "Alchemical signs in a quick pen hand, iron-gall ink with blood red",
                CURVE, RED, PARCHMENT, MOTIFS, draw)


if __name__ == "__main__":
    build(cli_root(ROOT))
