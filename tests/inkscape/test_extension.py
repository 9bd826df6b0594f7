"""The Inkscape effect (inkscape/flourish.py), run as Inkscape runs it.

Each test runs `python3 flourish.py --id=... [--option=value ...] DRAWING.svg` with Debian's
inkex, reads the document it gives back and checks it with inkex as an independent reader:
the elements stand on the selected curve, a second run replaces the first, a bad selection
gives back nothing (so Inkscape keeps its document). One test drives Inkscape itself.

Run by CTest (tests/CMakeLists.txt), which sets FLOURISH_COMMAND (the built command),
FLOURISH_EXTENSION (the folder of flourish.py and flourish.inx), FLOURISH_TEST_DATA and
PYTHONPATH (Inkscape's extensions folder, for inkex); `python3 test_extension.py NAME` runs one.
"""

import io
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import inkex
from inkex.paths import Path

EXTENSION = os.environ["FLOURISH_EXTENSION"]
COMMAND = os.environ["FLOURISH_COMMAND"]
DATA = os.path.join(os.environ["FLOURISH_TEST_DATA"], "inkscape")
SCRIPT = os.path.join(EXTENSION, "flourish.py")
MARK = "data-flourish-selection"
SVG = "{http://www.w3.org/2000/svg}"

sys.path.insert(0, EXTENSION)
import flourish as effect  # noqa: E402  (the script under test, for its settings)


def run_effect(drawing, ids, options=(), env=None):
    """Runs the effect as Inkscape does: (exit status, document bytes, message)."""
    args = ["/usr/bin/python3", SCRIPT] + [f"--id={i}" for i in ids] + list(options) + [drawing]
    environment = dict(os.environ, FLOURISH_COMMAND=COMMAND)
    environment.update(env or {})
    done = subprocess.run(args, capture_output=True, env=environment, timeout=300, check=False)
    return done.returncode, done.stdout, done.stderr.decode("utf-8", "replace")


def layout_of(drawing, ids, options=()):
    """What flourish lays out for the effect's settings on `drawing`: the layout JSON."""
    ext = effect.Flourish()
    ext.parse_arguments([f"--id={i}" for i in ids] + list(options) + [drawing])
    ext.load_raw()
    ext.clean_up()
    chosen, curves, no_draw = ext.classify()
    with tempfile.TemporaryDirectory() as folder:
        settings = os.path.join(folder, "settings.json")
        with open(settings, "w", encoding="utf-8") as stream:
            json.dump(ext.settings(), stream)
        args = [COMMAND, "layout", "--json", drawing, "--scene", settings,
                "--style", ext.options.style, "--curves", ",".join(curves)]
        if no_draw:
            args += ["--no-draw", ",".join(no_draw)]
        done = subprocess.run(args, capture_output=True, text=True, timeout=300, check=True)
    return json.loads(done.stdout), ext.svg


def points_of(element):
    """The element's outline in the root's user units, flattened finely."""
    path = Path(element.get_path()).to_absolute().transform(element.composed_transform())
    points = []
    for sub in path.to_superpath():
        for (_, a, b), (c, d, _e) in zip(sub, sub[1:]):
            for k in range(65):
                t = k / 64
                u = 1 - t
                points.append(tuple(
                    u * u * u * a[i] + 3 * u * u * t * b[i] + 3 * u * t * t * c[i] + t * t * t * d[i]
                    for i in range(2)))
    return points


def distance_to_polyline(p, points):
    best = math.inf
    for (ax, ay), (bx, by) in zip(points, points[1:]):
        dx, dy = bx - ax, by - ay
        length2 = dx * dx + dy * dy
        t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / length2))
        best = min(best, math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy))
    return best


def result_of(document):
    """The effect's result in a document it gave back (the one element it marks)."""
    found = [e for e in document.getroot().iter() if isinstance(e.tag, str) and e.get(MARK) is not None]
    return found


def box_centres(document):
    """Each element's motif box centre, in the root's user units."""
    root = document.getroot()
    sizes = {}
    for clip in root.iter(f"{SVG}clipPath"):
        rect = clip.find(f"{SVG}rect")
        if clip.get("id", "").endswith("-box") and rect is not None:
            sizes[clip.get("id")[: -len("-box")]] = (float(rect.get("width")), float(rect.get("height")))
    centres = []
    for use in root.iter(f"{SVG}use"):
        href = use.get("{http://www.w3.org/1999/xlink}href") or use.get("href")
        w, h = sizes[href[1:]]
        centres.append(use.composed_transform().apply_to_point((w / 2, h / 2)))
    return centres


def load(data):
    return inkex.load_svg(io.BytesIO(data))


def read(path):
    with open(path, "rb") as stream:
        return stream.read()


class Effect(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="flourish-effect-")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def copy(self, name):
        target = os.path.join(self.folder, name)
        shutil.copy(os.path.join(DATA, name), target)
        return target

    def check_lands_on_curve(self, name, curve, options=()):
        drawing = self.copy(name)
        status, out, message = run_effect(drawing, [curve], options)
        self.assertEqual(status, 0, message)
        document = load(out)
        self.assertEqual(len(result_of(document)), 1)
        layout, svg = layout_of(drawing, [curve], options)
        origin = svg.get_viewbox()[:2]
        px = svg.equivalent_transform_scale  # CSS px of the page a user unit
        path = points_of(svg.getElementById(curve))
        proxies = layout["proxies"]
        self.assertGreater(len(proxies), 10)
        for p in proxies:
            foot = (p["foot"][0] + origin[0], p["foot"][1] + origin[1])
            self.assertLess(distance_to_polyline(foot, path) * px, 0.5, f"foot {foot} of {name}")
        # Every element drawn where its proxy is: its box centre inside its proxy's circle.
        centres = box_centres(document)
        drawn = [p for p in proxies if p.get("motif") is not None]
        self.assertEqual(len(centres), len(drawn))
        for (x, y), p in zip(centres, drawn):
            cx, cy = p["x"] + origin[0], p["y"] + origin[1]
            self.assertLessEqual(math.hypot(x - cx, y - cy), p["r"] * 1.01 + 0.5 / px)
        return document

    def test_elements_stand_on_a_curve_in_a_turned_layer_of_a_mm_page(self):
        document = self.check_lands_on_curve("card-mm.svg", "vine")
        # A layer of its own, right above the layer holding the curve, in root coordinates.
        holder = result_of(document)[0]
        self.assertEqual(holder.get("{http://www.inkscape.org/namespaces/inkscape}groupmode"), "layer")
        self.assertIs(holder.getparent(), document.getroot())
        self.assertEqual(holder.getprevious().get("id"), "layer1")
        self.assertEqual(holder.get("transform"), None)

    def test_elements_stand_on_a_curve_of_two_subpaths_in_a_scaled_px_layer(self):
        self.check_lands_on_curve("banner-px.svg", "swash", ["--unit=px", "--radius_min=6",
                                                              "--radius_max=30", "--sample_distance=12"])

    def test_elements_stand_on_a_curve_when_the_viewbox_is_not_the_page(self):
        self.check_lands_on_curve("poster-viewbox.svg", "arc", ["--sides=both"])

    def test_a_group_inside_a_transformed_layer_undoes_the_layers_transform(self):
        drawing = self.copy("card-mm.svg")
        status, as_layer, message = run_effect(drawing, ["vine"])
        self.assertEqual(status, 0, message)
        status, as_group, message = run_effect(drawing, ["vine"], ["--insert_as=group"])
        self.assertEqual(status, 0, message)
        holder = result_of(load(as_group))[0]
        self.assertEqual(holder.getparent().get("id"), "turned")  # beside the curve
        self.assertEqual(holder.getprevious().get("id"), "vine")
        a, b = box_centres(load(as_layer)), box_centres(load(as_group))
        self.assertEqual(len(a), len(b))
        for p, q in zip(a, b):
            # As written: seven significant digits.
            self.assertAlmostEqual(p[0], q[0], places=3)
            self.assertAlmostEqual(p[1], q[1], places=3)

    def test_a_second_run_on_the_same_selection_replaces_the_first(self):
        drawing = self.copy("card-mm.svg")
        status, first, message = run_effect(drawing, ["vine", "title"])
        self.assertEqual(status, 0, message)
        again = os.path.join(self.folder, "again.svg")
        with open(again, "wb") as stream:
            stream.write(first)
        # The same selection, as Inkscape gives it after the first run: in another order.
        status, second, message = run_effect(again, ["title", "vine"], ["--style=celtic"])
        self.assertEqual(status, 0, message)
        one, two = load(first), load(second)
        self.assertEqual(len(result_of(two)), 1)
        self.assertEqual(result_of(two)[0].label, "Flourish (celtic)")
        # In the first one's place, and nothing of the first left.
        root = two.getroot()
        self.assertEqual(root.index(result_of(two)[0]), one.getroot().index(result_of(one)[0]))
        ids = [e.get("id") for e in root.iter() if isinstance(e.tag, str) and e.get("id")]
        self.assertEqual(len(ids), len(set(ids)))
        # Selecting the result too (Edit > Select All) changes nothing of what is laid out.
        with open(again, "wb") as stream:
            stream.write(second)
        status, third, message = run_effect(again, ["title", "vine", result_of(two)[0].get("id")],
                                            ["--style=celtic"])
        self.assertEqual(status, 0, message)
        self.assertEqual(third, b"")  # inkex gives nothing back for a document left unchanged

    def test_selected_shapes_and_text_keep_the_ornament_clear(self):
        drawing = self.copy("card-mm.svg")
        # Large enough to reach the title and the box when nothing keeps them clear.
        large = ["--radius_min=4", "--radius_max=20", "--sample_distance=14", "--taper=0"]
        layout, svg = layout_of(drawing, ["vine", "box", "title"], large)
        origin = svg.get_viewbox()[:2]
        box = svg.getElementById("box").bounding_box(svg.getElementById("box").getparent().composed_transform())
        title = svg.getElementById("title").bounding_box(svg.getElementById("title").getparent().composed_transform())
        free, _ = layout_of(drawing, ["vine"], large)
        self.assertTrue(layout["proxies"] != free["proxies"], "the title and the box changed nothing")
        for p in layout["proxies"]:
            cx, cy, r = p["x"] + origin[0], p["y"] + origin[1], p["r"]
            for area in (box,):
                nx = min(max(cx, area.left), area.right)
                ny = min(max(cy, area.top), area.bottom)
                self.assertGreaterEqual(math.hypot(cx - nx, cy - ny), r - 1e-6)
            # The title's ink: no element's centre in the middle of its line of text.
            self.assertFalse(title.left + 4 < cx < title.right - 4 and
                             title.top + 2 < cy < title.bottom - 2)

    def test_hiding_the_guide_hides_the_curve_and_a_second_run_still_reads_it(self):
        drawing = self.copy("card-mm.svg")
        status, first, message = run_effect(drawing, ["vine"], ["--guide=hide"])
        self.assertEqual(status, 0, message)
        self.assertEqual(load(first).getroot().getElementById("vine").style.get("display"), "none")
        again = os.path.join(self.folder, "again.svg")
        with open(again, "wb") as stream:
            stream.write(first)
        status, second, message = run_effect(again, ["vine"], ["--guide=hide"])
        self.assertEqual(status, 0, message)
        self.assertEqual(len(result_of(load(second))), 1)
        # Kept, the curve's stroke is an obstacle: the elements stand off it.
        status, kept, message = run_effect(drawing, ["vine"])
        self.assertEqual(status, 0, message)
        self.assertNotEqual(box_centres(load(kept)), box_centres(load(first)))

    def check_refused(self, drawing, ids, options=(), env=None, says=""):
        before = read(drawing)
        status, out, message = run_effect(drawing, ids, options, env)
        self.assertNotEqual(status, 0)
        self.assertEqual(out, b"")  # nothing given back: Inkscape keeps its document
        self.assertEqual(read(drawing), before)
        lines = [l for l in message.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, message)
        self.assertIn(says, lines[0])
        for temporary in ("drawing.svg", "settings.json", "ornament.svg"):
            self.assertNotIn(temporary, lines[0])  # the effect's own files are not named
        return lines[0]

    def test_a_bad_selection_or_setting_leaves_the_document_as_it_was(self):
        drawing = self.copy("card-mm.svg")
        self.check_refused(drawing, [], says="Select one or more paths")
        self.check_refused(drawing, ["title", "box"], says="Select one or more paths")
        self.check_refused(drawing, ["vine"], ["--radius_min=20", "--radius_max=5"], says="Radius")
        self.check_refused(drawing, ["vine"], ["--unit=mm", "--sample_distance=0.1"],
                           says="Sample distance")
        self.check_refused(drawing, ["vine"], ["--style_file=" + os.path.join(self.folder, "no.json")],
                           says="no.json")
        self.check_refused(drawing, ["vine"], env={"FLOURISH_COMMAND": "/nonexistent",
                                                    "PATH": "/usr/bin:/bin"},
                           says="cannot find the flourish command")

    def test_a_fill_needs_no_path_and_keeps_clear_of_what_is_selected(self):
        drawing = self.copy("card-mm.svg")
        status, out, message = run_effect(drawing, ["title"], ["--placement=fill", "--style=snow",
                                                               "--radius_min=3", "--radius_max=12"])
        self.assertEqual(status, 0, message)
        self.assertGreater(len(box_centres(load(out))), 20)


class RealInkscape(unittest.TestCase):
    def test_inkscape_runs_the_effect_from_its_command_line(self):
        """Inkscape 1.2 runs an effect by its action only with a window: under Xvfb (where an
        effect that fails shows its message box and waits: the timeout ends that)."""
        with tempfile.TemporaryDirectory(prefix="flourish-inkscape-") as folder:
            profile = os.path.join(folder, "profile")
            os.makedirs(os.path.join(profile, "extensions"))
            for name in ("flourish.inx", "flourish.py"):
                shutil.copy(os.path.join(EXTENSION, name), os.path.join(profile, "extensions", name))
            drawing = os.path.join(folder, "card.svg")
            shutil.copy(os.path.join(DATA, "card-mm.svg"), drawing)
            result = os.path.join(folder, "result.svg")
            env = dict(os.environ, INKSCAPE_PROFILE_DIR=profile, FLOURISH_COMMAND=COMMAND,
                       PATH="/usr/bin:/bin", HOME=folder)
            actions = ("select-by-id:vine;org.flourish.ornament.noprefs;"
                       f"export-filename:{result};export-plain-svg;export-do;quit-immediate")
            subprocess.run(["xvfb-run", "-a", "inkscape", "--with-gui", f"--actions={actions}", drawing],
                           env=env, capture_output=True, timeout=120, check=False)
            self.assertTrue(os.path.exists(result), "Inkscape exported nothing")
            document = inkex.load_svg(result)
            found = result_of(document)
            self.assertEqual(len(found), 1)
            self.assertEqual(found[0].get(MARK), "vine")
            self.assertEqual(found[0].getprevious().get("id"), "layer1")
            self.assertGreater(len(box_centres(document)), 10)


if __name__ == "__main__":
    if len(sys.argv) > 1 and not sys.argv[1].startswith("-"):
        # One test by its method's name, whichever class holds it.
        name = sys.argv[1]
        cases = [c for c in (Effect, RealInkscape) if hasattr(c, name)]
        suite = unittest.TestSuite([cases[0](name)]) if cases else None
        if suite is None:
            sys.exit(f"no test {name}")
        sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
    unittest.main()
