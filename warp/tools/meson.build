warp_cli = static_library('bubbles-warp-cli', 'cli_support.cpp',
  dependencies : [warp_dep, json_dep])
warp_cli_dep = declare_dependency(link_with : warp_cli, dependencies : [warp_dep, json_dep])

warp_tool = executable('warp-tool', 'warp_tool.cpp',
  dependencies : [warp_cli_dep], install : true)
warp_viz = executable('warp-viz', 'warp_viz.cpp',
  dependencies : [warp_cli_dep, cairo_dep], install : true)
warp_bench = executable('warp-bench', 'warp_bench.cpp',
  dependencies : [warp_cli_dep], install : true)
