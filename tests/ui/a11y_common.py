# SPDX-License-Identifier: GPL-3.0-or-later
# What the accessibility-tree tests (test-a11y-editing.py, test-recovery-a11y.py) share: dogtail
# set up to stay quiet, polling the tree while it changes, the editor's private environment, and
# finding the editor's application and windows on the accessibility bus.
import os
import time


def configure_dogtail(delay, backoff, typing_delay=None):
    """Sets dogtail's options; ImportError without dogtail. delay: seconds after each action,
    backoff: seconds between the tries of a search (40 tries)."""
    from dogtail.config import config

    # Quiet (the tests' own output is what they check, TAP for one of them), and no dconf
    # question about accessibility.
    config.checkForA11y = False
    config.logDebugToStdOut = False
    config.logDebugToFile = False
    config.actionDelay = delay
    config.defaultDelay = delay
    if typing_delay is not None:
        config.typingDelay = typing_delay
    config.searchBackoffDuration = backoff
    config.searchCutoffCount = 40


def poll(cond, timeout, interval):
    """cond()'s first true value within timeout seconds, else None. An exception counts as not
    yet: the tree changes under the search."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            value = cond()
        except Exception:
            value = None
        if value:
            return value
        time.sleep(interval)
    return None


def editor_env(home):
    """The environment for broome: caches, data and settings of its own below home, and the
    untranslated interface the tests look for by name."""
    env = dict(os.environ)
    env.update({
        "XDG_CACHE_HOME": os.path.join(home, "cache"),
        "XDG_DATA_HOME": os.path.join(home, "data"),
        "XDG_CONFIG_HOME": os.path.join(home, "config"),
        "LC_ALL": "C.UTF-8",
    })
    env.pop("LANGUAGE", None)
    return env


def application(tree, pid):
    """The application on the accessibility bus whose process is pid, or None."""
    for app in tree.root.applications():
        try:
            if app.get_process_id() == pid:
                return app
        except Exception:  # an application that left the bus meanwhile
            continue
    return None


def frame(app, name):
    """app's window whose accessible name (its header bar's title) is name, or None."""
    return next((f for f in app.children if f.roleName == "frame" and f.name == name), None)
