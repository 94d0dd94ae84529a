#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Crash recovery and the single instance through the accessibility tree (dogtail, TAP): the
# editor opens a file, a second `broome FILE` hands its file to the running one and exits, an
# edit made through the bone's Name field is autosaved; after kill -9 the next start offers
# the work with the time it was saved; Recover brings it back as unsaved changes to the file;
# after a second kill, Discard removes the copy; a clean close leaves no recovery file.
# Runs itself under dbus-run-session with a private accessibility bus; skipped without X.
import datetime
import glob
import os
import shutil
import signal
import subprocess
import sys
import tempfile

# a11y_common.py stands next to this file, wherever it is run from; no __pycache__ in the source.
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
sys.dont_write_bytecode = True
import a11y_common  # noqa: E402

INNER = "BROOME_A11Y_INNER"
TIMEOUT = 60.0  # seconds any one thing may take to appear on a loaded machine

plan = []


def skip_all(reason):
    print("1..0 # SKIP " + reason)
    sys.exit(0)


if os.environ.get(INNER) is None:
    if not os.environ.get("DISPLAY"):
        skip_all("no X display")
    for tool in ("dbus-run-session", "/usr/libexec/at-spi-bus-launcher"):
        if shutil.which(tool) is None:
            skip_all(tool + " is not installed")
    # The services the bus starts (the AT-SPI registry) write to its stdout, which would
    # break the TAP stream: TAP goes to a copy of stdout (fd 3), the bus gets stderr.
    os.dup2(1, 3)
    os.set_inheritable(3, True)
    os.dup2(2, 1)
    env = dict(os.environ, **{INNER: "3"})
    os.execvpe("dbus-run-session", ["dbus-run-session", "--", sys.executable] + sys.argv, env)

sys.stdout = os.fdopen(int(os.environ[INNER]), "w", buffering=1)

try:
    # The test's own output is TAP: dogtail must not print.
    a11y_common.configure_dogtail(delay=0.2, backoff=0.5)
    from dogtail import tree
except ImportError as error:
    skip_all("dogtail is not available: %s" % error)

binary = os.environ.get("BROOME_BINARY")
if not binary or not os.access(binary, os.X_OK):
    skip_all("BROOME_BINARY is not set to the built broome")

bus = subprocess.Popen(["/usr/libexec/at-spi-bus-launcher", "--launch-immediately"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
home = tempfile.mkdtemp(prefix="broome-a11y-")
env = a11y_common.editor_env(home)
recovery_dir = os.path.join(env["XDG_CACHE_HOME"], "broome")
env.pop("NO_AT_BRIDGE", None)
env["GTK_A11Y"] = "atspi"

results = []


def check(ok, what, detail=None):
    results.append((bool(ok), what, detail))
    return ok


def wait(cond, what):
    """Polls cond until it returns something true (returned) or TIMEOUT passes (None)."""
    value = a11y_common.poll(cond, TIMEOUT, 0.25)
    if not value:
        sys.stderr.write("timed out waiting for %s\n" % what)
    return value


def start(*args):
    return subprocess.Popen([binary] + list(args), env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)


def broome_app(pid):
    return wait(lambda: a11y_common.application(tree, pid),
                "broome (pid %d) on the accessibility bus" % pid)


def find(node, role, name):
    """The first descendant with that role and name, or None (never an exception)."""
    return next(iter(node.findChildren(lambda n: n.roleName == role and n.name == name)), None)


def frame_named(app, name):
    return wait(lambda: a11y_common.frame(app, name), "a window titled " + name)


def recovery_files():
    return sorted(glob.glob(os.path.join(recovery_dir, "*.broome")))


def kill(process):
    process.send_signal(signal.SIGKILL)
    process.wait()


def saved_time(info_path):
    for line in open(info_path, encoding="utf-8"):
        if line.startswith("Saved="):
            return datetime.datetime.fromisoformat(line.strip().split("=", 1)[1])
    return None


def recovery_dialog(app):
    return wait(lambda: find(app, "dialog", "Recover Unsaved Work"),
                "the recovery dialog")


def labels(node):
    return [n.name for n in node.findChildren(lambda n: n.roleName == "label")]


processes = []
try:
    work = os.path.join(home, "work")
    os.makedirs(work)
    walk = os.path.join(work, "walk.broome")
    other = os.path.join(work, "other.broome")
    status = subprocess.run([binary, "--export-filename=" + walk], env=env).returncode
    check(status == 0, "the demo is written to walk.broome")
    shutil.copy(walk, other)
    saved_bytes = open(walk, "rb").read()

    # 1. The editor on walk.broome; a second broome hands other.broome to it and exits.
    first = start(walk)
    processes.append(first)
    app = broome_app(first.pid)
    check(app and frame_named(app, "walk.broome"), "the editor shows walk.broome")
    second = start(other)
    try:
        code = second.wait(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        kill(second)
        code = None
    check(code == 0, "a second broome FILE exits at once (status %r)" % code)
    check(app and frame_named(app, "other.broome"),
          "the running instance opened other.broome in a window of its own")

    # 2. An edit through the bone's Name field, then the autosave of that undo step.
    window = frame_named(app, "walk.broome") if app else None
    edited = False
    if window:
        cell = wait(lambda: find(window, "table cell", "hips"),
                    "the hips row of the outliner")
        if cell:
            cell.select()
            # The bone's page of the side bar need not be the one showing.
            entry = wait(lambda: next((e for e in window.findChildren(
                lambda n: n.roleName == "text" and n.name == "Name")), None),
                "the Name field of the bone properties")
            if entry:
                entry.text = "recovered_hips"
                entry.doActionNamed("activate")
                edited = wait(lambda: a11y_common.frame(app, "• walk.broome"),
                              "the modified marker in the title")
    check(edited, "renaming a bone through the Name field marks the window modified")
    autosaved = wait(lambda: next((p for p in recovery_files()
                                   if b"recovered_hips" in open(p, "rb").read()), None),
                     "the recovery file with the edit")
    check(autosaved, "the end of the undo step wrote the recovery file")

    # 3. Killed: the next start offers the work with the time it was saved.
    info = autosaved[:-len(".broome")] + ".info" if autosaved else None
    kill(first)
    check(open(walk, "rb").read() == saved_bytes, "the saved file is as it was before the crash")
    when = saved_time(info) if info and os.path.exists(info) else None
    third = start()
    processes.append(third)
    app = broome_app(third.pid)
    dialog = recovery_dialog(app) if app else None
    texts = (wait(lambda: [t for t in labels(dialog) if "walk.broome" in t] and labels(dialog),
                  "the recovery dialog's text") or []) if dialog else []
    check(dialog, "after kill -9 the next start shows the recovery dialog")
    check(any("walk.broome" in t for t in texts), "it names the document", texts)
    check(when and any(when.strftime("%X") in t for t in texts),
          "it shows when the work was saved (%s)" % (when.strftime("%X") if when else None), texts)
    recover = find(dialog, "push button", "Recover") if dialog else None
    if recover:
        recover.doActionNamed("click")
    window = frame_named(app, "• walk.broome") if app else None
    check(window, "Recover opens the work as unsaved changes to walk.broome")
    check(autosaved and not os.path.exists(autosaved) and len(recovery_files()) == 1,
          "the old copy is gone, the new window keeps one of its own", recovery_files())
    # The new window's copy is its document as recovered.
    check(len(recovery_files()) == 1 and b"recovered_hips" in open(recovery_files()[0], "rb").read(),
          "the recovered document has the edit")

    # 4. Killed again: Discard removes the copy for good.
    kill(third)
    fourth = start()
    processes.append(fourth)
    app = broome_app(fourth.pid)
    dialog = recovery_dialog(app) if app else None
    discard = find(dialog, "push button", "Discard") if dialog else None
    if discard:
        discard.doActionNamed("click")
    check(discard and wait(lambda: not recovery_files(), "the recovery files to go"),
          "Discard removes the recovery file", recovery_files())

    # 5. A clean close leaves nothing behind and exits with 0.
    window = frame_named(app, "Demo scene") if app else None
    close = next((b for b in window.findChildren(
        lambda n: n.roleName == "push button" and n.name == "Close" and n.showing)),
        None) if window else None
    if close:
        close.doActionNamed("click")
    try:
        code = fourth.wait(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        code = None
    check(code == 0, "closing the last window ends Broome cleanly (status %r)" % code)
    leftovers = glob.glob(os.path.join(recovery_dir, "*"))
    check(not leftovers, "a clean exit leaves no recovery file", leftovers)
except Exception as error:  # a failed search or call is a failed test, not a lost plan
    import traceback
    traceback.print_exc(file=sys.stderr)
    check(False, "the test ran to its end without an exception", repr(error))
finally:
    for p in processes:
        if p.poll() is None:
            kill(p)
    bus.terminate()
    bus.wait()
    shutil.rmtree(home, ignore_errors=True)

print("1..%d" % len(results))
for i, (ok, what, detail) in enumerate(results, 1):
    print("%s %d - %s" % ("ok" if ok else "not ok", i, what))
    if not ok and detail is not None:
        print("# %r" % (detail,))
sys.exit(0 if all(ok for ok, _, _ in results) else 1)
