#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Prints "N passed, N failed, N skipped" from a meson testlog.json and exits 1 if any failed.
"""Usage: test-summary.py BUILDDIR/meson-logs/testlog.json

Counts one result per test (the log has one JSON object per line): OK and EXPECTEDFAIL pass,
SKIP is skipped, everything else that finished (FAIL, TIMEOUT, ERROR, UNEXPECTEDPASS,
INTERRUPT) fails. The summary is the last line printed, so CI can read it.
"""

import json
import sys

PASSED = {"OK", "EXPECTEDFAIL"}
SKIPPED = {"SKIP"}


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    passed = failed = skipped = 0
    failures = []
    try:
        with open(argv[1], encoding="utf-8") as log:
            for number, line in enumerate(log, 1):
                if not line.strip():
                    continue
                try:
                    entry = json.loads(line)
                except json.JSONDecodeError as e:
                    print(f"{argv[1]}:{number}: {e}", file=sys.stderr)
                    failed += 1
                    continue
                result = entry.get("result")
                if result in PASSED:
                    passed += 1
                elif result in SKIPPED:
                    skipped += 1
                else:
                    failed += 1
                    failures.append(f"{entry.get('name', '?')}: {result}")
    except OSError as e:
        # No log means meson test never ran a test (a build or setup error it printed).
        print(f"test-summary: {e.strerror}: {argv[1]}", file=sys.stderr)
        failed += 1
    for failure in failures:
        print(f"failed: {failure}")
    print(f"{passed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
