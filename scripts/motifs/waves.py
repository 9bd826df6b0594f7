#!/usr/bin/env python3
"""Generates the built-in "waves" style: breaking waves, scroll waves, ripples, spray and foam.

Run from the repository root:  python3 scripts/motifs/waves.py
Writes motifs/waves/*.svg and motifs/styles/waves.json.

The curvature language is the spiral: every crest rolls forward (to the right) into a
logarithmic spiral, the same family of curl in the scroll, the curl and the breaker. Outlines
are sampled from parametric pieces (spirals, tapered ribbons, blended slopes) and written as
smooth cubic Beziers (Catmull-Rom tangents, corners kept where a piece ends in a point).
Each wave grows from its trough at the bottom centre (the anchor, [0.5, 0.96]) and keeps
inside the circle of the box (centre 50 50, radius 46) that rests on that point, so that it
stands on the curve filling its proxy: the renderer's "standing" fit. Colours: navy for the
wave, teal for its body and the small fry, white foam drawn as filled shapes over the blue.
Coordinates are the viewBox's (0 0 100 100, y down).
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import (add, sub, mul, lerp, length, resample_even, pt,  # noqa: E402
                             path_element, svg_doc, publish)

STYLE = "waves"
NAVY = "#1b2d5b"
TEAL = "#2a8a9c"
FOAM = "#ffffff"
BASE = 96.0   # the trough line every wave grows from


# ---------------------------------------------------------------- vector helpers

def unit(v):
    n = length(v)
    return (v[0] / n, v[1] / n)


def perp(v):
    """v turned a quarter to the left as seen on screen (y down)."""
    return (v[1], -v[0])


def polar(c, r, deg):
    """A point at angle deg (counter-clockwise as seen, 90 = up) from c."""
    a = math.radians(deg)
    return (c[0] + r * math.cos(a), c[1] - r * math.sin(a))


def bezier(p0, p1, p2, p3, t):
    u = 1 - t
    return (u ** 3 * p0[0] + 3 * u * u * t * p1[0] + 3 * u * t * t * p2[0] + t ** 3 * p3[0],
            u ** 3 * p0[1] + 3 * u * u * t * p1[1] + 3 * u * t * t * p2[1] + t ** 3 * p3[1])


def bezier_pts(p0, p1, p2, p3, n, first=True):
    return [bezier(p0, p1, p2, p3, i / n) for i in range(0 if first else 1, n + 1)]


# ---------------------------------------------------------------- outlines

class Outline:
    """A closed outline sampled as points; `corners` holds the indices where the tangent may
    break (points of tips, the corners of the base)."""

    def __init__(self):
        self.pts = []
        self.corners = set()

    def extend(self, pts, corner_first=False, corner_last=False):
        if self.pts and length(sub(self.pts[-1], pts[0])) < 1e-6:
            pts = pts[1:]
            if corner_first:
                self.corners.add(len(self.pts) - 1)
        elif corner_first:
            self.corners.add(len(self.pts))
        self.pts += pts
        if corner_last:
            self.corners.add(len(self.pts) - 1)
        return self

    def corner(self):
        self.corners.add(len(self.pts) - 1)
        return self


def smooth_cmds(outline, closed=True):
    """Cubic Beziers through the outline's points with Catmull-Rom tangents, broken at its
    corners."""
    pts = outline.pts
    n = len(pts)
    if closed and length(sub(pts[0], pts[-1])) < 1e-6:
        pts = pts[:-1]
        n -= 1
    corners = {i % n for i in outline.corners}

    def tangent(i, side):
        if i in corners:
            j = (i + 1) % n if side > 0 else (i - 1) % n
            return mul(sub(pts[j], pts[i]), side * 0.5) if True else None
        a, b = pts[(i - 1) % n], pts[(i + 1) % n]
        d = sub(b, a)
        # scale by the neighbouring chord so uneven spacing does not overshoot
        la, lb = length(sub(pts[i], a)), length(sub(b, pts[i]))
        chord = lb if side > 0 else la
        return mul(unit(d), chord) if length(d) > 1e-9 else (0.0, 0.0)

    cmds = [("M", [pts[0]])]
    for i in range(n):
        j = (i + 1) % n
        t0 = tangent(i, 1)
        t1 = tangent(j, -1)
        if j in corners:
            t1 = mul(sub(pts[j], pts[i]), 0.5)
        if i in corners:
            t0 = mul(sub(pts[j], pts[i]), 0.5)
        cmds.append(("C", [add(pts[i], mul(t0, 1 / 3)), sub(pts[j], mul(t1, 1 / 3)), pts[j]]))
    cmds.append(("Z", []))
    return cmds


def ribbon(center, width, n=24, start="point", end="point"):
    """A tapered stroke as a closed outline: center(u) and width(u) for u in [0, 1]."""
    return ribbon_pts([center(i / n) for i in range(n + 1)], [width(i / n) for i in range(n + 1)],
                      start, end)


def ribbon_pts(cs, ws, start="point", end="point"):
    """A tapered stroke along the points cs with full widths ws. An end whose width is 0 is a
    point; otherwise it is cut square ("flat") or capped ("round")."""
    n = len(cs) - 1
    left, right = [], []
    for i in range(n + 1):
        a, b = cs[max(0, i - 1)], cs[min(n, i + 1)]
        nrm = perp(unit(sub(b, a)))
        left.append(add(cs[i], mul(nrm, ws[i] / 2)))
        right.append(add(cs[i], mul(nrm, -ws[i] / 2)))

    def cap(c, d, r):
        nrm = perp(d)
        return [add(c, add(mul(nrm, r * math.cos(t)), mul(d, r * math.sin(t))))
                for t in (math.pi / 4, math.pi / 2, 3 * math.pi / 4)]

    o = Outline()
    pointed_end, pointed_start = ws[-1] < 1e-6, ws[0] < 1e-6
    if pointed_start:
        o.extend([cs[0]], corner_first=True)
        o.extend(left[1:-1] if pointed_end else left[1:])
    else:
        o.extend(left, corner_first=(start != "round"))
    if pointed_end:
        o.extend([cs[-1]], corner_first=True)
    else:
        if end == "round":
            o.extend(cap(cs[-1], unit(sub(cs[-1], cs[-2])), ws[-1] / 2))
        else:
            o.corner()
        o.extend([right[-1]], corner_first=(end != "round"))
    back = list(reversed(right))[1:]
    if pointed_start:
        o.extend(back[:-1])
    else:
        o.extend(back)
        if start == "round":
            o.extend(cap(cs[0], unit(sub(cs[0], cs[1])), ws[0] / 2))
        else:
            o.corner()
    return o


def circle(c, r, k=0.5523):
    cx, cy = c
    p = [(cx + r, cy), (cx, cy + r), (cx - r, cy), (cx, cy - r)]
    t = [(0, r), (-r, 0), (0, -r), (r, 0)]
    cmds = [("M", [p[0]])]
    for i in range(4):
        j = (i + 1) % 4
        cmds.append(("C", [add(p[i], mul(t[i], k)), sub(p[j], mul(t[j], k)), p[j]]))
    cmds.append(("Z", []))
    return cmds


def drop(tail, tip_end, width, m=1.6, n=20):
    """A teardrop from a point at `tail` to its round end at `tip_end`, `width` across at
    its widest (the classic curve x = sin t sin^m(t/2), y = cos t)."""
    d = unit(sub(tip_end, tail))
    nrm = perp(d)
    L = length(sub(tip_end, tail))
    o = Outline()
    widest = max(math.sin(t) * math.sin(t / 2) ** m for t in (k * math.pi / 500 for k in range(1000)))
    for i in range(n):
        t = 2 * math.pi * i / n
        x = math.sin(t) * math.sin(t / 2) ** m / widest * 0.65
        y = (1 - math.cos(t)) / 2           # 0 at the tail, 1 at the round end
        o.pts.append(add(tail, add(mul(d, y * L), mul(nrm, x * width / 2 / 0.65))))
    o.corners.add(0)
    return o


# ---------------------------------------------------------------- output

def path_d(cmds):
    out = []
    for op, ps in cmds:
        if op == "Z":
            out.append("Z")
        else:
            out.append(op + " ".join(pt(p) for p in ps))
    return " ".join(out).replace(" Z", "Z")


def svg(comment, layers):
    """layers: (colour, [command lists]) drawn in order, one path each."""
    return svg_doc(comment, [path_element(colour, " ".join(path_d(s) for s in shapes), "evenodd")
                             for colour, shapes in layers if shapes])


# ---------------------------------------------------------------- wave pieces

def spiral_r(r0, k, a0, a):
    return r0 * math.exp(-k * abs(math.radians(a - a0)))


O = (50.0, 50.0)   # the circle every wave stands in: it rests on the anchor at the bottom
RC = 46.0


def rim(deg, r=RC - 0.5):
    """A point on the circle the motif stands in."""
    return polar(O, r, deg)


def arc(c, r, a0, a1, n):
    return [polar(c, r, a0 + (a1 - a0) * i / n) for i in range(n + 1)]


def lip_curve(u, most):
    """How thick a curl is along its spiral, as a share of the radius: `most` where it leaves
    the wave, evenly at first (its underside parallel to its back), thinning to a point."""
    return most * math.cos(math.pi / 2 * u) ** 0.75


class Wave:
    """A wave breaking to the right, standing in the motif's circle.

    Its foot is an arc of the circle from angle `foot_l` (lower left) round the bottom to
    `foot_r` (lower right). From the left end its back rises (leaving along `back_dir`) to the
    top of a crest that rolls over clockwise as a logarithmic spiral about c (radius r0 at
    angle a0, on to the tip at a1, shrinking at k a radian); the curl is lip(u) of the
    radius thick (u from 0 at a0 to 1 at the tip) and returns along its underside to a0,
    from where the face drops to the foot's right end. face: the face Bezier's inner
    control points, as offsets from its ends.

    The outer boundary (back, outer spiral) and the inner one (face, underside) are sampled
    with matching points, so that any fraction f between them gives a flow line from the
    foot into the curl: the body's bands and foam stripes follow them."""

    def __init__(self, foot_l, foot_r, back_dir, c, r0, a0, a1, k, lip, face,
                 n_low=14, n_spiral=32):
        self.foot_l, self.foot_r = foot_l, foot_r
        left, right = rim(foot_l), rim(foot_r)
        self.left, self.right, self.c = left, right, c
        angles = [a0 + (a1 - a0) * i / n_spiral for i in range(n_spiral + 1)]
        self.outer_sp = [polar(c, spiral_r(r0, k, a0, a), a) for a in angles]
        self.inner_sp = [polar(c, spiral_r(r0, k, a0, a) * (1 - lip(i / n_spiral)), a)
                         for i, a in enumerate(angles)]
        s0, t0 = self.outer_sp[0], unit(sub(self.outer_sp[1], self.outer_sp[0]))
        back_len = length(sub(s0, left))
        back = bezier_pts(left, add(left, mul(unit(back_dir), back_len * 0.45)),
                          sub(s0, mul(t0, back_len * 0.45)), s0, 60)
        s1 = self.inner_sp[0]
        f0, f1 = face
        # the face leaves the underside along it (no kink), as far as f0 asks
        f0 = mul(unit(sub(self.inner_sp[0], self.inner_sp[1])), length(f0))
        face_pts = bezier_pts(s1, add(s1, f0), add(right, f1), right, 60)
        self.back = resample_even(back, n_low)
        self.face = resample_even(list(reversed(face_pts)), n_low)   # from the foot up
        self.outer = self.back + self.outer_sp[1:]
        self.inner = self.face + self.inner_sp[1:]
        self.n_low = n_low
        self.claws = []

    def foot_point(self, f):
        return rim(self.foot_l + (self.foot_r - self.foot_l) * f)

    def line(self, f, k0=0, k1=None):
        """The flow line at fraction f from the outer boundary (0) to the inner (1); at the
        foot it starts on the foot's arc."""
        k1 = len(self.outer) - 1 if k1 is None else k1
        shift = sub(self.foot_point(f), lerp(self.left, self.right, f))
        out = []
        for i in range(k0, k1 + 1):
            fade = max(0.0, 1.0 - i / self.n_low) ** 2
            out.append(add(lerp(self.outer[i], self.inner[i], f), mul(shift, fade)))
        return out

    def add_claw(self, i, m, reach, bend=0.7):
        """A finger of foam standing out of the outer spiral between its points i and i+m
        (counted along the spiral), hooking forward."""
        self.claws.append((i, m, reach, bend))

    def outline(self):
        o = Outline()
        o.extend(arc(O, RC - 0.5, self.foot_r, self.foot_l, 16), corner_first=True)
        o.corner()
        outer = self.outer
        nb = len(self.back)
        claws = {nb - 1 + i: (m, reach, bend) for i, m, reach, bend in self.claws}
        j = 1
        while j < len(outer):
            if j in claws:
                m, reach, bend = claws[j]
                p0, p1 = outer[j], outer[j + m]
                mid = lerp(p0, p1, 0.5)
                out = unit(sub(mid, self.c))
                fwd = unit(sub(p1, p0))
                # a finger: its back edge bulges out and over, its front edge is hollow,
                # the tip hooks forward and down over the next finger's root
                tip = add(mid, add(mul(out, reach * 0.62), mul(fwd, reach * bend)))
                arrive = unit(add(mul(fwd, 0.75), mul(out, -0.65)))
                back_edge = bezier_pts(p0, add(p0, mul(out, reach * 0.75)),
                                       sub(tip, mul(arrive, reach * 0.45)), tip, 6)
                front_edge = bezier_pts(tip, add(tip, mul(add(fwd, mul(out, 0.2)), -reach * 0.3)),
                                        add(p1, mul(out, reach * 0.3)), p1, 6)
                o.extend(back_edge, corner_first=True)
                o.corner()
                o.extend(front_edge[1:])
                o.corner()
                j += m + 1
                continue
            o.pts.append(outer[j])
            j += 1
        o.corner()      # the curl's tip
        o.extend(list(reversed(self.inner))[1:])
        return o


def band(wave, f0, f1, k1, taper_end=True):
    """The region between two flow lines, from the foot to point k1, on the foot's arc."""
    a = wave.line(f0, 0, k1)
    b = wave.line(f1, 0, k1)
    o = Outline()
    o.extend(a, corner_first=True)
    if taper_end:
        o.pts[-1] = lerp(a[-1], b[-1], 0.5)
        o.corner()
        o.extend(list(reversed(b))[1:])
    else:
        o.corner()
        o.extend(list(reversed(b)), corner_first=True)
    o.corner()
    g0 = wave.foot_l + (wave.foot_r - wave.foot_l) * f1
    g1 = wave.foot_l + (wave.foot_r - wave.foot_l) * f0
    o.extend(arc(O, RC - 0.5, g0, g1, 6)[1:-1])
    return o


def stripe(wave, f, k0, k1, w, n=18, share=0.32):
    """A foam stripe along the flow line at f, from point k0 to k1, w wide at most and at
    most `share` of the wave's thickness there."""
    line = wave.line(f, k0, k1)
    thick = [length(sub(wave.outer[i], wave.inner[i])) for i in range(k0, k1 + 1)]
    pts = resample_even(line, n)
    out = []
    for i in range(n + 1):
        # the thickness at the matching place along the line
        j = min(len(thick) - 1, int(round(i / n * (len(thick) - 1))))
        out.append(min(w * math.sin(math.pi * i / n) ** 0.8, share * thick[j]))
    return ribbon_pts(pts, out)


def check_inside(name, layers):
    """Warns of ink outside the circle the motif stands in."""
    worst = 0.0
    for _, shapes in layers:
        for cmds in shapes:
            for op, ps in cmds:
                for p in ps:
                    worst = max(worst, length(sub(p, O)))
    if worst > RC + 1.0:
        print("warning: %s reaches %.1f from the centre (circle %.1f)" % (name, worst, RC))


# ---------------------------------------------------------------- the motifs

def puff(circles, about, n=96):
    """The outline of overlapping circles that all hold the point `about`: along each ray from
    it the farthest circle wins; a corner where the winner changes."""
    pts, owner = [], []
    for i in range(n):
        a = 2 * math.pi * i / n
        d = (math.cos(a), -math.sin(a))
        best, who = 0.0, -1
        for j, (c, r) in enumerate(circles):
            # the ray about + t d leaves circle j at t = b + sqrt(b^2 - |w|^2 + r^2)
            w = sub(about, c)
            b = -(w[0] * d[0] + w[1] * d[1])
            t = b + math.sqrt(b * b - (w[0] ** 2 + w[1] ** 2) + r * r)
            if t > best:
                best, who = t, j
        pts.append(add(about, mul(d, best)))
        owner.append(who)
    o = Outline()
    o.pts = pts
    o.corners = {i for i in range(n) if owner[i] != owner[i - 1]}
    # keep only every other point along an arc: fewer nodes, the same circle
    keep = [i for i in range(n) if i in o.corners or (i - 1) % n in o.corners or i % 3 == 0]
    o2 = Outline()
    o2.pts = [pts[i] for i in keep]
    o2.corners = {k for k, i in enumerate(keep) if i in o.corners}
    return o2


def foam_dots():
    """A puff of foam: three bubbles run together, a fourth just risen off it."""
    body = puff([((42.0, 72.0), 23.0), ((69.0, 62.0), 17.0), ((53.0, 43.0), 15.0)], (54.0, 56.0))
    return ("Foam: a puff of three bubbles run together and one just risen off it",
            [(TEAL, [smooth_cmds(body), circle((25.0, 35.0), 8.0)])])


def spray():
    """Three drops flung up and out from one point, their tails towards it."""
    foot = (50.0, 96.0)
    shapes = []
    for ang, r0, r1, w in ((90, 4.0, 91.0, 28.0), (130, 4.0, 66.0, 21.0), (50, 4.0, 66.0, 21.0)):
        shapes.append(smooth_cmds(drop(polar(foot, r0, ang), polar(foot, r1, ang), w)))
    return ("Spray: three drops flung up and out from the crest, tails towards the water",
            [(TEAL, shapes)])


def ripple():
    """Three tapered wavelets stacked in a round group."""
    shapes = {NAVY: [], TEAL: []}
    rows = [(82.0, 20.0, 80.0, 12.0, NAVY), (58.0, 6.0, 94.0, 13.0, TEAL), (34.0, 14.0, 86.0, 12.0, NAVY)]
    for y, x0, x1, w, col in rows:
        amp = 5.5

        def center(u, y=y, x0=x0, x1=x1):
            return (x0 + (x1 - x0) * u, y - amp * math.sin(2 * math.pi * u))

        def width(u, w=w):
            return w * math.sin(math.pi * u) ** 0.8

        shapes[col].append(smooth_cmds(ribbon(center, width, n=14)))
    return ("Ripples: three tapered wavelets stacked on the water",
            [(NAVY, shapes[NAVY]), (TEAL, shapes[TEAL])])


def scroll():
    """A Vitruvian scroll unit: a band that sweeps in along the trough at the bottom, up round
    the circle and over, and rolls forward into a spiral."""
    w0, w1 = 14.0, 7.0
    r_out = RC - w0 / 2
    a_start, turn, t0, k = -55.0, 610.0, 200.0, 0.2
    n = 64
    pts = []
    for i in range(n + 1):
        t = turn * i / n                                      # sampled evenly by angle
        g = 40.0 * math.log(1 + math.exp((t - t0) / 40.0))   # a soft start to the spiralling
        r = r_out * math.exp(-k * math.radians(g))
        pts.append(polar(O, r, a_start - t))
    ws = []
    for i in range(n + 1):
        u = i / n
        rise = math.sin(math.pi / 2 * min(1.0, u / 0.1)) ** 0.8   # the tail swells from a point
        ws.append(rise * (w0 - (w0 - w1) * max(0.0, (u - 0.25) / 0.75)))
    return ("Scroll wave: a Vitruvian scroll unit, a band sweeping up from the trough into a spiral",
            [(NAVY, [smooth_cmds(ribbon_pts(pts, ws, end="round"))])])


def crest():
    """A small breaking wave drawn bold for its size: a thick lip rolling over a wide eye, the
    teal body under a navy back, no foam lines."""
    w = Wave(foot_l=-140.0, foot_r=-38.0, back_dir=(0.35, -1.0), c=(58.0, 45.0), r0=33.0, a0=170.0,
             a1=-110.0, k=0.2, lip=lambda u: lip_curve(u, 0.52),
             face=((-2.0, 20.0), (-16.0, -8.0)), n_spiral=32)
    n = len(w.outer) - 1
    return ("Crest: a small breaking wave, its thick lip rolling over the hollow",
            [(NAVY, [smooth_cmds(w.outline())]),
             (TEAL, [smooth_cmds(band(w, 0.45, 0.84, n - 8))])])


def curl():
    """A breaking wave, its crest rolling forward into a spiral curl over the hollow; a teal
    body and one foam stripe follow its flow into the curl."""
    w = Wave(foot_l=-138.0, foot_r=-42.0, back_dir=(0.2, -1.0), c=(56.0, 43.0), r0=34.0, a0=165.0,
             a1=-150.0, k=0.22, lip=lambda u: lip_curve(u, 0.44),
             face=((-4.0, 22.0), (-18.0, -8.0)))
    n = len(w.outer) - 1
    return ("Curling wave: a breaking crest rolling forward into a spiral over its hollow",
            [(NAVY, [smooth_cmds(w.outline())]),
             (TEAL, [smooth_cmds(band(w, 0.4, 0.86, n - 6))]),
             (FOAM, [smooth_cmds(stripe(w, 0.3, 4, n - 10, 3.8, share=0.25))])])


def breaker():
    """The feature: a large breaking wave, foam claws along its crest, navy, teal and foam
    bands flowing from the trough into the curl, foam drops falling in front."""
    w = Wave(foot_l=-142.0, foot_r=-40.0, back_dir=(0.15, -1.0), c=(55.0, 45.0), r0=32.0, a0=165.0,
             a1=-145.0, k=0.24, lip=lambda u: lip_curve(u, 0.47),
             face=((-3.0, 22.0), (-18.0, -8.0)), n_spiral=40)
    for i, reach in ((7, 11.0), (11, 10.5), (15, 9.5), (19, 8.0)):
        w.add_claw(i, 2, reach, bend=1.1)
    n = len(w.outer) - 1
    drops = [circle((84.0, 57.0), 3.0), circle((88.0, 66.0), 2.3), circle((81.0, 68.0), 1.9)]
    return ("Great breaker: a large curling wave with claws of foam along its crest",
            [(NAVY, [smooth_cmds(w.outline())]),
             (TEAL, [smooth_cmds(band(w, 0.42, 0.88, n - 6))] + drops),
             (FOAM, [smooth_cmds(stripe(w, 0.28, 3, n - 12, 3.4, share=0.25)),
                     smooth_cmds(stripe(w, 0.62, 2, n - 18, 3.0))])])


MOTIFS = [
    # name, builder, min, max, anchor (None: the box centre)
    ("foam-dots", foam_dots, 3, 6, [0.5, 0.96]),
    ("spray", spray, 6, 10, [0.5, 0.96]),
    ("ripple", ripple, 10, 15, [0.5, 0.96]),
    ("scroll", scroll, 15, 21, [0.5, 0.96]),
    ("crest", crest, 21, 28, [0.5, 0.96]),
    ("curl", curl, 28, 36, [0.5, 0.96]),
    ("breaker", breaker, 36, 48, [0.5, 0.96]),
]


def main():
    def drawn():
        for name, build, lo, hi, anchor in MOTIFS:
            comment, layers = build()
            check_inside(name, layers)
            yield name, svg(comment, layers), lo, hi, anchor

    publish("", STYLE, "Breaking waves, scroll waves, ripples, spray and foam in navy and teal",
            "#1b2d5b", "#8fc9d3", "#f6f0e1", drawn())


if __name__ == "__main__":
    main()
