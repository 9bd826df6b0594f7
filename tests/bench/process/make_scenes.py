#!/usr/bin/env python3
"""Writes the scenes scripts/bench --process times as whole `flourish` runs (Python 3
standard library; outputs committed, byte-identical on a rerun):

  fill-floral.json      10,000-element fill, floral, 3000 x 3000, radius 4-30
  dense-fill.json       fill bounded at 100,000, radius 2-12, 4096 x 4096
  along-curve.json      the bench's 50-point wandering curve on 2048 x 2048, sample distance 1
  spiral.svg            a guide: an Archimedean spiral about 26,000 units long
  spiral.settings.json  ~1,000 elements of one floral motif along it
  spiral-scatter.svg    the same spiral and motif for Inkscape's Scatter (pathscatter.py)
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MASK = (1 << 64) - 1


class SplitMix:
    """tests/support/splitmix.hpp, so that the curve is the C++ benchmark's."""

    def __init__(self, seed):
        self.state = seed

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def uniform(self, lo=0.0, hi=1.0):
        return lo + (hi - lo) * ((self.next() >> 11) * 2.0**-53)


def wandering_curve(count, seed, canvas=2048.0):
    rng = SplitMix(seed)
    margin = 120.0
    points = [(canvas * 0.2, canvas * 0.5)]
    heading = rng.uniform(-0.5, 0.5)
    while len(points) < count:
        step = rng.uniform(150.0, 300.0)
        heading += rng.uniform(-0.8, 0.8)
        x, y = points[-1]
        nx, ny = x + step * math.cos(heading), y + step * math.sin(heading)
        if nx < margin or ny < margin or nx > canvas - margin or ny > canvas - margin:
            heading = math.atan2(canvas / 2 - y, canvas / 2 - x) + rng.uniform(-0.6, 0.6)
            nx, ny = x + step * math.cos(heading), y + step * math.sin(heading)
        points.append((nx, ny))
    return [[round(x, 6), round(y, 6)] for x, y in points]


def write(name, text):
    with open(os.path.join(HERE, name), "w", encoding="utf-8") as out:
        out.write(text)


def scene(obj):
    return json.dumps(obj, indent=2) + "\n"


def spiral_path(turns=10.63, gap=62.0, inner=60.0, centre=(800.0, 800.0), steps_per_turn=16):
    """r = inner + gap * theta / 2pi as cubic Beziers (Hermite to Bezier, a small step each)."""
    def point(t):
        r = inner + gap * t / (2 * math.pi)
        return centre[0] + r * math.cos(t), centre[1] + r * math.sin(t)

    def derivative(t):
        r = inner + gap * t / (2 * math.pi)
        dr = gap / (2 * math.pi)
        return (dr * math.cos(t) - r * math.sin(t), dr * math.sin(t) + r * math.cos(t))

    n = int(turns * steps_per_turn)
    h = turns * 2 * math.pi / n
    x, y = point(0.0)
    d = [f"M {x:.3f} {y:.3f}"]
    length = 0.0
    for i in range(n):
        t0, t1 = i * h, (i + 1) * h
        p0, p1 = point(t0), point(t1)
        d0, d1 = derivative(t0), derivative(t1)
        c1 = (p0[0] + d0[0] * h / 3, p0[1] + d0[1] * h / 3)
        c2 = (p1[0] - d1[0] * h / 3, p1[1] - d1[1] * h / 3)
        d.append(f"C {c1[0]:.3f} {c1[1]:.3f} {c2[0]:.3f} {c2[1]:.3f} {p1[0]:.3f} {p1[1]:.3f}")
        for k in range(8):  # the length, for the docstring's claim
            a, b = point(t0 + h * k / 8), point(t0 + h * (k + 1) / 8)
            length += math.hypot(b[0] - a[0], b[1] - a[1])
    return " ".join(d), length


def main():
    write("fill-floral.json", scene({
        "flourish": 1, "canvas": {"width": 3000, "height": 3000},
        "seeding": {"mode": "fill", "scatter_count": 10000},
        "radius": {"min": 4, "max": 30}, "style": "floral"}))
    write("dense-fill.json", scene({
        "flourish": 1, "canvas": {"width": 4096, "height": 4096},
        "seeding": {"mode": "fill", "scatter_count": 100000},
        "radius": {"min": 2, "max": 12}, "style": "floral"}))
    write("along-curve.json", scene({
        "flourish": 1, "seed": 7, "canvas": {"width": 2048, "height": 2048},
        "curves": [{"points": wandering_curve(50, 2007)}],
        "seeding": {"sample_distance": 1}, "radius": {"min": 2, "max": 40}}))
    d, length = spiral_path()
    write("spiral.svg", (
        '<svg xmlns="http://www.w3.org/2000/svg" '
        'xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
        'width="1600" height="1600" viewBox="0 0 1600 1600">\n'
        f'  <!-- an Archimedean spiral, {length:.0f} units long -->\n'
        '  <g inkscape:groupmode="layer" inkscape:label="curves">\n'
        f'    <path id="spiral" d="{d}" fill="none" stroke="#2b2b2b" stroke-width="2"/>\n'
        '  </g>\n</svg>\n'))
    write("spiral.settings.json", scene({
        "flourish": 1, "seeding": {"sample_distance": 26},
        "radius": {"min": 3, "max": 14},
        "motifs": {"list": [{"file": "floral/leaf.svg", "min": 3, "max": 14,
                             "anchor": [0.5, 1]}]}}))
    # The same spiral with the same leaf as a group, for Inkscape's own Scatter extension
    # (Extensions > Generate from Path > Scatter): clones of the leaf along the path.
    leaf = open(os.path.join(HERE, "..", "..", "..", "motifs", "floral", "leaf.svg")).read()
    body = leaf[leaf.index(">") + 1:leaf.rindex("</svg>")]
    write("spiral-scatter.svg", (
        '<svg xmlns="http://www.w3.org/2000/svg" width="1600" height="1600" '
        'viewBox="0 0 1600 1600">\n'
        f'  <path id="spiral" d="{d}" fill="none" stroke="#2b2b2b" stroke-width="2"/>\n'
        f'  <g id="leaf" transform="rotate(90) scale(0.16)">{body}</g>\n</svg>\n'))


if __name__ == "__main__":
    main()
