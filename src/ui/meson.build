# SPDX-License-Identifier: GPL-3.0-or-later
# GTK 3: application, window, viewports, timeline, dialogs.
ui_sources = files(
  'main.c',
)
executable('broome', ui_sources, ui_resources,
  dependencies: [cli_dep, render_dep, gtk_dep, epoxy_dep],
  include_directories: config_inc,
  install: true,
)
