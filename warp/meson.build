# warp/: pure geometry, Eigen only. No wlroots header may appear here.
warp_sources = files(
  'boundary_locator.cpp',
  'bucket_grid.cpp',
  'curve_ops.cpp',
  'field_lines.cpp',
  'field_system.cpp',
  'fold_repair.cpp',
  'geometry.cpp',
  'multigrid_solver.cpp',
  'potential_field.cpp',
  'shape.cpp',
  'sor_solver.cpp',
  'warp.cpp',
  'warp_mesh.cpp',
)

warp_lib = static_library('bubbles-warp', warp_sources,
  dependencies : [eigen_dep],
  include_directories : include_directories('..'),
)

warp_dep = declare_dependency(
  link_with : warp_lib,
  dependencies : [eigen_dep],
  include_directories : include_directories('..'),
)

subdir('tools')
