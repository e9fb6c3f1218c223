# Benchmarks print figures; they are not tests.
render_bench = executable('render-bench', 'render_bench.cpp', dependencies : [render_core_dep, warp_dep])
layout_bench = executable('layout-bench', 'layout_bench.cpp', dependencies : [layout_dep, warp_dep])
vnc_bench = executable('vnc-bench', 'vnc_bench.cpp', dependencies : [xcb_dep])
sensing_bench = executable('sensing-bench', 'sensing_bench.cpp',
  dependencies : [layout_dep, sensing_dep, warp_dep])
