#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The MIME types (TAP): the built package XML compiles with update-mime-database and maps
# *.broome and *.bvh, and the launcher claims every type Broome opens.
# Usage: test-mime.sh BUILT_MIME_XML BUILT_DESKTOP_FILE
set -u
mime_xml=${1:?usage: test-mime.sh BUILT_MIME_XML BUILT_DESKTOP_FILE}
desktop=${2:?usage: test-mime.sh BUILT_MIME_XML BUILT_DESKTOP_FILE}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
failed=0

result ()
{
  n=$((n + 1))
  if [[ $1 == 0 ]]; then
    echo "ok $n - $2"
  else
    echo "not ok $n - $2"
    failed=1
  fi
}

echo "1..9"
mkdir -p "$tmp/mime/packages"
cp "$mime_xml" "$tmp/mime/packages/"
# With the folder on the search path, so that it gives no note about it.
out=$(XDG_DATA_HOME=$tmp XDG_DATA_DIRS=$tmp update-mime-database "$tmp/mime" 2>&1)
rc=$?
[[ -n $out ]] && sed 's/^/#   /' <<<"$out"
# It warns on stderr, yet exits 0, about elements it does not understand.
[[ $rc == 0 && -z $out ]]
result $? "update-mime-database accepts $(basename "$mime_xml") without a message"

grep -qx '[0-9]*:application/x-broome:\*\.broome' "$tmp/mime/globs2"
result $? "*.broome is application/x-broome"
grep -qx 'application/x-broome application/json' "$tmp/mime/subclasses"
result $? "application/x-broome is a kind of application/json"
grep -qx '[0-9]*:application/x-bvh:\*\.bvh' "$tmp/mime/globs2"
result $? "*.bvh is application/x-bvh"
grep -q 'application/x-bvh' "$tmp/mime/magic"
result $? "application/x-bvh is recognised by content (HIERARCHY)"

claimed=$(sed -n 's/^MimeType=//p' "$desktop" | tr ';' '\n')
for type in application/x-broome application/x-bvh model/gltf+json model/gltf-binary; do
  grep -qxF "$type" <<<"$claimed"
  result $? "the launcher opens $type"
done
exit $failed
