# SPDX-License-Identifier: GPL-3.0-or-later
ui_resources = gnome.compile_resources('broome-resources',
  'broome.gresource.xml',
  c_name: 'broome',
)
