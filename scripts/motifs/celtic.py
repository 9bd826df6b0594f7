#!/usr/bin/env python3
"""Generates the built-in "celtic" motif style.

Writes motifs/celtic/*.svg and motifs/styles/celtic.json. Run from the repository root:

    python3 scripts/motifs/celtic.py

Knotwork is built, not drawn: each strand is a closed (or open) centreline, sampled
densely; its crossings are found and given an alternating over/under assignment (solved as
a two-colouring, which a planar diagram always admits); each strand is then cut into
pieces at its under-passes, and each piece becomes a filled band outline, a dark rim
(offset +-h) with a coloured band (offset +-(h - e)) inside it. The under strand stops a
gap short of the over strand's edge, so pieces never overlap and one path per colour
suffices. Outlines are fitted with tangent-continuous cubic Beziers.

Python 3 standard library only.
"""

import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from motiflib.common import (ROOT, add, sub, mul, dot, cross, lerp, polar,  # noqa: E402
                             resample_even, pt, path_element, svg_doc, publish)
from motiflib.common import length as norm  # noqa: E402  (a vector's length)

INK = "#1a1611"    # the dark rim of every band
GREEN = "#1d6a3a"  # deep green bands
GOLD = "#d4a23c"   # gold bands and bosses
CREAM = "#f6efd9"  # page

STEP = 0.3  # centreline sampling, in viewBox units
CX = CY = 50.0


# ----------------------------------------------------------------------------- vectors

def unit(a):
    n = norm(a)
    return (a[0] / n, a[1] / n) if n > 1e-12 else (1.0, 0.0)


def seg_intersect(p1, p2, q1, q2):
    """Parameters (t, u) where p1 + t (p2 - p1) = q1 + u (q2 - q1), both in [0, 1)."""
    r = sub(p2, p1)
    s = sub(q2, q1)
    den = cross(r, s)
    if abs(den) < 1e-12:
        return None
    qp = sub(q1, p1)
    t = cross(qp, s) / den
    u = cross(qp, r) / den
    if 0.0 <= t < 1.0 and 0.0 <= u < 1.0:
        return t, u
    return None


# ----------------------------------------------------------------------------- sampling

def sample(f, t0, t1, n=2000):
    return [f(t0 + (t1 - t0) * i / n) for i in range(n + 1)]


def arc_pts(c, r, a0, a1, n=600):
    return sample(lambda a: add(c, polar(r, a)), a0, a1, n)


def ccw_span(a0, a1):
    """The counter-clockwise (increasing angle) sweep from a0 to a1, in (0, 360]."""
    d = (a1 - a0) % 360.0
    return d if d > 0 else 360.0


# ----------------------------------------------------------------------------- strands

class Strand:
    """A centreline: a closed loop or an open line, with sharp corners where strokes meet."""

    def __init__(self, strokes, color, closed=True, caps=("flat", "flat")):
        pts, corner = [], []
        for k, s in enumerate(strokes):
            r = resample_even(s, step=STEP)
            if pts:
                r = r[1:]
                corner[-1] = True  # the join between strokes (tested below)
            pts.extend(r)
            corner.extend([False] * len(r))
        if closed:
            if norm(sub(pts[0], pts[-1])) < 1e-6:
                pts.pop()
                corner.pop()
            corner[0] = len(strokes) > 1
        self.p = pts
        self.n = len(pts)
        self.closed = closed
        self.color = color
        self.caps = caps
        # tangents; a join is a corner only if the direction really turns there
        self.tin, self.tout = [], []
        for i in range(self.n):
            a = self._pt(i - 1) if (closed or i > 0) else None
            b = self._pt(i + 1) if (closed or i < self.n - 1) else None
            p = pts[i]
            tin = unit(sub(p, a)) if a is not None else unit(sub(b, p))
            tout = unit(sub(b, p)) if b is not None else tin
            self.tin.append(tin)
            self.tout.append(tout)
        self.corner = []
        for i in range(self.n):
            c = corner[i] and dot(self.tin[i], self.tout[i]) < math.cos(math.radians(8))
            self.corner.append(c)
            if not c:
                t = unit(add(self.tin[i], self.tout[i]))
                self.tin[i] = self.tout[i] = t
        self._off = {}

    def _pt(self, i):
        return self.p[i % self.n]

    def offset(self, d):
        """The centreline offset by d to its left (mitred at corners, swallowtails cut)."""
        key = round(d, 6)
        if key in self._off:
            return self._off[key]
        q = []
        for i in range(self.n):
            nin = (-self.tin[i][1], self.tin[i][0])
            nout = (-self.tout[i][1], self.tout[i][0])
            m = unit(add(nin, nout))
            c = max(0.2, dot(m, nin))
            q.append(add(self.p[i], mul(m, d / c)))
        w = int(4 * abs(d) / STEP) + 6
        for i in range(self.n):
            if not self.corner[i]:
                continue
            best = None
            for a in range(i - w, i):
                if not self.closed and a < 0:
                    continue
                for b in range(i + 1, i + w):
                    if not self.closed and b + 1 >= self.n:
                        break
                    if b <= a + 1:
                        continue
                    hit = seg_intersect(q[a % self.n], q[(a + 1) % self.n],
                                        q[b % self.n], q[(b + 1) % self.n])
                    if hit and (best is None or b - a > best[1] - best[0]):
                        best = (a, b, lerp(q[a % self.n], q[(a + 1) % self.n], hit[0]))
            if best:
                a, b, x = best
                for k in range(a + 1, b + 1):
                    q[k % self.n] = x
        self._off[key] = q
        return q

    def at(self, q, s):
        """Point at fractional index s of polyline q (indices wrap on a closed strand)."""
        i = int(math.floor(s))
        t = s - i
        if self.closed:
            return lerp(q[i % self.n], q[(i + 1) % self.n], t)
        i = max(0, min(self.n - 2, i))
        return lerp(q[i], q[i + 1], min(1.0, max(0.0, s - i)))

    def span(self, q, a, b):
        """The part of polyline q from fractional index a to b (a < b, unwrapped)."""
        out = [self.at(q, a)]
        for k in range(int(math.floor(a)) + 1, int(math.ceil(b))):
            out.append(q[k % self.n] if self.closed else q[max(0, min(self.n - 1, k))])
        out.append(self.at(q, b))
        return out


def find_crossings(strands):
    cell = 2.0
    grid = {}
    segs = []
    for si, st in enumerate(strands):
        m = st.n if st.closed else st.n - 1
        for i in range(m):
            a, b = st.p[i], st.p[(i + 1) % st.n]
            idx = len(segs)
            segs.append((si, i, a, b))
            x0, x1 = sorted((a[0], b[0]))
            y0, y1 = sorted((a[1], b[1]))
            for gx in range(int(math.floor(x0 / cell)), int(math.floor(x1 / cell)) + 1):
                for gy in range(int(math.floor(y0 / cell)), int(math.floor(y1 / cell)) + 1):
                    grid.setdefault((gx, gy), []).append(idx)
    found = []
    seen = set()
    for bucket in grid.values():
        for x in range(len(bucket)):
            for y in range(x + 1, len(bucket)):
                i, j = bucket[x], bucket[y]
                if (i, j) in seen:
                    continue
                seen.add((i, j))
                sa, ia, a1, a2 = segs[i]
                sb, ib, b1, b2 = segs[j]
                if sa == sb:
                    n = strands[sa].n
                    d = abs(ia - ib)
                    if strands[sa].closed:
                        d = min(d, n - d)
                    if d < 8:
                        continue
                hit = seg_intersect(a1, a2, b1, b2)
                if hit:
                    pt = lerp(a1, a2, hit[0])
                    if any(norm(sub(pt, f[4])) < 0.5 for f in found):
                        continue
                    found.append((sa, ia + hit[0], sb, ib + hit[1], pt))
    return found


def assign_over(strands, crossings):
    """Alternating over/under: each pass gets True (over) or False (under)."""
    passes = []  # (strand, s, crossing index)
    for ci, (sa, ta, sb, tb, _) in enumerate(crossings):
        passes.append((sa, ta, ci))
        passes.append((sb, tb, ci))
    adj = [[] for _ in passes]
    for k in range(0, len(passes), 2):
        adj[k].append(k + 1)
        adj[k + 1].append(k)
    for si, st in enumerate(strands):
        mine = sorted((p[1], k) for k, p in enumerate(passes) if p[0] == si)
        pairs = list(zip(mine, mine[1:]))
        if st.closed and len(mine) > 1:
            pairs.append((mine[-1], mine[0]))
        for (_, a), (_, b) in pairs:
            adj[a].append(b)
            adj[b].append(a)
    label = [None] * len(passes)
    for start in range(len(passes)):
        if label[start] is not None:
            continue
        label[start] = True
        stack = [start]
        while stack:
            k = stack.pop()
            for j in adj[k]:
                if label[j] is None:
                    label[j] = not label[k]
                    stack.append(j)
                elif label[j] == label[k]:
                    raise ValueError("no alternating weave for this diagram")
    return passes, label


def weave(strands, w, e, g, flip=False):
    """Band outlines for the strands: {colour: [polygon, ...]} (dark rims under INK).

    w: band width; e: rim width; g: gap between an over band and the cut under band."""
    h = w / 2.0
    crossings = find_crossings(strands)
    passes, over = assign_over(strands, crossings)
    if flip:
        over = [not o for o in over]
    out = {INK: []}
    win = int(3.5 * w / STEP) + 10
    for si, st in enumerate(strands):
        unders = sorted(
            (p[1], k) for k, p in enumerate(passes) if p[0] == si and not over[k])
        for half, cut, colour in ((h, h + g, INK), (h - e, h + g + e, st.color)):
            left, right = st.offset(half), st.offset(-half)
            polys = out.setdefault(colour, [])
            if not unders:
                if st.closed:
                    polys.append(left)
                    polys.append(list(reversed(right)))
                else:
                    polys.append(_open_piece(st, left, right, half, e, 0.0, st.n - 1.0,
                                             (st.caps[0], st.caps[1]), colour != INK))
                continue
            cuts = []
            for s_u, k in unders:
                mate = passes[k ^ 1]
                o = strands[mate[0]]
                lo = [_cut_params(st, q, s_u, o, mate[1], cut, win) for q in (left, right)]
                cuts.append(lo)  # [(before, after) for left, (before, after) for right]
            m = len(unders)
            if st.closed:
                for j in range(m):
                    (la0, la1), (ra0, ra1) = cuts[j]
                    (lb0, lb1), (rb0, rb1) = cuts[(j + 1) % m]
                    if j + 1 == m:
                        lb0 += st.n
                        rb0 += st.n
                    polys.append(_piece(st, left, right, la1, lb0, ra1, rb0))
            else:
                (l0, _), (r0, _) = cuts[0]
                polys.append(_open_piece(st, left, right, half, e, 0.0, None,
                                         (st.caps[0], None), colour != INK, l0, r0))
                for j in range(m - 1):
                    (la0, la1), (ra0, ra1) = cuts[j]
                    (lb0, lb1), (rb0, rb1) = cuts[j + 1]
                    polys.append(_piece(st, left, right, la1, lb0, ra1, rb0))
                (_, l1), (_, r1) = cuts[-1]
                polys.append(_open_piece(st, left, right, half, e, None, st.n - 1.0,
                                         (None, st.caps[1]), colour != INK, l1, r1))
    return out


def _cut_params(st, q, s_u, o, s_o, cut, win):
    """Where side polyline q of strand st, near index s_u, meets the over strand's edges
    offset by +-cut: the last such index before s_u and the first after it."""
    hits = []
    base = int(math.floor(s_u))
    for d in (cut, -cut):
        oq = o.offset(d)
        ob = int(math.floor(s_o))
        oseg = []
        for k in range(ob - win, ob + win):
            if not o.closed and (k < 0 or k + 1 >= o.n):
                continue
            oseg.append((oq[k % o.n], oq[(k + 1) % o.n]))
        for k in range(base - win, base + win):
            if not st.closed and (k < 0 or k + 1 >= st.n):
                continue
            a, b = q[k % st.n], q[(k + 1) % st.n]
            for c, dd in oseg:
                hit = seg_intersect(a, b, c, dd)
                if hit:
                    hits.append(k + hit[0])
    before = [x for x in hits if x < s_u]
    after = [x for x in hits if x > s_u]
    if not before or not after:
        raise ValueError("cut not found near index %.1f" % s_u)
    return max(before), min(after)


def _piece(st, left, right, la, lb, ra, rb):
    while lb <= la:
        lb += st.n
    while rb <= ra:
        rb += st.n
    return st.span(left, la, lb) + list(reversed(st.span(right, ra, rb)))


def _open_piece(st, left, right, half, e, s0, s1, caps, inner, l0=None, r0=None):
    """A piece of an open strand that reaches one or both of its ends."""
    la = lb = ra = rb = None
    if s0 is not None:
        inset = (e / STEP) if (inner and caps[0] == "flat") else 0.0
        la = ra = s0 + inset
    else:
        la, ra = l0, r0
    if s1 is not None:
        inset = (e / STEP) if (inner and caps[1] == "flat") else 0.0
        lb = rb = s1 - inset
    else:
        lb, rb = l0, r0
    poly = st.span(left, la, lb)
    if s1 is not None and caps[1] == "round":
        poly += _round_cap(st.p[-1], st.tout[-1], half, True)
    poly += list(reversed(st.span(right, ra, rb)))
    if s0 is not None and caps[0] == "round":
        poly += _round_cap(st.p[0], st.tin[0], half, False)
    return poly


def _round_cap(c, t, r, end):
    n = (-t[1], t[0])
    pts = []
    for i in range(1, 24):
        a = math.pi * i / 24
        if end:  # from the left side, round the front, to the right side
            v = add(mul(n, math.cos(a) * r), mul(t, math.sin(a) * r))
        else:
            v = add(mul(n, -math.cos(a) * r), mul(t, -math.sin(a) * r))
        pts.append(add(c, v))
    return pts


# ----------------------------------------------------------------------------- paths

def fit(poly, corner_deg=22.0, max_turn=28.0, max_len=14.0):
    """A closed polygon (dense) as smooth cubic Bezier path data, sharp where it turns."""
    pts = []
    for p in poly:
        if not pts or norm(sub(p, pts[-1])) > 0.04:
            pts.append(p)
    if len(pts) > 2 and norm(sub(pts[0], pts[-1])) <= 0.04:
        pts.pop()
    n = len(pts)
    if n < 3:
        return ""
    dirs = [unit(sub(pts[(i + 1) % n], pts[i])) for i in range(n)]
    corner = []
    for i in range(n):
        a, b = dirs[i - 1], dirs[i]
        corner.append(dot(a, b) < math.cos(math.radians(corner_deg)))
    if not any(corner):
        # a smooth loop: key points by turning and length
        keys = _keys(pts, list(range(n)) + [0], max_turn, max_len)
        tang = {}
        for k in keys:
            tang[k] = unit(sub(pts[(k + 2) % n], pts[k - 2]))
        d = "M" + pt(pts[keys[0]])
        for a, b in zip(keys, keys[1:]):
            d += _cubic(pts, a, b, n, tang[a], tang[b])
        return d + "Z"
    start = corner.index(True)
    order = [(start + i) % n for i in range(n)] + [start]
    runs, cur = [], [order[0]]
    for idx in order[1:]:
        cur.append(idx)
        if corner[idx]:
            runs.append(cur)
            cur = [idx]
    d = "M" + pt(pts[start])
    for run in runs:
        if len(run) == 2:
            d += "L" + pt(pts[run[1]])
            continue
        # straight run? (all directions equal)
        first = dirs[run[0]]
        if all(dot(dirs[i], first) > 0.99995 for i in run[:-1]):
            d += "L" + pt(pts[run[-1]])
            continue
        keys = _keys(pts, run, max_turn, max_len)
        for a, b in zip(keys, keys[1:]):
            ta = _tangent(pts, run, a, dirs)
            tb = _tangent(pts, run, b, dirs)
            d += _cubic(pts, a, b, n, ta, tb)
    return d + "Z"


def _keys(pts, run, max_turn, max_len):
    n = len(pts)
    keys = [run[0]]
    turn = 0.0
    length = 0.0
    prev_dir = None
    for j in range(1, len(run)):
        a, b = pts[run[j - 1]], pts[run[j]]
        dv = unit(sub(b, a))
        length += norm(sub(b, a))
        if prev_dir is not None:
            turn += abs(math.degrees(math.atan2(cross(prev_dir, dv), dot(prev_dir, dv))))
        prev_dir = dv
        if j == len(run) - 1:
            break
        if turn > max_turn or length > max_len:
            keys.append(run[j])
            turn = 0.0
            length = 0.0
    # avoid a tiny last segment
    if len(keys) > 1 and length < 0.3 * max_len and turn < 0.3 * max_turn:
        keys.pop()
    keys.append(run[-1])
    return keys


def _tangent(pts, run, k, dirs):
    """The tangent at key point k of a run: one-sided at the run's ends."""
    pos = len(run) - 1 if k == run[-1] else run.index(k)
    if pos == 0:
        return unit(sub(pts[run[min(len(run) - 1, 2)]], pts[run[0]]))
    if pos == len(run) - 1:
        return unit(sub(pts[run[-1]], pts[run[max(0, len(run) - 3)]]))
    return unit(sub(pts[run[min(len(run) - 1, pos + 2)]], pts[run[max(0, pos - 2)]]))


def _cubic(pts, a, b, n, ta, tb):
    length = 0.0
    i = a
    while i != b:
        j = (i + 1) % n
        length += norm(sub(pts[j], pts[i]))
        i = j
    h = length / 3.0
    c1 = add(pts[a], mul(ta, h))
    c2 = sub(pts[b], mul(tb, h))
    return "C" + pt(c1) + " " + pt(c2) + " " + pt(pts[b])


def circle_poly(c, r, n=360):
    """A dense circle polygon, counter-clockwise on the page (a hole) if r < 0."""
    sgn = 1 if r > 0 else -1
    return [add(c, polar(abs(r), sgn * 360.0 * i / n)) for i in range(n)]


def svg(comment, layers):
    """layers: [(colour, path data)] in painting order."""
    return svg_doc(comment, [path_element(c, d) for c, d in layers if d])


def merge(*groups):
    """Joins {colour: [polygon]} dicts, keeping INK first, then GREEN, then GOLD."""
    out = {}
    for gr in groups:
        for c, polys in gr.items():
            out.setdefault(c, []).extend(polys)
    order = [INK, GREEN, GOLD]
    return [(c, out[c]) for c in order if c in out] + \
           [(c, p) for c, p in out.items() if c not in order]


def normalise(layers, radius=46.0, centre=(CX, CY)):
    """Scales the drawing about `centre` so its farthest ink is `radius` away."""
    far = max(norm(sub(p, centre)) for _, polys in layers for poly in polys for p in poly)
    s = radius / far
    return [(c, [[add(centre, mul(sub(p, centre), s)) for p in poly] for poly in polys])
            for c, polys in layers], s


def to_paths(layers):
    return [(c, "".join(fit(p) for p in polys)) for c, polys in layers]


def centred(f):
    return lambda t: add((CX, CY), f(t))


# ----------------------------------------------------------------------------- motifs

def lobe_strokes(n, d, R, up=True):
    """n arcs of circles (centres d from the middle, radius R), each running on its inner
    side from one pointed tip to the next: n = 3 is the triquetra."""
    base = -90.0 if up else 90.0
    angs = [base - 180.0 / n + 360.0 * k / n for k in range(n)]
    cs = [add((CX, CY), polar(d, a)) for a in angs]

    def tip(ca, cb):
        m = lerp(ca, cb, 0.5)
        dd = norm(sub(cb, ca))
        hl = math.sqrt(R * R - dd * dd / 4.0)
        u = unit((-(cb[1] - ca[1]), cb[0] - ca[0]))
        p1, p2 = add(m, mul(u, hl)), sub(m, mul(u, hl))
        mid = (CX, CY)
        return p1 if norm(sub(p1, mid)) > norm(sub(p2, mid)) else p2

    strokes = []
    for k in range(n):
        c = cs[k]
        ta = tip(cs[k - 1], c)
        tb = tip(c, cs[(k + 1) % n])
        a0 = math.degrees(math.atan2(ta[1] - c[1], ta[0] - c[0]))
        a1 = math.degrees(math.atan2(tb[1] - c[1], tb[0] - c[0]))
        ao = math.degrees(math.atan2(CY - c[1], CX - c[0]))
        span = ccw_span(a0, a1)
        if ccw_span(a0, ao) < span:
            strokes.append(arc_pts(c, R, a0, a0 + span))
        else:
            strokes.append(arc_pts(c, R, a0, a0 - (360.0 - span)))
    return strokes


def boss(c, r, e):
    """A gold pellet with a dark rim."""
    return {INK: [circle_poly(c, r + e)], GOLD: [circle_poly(c, r)]}


def m_bead():
    # optical size: a heavy ring round a pellet, nothing finer than a twentieth of the box
    c = (CX, CY)
    return merge({INK: [circle_poly(c, 46.0), circle_poly(c, -20.0)],
                  GREEN: [circle_poly(c, 41.0), circle_poly(c, -25.0)]},
                 boss(c, 10.0, 5.0))


def stadium(cx, cy, half, r, vertical=False):
    """A closed stadium centreline (straight sides, round ends)."""
    pts = []
    for i in range(720):
        a = 360.0 * i / 720
        x0 = half if math.cos(math.radians(a)) >= 0 else -half
        p = add((x0, 0.0), polar(r, a))
        if vertical:
            p = (p[1], p[0])
        pts.append(add((cx, cy), p))
    pts.append(pts[0])
    return pts


def m_solomon():
    # long loops, so that they cross on their straight runs, well clear of the bends
    a = Strand([stadium(CX, CY, 25.0, 14.5)], GREEN)
    b = Strand([stadium(CX, CY, 25.0, 14.5, vertical=True)], GOLD)
    return merge(weave([a, b], w=13.0, e=2.8, g=2.4))


def m_triquetra():
    st = Strand(lobe_strokes(3, 20.0, 31.0), GREEN)
    return merge(weave([st], w=11.5, e=2.4, g=2.1))


def volute(centre, r_out, pitch, r_in, start_deg, clockwise=True):
    """An Archimedean spiral about `centre`, from radius r_out at angle start_deg winding
    inward by `pitch` a turn, to radius r_in."""
    turn = 2.0 * math.pi
    phi_end = (r_out - r_in) / pitch * turn
    sgn = 1.0 if clockwise else -1.0  # clockwise on the page: angle grows (y is down)
    return sample(lambda f: add(centre, polar(r_out - pitch * f / turn,
                                              start_deg + sgn * math.degrees(f))),
                  0.0, phi_end, 3000)


def m_triskele():
    w, e, g = 7.0, 1.6, 1.6
    h = w / 2.0
    rb = 9.0      # the central boss
    rs = 25.0     # spiral centres, from the middle
    r_out = 18.5  # outer turn: passes 6.5 from the middle, inside the boss's cut, so the
    #               three arms leave the boss well clear of each other
    eye = 1.4     # a gold pellet in each spiral's eye, echoing the boss
    r_in = eye + e + g + h  # the spiral stops a gap short of its pellet
    out = {}
    for k in range(3):
        ang = -90.0 + 120.0 * k
        c = add((CX, CY), polar(rs, ang))
        arm = volute(c, r_out, w + 1.8, r_in, ang + 180.0)
        st = Strand([arm], GREEN, closed=False, caps=("flat", "flat"))
        for half, cut, colour in ((h, rb + e + g, INK), (h - e, rb + e + g + e, GREEN)):
            left, right = st.offset(half), st.offset(-half)
            l0 = _leave_circle(st, left, (CX, CY), cut)
            r0 = _leave_circle(st, right, (CX, CY), cut)
            piece = _open_piece(st, left, right, half, e, None, st.n - 1.0, (None, "flat"),
                                colour != INK, l0, r0)
            # the cut follows the boss's circle, not a chord across it
            piece += _arc_between(piece[-1], piece[0], (CX, CY), cut)
            out.setdefault(colour, []).append(piece)
        out = merge_dict(out, boss(c, eye, e))
    return merge(out, boss((CX, CY), rb, e))


def _arc_between(p, q, c, r, step=4.0):
    """Points on the circle (c, r) strictly between p and q (both on it), the short way."""
    a0 = math.degrees(math.atan2(p[1] - c[1], p[0] - c[0]))
    a1 = math.degrees(math.atan2(q[1] - c[1], q[0] - c[0]))
    d = (a1 - a0 + 180.0) % 360.0 - 180.0
    n = int(abs(d) / step)
    return [add(c, polar(r, a0 + d * i / (n + 1))) for i in range(1, n + 1)]


def merge_dict(a, b):
    for c, polys in b.items():
        a.setdefault(c, []).extend(polys)
    return a


def _leave_circle(st, q, c, r):
    """The fractional index where polyline q leaves the circle (c, r) for good (the last
    exit in the strand's first third)."""
    found = None
    for k in range(st.n // 3):
        a, b = norm(sub(q[k], c)), norm(sub(q[k + 1], c))
        if a <= r < b:
            found = k + (r - a) / (b - a)
    if found is None:
        raise ValueError("never leaves the circle")
    return found


def rosette_strand(k, n, R, A, colour, phase=-90.0, samples=6000):
    """z = e^(ikt) (R + A cos nt): n lobes, going k times round the middle."""
    return Strand([sample(centred(lambda t: polar(R + A * math.cos(n * t),
                                                  math.degrees(k * t) + phase)),
                          0, 2 * math.pi, samples)], colour)


def m_quatrefoil():
    return merge(weave([rosette_strand(3, 4, 28.0, 14.0, GREEN)], w=9.0, e=2.0, g=1.8))


def m_ring():
    # a three-strand plait round a circle: r = R + A cos(n t + 120 j), j = 0, 1, 2
    R, A, n = 33.0, 9.0, 4
    strands = []
    for j, colour in enumerate((GREEN, GOLD, GREEN)):
        ph = 2.0 * math.pi * j / 3.0
        strands.append(Strand([sample(centred(
            lambda t, ph=ph: polar(R + A * math.cos(n * t + ph), math.degrees(t))),
            0, 2 * math.pi, 4000)], colour))
    return merge(weave(strands, w=7.2, e=1.55, g=1.45))


def m_cross():
    knot = Strand(lobe_strokes(4, 22.0, 30.0), GREEN)
    ring = Strand([sample(centred(lambda t: polar(28.5, t)), 0, 360, 2000)], GOLD)
    return merge(weave([knot, ring], w=7.0, e=1.5, g=1.5))


def m_rosette():
    return merge(weave([rosette_strand(3, 8, 30.0, 13.0, GREEN)], w=6.2, e=1.5, g=1.4))


MOTIFS = [
    # (file, comment, builder, min, max, anchor or None)
    ("bead", "Celtic bead: a green ring round a gold pellet (small filler)",
     m_bead, 3, 6, None),
    ("solomon", "Solomon's knot: two interlaced loops, green and gold",
     m_solomon, 6, 9, None),
    ("triquetra", "Celtic triquetra: one green band in three pointed lobes, over-under interlaced",
     m_triquetra, 9, 13, None),
    ("quatrefoil", "Four-lobed Celtic knot: one green band in four round loops, interlaced",
     m_quatrefoil, 13, 18, None),
    ("triskele", "Celtic triskele: three green spiral arms round a gold boss",
     m_triskele, 18, 24, None),
    ("ring", "Celtic interlaced ring: three bands, two green and one gold, plaited round a circle",
     m_ring, 24, 30, None),
    ("cross", "Knotted cross in a circle: four pointed green lobes woven through a gold ring",
     m_cross, 30, 37, None),
    ("rosette", "Circular Celtic knot: one green band in eight loops round a star (feature)",
     m_rosette, 37, 48, None),
]


def main():
    def drawn():
        for name, comment, build, lo, hi, anchor in MOTIFS:
            layers, scale = normalise(build())
            if abs(scale - 1.0) > 0.08:
                print("note: %s scaled by %.3f to fit" % (name, scale))
            yield name, svg(comment, to_paths(layers)), lo, hi, anchor

    publish(ROOT, "celtic", "Interlaced knots, rings and spirals in deep green and gold",
            "#1d4f30", INK, CREAM, drawn(), motif_rows=False)


if __name__ == "__main__":
    main()
