# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the launcher, AppStream metainfo, MIME types, settings schema and icons; the built
# (translated) files are what tests/meson.build validates in the 'data' suite.
data_po_dir = meson.project_source_root() / 'po'

desktop_file = i18n.merge_file(
  input: app_id + '.desktop.in',
  output: app_id + '.desktop',
  type: 'desktop',
  po_dir: data_po_dir,
  install: true,
  install_dir: datadir / 'applications',
)

metainfo_file = i18n.merge_file(
  input: app_id + '.metainfo.xml.in',
  output: app_id + '.metainfo.xml',
  type: 'xml',
  po_dir: data_po_dir,
  install: true,
  install_dir: datadir / 'metainfo',
)

mime_file = i18n.merge_file(
  input: app_id + '.mime.xml.in',
  output: app_id + '.xml',
  type: 'xml',
  po_dir: data_po_dir,
  install: true,
  install_dir: datadir / 'mime' / 'packages',
)

gschema_file = files(app_id + '.gschema.xml')
install_data(gschema_file, install_dir: datadir / 'glib-2.0' / 'schemas')
# Also compiled here, so the uninstalled editor and the tests find it through
# GSETTINGS_SCHEMA_DIR=<build>/data.
gschemas_compiled = gnome.compile_schemas(depend_files: gschema_file)

install_data('icons/hicolor/scalable/apps/' + app_id + '.svg',
  install_dir: datadir / 'icons' / 'hicolor' / 'scalable' / 'apps',
)
install_data('icons/hicolor/symbolic/apps/' + app_id + '-symbolic.svg',
  install_dir: datadir / 'icons' / 'hicolor' / 'symbolic' / 'apps',
)

# Caches of the real prefix; meson skips these for installs with --destdir.
gnome.post_install(
  glib_compile_schemas: true,
  gtk_update_icon_cache: true,
  update_desktop_database: true,
  update_mime_database: true,
)
