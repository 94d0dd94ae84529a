# SPDX-License-Identifier: GPL-3.0-or-later
# One test program per topic (GTest, TAP). Floors are tested with only their own library.
test_env = environment()
test_env.set('G_TEST_SRCDIR', meson.current_source_dir())
test_env.set('G_TEST_BUILDDIR', meson.current_build_dir())
test_env.set('BROOME_SHARED_DATA', meson.project_source_root() / '..' / 'shared' / 'data')
test_env.set('LC_ALL', 'C.UTF-8')

subdir('core')
subdir('io')
subdir('render')
subdir('ui')
