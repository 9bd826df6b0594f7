#!/usr/bin/env python3
"""Generate the built-in "shapes3d" motif style: shaded solids after the thesis's "3D shape
texture elements" (Anderson 2007, fig. 7.1 C): a bead, a square pyramid, a cone, a
cylinder, an octahedron, an isometric cube, a sphere and a torus.

Run from the repository root:  python3 scripts/motifs/shapes3d.py
Writes motifs/shapes3d/*.svg and motifs/styles/shapes3d.json.  Python 3 standard library only.

The hand: every solid is lit from the top left (one light vector for the flat faces, the
same direction in every gradient), painted in one of three colours (teal, coral, gold) with
tones mixed from that colour towards white and towards a slate ink, and carries an ink
outline built as a filled shape (the silhouette grown by half the line weight, the faces
shrunk by half), so outer edges and the edges between faces have one weight.  Curved solids
have a small white glint; every resting solid sits on a soft contact shadow.  Small motifs
have heavier lines and fewer details (optical sizing).
"""
import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import ROOT, num, pt, poly_d, svg_doc, publish  # noqa: E402
from motiflib.common import area as signed_area  # noqa: E402

STYLE = "shapes3d"

INK = "#22303c"
WHITE = "#ffffff"
PALETTE = {"teal": "#2a9d8f", "coral": "#e76f51", "gold": "#e9b949"}
# Direction towards the light (x right, y up, z towards the viewer): top left, a little in front.
LIGHT = (-0.45, 0.85, 0.30)


# ---------------------------------------------------------------------------------------
# Colours, paths
# ---------------------------------------------------------------------------------------


def hex2rgb(c):
    return tuple(int(c[i:i + 2], 16) for i in (1, 3, 5))


def rgb2hex(c):
    return "#%02x%02x%02x" % tuple(max(0, min(255, int(round(v)))) for v in c)


def mix(a, b, t):
    a, b = hex2rgb(a), hex2rgb(b)
    return rgb2hex(tuple(a[i] + (b[i] - a[i]) * t for i in range(3)))


def ramp(colour):
    """Five tones of one colour: deep, shade, base, light, high."""
    return {
        "deep": mix(colour, INK, 0.62),
        "shade": mix(colour, INK, 0.32),
        "base": colour,
        "light": mix(colour, WHITE, 0.38),
        "high": mix(colour, WHITE, 0.72),
    }


def tone(colour, i):
    """The colour at light intensity i in [0, 1] along its ramp."""
    r = ramp(colour)
    keys = [(0.0, r["deep"]), (0.35, r["shade"]), (0.6, r["base"]), (0.85, r["light"]),
            (1.0, r["high"])]
    i = max(0.0, min(1.0, i))
    for (t0, c0), (t1, c1) in zip(keys, keys[1:]):
        if i <= t1:
            return mix(c0, c1, (i - t0) / (t1 - t0))
    return keys[-1][1]


def smooth_d(pts):
    """Closed Catmull-Rom spline through pts as cubic Beziers."""
    n = len(pts)
    out = ["M" + pt(pts[0])]
    for i in range(n):
        p0, p1, p2, p3 = pts[i - 1], pts[i], pts[(i + 1) % n], pts[(i + 2) % n]
        c1 = (p1[0] + (p2[0] - p0[0]) / 6, p1[1] + (p2[1] - p0[1]) / 6)
        c2 = (p2[0] - (p3[0] - p1[0]) / 6, p2[1] - (p3[1] - p1[1]) / 6)
        out.append("C" + pt(c1) + " " + pt(c2) + " " + pt(p2))
    return " ".join(out) + "Z"


def arc_d(cx, cy, rx, ry, t0, t1, move=True):
    """Elliptical arc (x = cx + rx cos t, y = cy + ry sin t, y down) as cubics."""
    n = max(1, int(math.ceil(abs(t1 - t0) / (math.pi / 2) - 1e-9)))
    dt = (t1 - t0) / n
    k = 4.0 / 3.0 * math.tan(dt / 4)
    out = []
    if move:
        out.append("M" + pt((cx + rx * math.cos(t0), cy + ry * math.sin(t0))))
    for i in range(n):
        a, b = t0 + i * dt, t0 + (i + 1) * dt
        p1 = (cx + rx * (math.cos(a) - k * math.sin(a)), cy + ry * (math.sin(a) + k * math.cos(a)))
        p2 = (cx + rx * (math.cos(b) + k * math.sin(b)), cy + ry * (math.sin(b) - k * math.cos(b)))
        p3 = (cx + rx * math.cos(b), cy + ry * math.sin(b))
        out.append("C" + pt(p1) + " " + pt(p2) + " " + pt(p3))
    return " ".join(out)


def ellipse_d(cx, cy, rx, ry):
    return arc_d(cx, cy, rx, ry, 0, 2 * math.pi) + "Z"


def circle_d(cx, cy, r):
    return ellipse_d(cx, cy, r, r)


def offset_polygon(pts, d):
    """Grow (d > 0) or shrink (d < 0) a simple polygon by d, mitred corners."""
    s = 1.0 if signed_area(pts) > 0 else -1.0  # y down: positive area = clockwise on screen
    n = len(pts)
    lines = []
    for i in range(n):
        a, b = pts[i], pts[(i + 1) % n]
        dx, dy = b[0] - a[0], b[1] - a[1]
        ln = math.hypot(dx, dy)
        nx, ny = s * dy / ln, -s * dx / ln  # outward normal
        lines.append(((a[0] + nx * d, a[1] + ny * d), (dx, dy)))
    out = []
    for i in range(n):
        (p, u), (q, v) = lines[i - 1], lines[i]
        den = u[0] * v[1] - u[1] * v[0]
        if abs(den) < 1e-12:
            out.append(q)
            continue
        t = ((q[0] - p[0]) * v[1] - (q[1] - p[1]) * v[0]) / den
        out.append((p[0] + u[0] * t, p[1] + u[1] * t))
    return out


# ---------------------------------------------------------------------------------------
# Projection and light for the flat-faced solids
# ---------------------------------------------------------------------------------------


def normalise(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def yaw(p, deg):
    a = math.radians(deg)
    x, y, z = p
    return (x * math.cos(a) + z * math.sin(a), y, -x * math.sin(a) + z * math.cos(a))


def view(elev_deg):
    e = math.radians(elev_deg)
    to_eye = (0.0, math.sin(e), math.cos(e))
    up = (0.0, math.cos(e), -math.sin(e))

    def project(p):
        return (p[0], -(p[0] * up[0] + p[1] * up[1] + p[2] * up[2]))

    return project, to_eye


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def lambert(normal, ambient=0.22):
    return ambient + (1 - ambient) * max(0.0, dot(normalise(normal), normalise(LIGHT)))


class Fit:
    """Maps projected unit coordinates into the box: centred on x = 50, the silhouette's
    top at `top` and its lowest point at `base`."""

    def __init__(self, pts, top, base, width):
        ys = [p[1] for p in pts]
        xs = [p[0] for p in pts]
        self.s = min((base - top) / (max(ys) - min(ys)), width / (max(xs) - min(xs)))
        self.x0 = (max(xs) + min(xs)) / 2
        self.y0 = max(ys)
        self.base = base

    def __call__(self, p):
        return (50 + (p[0] - self.x0) * self.s, self.base + (p[1] - self.y0) * self.s)


# ---------------------------------------------------------------------------------------
# SVG document
# ---------------------------------------------------------------------------------------


class Doc:
    def __init__(self, comment):
        self.comment = comment
        self.defs = []
        self.body = []
        self.n = 0

    def gid(self):
        self.n += 1
        return "g%d" % self.n

    @staticmethod
    def stops(stops):
        out = []
        for s in stops:
            off, col = s[0], s[1]
            op = "" if len(s) < 3 else ' stop-opacity="%s"' % num(s[2])
            out.append('<stop offset="%s" stop-color="%s"%s/>' % (num(off), col, op))
        return "".join(out)

    def linear(self, p1, p2, stops):
        i = self.gid()
        self.defs.append(
            '<linearGradient id="%s" gradientUnits="userSpaceOnUse" x1="%s" y1="%s" x2="%s" '
            'y2="%s">%s</linearGradient>' % (i, num(p1[0]), num(p1[1]), num(p2[0]), num(p2[1]),
                                              self.stops(stops)))
        return "url(#%s)" % i

    def radial(self, c, r, focal, stops, sy=1.0):
        """Radial gradient about c, radius r, focal point `focal`; sy squashes it vertically
        about c (for ellipses)."""
        i = self.gid()
        tr = ""
        if abs(sy - 1.0) > 1e-9:
            tr = ' gradientTransform="matrix(1 0 0 %s 0 %s)"' % (num(sy), num(c[1] * (1 - sy)))
            focal = (focal[0], c[1] + (focal[1] - c[1]) / sy)
        self.defs.append(
            '<radialGradient id="%s" gradientUnits="userSpaceOnUse" cx="%s" cy="%s" r="%s" '
            'fx="%s" fy="%s"%s>%s</radialGradient>' % (i, num(c[0]), num(c[1]), num(r),
                                                      num(focal[0]), num(focal[1]), tr,
                                                      self.stops(stops)))
        return "url(#%s)" % i

    def path(self, d, fill, opacity=None, evenodd=False):
        a = '<path d="%s" fill="%s"' % (d, fill)
        if opacity is not None:
            a += ' fill-opacity="%s"' % num(opacity)
        if evenodd:
            a += ' fill-rule="evenodd"'
        self.body.append(a + "/>")

    def text(self):
        defs = ["<defs>"] + self.defs + ["</defs>"] if self.defs else []
        return svg_doc(self.comment, defs + self.body)


def shadow(doc, cx, cy, rx, ry, strength=0.32):
    """Soft contact shadow: an ellipse fading from ink to nothing."""
    fill = doc.radial((cx, cy), rx, (cx, cy),
                      [(0, INK, strength), (0.55, INK, strength * 0.55), (1, INK, 0)],
                      sy=ry / rx)
    doc.path(ellipse_d(cx, cy, rx, ry), fill)


def glint(doc, cx, cy, rx, ry, angle_deg, opacity=0.9):
    """A small white highlight: an ellipse turned by angle_deg."""
    a = math.radians(angle_deg)
    pts = []
    for k in range(12):
        t = 2 * math.pi * k / 12
        x, y = rx * math.cos(t), ry * math.sin(t)
        pts.append((cx + x * math.cos(a) - y * math.sin(a), cy + x * math.sin(a) + y * math.cos(a)))
    doc.path(smooth_d(pts), WHITE, opacity)


# ---------------------------------------------------------------------------------------
# The solids
# ---------------------------------------------------------------------------------------


def ball(doc, cx, cy, r, line, colour, detail=True):
    """A lit ball of outer radius r (ink included)."""
    rp = ramp(colour)
    doc.path(circle_d(cx, cy, r), INK)
    rf = r - line
    if detail:
        stops = [(0, rp["high"]), (0.18, rp["light"]), (0.55, rp["base"]), (0.85, rp["shade"]),
                 (1, rp["deep"])]
    else:
        stops = [(0, rp["light"]), (0.5, rp["base"]), (1, rp["shade"])]
    fill = doc.radial((cx - 0.18 * rf, cy - 0.2 * rf), 1.22 * rf,
                      (cx - 0.42 * rf, cy - 0.46 * rf), stops)
    doc.path(circle_d(cx, cy, rf), fill)
    return rf


def bead():
    doc = Doc("bead: a small bright ball, the style's filler")
    line = 9.0
    rf = ball(doc, 50, 50, 46, line, PALETTE["gold"], detail=False)
    glint(doc, 50 - 0.38 * rf, 50 - 0.4 * rf, 0.3 * rf, 0.19 * rf, -40, 0.95)
    return doc, None


def sphere():
    doc = Doc("sphere: a large ball with a highlight, resting on its shadow")
    line = 4.0
    r = 41.0
    cx, cy = 50.0, 4.0 + r
    base = cy + r - line / 2
    shadow(doc, cx, base - 1.0, 30, 6)
    rf = ball(doc, cx, cy, r, line, PALETTE["teal"])
    glint(doc, cx - 0.4 * rf, cy - 0.44 * rf, 0.2 * rf, 0.12 * rf, -42)
    glint(doc, cx - 0.16 * rf, cy - 0.64 * rf, 0.05 * rf, 0.04 * rf, 0, 0.8)
    return doc, (0.5, round((cy + r) / 100, 2))


def polyhedron(doc, verts, faces, elev, top, base, line, colour, squeeze=(0.0, 1.0)):
    """Project the faces turned towards the eye, light each, draw ink and inset faces.
    squeeze = (lo, hi) maps the light's intensity into [lo, hi] of the colour's ramp (a
    small solid keeps its colour stronger)."""
    project, to_eye = view(elev)
    vis = []
    for face in faces:
        p = [verts[i] for i in face]
        e1 = tuple(b - a for a, b in zip(p[0], p[1]))
        e2 = tuple(b - a for a, b in zip(p[0], p[2]))
        n = cross(e1, e2)
        centre = tuple(sum(v[k] for v in verts) / len(verts) for k in range(3))
        fc = tuple(sum(q[k] for q in p) / len(p) for k in range(3))
        if dot(n, tuple(fc[k] - centre[k] for k in range(3))) < 0:
            n = tuple(-c for c in n)  # make the normal point out of the solid
        if dot(n, to_eye) <= 1e-9:
            continue  # turned away from the eye
        vis.append((face, n))
    allpts = [project(verts[i]) for face, _ in vis for i in face]
    fit = Fit(allpts, top + line / 2, base, 92 - line * 1.2)
    # silhouette: convex hull of the visible faces
    hull = convex_hull([fit(project(verts[i])) for face, _ in vis for i in face])
    ink = offset_polygon(hull, line / 2)
    doc.path(poly_d(ink), INK)
    for face, n in vis:
        poly = [fit(project(verts[i])) for i in face]
        inset = offset_polygon(poly, -line / 2)
        i0 = squeeze[0] + (squeeze[1] - squeeze[0]) * lambert(n)
        ys = [p[1] for p in inset]
        fill = doc.linear((50, min(ys)), (50, max(ys)),
                          [(0, tone(colour, i0 + 0.07)), (1, tone(colour, i0 - 0.07))])
        doc.path(poly_d(inset), fill)
    return max(p[1] for p in ink)  # the ink's lowest point: where the solid rests


def convex_hull(points):
    pts = sorted(set((round(p[0], 6), round(p[1], 6)) for p in points))
    if len(pts) <= 2:
        return pts

    def turn(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and turn(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and turn(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def cube():
    doc = Doc("cube: an isometric cube, its three faces lit from the top left")
    line = 4.5
    verts = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    verts = [yaw(v, 45) for v in verts]
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    base = 87.0
    shadow(doc, 50, base - 10, 40, 14, 0.3)
    foot = polyhedron(doc, verts, faces, math.degrees(math.atan(1 / math.sqrt(2))), 4.0, base,
                      line, PALETTE["coral"])
    return doc, (0.5, round(foot / 100, 2))


def pyramid():
    doc = Doc("pyramid: a square pyramid, corner forward, two faces lit from the left")
    line = 8.0
    h = 0.95
    verts = [yaw(v, 45) for v in [(-1, 0, -1), (1, 0, -1), (1, 0, 1), (-1, 0, 1)]]
    verts.append((0.0, 2 * h, 0.0))
    faces = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [0, 1, 2, 3]]
    base = 86.0
    shadow(doc, 50, base - 7, 44, 11, 0.3)
    foot = polyhedron(doc, verts, faces, 20, 8.0, base, line, PALETTE["coral"], (0.05, 0.75))
    return doc, (0.5, round(foot / 100, 2))


def octahedron():
    doc = Doc("octahedron: a crystal standing on its point, four faces lit from the top left")
    line = 5.0
    verts = [yaw(v, 0) for v in [(-1, 0, 0), (1, 0, 0), (0, 0, -1), (0, 0, 1)]]
    verts += [(0.0, 1.2, 0.0), (0.0, -1.2, 0.0)]
    faces = [[a, b, c] for c in (4, 5) for a, b in ((0, 2), (2, 1), (1, 3), (3, 0))]
    base = 92.0
    shadow(doc, 50, base - 2, 16, 4, 0.3)
    foot = polyhedron(doc, verts, faces, 14, 4.0, base, line, PALETTE["teal"])
    return doc, (0.5, round(foot / 100, 2))


def cylinder():
    doc = Doc("cylinder: an upright drum, lit from the left, with a shining top")
    line = 5.5
    d = line / 2
    col = PALETTE["gold"]
    rp = ramp(col)
    a, b = 29.0, 10.5
    yt = 4.0 + d + b
    base = 88.0
    yb = base - b
    shadow(doc, 50, yb + 1, a + 7, b + 5, 0.3)
    # ink silhouette
    A, B = a + d, b + d
    ink = (arc_d(50, yt, A, B, math.pi, 2 * math.pi) + " L" + pt((50 + A, yb)) + " " +
           arc_d(50, yb, A, B, 0, math.pi, move=False) + "Z")
    doc.path(ink, INK)
    # body: below the rim (the rim's lower arc grown by d), sides and bottom shrunk by d
    A1, B1 = a + d, b + d
    xs = a - d
    t0 = math.acos(xs / A1)
    body = (arc_d(50, yt, A1, B1, math.pi - t0, t0) + " L" + pt((50 + xs, yb)) + " " +
            arc_d(50, yb, a - d, b - d, 0, math.pi, move=False) + "Z")
    fill = doc.linear((50 - a, 0), (50 + a, 0),
                      [(0, rp["shade"]), (0.2, rp["light"]), (0.32, rp["high"]),
                       (0.5, rp["light"]), (0.78, rp["base"]), (1, rp["deep"])])
    doc.path(body, fill)
    top = doc.linear((50 - a, yt - b), (50 + a, yt + b), [(0, rp["high"]), (1, rp["light"])])
    doc.path(ellipse_d(50, yt, a - d, b - d), top)
    # a slim glint down the lit side of the drum
    gx, g0, g1, gw = 50 - 0.42 * a, yt + b + 4, yt + b + 22, 2.4
    doc.path(arc_d(gx, g0, gw, gw, math.pi, 2 * math.pi) + " L" + pt((gx + gw, g1)) + " " +
             arc_d(gx, g1, gw, gw * 1.6, 0, math.pi, move=False) + "Z", WHITE, 0.85)
    return doc, (0.5, round((base + d) / 100, 2))


def cone_outline(cx, apex_y, yb, a, b):
    """Apex, the two tangent points on the base ellipse, and their parameters."""
    h = apex_y - yb  # negative: the apex is above
    s = b / h  # sin t of the tangent points (y = yb + b sin t)
    t_right = math.asin(s)  # slightly above the centre line, right
    t_left = math.pi - t_right
    return t_right, t_left


def cone_d(cx, apex_y, yb, a, b):
    tr, tl = cone_outline(cx, apex_y, yb, a, b)
    return ("M" + pt((cx, apex_y)) + " L" + pt((cx + a * math.cos(tr), yb + b * math.sin(tr))) +
            " " + arc_d(cx, yb, a, b, tr, tl, move=False) + "Z")


def cone():
    doc = Doc("cone: an upright cone on its round base, lit from the left")
    line = 6.5
    d = line / 2
    col = PALETTE["teal"]
    rp = ramp(col)
    a, b = 33.0, 10.5
    base = 89.0
    yb = base - b
    apex_y = 6.0 + d
    half = math.atan(a / (yb - apex_y))
    shadow(doc, 50, yb + 1, a + 7, b + 5, 0.3)
    doc.path(cone_d(50, apex_y - d / math.sin(half), yb, a + d, b + d), INK)
    fill = doc.linear((50 - a, 0), (50 + a, 0),
                      [(0, rp["shade"]), (0.22, rp["light"]), (0.34, rp["high"]),
                       (0.52, rp["light"]), (0.8, rp["base"]), (1, rp["deep"])])
    doc.path(cone_d(50, apex_y + d / math.sin(half), yb, a - d, b - d), fill)
    # a slim glint along the lit side, narrowing towards the apex
    u = 0.4  # fraction of the base half-width left of the axis
    p_top = (50 - u * 0.28 * a * 0.9, apex_y + 0.28 * (yb - apex_y))
    p_bot = (50 - u * 0.62 * a * 0.9, apex_y + 0.62 * (yb - apex_y))
    w = 2.6
    doc.path("M" + pt(p_top) + " Q" + pt((p_bot[0] - w, (p_top[1] + p_bot[1]) / 2)) + " " +
             pt((p_bot[0] - w / 2, p_bot[1])) + " " + arc_d(p_bot[0], p_bot[1], w / 2, w / 2,
                                                            math.pi, 0, move=False)[0:] +
             " Q" + pt((p_bot[0] + w * 0.6, (p_top[1] + p_bot[1]) / 2)) + " " + pt(p_top) + "Z",
             WHITE, 0.85)
    return doc, (0.5, round((base + d) / 100, 2))


def ellipse_points(a, b, n):
    ts = [2 * math.pi * k / n for k in range(n)]
    return [(a * math.cos(t), b * math.sin(t)) for t in ts]


def tube(cx, cy, a, b, r, n=26):
    """The torus's projection: the points within r of the ellipse (a, b) about (cx, cy).
    Returns (outer boundary, hole boundary or None), as point lists."""
    dense = ellipse_points(a, b, 2000)
    outer = []
    for k in range(n):
        t = 2 * math.pi * k / n
        x, y = a * math.cos(t), b * math.sin(t)
        nx, ny = b * math.cos(t), a * math.sin(t)
        ln = math.hypot(nx, ny)
        outer.append((cx + x + r * nx / ln, cy + y + r * ny / ln))

    def dist(px, py):
        return min(math.hypot(px - q[0], py - q[1]) for q in dense)

    if dist(0, 0) <= r:
        return outer, None
    hole = []
    for k in range(n):
        phi = 2 * math.pi * k / n
        ux, uy = math.cos(phi), math.sin(phi)
        # distance to the rim along the ray
        s_rim = 1.0 / math.sqrt((ux / a) ** 2 + (uy / b) ** 2)
        lo, hi = 0.0, s_rim
        for _ in range(30):
            mid = (lo + hi) / 2
            if dist(mid * ux, mid * uy) > r:
                lo = mid
            else:
                hi = mid
        hole.append((cx + lo * ux, cy + lo * uy))
    return outer, hole


def torus():
    doc = Doc("torus: a ring lying flat, seen from above and lit from the top left")
    line = 4.0
    d = line / 2
    col = PALETTE["gold"]
    rp = ramp(col)
    sin_e = 0.62
    # unit torus: ring radius 1, tube radius rt; fit its ink into the box
    rt = 0.36
    width = 92.0
    R = (width / 2 - d) / (1 + rt)
    r = rt * R
    a, b = R, R * sin_e
    base = 86.0
    cy = base - b - r
    shadow(doc, 50, cy + b + r * 0.2, a + r * 0.6, r * 1.1, 0.3)
    o, h = tube(50, cy, a, b, r + d)
    doc.path(smooth_d(o) + " " + smooth_d(h), INK, evenodd=True)
    o, h = tube(50, cy, a, b, r - d)
    # the tube's shading: brightest along its crest (the ring raised by r cos e), dark inside
    # and at the outer foot
    cos_e = math.sqrt(1 - sin_e ** 2)
    crest_y = cy - r * cos_e
    rr = 1.75 * a
    k = a / rr
    fill = doc.radial((50, crest_y), rr, (50, crest_y),
                      [(0, rp["deep"]), (0.42 * k, rp["deep"]), (0.75 * k, rp["base"]),
                       (0.94 * k, rp["light"]), (1.0 * k, rp["high"]), (1.08 * k, rp["light"]),
                       (1.3 * k, rp["base"]), (1.6 * k, rp["shade"]), (1, rp["deep"])],
                      sy=sin_e)
    doc.path(smooth_d(o) + " " + smooth_d(h), fill, evenodd=True)
    # the light's direction across the whole ring
    over = doc.linear((50 - a, cy - b - r), (50 + a, cy + b + r),
                      [(0, WHITE, 0.35), (0.5, WHITE, 0), (0.5, INK, 0), (1, INK, 0.35)])
    doc.path(smooth_d(o) + " " + smooth_d(h), over, evenodd=True)
    glint(doc, 50 - 0.62 * a, crest_y - 0.55 * b, 0.16 * a, 0.055 * a, -32)
    return doc, (0.5, round((base + d) / 100, 2))


MOTIFS = [
    # name, builder, min, max
    ("bead", bead, 3, 7),
    ("pyramid", pyramid, 7, 10),
    ("cone", cone, 10, 13),
    ("cylinder", cylinder, 13, 17),
    ("octahedron", octahedron, 17, 22),
    ("cube", cube, 22, 28),
    ("sphere", sphere, 28, 36),
    ("torus", torus, 36, 48),
]


def main():
    def drawn():
        for name, build, lo, hi in MOTIFS:
            doc, anchor = build()
            yield name, doc.text(), lo, hi, anchor

    publish(ROOT, STYLE, "Shaded solids, from beads to cubes and rings, in teal, coral and gold",
            INK, PALETTE["gold"], "#f6f3ec", drawn())


if __name__ == "__main__":
    main()
