wlroots_dep = dependency('wlroots', version : ['>= 0.15.0', '< 0.16.0'], include_type : 'system')
wayland_server_dep = dependency('wayland-server', include_type : 'system')
xkbcommon_dep = dependency('xkbcommon', include_type : 'system')
pixman_dep = dependency('pixman-1', include_type : 'system')
gles2_dep = dependency('glesv2', include_type : 'system')
egl_dep = dependency('egl', include_type : 'system')
libinput_dep = dependency('libinput', include_type : 'system')
xcb_dep = dependency('xcb', include_type : 'system')
pangocairo_compositor_dep = dependency('pangocairo', include_type : 'system')

embed_text = find_program(meson.project_source_root() / 'scripts/embed-text')
shader_headers = []
foreach shader : ['mesh.vert', 'mesh.frag', 'mesh_external.frag']
  name = shader.replace('.', '_')
  shader_headers += custom_target(name,
    input : 'render/shaders' / shader,
    output : name + '.hpp',
    command : [embed_text, 'shader_' + name, '@INPUT@', '@OUTPUT@'])
endforeach

# The CPU half of painting, free of wlroots, so that it can be tested and measured alone.
render_core = static_library('bubbles-render-core',
  'render/draw_mesh.cpp', 'render/mesh_raster.cpp', 'render/occlusion.cpp',
  include_directories : project_include,
  dependencies : [eigen_dep])
render_core_dep = declare_dependency(link_with : [render_core, warp_lib],
  include_directories : project_include, dependencies : [eigen_dep])

# The configuration installed with the program is also the one built in, for a session run
# from the build tree or with no file at all.
default_config_header = custom_target('default_config',
  input : meson.project_source_root() / 'data/config',
  output : 'default_config.hpp',
  command : [embed_text, 'default_config', '@INPUT@', '@OUTPUT@'])
install_data(meson.project_source_root() / 'data/config',
  install_dir : get_option('sysconfdir') / 'xdg/bubbles')
# Every operation's name, arguments and help, shared by the control server, the `bind` parser
# and bubblectl.
operation_schema_lib = static_library('bubbles-operation-schema', 'control/operation_schema.cpp',
  include_directories : project_include, dependencies : [json_dep])
operation_schema_dep = declare_dependency(link_with : operation_schema_lib,
  include_directories : project_include, dependencies : [json_dep])
config_lib = static_library('bubbles-config', 'config/config.cpp', 'config/binding.cpp',
  'config/input_settings.cpp',
  default_config_header,
  include_directories : project_include,
  cpp_args : ['-DBUBBLES_SYSCONFDIR="' + (get_option('prefix') / get_option('sysconfdir')) + '"'],
  dependencies : [xkbcommon_dep, operation_schema_dep])
config_dep = declare_dependency(link_with : config_lib, include_directories : project_include,
  dependencies : [xkbcommon_dep, operation_schema_dep])

# The layout engine knows nothing of wlroots either: it is tested and measured alone.
box2d_dep = dependency('box2d', version : '>= 2.4', include_type : 'system')
layout_lib = static_library('bubbles-layout',
  'layout/convex_pieces.cpp', 'layout/layout_engine.cpp', 'layout/obstacle_field.cpp',
  'layout/room_finder.cpp',
  include_directories : project_include,
  dependencies : [box2d_dep, sensing_dep, eigen_dep])
layout_dep = declare_dependency(link_with : [layout_lib, warp_lib],
  include_directories : project_include, dependencies : [box2d_dep, sensing_dep, eigen_dep])

# The saved layout and the scripts bubblectl plays are read by plain libraries, so that their
# readers can be fuzzed alone.
layout_store_lib = static_library('bubbles-layout-store', 'state/layout_store.cpp',
  include_directories : project_include, dependencies : [warp_dep, json_dep])
layout_store_dep = declare_dependency(link_with : layout_store_lib,
  include_directories : project_include, dependencies : [warp_dep, json_dep])
timed_rows_lib = static_library('bubbles-timed-rows', 'util/timed_rows.cpp',
  include_directories : project_include)
timed_rows_dep = declare_dependency(link_with : timed_rows_lib,
  include_directories : project_include)

# The table model (its bubbles, lights and annotations), tested alone without a compositor.
table_lib = static_library('bubbles-table',
  'table/table.cpp', 'bubble/bubble.cpp', 'bubble/light.cpp', 'ops/annotations.cpp',
  include_directories : project_include,
  cpp_args : ['-DWLR_USE_UNSTABLE'],
  dependencies : [wlroots_dep, wayland_server_dep, pixman_dep, warp_dep, cairo_dep])
table_dep = declare_dependency(link_with : [table_lib, warp_lib],
  include_directories : project_include,
  compile_args : ['-DWLR_USE_UNSTABLE'],
  dependencies : [wlroots_dep, wayland_server_dep, pixman_dep, warp_dep, cairo_dep])

compositor_sources = files(
  'bubble/popup_placement.cpp',
  'control/bubble_report.cpp',
  'control/commands.cpp',
  'control/control_server.cpp',
  'control/operation_table.cpp',
  'ops/operations.cpp',
  'input/edge_scroll.cpp',
  'input/idle_inhibitors.cpp',
  'input/shortcuts_inhibitors.cpp',
  'input/input_method_relay.cpp',
  'input/key_bindings.cpp',
  'input/inert_impls.cpp',
  'input/laser_device.cpp',
  'input/laser_pointers.cpp',
  'input/laser_seat.cpp',
  'input/libinput_settings.cpp',
  'input/pointer_gestures.cpp',
  'input/pointer_grab.cpp',
  'input/seat.cpp',
  'input/seat_cursor.cpp',
  'input/seat_drag.cpp',
  'input/seat_keyboard.cpp',
  'input/seat_touch.cpp',
  'input/tablet_script.cpp',
  'input/tablets.cpp',
  'input/touch_script.cpp',
  'input/touchpad_script.cpp',
  'interact/interaction.cpp',
  'interact/mode.cpp',
  'interact/pie_menu.cpp',
  'layout/table_layout.cpp',
  'output/output.cpp',
  'output/output_power.cpp',
  'output/virtual_outputs.cpp',
  'render/gles2_painter.cpp',
  'render/overlay.cpp',
  'render/painter.cpp',
  'render/pixman_painter.cpp',
  'render/surface_blit.cpp',
  'sensing/calibration_run.cpp',
  'sensing/sensing_feed.cpp',
  'security/privileged_globals.cpp',
  'security/session_lock.cpp',
  'server.cpp',
  'shell/layer_shell.cpp',
  'util/spawn.cpp',
  'shell/toplevel_handle.cpp',
  'shell/xdg_shell.cpp',
  'shell/xwayland_shell.cpp',
  'state/layout_keeper.cpp',
)

# Everything but main(), so that the fuzz target of the control protocol runs the real
# compositor in its own process.
compositor_deps = [wlroots_dep, wayland_server_dep, xkbcommon_dep, pixman_dep, gles2_dep, egl_dep,
                   libinput_dep, xcb_dep, json_dep, render_core_dep, config_dep, warp_dep, cairo_dep,
                   pangocairo_compositor_dep, layout_dep, layout_store_dep, timed_rows_dep, table_dep]
compositor_lib = static_library('bubbles-compositor',
  compositor_sources, server_protocol_sources, shader_headers,
  include_directories : project_include,
  cpp_args : ['-DWLR_USE_UNSTABLE'],
  dependencies : compositor_deps)
compositor_dep = declare_dependency(link_with : compositor_lib,
  sources : server_protocol_headers + shader_headers,
  include_directories : project_include,
  compile_args : ['-DWLR_USE_UNSTABLE'],
  dependencies : compositor_deps)

bubbles_exe = executable('bubbles', 'main.cpp',
  include_directories : project_include,
  cpp_args : ['-DBUBBLES_VERSION="' + meson.project_version() + '"'],
  dependencies : [compositor_dep],
  install : true)

install_data(meson.project_source_root() / 'data/bubbles.desktop',
  install_dir : get_option('datadir') / 'wayland-sessions')
# The portal backends a bubbles session uses (xdg-desktop-portal 1.17 and later).
install_data(meson.project_source_root() / 'data/bubbles-portals.conf',
  install_dir : get_option('datadir') / 'xdg-desktop-portal')
