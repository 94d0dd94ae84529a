#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every source file carries an SPDX licence line near its top (TAP, one line per file).
# Usage: test-spdx.sh SOURCE_ROOT
set -u
root=${1:?usage: test-spdx.sh SOURCE_ROOT}
cd "$root" || exit 1

# Source: code, build files, templates, scripts (by extension or a #! line). Data that cannot
# hold a comment (JSON, BVH, glTF, fuzz corpora) is not source.
is_source ()
{
  case $1 in
    *.c | *.h | *.py | *.sh | *.bash | *.js | *.mjs | *.cjs | *.ui | *.xml | *.in | *.css \
      | *.glsl | *.vert | *.frag | *.svg | */meson.build | meson.build | meson_options.txt)
      return 0
      ;;
  esac
  local first=
  read -r -n 2 first <"$1" 2>/dev/null
  [[ $first == '#!' ]]
}

files=()
while IFS= read -r -d '' f; do
  f=${f#./}
  is_source "$f" && files+=("$f")
done < <(find . \( -name .git -o -name '_build*' -o -name node_modules \
  -o -path ./tests/fuzz/corpus \) -prune -o -type f \( -path './src/*' -o -path './tests/*' \
  -o -path './build-aux/*' -o -path './ui/*' \
  -o -path './data/*' -o -path './po/*' -o -path './.ci/*' -o -name meson.build \
  -o -name meson_options.txt \) -print0 | sort -z)

echo "1..${#files[@]}"
n=0
failed=0
nonempty=()
for f in "${files[@]}"; do
  if [[ -s $f ]]; then
    nonempty+=("$f")
  else
    n=$((n + 1))
    echo "not ok $n - $f is empty: it has no SPDX-License-Identifier line"
    failed=1
  fi
done
((${#nonempty[@]} > 0)) || exit $failed
# One awk over every file (a process per file is slow on a loaded machine): one TAP line each.
awk -v n="$n" -v bad="$failed" '
  function report() {
    if (file == "") return
    n++
    if (found) print "ok " n " - " file
    else {
      print "not ok " n " - " file " has no SPDX-License-Identifier line in its first 5 lines"
      bad = 1
    }
  }
  FNR == 1 { report(); file = FILENAME; found = 0 }
  FNR <= 5 && /SPDX-License-Identifier: [A-Za-z0-9.+-]/ { found = 1 }
  END { report(); exit bad }
' "${nonempty[@]}"
