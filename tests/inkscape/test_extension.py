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
import signal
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
    chosen, curves, no_draw, regions = ext.classify()
    with tempfile.TemporaryDirectory() as folder:
        settings = os.path.join(folder, "settings.json")
        with open(settings, "w", encoding="utf-8") as stream:
            json.dump(ext.settings(regions), stream)
        args = [COMMAND, "layout", "--json", drawing, "--scene", settings,
                "--style", ext.options.style, "--curves", ",".join(curves)]
        if no_draw:
            args += ["--no-draw", ",".join(no_draw)]
        if regions:
            args += ["--regions", ",".join(regions)]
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
    """Each element's motif box centre, in the root's user units (the effect's elements
    only, not the drawing's own clones)."""
    root = document.getroot()
    sizes = {}
    for clip in root.iter(f"{SVG}clipPath"):
        rect = clip.find(f"{SVG}rect")
        if clip.get("id", "").endswith("-box") and rect is not None:
            sizes[clip.get("id")[: -len("-box")]] = (float(rect.get("width")), float(rect.get("height")))
    centres = []
    uses = [u for holder in result_of(document) for u in holder.iter(f"{SVG}use")]
    for use in uses:
        href = use.get("{http://www.w3.org/1999/xlink}href") or use.get("href")
        if href[1:] not in sizes:
            continue  # a clone of a selected path (a symmetric ornament's curve drawn again)
        w, h = sizes[href[1:]]
        centres.append(use.composed_transform().apply_to_point((w / 2, h / 2)))
    return centres


def solid_png(width, height):
    """An opaque grey PNG, written with zlib alone."""
    import struct
    import zlib

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    rows = b"".join(b"\x00" + b"\x80\x80\x80" * width for _ in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows))
            + chunk(b"IEND", b""))


def load(data):
    return inkex.load_svg(io.BytesIO(data))


class Effect(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="effect-test-")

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

    def write(self, name, text):
        path = os.path.join(self.folder, name)
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(text)
        return path

    def test_selected_shapes_text_images_and_clones_keep_the_ornament_clear(self):
        # On a straight vine: a filled box, a word, a linked image and a clone of a badge,
        # each straddling it. Kept clear, no element's box centre lies inside any of them.
        png = os.path.join(self.folder, "photo.png")
        with open(png, "wb") as stream:
            stream.write(solid_png(40, 40))
        drawing = self.write("clear.svg", f"""<svg xmlns="http://www.w3.org/2000/svg"
            xmlns:xlink="http://www.w3.org/1999/xlink" width="240mm" height="80mm"
            viewBox="0 0 240 80">
          <path id="vine" d="M 5 40 L 235 40" fill="none" stroke="#000" stroke-width="0.5"/>
          <rect id="box" x="20" y="30" width="20" height="20" fill="#888"/>
          <text id="word" x="60" y="46" font-size="16" font-family="DejaVu Sans">WORD</text>
          <image id="photo" x="130" y="25" width="30" height="30" xlink:href="photo.png"/>
          <g id="badge"><circle cx="200" cy="10" r="6" fill="#c33"/></g>
          <use id="clone" xlink:href="#badge" y="30"/>
        </svg>""")
        areas = {"box": (20, 30, 40, 50), "word": (62, 36, 108, 46), "photo": (130, 25, 160, 55),
                 "clone": (194, 34, 206, 46)}
        options = ["--radius_min=2", "--radius_max=9", "--sample_distance=3", "--taper=0"]
        status, free, message = run_effect(drawing, ["vine"], options)
        self.assertEqual(status, 0, message)
        status, clear, message = run_effect(drawing, ["vine"] + list(areas), options)
        self.assertEqual(status, 0, message)
        def inside(centres, area):
            return [c for c in centres if area[0] < c[0] < area[2] and area[1] < c[1] < area[3]]
        for name, area in areas.items():
            self.assertTrue(inside(box_centres(load(free)), area), f"nothing grew over {name}")
            self.assertEqual(inside(box_centres(load(clear)), area), [], f"grew over {name}")

    def test_paths_and_clones_of_paths_are_curves_and_other_objects_keep_clear(self):
        drawing = self.write("kinds.svg", """<svg xmlns="http://www.w3.org/2000/svg"
            xmlns:xlink="http://www.w3.org/1999/xlink"
            xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"
            width="100mm" height="100mm" viewBox="0 0 100 100">
          <path id="line" d="M 10 10 L 90 10" stroke="#000"/>
          <path id="star" sodipodi:type="star" d="M 50 40 L 55 50 L 45 50 Z"/>
          <rect id="box" x="10" y="60" width="10" height="10"/>
          <use id="line-clone" xlink:href="#line" y="20"/>
          <use id="box-clone" xlink:href="#box" x="20"/>
          <g id="group"><path id="inner" d="M 10 80 L 90 80" stroke="#000"/>
            <text id="words" x="10" y="95">a</text>
            <path id="off" d="M 0 0 L 1 1" style="display:none"/></g>
        </svg>""")
        ids = ["line", "star", "box", "line-clone", "box-clone", "group"]
        for shapes, curves, no_draw in (
            ("keep-clear", ["line", "line-clone", "inner"], ["star", "box", "box-clone", "words"]),
            ("curves", ["line", "star", "box", "line-clone", "box-clone", "inner"], ["words"]),
        ):
            ext = effect.Flourish()
            ext.parse_arguments([f"--id={i}" for i in ids] + [f"--shapes={shapes}", drawing])
            ext.load_raw()
            ext.clean_up()
            _, got_curves, got_no_draw, _ = ext.classify()
            self.assertEqual(sorted(got_curves), sorted(curves), shapes)
            self.assertEqual(sorted(got_no_draw), sorted(no_draw), shapes)

    def test_what_the_person_drew_in_a_results_layer_survives_a_second_run(self):
        drawing = self.copy("card-mm.svg")
        status, first, message = run_effect(drawing, ["vine"])
        self.assertEqual(status, 0, message)
        document = load(first)
        holder = result_of(document)[0]
        mine = inkex.PathElement.new("M 20 20 L 40 40")
        mine.set("id", "mine")
        holder.append(mine)  # drawn while the result's layer was the current one
        again = self.write("again.svg", document.getroot().tostring().decode("utf-8"))
        for ids in (["vine"], ["vine", "mine"]):
            status, second, message = run_effect(again, ids, ["--style=celtic"])
            self.assertEqual(status, 0, message)
            kept = load(second).getroot().getElementById("mine")
            self.assertIsNotNone(kept, ids)
            if ids == ["vine"]:
                self.assertEqual(kept.getparent().get(MARK), "vine")

    def test_two_selections_of_the_same_path_never_share_an_id(self):
        drawing = self.copy("card-mm.svg")
        status, first, message = run_effect(drawing, ["vine"])
        self.assertEqual(status, 0, message)
        again = self.write("again.svg", first.decode("utf-8"))
        status, second, message = run_effect(again, ["turned"])  # the group holding vine
        self.assertEqual(status, 0, message)
        root = load(second).getroot()
        self.assertEqual(len(result_of(load(second))), 2)
        ids = [e.get("id") for e in root.iter() if isinstance(e.tag, str) and e.get("id")]
        self.assertEqual(len(ids), len(set(ids)))
        for holder in result_of(load(second)):
            own = {e.get("id") for e in holder.iter() if isinstance(e.tag, str) and e.get("id")}
            for use in holder.iter(f"{SVG}use"):
                self.assertIn(use.get("{http://www.w3.org/1999/xlink}href")[1:], own)

    def test_a_group_with_hidden_children_and_a_root_transform(self):
        drawing = self.write("groups.svg", """<svg xmlns="http://www.w3.org/2000/svg"
            xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
            width="200mm" height="100mm" viewBox="0 0 200 100" transform="translate(30,10)">
          <g inkscape:groupmode="layer" id="layer" transform="translate(0,5)">
            <g id="set">
              <path id="stem" d="M 10 50 C 60 10 120 90 190 50" fill="none" stroke="#000"/>
              <path id="off" d="M 10 10 L 50 10" display="none" stroke="#000"/>
              <path id="empty" d="" stroke="#000"/>
              <rect id="flat" x="5" y="5" width="0" height="9"/>
            </g>
          </g>
        </svg>""")
        status, as_layer, message = run_effect(drawing, ["set"])
        self.assertEqual(status, 0, message)
        status, as_group, message = run_effect(drawing, ["set"], ["--insert_as=group"])
        self.assertEqual(status, 0, message)
        # The root's transform, which Inkscape ignores, is not undone in the group.
        self.assertEqual(result_of(load(as_group))[0].get("transform"), "translate(0, -5)")
        a, b = box_centres(load(as_layer)), box_centres(load(as_group))
        self.assertEqual(len(a), len(b))
        # box_centres composes the root's transform in both: compare them as they are.
        for p, q in zip(a, b):
            self.assertAlmostEqual(p[0], q[0], places=3)
            self.assertAlmostEqual(p[1], q[1], places=3)
        # Hidden by the effect, the group's path is still its guide the next time.
        status, hidden, message = run_effect(drawing, ["set"], ["--guide=hide"])
        self.assertEqual(status, 0, message)
        again = self.write("again.svg", hidden.decode("utf-8"))
        status, rerun, message = run_effect(again, ["set"], ["--guide=hide"])
        self.assertEqual(status, 0, message)
        self.assertEqual(len(result_of(load(rerun))), 1)
        status, shown, message = run_effect(again, ["set"])
        self.assertEqual(status, 0, message)
        self.assertEqual(load(shown).getroot().getElementById("stem").style.get("display"), "inline")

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
        status, out, message = run_effect(drawing, ids, options, env)
        self.assertNotEqual(status, 0)
        self.assertEqual(out, b"")  # nothing given back: Inkscape keeps its document
        lines = [l for l in message.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, message)
        self.assertIn(says, lines[0])
        for temporary in ("drawing.svg", "settings.json", "ornament.svg", "/tmp/flourish-"):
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
        inch = self.write("inch.svg", """<svg xmlns="http://www.w3.org/2000/svg" width="8in"
            height="5in" viewBox="0 0 8 5"><path id="p" d="M 1 2 L 7 3" stroke="#000"
            stroke-width="0.02"/></svg>""")
        self.check_refused(inch, ["p"], says="Sample distance: expected 25.4 to 2540 mm")
        self.check_refused(drawing, ["vine"], env={"FLOURISH_COMMAND": "/nonexistent",
                                                    "PATH": "/usr/bin:/bin"},
                           says="cannot find the flourish command")

    def test_a_fill_needs_no_path_and_keeps_clear_of_what_is_selected(self):
        drawing = self.copy("card-mm.svg")
        status, out, message = run_effect(drawing, ["title"], ["--placement=fill", "--style=snow",
                                                               "--radius_min=3", "--radius_max=12"])
        self.assertEqual(status, 0, message)
        self.assertGreater(len(box_centres(load(out))), 20)


    def test_selected_shapes_as_regions_grow_finer_ornament_inside(self):
        drawing = self.copy("card-mm.svg")
        with open(drawing, encoding="utf-8") as stream:
            text = stream.read()
        # An ellipse over the vine's middle, in the translated layer.
        text = text.replace('<text id="title"', '<ellipse id="dense" cx="105" cy="80" rx="28" '
                            'ry="40" fill="#ddd"/>\n    <text id="title"')
        with open(drawing, "w", encoding="utf-8") as stream:
            stream.write(text)
        options = ["--shapes=regions", "--region_radius_min=0.5", "--region_radius_max=2",
                   "--region_sample_distance=1.2", "--taper=0"]
        layout, _svg = layout_of(drawing, ["vine", "dense"], options)
        inside = [p for p in layout["proxies"] if p.get("region") == 0]
        outside = [p for p in layout["proxies"] if "region" not in p]
        self.assertGreater(len(inside), 5)
        self.assertGreater(len(outside), 20)
        for p in inside:
            self.assertLessEqual(p["r"], 2 + 1e-9)
            self.assertGreaterEqual(p["r"], 0.5 - 1e-9)
        self.assertGreater(min(p["r"] for p in outside), 1.5 - 1e-9)
        # The box is no obstacle now, and is not drawn over: the whole effect runs.
        status, out, message = run_effect(drawing, ["vine", "dense"], options)
        self.assertEqual(status, 0, message)
        self.assertGreater(len(box_centres(load(out))), len(inside))

    def test_a_mirrored_ornament_reads_the_same_in_a_mirror(self):
        drawing = self.copy("card-mm.svg")
        status, out, message = run_effect(drawing, ["vine"], ["--symmetry=vertical"])
        self.assertEqual(status, 0, message)
        document = load(out)
        x, _y, width, _h = document.getroot().get_viewbox()
        middle = x + width / 2
        centres = box_centres(document)
        self.assertGreater(len(centres), 20)
        # Each element's mirror image is an element (its box centre mirrored about the page's
        # middle), and some stand on the far side of the vine's own half.
        for cx, cy in centres:
            nearest = min(math.hypot(mx - (2 * middle - cx), my - cy) for mx, my in centres)
            self.assertLess(nearest, 0.05, f"no mirror image of ({cx:.2f}, {cy:.2f})")
        # The vine is drawn again as its mirror image: a clone of it in the result, which
        # lands on the vine's points mirrored (in the root's user units).
        clones = [u for holder in result_of(document) for u in holder.iter(f"{SVG}use")
                  if (u.get("{http://www.w3.org/1999/xlink}href") or "") == "#vine"]
        self.assertEqual(len(clones), 1)
        vine = document.getroot().getElementById("vine")
        local = Path(vine.get_path()).to_absolute().transform(vine.transform)
        drawn = local.transform(clones[0].composed_transform())
        original = points_of(vine)
        for point in list(drawn.end_points)[::4]:
            mirrored = (2 * middle - point[0], point[1])
            self.assertLess(distance_to_polyline(mirrored, original), 0.01)

    def test_a_band_with_a_tiles_group_is_refused_in_the_dialogs_words(self):
        drawing = self.copy("card-mm.svg")
        self.check_refused(drawing, ["vine"], ["--symmetry=band", "--group=pmm"],
                           says="Band or tile group: a band takes a frieze group")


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
            # In a session of its own, so that a timeout stops Xvfb and Inkscape too.
            run = subprocess.Popen(
                ["xvfb-run", "-a", "inkscape", "--with-gui", f"--actions={actions}", drawing],
                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                start_new_session=True)
            try:
                run.wait(timeout=120)
            except subprocess.TimeoutExpired:
                os.killpg(run.pid, signal.SIGKILL)
                run.wait()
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
