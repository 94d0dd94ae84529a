# SPDX-License-Identifier: GPL-3.0-or-later
# core + libepoxy: draws a pose into whatever GL framebuffer is bound. No GTK here.
render_sources = files(
  'camera.c',
  'arcball.c',
  'scene.c',
  'scene-onion.c',
  'scene-compare.c',
  'renderer.c',
  'renderer-draw.c',
  'renderer-lines.c',
  'renderer-under-pose.c',
  'renderer-shapes.c',
)
render_deps = [core_dep, epoxy_dep, libm]
libbroome_render = static_library('broome-render', render_sources,
  dependencies: render_deps,
  include_directories: config_inc,
)
render_dep = declare_dependency(
  link_with: libbroome_render,
  include_directories: include_directories('.'),
  dependencies: render_deps,
)
