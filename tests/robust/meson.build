# SPDX-License-Identifier: GPL-3.0-or-later
# Robustness: saves failed at every step (fault injection), the converter killed mid-export,
# hostile numbers and sizes in files and on the command line.
robust_util = files('robust-util.c')
test('fault-save', executable('test-fault-save', 'test-fault-save.c', robust_util,
    dependencies: [io_dep], include_directories: config_inc),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'])
# Runs the broome program (src/ui) 50 times and kills it. The kill loops are also in the suite
# "kill", which the sanitizer run leaves out: what SIGKILL leaves on disk does not depend on
# the sanitizers, and 100 sanitized start-ups of the program and the editor would take most of
# the CI budget.
test('kill', executable('test-kill', 'test-kill.c', robust_util, dependencies: [io_dep]),
  env: test_env, suite: ['robust', 'kill'], protocol: 'tap', args: ['--tap'], timeout: 300)
test('numbers', executable('test-numbers', 'test-numbers.c', robust_util, dependencies: [io_dep]),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'])
# Scans a 64 MiB file twice, which takes a while under the sanitizers.
test('limits', executable('test-limits', 'test-limits.c', robust_util, dependencies: [io_dep]),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'], timeout: 180)
# The editor's Save (needs a display; in the ui suite too, so the sanitizer run checks it
# without LeakSanitizer, as the other GTK tests).
test_editor_save = executable('test-editor-save', 'test-editor-save.c', robust_util,
  dependencies: [ui_dep], include_directories: config_inc)
test('editor-save', test_editor_save, env: test_env, suite: ['robust', 'ui'], protocol: 'tap',
  args: ['--tap', '-s', '/robust/editor/kill-during-save'])
test('editor-kill', test_editor_save, env: test_env, suite: ['robust', 'ui', 'kill'],
  protocol: 'tap', args: ['--tap', '-p', '/robust/editor/kill-during-save'], timeout: 300)
# Hostile numbers on the command line of the broome program (src/ui).
test('cli-numbers', executable('test-cli-numbers', 'test-cli-numbers.c', robust_util,
    dependencies: [io_dep]),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'], timeout: 120)
# Numbers typed into the dialogs' spin buttons (needs a display; in the ui suite too).
test('number-check', executable('test-number-check', 'test-number-check.c',
    dependencies: [ui_dep], include_directories: config_inc),
  env: test_env, suite: ['robust', 'ui'], protocol: 'tap', args: ['--tap'])
