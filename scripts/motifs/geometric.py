#!/usr/bin/env python3
"""Generate the built-in "geometric" motif style: flat, precise ornament made with compass
and straightedge: a dot, a square, a rhombus, a double chevron, a triangle cluster, a
ring target, an interlaced hexagram and an interlaced eight-point (Islamic) star.

Run from the repository root:  python3 scripts/motifs/geometric.py
Writes motifs/geometric/*.svg and motifs/styles/geometric.json.  Python 3 standard library only.

The hand: straight lines and true circles only; flat fields of deep blue, terracotta and
gold (black for the centre eyes), set apart by even gaps of the page colour, like cut tiles;
strapwork bands of one width that pass over and under each other.  Every field is a closed
filled path (no strokes).  Small motifs have wider gaps and fewer parts (optical sizing).
"""
import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import ROOT, pt, poly_d, svg_doc, publish  # noqa: E402
from motiflib.common import area as signed_area  # noqa: E402

STYLE = "geometric"

BLUE = "#1f3f73"
TERRA = "#c0553a"
GOLD = "#dca236"
BLACK = "#161616"
C = (50.0, 50.0)


# ---------------------------------------------------------------------------------------
# Paths, plane geometry
# ---------------------------------------------------------------------------------------


def circle_d(cx, cy, r, ccw=False):
    """A circle as four cubic quarter arcs; ccw reverses the winding (for holes)."""
    k = 0.5522847498 * r
    if not ccw:
        return ("M%s C%s %s %s C%s %s %s C%s %s %s C%s %s %sZ" % (
            pt((cx + r, cy)), pt((cx + r, cy + k)), pt((cx + k, cy + r)), pt((cx, cy + r)),
            pt((cx - k, cy + r)), pt((cx - r, cy + k)), pt((cx - r, cy)),
            pt((cx - r, cy - k)), pt((cx - k, cy - r)), pt((cx, cy - r)),
            pt((cx + k, cy - r)), pt((cx + r, cy - k)), pt((cx + r, cy))))
    return ("M%s C%s %s %s C%s %s %s C%s %s %s C%s %s %sZ" % (
        pt((cx + r, cy)), pt((cx + r, cy - k)), pt((cx + k, cy - r)), pt((cx, cy - r)),
        pt((cx - k, cy - r)), pt((cx - r, cy - k)), pt((cx - r, cy)),
        pt((cx - r, cy + k)), pt((cx - k, cy + r)), pt((cx, cy + r)),
        pt((cx + k, cy + r)), pt((cx + r, cy + k)), pt((cx + r, cy))))


def ring_d(cx, cy, r_out, r_in):
    return circle_d(cx, cy, r_out) + " " + circle_d(cx, cy, r_in, ccw=True)


def polar(r, deg, c=C):
    """Point at distance r from c, deg clockwise from straight up (y down)."""
    a = math.radians(deg)
    return (c[0] + r * math.sin(a), c[1] - r * math.cos(a))


def regular(n, r, rot=0.0, c=C):
    return [polar(r, rot + 360.0 * k / n, c) for k in range(n)]


def reverse(pts):
    return list(reversed(pts))


def cw(pts):
    """The polygon wound clockwise on screen (y down): positive signed area."""
    return pts if signed_area(pts) > 0 else reverse(pts)


def line_x(p, u, q, v):
    """Intersection of the lines p + s u and q + t v."""
    den = u[0] * v[1] - u[1] * v[0]
    s = ((q[0] - p[0]) * v[1] - (q[1] - p[1]) * v[0]) / den
    return (p[0] + u[0] * s, p[1] + u[1] * s)


def unit(v):
    n = math.hypot(v[0], v[1])
    return (v[0] / n, v[1] / n)


def edge_line(a, b, d):
    """The line through edge a->b of a clockwise polygon, moved outward by d."""
    u = unit((b[0] - a[0], b[1] - a[1]))
    n = (u[1], -u[0])  # outward for clockwise winding on screen
    return ((a[0] + n[0] * d, a[1] + n[1] * d), u)


def offset_polygon(pts, d):
    """Grow (d > 0) or shrink (d < 0) a simple polygon by d, mitred corners."""
    pts = cw(pts)
    n = len(pts)
    lines = [edge_line(pts[i], pts[(i + 1) % n], d) for i in range(n)]
    return [line_x(*lines[i - 1], *lines[i]) for i in range(n)]


def seg_x(a, b, c, d):
    """Parameter along a->b and the point where segments a-b and c-d cross, or None."""
    r = (b[0] - a[0], b[1] - a[1])
    s = (d[0] - c[0], d[1] - c[1])
    den = r[0] * s[1] - r[1] * s[0]
    if abs(den) < 1e-12:
        return None
    t = ((c[0] - a[0]) * s[1] - (c[1] - a[1]) * s[0]) / den
    w = ((c[0] - a[0]) * r[1] - (c[1] - a[1]) * r[0]) / den
    if 1e-9 < t < 1 - 1e-9 and 1e-9 < w < 1 - 1e-9:
        return t, (a[0] + r[0] * t, a[1] + r[1] * t)
    return None


# ---------------------------------------------------------------------------------------
# Interlace: two closed polygons as bands of width w that cross over, under, over, ...
# ---------------------------------------------------------------------------------------


def interlace(polys, w, gap):
    """Band pieces for polygons whose every edge crosses the others' edges twice; along
    each edge the first crossing goes over, the second under.  Returns (pieces, crossings)."""
    polys = [cw(p) for p in polys]
    pieces = []
    crossings = []
    for pi, poly in enumerate(polys):
        n = len(poly)
        others = [(q, j) for qi, q in enumerate(polys) if qi != pi for j in range(len(q))]
        cuts = []  # per edge: (line before the under-crossing, line after it)
        for i in range(n):
            a, b = poly[i], poly[(i + 1) % n]
            xs = []
            for q, j in others:
                hit = seg_x(a, b, q[j], q[(j + 1) % len(q)])
                if hit:
                    xs.append((hit[0], hit[1], q[j], q[(j + 1) % len(q)]))
            xs.sort()
            crossings.extend(x[1] for x in xs)
            _, x, c, d = xs[-1]  # the second crossing: this band goes under
            v = unit((d[0] - c[0], d[1] - c[1]))
            nrm = (v[1], -v[0])
            u = unit((b[0] - a[0], b[1] - a[1]))
            side = 1.0 if (u[0] * nrm[0] + u[1] * nrm[1]) > 0 else -1.0
            k = w / 2 + gap
            before = ((x[0] - side * nrm[0] * k, x[1] - side * nrm[1] * k), v)
            after = ((x[0] + side * nrm[0] * k, x[1] + side * nrm[1] * k), v)
            cuts.append((before, after))
        outer = [edge_line(poly[i], poly[(i + 1) % n], w / 2) for i in range(n)]
        inner = [edge_line(poly[i], poly[(i + 1) % n], -w / 2) for i in range(n)]
        for k in range(n):
            e0, e1 = k - 1, k  # the edges into and out of corner k
            pieces.append([
                line_x(*outer[e0], *cuts[e0][1]),
                line_x(*outer[e0], *outer[e1]),
                line_x(*outer[e1], *cuts[e1][0]),
                line_x(*inner[e1], *cuts[e1][0]),
                line_x(*inner[e0], *inner[e1]),
                line_x(*inner[e0], *cuts[e0][1]),
            ])
    return pieces, crossings


def centre_field(polys, w, gap):
    """The field where all the polygons overlap (bounded by their crossings), inset from
    the bands by gap."""
    _, xs = interlace(polys, w, gap)
    uniq = []
    for p in xs:
        if all(math.hypot(p[0] - q[0], p[1] - q[1]) > 1e-6 for q in uniq):
            uniq.append(p)
    cx = sum(p[0] for p in uniq) / len(uniq)
    cy = sum(p[1] for p in uniq) / len(uniq)
    uniq.sort(key=lambda p: math.atan2(p[1] - cy, p[0] - cx))
    return offset_polygon(uniq, -(w / 2 + gap))


# ---------------------------------------------------------------------------------------
# SVG document
# ---------------------------------------------------------------------------------------


class Doc:
    def __init__(self, comment):
        self.comment = comment
        self.body = []

    def path(self, d, fill, evenodd=False):
        if isinstance(d, (list, tuple)):
            d = " ".join(d)
        self.body.append('<path d="%s" fill="%s"%s/>' %
                         (d, fill, ' fill-rule="evenodd"' if evenodd else ""))

    def text(self):
        return svg_doc(self.comment, self.body)


# ---------------------------------------------------------------------------------------
# The motifs
# ---------------------------------------------------------------------------------------


def dot():
    doc = Doc("dot: a solid disc with a gold eye, the smallest filler")
    doc.path(circle_d(50, 50, 44), TERRA)
    doc.path(circle_d(50, 50, 15), GOLD)
    return doc, None


def square():
    doc = Doc("square: a square with a square core, a small filler")
    half = 31.7  # corners 44.8 from the centre
    outer = [(50 - half, 50 - half), (50 + half, 50 - half), (50 + half, 50 + half),
             (50 - half, 50 + half)]
    gap = 7.0
    core = offset_polygon(outer, -half * 0.48)
    hole = offset_polygon(core, gap)
    doc.path([poly_d(outer), poly_d(reverse(hole))], GOLD)
    doc.path(poly_d(core), BLUE)
    return doc, None


def diamond():
    doc = Doc("diamond: a tall rhombus with a rhombus core, its long axis across the curve")
    top, bot = 4.0, 96.0
    hw = 31.0
    outer = [(50, top), (50 + hw, 50), (50, bot), (50 - hw, 50)]
    gap = 5.5
    core = offset_polygon(outer, -15.0)
    hole = offset_polygon(core, gap)
    doc.path([poly_d(outer), poly_d(reverse(hole))], BLUE)
    doc.path(poly_d(core), GOLD)
    return doc, None


def chevron_poly(apex_y, arm, thick, slope_deg):
    """An upward chevron band: apex at (50, apex_y), arms `arm` long at slope_deg below the
    horizontal, `thick` measured perpendicular to the arms, ends cut vertically."""
    s = math.radians(slope_deg)
    dx, dy = math.cos(s), math.sin(s)
    ox = arm * dx
    p_apex = (50, apex_y)
    left_end = (50 - ox, apex_y + arm * dy)
    right_end = (50 + ox, apex_y + arm * dy)
    drop = thick / math.cos(s)  # vertical thickness of the band
    return [p_apex, right_end, (right_end[0], right_end[1] + drop), (50, apex_y + drop),
            (left_end[0], left_end[1] + drop), left_end]


def chevron():
    doc = Doc("chevron: two stacked chevrons pointing away from the curve")
    slope = 40.0
    thick = 14.0
    arm = 46.0 / math.cos(math.radians(slope))
    drop = thick / math.cos(math.radians(slope))
    rise = arm * math.sin(math.radians(slope))
    gap = 6.0
    top = 4.0
    step = drop + gap / math.cos(math.radians(slope))
    first = chevron_poly(top, arm, thick, slope)
    second = chevron_poly(top + step, arm, thick, slope)
    doc.path(poly_d(first), TERRA)
    doc.path(poly_d(second), BLUE)
    base = top + step + rise + drop
    return doc, (0.5, round(base / 100, 2))


def triangles():
    doc = Doc("triangles: a triangle cut into four, the middle one turned over, on a level base")
    gap = 5.0
    w = 92.0
    h = w * math.sqrt(3) / 2
    bot = 90.0
    top = bot - h
    A, B, Cc = (50, top), (50 + w / 2, bot), (50 - w / 2, bot)

    def mid(p, q):
        return ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)

    ab, bc, ca = mid(A, B), mid(B, Cc), mid(Cc, A)
    t_top = offset_polygon([A, ab, ca], -gap / 2)
    t_right = offset_polygon([ab, B, bc], -gap / 2)
    t_left = offset_polygon([ca, bc, Cc], -gap / 2)
    centre = offset_polygon([ab, bc, ca], -gap / 2)
    doc.path(poly_d(t_top), GOLD)
    doc.path([poly_d(t_left), poly_d(t_right)], BLUE)
    doc.path(poly_d(centre), TERRA)
    base = max(p[1] for p in t_left)
    return doc, (0.5, round(base / 100, 2))


def target():
    doc = Doc("target: concentric rings of equal width about a black eye")
    w, gap = 7.5, 3.5
    r = 46.0
    fills = [BLUE, TERRA, GOLD]
    for col in fills:
        doc.path(ring_d(50, 50, r, r - w), col)
        r -= w + gap
    doc.path(circle_d(50, 50, r), BLACK)
    return doc, None


def hexagram():
    w, gap = 6.5, 2.8
    R = 46.0 - w  # a 60-degree corner's mitre reaches w beyond the centreline corner
    up = regular(3, R, 0)
    down = regular(3, R, 60)
    doc = Doc("hexagram: two interlaced triangles round a hexagon with a six-petal rosette")
    pieces, _ = interlace([up, down], w, gap)
    centre = centre_field([up, down], w, gap)
    # the rosette's petals point into the hexagon's corners, a gap short of them
    corner = math.hypot(centre[0][0] - 50, centre[0][1] - 50)
    rosette = rosette_d((corner - 1.3 * gap) / math.sqrt(3), 30)
    doc.path([poly_d(centre), rosette], BLUE, evenodd=True)
    doc.path(rosette, GOLD)
    n = len(pieces) // 2
    doc.path([poly_d(p) for p in pieces[:n]], TERRA)
    doc.path([poly_d(p) for p in pieces[n:]], GOLD)
    return doc, None


def arc_d(c, r, a0, a1):
    """Circular arc about c from angle a0 to a1 (radians, y down) as cubics, no move."""
    n = max(1, int(math.ceil(abs(a1 - a0) / (math.pi / 2) - 1e-9)))
    da = (a1 - a0) / n
    k = 4.0 / 3.0 * math.tan(da / 4)
    out = []
    for i in range(n):
        a, b = a0 + i * da, a0 + (i + 1) * da
        p1 = (c[0] + r * (math.cos(a) - k * math.sin(a)),
              c[1] + r * (math.sin(a) + k * math.cos(a)))
        p2 = (c[0] + r * (math.cos(b) + k * math.sin(b)),
              c[1] + r * (math.sin(b) - k * math.cos(b)))
        out.append("C" + pt(p1) + " " + pt(p2) + " " + pt((c[0] + r * math.cos(b),
                                                          c[1] + r * math.sin(b))))
    return " ".join(out)


def rosette_d(r, rot_deg=0.0):
    """The compass 'daisy': six circles of radius r centred on a circle of radius r about
    the centre; each petal is the lens two neighbouring circles share, from the centre to a
    tip r*sqrt(3) out."""
    out = []
    for k in range(6):
        mid = math.radians(60 * k - 90 + rot_deg)  # the petal's axis
        c1 = (50 + r * math.cos(mid - math.pi / 6), 50 + r * math.sin(mid - math.pi / 6))
        c2 = (50 + r * math.cos(mid + math.pi / 6), 50 + r * math.sin(mid + math.pi / 6))
        # the lens is bounded by the 120-degree arc of each circle inside the other: on c1
        # from the centre (at angle mid + 150 deg) to the tip (mid + 30 deg), back on c2
        # from the tip (mid - 30 deg) to the centre (mid - 150 deg)
        a1 = mid + 5 * math.pi / 6
        a2 = mid - math.pi / 6
        out.append("M50 50 " + arc_d(c1, r, a1, a1 - 2 * math.pi / 3) + " " +
                   arc_d(c2, r, a2, a2 - 2 * math.pi / 3) + "Z")
    return " ".join(out)


def star8():
    w, gap = 6.0, 2.6
    R = 46.0 - w / 2 * math.sqrt(2)
    a = regular(4, R, 0)
    b = regular(4, R, 45)
    doc = Doc("star8: an eight-point star of two interlaced squares, a small star at its heart")
    pieces, _ = interlace([a, b], w, gap)
    centre = centre_field([a, b], w, gap)
    # the heart: a solid eight-point star of the same construction, a gap inside the
    # octagon, round a black octagon eye
    inr = min(math.hypot(*((p[0] + q[0]) / 2 - 50, (p[1] + q[1]) / 2 - 50))
              for p, q in zip(centre, centre[1:] + centre[:1]))
    ro = inr - 1.4 * gap
    ri = ro * math.cos(math.radians(45)) / math.cos(math.radians(22.5))
    small = [polar(ro if k % 2 == 0 else ri, 22.5 * k) for k in range(16)]
    eye = regular(8, ri * 0.5, 22.5)
    doc.path([poly_d(centre), poly_d(reverse(offset_polygon(small, gap)))], BLUE)
    doc.path([poly_d(small), poly_d(reverse(offset_polygon(eye, gap)))], TERRA)
    doc.path(poly_d(eye), BLACK)
    doc.path([poly_d(p) for p in pieces], GOLD)
    return doc, None


MOTIFS = [
    ("dot", dot, 3, 7),
    ("square", square, 7, 10),
    ("diamond", diamond, 10, 13),
    ("chevron", chevron, 13, 17),
    ("triangles", triangles, 17, 22),
    ("target", target, 22, 28),
    ("hexagram", hexagram, 28, 36),
    ("star8", star8, 36, 48),
]


def main():
    def drawn():
        for name, build, lo, hi in MOTIFS:
            doc, anchor = build()
            yield name, doc.text(), lo, hi, anchor

    publish(ROOT, STYLE, "Compass-and-straightedge stars, rings, rhombi and chevrons in blue, "
                         "terracotta and gold",
            BLUE, GOLD, "#f7f2e7", drawn())


if __name__ == "__main__":
    main()
