# SPDX-License-Identifier: GPL-3.0-or-later
# GTK 3: application, window, viewports, timeline, dialogs.
ui_lib_sources = files(
  'broome-application.c',
  'broome-application-preload.c',
  'broome-autosave.c',
  'broome-bone-properties.c',
  'broome-clip-chooser.c',
  'broome-document.c',
  'broome-euler-fields.c',
  'broome-key-edit.c',
  'broome-keyframe-dialog.c',
  'broome-number-check.c',
  'broome-frame-log.c',
  'broome-export-dialog.c',
  'broome-file-chooser.c',
  'broome-outliner.c',
  'broome-playback.c',
  'broome-pose-panel.c',
  'broome-preferences.c',
  'broome-quad-view.c',
  'broome-rotate-drag.c',
  'broome-recovery-dialog.c',
  'broome-timeline.c',
  'broome-timeline-draw.c',
  'broome-timeline-input.c',
  'broome-timeline-select.c',
  'broome-view-state.c',
  'broome-viewport.c',
  'broome-viewport-gl.c',
  'broome-window.c',
  'broome-window-editing.c',
  'broome-window-files.c',
  'broome-window-files-app.c',
  'broome-window-files-recent.c',
)
ui_deps = [cli_dep, render_dep, gtk_dep, epoxy_dep, libm]
libbroome_ui = static_library('broome-ui', ui_lib_sources,
  dependencies: ui_deps,
  include_directories: config_inc,
)
# The resources are compiled into each program rather than the library: their constructor
# registers them, and a linker drops an unreferenced object from a static library.
ui_dep = declare_dependency(
  link_with: libbroome_ui,
  sources: ui_resources,
  include_directories: include_directories('.'),
  dependencies: ui_deps,
)

# The editor; users start it through broome (src/cli/launcher.c), which handles the command
# line without loading GTK. Both are built here so they sit side by side in the build tree.
executable('broome-editor', 'main.c',
  dependencies: ui_dep,
  include_directories: config_inc,
  install: true,
  install_dir: get_option('libexecdir'),
)
executable('broome', meson.project_source_root() / 'src' / 'cli' / 'launcher.c',
  dependencies: cli_dep,
  include_directories: config_inc,
  install: true,
)
