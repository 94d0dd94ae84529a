# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets for every loader and a round trip through each format. The normal suite replays
# each target's corpus (corpus/TARGET, regression inputs included) with any compiler; with
# -Dfuzzing=true (clang) the libFuzzer programs are built too: build-aux/dev fuzz runs them.
fuzz_common = files('fuzz-common.c')
fuzz_targets = ['broome', 'broome-roundtrip', 'bvh', 'bvh-roundtrip', 'gltf', 'gltf-roundtrip']
if get_option('fuzzing') and cc.get_id() != 'clang'
  error('-Dfuzzing=true needs clang (CC=clang): libFuzzer is part of its runtime')
endif
foreach t : fuzz_targets
  source = 'fuzz-' + t + '.c'
  replay = executable('replay-' + t, source, 'replay.c', fuzz_common,
    dependencies: [io_dep],
    c_args: ['-DFUZZ_TARGET="' + t + '"'])
  test('replay-' + t, replay,
    args: ['--tap', meson.current_source_dir() / 'corpus' / t],
    env: test_env, suite: 'fuzz', protocol: 'tap', timeout: 300)
  if get_option('fuzzing')
    executable('fuzz-' + t, source, fuzz_common,
      dependencies: [io_dep],
      c_args: ['-fsanitize=fuzzer'],
      link_args: ['-fsanitize=fuzzer'])
  endif
endforeach
