#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Translations are well formed (TAP): msgfmt --check for every po/*.po, and po/LINGUAS names
# exactly the translations there are. Usage: test-po.sh SOURCE_ROOT
set -u
root=${1:?usage: test-po.sh SOURCE_ROOT}
cd "$root/po" || exit 1

linguas=()
if [[ -f LINGUAS ]]; then
  while IFS= read -r line; do
    line=${line%%#*}
    for lang in $line; do
      linguas+=("$lang")
    done
  done <LINGUAS
fi
pos=()
for f in *.po; do
  [[ -f $f ]] && pos+=("$f")
done

in_linguas ()
{
  local l
  for l in "${linguas[@]}"; do
    [[ $l == "$1" ]] && return 0
  done
  return 1
}

echo "1..$((1 + ${#pos[@]} * 2 + ${#linguas[@]}))"
n=1
failed=0
if [[ -f LINGUAS ]]; then
  echo "ok $n - po/LINGUAS exists"
else
  echo "not ok $n - po/LINGUAS is missing"
  failed=1
fi

for f in "${pos[@]}"; do
  n=$((n + 1))
  if out=$(msgfmt --check --output-file=/dev/null "$f" 2>&1); then
    echo "ok $n - msgfmt --check $f"
  else
    echo "not ok $n - msgfmt --check $f"
    sed 's/^/#   /' <<<"$out"
    failed=1
  fi
  n=$((n + 1))
  if in_linguas "${f%.po}"; then
    echo "ok $n - ${f%.po} is in po/LINGUAS"
  else
    echo "not ok $n - po/$f exists but ${f%.po} is not in po/LINGUAS (it would not be built)"
    failed=1
  fi
done

for lang in "${linguas[@]}"; do
  n=$((n + 1))
  if [[ -f $lang.po ]]; then
    echo "ok $n - po/$lang.po exists"
  else
    echo "not ok $n - po/LINGUAS names $lang but po/$lang.po does not exist"
    failed=1
  fi
done
exit $failed
