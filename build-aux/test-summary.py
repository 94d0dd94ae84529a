#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Prints "N passed, N failed, N skipped" from meson testlog.json files and exits 1 if any failed.
"""Usage: test-summary.py LOG [LOG...]

Each LOG is a meson testlog.json or a file in the same schema (build-aux/dev fuzz writes one
line per fuzz target), and the summary adds them all up. Counts one result per line (one JSON
object each): OK and EXPECTEDFAIL pass, SKIP is skipped, everything else that finished (FAIL,
TIMEOUT, ERROR, UNEXPECTEDPASS, INTERRUPT) fails; a missing LOG counts as one failure. The
summary is the last line printed, so CI can read it.
"""

import json
import sys

PASSED = {"OK", "EXPECTEDFAIL"}
SKIPPED = {"SKIP"}


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    passed = failed = skipped = 0
    failures = []
    for path in argv[1:]:
        try:
            with open(path, encoding="utf-8") as log:
                for number, line in enumerate(log, 1):
                    if not line.strip():
                        continue
                    try:
                        entry = json.loads(line)
                    except json.JSONDecodeError as e:
                        print(f"{path}:{number}: {e}", file=sys.stderr)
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
            print(f"test-summary: {e.strerror}: {path}", file=sys.stderr)
            failed += 1
            failures.append(f"{path}: no log")
    for failure in failures:
        print(f"failed: {failure}")
    print(f"{passed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
