"""The pen and brush engine shared by alchemic.py and calligraphy.py.

A stroke is a centreline through a few points with a size (half-width) profile along it; its
outline is the envelope of the nib's imprint swept along it. The strokes of a drawing are
merged into outlines (polygon union), fitted with smooth cubic Beziers (after Schneider) and
checked to be simple and apart. place() fits a drawing into the 100 box; publish_set()
writes a style's files.
"""

import math
import sys

from .common import (add, sub, mul, dot, cross, length, unit, area, pt, path_element, svg_doc,
                     publish)

# ---------------------------------------------------------------------------------------
# Centrelines and pressure profiles


def catmull_rom(points, per_span=40):
    """A dense polyline through `points` (centripetal Catmull-Rom, ends extrapolated)."""
    pts = [tuple(p) for p in points]
    if len(pts) == 2:
        a, b = pts
        return [add(a, mul(sub(b, a), i / per_span)) for i in range(per_span + 1)]
    ext = [sub(mul(pts[0], 2), pts[1])] + pts + [sub(mul(pts[-1], 2), pts[-2])]
    out = [pts[0]]
    for i in range(1, len(ext) - 2):
        p0, p1, p2, p3 = ext[i - 1], ext[i], ext[i + 1], ext[i + 2]

        def tj(ti, a, b):
            return ti + max(length(sub(b, a)), 1e-9) ** 0.5

        t0 = 0.0
        t1 = tj(t0, p0, p1)
        t2 = tj(t1, p1, p2)
        t3 = tj(t2, p2, p3)
        for k in range(1, per_span + 1):
            t = t1 + (t2 - t1) * k / per_span

            def lerp(a, b, ta, tb):
                return add(mul(a, (tb - t) / (tb - ta)), mul(b, (t - ta) / (tb - ta)))

            a1 = lerp(p0, p1, t0, t1)
            a2 = lerp(p1, p2, t1, t2)
            a3 = lerp(p2, p3, t2, t3)
            b1 = lerp(a1, a2, t0, t2)
            b2 = lerp(a2, a3, t1, t3)
            out.append(lerp(b1, b2, t1, t2))
    return out


def resample(poly, step):
    """The polyline resampled at (nearly) equal arc-length steps; returns points, s."""
    cum = [0.0]
    for i in range(1, len(poly)):
        cum.append(cum[-1] + length(sub(poly[i], poly[i - 1])))
    total = cum[-1]
    n = max(8, int(math.ceil(total / step)))
    out = []
    j = 0
    for k in range(n + 1):
        s = total * k / n
        while j < len(poly) - 2 and cum[j + 1] < s:
            j += 1
        seg = cum[j + 1] - cum[j]
        f = 0.0 if seg <= 0 else (s - cum[j]) / seg
        out.append(add(poly[j], mul(sub(poly[j + 1], poly[j]), f)))
    return out, total


def monotone(knots):
    """A C1 monotone cubic (Fritsch-Carlson) through (u, r) knots; returns f(u), f'(u)."""
    xs = [k[0] for k in knots]
    ys = [k[1] for k in knots]
    n = len(xs)
    d = [(ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]) for i in range(n - 1)]
    m = [0.0] * n
    m[0] = d[0]
    m[-1] = d[-1]
    for i in range(1, n - 1):
        m[i] = 0.0 if d[i - 1] * d[i] <= 0 else (d[i - 1] + d[i]) / 2.0
    for i in range(n - 1):
        if d[i] == 0:
            m[i] = m[i + 1] = 0.0
            continue
        a, b = m[i] / d[i], m[i + 1] / d[i]
        h = a * a + b * b
        if h > 9:
            t = 3 / math.sqrt(h)
            m[i], m[i + 1] = t * a * d[i], t * b * d[i]

    def f(u):
        u = min(max(u, xs[0]), xs[-1])
        i = 0
        while i < n - 2 and u > xs[i + 1]:
            i += 1
        h = xs[i + 1] - xs[i]
        t = (u - xs[i]) / h
        h00 = 2 * t**3 - 3 * t**2 + 1
        h10 = t**3 - 2 * t**2 + t
        h01 = -2 * t**3 + 3 * t**2
        h11 = t**3 - t**2
        v = h00 * ys[i] + h10 * h * m[i] + h01 * ys[i + 1] + h11 * h * m[i + 1]
        dh00 = (6 * t**2 - 6 * t) / h
        dh10 = 3 * t**2 - 4 * t + 1
        dh01 = (-6 * t**2 + 6 * t) / h
        dh11 = 3 * t**2 - 2 * t
        dv = dh00 * ys[i] + dh10 * m[i] + dh01 * ys[i + 1] + dh11 * m[i + 1]
        return max(v, 0.0), dv

    return f


def smooth(vals, sigma):
    """Gaussian smoothing of a list of numbers or points. The list is extended past each end
    by point reflection, so the end values (and the slope there) are kept."""
    n = len(vals)
    if sigma <= 0 or n < 3:
        return list(vals)
    is_pt = isinstance(vals[0], tuple)
    half = min(int(3 * sigma), n - 1)
    ref = (lambda a, b: sub(mul(a, 2), b)) if is_pt else (lambda a, b: 2 * a - b)
    pad = [ref(vals[0], vals[k]) for k in range(half, 0, -1)] + list(vals) + \
        [ref(vals[-1], vals[n - 1 - k]) for k in range(1, half + 1)]
    wts = [math.exp(-0.5 * (k / sigma) ** 2) for k in range(-half, half + 1)]
    tot = sum(wts)
    out = []
    for i in range(n):
        if is_pt:
            x = sum(wts[k] * pad[i + k][0] for k in range(2 * half + 1)) / tot
            y = sum(wts[k] * pad[i + k][1] for k in range(2 * half + 1)) / tot
            out.append((x, y))
        else:
            out.append(max(0.0, sum(wts[k] * pad[i + k] for k in range(2 * half + 1)) / tot))
    return out


def arc_points(c, r, a0, a1, step):
    n = max(2, int(math.ceil(abs(a1 - a0) * r / step)))
    return [(c[0] + r * math.cos(a0 + (a1 - a0) * k / n), c[1] + r * math.sin(a0 + (a1 - a0) * k / n))
            for k in range(n + 1)]


# The imprint: an ellipse of fixed slant, the same for every stroke of a hand. A nib is
# (angle in degrees, semi-axis along it, semi-axis across it), the axes as multiples of the
# stroke's size; None is a round pen.


def nib_maps(nib):
    """The affine maps from the nib's disc frame to the page and back."""
    angle, A, B = nib
    a = math.radians(angle)
    c, s = math.cos(a), math.sin(a)
    fwd = lambda p: ((c * p[0] * A - s * p[1] * B), (s * p[0] * A + c * p[1] * B))
    inv = lambda p: ((c * p[0] + s * p[1]) / A, (-s * p[0] + c * p[1]) / B)
    return fwd, inv


def stroke(points, radii, nib=None, step=0.5, smooth_line=1.5, smooth_r=2.5):
    """The outline polygon of a pen or brush stroke: the nib's imprint swept along the
    centreline through `points`, of size `radii[k]` at points[k] and smoothly varying between
    (by arc length). A zero size at an end is a point. The sweep of an ellipse of fixed slant
    is the affine image of a sweep of discs, so the discs' envelope is worked out in the
    ellipse's own frame and mapped back."""
    if nib is not None:
        fwd, inv = nib_maps(nib)
        A = nib[1]
        poly = stroke([inv(p) for p in points], radii, None, step / A, smooth_line / A,
                      smooth_r / A)
        poly = [fwd(p) for p in poly]
        if area(poly) < 0:
            poly.reverse()
        return poly
    dense = catmull_rom(points, 40)
    cum = [0.0]
    for i in range(1, len(dense)):
        cum.append(cum[-1] + length(sub(dense[i], dense[i - 1])))
    knots = [(cum[k * 40] / cum[-1], radii[k]) for k in range(len(points))] if len(points) > 2 \
        else [(0.0, radii[0]), (1.0, radii[1])]
    line, total = resample(dense, step)
    f = monotone(knots)
    n = len(line)
    rs = [f(i / (n - 1))[0] for i in range(n)]
    # Smooth the centreline and the pressure (the nib has no corners): a Gaussian in arc
    # length whose window shrinks to nothing at the ends, so the ends stay where they are.
    line = smooth(line, smooth_line / step)
    rs = smooth(rs, smooth_r / step)
    # The line swells and thins no faster than it moves (|dr/ds| <= 0.75): a disc swallowed
    # by the next would leave a spur on the outline.
    ds = total / (n - 1)
    for i in range(1, n):
        rs[i] = max(rs[i], rs[i - 1] - 0.75 * ds)
    for i in range(n - 2, -1, -1):
        rs[i] = max(rs[i], rs[i + 1] - 0.75 * ds)
    left, right, tang = [], [], []
    for i in range(n):
        a = line[max(i - 1, 0)]
        b = line[min(i + 1, n - 1)]
        tang.append(unit(sub(b, a)))
    for i, p in enumerate(line):
        r = rs[i]
        i0, i1 = max(i - 1, 0), min(i + 1, n - 1)
        g = (rs[i1] - rs[i0]) / max(length(sub(line[i1], line[i0])), 1e-9)  # dr/ds
        g = max(-0.92, min(0.92, g))
        t = tang[i]
        nrm = (-t[1], t[0])
        c = math.sqrt(1 - g * g)
        back = mul(t, -g * r)
        left.append(add(p, add(back, mul(nrm, c * r))))
        right.append(add(p, sub(back, mul(nrm, c * r))))
    poly = list(left)
    # End cap: from the last left point round the front of the disc to the last right point.
    if rs[-1] > 1e-6:
        c = line[-1]
        aL = math.atan2(left[-1][1] - c[1], left[-1][0] - c[0])
        aR = math.atan2(right[-1][1] - c[1], right[-1][0] - c[0])
        aT = math.atan2(tang[-1][1], tang[-1][0])
        a0, a1 = aL, aR
        # go from aL to aR through aT
        sweep = (a1 - a0) % (2 * math.pi)
        if not ((aT - a0) % (2 * math.pi) < sweep):
            sweep -= 2 * math.pi
        poly += arc_points(c, rs[-1], a0, a0 + sweep, step)[1:-1]
    poly += list(reversed(right))
    if rs[0] > 1e-6:
        c = line[0]
        aR = math.atan2(right[0][1] - c[1], right[0][0] - c[0])
        aL = math.atan2(left[0][1] - c[1], left[0][0] - c[0])
        aT = math.atan2(-tang[0][1], -tang[0][0])
        a0, a1 = aR, aL
        sweep = (a1 - a0) % (2 * math.pi)
        if not ((aT - a0) % (2 * math.pi) < sweep):
            sweep -= 2 * math.pi
        poly += arc_points(c, rs[0], a0, a0 + sweep, step)[1:-1]
    # Drop coincident neighbours (the tip of a taper).
    clean = []
    for p in poly:
        if not clean or length(sub(p, clean[-1])) > 1e-4:
            clean.append(p)
    if length(sub(clean[0], clean[-1])) <= 1e-4:
        clean.pop()
    clean = despike(remove_loops(clean))
    if area(clean) < 0:
        clean.reverse()
    check_simple(clean, "stroke")
    return clean


def despike(poly, min_edge=0.08, spike_deg=110.0, spike_len=0.6):
    """Drops near-duplicate points and the tiny back-and-forth spikes that trimming leaves."""
    changed = True
    while changed and len(poly) > 3:
        changed = False
        out = []
        n = len(poly)
        i = 0
        while i < n:
            p = poly[i]
            if out and length(sub(p, out[-1])) < min_edge:
                i += 1
                changed = True
                continue
            out.append(p)
            i += 1
        poly = out
        n = len(poly)
        keep = []
        for i in range(n):
            a, b, c = poly[i - 1], poly[i], poly[(i + 1) % n]
            u, v = sub(b, a), sub(c, b)
            if min(length(u), length(v)) < spike_len:
                cosang = dot(unit(u), unit(v))
                if cosang < math.cos(math.radians(spike_deg)):
                    changed = True
                    continue
            keep.append(b)
        poly = keep
    return poly


def remove_loops(poly):
    """Cuts out the small swallowtail loops an envelope makes on the inside of a tight turn."""
    for _ in range(50):
        n = len(poly)
        edges = [(poly[i], poly[(i + 1) % n]) for i in range(n)]
        best = None
        for i, j in edge_pairs(edges):
            if abs(i - j) <= 1 or abs(i - j) == n - 1:
                continue
            h = seg_hit(edges[i][0], edges[i][1], edges[j][0], edges[j][1])
            if h:
                span = j - i
                lo, hi, t = (i, j, h[0]) if span <= n - span else (j, i, h[1])
                if best is None or (hi - lo) % n < (best[1] - best[0]) % n:
                    best = (lo, hi, add(edges[lo][0], mul(sub(edges[lo][1], edges[lo][0]), t)))
        if best is None:
            return poly
        lo, hi, x = best
        if lo < hi:
            poly = poly[:lo + 1] + [x] + poly[hi + 1:]
        else:  # the loop wraps round the start
            poly = poly[hi + 1:lo + 1] + [x]
    return poly


# ---------------------------------------------------------------------------------------
# Polygon union (all inputs simple and counter-clockwise in the maths sense, area > 0)


def seg_hit(p1, p2, p3, p4):
    r = sub(p2, p1)
    s = sub(p4, p3)
    den = cross(r, s)
    if abs(den) < 1e-14:
        return None
    q = sub(p3, p1)
    t = cross(q, s) / den
    u = cross(q, r) / den
    if 0.0 < t < 1.0 and 0.0 < u < 1.0:
        return t, u
    return None


def edge_pairs(edges, cell=3.0):
    grid = {}
    for k, (a, b) in enumerate(edges):
        x0, x1 = sorted((a[0], b[0]))
        y0, y1 = sorted((a[1], b[1]))
        for gx in range(int(math.floor(x0 / cell)), int(math.floor(x1 / cell)) + 1):
            for gy in range(int(math.floor(y0 / cell)), int(math.floor(y1 / cell)) + 1):
                grid.setdefault((gx, gy), []).append(k)
    seen = set()
    for ks in grid.values():
        for i in range(len(ks)):
            for j in range(i + 1, len(ks)):
                pr = (ks[i], ks[j]) if ks[i] < ks[j] else (ks[j], ks[i])
                if pr not in seen:
                    seen.add(pr)
                    yield pr


def inside(pt, poly):
    x, y = pt
    c = False
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i - 1]
        x2, y2 = poly[i]
        if (y1 > y) != (y2 > y):
            xi = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if xi > x:
                c = not c
    return c


def bbox(poly):
    xs = [p[0] for p in poly]
    ys = [p[1] for p in poly]
    return min(xs), min(ys), max(xs), max(ys)


def union(polys):
    """Boundary loops of the union of simple positive polygons; each loop is a list of
    (point, is_corner) with corners where two outlines cross."""
    edges, owner, vkey = [], [], []
    for pi, P in enumerate(polys):
        n = len(P)
        for i in range(n):
            edges.append((P[i], P[(i + 1) % n]))
            owner.append(pi)
            vkey.append((("v", pi, i), ("v", pi, (i + 1) % n)))
    cuts = [[] for _ in edges]
    nx = 0
    for i, j in edge_pairs(edges):
        if owner[i] == owner[j]:
            continue
        h = seg_hit(edges[i][0], edges[i][1], edges[j][0], edges[j][1])
        if h:
            t, u = h
            pt = add(edges[i][0], mul(sub(edges[i][1], edges[i][0]), t))
            key = ("x", nx)
            nx += 1
            cuts[i].append((t, key, pt))
            cuts[j].append((u, key, pt))
    boxes = [bbox(P) for P in polys]
    nxt = {}
    corner = set()
    for k, (a, b) in enumerate(edges):
        pts = [(0.0, vkey[k][0], a)] + sorted(cuts[k]) + [(1.0, vkey[k][1], b)]
        for m in range(len(pts) - 1):
            pa, pb = pts[m][2], pts[m + 1][2]
            mid = mul(add(pa, pb), 0.5)
            covered = False
            for qi, Q in enumerate(polys):
                if qi == owner[k]:
                    continue
                x0, y0, x1, y1 = boxes[qi]
                if x0 <= mid[0] <= x1 and y0 <= mid[1] <= y1 and inside(mid, Q):
                    covered = True
                    break
            if not covered:
                if pts[m][1] in nxt:
                    raise RuntimeError("union: ambiguous boundary")
                nxt[pts[m][1]] = (pts[m + 1][1], pa)
        for c in cuts[k]:
            corner.add(c[1])
    loops = []
    used = set()
    for start in list(nxt.keys()):
        if start in used:
            continue
        loop = []
        k = start
        while k not in used:
            used.add(k)
            nk, p = nxt[k]
            loop.append((p, k in corner))
            k = nk
            if k not in nxt:
                raise RuntimeError("union: open boundary")
        loops.append(loop)
    return loops


# ---------------------------------------------------------------------------------------
# Curve fitting (after Schneider, "An algorithm for automatically fitting digitized curves")


def bez_pt(b, t):
    mt = 1 - t
    return (mt**3 * b[0][0] + 3 * mt * mt * t * b[1][0] + 3 * mt * t * t * b[2][0] + t**3 * b[3][0],
            mt**3 * b[0][1] + 3 * mt * mt * t * b[1][1] + 3 * mt * t * t * b[2][1] + t**3 * b[3][1])


def bez_d1(b, t):
    mt = 1 - t
    return (3 * (mt * mt * (b[1][0] - b[0][0]) + 2 * mt * t * (b[2][0] - b[1][0]) + t * t * (b[3][0] - b[2][0])),
            3 * (mt * mt * (b[1][1] - b[0][1]) + 2 * mt * t * (b[2][1] - b[1][1]) + t * t * (b[3][1] - b[2][1])))


def bez_d2(b, t):
    return (6 * ((1 - t) * (b[2][0] - 2 * b[1][0] + b[0][0]) + t * (b[3][0] - 2 * b[2][0] + b[1][0])),
            6 * ((1 - t) * (b[2][1] - 2 * b[1][1] + b[0][1]) + t * (b[3][1] - 2 * b[2][1] + b[1][1])))


def gen_bezier(d, u, t1, t2):
    p0, p3 = d[0], d[-1]
    c00 = c01 = c11 = x0 = x1 = 0.0
    for i, t in enumerate(u):
        mt = 1 - t
        b0, b1, b2, b3 = mt**3, 3 * mt * mt * t, 3 * mt * t * t, t**3
        a0 = mul(t1, b1)
        a1 = mul(t2, b2)
        c00 += dot(a0, a0)
        c01 += dot(a0, a1)
        c11 += dot(a1, a1)
        tmp = sub(d[i], add(mul(p0, b0 + b1), mul(p3, b2 + b3)))
        x0 += dot(a0, tmp)
        x1 += dot(a1, tmp)
    det = c00 * c11 - c01 * c01
    seg = length(sub(p3, p0))
    al = ar = 0.0
    if abs(det) > 1e-12:
        al = (x0 * c11 - x1 * c01) / det
        ar = (c00 * x1 - c01 * x0) / det
    if al < 1e-6 * seg or ar < 1e-6 * seg or al > 2 * seg or ar > 2 * seg:
        al = ar = seg / 3.0
    return [p0, add(p0, mul(t1, al)), add(p3, mul(t2, ar)), p3]


def max_err(d, b, u):
    worst, split = 0.0, len(d) // 2
    for i in range(1, len(d) - 1):
        e = length(sub(bez_pt(b, u[i]), d[i]))
        if e >= worst:
            worst, split = e, i
    return worst, split


def reparam(d, b, u):
    out = []
    for p, t in zip(d, u):
        q = sub(bez_pt(b, t), p)
        q1 = bez_d1(b, t)
        q2 = bez_d2(b, t)
        den = dot(q1, q1) + dot(q, q2)
        out.append(min(1.0, max(0.0, t - dot(q, q1) / den)) if abs(den) > 1e-12 else t)
    return out


def fit(d, t1, t2, tol, out):
    if len(d) == 2:
        s = length(sub(d[1], d[0])) / 3
        out.append([d[0], add(d[0], mul(t1, s)), add(d[1], mul(t2, s)), d[1]])
        return
    cum = [0.0]
    for i in range(1, len(d)):
        cum.append(cum[-1] + length(sub(d[i], d[i - 1])))
    u = [c / cum[-1] for c in cum]
    b = gen_bezier(d, u, t1, t2)
    e, split = max_err(d, b, u)
    if e < tol:
        out.append(b)
        return
    if e < tol * 4:
        for _ in range(12):
            u = reparam(d, b, u)
            b = gen_bezier(d, u, t1, t2)
            e, split = max_err(d, b, u)
            if e < tol:
                out.append(b)
                return
    split = max(1, min(len(d) - 2, split))
    tc = unit(sub(d[split - 1], d[split + 1]))
    fit(d[:split + 1], t1, tc, tol, out)
    fit(d[split:], mul(tc, -1), t2, tol, out)


def fit_loop(loop, tol=0.12, corner_deg=28.0):
    """Cubic Beziers through a closed loop of (point, is_corner)."""
    pts = [p for p, _ in loop]
    n = len(pts)
    flags = [c for _, c in loop]
    for i in range(n):
        a = unit(sub(pts[i], pts[i - 1]))
        b = unit(sub(pts[(i + 1) % n], pts[i]))
        ang = math.degrees(math.acos(max(-1.0, min(1.0, dot(a, b)))))
        if ang > corner_deg:
            flags[i] = True
    breaks = [i for i in range(n) if flags[i]]
    smooth = set()
    if len(breaks) < 2:
        extra = [0, n // 2] if not breaks else [(breaks[0] + n // 2) % n]
        for e in extra:
            smooth.add(e)
        breaks = sorted(set(breaks) | set(extra))
    segs = []
    for bi in range(len(breaks)):
        i0 = breaks[bi]
        i1 = breaks[(bi + 1) % len(breaks)]
        idx = list(range(i0, i1 + 1)) if i1 > i0 else list(range(i0, n)) + list(range(0, i1 + 1))
        d = [pts[i] for i in idx]
        if i0 in smooth:
            t1 = unit(sub(pts[(i0 + 1) % n], pts[i0 - 1]))
        else:
            t1 = unit(sub(d[1], d[0]))
        if i1 in smooth:
            t2 = unit(sub(pts[i1 - 1], pts[(i1 + 1) % n]))
        else:
            t2 = unit(sub(d[-2], d[-1]))
        fit(d, t1, t2, tol, segs)
    return segs


def flatten(segs, k=16):
    out = []
    for b in segs:
        for i in range(k):
            out.append(bez_pt(b, i / k))
    return out


def check_simple(poly, what):
    n = len(poly)
    edges = [(poly[i], poly[(i + 1) % n]) for i in range(n)]
    for i, j in edge_pairs(edges):
        if abs(i - j) <= 1 or abs(i - j) == n - 1:
            continue
        if seg_hit(edges[i][0], edges[i][1], edges[j][0], edges[j][1]):
            raise RuntimeError("%s: self-intersecting outline near %.1f,%.1f" % (what, *edges[i][0]))


def check_loops(loops, what):
    """Fitted loops: none crosses itself or another."""
    flat = [flatten(s) for s in loops]
    for f in flat:
        check_simple(f, what)
    for a in range(len(flat)):
        for b in range(a + 1, len(flat)):
            ea = [(flat[a][i], flat[a][(i + 1) % len(flat[a])]) for i in range(len(flat[a]))]
            eb = [(flat[b][i], flat[b][(i + 1) % len(flat[b])]) for i in range(len(flat[b]))]
            for i, j in edge_pairs(ea + eb):
                if (i < len(ea)) == (j < len(ea)):
                    continue
                p, q = (i, j - len(ea)) if i < len(ea) else (j, i - len(ea))
                if seg_hit(ea[p][0], ea[p][1], eb[q][0], eb[q][1]):
                    raise RuntimeError("%s: outlines cross" % what)


# ---------------------------------------------------------------------------------------
# SVG output


def path_d(loops):
    parts = []
    for segs in loops:
        s = "M" + pt(segs[0][0])
        for b in segs:
            s += "C" + pt(b[1]) + " " + pt(b[2]) + " " + pt(b[3])
        parts.append(s + "Z")
    return "".join(parts)


def polys_d(polys):
    parts = []
    for P in polys:
        parts.append("M" + "L".join(pt(p) for p in P) + "Z")
    return "".join(parts)


def svg(comment, paths):
    """The document, all on one line: paths are (fill, path data)."""
    return svg_doc(comment, [path_element(c, d) for c, d in paths], sep="")


def ink_loops(polys, what, tol=0.12):
    loops = []
    for l in union(polys):
        corners = {p for p, c in l if c}
        pts = despike([p for p, _ in l])
        if len(pts) < 3 or abs(area(pts)) < 3.0:  # a speck, or a pinhole where strokes cross
            continue
        loops.append([(p, p in corners) for p in pts])
    fitted = [fit_loop(l, tol) for l in loops]
    check_loops(fitted, what)
    for segs in fitted:
        for p in flatten(segs):
            if not (3.5 <= p[0] <= 96.5 and 3.5 <= p[1] <= 96.5):
                print("warning: %s: ink outside margin at %.1f,%.1f" % (what, *p), file=sys.stderr)
                break
    return fitted


# ---------------------------------------------------------------------------------------
# Placing a drawing in the box


def place(polys, where="bottom", size=92.0):
    """Scales and moves the stroke polygons so the ink is `size` across its larger side,
    centred across, and standing on the box's base line (y = 96) or centred."""
    flat = []
    for P in polys:
        flat += P if isinstance(P[0], list) else [P]
    polys = flat
    xs = [p[0] for P in polys for p in P]
    ys = [p[1] for P in polys for p in P]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    s = size / max(x1 - x0, y1 - y0)
    dx = 50.0 - s * (x0 + x1) / 2
    dy = (96.0 - s * y1) if where == "bottom" else (50.0 - s * (y0 + y1) / 2)
    return [[(s * p[0] + dx, s * p[1] + dy) for p in P] for P in polys]


def place_groups(groups, where="bottom", size=92.0):
    """place() for several colour groups at once: one transform for all their polygons."""
    flat = [P for g in groups for P in g]
    moved = place(flat, where, size)
    out, k = [], 0
    for g in groups:
        out.append(moved[k:k + len(g)])
        k += len(g)
    return out


# ---------------------------------------------------------------------------------------
# A style's files


def publish_set(root, style, description, curve_color, outline_color, background, motifs, draw):
    """common.publish() for motifs (stem, comment, builder, "bottom" or "centre", min, max):
    draw(stem, builder, placement) gives a motif's [(fill, path data)]; one standing on the
    base line is anchored at its centre. Other .svg files in the style's folder are removed."""
    publish(root, style, description, curve_color, outline_color, background,
            ((name, svg(comment, draw(name, fn, where)), lo, hi,
              [0.5, 0.96] if where == "bottom" else None)
             for name, comment, fn, where, lo, hi in motifs),
            keep=[m[0] for m in motifs])
