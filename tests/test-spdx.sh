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
  [[ $(head -c 2 "$1" 2>/dev/null) == '#!' ]]
}

files=()
while IFS= read -r -d '' f; do
  f=${f#./}
  is_source "$f" && files+=("$f")
done < <(find . \( -name .git -o -name '_build*' -o -name node_modules \
  -o -path ./tests/fuzz/corpus \) -prune -o -type f \( -path './src/*' -o -path './tests/*' -o -path './build-aux/*' -o -path './ui/*' \
  -o -path './data/*' -o -path './po/*' -o -path './.ci/*' -o -name meson.build \
  -o -name meson_options.txt \) -print0 | sort -z)

echo "1..${#files[@]}"
n=0
failed=0
for f in "${files[@]}"; do
  n=$((n + 1))
  if head -n 5 "$f" | grep -q 'SPDX-License-Identifier: [A-Za-z0-9.+-]'; then
    echo "ok $n - $f"
  else
    echo "not ok $n - $f has no SPDX-License-Identifier line in its first 5 lines"
    failed=1
  fi
done
exit $failed
