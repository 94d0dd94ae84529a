# SPDX-License-Identifier: GPL-3.0-or-later
# The editor under X (Xvfb and Mesa's software GL in build-aux/dev test); skipped (77) without a
# display or an OpenGL 3.3 context.
test_window = executable('test-window', 'test-window.c',
  dependencies: ui_dep,
  include_directories: config_inc,
)
test('window', test_window,
  env: test_env,
  protocol: 'tap',
  suite: 'ui',
  timeout: 120,
)

# The document object needs no display.
test('document',
  executable('test-document', 'test-document.c',
    dependencies: ui_dep,
    include_directories: config_inc,
  ),
  env: test_env,
  protocol: 'tap',
  suite: 'ui',
)

# Autosave and recovery need no display; the kill loop runs children of the test program.
test('autosave',
  executable('test-autosave', 'test-autosave.c',
    dependencies: ui_dep,
    include_directories: config_inc,
  ),
  env: test_env,
  protocol: 'tap',
  suite: 'ui',
  timeout: 120,
)

# The window's file work, the export dialog and the Preferences window under X (no GL needed).
test('files',
  executable('test-files', 'test-files.c',
    dependencies: ui_dep,
    include_directories: config_inc,
  ),
  env: test_env,
  protocol: 'tap',
  suite: 'ui',
  timeout: 180,
)

# Keyframe editing through the widgets (fields, dialog, Pose panel, clips, timeline, playback,
# arcball); skipped without a display.
editing_common = files('test-editing-common.c')
foreach t : ['editing', 'editing-timeline']
  test(t,
    executable('test-' + t, 'test-' + t + '.c', editing_common,
      dependencies: ui_dep,
      include_directories: config_inc,
    ),
    env: test_env,
    protocol: 'tap',
    suite: 'ui',
    timeout: 120,
  )
endforeach
