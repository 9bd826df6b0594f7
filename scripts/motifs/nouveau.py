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
import json
import math
import os

# ---------------------------------------------------------------------------------------
# Geometry toolkit (dense polygons -> smooth Bezier paths)
# ---------------------------------------------------------------------------------------


def add(a, b):
    return (a[0] + b[0], a[1] + b[1])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def mul(a, k):
    return (a[0] * k, a[1] * k)


def length(a):
    return math.hypot(a[0], a[1])


def norm(a):
    n = length(a)
    return (a[0] / n, a[1] / n) if n > 1e-12 else (0.0, 0.0)


def perp(a):
    return (-a[1], a[0])


def lerp(a, b, t):
    return (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)


def rot(p, ang, c=(50.0, 50.0)):
    """Rotate p by ang degrees (clockwise on screen, y down) about c."""
    a = math.radians(ang)
    x, y = p[0] - c[0], p[1] - c[1]
    return (c[0] + x * math.cos(a) - y * math.sin(a), c[1] + x * math.sin(a) + y * math.cos(a))


def rotate(poly, ang, c=(50.0, 50.0)):
    return [rot(p, ang, c) for p in poly]


def translate(poly, d):
    return [add(p, d) for p in poly]


def scale(poly, k, c=(50.0, 50.0)):
    if not isinstance(k, tuple):
        k = (k, k)
    return [(c[0] + (p[0] - c[0]) * k[0], c[1] + (p[1] - c[1]) * k[1]) for p in poly]


def mirror_x(poly, cx=50.0):
    return [(2 * cx - p[0], p[1]) for p in reversed(poly)]


def area(poly):
    s = 0.0
    for i in range(len(poly)):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % len(poly)]
        s += x0 * y1 - x1 * y0
    return s / 2.0


def oriented(poly, positive=True):
    """The polygon wound so that its signed area is positive (or negative, for a hole)."""
    return poly if (area(poly) > 0) == positive else list(reversed(poly))


def cubic(p0, p1, p2, p3, n=40):
    pts = []
    for i in range(n + 1):
        t = i / n
        u = 1 - t
        pts.append((u * u * u * p0[0] + 3 * u * u * t * p1[0] + 3 * u * t * t * p2[0] + t * t * t * p3[0],
                    u * u * u * p0[1] + 3 * u * u * t * p1[1] + 3 * u * t * t * p2[1] + t * t * t * p3[1]))
    return pts


def chain(*ctrl, n=40):
    """A polyline through a chain of cubic Beziers: P0 C C P1 C C P2 ..."""
    pts = [ctrl[0]]
    for i in range(0, len(ctrl) - 1, 3):
        pts += cubic(ctrl[i], ctrl[i + 1], ctrl[i + 2], ctrl[i + 3], n)[1:]
    return pts


def smooth_line(points, n=30):
    """A polyline through points with Catmull-Rom tangents (open)."""
    out = [points[0]]
    m = len(points)
    for i in range(m - 1):
        p0 = points[max(i - 1, 0)]
        p1 = points[i]
        p2 = points[i + 1]
        p3 = points[min(i + 2, m - 1)]
        c1 = add(p1, mul(sub(p2, p0), 1 / 6))
        c2 = sub(p2, mul(sub(p3, p1), 1 / 6))
        out += cubic(p1, c1, c2, p2, n)[1:]
    return out


def polyline_length(pts):
    return sum(length(sub(pts[i + 1], pts[i])) for i in range(len(pts) - 1))


def resample(pts, count=None, step=None, closed=False, params=None):
    """Points at even arclength along a polyline (or at given fractions `params`)."""
    p = list(pts) + ([pts[0]] if closed else [])
    cum = [0.0]
    for i in range(len(p) - 1):
        cum.append(cum[-1] + length(sub(p[i + 1], p[i])))
    total = cum[-1]
    if params is None:
        if count is None:
            count = max(int(total / step), 3)
        params = [i / count for i in range(count + (0 if closed else 1))]
    out = []
    j = 0
    for u in params:
        s = u * total
        while j < len(cum) - 2 and cum[j + 1] < s:
            j += 1
        seg = cum[j + 1] - cum[j]
        t = 0.0 if seg < 1e-12 else (s - cum[j]) / seg
        out.append(lerp(p[j], p[j + 1], min(max(t, 0.0), 1.0)))
    return out


def tangents(pts):
    m = len(pts)
    out = []
    for i in range(m):
        a = pts[max(i - 1, 0)]
        b = pts[min(i + 1, m - 1)]
        out.append(norm(sub(b, a)))
    return out


def ribbon(center, width, n=160, start_cap=False, end_cap=False):
    """A closed outline around a centreline: half-width width(u), u in [0, 1] by arclength.
    Samples densely near both ends (cosine spacing) so rounded or pointed tips stay true.
    start_cap/end_cap add a round cap where the width there is not zero."""
    us = [(1 - math.cos(math.pi * i / n)) / 2 for i in range(n + 1)]
    c = resample(center, params=us)
    dense = resample(center, count=400)
    tan_d = tangents(dense)

    def tan_at(u):
        return tan_d[min(int(round(u * 400)), 400)]

    left, right = [], []
    for u, p in zip(us, c):
        t = tan_at(u)
        nv = perp(t)
        w = max(width(u), 0.0)
        left.append(add(p, mul(nv, w)))
        right.append(sub(p, mul(nv, w)))
    poly = list(left)
    if end_cap and width(1.0) > 1e-6:
        t = tan_at(1.0)
        nv = perp(t)
        w = width(1.0)
        for k in range(1, 16):
            a = math.pi * k / 16
            poly.append(add(c[-1], add(mul(nv, w * math.cos(a)), mul(t, w * math.sin(a)))))
    poly += list(reversed(right))
    if start_cap and width(0.0) > 1e-6:
        t = tan_at(0.0)
        nv = perp(t)
        w = width(0.0)
        for k in range(1, 16):
            a = math.pi * k / 16
            poly.append(add(c[0], sub(mul(nv, -w * math.cos(a)), mul(t, w * math.sin(a)))))
    return clean(dedupe(poly))


def dedupe(poly, eps=1e-3):
    out = []
    for p in poly:
        if not out or length(sub(p, out[-1])) > eps:
            out.append(p)
    if len(out) > 1 and length(sub(out[0], out[-1])) <= eps:
        out.pop()
    return out


def seg_intersect(a, b, c, d):
    r = sub(b, a)
    s = sub(d, c)
    den = r[0] * s[1] - r[1] * s[0]
    if abs(den) < 1e-12:
        return None
    q = sub(c, a)
    t = (q[0] * s[1] - q[1] * s[0]) / den
    u = (q[0] * r[1] - q[1] * r[0]) / den
    if 0 < t < 1 and 0 < u < 1:
        return add(a, mul(r, t)), t
    return None


def clean(poly, window=80):
    """Remove small local loops (from offsets and tight ribbons) of a closed polygon."""
    poly = list(poly)
    changed = True
    guard = 0
    while changed and guard < 50:
        changed = False
        guard += 1
        n = len(poly)
        i = 0
        while i < n:
            a, b = poly[i], poly[(i + 1) % n]
            hit = None
            for k in range(2, min(window, n - 1)):
                j = (i + k) % n
                c, d = poly[j], poly[(j + 1) % n]
                r = seg_intersect(a, b, c, d)
                if r:
                    hit = (k, r[0])
                    break
            if hit:
                k, x = hit
                if i + k < n:
                    poly = poly[:i + 1] + [x] + poly[i + k + 1:]
                else:
                    end = (i + k) % n
                    poly = [x] + poly[end + 1:i + 1]
                changed = True
                n = len(poly)
            i += 1
    return poly


def offset(poly, d):
    """Offset a closed polygon by d (positive = outward), by vertex normals on a dense copy."""
    poly = oriented(poly, True)
    dense = resample(poly, step=0.4, closed=True)
    n = len(dense)
    out = []
    for i in range(n):
        a = dense[i - 1]
        b = dense[(i + 1) % n]
        t = norm(sub(b, a))
        # positive area with y down winds clockwise on screen: outward normal is (t.y, -t.x)
        nv = (t[1], -t[0])
        out.append(add(dense[i], mul(nv, d)))
    return clean(out, window=120)


def clip_halfplane(poly, p, q, keep_left=True):
    """Clip a polygon by the line p->q, keeping the side where cross(q-p, x-p) > 0."""
    def side(x):
        v = (q[0] - p[0]) * (x[1] - p[1]) - (q[1] - p[1]) * (x[0] - p[0])
        return v if keep_left else -v

    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        sa, sb = side(a), side(b)
        if sa >= 0:
            out.append(a)
        if (sa >= 0) != (sb >= 0):
            t = sa / (sa - sb)
            out.append(lerp(a, b, t))
    return out


def reflect(poly, p, q):
    d = norm(sub(q, p))
    out = []
    for x in poly:
        v = sub(x, p)
        along = mul(d, v[0] * d[0] + v[1] * d[1])
        out.append(sub(add(p, mul(along, 2)), v))
    return list(reversed(out))


def circle(c, r, n=64):
    return [(c[0] + r * math.cos(2 * math.pi * i / n), c[1] + r * math.sin(2 * math.pi * i / n))
            for i in range(n)]


def ellipse(c, rx, ry, ang=0.0, n=72):
    pts = [(c[0] + rx * math.cos(2 * math.pi * i / n), c[1] + ry * math.sin(2 * math.pi * i / n))
           for i in range(n)]
    return rotate(pts, ang, c)


# --- dense polygon -> few-node smooth cubic path -----------------------------------------


def _dp(pts, tol):
    if len(pts) < 3:
        return [0, len(pts) - 1]
    a, b = pts[0], pts[-1]
    ab = sub(b, a)
    L = length(ab)
    best, bi = -1.0, 0
    for i in range(1, len(pts) - 1):
        v = sub(pts[i], a)
        dist = abs(ab[0] * v[1] - ab[1] * v[0]) / L if L > 1e-9 else length(v)
        if dist > best:
            best, bi = dist, i
    if best <= tol:
        return [0, len(pts) - 1]
    left = _dp(pts[:bi + 1], tol)
    right = _dp(pts[bi:], tol)
    return left[:-1] + [i + bi for i in right]


def _handle(p, q, t0, t1):
    """Handle length for a cubic from p (leaving along t0) to q (arriving along t1): exact
    for a circular arc, a third of the chord for an S-bend or a straight run."""
    chord = length(sub(q, p))
    if chord < 1e-9:
        return 0.0
    cosang = max(-1.0, min(1.0, t0[0] * t1[0] + t0[1] * t1[1]))
    theta = math.acos(cosang)
    if theta < 1e-3:
        return chord / 3.0
    return chord * (2.0 / 3.0) * math.tan(theta / 4.0) / math.sin(theta / 2.0)


def _fit_error(dense, n, i, j, c1, c2):
    p, q = dense[i], dense[j]
    bz = cubic(p, c1, c2, q, 32)
    segs = list(zip(bz[:-1], bz[1:]))
    worst = 0.0
    k = i
    while k != j:
        x = dense[k]
        best = 1e18
        for a, b in segs:
            dx, dy = b[0] - a[0], b[1] - a[1]
            L2 = dx * dx + dy * dy
            t = 0.0 if L2 < 1e-12 else max(0.0, min(1.0, ((x[0] - a[0]) * dx + (x[1] - a[1]) * dy) / L2))
            ex, ey = a[0] + dx * t - x[0], a[1] + dy * t - x[1]
            d2 = ex * ex + ey * ey
            if d2 < best:
                best = d2
        worst = max(worst, best)
        k = (k + 2) % n
        if (k - i) % n > (j - i) % n:
            break
    return math.sqrt(worst)


def path_d(poly, tol=0.22, corner=42.0):
    """A closed smooth path through a few points of a dense polygon: each cubic spans as
    many points as it can while it stays within tol of them; tangents come from the dense
    polygon and corners (sharp turns) are kept as nodes."""
    poly = dedupe(poly)
    dense = resample(poly, step=0.35, closed=True)
    n = len(dense)
    win = 3
    turn = []
    for i in range(n):
        a = norm(sub(dense[i], dense[i - win]))
        b = norm(sub(dense[(i + win) % n], dense[i]))
        turn.append(math.degrees(math.acos(max(-1.0, min(1.0, a[0] * b[0] + a[1] * b[1])))))
    corners = []
    for i in range(n):
        if turn[i] > corner and turn[i] >= max(turn[(i + k) % n] for k in range(-win, win + 1)):
            if not corners or i - corners[-1] > win:
                corners.append(i)
    if len(corners) > 1 and n - corners[-1] + corners[0] <= win:
        corners.pop()
    cornerset = set(corners)

    def tan_out(i):
        if i in cornerset:
            return norm(sub(dense[(i + 2) % n], dense[i]))
        return norm(sub(dense[(i + 1) % n], dense[i - 1]))

    def tan_in(i):
        if i in cornerset:
            return norm(sub(dense[i], dense[i - 2]))
        return norm(sub(dense[(i + 1) % n], dense[i - 1]))

    def seg(i, j):
        p, q = dense[i], dense[j]
        t0, t1 = tan_out(i), tan_in(j)
        h = _handle(p, q, t0, t1)
        return add(p, mul(t0, h)), sub(q, mul(t1, h))

    starts = corners if corners else [0]
    pieces = []
    for k in range(len(starts)):
        s = starts[k]
        e = starts[(k + 1) % len(starts)]
        span = (e - s) % n or n
        pieces.append((s, span))
    nodes = []
    for s, span in pieces:
        nodes.append(s)
        at = 0
        while at < span:
            best = None
            step = 2
            lo = at + 1
            cand = min(at + step, span)
            while True:
                i, j = (s + at) % n, (s + cand) % n
                c1, c2 = seg(i, j)
                # a cubic may not turn more than about 100 degrees
                if cand - at > 3 and _fit_error(dense, n, i, j, c1, c2) > tol:
                    break
                best = cand
                if cand >= span or (cand - at) * 0.35 > 40:
                    break
                cand = min(cand + step, span)
                step = min(step * 2, 8)
            at = best if best else min(at + 1, span)
            if at < span:
                nodes.append((s + at) % n)
    out = "M%s %s" % (fmt(dense[nodes[0]][0]), fmt(dense[nodes[0]][1]))
    for k in range(len(nodes)):
        i = nodes[k]
        j = nodes[(k + 1) % len(nodes)]
        c1, c2 = seg(i, j)
        q = dense[j]
        out += "C%s %s %s %s %s %s" % (fmt(c1[0]), fmt(c1[1]), fmt(c2[0]), fmt(c2[1]),
                                       fmt(q[0]), fmt(q[1]))
    return out + "Z"


def fmt(v):
    s = "%.2f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


class SVG:
    def __init__(self, comment):
        self.comment = comment
        self.items = []  # (fill, [d...], extra)

    def add(self, fill, *polys, holes=(), rule=None):
        ds = [path_d(oriented(p, True)) for p in polys] + [path_d(oriented(h, False)) for h in holes]
        if self.items and self.items[-1][0] == fill and self.items[-1][2] == rule and not holes \
                and self.items[-1][3]:
            self.items[-1][1].extend(ds)
        else:
            self.items.append([fill, ds, rule, not holes])

    def text(self):
        lines = ['<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100" width="100" height="100">',
                 "<!-- %s -->" % self.comment]
        for fill, ds, rule, _ in self.items:
            extra = ' fill-rule="%s"' % rule if rule else ""
            lines.append('<path fill="%s"%s d="%s"/>' % (fill, extra, "".join(ds)))
        lines.append("</svg>")
        return "\n".join(lines) + "\n"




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
    d = norm(d)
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
    return norm(sub(line[-1], line[-3]))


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
    root = os.getcwd()
    out_dir = os.path.join(root, "motifs", "nouveau")
    os.makedirs(out_dir, exist_ok=True)
    os.makedirs(os.path.join(root, "motifs", "styles"), exist_ok=True)
    entries = []
    for stem, build, lo, hi, anchor in MOTIFS:
        svg = build()
        with open(os.path.join(out_dir, stem + ".svg"), "w") as f:
            f.write(svg.text())
        e = {"file": "nouveau/%s.svg" % stem, "min": lo, "max": hi}
        if anchor:
            e["anchor"] = anchor
        entries.append(e)
    style = {
        "flourish": 1,
        "name": "nouveau",
        "description": "Whiplash tendrils, lilies, irises, peacock eyes and a flower roundel in olive, ochre and plum",
        "invert": False,
        "curve_color": "#3d2a33",
        "outline_color": "#c7953a",
        "background": "#f3ead4",
        "motifs": entries,
    }
    with open(os.path.join(root, "motifs", "styles", "nouveau.json"), "w") as f:
        f.write("{\n")
        keys = list(style.keys())
        for k in keys:
            if k == "motifs":
                f.write('  "motifs": [\n')
                f.write(",\n".join("    " + json.dumps(e) for e in entries))
                f.write("\n  ]")
            else:
                f.write("  %s: %s" % (json.dumps(k), json.dumps(style[k])))
            f.write(",\n" if k != keys[-1] else "\n")
        f.write("}\n")


if __name__ == "__main__":
    main()
