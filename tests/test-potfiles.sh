#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# po/POTFILES is complete (TAP): every file under src/ and ui/ with a string marked for
# translation is listed, and every listed file exists. Usage: test-potfiles.sh SOURCE_ROOT
set -u
root=${1:?usage: test-potfiles.sh SOURCE_ROOT}
cd "$root" || exit 1
potfiles=po/POTFILES

# gettext's C keywords as glib's preset passes them to xgettext (_, N_, C_, NC_, Q_, and the
# plural forms), not preceded by an identifier character, or GtkBuilder's attribute.
keywords='N?C?_|Q_|g_dngettext|g_dpgettext2?|ngettext|g_dcgettext'
marked="(^|[^A-Za-z0-9_])($keywords)[[:space:]]*\\(|translatable=\"yes\""

listed=()
if [[ -f $potfiles ]]; then
  while IFS= read -r line; do
    line=${line%%#*}
    line=${line//[[:space:]]/}
    [[ -n $line ]] && listed+=("$line")
  done <"$potfiles"
fi

marked_files=()
while IFS= read -r f; do
  marked_files+=("$f")
done < <(grep -rlE --exclude='*~' --exclude='*.swp' "$marked" src ui 2>/dev/null | sort)

echo "1..$((1 + ${#listed[@]} + ${#marked_files[@]}))"
n=1
failed=0
if [[ -f $potfiles ]]; then
  echo "ok $n - $potfiles exists"
else
  echo "not ok $n - $potfiles is missing"
  failed=1
fi

for f in "${listed[@]}"; do
  n=$((n + 1))
  if [[ -f $f ]]; then
    echo "ok $n - listed $f exists"
  else
    echo "not ok $n - $potfiles lists $f, which does not exist"
    failed=1
  fi
done

is_listed ()
{
  local l
  for l in "${listed[@]}"; do
    [[ $l == "$1" ]] && return 0
  done
  return 1
}

for f in "${marked_files[@]}"; do
  n=$((n + 1))
  if is_listed "$f"; then
    echo "ok $n - $f is in $potfiles"
  else
    echo "not ok $n - $f has strings marked for translation but is not in $potfiles"
    grep -nE "$marked" "$f" | head -n 3 | sed 's/^/#   /'
    failed=1
  fi
done
exit $failed
