#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Keeps the floors honest (TAP): no GTK, GDK or GL headers in core, io and the command line,
# no GTK or GDK in render.
# Usage: test-floors.sh SOURCE_ROOT
set -u
root=${1:?usage: test-floors.sh SOURCE_ROOT}
n=0
failed=0

# check FLOOR WHAT REGEX: one TAP line; lists each offending #include.
check ()
{
  local floor=$1 what=$2 regex=$3 hits
  n=$((n + 1))
  if [[ ! -d $root/$floor ]]; then
    echo "not ok $n - $floor has no $what headers (no such folder)"
    failed=1
    return
  fi
  hits=$(grep -rnE --include='*.c' --include='*.h' \
    "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($regex)/" "$root/$floor" 2>/dev/null)
  if [[ -n $hits ]]; then
    echo "not ok $n - $floor includes $what headers"
    sed "s|^$root/|# |" <<<"$hits"
    failed=1
  else
    echo "ok $n - $floor includes no $what headers"
  fi
}

echo "1..4"
check src/core "GTK, GDK, GL or cJSON" 'gtk|gdk|epoxy|GL|cjson'
check src/io "GTK, GDK or GL" 'gtk|gdk|epoxy|GL'
# The command line converts files without a display.
check src/cli "GTK, GDK or GL" 'gtk|gdk|epoxy|GL'
check src/render "GTK or GDK" 'gtk|gdk'
exit $failed
