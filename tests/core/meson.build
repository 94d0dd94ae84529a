# SPDX-License-Identifier: GPL-3.0-or-later
# Rotation library (quat.h, euler.h); graphene only as an independent reference, never linked
# into the app.
foreach t : ['quat', 'slerp', 'euler']
  test(t, executable('test-' + t, 'test-' + t + '.c', dependencies: [core_dep]),
    env: test_env, suite: 'core', protocol: 'tap', args: ['--tap'], timeout: 120)
endforeach
# The model: tracks, skeleton/clips/document, sampling, commands, undo.
foreach t : ['track', 'skeleton', 'sample', 'sample-cache', 'command', 'undo', 'euler-filter']
  test(t, executable('test-' + t, 'test-' + t + '.c', dependencies: [core_dep]),
    env: test_env, suite: 'core', protocol: 'tap', args: ['--tap'], timeout: 120)
endforeach
graphene_dep = dependency('graphene-1.0', required: get_option('graphene_tests'))
if graphene_dep.found()
  test('graphene', executable('test-graphene', 'test-graphene.c',
      dependencies: [core_dep, graphene_dep]),
    env: test_env, suite: 'core', protocol: 'tap', args: ['--tap'], timeout: 120)
endif
# Benchmark, not a test: `meson test --benchmark`. Compares with graphene when it is there.
benchmark('rotation', executable('bench-rotation', 'bench-rotation.c',
    dependencies: graphene_dep.found() ? [core_dep, graphene_dep] : [core_dep],
    c_args: graphene_dep.found() ? ['-DHAVE_GRAPHENE'] : []),
  suite: 'core', timeout: 600)
