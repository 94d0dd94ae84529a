# SPDX-License-Identifier: GPL-3.0-or-later
test('reduce', executable('test-reduce', 'test-reduce.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'], timeout: 120)
# The demo scene's generator (not installed): data/demo.broome is its output.
make_demo = executable('make-demo', 'make-demo.c', dependencies: [io_dep])
test('broome-file', executable('test-broome-file', 'test-broome-file.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'], depends: [make_demo])
# BVH: import against an independent reference evaluator, malformed corpus, export round trips.
bvh_check = files('bvh-check.c', 'bvh-reference.c')
test('bvh', executable('test-bvh', 'test-bvh.c', bvh_check, dependencies: [io_dep]),
  env: test_env, suite: ['io', 'bvh'], protocol: 'tap', args: ['--tap'], timeout: 120)
test('bvh-gltf', executable('test-bvh-gltf', 'test-bvh-gltf.c', dependencies: [io_dep]),
  env: test_env, suite: ['io', 'bvh'], protocol: 'tap', args: ['--tap'], timeout: 120)
test('bvh-export', executable('test-bvh-export', 'test-bvh-export.c', bvh_check,
    dependencies: [io_dep]),
  env: test_env, suite: ['io', 'bvh'], protocol: 'tap', args: ['--tap'], timeout: 120)
# glTF: import against an independent evaluator (gltf-reference.c), malformed corpus, export
# samplers and round trips; the Khronos validator on every export runs as its own test.
test_gltf = executable('test-gltf', 'test-gltf.c', 'test-gltf-import.c', 'gltf-reference.c',
  dependencies: [io_dep])
test('gltf', test_gltf, env: test_env, suite: ['io', 'gltf'], protocol: 'tap',
  args: ['--tap', '-s', '/io/gltf/validator'], timeout: 180)
test('gltf-validator', test_gltf, env: test_env, suite: ['io', 'gltf'], protocol: 'tap',
  args: ['--tap', '-p', '/io/gltf/validator'], timeout: 300)
test('demo', executable('test-demo', 'test-demo.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'])
test('broome-save', executable('test-broome-save', 'test-broome-save.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'])
test('json-locate', executable('test-json-locate', 'test-json-locate.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'])
# The broome program itself (built in src/ui), run without a display.
test('cli', executable('test-cli', 'test-cli.c', dependencies: [io_dep]),
  env: test_env, suite: 'io', protocol: 'tap', args: ['--tap'], timeout: 120)
