# SPDX-License-Identifier: GPL-3.0-or-later
# Rotation library (quat.h, euler.h); graphene only as an independent reference, never linked
# into the app.
foreach t : ['quat', 'slerp']
  test(t, executable('test-' + t, 'test-' + t + '.c', dependencies: [core_dep]),
    env: test_env, suite: 'core', protocol: 'tap', args: ['--tap'], timeout: 120)
endforeach
