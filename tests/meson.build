# SPDX-License-Identifier: GPL-3.0-or-later
# One test program per topic (GTest, TAP). Floors are tested with only their own library.
test_env = environment()
test_env.set('G_TEST_SRCDIR', meson.current_source_dir())
test_env.set('G_TEST_BUILDDIR', meson.current_build_dir())
test_env.set('BROOME_SHARED_DATA', meson.project_source_root() / '..' / 'shared' / 'data')
test_env.set('LC_ALL', 'C.UTF-8')
# The settings schema compiled in the build tree (data/meson.build); a memory backend, so
# tests neither need a session bus for dconf nor see or change the user's settings.
test_env.set('GSETTINGS_SCHEMA_DIR', meson.project_build_root() / 'data')
test_env.set('GSETTINGS_BACKEND', 'memory')
# Node test tools (tests/node/package.json), installed there by build-aux/dev.
test_env.set('BROOME_NODE_MODULES', meson.current_source_dir() / 'node' / 'node_modules')
# The translations as built (po/LANG/LC_MESSAGES/broome.mo), for the uninstalled program.
test_env.set('BROOME_LOCALEDIR', meson.project_build_root() / 'po')
# Autosave's recovery files and the recent-files list stay out of the developer's home.
test_env.set('XDG_CACHE_HOME', meson.current_build_dir() / 'home' / 'cache')
test_env.set('XDG_DATA_HOME', meson.current_build_dir() / 'home' / 'data')

subdir('core')
subdir('io')
subdir('render')
subdir('ui')
subdir('bench')
subdir('fuzz')
subdir('robust')

# Data files and repository rules. The launcher and metainfo are checked as built (translated)
# and as installed; the scripts print TAP.
data_tests_env = environment()
data_tests_env.set('LC_ALL', 'C.UTF-8')
desktop_file_validate = find_program('desktop-file-validate')
appstreamcli = find_program('appstreamcli')
glib_compile_schemas = find_program('glib-compile-schemas')
# The scripts call these: missing, they fail the setup rather than a test.
find_program('msgfmt')
find_program('update-mime-database')
meson_prog = find_program('meson')

test('desktop-file-validate', desktop_file_validate, args: [desktop_file], suite: 'data')
test('appstream-validate', appstreamcli,
  args: ['validate', '--no-net', '--explain', metainfo_file],
  suite: 'data')
test('gschema-strict', glib_compile_schemas,
  args: ['--strict', '--dry-run', meson.project_source_root() / 'data'],
  suite: 'data')
foreach t : [
  ['floors', 'test-floors.sh', [meson.project_source_root()]],
  ['spdx', 'test-spdx.sh', [meson.project_source_root()]],
  ['potfiles', 'test-potfiles.sh', [meson.project_source_root()]],
  ['msgfmt-check', 'test-po.sh', [meson.project_source_root()]],
  ['mime-types', 'test-mime.sh', [mime_file, desktop_file]],
  ['install-destdir', 'test-install.sh',
    [meson_prog.full_path(), meson.project_source_root(), meson.project_build_root()]],
]
  test(t[0], find_program(t[1]), args: t[2], protocol: 'tap', env: data_tests_env,
    suite: 'data')
endforeach
