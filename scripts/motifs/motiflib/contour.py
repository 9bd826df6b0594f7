"""The dense-polygon toolkit shared by floral.py and nouveau.py.

Shapes are built as dense polygons (ribbons of varying width along centrelines, offsets,
clips, parametric petals and leaves) and written as smooth closed cubic Bezier paths through
a few of their points (path_d). SVG collects the paths of one motif, one per fill.
"""

import math

from .common import add, sub, mul, length, unit, lerp, num, path_element, svg_doc


def perp(a):
    return (-a[1], a[0])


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
    """Signed area, summed from the first edge (this rounding order, not common.area's, is
    what the floral and nouveau outputs were made with)."""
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
        out.append(unit(sub(b, a)))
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
        t = unit(sub(b, a))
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
    d = unit(sub(q, p))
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
        a = unit(sub(dense[i], dense[i - win]))
        b = unit(sub(dense[(i + win) % n], dense[i]))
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
            return unit(sub(dense[(i + 2) % n], dense[i]))
        return unit(sub(dense[(i + 1) % n], dense[i - 1]))

    def tan_in(i):
        if i in cornerset:
            return unit(sub(dense[i], dense[i - 2]))
        return unit(sub(dense[(i + 1) % n], dense[i - 1]))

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
    out = "M%s %s" % (num(dense[nodes[0]][0]), num(dense[nodes[0]][1]))
    for k in range(len(nodes)):
        i = nodes[k]
        j = nodes[(k + 1) % len(nodes)]
        c1, c2 = seg(i, j)
        q = dense[j]
        out += "C%s %s %s %s %s %s" % (num(c1[0]), num(c1[1]), num(c2[0]), num(c2[1]),
                                       num(q[0]), num(q[1]))
    return out + "Z"


class SVG:
    """The paths of one motif: add() fills polygons (holes counter-wound); consecutive
    additions in one fill share a path."""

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
        return svg_doc(self.comment, [path_element(fill, "".join(ds), rule)
                                      for fill, ds, rule, _ in self.items])
