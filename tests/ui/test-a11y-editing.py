#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Keyframe editing through the accessibility tree (dogtail), as a screen-reader user or a
# scripted tester would do it: open a copy of the demo, select a bone, insert a key (I), open
# "Edit Keyframe", and for each of the six Tait-Bryan orders choose the order, type the X, Y and
# Z angles, press OK and save (Ctrl+S): the saved quaternion matches the Euler-to-quaternion
# conversion of the typed angles within 1e-12 and the file stores the order; the dialog shows
# the typed numbers when reopened; undo then save gives back the file's previous bytes. The
# gimbal warning shows at Y = 89 in XYZ and not at Y = 70. The timeline: a drag on its ruler
# moves the playhead (its accessible description) and the pose (the Pose panel's quaternion);
# Right, Up/Down and End move the playhead from the keyboard.
# Run by run-a11y.sh (private session and accessibility buses). Exit status 77 (skipped)
# without dogtail; prints what it checks, fails with the first broken check.
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

# a11y_common.py stands next to this file, wherever it is run from; no __pycache__ in the source.
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
sys.dont_write_bytecode = True
import a11y_common  # noqa: E402

try:
    a11y_common.configure_dogtail(delay=0.15, backoff=0.3, typing_delay=0.02)
    from dogtail import rawinput, tree
except ImportError as error:
    print("SKIP: dogtail is not available: %s" % error)
    sys.exit(77)

TIMEOUT = 60.0  # seconds anything may take to appear on a loaded machine
TAIT_BRYAN = ["XYZ", "XZY", "YZX", "YXZ", "ZXY", "ZYX"]
TYPED = [("30", "-45", "60"), ("12.5", "100", "-170"), ("-5", "33.25", "181"),
         ("270", "10", "-20"), ("0", "89.5", "45"), ("-123.456", "7", "0.001")]
BONE = "neck"  # no keys in the demo's "walk" clip

binary = os.environ.get("BROOME_BINARY")
if not binary or not os.access(binary, os.X_OK):
    print("SKIP: BROOME_BINARY is not set to the built broome")
    sys.exit(77)


def fail(what):
    print("FAIL: " + what)
    shot = os.environ.get("BROOME_A11Y_SCREENSHOT")
    if shot:
        subprocess.run(["import", "-window", "root", shot])
    raise SystemExit(1)


def check(ok, what):
    if not ok:
        fail(what)
    print("ok - " + what)


def wait(cond, what):
    value = a11y_common.poll(cond, TIMEOUT, 0.2)
    if not value:
        fail("timed out waiting for " + what)
    return value


def quat_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def euler_to_quat(order, angles):
    """Broome's static orders: the first letter turns first, R = R3 R2 R1, so q = q3 q2 q1."""
    q = (0.0, 0.0, 0.0, 1.0)
    for letter, angle in zip(order, angles):
        axis = [0.0, 0.0, 0.0]
        axis["XYZ".index(letter)] = math.sin(angle / 2)
        q = quat_mul((axis[0], axis[1], axis[2], math.cos(angle / 2)), q)
    return q


def near(q, r, tol):
    if sum(a * b for a, b in zip(q, r)) < 0:
        r = tuple(-c for c in r)
    return all(abs(a - b) <= tol for a, b in zip(q, r))


def saved_key(path):
    doc = json.load(open(path, encoding="utf-8"))
    order = next(b["order"] for b in doc["bones"] if b["name"] == BONE)
    clip = next(c for c in doc["clips"] if c["name"] == "walk")
    track = next((t for t in clip["tracks"] if t["bone"] == BONE and t["channel"] == "rotation"),
                 None)
    key = next(k for k in track["keys"] if k["time"] == 0) if track else None
    return order, key


def showing(node, **kw):
    found = node.findChildren(lambda n: all(getattr(n, k) == v for k, v in kw.items())
                              and n.showing)
    return found[0] if found else None


home = tempfile.mkdtemp(prefix="broome-a11y-editing-")
env = a11y_common.editor_env(home)
path = os.path.join(home, "anim.broome")
process = None
try:
    check(subprocess.run([binary, "--export-filename=" + path], env=env).returncode == 0,
          "the demo is written to anim.broome")
    process = subprocess.Popen([binary, path], env=env, stdout=subprocess.DEVNULL)
    app = wait(lambda: a11y_common.application(tree, process.pid), "broome on the bus")
    window = wait(lambda: a11y_common.frame(app, "anim.broome"), "the window titled anim.broome")

    # Select the bone in the outliner and key it at the playhead (I).
    cell = wait(lambda: window.child(roleName="table cell", name=BONE, retry=False),
                "the outliner row of " + BONE)
    # A test that died mid-drag may have left the server's button down: a click then
    # would only release it.
    (x, y), (w, h) = cell.position, cell.size
    rawinput.release(x + w // 2, y + h // 2, 1)
    cell.click()
    wait(lambda: showing(window, roleName="push button", name="Edit Key…"),
         "the Pose panel on " + BONE)
    # The keyboard to the timeline (a list would take the I for its type-ahead search): a
    # click on the selected bone's name, in the timeline's second row.
    timeline = wait(lambda: window.child(roleName="slider", name="Timeline", retry=False),
                    "the Timeline")
    (x, y), (w, h) = timeline.position, timeline.size
    rawinput.click(x + 30, y + 24 + 2 + 18 + 9)
    rawinput.pressKey("i")
    wait(lambda: next(f for f in app.children if f.roleName == "frame"
                      and f.name == "• anim.broome"), "the modified marker after Insert Keyframe")
    check(True, "I inserts a key for the selected bone (the title shows unsaved changes)")
    rawinput.keyCombo("<Control>s")
    wait(lambda: next(f for f in app.children if f.roleName == "frame"
                      and f.name == "anim.broome"), "the title after saving")
    order, key = saved_key(path)
    check(key is not None, "the saved file has the new key of " + BONE)
    previous = open(path, "rb").read()

    def open_dialog():
        # The Pose panel's button (scrolled out of sight when the panel is long: not "showing").
        button = wait(lambda: window.child(roleName="push button", name="Edit Key…",
                                           retry=False), "the Pose panel's Edit Key button")
        button.doActionNamed("click")
        return wait(lambda: next(d for d in app.children
                                 if d.roleName == "dialog" and d.name == "Edit Keyframe"),
                    "the Edit Keyframe dialog")

    def field(dialog, name):
        return wait(lambda: dialog.child(roleName="spin button", name=name, retry=False),
                    "the field " + name)

    def choose_order(dialog, name):
        combo = wait(lambda: dialog.child(roleName="combo box", name="Rotation order",
                                          retry=False), "the Rotation order field")
        # As a hand would: open the menu, then click the order in it.
        combo.click()
        item = wait(lambda: next(i for i in combo.findChildren(
            lambda n: n.roleName == "menu item" and n.name.split()[0] == name and n.showing)),
            "the menu item " + name)
        item.click()
        # The field's description starts with the order chosen.
        wait(lambda: combo.description.startswith(name + ":"), "the order " + name)

    for order_name, typed in zip(TAIT_BRYAN, TYPED):
        dialog = open_dialog()
        choose_order(dialog, order_name)
        for axis, text in zip("XYZ", typed):
            field(dialog, axis + " angle").text = text
        dialog.child(roleName="push button", name="OK").doActionNamed("click")
        wait(lambda: not any(d.roleName == "dialog" and d.name == "Edit Keyframe"
                             for d in app.children), "the dialog to close")
        before_save = previous
        rawinput.keyCombo("<Control>s")
        wait(lambda: open(path, "rb").read() != before_save, "the save")
        previous_edit = before_save
        previous = open(path, "rb").read()
        saved_order, key = saved_key(path)
        check(saved_order == order_name, "%s: the file stores the bone's order" % order_name)
        angles = [float(typed["XYZ".index(letter)]) * (math.pi / 180.0) for letter in order_name]
        want = euler_to_quat(order_name, angles)
        check(near(key["value"], want, 1e-12),
              "%s: the saved quaternion %r is the typed angles' %r within 1e-12"
              % (order_name, key["value"], want))

        dialog = open_dialog()
        shown = [float(field(dialog, axis + " angle").text) for axis in "XYZ"]
        check(shown == [float(t) for t in typed],
              "%s: reopened, the dialog shows the typed numbers %r" % (order_name, shown))
        dialog.child(roleName="push button", name="Cancel").doActionNamed("click")
        wait(lambda: not any(d.roleName == "dialog" for d in app.children), "Cancel")

    rawinput.keyCombo("<Control>z")
    time.sleep(0.5)
    rawinput.keyCombo("<Control>s")
    wait(lambda: open(path, "rb").read() == previous_edit, "the file after undo and save")
    check(True, "undo, then save, gives back the file's previous bytes")

    # The gimbal warning, in XYZ: at Y = 89 deg, not at 70.
    dialog = open_dialog()
    choose_order(dialog, "XYZ")
    field(dialog, "Y angle").text = "70"
    time.sleep(0.5)
    warning = dialog.child(name="Gimbal lock warning", retry=False)
    check(not warning.showing, "no gimbal warning at Y = 70")
    field(dialog, "Y angle").text = "89"
    wait(lambda: dialog.child(name="Gimbal lock warning", retry=False).showing,
         "the gimbal warning")
    check(True, "the gimbal warning shows at Y = 89")
    dialog.child(roleName="push button", name="Cancel").doActionNamed("click")
    wait(lambda: not any(d.roleName == "dialog" for d in app.children), "Cancel")

    # The timeline: a drag on the ruler moves the playhead and the pose.
    head = wait(lambda: window.child(roleName="table cell", name="head", retry=False),
                "the outliner row of head")
    head.click()
    quaternion = wait(lambda: showing(window, roleName="text", name="Quaternion"),
                      "the Pose panel's quaternion")
    header, margin = 118, 12  # the names column and the margin before time 0

    def ruler_x(t):
        return int(x + header + margin + t * (w - header - 2 * margin))  # the walk clip is 1 s

    pose_before = quaternion.text
    rawinput.drag((ruler_x(0.1), y + 10), (ruler_x(0.6), y + 10))
    wait(lambda: "0.60 s" in timeline.description or "0.59 s" in timeline.description
         or "0.61 s" in timeline.description, "the playhead at 0.6 s")
    check(True, "a drag on the ruler moves the playhead: " + timeline.description)
    wait(lambda: quaternion.text != pose_before, "the pose to follow")
    check(True, "and the pose follows (%s -> %s)" % (pose_before, quaternion.text))

    # The keyboard, with the timeline focused.
    rawinput.click(ruler_x(0.5), y + h - 4)
    rawinput.pressKey("End")
    wait(lambda: "1.00 s" in timeline.description, "End")
    rawinput.pressKey("Up")
    wait(lambda: "0.90 s" in timeline.description, "Up: the previous key")
    rawinput.pressKey("Home")
    rawinput.pressKey("Right")
    wait(lambda: "0.10 s" in timeline.description, "Home, Right")
    check(True, "End, Up, Home and Right move the playhead: " + timeline.description)
finally:
    if process is not None and process.poll() is None:
        process.kill()
        process.wait()
    shutil.rmtree(home, ignore_errors=True)
sys.exit(0)
