#!/usr/bin/env python3
"""Generate the built-in "floral" motif style: rose hips, buds, a small blossom, plain and
curled leaves, a sprig, a half-open rose and a full open rose, in fresh greens, rose and gold.

Run from the repository root:  python3 scripts/motifs/floral.py
Writes motifs/floral/*.svg and motifs/styles/floral.json.  Python 3 standard library only.

Every shape is built as a dense polygon (parametric petals and leaves, ribbons along Bezier
centrelines), then written as a smooth closed cubic Bezier path through a few of its points.
The hand: naturalistic and rounded, no outlines, form given by layered tones.
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import add, sub, mul, length, unit, lerp, publish  # noqa: E402
from motiflib.contour import (SVG, area, chain, circle, clip_halfplane, dedupe,  # noqa: E402
                              ellipse, mirror_x, offset, perp, resample, ribbon, rot, rotate,
                              scale, smooth_line, tangents, translate)


# ---------------------------------------------------------------------------------------
# The floral hand
# ---------------------------------------------------------------------------------------

# greens
G_DARK = "#2b5e30"
G_MID = "#3f8a3c"
G_LIGHT = "#79b354"
G_PALE = "#b5d98a"
# rose
R_PALE = "#f4a3ad"
R_LIGHT = "#e9778a"
R_MID = "#d24a64"
R_DEEP = "#a82f4b"
R_DARK = "#7c1f37"
# gold
GOLD = "#f0b53e"
GOLD_DARK = "#c98a1e"

STEM = G_MID


def leaf_shape(base, tip, width, bend=0.0, n=120, round_tip=0.0, blunt=0.55):
    """A pointed leaf from base to tip, half-width `width` at its widest (near `blunt` of the
    way up), its midrib bowed sideways by `bend` (fraction of length). Returns
    (outline, midrib polyline, left-half, right-half)."""
    L = length(sub(tip, base))
    d = unit(sub(tip, base))
    nv = perp(d)
    mid = add(lerp(base, tip, 0.5), mul(nv, bend * L))
    rib = chain(base, lerp(base, mid, 0.6), lerp(tip, mid, 0.6), tip, n=80)

    def w(u):
        # smooth ovate profile: round shoulder at `blunt`, tapering to a point
        if u <= 0:
            return 0.0
        a = u / blunt if u < blunt else 1.0
        b = (1 - u) / (1 - blunt) if u > blunt else 1.0
        return width * math.sin(math.pi / 2 * min(a, 1.0)) ** 0.9 * (math.sin(math.pi / 2 * min(b, 1.0)) ** (0.85 + round_tip))

    outline = ribbon(rib, w, n=n)
    # halves: the left edge with the rib, and the right edge with the rib
    us = [(1 - math.cos(math.pi * i / n)) / 2 for i in range(n + 1)]
    c = resample(rib, params=us)
    tg = tangents(resample(rib, count=400))
    left, right = [], []
    for u, p in zip(us, c):
        t = tg[min(int(round(u * 400)), 400)]
        q = perp(t)
        left.append(add(p, mul(q, w(u))))
        right.append(sub(p, mul(q, w(u))))
    half_l = left + list(reversed(c))
    half_r = right + list(reversed(c))
    return outline, rib, dedupe(half_l), dedupe(half_r)


def taper(line, w0, w1=0.0, n=80, cap=True):
    """A tapering filled stroke along a polyline: half-width w0 at the start to w1 at the end."""
    return ribbon(line, lambda u: w0 + (w1 - w0) * u, n=n, start_cap=cap, end_cap=cap and w1 > 0)


def veined_leaf(svg, base, tip, width, bend=0.0, light=G_LIGHT, dark=G_MID, vein=G_PALE,
                veins=4, vein_w=1.1, blunt=0.5, stalk=None):
    outline, rib, hl, hr = leaf_shape(base, tip, width, bend, blunt=blunt)
    if stalk:
        svg.add(STEM, taper(stalk, stalk_w(width), stalk_w(width) * 0.8))
    svg.add(dark, outline)
    # the half turned to the light
    lit = hl if hl[len(hl) // 4][0] < hr[len(hr) // 4][0] else hr
    svg.add(light, lit)
    # midrib and side veins, tapering, in the pale green
    ribline = resample(rib, count=60)
    parts = [taper(ribline[2:-6], vein_w * 1.25, 0.25)]
    Lr = len(ribline)
    for k in range(veins):
        u = 0.2 + 0.6 * k / max(veins - 1, 1)
        i = int(u * (Lr - 1))
        p = ribline[i]
        t = unit(sub(ribline[min(i + 1, Lr - 1)], ribline[max(i - 1, 0)]))
        q = perp(t)
        w_here = width * 0.8 * math.sin(math.pi * min(u / blunt, 1.0) / 2) * (1 - max(0, u - blunt) / (1 - blunt)) ** 0.8
        for sgn in (1, -1):
            end = add(p, add(mul(q, sgn * w_here * 0.78), mul(t, w_here * 0.55)))
            mid = add(p, add(mul(q, sgn * w_here * 0.45), mul(t, w_here * 0.12)))
            parts.append(taper(smooth_line([p, mid, end], 20), vein_w * 0.8, 0.15))
    svg.add(vein, *parts)
    return outline


def stalk_w(width):
    return max(2.2, width * 0.11)


# ---------------------------------------------------------------------------------------
# Motifs
# ---------------------------------------------------------------------------------------


def rose_hip():
    """Smallest filler: a round rose hip with a crown of sepals and a stub of stem."""
    s = SVG("Floral: a round rose hip with a little crown of sepals and a stub of stem; the smallest filler.")
    stem = chain((50, 90.8), (50, 86), (49, 80), (50, 74), n=30)
    s.add(STEM, taper(stem, 5.2, 4.6))
    body = ellipse((50, 50), 30, 31)
    body = [(x, y + 3.0 * ((y - 50) / 31) ** 2 if y > 50 else y) for x, y in body]
    s.add(R_DEEP, body)
    s.add(R_MID, translate(scale(body, 0.86, (50, 50)), (-2.2, -2.8)))
    # crown: three short sepals in dark green
    crown = []
    for ang in (-38, 0, 38):
        line = [rot(p, ang, (50, 24)) for p in chain((50, 24), (50, 18), (50, 14), (50, 8), n=20)]
        crown.append(ribbon(line, lambda u: 6.0 * math.sin(math.pi * (0.15 + 0.85 * u)) ** 0.7 * (1 - u) ** 0.6 + 0.01))
    s.add(G_DARK, *crown)
    s.add(R_PALE, ellipse((38, 44), 7.5, 10, -20))
    return s


def bud():
    """A closed rosebud held in two sepals on a short stem."""
    s = SVG("Floral: a plump closed rosebud cupped by two sepals on a short curving stem.")
    stem = chain((50, 91), (51, 87), (49, 82), (50, 76), n=30)
    s.add(STEM, taper(stem, 5.0, 4.4))
    # the bud: a plump teardrop pointing up
    body = ribbon(chain((50, 82), (50, 58), (50, 34), (53, 8), n=60),
                  lambda u: 31.0 * math.sin(math.pi * min(u / 0.38, 1) / 2) ** 0.5 * (1 - max(0, u - 0.38) / 0.62) ** 0.85)
    s.add(R_DEEP, body)
    # the front petal wrapping across the bud
    front = ribbon(chain((43, 84), (38, 60), (46, 34), (57, 12), n=60),
                   lambda u: 21.0 * math.sin(math.pi * min(u / 0.4, 1) / 2) ** 0.55 * (1 - max(0, u - 0.4) / 0.6) ** 1.05)
    s.add(R_MID, front)
    s.add(R_LIGHT, ribbon(chain((36, 72), (32, 56), (38, 40), (49, 26), n=40),
                          lambda u: 5.0 * math.sin(math.pi * u) ** 0.8))
    # two sepals rising from the stem end along the sides, tips flicking out
    sep_l = ribbon(chain((50, 84), (32, 82), (20, 70), (17, 50), n=50),
                   lambda u: 11.0 * math.sin(math.pi * min(u / 0.3, 1) / 2) * (1 - u) ** 0.8)
    sep_r = ribbon(chain((50, 84), (68, 82), (80, 70), (82, 52), n=50),
                   lambda u: 11.0 * math.sin(math.pi * min(u / 0.3, 1) / 2) * (1 - u) ** 0.8)
    s.add(G_MID, sep_l, sep_r)
    s.add(G_DARK, ellipse((50, 83.5), 10, 5.5))
    return s


def blossom():
    """A small five-petalled wild-rose blossom with a golden heart (radially symmetric)."""
    s = SVG("Floral: a small five-petalled wild-rose blossom with a golden heart; radially symmetric.")
    c = (50, 50)

    def petal(ang, L, W, notch=2.6):
        line = [(50, 50), (50, 50 - L * 0.5), (50, 50 - L)]
        pts = ribbon(line, lambda u: W * math.sin(math.pi * min(u / 0.68, 1) / 2) ** 1.3 * math.sqrt(max(0.0, 1 - (max(0, u - 0.68) / 0.32) ** 2)), n=120)
        # a shallow heart notch at the tip
        out = []
        for x, y in pts:
            dx = x - 50
            if y < 50 - L * 0.7:
                y += notch * math.exp(-(dx / (W * 0.22)) ** 2)
            out.append((x, y))
        return rotate(out, ang, c)

    back = [petal(a, 45.5, 17.5, notch=3.4) for a in range(0, 360, 72)]
    s.add(R_MID, *back)
    s.add(R_LIGHT, *[scale(p, 0.93, c) for p in back])
    # pale streaks toward the petal tips
    s.add(R_PALE, *[rotate(ellipse((50, 25), 5.2, 10.0), a, c) for a in range(0, 360, 72)])
    s.add(R_DEEP, circle(c, 12.5))
    s.add(GOLD, circle(c, 9.5))
    # a ring of stamens
    s.add(GOLD_DARK, *[circle(rot((50, 38.5), a), 2.1, 16) for a in range(18, 378, 36)])
    return s


def leaf():
    """A plain ovate leaf on its stalk, lit from the left, with pale veins."""
    s = SVG("Floral: a plain ovate leaf on a short stalk, two-toned, with pale midrib and veins.")
    stalk = chain((50, 93), (50, 90), (50, 87), (50.5, 84), n=20)
    veined_leaf(s, (50.5, 85), (53, 5), 27.0, bend=0.05, veins=4, vein_w=1.5, blunt=0.42, stalk=stalk)
    return s


def leaf_curled():
    """A larger leaf whose tip curls over and down, showing its paler underside."""
    s = SVG("Floral: a leaf rising on its stalk, its tip curling over and down to show the pale underside.")
    stalk = chain((50, 93), (50, 90), (48, 86), (45, 83), n=20)
    s.add(STEM, taper(stalk, 3.0, 2.6))
    rib = chain((45, 84), (28, 70), (22, 46), (38, 32), (54, 20), (80, 20), (84, 52), n=80)
    blunt = 0.34

    def w(u):
        a = min(u / blunt, 1.0)
        b = (1 - u) / (1 - blunt) if u > blunt else 1.0
        return 20.0 * math.sin(math.pi / 2 * a) ** 0.9 * math.sin(math.pi / 2 * min(b, 1.0)) ** 0.8

    outline = ribbon(rib, w, n=160)
    # the twist: beyond this line the leaf shows its underside
    rl = resample(rib, count=200)
    i_f = int(0.64 * 200)
    q_f = perp(unit(sub(rl[i_f + 1], rl[i_f - 1])))
    fa, fb = add(rl[i_f], mul(q_f, -40)), add(rl[i_f], mul(q_f, 40))
    if ((fb[0] - fa[0]) * (rl[0][1] - fa[1]) - (fb[1] - fa[1]) * (rl[0][0] - fa[0])) < 0:
        fa, fb = fb, fa
    under = clip_halfplane(outline, fa, fb, keep_left=False)
    s.add(G_MID, outline)
    # the upper side's lit half: the outer (left) edge with the rib
    us = [(1 - math.cos(math.pi * i / 160)) / 2 for i in range(161)]
    c = resample(rib, params=us)
    tg = tangents(resample(rib, count=400))
    lit = [add(p, mul(perp(tg[min(int(round(u * 400)), 400)]), w(u))) for u, p in zip(us, c)]
    lit_half = dedupe(lit + list(reversed(c)))
    if area(lit_half) != 0:
        s.add(G_LIGHT, clip_halfplane(lit_half, fa, fb, keep_left=True))
    ribline = resample(rib, count=120)
    side = lambda p: (fb[0] - fa[0]) * (p[1] - fa[1]) - (fb[1] - fa[1]) * (p[0] - fa[0])
    front = [p for p in ribline if side(p) > 1.5]
    veins = [taper(front[3:], 1.9, 0.9)]
    for u in (0.12, 0.26, 0.4):
        i = int(u * 119)
        p = ribline[i]
        t = unit(sub(ribline[i + 1], ribline[i - 1]))
        q = perp(t)
        ww = w(i / 119) * 0.8
        for sgn in (1, -1):
            end = add(p, add(mul(q, sgn * ww), mul(t, ww * 0.6)))
            mid = add(p, add(mul(q, sgn * ww * 0.5), mul(t, ww * 0.15)))
            veins.append(taper(smooth_line([p, mid, end], 20), 1.2, 0.2))
    s.add(G_PALE, *veins)
    # the underside, paler, with a shadow line where it turns
    # the shadow: a narrow strip of the blade just before the turn
    shift = mul(unit(sub(rl[i_f - 4], rl[i_f])), 1.6)
    strip = clip_halfplane(outline, fa, fb, keep_left=True)
    strip = clip_halfplane(strip, add(fa, shift), add(fb, shift), keep_left=False)
    s.add(G_DARK, strip)
    s.add(G_LIGHT, under)
    s.add(G_PALE, offset(under, -1.6))
    back = [p for p in ribline if side(p) < -2.0]
    if len(back) > 4:
        s.add(G_LIGHT, taper(back[:-3], 1.4, 0.3))
    return s


def sprig():
    """A curving sprig: alternate leaves up a stem, a terminal leaf, and three golden berries."""
    s = SVG("Floral: a curving sprig of alternate leaves with a terminal leaf and three golden berries.")
    stem = chain((50, 92.6), (49, 80), (56, 66), (53, 50), (50, 38), (45, 30), (42, 24), n=40)
    pts = resample(stem, count=100)
    # berries on a forked stalk, behind the leaves
    p = pts[72]
    bstalk = [chain(p, (58, 28), (64, 22), (68, 17), n=20), chain(p, (60, 32), (70, 32), (78, 30), n=20),
              chain(p, (58, 36), (66, 40), (72, 44), n=20)]
    s.add(STEM, *[taper(b, 1.3, 1.1) for b in bstalk])
    berries = [((70, 14), 8.4), ((84, 28), 7.6), ((76, 46), 6.8)]
    s.add(GOLD_DARK, *[circle(c, r) for c, r in berries])
    s.add(GOLD, *[circle(add(c, (-0.9, -1.0)), r * 0.8) for c, r in berries])
    s.add("#fbe3a4", *[circle(add(c, (-r * 0.35, -r * 0.4)), r * 0.25, 20) for c, r in berries])
    s.add(STEM, taper(stem, 3.4, 2.0))
    spec = [  # (u along stem, side, length, half-width, angle from stem)
        (0.14, -1, 42, 13.0, 70),
        (0.30, 1, 40, 12.5, 64),
        (0.50, -1, 34, 11.0, 58),
        (0.70, 1, 22, 8.0, 48),
    ]
    for u, side, L, W, ang in spec:
        i = int(u * 100)
        p = pts[i]
        t = unit(sub(pts[i + 1], pts[i - 1]))
        d = rot(t, side * ang, (0, 0))
        tip = add(p, mul(d, L))
        outline, rib, hl, hr = leaf_shape(p, tip, W, bend=-0.08 * side, blunt=0.42)
        s.add(G_MID, outline)
        up = hl if (hl[len(hl) // 4][1] < hr[len(hr) // 4][1]) else hr
        s.add(G_LIGHT, up)
        s.add(G_PALE, taper(resample(rib, count=30)[2:-5], 1.1, 0.2))
    # terminal leaf
    outline, rib, hl, hr = leaf_shape(pts[-2], (31, 5), 9.0, bend=0.08, blunt=0.42)
    s.add(G_MID, outline)
    s.add(G_LIGHT, hl if hl[len(hl) // 4][0] < hr[len(hr) // 4][0] else hr)
    s.add(G_PALE, taper(resample(rib, count=30)[2:-5], 1.0, 0.2))
    return s


def closed(*ctrl, n=40):
    """A dense closed polygon through a chain of cubic Beziers that ends where it starts."""
    return dedupe(chain(*ctrl, n=n))


def rose_side():
    """A half-open rose seen from the side, on its stem with two leaves."""
    s = SVG("Floral: a half-open rose seen from the side, cupped in sepals, with two leaves on its stem.")
    # leaves behind, spreading from the stem low down
    for base, tip, side in (((50, 90), (6, 76), 1), ((50, 86), (94, 70), -1)):
        outline, rib, hl, hr = leaf_shape(base, tip, 9.5, bend=0.16 * side, blunt=0.42)
        s.add(G_MID, outline)
        up = hl if (hl[len(hl) // 4][1] < hr[len(hr) // 4][1]) else hr
        s.add(G_LIGHT, up)
        s.add(G_PALE, taper(resample(rib, count=30)[3:-5], 1.1, 0.2))
    s.add(STEM, taper(chain((50, 92.6), (50, 86), (51, 80), (50, 70), n=30), 3.4, 3.0))
    # back petals: three rounded crowns behind the cup
    back = closed((22, 50), (16, 30), (28, 14), (40, 18), (42, 8), (58, 8), (60, 18),
                  (72, 14), (84, 30), (78, 50), (70, 60), (30, 60), (22, 50))
    s.add(R_DARK, back)
    s.add(R_DEEP, offset(back, -1.3))
    # the tight heart: a dark cone with a petal edge wrapping round it
    s.add(R_DARK, ellipse((50, 30), 13, 10))
    s.add(R_MID, ribbon(chain((38, 34), (38, 24), (50, 18), (60, 22), n=40),
                        lambda u: 3.8 * (1 - u) ** 0.7 * math.sin(math.pi * min(u / 0.15, 1) / 2) + 0.4))
    s.add(R_DEEP, ribbon(chain((47, 36), (46, 30), (52, 26), (58, 30), n=30),
                         lambda u: 2.2 * (1 - u) + 0.4))
    # side petals rising left and right
    lp = closed((20, 20), (14, 40), (26, 66), (50, 68), (46, 52), (38, 30), (20, 20))
    rp = mirror_x(lp)
    for p in (lp, rp):
        s.add(R_DEEP, p)
        s.add(R_MID, offset(p, -1.3))
    # the front petal: a wide bowl dipping at the centre, its corners rolled back
    front = closed((14, 32), (12, 54), (26, 76), (50, 76), (74, 76), (88, 54), (86, 32),
                   (74, 36), (60, 40), (50, 48), (40, 40), (26, 36), (14, 32))
    s.add(R_MID, front)
    s.add(R_LIGHT, offset(front, -1.3))
    lip_l = ribbon(chain((13, 31), (24, 33), (36, 38), (46, 46), n=40),
                   lambda u: 3.8 * (1 - u) ** 0.9 * math.sin(math.pi * min(u / 0.12, 1) / 2) ** 0.5 + 0.01)
    lip_r = mirror_x(lip_l)
    s.add(R_PALE, lip_l, lip_r)
    # sepals hanging from the cup base
    sep = []
    for line in (chain((50, 74), (42, 75), (36, 77), (32, 82), n=30),
                 chain((50, 74), (58, 75), (64, 77), (68, 82), n=30)):
        sep.append(ribbon(line, lambda u: 3.4 * math.sin(math.pi * min(u / 0.25, 1) / 2) * (1 - u) ** 0.9 + 0.01))
    s.add(G_MID, *sep)
    s.add(G_DARK, ellipse((50, 75), 8, 4.2))
    return s


def rose():
    """The feature: a full open rose seen from above, sepal tips between its outer petals."""
    s = SVG("Floral: a full open rose seen from above, layered petals round a curled heart; the feature motif.")
    c = (50, 50)

    def petal(ang, r_tip, half_ang, r_base=4.0, widen=0.0):
        # a broad rounded petal: a polar lobe from r_base to r_tip over +-half_ang
        pts = []
        n = 90
        ha = half_ang + widen
        for i in range(n + 1):
            t = -1 + 2 * i / n
            a = math.radians(ang + ha * t)
            r = r_base + (r_tip - r_base) * (1 - abs(t) ** 2.2) ** 0.6
            pts.append((c[0] + r * math.sin(a), c[1] - r * math.cos(a)))
        return pts

    sep = []
    for a in range(36, 396, 72):
        line = [rot(p, a, c) for p in [(50, 50), (50, 20), (50, 4)]]
        sep.append(ribbon(line, lambda u: 8.0 * math.sin(math.pi * min(u / 0.6, 1) / 2) * (1 - max(0, u - 0.6) / 0.4) ** 0.9 + 0.01))
    s.add(G_MID, *sep)
    s.add(G_DARK, *[ribbon([rot(p, a, c) for p in [(50, 40), (50, 20), (50, 9)]], lambda u: 1.2 * (1 - u) + 0.01) for a in range(36, 396, 72)])
    rings = [  # (count, rotation, tip radius, half angle, rim, body, edge)
        (5, 0, 45.0, 42, R_PALE, R_LIGHT, R_MID),
        (5, 36, 36.0, 42, R_LIGHT, R_MID, R_DEEP),
        (5, 8, 27.0, 44, R_LIGHT, R_MID, R_DEEP),
        (4, 50, 18.5, 52, R_MID, R_DEEP, R_DARK),
    ]
    for count, rot0, rt, ha, rim, body, edge in rings:
        for kk in range(count):
            a0 = rot0 + kk * 360 / count
            s.add(edge, petal(a0, rt, ha, widen=1.6))
            s.add(rim, petal(a0, rt - 1.3, ha))
            s.add(body, petal(a0, rt - 1.3 - (4.5 if rt > 30 else 3.2), ha - 5))
    s.add(R_DARK, circle(c, 10.5))
    curl = [add(c, (r * math.cos(a), r * math.sin(a))) for r, a in
            ((8.2 - 6.0 * i / 40, 0.2 + 5.2 * i / 40) for i in range(41))]
    s.add(R_MID, ribbon(curl, lambda u: 2.3 * (1 - u) + 0.6))
    return s


# ---------------------------------------------------------------------------------------

MOTIFS = [  # (file stem, builder, min, max, anchor)
    ("rose-hip", rose_hip, 3, 7, [0.5, 0.96]),
    ("bud", bud, 7, 9, [0.5, 0.96]),
    ("blossom", blossom, 9, 12, None),
    ("leaf", leaf, 12, 15, [0.5, 0.96]),
    ("leaf-curled", leaf_curled, 15, 18, [0.5, 0.96]),
    ("sprig", sprig, 18, 24, [0.5, 0.96]),
    ("rose-side", rose_side, 24, 34, [0.5, 0.96]),
    ("rose", rose, 34, 48, None),
]


def main():
    publish(os.getcwd(), "floral",
            "Rose hips, buds, blossoms, leaves, a sprig and full roses in fresh greens, rose and gold",
            "#4f7a34", "#2b4a22", "#fffbf2",
            ((stem, build().text(), lo, hi, anchor) for stem, build, lo, hi, anchor in MOTIFS))


if __name__ == "__main__":
    main()
