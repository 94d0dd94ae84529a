# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks of issue 8, not tests: `meson test --benchmark --suite bench`, or all of them with
# the peers side by side through `build-aux/dev bench`. They print figures and never fail on
# them.
bench_common = static_library('bench-common', 'bench-common.c', dependencies: [core_dep])
bench_common_dep = declare_dependency(link_with: bench_common, dependencies: [core_dep],
  include_directories: include_directories('.'))

bench_sample = executable('bench-sample', 'bench-sample.c', dependencies: [bench_common_dep])
benchmark('sample', bench_sample, suite: 'bench', timeout: 600)

# The floor of the BVH -> glTF conversion figure: reading every number of the file with strtof.
bench_strtof = executable('bench-strtof', 'bench-strtof.c')

bench_reduce = executable('bench-reduce', 'bench-reduce.c', dependencies: [bench_common_dep, io_dep])
benchmark('reduce', bench_reduce, suite: 'bench', env: test_env, timeout: 1800)

# The renderer alone on an offscreen context: figure 4's four views without the toolkit.
bench_draw = executable('bench-draw', 'bench-draw.c',
  dependencies: [bench_common_dep, io_dep, render_dep],
  include_directories: config_inc,
  c_args: ['-DBENCH_SHADER_DIR="' + (meson.project_source_root() / 'ui' / 'shaders') + '"'])
benchmark('draw', bench_draw, suite: 'bench', timeout: 600)
benchmark('draw-inbetweens', bench_draw, args: ['--inbetweens'], suite: 'bench', timeout: 600)
