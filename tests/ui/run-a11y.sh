#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs an accessibility-tree test (dogtail, Debian's /usr/bin/python3) on a private session bus
# with its own AT-SPI bus: dbus-run-session, then at-spi-bus-launcher, then the test.
# Exit status 77 (meson: skipped) when there is no display, no dbus-run-session, no AT-SPI bus
# launcher or no dogtail. Usage: run-a11y.sh TEST.py [ARGS...]
set -u
test_script=${1:?usage: run-a11y.sh TEST.py [ARGS...]}
shift
python=/usr/bin/python3
launcher=/usr/libexec/at-spi-bus-launcher

skip () {
  echo "SKIP: $*"
  exit 77
}

[[ -n ${DISPLAY:-} ]] || skip "no X display"
command -v dbus-run-session >/dev/null || skip "dbus-run-session is not installed"
[[ -x $launcher ]] || skip "$launcher is not installed"
[[ -x $python ]] || skip "$python is not installed"
"$python" -c 'import dogtail.config' 2>/dev/null || skip "dogtail is not importable by $python"

if [[ -z ${BROOME_A11Y_BUS:-} ]]; then
  # Again, inside a bus of our own: nothing of the developer's session is touched.
  exec env BROOME_A11Y_BUS=1 dbus-run-session -- "$0" "$test_script" "$@"
fi

"$launcher" --launch-immediately &
bus_pid=$!
# The test asks the bus for the accessibility bus itself; give the launcher a moment to own it.
for _ in $(seq 50); do
  dbus-send --session --print-reply --dest=org.freedesktop.DBus / \
    org.freedesktop.DBus.NameHasOwner string:org.a11y.Bus 2>/dev/null | grep -q true && break
  sleep 0.1
done
unset NO_AT_BRIDGE
export GTK_A11Y=atspi
"$python" "$test_script" "$@"
status=$?
kill "$bus_pid" 2>/dev/null
wait "$bus_pid" 2>/dev/null
exit "$status"
