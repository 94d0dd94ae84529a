# SPDX-License-Identifier: GPL-3.0-or-later
# The drawing floor: cameras, scene building and picking without a display; the GL renderer on
# an offscreen EGL context (exit status 77, skipped, when none can be made).
render_fixture = files('render-fixture.c')
foreach t : ['camera', 'pick', 'scene', 'trail', 'arcball']
  test('render-' + t,
    executable('test-render-' + t, 'test-' + t + '.c', render_fixture,
      dependencies: [render_dep],
      include_directories: config_inc,
    ),
    env: test_env, suite: 'render', protocol: 'tap', args: ['--tap'], timeout: 120)
endforeach
# Exit-code protocol: meson's TAP reader counts exit status 77 as an error, not a skip.
test('render-gl',
  executable('test-render-gl', 'test-renderer.c', render_fixture,
    dependencies: [render_dep, dependency('gdk-pixbuf-2.0')],
    include_directories: config_inc,
  ),
  env: test_env, suite: 'render', protocol: 'exitcode', timeout: 120)
