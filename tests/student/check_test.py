#!/usr/bin/env python3
"""`lightlab check` on what a class hands in, from a student's program lightlab did not write.

tests/student/student.c was written from the lab sheet alone (see its README); shoot.sh takes its
screenshots under Xvfb: read from the framebuffer (flipped or not), as JPEG, and under twm by the
desktop's own screenshot (the whole screen, the frame with its title bar, the window). This test
checks every one of them against what the manifest says the program drew, then a class's folder
with --report and --csv (parsed back, and opened in headless Chromium), an empty folder, a folder
with an unreadable file, and 300 screenshots.

    check_test.py LIGHTLAB WORK_DIR
"""
import csv
import html.parser
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LIGHTLAB = sys.argv[1]
WORK = sys.argv[2]
failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def check(files, scene, extra=()):
    """One `lightlab check --json` of the files in one state: the JSON lines and the exit status."""
    r = subprocess.run([LIGHTLAB, "check", *files, "--json", *scene, *extra], capture_output=True, text=True)
    return [json.loads(line) for line in r.stdout.splitlines() if line.startswith("{")], r.returncode, r.stderr


def scene_of(row):
    args = ["--rotate-x", row["rotate_x"], "--rotate-y", row["rotate_y"], "--ambient", row["ambient"]]
    if row["object"] == "ellipsoid":
        args += ["--object", "ellipsoid"]
    if row["axes"] == "0":
        args += ["--no-axes"]
    return args


def near(a, b, tolerance):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


# ---------------------------------------------------------------- the program's screenshots
shots = os.path.join(WORK, "shots")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
student = os.path.join(WORK, "student")
subprocess.run(["bash", os.path.join(HERE, "build.sh"), student], check=True)
subprocess.run(["bash", os.path.join(HERE, "shoot.sh"), shots], check=True, env=dict(os.environ, STUDENT=student))
with open(os.path.join(shots, "manifest.tsv")) as f:
    rows = list(csv.DictReader(f, delimiter="\t"))
if len(rows) < 40:
    fail("the manifest has %d screenshots, fewer than 40" % len(rows))

# One check per state, every screenshot of that state at once (their pictures are drawn once).
groups = {}
for row in rows:
    groups.setdefault(tuple(scene_of(row)), []).append(row)
results = {}
for scene, members in groups.items():
    lines, _, err = check([os.path.join(shots, r["file"]) for r in members], list(scene))
    if len(lines) != len(members):
        fail("check of %s gave %d lines for %d screenshots: %s" % (scene, len(lines), len(members), err))
        continue
    for r, j in zip(members, lines):
        results[r["file"]] = j

named = hidden = 0
for row in rows:
    j = results.get(row["file"])
    if j is None:
        continue
    what = "%s (%s, %s)" % (row["file"], row["mistake"], row["capture"])
    if not j["message"]:
        fail(what + ": an empty message")
    if row["mistake"] == "none":
        if j["verdict"] != "correct":
            fail(what + ": a correct picture judged %s: %s" % (j["verdict"], j["message"]))
            continue
        found = j["found"]
        if row["object"] == "cube" and row["cube_size"] != "2":
            if abs(found["scale"]["value"] - float(row["cube_size"]) / 2) > 0.01 or found["scale"]["given"]:
                fail(what + ": the cube's size not found: %s" % found["scale"])
            if "times the size of lightlab's" not in j["message"]:
                fail(what + ": the size not said: " + j["message"])
        colour = [float(c) for c in row["object_color"].split(",")]
        if not near(found["object_color"]["value"], colour, 0.01):
            fail(what + ": the object colour %s found for %s" % (found["object_color"], colour))
        if found["object_color"]["value"] != found["object_color"]["lightlab"] and "object colour" not in j["message"]:
            fail(what + ": the colour found is not said: " + j["message"])
    else:
        candidates = [c["mistake"] for c in j["candidates"]]
        if j["verdict"] == "mistake" and row["mistake"] in candidates:
            named += 1
            for c in j["candidates"]:
                if not (c["what"] and c["change"] and c["look"]):
                    fail(what + ": a candidate without its explanation: %s" % c)
        elif j["verdict"] == "correct" and row["mistake"] in j["hidden"] and j["reveal"]:
            hidden += 1
        else:
            fail(what + ": judged %s (%s), hidden %s" % (j["verdict"], candidates, j["hidden"]))
    # Where the drawing was found.
    area = j["area"]
    if row["capture"] == "root" and area != [100, 80, 800, 600]:
        fail(what + ": the drawing on the desktop found at %s, not [100, 80, 800, 600]" % area)
    if row["capture"] in ("frame", "window") and area[2:] != [800, 600]:
        fail(what + ": the drawing in the window found at %s" % area)
if named < 20:
    fail("only %d screenshots' mistakes were named" % named)

# The sheet's two candidates on the diffuse cube: each with its own explanation and change.
j = results.get("mistake_inward-normals_rx35_ry40.png")
if j:
    by_name = {c["mistake"]: c for c in j["candidates"]}
    if set(by_name) != {"light-sign", "inward-normals"}:
        fail("inward-normals: the candidates are %s" % list(by_name))
    elif by_name["light-sign"]["change"] == by_name["inward-normals"]["change"]:
        fail("inward-normals: the same change given for both candidates")

# What a state cannot show: the normal matrix left out at (20, -35) draws the correct picture;
# the state the report offers shows it, and every mistake hidden at (0, 0) too.
j = results.get("mistake_normal-matrix_rx20_ry-35.png")
if j and not (j["verdict"] == "correct" and "normal-matrix" in j["hidden"]):
    fail("normal-matrix at (20, -35): %s, hidden %s" % (j["verdict"], j["hidden"]))
j = results.get("correct_rx0_ry0.png")
if j:
    for name in ("normal-matrix", "abs-max", "radians", "rotation-order"):
        if name not in j["hidden"]:
            fail("correct at (0, 0): %s not listed as hidden: %s" % (name, j["hidden"]))
    reveal = j["reveal"]
    if not reveal or "press" not in reveal["keys"]:
        fail("correct at (0, 0): no state to reveal them: %s" % reveal)
    else:
        rx, ry = str(int(reveal["rotate_x"])), str(int(reveal["rotate_y"]))
        student_mistakes = ("normal-matrix", "abs-max", "radians", "rotation-order")
        files = []
        for name in student_mistakes:
            out = os.path.join(WORK, "reveal-%s.png" % name)
            subprocess.run([student, "--rotate-x", rx, "--rotate-y", ry, "--mistake", name, "--shot", out], check=True,
                           env=dict(os.environ, DISPLAY=os.environ.get("DISPLAY", "")), capture_output=True)
            files.append(out)
        lines, _, _ = check(files, ["--rotate-x", rx, "--rotate-y", ry])
        for name, line in zip(student_mistakes, lines):
            if line["verdict"] != "mistake" or name not in [c["mistake"] for c in line["candidates"]]:
                fail("at the revealing state (%s, %s) %s is %s: %s" % (rx, ry, name, line["verdict"], line["message"]))

# A screenshot cut a few pixels too tight (evenly, or off to one side), or with a strip of
# something else around it: the drawing still found and judged.
from PIL import Image  # noqa: E402  (python3-pil, as the other tests use)
whole = Image.open(os.path.join(shots, "correct_rx35_ry40.png"))
cuts = {"tight.png": whole.crop((3, 3, 797, 597)), "tight-off.png": whole.crop((6, 0, 800, 596))}
wide = Image.new("RGB", (810, 612), (200, 200, 200))
wide.paste(whole, (4, 6))
cuts["wide.png"] = wide
cuts["tight-normal-matrix.png"] = Image.open(os.path.join(shots, "mistake_normal-matrix_rx35_ry40.png")).crop((3, 3, 797, 597))
for name, picture in cuts.items():
    picture.save(os.path.join(WORK, name))
lines, _, _ = check([os.path.join(WORK, n) for n in cuts], ["--rotate-x", "35", "--rotate-y", "40"])
for name, j in zip(cuts, lines):
    want = "normal-matrix" if "normal-matrix" in name else None
    got = j["mistake"] if j["verdict"] == "mistake" else ("right" if j["verdict"] == "correct" else j["verdict"])
    if got != (want or "right"):
        fail("%s: judged %s: %s" % (name, got, j["message"]))
if len(lines) == 4 and lines[2]["area"] != [4, 6, 800, 600]:
    fail("wide.png: the drawing found at %s" % lines[2]["area"])

# The sheet's ellipsoid with the student's own a and b (the sheet's 1.3 and 0.7 are an example).
egg = os.path.join(WORK, "egg-1.0-0.5.png")
subprocess.run([student, "--object", "ellipsoid", "--egg", "1.0,0.5,50,10", "--rotate-x", "10", "--rotate-y", "25",
                "--shot", egg], check=True, capture_output=True)
lines, _, _ = check([egg], ["--object", "ellipsoid", "--rotate-x", "10", "--rotate-y", "25"])
if not lines or lines[0]["verdict"] != "correct" or lines[0]["found"]["egg_a"]["value"] != 1 or \
        lines[0]["found"]["egg_b"]["value"] != 0.5 or "your ellipsoid has a = 1, b = 0.5" not in lines[0]["message"]:
    fail("an ellipsoid of a = 1, b = 0.5: %s" % (lines[0] if lines else None))

# Without the rotations: found from the picture (any rotation that draws it), and the mistakes
# that do not depend on the rotation still named, in one check of all of them.
unrotated = [r for r in rows if r["object"] == "cube" and r["capture"] in ("readpixels", "readpixels-noflip", "jpeg")
             and r["cube_size"] == "2" and r["fovy"] == "45" and r["ambient"] == "0.5" and r["axes"] == "1"
             and r["mistake"] in ("none", "light-sign", "abs-max", "no-ambient", "ambient-only", "inward-normals")]
lines, _, _ = check([os.path.join(shots, r["file"]) for r in unrotated], [])
if len(lines) != len(unrotated):
    fail("without rotations: %d lines for %d screenshots" % (len(lines), len(unrotated)))
for r, j in zip(unrotated, lines):
    what = "%s without rotations" % r["file"]
    if j["found"] is None or j["found"]["rotate_x"]["given"]:
        fail(what + ": the rotations not said to be found: %s" % j["found"])
        continue
    if "rotations" not in j["message"] or "cannot be told this way" not in j["message"]:
        fail(what + ": the message does not say the rotations were found: " + j["message"])
    if r["mistake"] == "none":
        if j["verdict"] != "correct":
            fail(what + ": judged %s at %s, %s" % (j["verdict"], j["found"]["rotate_x"]["value"], j["found"]["rotate_y"]["value"]))
    elif not (j["verdict"] == "mistake" and r["mistake"] in [c["mistake"] for c in j["candidates"]]) and \
            r["mistake"] not in j["hidden"]:
        fail(what + ": judged %s %s" % (j["verdict"], [c["mistake"] for c in j["candidates"]]))

# ---------------------------------------------------------------- a class at once
klass = os.path.join(WORK, "class")
plan = {"anna": ["correct_rx35_ry40.png", "jpeg_none_rx35_ry40.jpg"], "bartek": ["mistake_normal-matrix_rx35_ry40.png"],
        "celina": ["mistake_light-sign_rx35_ry40.png", "twm_root_none_rx35_ry40.png"],
        "dawid": ["mistake_no-ambient_rx35_ry40.png"], "ewa": []}
for name, files in plan.items():
    os.makedirs(os.path.join(klass, name))
    for f in files:
        shutil.copy(os.path.join(shots, f), os.path.join(klass, name, f))
with open(os.path.join(klass, "ewa", "shot.png"), "w") as f:
    f.write("not a picture")
report, table = os.path.join(WORK, "class.html"), os.path.join(WORK, "class.csv")
r = subprocess.run([LIGHTLAB, "check", klass, "--rotate-x", "35", "--rotate-y", "40", "--report", report, "--csv", table],
                   capture_output=True, text=True)
if r.returncode != 2:
    fail("a class with an unreadable screenshot exits %d, not 2" % r.returncode)
if "checked 7 of 7 screenshots" not in r.stderr and "checked" not in r.stderr:
    fail("no progress line: " + r.stderr)
expected = {"correct": 3, "mistake": 3, "error": 1}

with open(table, newline="") as f:
    table_rows = list(csv.DictReader(f))
columns = ["student", "file", "verdict", "correct", "mistake", "also_fits", "hidden", "within", "mean_error", "message"]
if not table_rows or list(table_rows[0].keys()) != columns:
    fail("the CSV's columns: %s" % (list(table_rows[0].keys()) if table_rows else None))
counts = {}
for t in table_rows:
    counts[t["verdict"]] = counts.get(t["verdict"], 0) + 1
    if not t["message"]:
        fail("a CSV row without a message: %s" % t)
if counts != expected:
    fail("the CSV's verdicts: %s, not %s" % (counts, expected))
if sorted({t["student"] for t in table_rows}) != sorted(plan):
    fail("the CSV's students: %s" % sorted({t["student"] for t in table_rows}))
error_rows = [t for t in table_rows if t["verdict"] == "error"]
if not error_rows or error_rows[0]["student"] != "ewa" or "neither a PNG nor a JPEG" not in error_rows[0]["message"]:
    fail("the unreadable screenshot's row: %s" % error_rows)


class Report(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows, self.summary, self.images = [], {}, 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "tr" and a.get("class") == "row":
            self.rows.append(a)
        if tag == "div" and a.get("class") == "bar":
            self.summary[a["data-label"]] = int(a["data-count"])
        if tag == "img" and a.get("src", "").startswith("data:image/png;base64,"):
            self.images += 1


parsed = Report()
with open(report, encoding="utf-8") as f:
    parsed.feed(f.read())
if len(parsed.rows) != len(table_rows):
    fail("the report has %d rows, the CSV %d" % (len(parsed.rows), len(table_rows)))
if sum(parsed.summary.values()) != len(parsed.rows):
    fail("the report's summary counts %s do not add up to its %d rows" % (parsed.summary, len(parsed.rows)))
if parsed.summary.get("right") != 3 or parsed.summary.get("unreadable") != 1:
    fail("the report's summary: %s" % parsed.summary)
if parsed.images < 2 * 6:  # a thumbnail and a differences' picture for each readable screenshot
    fail("the report embeds %d pictures" % parsed.images)
shown = os.path.join(WORK, "class-report.png")
subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--window-size=1200,1600",
                "--screenshot=" + shown, "file://" + report], capture_output=True, timeout=120)
if not os.path.exists(shown) or os.path.getsize(shown) < 20000:
    fail("headless Chromium did not draw the report")

# An empty folder, and 300 screenshots.
empty = os.path.join(WORK, "empty")
os.makedirs(empty)
r = subprocess.run([LIGHTLAB, "check", empty], capture_output=True, text=True)
if r.returncode != 2 or "holds no screenshot" not in r.stderr or r.stderr.count("\n") != 1:
    fail("an empty folder: %d, %r" % (r.returncode, r.stderr))
many = os.path.join(WORK, "many")
os.makedirs(many)
small = os.path.join(WORK, "small.png")
subprocess.run([student, "--width", "160", "--height", "120", "--rotate-x", "35", "--rotate-y", "40", "--shot", small],
               check=True, capture_output=True)
for i in range(300):
    shutil.copy(small, os.path.join(many, "s%03d.png" % i))
r = subprocess.run([LIGHTLAB, "check", many, "--rotate-x", "35", "--rotate-y", "40", "--csv", os.path.join(WORK, "many.csv")],
                   capture_output=True, text=True)
with open(os.path.join(WORK, "many.csv"), newline="") as f:
    many_rows = list(csv.DictReader(f))
if r.returncode != 0 or len(many_rows) != 300 or any(t["verdict"] != "correct" for t in many_rows):
    fail("300 screenshots: exit %d, %d rows, verdicts %s" % (r.returncode, len(many_rows), {t["verdict"] for t in many_rows}))

print("%d screenshots of the student's program checked (%d mistakes named, %d hidden), a class of %d, 300 more"
      % (len(results), named, hidden, len(table_rows)))
if failures:
    print("%d failures" % len(failures))
    sys.exit(1)
