# SPDX-License-Identifier: GPL-3.0-or-later
# core + cJSON + GIO. No GTK, GDK or GL here.
io_sources = files(
  'io.c',
  'json-locate.c',
  'atomic-file.c',
  'broome-file.c',
  'broome-file-write.c',
  'demo.c',
  'demo-blob.c',
  'bvh-import.c',
  'bvh-hierarchy.c',
  'bvh-gltf.c',
  'bvh-scan.c',
  'bvh-export.c',
  'gltf-import.c', 'gltf-import-data.c',
  'gltf-export.c', 'gltf-export-anim.c', 'gltf-skin.c', 'gltf-import-anim.c',
  'resample.c',
  'reduce.c',
)

# The demo scene, shipped as a resource so the command line has it without a display.
demo_resources = gnome.compile_resources('demo-resources',
  meson.project_source_root() / 'data' / 'demo.gresource.xml',
  source_dir: meson.project_source_root() / 'data',
  c_name: 'b_demo',
)

io_deps = [core_dep, gio_dep, cjson_dep, libm]
libbroome_io = static_library('broome-io', io_sources, demo_resources,
  dependencies: io_deps,
  include_directories: config_inc,
)
# The demo scene also as a blob of the loaded document (demo-blob.h), which starting the
# command line or the editor reads instead of parsing the text.
make_demo_blob = executable('make-demo-blob', 'make-demo-blob.c',
  link_with: libbroome_io,
  dependencies: io_deps,
  include_directories: config_inc,
)
demo_blob_data = custom_target('demo-blob-data',
  input: meson.project_source_root() / 'data' / 'demo.broome',
  output: 'demo-blob-data.c',
  command: [make_demo_blob, '@INPUT@', '@OUTPUT@'],
)
libbroome_demo_blob = static_library('broome-demo-blob', demo_blob_data,
  dependencies: [glib_dep],
)
io_dep = declare_dependency(
  link_with: [libbroome_io, libbroome_demo_blob],
  include_directories: include_directories('.'),
  dependencies: io_deps,
  sources: demo_resources[1],
)
