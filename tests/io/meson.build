# SPDX-License-Identifier: GPL-3.0-or-later
test('reduce', executable('test-reduce', 'test-reduce.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'], timeout: 120)
