#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# meson install --destdir puts everything in place, and the installed launcher, metainfo and
# schema are valid there (TAP). Usage: test-install.sh MESON SOURCE_ROOT BUILD_ROOT
set -u
usage='usage: test-install.sh MESON SOURCE_ROOT BUILD_ROOT'
meson=${1:?$usage}
srcdir=${2:?$usage}
build=${3:?$usage}
app_id=io.github.broome.Broome
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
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

# installed SUFFIX: the one installed file whose path ends in SUFFIX, whatever the prefix.
installed ()
{
  find "$dest" -type f -path "*/$1" | head -n 1
}

# run_quoted CMD...: runs it, shows its output as TAP comments, returns its status.
run_quoted ()
{
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  [[ -n $out ]] && sed 's/^/#   /' <<<"$out"
  return $rc
}

languages=()
while IFS= read -r line; do
  line=${line%%#*}
  for lang in $line; do
    languages+=("$lang")
  done
done <"$srcdir/po/LINGUAS"

echo "1..$((10 + 3 * ${#languages[@]}))"
run_quoted "$meson" install -C "$build" --destdir "$dest" --no-rebuild --quiet
result $? "meson install --destdir"

bin=$(installed bin/broome)
[[ -n $bin && -x $bin ]]
result $? "bin/broome is installed and executable"
editor=$(installed broome-editor)
[[ -n $editor && -x $editor ]]
result $? "the editor (broome-editor) is installed and executable"

desktop=$(installed "applications/$app_id.desktop")
[[ -n $desktop ]] && run_quoted desktop-file-validate "$desktop"
result $? "the installed launcher is valid (desktop-file-validate)"

metainfo=$(installed "metainfo/$app_id.metainfo.xml")
[[ -n $metainfo ]] && run_quoted appstreamcli validate --no-net "$metainfo"
result $? "the installed metainfo is valid (appstreamcli validate --no-net)"

schema=$(installed "glib-2.0/schemas/$app_id.gschema.xml")
[[ -n $schema ]] && run_quoted glib-compile-schemas --strict --dry-run "$(dirname "$schema")"
result $? "the installed schema compiles (glib-compile-schemas --strict)"

[[ -n $(installed "mime/packages/$app_id.xml") ]]
result $? "the MIME types are installed in mime/packages"
[[ -n $(installed "icons/hicolor/scalable/apps/$app_id.svg") ]]
result $? "the scalable icon is installed"
[[ -n $(installed "icons/hicolor/symbolic/apps/$app_id-symbolic.svg") ]]
result $? "the symbolic icon is installed"
# The launcher's Icon= must name the installed icon, or shells show a blank one.
[[ -n $desktop ]] && grep -qx "Icon=$app_id" "$desktop"
result $? "the launcher's icon is $app_id"

# The installed program in each language, from the installed catalogue (the prefix is not
# where the files are, so the editor is pointed at them as an uninstalled build is).
english=$([[ -n $editor ]] && LC_ALL=C.UTF-8 LANGUAGE= "$editor" --help 2>&1)
for lang in "${languages[@]}"; do
  mo=$(installed "locale/$lang/LC_MESSAGES/broome.mo")
  [[ -n $mo ]]
  result $? "the $lang translation is installed"
  translated=$([[ -n $editor && -n $mo ]] && LC_ALL=C.UTF-8 LANGUAGE=$lang \
    BROOME_LOCALEDIR=${mo%/"$lang"/LC_MESSAGES/broome.mo} "$editor" --help 2>&1)
  [[ -n $translated && $translated != "$english" ]]
  result $? "the installed editor's --help is translated with LANGUAGE=$lang"
  [[ -n $desktop ]] && grep -q "^Comment\[$lang\]=" "$desktop"
  result $? "the installed launcher has a $lang Comment"
done
exit $failed
