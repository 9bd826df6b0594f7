#!/usr/bin/env python3
"""Generate the built-in "floral" motif style: rose hips, buds, a small blossom, plain and
curled leaves, a sprig, a half-open rose and a full open rose, in fresh greens, rose and gold.

Run from the repository root:  python3 scripts/motifs/floral.py
Writes motifs/floral/*.svg and motifs/styles/floral.json.  Python 3 standard library only.

Every shape is built as a dense polygon (parametric petals and leaves, ribbons along Bezier
centrelines), then written as a smooth closed cubic Bezier path through a few of its points.
The hand: naturalistic and rounded, no outlines, form given by layered tones.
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
    d = norm(sub(tip, base))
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
        t = norm(sub(ribline[min(i + 1, Lr - 1)], ribline[max(i - 1, 0)]))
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
    q_f = perp(norm(sub(rl[i_f + 1], rl[i_f - 1])))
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
        t = norm(sub(ribline[i + 1], ribline[i - 1]))
        q = perp(t)
        ww = w(i / 119) * 0.8
        for sgn in (1, -1):
            end = add(p, add(mul(q, sgn * ww), mul(t, ww * 0.6)))
            mid = add(p, add(mul(q, sgn * ww * 0.5), mul(t, ww * 0.15)))
            veins.append(taper(smooth_line([p, mid, end], 20), 1.2, 0.2))
    s.add(G_PALE, *veins)
    # the underside, paler, with a shadow line where it turns
    # the shadow: a narrow strip of the blade just before the turn
    shift = mul(norm(sub(rl[i_f - 4], rl[i_f])), 1.6)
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
        t = norm(sub(pts[i + 1], pts[i - 1]))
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
    root = os.getcwd()
    out_dir = os.path.join(root, "motifs", "floral")
    os.makedirs(out_dir, exist_ok=True)
    os.makedirs(os.path.join(root, "motifs", "styles"), exist_ok=True)
    entries = []
    for stem, build, lo, hi, anchor in MOTIFS:
        svg = build()
        with open(os.path.join(out_dir, stem + ".svg"), "w") as f:
            f.write(svg.text())
        e = {"file": "floral/%s.svg" % stem, "min": lo, "max": hi}
        if anchor:
            e["anchor"] = anchor
        entries.append(e)
    style = {
        "flourish": 1,
        "name": "floral",
        "description": "Rose hips, buds, blossoms, leaves, a sprig and full roses in fresh greens, rose and gold",
        "invert": False,
        "curve_color": "#4f7a34",
        "outline_color": "#2b4a22",
        "background": "#fffbf2",
        "motifs": entries,
    }
    with open(os.path.join(root, "motifs", "styles", "floral.json"), "w") as f:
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
