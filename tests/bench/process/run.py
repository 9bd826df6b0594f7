#!/usr/bin/env python3
"""Times whole `flourish` processes on the scenes beside this file (make_scenes.py), the
median of several runs, with peak memory and output size; with a second binary, the same
runs of it side by side (interleaved, so that a slow minute of the machine slows both) and
the ratio. Used by `scripts/bench --process [--against REV]`.

    run.py FLOURISH [BEFORE] [--runs N]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def case_list(out):
    s = lambda name: os.path.join(HERE, name)
    return [
        ("start-up (--version)", ["--version"], None),
        ("fill, floral, 3000², r 4–30, layout", ["layout", s("fill-floral.json")], None),
        ("… its layout --json", ["layout", s("fill-floral.json"), "--json"], None),
        ("… rendered to PDF", ["render", s("fill-floral.json"), "-o", out + ".pdf"], out + ".pdf"),
        ("… rendered to SVG", ["render", s("fill-floral.json"), "-o", out + ".svg"], out + ".svg"),
        ("dense fill, 100k, r 2–12, 4096², layout", ["layout", s("dense-fill.json")], None),
        ("along curve, 50 points, 2048², sample distance 1, layout",
         ["layout", s("along-curve.json")], None),
        ("spiral guide, 26,000 units, ~1,000 leaves, SVG",
         ["render", s("spiral.svg"), "--scene", s("spiral.settings.json"), "-o", out + "-s.svg"],
         out + "-s.svg"),
    ]


def run_once(binary, args):
    start = time.perf_counter()
    proc = subprocess.Popen([binary] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    elapsed = time.perf_counter() - start
    if status != 0:
        sys.exit(f"run.py: {binary} {' '.join(args)} failed (status {status})")
    return elapsed, usage.ru_maxrss  # seconds, KiB


def measure(binaries, args, output, runs):
    times = [[] for _ in binaries]
    peaks = [0 for _ in binaries]
    sizes = [None for _ in binaries]
    for _ in range(runs):
        for i, b in enumerate(binaries):
            t, rss = run_once(b, args)
            times[i].append(t)
            peaks[i] = max(peaks[i], rss)
            if output:
                sizes[i] = os.path.getsize(output)
    return [statistics.median(t) for t in times], peaks, sizes


PATHSCATTER = "/usr/share/inkscape/extensions/pathscatter.py"


def pathscatter_row(flourish, runs):
    """Inkscape's own Scatter extension on the same spiral and leaf, side by side with
    flourish's spiral case, when Inkscape (with its Python, /usr/bin/python3) is there."""
    if not os.path.exists(PATHSCATTER):
        print("\n(Inkscape's pathscatter.py not installed: no comparison with it)")
        return
    here = os.path.dirname(PATHSCATTER)
    scatter = ["/usr/bin/python3", PATHSCATTER, "--id=spiral",
               "--id=leaf", "--copymode=clone", "--space=9.5",
               os.path.join(HERE, "spiral-scatter.svg")]
    ours = ["render", os.path.join(HERE, "spiral.svg"), "--scene",
            os.path.join(HERE, "spiral.settings.json")]
    theirs, mine = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(runs):
            start = time.perf_counter()
            out = subprocess.run(scatter, cwd=here, capture_output=True)
            theirs.append(time.perf_counter() - start)
            if out.returncode != 0:
                print(f"\n(pathscatter.py failed: {out.stderr.decode()[-300:]})")
                return
            clones = out.stdout.count(b"<use")
            t, _ = run_once(flourish, ours + ["-o", os.path.join(tmp, "s.svg")])
            mine.append(t)
    a, b = statistics.median(theirs), statistics.median(mine)
    print(f"\nInkscape's Scatter (pathscatter.py, {clones} clones of the leaf, no collision "
          f"handling) on the spiral: {a * 1000:.0f} ms; flourish's spiral case: "
          f"{b * 1000:.0f} ms; {a / b:.1f}x faster")


EXAMPLES = os.path.join(HERE, "..", "..", "..", "examples")


def cut_rows(flourish, runs):
    """flourish cut on every example (as the README runs them) and on the 10,000-element
    floral fill: the current binary alone (the cut is new, there is nothing before it)."""
    cases = []
    for name in sorted(os.listdir(EXAMPLES)):
        path = os.path.join(EXAMPLES, name)
        if name.endswith(".json") and ".settings." not in name:
            cases.append((name, ["cut", path]))
        elif name.endswith(".svg"):
            settings = os.path.join(EXAMPLES, name[:-4] + ".settings.json")
            cases.append((name, ["cut", path, "--scene", settings]))
    cases.append(("fill, floral, 3000², r 4–30 (~10,000 elements)",
                  ["cut", os.path.join(HERE, "fill-floral.json")]))
    print("\n| cut | time | peak |\n|---|---|---|")
    total = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cut.svg")
        for name, args in cases:
            medians, peaks, _ = measure([flourish], args + ["-o", out], None, runs)
            if name.endswith((".json", ".svg")):
                total += medians[0]
            print(f"| {name} | {medians[0] * 1000:.0f} ms | {peaks[0] / 1024:.0f} MB |", flush=True)
    print(f"| every example, in all | {total * 1000:.0f} ms | |")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("flourish")
    parser.add_argument("before", nargs="?")
    parser.add_argument("--runs", type=int, default=5)
    a = parser.parse_args()
    binaries = [a.flourish] + ([a.before] if a.before else [])
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        head = "| case | now | peak | size |" + (" before | peak | size | now ÷ before |" if a.before else "")
        print(head)
        print("|" + "---|" * (head.count("|") - 1))
        for name, args, output in case_list(out):
            medians, peaks, sizes = measure(binaries, args, output, a.runs)
            cells = []
            for m, p, z in zip(medians, peaks, sizes):
                cells += [f"{m * 1000:.0f} ms", f"{p / 1024:.0f} MB",
                          "" if z is None else f"{z / 1e6:.2f} MB"]
            if a.before:
                cells.append(f"{medians[0] / medians[1]:.2f}")
            print(f"| {name} | " + " | ".join(cells) + " |", flush=True)
    print(f"\n(median of {a.runs} whole-process runs each, interleaved; peak = max RSS)")
    pathscatter_row(a.flourish, a.runs)
    cut_rows(a.flourish, a.runs)


if __name__ == "__main__":
    main()
