#!/usr/bin/env python3
"""Generate the built-in "nouveau" (Art Nouveau) motif style: a seed drop, a lily bud,
tendrils and whiplash stems rolling into spirals, an S-bent leaf, an iris, a peacock-feather
eye and a Mucha-like flower roundel, in muted olive, ochre and plum with dark contours.

Run from the repository root:  python3 scripts/motifs/nouveau.py
Writes motifs/nouveau/*.svg and motifs/styles/nouveau.json.  Python 3 standard library only.

Every shape is built as a dense polygon (ribbons of varying width along Bezier centrelines
and logarithmic spirals, parametric petals), then written as a smooth closed cubic Bezier
path through a few of its points.  Contours are filled shapes: each form is drawn dark, then
its fill is drawn inset by the contour weight, so no strokes are used.
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import add, sub, mul, unit, lerp, publish  # noqa: E402
from motiflib.contour import (SVG, area, chain, circle, cubic, dedupe, ellipse,  # noqa: E402
                              offset, perp, resample, ribbon, rot, smooth_line, tangents)


# ---------------------------------------------------------------------------------------
# The nouveau hand
# ---------------------------------------------------------------------------------------
# Every form is a dark filled contour with a flat muted fill inset by the contour weight;
# lines are long S-curves ending in spirals or beads.  The contour is thicker on the small
# motifs (optical sizing) and about 3 % of the box on the large ones.

K = "#2b1b25"        # the dark contour: a plum black
OLIVE = "#7b8440"
OLIVE_L = "#a9ad68"
OCHRE = "#c7953a"
OCHRE_L = "#e6c67f"
PLUM = "#6d3559"
PLUM_L = "#a2678b"


def inked(svg, poly, fill, t):
    """A form with its contour: the dark shape, then the fill inset by t."""
    svg.add(K, poly)
    inner = offset(poly, -t)
    if len(inner) > 3 and abs(area(inner)) > 1.0:
        svg.add(fill, inner)


def ribbon_inked(svg, line, width, fill, t, start_cap=True, end_cap=True, n=160):
    """A stem: a dark ribbon of half-width width(u), its fill where it is wider than t."""
    svg.add(K, ribbon(line, width, n=n, start_cap=start_cap, end_cap=end_cap))
    us = [i / 400 for i in range(401)]
    keep = [u for u in us if width(u) - t > 0.35]
    if len(keep) < 4:
        return
    u0, u1 = keep[0], keep[-1]
    pts = resample(line, count=400)
    sub_line = pts[int(u0 * 400):int(u1 * 400) + 1]
    svg.add(fill, ribbon(sub_line, lambda v: max(width(u0 + (u1 - u0) * v) - t, 0.0) + 0.01,
                         n=n, start_cap=True, end_cap=True))


def spiral_from(p, d, r0, turns, shrink=0.35, cw=True, n=160):
    """A spiral leaving p in direction d: starting radius r0, curling `turns` turns, its
    radius shrinking by the factor `shrink` per turn; clockwise on screen if cw."""
    d = unit(d)
    nrm = (-d[1], d[0]) if cw else (d[1], -d[0])  # towards the centre
    c = add(p, mul(nrm, r0))
    a0 = math.atan2(p[1] - c[1], p[0] - c[0])
    k = -math.log(shrink) / (2 * math.pi)
    sgn = 1 if cw else -1
    out = []
    for i in range(n + 1):
        phi = turns * 2 * math.pi * i / n
        r = r0 * math.exp(-k * phi)
        a = a0 + sgn * phi
        out.append((c[0] + r * math.cos(a), c[1] + r * math.sin(a)))
    return out


def smooth_closed(points, n=24):
    """A dense closed polygon through points with Catmull-Rom tangents."""
    m = len(points)
    out = []
    for i in range(m):
        p0, p1, p2, p3 = points[i - 1], points[i], points[(i + 1) % m], points[(i + 2) % m]
        c1 = add(p1, mul(sub(p2, p0), 1 / 6))
        c2 = sub(p2, mul(sub(p3, p1), 1 / 6))
        out += cubic(p1, c1, c2, p2, n)[:-1]
    return out


def end_dir(line):
    return unit(sub(line[-1], line[-3]))


def leaf_outline(line, wmax, blunt=0.4, tip=1.0):
    """A pointed leaf along a centreline, widest at `blunt` of its length."""
    def w(u):
        a = min(u / blunt, 1.0)
        b = (1 - u) / (1 - blunt) if u > blunt else 1.0
        return wmax * math.sin(math.pi / 2 * a) ** 0.8 * math.sin(math.pi / 2 * min(b, 1.0)) ** tip
    return ribbon(line, w, n=140), w


def vein(line, w0, w1=0.25):
    return ribbon(line, lambda u: w0 + (w1 - w0) * u, n=60, start_cap=True)


def half_side(line, w, sign=1, n=140):
    """One half of a ribbon: its edge on one side with the centreline."""
    us = [(1 - math.cos(math.pi * i / n)) / 2 for i in range(n + 1)]
    c = resample(line, params=us)
    tg = tangents(resample(line, count=400))
    edge = [add(p, mul(perp(tg[min(int(round(u * 400)), 400)]), sign * w(u))) for u, p in zip(us, c)]
    return dedupe(edge + list(reversed(c)))


def inked_leaf(svg, line, wmax, t, fill=OLIVE, light=OLIVE_L, blunt=0.4, lit=1, rib=True):
    """A leaf with its contour, a lit half in the lighter tone and a dark midrib."""
    outline, w = leaf_outline(line, wmax, blunt)
    svg.add(K, outline)
    inner = offset(outline, -t)
    svg.add(fill, inner)
    # the lit half, kept inside the contour
    wi = lambda u: max(w(u) - t * 1.05, 0.0)
    pts = resample(line, count=400)
    keep = [i for i in range(401) if wi(i / 400) > 0.3]
    if keep:
        i0, i1 = keep[0], keep[-1]
        sub_line = pts[i0:i1 + 1]
        hs = half_side(sub_line, lambda v: wi((i0 + (i1 - i0) * v) / 400), lit)
        svg.add(light, hs)
    if rib:
        svg.add(K, vein(pts[int(0.02 * 400):int(0.8 * 400)], t * 0.42, 0.2))
    return outline


# ---------------------------------------------------------------------------------------
# Motifs
# ---------------------------------------------------------------------------------------


def seed():
    """Smallest filler: a seed drop whose tip flicks aside like a flame, on a stub of stalk."""
    s = SVG("Nouveau: a seed drop on a stub of stalk, its tip flicking aside like a flame; the smallest filler.")
    T = 5.2
    s.add(K, ribbon(chain((50, 91.4), (50, 88), (50, 85), (50, 80), n=20), lambda u: 4.6, start_cap=True))
    line = chain((50, 84), (49, 52), (34, 30), (70, 7), n=80)

    def w(u):
        if u < 0.28:
            return 27.0 * math.sqrt(max(0.0, 1 - ((0.28 - u) / 0.28) ** 2))
        return 27.0 * ((1 - u) / 0.72) ** 1.25
    drop = ribbon(line, w, n=160)
    inked(s, drop, OCHRE, T)
    # the seed inside
    s.add(K, circle((48, 62), 10.5))
    s.add(PLUM, circle((48, 62), 6.5))
    return s


def bud():
    """A closed lily bud on a curving stem, cupped by two little sepals."""
    s = SVG("Nouveau: a closed lily bud on a curving stem, cupped by two little sepals.")
    T = 4.6
    stem = chain((50, 91.6), (50, 86), (46, 82), (47, 74), n=30)
    ribbon_inked(s, stem, lambda u: 4.4 - 0.6 * u, OLIVE, T)
    line = chain((47, 80), (42, 58), (46, 34), (52, 22), (56, 14), (56, 10), (60, 5), n=50)

    def w(u):
        if u < 0.3:
            return 22.0 * math.sqrt(max(0.0, 1 - ((0.3 - u) / 0.3) ** 2)) ** 0.8
        return 22.0 * ((1 - u) / 0.7) ** 1.05
    inked(s, ribbon(line, w, n=160), PLUM_L, T)
    # the seam where the petals meet, curving with the bud
    s.add(K, ribbon(chain((50, 70), (44, 54), (48, 36), (56, 18), n=40), lambda u: 1.9 * (1 - u) + 0.35, start_cap=True))
    for line in (chain((47, 80), (36, 80), (24, 76), (16, 62), n=40), chain((48, 80), (60, 80), (72, 76), (80, 64), n=40)):
        outline, w = leaf_outline(line, 8.0, 0.4)
        inked(s, outline, OLIVE, T * 0.85)
    return s


def tendril():
    """A tendril: a short stem rolling up into a wide spiral, with a leaf and a bead."""
    s = SVG("Nouveau: a tendril rising from a leaf and rolling up into a wide spiral ending in a bead.")
    T = 4.0
    leafline = chain((50, 84), (62, 86), (80, 82), (90, 58), n=40)
    inked_leaf(s, leafline, 14.0, T, blunt=0.42, lit=1)
    a = chain((50, 89), (46, 78), (24, 70), (18, 50), n=60)
    sp = spiral_from(a[-1], end_dir(a), 30.0, 1.2, shrink=0.25, cw=True)
    line = a + sp[1:]
    ribbon_inked(s, line, lambda u: 7.0 * (1 - u) + 3.2 * u, OLIVE, T)
    end = line[-1]
    s.add(K, circle(end, 7.0))
    s.add(OCHRE, circle(end, 7.0 - T * 0.75))
    return s

def leaf():
    """A pair of long leaves in whiplash S-bends, two-toned with dark midribs."""
    s = SVG("Nouveau: a pair of long leaves swaying in S-bends from one stalk, two-toned with dark midribs.")
    T = 3.8
    inked_leaf(s, chain((52, 92), (62, 84), (78, 82), (84, 60), (86, 50), (82, 44), (90, 36), n=50), 9.0, T, blunt=0.45, lit=1)
    ribbon_inked(s, chain((50, 92.4), (50, 91), (50, 89.5), (50, 88), n=10), lambda u: 3.6, OLIVE, T)
    inked_leaf(s, chain((50, 89), (46, 70), (24, 66), (26, 42), (28, 22), (52, 20), (62, 4), n=60), 13.5, T, blunt=0.45, lit=-1)
    return s


def whiplash():
    """The signature line: a stem lashing up and over in a long curve, a plum bell hanging
    from its crook, two leaves at its foot."""
    s = SVG("Nouveau: a whiplash stem lashing up and over into a crook that hangs a plum bell flower, with two leaves.")
    T = 3.4
    # leaves at the foot: a long one sweeping right and up, a short one to the left
    inked_leaf(s, chain((52, 90), (66, 88), (84, 82), (86, 58), (87, 50), (84, 44), (90, 38), n=50), 12.0, T, blunt=0.42, lit=1)
    inked_leaf(s, chain((49, 88), (40, 88), (26, 86), (14, 74), n=40), 9.0, T, blunt=0.42, lit=-1)
    # the whip: up to the left, over the top, down into a crook
    line = chain((50, 89), (48, 76), (14, 72), (16, 48), (18, 22), (50, 8), (66, 16), (72, 19), (75, 24), (74, 30), n=60)
    ribbon_inked(s, line, lambda u: 4.4 * (1 - u) ** 0.7 + 2.6, OLIVE, T)
    # the bell hanging from the crook: rounded shoulders flaring to a three-pointed mouth
    top, depth = (74.0, 30.0), 40.0
    pts = []
    n = 60
    for i in range(n + 1):  # right side, cap to mouth
        v = i / n
        hw = 4.5 + 11.0 * math.sin(math.pi / 2 * min(v / 0.8, 1.0)) ** 0.7 + 3.0 * max(0.0, v - 0.8) / 0.2
        pts.append((top[0] + hw, top[1] + depth * v))
    mouth = []
    for i in range(1, 60):  # the mouth from right to left: two hollows between three points
        v = i / 60
        mouth.append((top[0] + 18.5 - 37.0 * v, top[1] + depth - 5.5 * abs(math.sin(2 * math.pi * v)) ** 0.8))
    left = [(2 * top[0] - x, y) for x, y in reversed(pts)]
    bell_poly = dedupe(pts + mouth + left)
    inked(s, bell_poly, PLUM_L, T)
    # the bell's middle petal, darker, ending in the middle point
    mid = [(74, 37), (77.5, 46), (78.5, 62), (74, 70), (69.5, 62), (70.5, 46)]
    s.add(K, offset(smooth_closed(mid), 1.7))
    s.add(PLUM, smooth_closed(mid))
    s.add(K, circle(top, 5.0))
    s.add(OCHRE, circle(top, 5.0 - T * 0.8))
    return s


def iris():
    """A stylised iris: upright standards, drooping falls with golden beards, and two
    sword leaves curving up at its sides."""
    s = SVG("Nouveau: a stylised iris with upright standards, drooping bearded falls and two sword leaves.")
    T = 3.0
    inked_leaf(s, chain((46, 96), (34, 82), (10, 76), (8, 46), n=50), 8.5, T, blunt=0.35, lit=1)
    inked_leaf(s, chain((54, 96), (66, 82), (90, 76), (92, 46), n=50), 8.5, T, blunt=0.35, lit=-1)
    ribbon_inked(s, chain((50, 92.4), (50, 80), (49, 64), (50, 48), n=30), lambda u: 3.6, OLIVE, T)

    def petal(line, wmax, blunt=0.55):
        def w(u):
            a = min(u / blunt, 1.0)
            b = max(0.0, (u - blunt) / (1 - blunt))
            return wmax * math.sin(math.pi / 2 * a) ** 0.7 * math.sqrt(max(0.0, 1 - b * b))
        return ribbon(line, w, n=140)
    # side standards, then the central one
    for line in (chain((48, 44), (40, 36), (30, 24), (30, 10), n=40), chain((52, 44), (60, 36), (70, 24), (70, 10), n=40)):
        inked(s, petal(line, 9.0), PLUM_L, T)
    inked(s, petal(chain((50, 46), (46, 32), (54, 18), (50, 5), n=40), 11.5), PLUM_L, T)
    # falls: sweeping out and down, with an ochre beard
    for sgn in (-1, 1):
        line = [(50 + sgn * (x - 50), y) for x, y in chain((50, 40), (36, 31), (18, 32), (17, 46), (16, 54), (19, 60), (25, 64), n=40)]
        inked(s, leaf_outline(line, 10.0, 0.42)[0], PLUM, T)
        beard = [(50 + sgn * (x - 50), y) for x, y in chain((48, 40), (40, 37), (28, 38), (23, 48), n=30)]
        s.add(OCHRE_L, ribbon(beard, lambda u: 3.2 * (1 - u) ** 0.6 + 0.3, start_cap=True))
    # the heart of the flower
    s.add(K, ellipse((50, 42), 7.5, 6))
    s.add(OCHRE, ellipse((50, 42), 4.5, 3.2))
    return s


def peacock():
    """A peacock feather: a fringed eye on its shaft."""
    s = SVG("Nouveau: a peacock feather, its eye ringed in ochre and olive within a flowing fringe of barbs.")
    T = 2.8
    c = (50, 36)
    # the fringe: an egg, round above and drawn in slowly to the shaft below
    line = chain((50, 90), (50, 70), (50, 50), (50, 4), n=60)

    def w(u):
        if u < 0.62:
            return 31.0 * math.sin(math.pi / 2 * u / 0.62) ** 1.5
        return 31.0 * math.sqrt(max(0.0, 1 - ((u - 0.62) / 0.38) ** 2))
    egg = ribbon(line, w, n=200)
    inked(s, egg, OLIVE, T)
    # barbs: dark lines sweeping up and out from the shaft to the fringe's edge, behind
    # the eye (the shaft runs on under it)
    def edge_x(y):
        u = (90 - y) / 86
        return w(min(max(u, 0.0), 1.0))
    barbs = []
    for k in range(14):
        y0 = 86 - k * 5.6
        y1 = y0 - 11 - 0.25 * k
        half = edge_x(y1) - T - 1.2
        if half < 3:
            continue
        for sgn in (-1, 1):
            p0 = (50 + sgn * 1.0, y0)
            p2 = (50 + sgn * half, y1)
            p1 = (50 + sgn * half * 0.45, y0 - 2.0)
            barbs.append(ribbon(smooth_line([p0, p1, p2], 20), lambda u: 1.05 + 0.35 * math.sin(math.pi * u), n=40,
                                start_cap=True, end_cap=True))
    # above the eye the barbs fan out from its crown
    for k in range(-4, 5):
        ang = k * 20.0
        p0 = rot((50, 20), ang, c)
        p2 = rot((50, 8.5), ang * 1.15, c)
        barbs.append(ribbon([p0, lerp(p0, p2, 0.5), p2], lambda u: 1.3 * (1 - u) + 0.35, n=30, start_cap=True))
    s.add(K, *barbs)
    s.add(K, ribbon(chain((50, 88), (50, 70), (50, 50), (50, 40), n=20), lambda u: 1.4, n=40))
    # shaft
    ribbon_inked(s, chain((50, 93), (50, 90), (50, 87), (50, 82), n=30), lambda u: 3.0 - 0.8 * u, OCHRE, T * 0.6)
    # the eye
    inked(s, ellipse(c, 19, 22.5), OCHRE_L, T)
    inked(s, ellipse((50, 38), 13.5, 16.5), OLIVE_L, T)
    heart = []
    for i in range(160):
        th = 2 * math.pi * i / 160
        dent = 2.4 * math.exp(-((th - math.pi / 2) / 0.35) ** 2)
        heart.append((50 + 8.2 * math.cos(th), 40 + (10.5 - dent) * math.sin(th)))
    inked(s, heart, PLUM, T)
    s.add(OCHRE_L, ellipse((47.5, 36.5), 2.2, 3.4))
    return s


def roundel():
    """The feature: a Mucha-like flower head in a roundel, radially symmetric."""
    s = SVG("Nouveau: a Mucha-like flower head framed by a beaded roundel; the feature motif, radially symmetric.")
    T = 2.6
    c = (50, 50)
    # the open roundel: a gold band between two dark rings, beaded
    s.add(K, circle(c, 46, 160), holes=[circle(c, 37.6, 160)])
    s.add(OCHRE, circle(c, 46 - T, 160), holes=[circle(c, 37.6 + T, 160)])
    s.add(K, *[circle(rot((50, 50 - 41.8), a), 1.25, 20) for a in range(0, 360, 15)])
    # sepals between the petals
    n = 10
    for k in range(n):
        a = k * 360 / n + 180 / n
        line = [rot(p, a, c) for p in chain((50, 50), (50, 40), (50, 30), (50, 16), n=30)]
        inked(s, leaf_outline(line, 5.6, 0.55)[0], OLIVE, T)
    for k in range(n):
        a = k * 360 / n
        line = [rot(p, a, c) for p in chain((50, 46), (50, 38), (50, 28), (50, 17), n=30)]

        def w(u):
            a_ = min(u / 0.6, 1.0)
            b = max(0.0, (u - 0.6) / 0.4)
            return 8.4 * math.sin(math.pi / 2 * a_) ** 0.9 * math.sqrt(max(0.0, 1 - b * b)) ** 0.8
        inked(s, ribbon(line, w, n=120), PLUM_L, T)
        s.add(K, vein(line[8:24], 1.05, 0.3))
    inked(s, circle(c, 12.5), OCHRE, T)
    inked(s, circle(c, 7.0), PLUM, T)
    s.add(OCHRE_L, *[circle(rot((50, 50 - 9.5), a), 1.4, 16) for a in range(0, 360, 30)])
    return s


# ---------------------------------------------------------------------------------------

MOTIFS = [  # (file stem, builder, min, max, anchor)
    ("seed", seed, 3, 7, [0.5, 0.96]),
    ("bud", bud, 7, 9, [0.5, 0.96]),
    ("tendril", tendril, 9, 12, [0.5, 0.96]),
    ("leaf", leaf, 12, 15, [0.5, 0.96]),
    ("whiplash", whiplash, 15, 18, [0.5, 0.96]),
    ("iris", iris, 18, 24, [0.5, 0.96]),
    ("peacock", peacock, 24, 34, [0.5, 0.96]),
    ("roundel", roundel, 34, 48, None),
]


def main():
    publish(os.getcwd(), "nouveau",
            "Whiplash tendrils, lilies, irises, peacock eyes and a flower roundel in olive, ochre and plum",
            "#3d2a33", "#c7953a", "#f3ead4",
            ((stem, build().text(), lo, hi, anchor) for stem, build, lo, hi, anchor in MOTIFS))


if __name__ == "__main__":
    main()
