# SPDX-License-Identifier: GPL-3.0-or-later
# Plain C11 + libm + GLib. No GTK, GDK, GL or cJSON here.
core_sources = files(
  'quat.c',
  'euler.c',
  'track.c',
  'skeleton.c',
  'clip.c',
  'document.c',
  'sample.c',
  'sample-cursor.c',
  'sample-pose.c',
  'command.c',
  'command-track.c',
  'command-bone.c',
  'command-clip.c',
  'undo.c',
  'euler-filter.c',
)

core_deps = [glib_dep, libm]
libbroome_core = static_library('broome-core', core_sources,
  dependencies: core_deps,
  include_directories: config_inc,
)
core_dep = declare_dependency(
  link_with: libbroome_core,
  include_directories: [include_directories('.'), config_inc],
  dependencies: core_deps,
)
