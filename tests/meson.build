warp_test_exe = executable('warp-tests',
  'warp/test_shape.cpp',
  'warp/test_warp.cpp',
  'warp/test_curve_ops.cpp',
  'warp/test_field.cpp',
  'warp/test_field_lines.cpp',
  dependencies : [warp_dep, gtest_dep])
test('warp', warp_test_exe, suite : 'warp', timeout : 300)

warp_cli_test_exe = executable('warp-cli-tests', 'warp/test_cli.cpp',
  dependencies : [gtest_dep, json_dep])
test('warp-cli', warp_cli_test_exe, suite : 'warp', timeout : 300,
  env : [
    'WARP_TOOL=' + warp_tool.full_path(),
    'WARP_BENCH=' + warp_bench.full_path(),
    'WARP_VIZ=' + warp_viz.full_path(),
  ],
  depends : [warp_tool, warp_bench, warp_viz])
