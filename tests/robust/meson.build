# SPDX-License-Identifier: GPL-3.0-or-later
# Robustness: saves failed at every step (fault injection), the converter killed mid-export,
# hostile numbers and sizes in files and on the command line.
robust_util = files('robust-util.c')
test('fault-save', executable('test-fault-save', 'test-fault-save.c', robust_util,
    dependencies: [io_dep], include_directories: config_inc),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'])
# Runs the broome program (src/ui) 50 times and kills it.
test('kill', executable('test-kill', 'test-kill.c', robust_util, dependencies: [io_dep]),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'], timeout: 300)
test('numbers', executable('test-numbers', 'test-numbers.c', robust_util, dependencies: [io_dep]),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'])
test('limits', executable('test-limits', 'test-limits.c', robust_util, dependencies: [io_dep]),
  env: test_env, suite: 'robust', protocol: 'tap', args: ['--tap'])
# The editor's Save (needs a display; in the ui suite too, so the sanitizer run checks it
# without LeakSanitizer, as the other GTK tests).
test('editor-save', executable('test-editor-save', 'test-editor-save.c', robust_util,
    dependencies: [ui_dep], include_directories: config_inc),
  env: test_env, suite: ['robust', 'ui'], protocol: 'tap', args: ['--tap'], timeout: 300)
