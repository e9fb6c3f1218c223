# Fuzz targets: each file defines LLVMFuzzerTestOneInput for one parser or entry point. With
# -Dfuzz=true (clang) each is linked with libFuzzer for `make fuzz`; always, each is linked
# with a replay driver that `make test` runs on the target's corpus in corpus/NAME.
fuzz_support = static_library('bubbles-fuzz-support', 'input_file.cpp', 'warp_checks.cpp',
  dependencies : [warp_dep])
fuzz_support_dep = declare_dependency(link_with : fuzz_support, dependencies : [warp_dep])

fuzz_targets = {
  'shape-file' : ['shape_file.cpp', [warp_cli_dep]],
  'shape-points' : ['shape_points.cpp', [warp_dep]],
  'points-file' : ['points_file.cpp', [warp_cli_dep]],
  'config' : ['config.cpp', [config_dep]],
  'layout-state' : ['layout_state.cpp', [layout_store_dep]],
  'agenda' : ['agenda.cpp', [agenda_dep]],
  'calibration' : ['calibration.cpp', [sensing_dep]],
  'timed-rows' : ['timed_rows.cpp', [timed_rows_dep]],
  'scene' : ['scene.cpp', [sensing_dep]],
  'control' : [['control.cpp', 'test_window.cpp'], [compositor_dep]],
  'vnc-stream' : ['vnc_stream.cpp', [vnc_connection_dep]],
}

fuzz_executables = []
foreach name, target : fuzz_targets
  deps = [fuzz_support_dep] + target[1]
  replay = executable('fuzz-replay-' + name, target[0], 'replay_main.cpp',
    include_directories : project_include, dependencies : deps)
  test('fuzz-' + name, replay, args : [meson.current_source_dir() / 'corpus' / name],
    suite : 'fuzz', timeout : 300)
  if get_option('fuzz')
    fuzz_executables += executable('fuzz-' + name, target[0],
      include_directories : project_include, dependencies : deps,
      cpp_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
  endif
endforeach
