# SPDX-License-Identifier: GPL-3.0-or-later
test('reduce', executable('test-reduce', 'test-reduce.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'], timeout: 120)
# The demo scene's generator (not installed): data/demo.broome is its output.
make_demo = executable('make-demo', 'make-demo.c', dependencies: [io_dep])
test('broome-file', executable('test-broome-file', 'test-broome-file.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'], depends: [make_demo])
