# sensing/: cameras and image processing, OpenCV only (and warp/'s geometry types). No
# wlroots header may appear here.
opencv_dep = dependency('opencv4', include_type : 'system')

sensing_lib = static_library('bubbles-sensing',
  'assignment.cpp',
  'calibration.cpp',
  'frame_source.cpp',
  'laser_colours.cpp',
  'laser_detector.cpp',
  'laser_tracker.cpp',
  'motion_filter.cpp',
  'obstacle_mask.cpp',
  'sensing_thread.cpp',
  'surface_scanner.cpp',
  'tabletop_sim.cpp',
  dependencies : [opencv_dep, eigen_dep, json_dep, thread_dep],
  include_directories : include_directories('..'),
)

sensing_dep = declare_dependency(
  link_with : sensing_lib,
  dependencies : [opencv_dep, eigen_dep, json_dep, thread_dep],
  include_directories : include_directories('..'),
)

bubbles_sense = executable('bubbles-sense', 'tools/bubbles_sense.cpp',
  dependencies : [sensing_dep], install : true)
