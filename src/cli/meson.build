# SPDX-License-Identifier: GPL-3.0-or-later
# The command line: export, --info, --print-pose. core + io only, so it runs without a display.
cli_sources = files('cli.c', 'cli-print.c')
libbroome_cli = static_library('broome-cli', cli_sources,
  dependencies: [io_dep],
  include_directories: config_inc,
)
cli_dep = declare_dependency(
  link_with: libbroome_cli,
  include_directories: include_directories('.'),
  dependencies: [io_dep],
)
