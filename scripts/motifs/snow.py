#!/usr/bin/env python3
"""Generates the built-in "snow" style: six-fold snowflakes, ice crystals and flurry dots.

Run from the repository root:  python3 scripts/motifs/snow.py
Writes motifs/snow/*.svg and motifs/styles/snow.json.

Every flake is one closed outline traced around a branching skeleton: each arm is a spine of
some half-width with side branches at 60 degrees (which may branch again), ending in a point,
a flat cut or a hexagonal plate; the six arms meet in a hexagonal hub or directly. Tracing the
skeleton's edges (intersecting each branch's edge lines with its parent's) gives a simple
polygon, so the flake is one filled path with crisp facets and no overlapping pieces. Holes
(a hub's window, a plate's ribs) are counter-wound subpaths. Geometry is worked out in a
y-up frame centred on the flake and written into the viewBox 0 0 100 100 (y down).
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import (add, sub, mul, cross, rot, polar, pt, path_element,  # noqa: E402
                             poly_cmds, svg_doc, publish)

STYLE = "snow"
DEEP = "#1d4f8c"   # deep ice blue
MID = "#3f8fcf"    # mid blue
PALE = "#a9d6f2"   # pale ice


# ---------------------------------------------------------------- vector helpers

def right_of(d):
    """The unit normal to the right of direction d (y up)."""
    return (d[1], -d[0])


def meet(p, d, q, e):
    """Intersection of the lines p + s d and q + t e."""
    den = cross(d, e)
    s = cross(sub(q, p), e) / den
    return add(p, mul(d, s))


def hexagon(c, r, first_deg):
    """Six vertices, counter-clockwise (y up), the first at angle first_deg."""
    return [add(c, polar(r, first_deg + 60 * k)) for k in range(6)]


def exit_point(poly, p, d):
    """Where the ray p + s d (s > 0, p inside the convex CCW polygon) leaves it, and the index
    of the edge (poly[i], poly[i+1]) it leaves through."""
    best = None
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        e = sub(b, a)
        den = cross(d, e)
        if abs(den) < 1e-12:
            continue
        s = cross(sub(a, p), e) / den
        t = cross(sub(a, p), d) / den
        if s > 1e-9 and -1e-9 <= t <= 1 + 1e-9 and (best is None or s < best[0]):
            best = (s, i)
    s, i = best
    return add(p, mul(d, s)), i


def entry_point(poly, p, d):
    """Where the line p + s d, coming from far behind p, first enters the convex polygon."""
    far = sub(p, mul(d, 1000.0))
    q, i = exit_point(list(reversed(poly)), add(p, mul(d, 1000.0)), mul(d, -1.0))
    n = len(poly)
    # edge i of the reversed polygon is edge n-2-i of the original
    return q, (n - 2 - i) % n


# ---------------------------------------------------------------- skeleton tracing

class Branch:
    """A spine of `length` and half-width `hw` with side branches.

    kids: (t, side, branch) with t the distance along the spine where the side branch's axis
    leaves it, side +1 (to the right) or -1 (to the left); a side branch leans 60 degrees
    towards the tip. tip: "point" (a 120-degree point), "sharp" (a longer point), "flat",
    or ("plate", R) for a hexagonal plate of circumradius R centred at the spine's end, one
    corner pointing outwards."""

    def __init__(self, length, hw, kids=(), tip="point", angle=60.0):
        self.length = length
        self.hw = hw
        self.kids = list(kids)
        self.tip = tip
        self.angle = angle


def pair(t, branch):
    """The same side branch on both sides at t."""
    return [(t, 1, branch), (t, -1, branch)]


def trace(br, o, d, base_r, base_l):
    """Outline of a branch from its right edge's foot to its left edge's foot, CCW (y up).
    o: the axis start, d: the unit direction; base_r, base_l: (point, direction) of the
    lines its right and left edges start from (the parent's edges, or the hub's)."""
    n = right_of(d)
    pr = add(o, mul(n, br.hw))
    pl = add(o, mul(n, -br.hw))
    pts = [meet(pr, d, *base_r)]
    right_line = (pr, d)
    left_line = (pl, d)
    # right side, base to tip
    for t, side, kid in sorted((k for k in br.kids if k[1] > 0), key=lambda k: k[0]):
        kd = rot(d, -kid.angle)
        pts += trace(kid, add(o, mul(d, t)), kd, right_line, right_line)
    end = add(o, mul(d, br.length))
    tip = br.tip
    if tip == "flat":
        pts += [add(end, mul(n, br.hw)), add(end, mul(n, -br.hw))]
    elif tip in ("point", "sharp"):
        k = 1.0 / math.tan(math.radians(60 if tip == "point" else 35))
        back = br.hw * k
        pts += [add(add(end, mul(d, -back)), mul(n, br.hw)), end,
                add(add(end, mul(d, -back)), mul(n, -br.hw))]
    elif tip[0] == "fork":
        # the spine splits into two pointed prongs: ("fork", angle, length, half-width)
        _, fa, fl, fw = tip
        dr, dl = rot(d, -fa), rot(d, fa)
        nr, nl = right_of(dr), right_of(dl)
        back = fw / math.tan(math.radians(60))
        er, el = add(end, mul(dr, fl)), add(end, mul(dl, fl))
        pts += [meet(pr, d, add(end, mul(nr, fw)), dr),
                add(add(er, mul(dr, -back)), mul(nr, fw)), er,
                add(add(er, mul(dr, -back)), mul(nr, -fw)),
                meet(add(end, mul(nr, -fw)), dr, add(end, mul(nl, fw)), dl),
                add(add(el, mul(dl, -back)), mul(nl, fw)), el,
                add(add(el, mul(dl, -back)), mul(nl, -fw)),
                meet(pl, d, add(end, mul(nl, -fw)), dl)]
    else:
        _, r = tip
        ang = math.degrees(math.atan2(d[1], d[0]))
        plate = hexagon(end, r, ang)
        q1, i1 = entry_point(plate, pr, d)
        q2, i2 = entry_point(plate, pl, d)
        pts.append(q1)
        i = i1
        while i != i2:
            i = (i + 1) % 6
            pts.append(plate[i])
        pts.append(q2)
    # left side, tip to base
    for t, side, kid in sorted((k for k in br.kids if k[1] < 0), key=lambda k: -k[0]):
        kd = rot(d, kid.angle)
        pts += trace(kid, add(o, mul(d, t)), kd, left_line, left_line)
    pts.append(meet(pl, d, *base_l))
    return pts


def flake(arm, hub=None, start=90.0, arms=None):
    """The outline of a six-armed flake. hub: None (the arms meet directly) or the
    circumradius of a hexagonal hub with its corners on the arms."""
    arms = arms or [arm] * 6
    dirs = [polar(1.0, start + 60 * k) for k in range(6)]
    o = (0.0, 0.0)
    pts = []
    if hub is None:
        for k in range(6):
            d, a = dirs[k], arms[k]
            prev_d, next_d = dirs[k - 1], dirs[(k + 1) % 6]
            prev_a, next_a = arms[k - 1], arms[(k + 1) % 6]
            base_r = (add(o, mul(right_of(prev_d), -prev_a.hw)), prev_d)   # previous arm's left edge
            base_l = (add(o, mul(right_of(next_d), next_a.hw)), next_d)    # next arm's right edge
            pts += trace(a, o, d, base_r, base_l)
        return pts
    poly = hexagon(o, hub, start)
    for k in range(6):
        d, a = dirs[k], arms[k]
        n = right_of(d)
        qr, ir = exit_point(poly, add(o, mul(n, a.hw)), d)
        ql, il = exit_point(poly, add(o, mul(n, -a.hw)), d)
        base_r = (poly[ir], sub(poly[(ir + 1) % 6], poly[ir]))
        base_l = (poly[il], sub(poly[(il + 1) % 6], poly[il]))
        pts += trace(a, o, d, base_r, base_l)
        # along the hub to the next arm
        nd, na = dirs[(k + 1) % 6], arms[(k + 1) % 6]
        _, inr = exit_point(poly, add(o, mul(right_of(nd), na.hw)), nd)
        i = il
        while i != inr:
            i = (i + 1) % 6
            pts.append(poly[i])
    return pts


def seg_dist(p, a, b):
    ab, ap = sub(b, a), sub(p, a)
    t = max(0.0, min(1.0, (ap[0] * ab[0] + ap[1] * ab[1]) / (ab[0] ** 2 + ab[1] ** 2)))
    return math.hypot(*sub(ap, mul(ab, t)))


def skeleton(br, o, d, depth=0, out=None, path=()):
    """The axis segments of a branch and its kids: (a, b, hw, depth, path)."""
    out = [] if out is None else out
    out.append((o, add(o, mul(d, br.length)), br.hw, depth, path))
    for i, (t, side, kid) in enumerate(br.kids):
        skeleton(kid, add(o, mul(d, t)), rot(d, -side * kid.angle), depth + 1, out, path + (i,))
    return out


def taper(br):
    """How far back from a branch's end its tip begins."""
    if br.tip == "point":
        return br.hw / math.tan(math.radians(60))
    if br.tip == "sharp":
        return br.hw / math.tan(math.radians(35))
    if br.tip == "flat" or br.tip[0] == "fork":
        return 0.0
    return br.tip[1] - math.sqrt(3.0) * br.hw   # where an edge enters the plate's back corner


def cleared(arm, gap=1.6, shortest=2.2, step=0.1):
    """A copy of the upright arm whose side branches are shortened (or dropped) so that each
    stays inside the arm's own 60-degree wedge and clear of the arm's other branches, by
    `gap` between edges: six such arms never touch each other."""
    lo, hi = polar(1.0, 60.0), polar(1.0, 120.0)
    obstacles = [((0.0, 0.0), polar(arm.length, 90.0), arm.hw, ())]

    def clip(br, o, d, parent_path, path):
        length, s_ = 0.0, step
        while s_ <= br.length + 1e-9:
            q = add(o, mul(d, s_))
            m = br.hw + gap / 2.0
            ok = cross(lo, q) >= m and cross(q, hi) >= m
            if ok:
                for a, b, hw, pth in obstacles:
                    if pth == parent_path or math.hypot(*sub(a, o)) < 1e-6:
                        continue    # its parent, or its twin on the other side
                    if seg_dist(q, a, b) < hw + br.hw + gap:
                        ok = False
                        break
            if not ok:
                break
            length, s_ = s_, s_ + step
        return length

    def walk(br, o, d, path):
        kids = []
        for i, (t, side, kid) in enumerate(br.kids):
            ko, kd = add(o, mul(d, t)), rot(d, -side * kid.angle)
            a = math.radians(kid.angle)
            reach = t + kid.hw / math.sin(a) + br.hw / math.tan(a) + 0.5
            if reach > br.length - taper(br):
                continue    # it would run into its parent's tip
            length = clip(kid, ko, kd, path, path + (i,))
            if length < shortest:
                continue
            shortened = Branch(length, kid.hw, [], kid.tip, kid.angle)
            obstacles.append((ko, add(ko, mul(kd, length)), kid.hw, path + (i,)))
            kids.append((t, side, shortened, kid, ko, kd, path + (i,)))
        out = []
        for t, side, shortened, kid, ko, kd, kpath in kids:
            shortened.kids = walk(Branch(shortened.length, kid.hw, kid.kids, kid.tip, kid.angle),
                                  ko, kd, kpath).kids
            out.append((t, side, shortened))
        return Branch(br.length, br.hw, out, br.tip, br.angle)

    return walk(arm, (0.0, 0.0), polar(1.0, 90.0), ())


# ---------------------------------------------------------------- shapes and output

def circle(c, r, ccw=False, k=0.5523):
    """A circle as four cubic Beziers (y up); counter-clockwise in y-up when ccw."""
    cx, cy = c
    s = -1 if not ccw else 1
    segs = []
    pts = [(cx + r, cy), (cx, cy + s * r), (cx - r, cy), (cx, cy - s * r)]
    out = [("M", [pts[0]])]
    for i in range(4):
        a, b = pts[i], pts[(i + 1) % 4]
        ta = rot(sub(a, c), 90 * s)
        tb = rot(sub(b, c), 90 * s)
        c1 = add(a, mul(ta, k))
        c2 = sub(b, mul(tb, k))
        out.append(("C", [c1, c2, b]))
    out.append(("Z", []))
    return out


def to_svg_pt(p, c=(50.0, 50.0)):
    return (c[0] + p[0], c[1] - p[1])


def path_d(cmds):
    out = []
    last = None
    for op, ps in cmds:
        coords = " ".join(pt(to_svg_pt(p)) for p in ps)
        if op == "Z":
            out.append("Z")
        elif op == last and op == "L":
            out.append(coords)
        else:
            out.append(op + coords)
        last = op
    return " ".join(out).replace(" Z", "Z")


def reverse_poly(pts):
    return list(reversed(pts))


def svg(comment, layers):
    """layers: (colour, [command lists]) drawn in order, one path each."""
    return svg_doc(comment, [path_element(colour, " ".join(path_d(s) for s in shapes), "evenodd")
                             for colour, shapes in layers])


def scale_pts(pts, s):
    return [mul(p, s) for p in pts]


def radius_of(pts):
    return max(math.hypot(*p) for p in pts)


# ---------------------------------------------------------------- the motifs

R = 46.0  # the outer radius every motif is fitted to (4 % margin)


def fit(pts, r=R):
    return scale_pts(pts, r / radius_of(pts))


def flurry_dot():
    return ("Flurry dot: a round snow dot, the smallest filler",
            [(MID, [circle((0, 0), R, True)])])


def sparkle():
    """A six-pointed glint: a star whose gently concave sides meet smoothly in the valleys,
    with a pale heart."""
    valley = 0.36 * R
    cmds = []
    for k in range(6):
        a = 90 + 60 * k
        A, B = polar(R, a), polar(R, a + 60)
        V = polar(valley, a + 30)
        tv = polar(1.0, a + 30 - 90)     # the valley tangent, towards A
        side = math.hypot(*sub(A, V))
        if k == 0:
            cmds.append(("M", [A]))
        cmds.append(("C", [mul(add(A, mul(sub(V, A), 0.3)), 0.9), add(V, mul(tv, 0.28 * side)), V]))
        cmds.append(("C", [add(V, mul(tv, -0.28 * side)), mul(add(B, mul(sub(V, B), 0.3)), 0.9), B]))
    cmds.append(("Z", []))
    return ("Sparkle: a six-pointed glint with gently concave sides and a pale heart",
            [(MID, [cmds]), (PALE, [poly_cmds(hexagon((0, 0), 8.0, 90))])])


def crystal():
    """A small bold ice crystal: six short thick arms, each forking into a V at its end,
    around a solid hexagonal heart."""
    arm = Branch(25.0, 5.4, tip=("fork", 36.0, 17.0, 4.8))
    pts = fit(flake(arm, hub=13.0))
    return ("Ice crystal: six short thick arms forking into V tips around a hexagonal heart",
            [(DEEP, [poly_cmds(pts)])])


def star():
    """A small simple flake: six thick arms, one pair of side branches each, a hub window."""
    side = Branch(13.0, 4.2, tip="point")
    arm = Branch(40.0, 5.0, pair(21.0, side), tip="point")
    pts = fit(flake(arm, hub=12.0))
    return ("Star flake: six thick arms, each with one pair of side branches",
            [(MID, [poly_cmds(pts), poly_cmds(reverse_poly(hexagon((0, 0), 5.5, 90)))])])


def plate():
    """A broad-branched plate: six wide blades between deep notches, each with a slot along
    its rib, around a hub with a hexagonal window."""
    notch_r, shoulder_r, shoulder_a = 0.52 * R, 0.8 * R, 19.0
    outer = []
    shapes = []
    for k in range(6):
        a = 90 + 60 * k
        outer += [polar(shoulder_r, a - shoulder_a), polar(R, a), polar(shoulder_r, a + shoulder_a),
                  polar(notch_r, a + 30)]
    shapes.append(poly_cmds(outer))
    for k in range(6):
        a = 90 + 60 * k
        u, n = polar(1.0, a), polar(1.0, a - 90)
        w, r0, r1 = 3.6, 0.4 * R, 0.78 * R
        slot = [mul(u, r0), add(mul(u, r0 + w * 1.4), mul(n, w)), add(mul(u, r1 - w * 1.4), mul(n, w)),
                mul(u, r1), add(mul(u, r1 - w * 1.4), mul(n, -w)), add(mul(u, r0 + w * 1.4), mul(n, -w))]
        shapes.append(poly_cmds(slot))
    shapes.append(poly_cmds(reverse_poly(hexagon((0, 0), 7.5, 90))))
    return ("Broad-branched plate: six wide blades between deep notches, a slot along each rib",
            [(MID, shapes), (DEEP, [poly_cmds(hexagon((0, 0), 4.0, 90))])])


def star_plates():
    side = Branch(11.0, 3.2, tip="point")
    arm = cleared(Branch(33.0, 3.6, pair(17.0, side), tip=("plate", 11.5)))
    raw = flake(arm, hub=11.0)
    s = R / radius_of(raw)
    inner = [poly_cmds(hexagon(polar(33.0 * s, 90 + 60 * k), 5.0 * s, 90 + 60 * k)) for k in range(6)]
    return ("Stellar plate: six arms with side branches, each ending in a hexagonal plate",
            [(DEEP, [poly_cmds(scale_pts(raw, s)), poly_cmds(reverse_poly(hexagon((0, 0), 5.5, 90)))]),
             (PALE, inner)])


def dendrite():
    b1 = Branch(12.0, 2.6, tip="point")
    b2 = Branch(14.0, 2.5, tip="point")
    b3 = Branch(10.0, 2.4, tip="point")
    b4 = Branch(5.5, 2.3, tip="point")
    arm = cleared(Branch(45.0, 3.0, pair(15.0, b1) + pair(23.5, b2) + pair(31.0, b3) + pair(37.0, b4),
                         tip="sharp"))
    pts = flake(arm, hub=13.0)
    s = R / radius_of(pts)
    return ("Stellar dendrite: a hexagonal heart and six arms with four pairs of side branches",
            [(DEEP, [poly_cmds(scale_pts(pts, s)), poly_cmds(reverse_poly(hexagon((0, 0), 8.0 * s, 90)))]),
             (PALE, [poly_cmds(hexagon((0, 0), 4.5 * s, 90))])])


def fern():
    def side(length, hw=1.8):
        kids = []
        t = 3.2
        while t < length - 3.0:
            kids += pair(t, Branch(7.0, 1.25, tip="sharp"))
            t += 3.3
        return Branch(length, hw, kids, tip="point")
    plan = [(8.0, 9.0), (14.0, 13.0), (20.0, 15.0), (26.0, 13.5), (32.0, 10.5), (37.5, 6.5)]
    kids = []
    for t, l in plan:
        kids += pair(t, side(l))
    arm = cleared(Branch(46.0, 2.5, kids, tip="sharp"), gap=1.3)
    pts = flake(arm, hub=7.0)
    s = R / radius_of(pts)
    return ("Fern-like dendrite: six feathery arms whose side branches branch again",
            [(DEEP, [poly_cmds(scale_pts(pts, s)), poly_cmds(reverse_poly(hexagon((0, 0), 3.2, 90)))]),
             (PALE, [poly_cmds(hexagon((0, 0), 2.0, 90))])])


MOTIFS = [
    # name, builder, min, max
    ("flurry-dot", flurry_dot, 3, 6),
    ("sparkle", sparkle, 6, 9),
    ("crystal", crystal, 9, 13),
    ("star", star, 13, 18),
    ("plate", plate, 18, 24),
    ("star-plates", star_plates, 24, 31),
    ("dendrite", dendrite, 31, 39),
    ("fern", fern, 39, 48),
]


def main():
    def drawn():
        for name, build, lo, hi in MOTIFS:
            comment, layers = build()
            yield name, svg(comment, layers), lo, hi, None

    publish("", STYLE, "Six-fold snowflakes, ice crystals and flurry dots in icy blues",
            "#2a5d96", "#bfe0f5", "#ffffff", drawn())


if __name__ == "__main__":
    main()
