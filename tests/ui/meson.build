# SPDX-License-Identifier: GPL-3.0-or-later
# The GTest programs of the ui suite, each test-NAME.c with what it shares with others (every one
# links test-ui-common.c), and its timeout in seconds. Those that move the real pointer run
# alone (is_parallel false): another test's window mapped over theirs would take the events.
ui_common = files('test-ui-common.c')
# One demo window at the screen's corner under X with Mesa's OpenGL (test-window-common.h).
window_common = files('test-window-common.c')
# One demo window away from that corner, synthetic events through GTK (test-editing-common.h).
editing_common = files('test-editing-common.c')
foreach t : [
  # The window, the timeline scrub and the outliner (its drag through xdotool), a screenshot;
  # skipped without a display or an OpenGL 3.3 context (build-aux/dev test: Xvfb, llvmpipe).
  ['window', window_common, 120, false],
  # The four viewports: read-back, picking by a real click (XTest), redraws, maximise.
  ['viewport', window_common, 120, false],
  # The document object needs no display.
  ['document', [], 30, true],
  # Autosave and recovery need no display; the kill loop runs children of the test program.
  ['autosave', [], 120, true],
  # The window's file work, the export dialog and the Preferences window under X (no GL).
  ['files', [], 180, true],
  # Keyframe editing through the widgets (fields, dialog, Pose panel, clips, timeline,
  # playback, arcball); skipped without a display.
  ['editing', editing_common, 120, true],
  ['editing-timeline', editing_common, 120, true],
  # What start-up does off the path to the first frame still happens; no OpenGL context needed.
  ['startup', [], 30, true],
]
  test(t[0],
    executable('test-' + t[0], 'test-' + t[0] + '.c', t[1], ui_common,
      dependencies: ui_dep,
      include_directories: config_inc,
    ),
    env: test_env,
    protocol: 'tap',
    suite: 'ui',
    timeout: t[2],
    is_parallel: t[3],
  )
endforeach

# Keyframe editing through the accessibility tree (dogtail): run-a11y.sh gives it private session
# and accessibility buses, and exits 77 (skipped) without a display, AT-SPI or dogtail. It moves
# the real pointer, so it runs alone.
a11y_editing_env = environment()
a11y_editing_env.set('GSETTINGS_SCHEMA_DIR', meson.project_build_root() / 'data')
a11y_editing_env.set('GSETTINGS_BACKEND', 'memory')
a11y_editing_env.set('BROOME_LOCALEDIR', meson.project_build_root() / 'po')
a11y_editing_env.set('BROOME_BINARY', meson.project_build_root() / 'src' / 'ui' / 'broome')
a11y_editing_env.set('BROOME_A11Y_SCREENSHOT',
  meson.current_build_dir() / 'a11y-editing-failure.png')
test('a11y-editing', find_program('run-a11y.sh'),
  args: [files('test-a11y-editing.py')],
  env: a11y_editing_env,
  protocol: 'exitcode',
  suite: 'ui',
  is_parallel: false,
  timeout: 300,
)

# The French interface (LANGUAGE=fr) from the translations built in po/: the command line's
# --help, the built launcher and metainfo, and the window and dialogs under X.
i18n_env = environment()
i18n_env.set('G_TEST_SRCDIR', meson.project_source_root() / 'tests')
i18n_env.set('G_TEST_BUILDDIR', meson.project_build_root() / 'tests')
i18n_env.set('GSETTINGS_SCHEMA_DIR', meson.project_build_root() / 'data')
i18n_env.set('GSETTINGS_BACKEND', 'memory')
i18n_env.set('XDG_CACHE_HOME', meson.project_build_root() / 'tests' / 'home' / 'cache')
i18n_env.set('XDG_DATA_HOME', meson.project_build_root() / 'tests' / 'home' / 'data')
i18n_env.set('LC_ALL', 'C.UTF-8')
i18n_env.set('LANGUAGE', 'fr')
i18n_env.set('BROOME_LOCALEDIR', meson.project_build_root() / 'po')
i18n_env.set('BROOME_BINARY', meson.project_build_root() / 'src' / 'ui' / 'broome')
i18n_env.set('BROOME_DESKTOP_FILE', meson.project_build_root() / 'data' / app_id + '.desktop')
i18n_env.set('BROOME_METAINFO_FILE',
  meson.project_build_root() / 'data' / app_id + '.metainfo.xml')
test('i18n',
  executable('test-i18n', 'test-i18n.c', ui_common,
    dependencies: ui_dep,
    include_directories: config_inc,
  ),
  env: i18n_env,
  protocol: 'tap',
  suite: 'ui',
  timeout: 60,
)

# Crash recovery and the single instance through the accessibility tree, with dogtail from
# Debian's Python (the python3 first on PATH may be another one without it).
a11y_env = environment()
a11y_env.set('GSETTINGS_SCHEMA_DIR', meson.project_build_root() / 'data')
a11y_env.set('GSETTINGS_BACKEND', 'memory')
a11y_env.set('BROOME_LOCALEDIR', meson.project_build_root() / 'po')
a11y_env.set('BROOME_BINARY', meson.project_build_root() / 'src' / 'ui' / 'broome')
test('recovery-a11y', find_program('/usr/bin/python3'),
  args: [files('test-recovery-a11y.py')],
  env: a11y_env,
  protocol: 'tap',
  suite: 'ui',
  timeout: 300,
  # Its windows open where other GUI tests move the pointer and type.
  is_parallel: false,
)
