# The tests themselves are built at -O1: they spend their time waiting on the compositor and
# the clients, and -O3 doubled the time CI spends compiling them.
test_build_options = ['optimization=1']
# GCC's flow analysis at -O1 sees "maybe uninitialized" values and null dereferences inside
# nlohmann::json and std::optional that -O3 proves cannot happen.
test_cpp_args = ['-Wno-maybe-uninitialized', '-Wno-null-dereference']
warp_test_exe = executable('warp-tests',
  'warp/test_shape.cpp',
  'warp/test_warp.cpp',
  'warp/test_curve_ops.cpp',
  'warp/test_field.cpp',
  'warp/test_field_lines.cpp',
  'warp/test_fold_repair.cpp',
  dependencies : [warp_dep, gtest_dep],
  cpp_args : test_cpp_args,
  override_options : test_build_options)
test('warp', warp_test_exe, suite : 'warp', timeout : 300)

warp_cli_test_exe = executable('warp-cli-tests', 'warp/test_cli.cpp',
  dependencies : [gtest_dep, json_dep],
  cpp_args : test_cpp_args,
  override_options : test_build_options)
test('warp-cli', warp_cli_test_exe, suite : 'warp', timeout : 300,
  env : [
    'WARP_TOOL=' + warp_tool.full_path(),
    'WARP_BENCH=' + warp_bench.full_path(),
    'WARP_VIZ=' + warp_viz.full_path(),
    'BUBBLES_SHAPES=' + meson.project_source_root() / 'data' / 'shapes',
  ],
  depends : [warp_tool, warp_bench, warp_viz])

# The compositor's parts that need no wlroots: the CPU rasteriser and the config parser.
compositor_unit_exe = executable('compositor-unit-tests',
  'render/test_mesh_raster.cpp', 'config/test_config.cpp', 'config/test_bindings.cpp',
  'config/test_outputs.cpp', 'config/test_operation_schema.cpp',
  'config/test_input_settings.cpp',
  dependencies : [render_core_dep, config_dep, warp_dep, gtest_dep],
  cpp_args : test_cpp_args + ['-DBUBBLES_FUZZ_DIR="' + meson.project_source_root() / 'fuzz' + '"'],
  override_options : test_build_options)
test('compositor-units', compositor_unit_exe, suite : 'compositor')

# The table model alone: bubbles of plain contents, no compositor.
table_test_exe = executable('table-tests', 'table/test_table.cpp',
  dependencies : [table_dep, gtest_dep],
  cpp_args : test_cpp_args,
  override_options : test_build_options)
test('table', table_test_exe, suite : 'compositor')

# The layout engine with real warp outlines and obstacle masks read from PNG files.
layout_test_exe = executable('layout-tests',
  'layout/test_convex_pieces.cpp', 'layout/test_layout_engine.cpp',
  dependencies : [layout_dep, warp_dep, gtest_dep],
  cpp_args : test_cpp_args,
  override_options : test_build_options)
test('layout', layout_test_exe, suite : 'layout', timeout : 300)

# The surface scanner on camera images made with known clutter and shadows.
sensing_test_exe = executable('sensing-tests', 'sensing/test_surface_scanner.cpp',
  'sensing/test_tabletop.cpp', 'sensing/test_sensing_thread.cpp', 'sensing/test_calibration.cpp',
  'sensing/test_lasers.cpp', 'sensing/test_laser_tracking.cpp',
  cpp_args : test_cpp_args + ['-DBUBBLES_SCENES="' + meson.current_source_dir() / 'sensing/scenes' + '"',
              '-DBUBBLES_ARTEFACTS="' + meson.current_build_dir() / 'artefacts' + '"'],
  dependencies : [sensing_dep, gtest_dep],
  override_options : test_build_options)
test('sensing', sensing_test_exe, suite : 'sensing', timeout : 300,
  env : ['BUBBLES_SENSE=' + bubbles_sense.full_path()], depends : [bubbles_sense])

# The widgets' own logic: reading agendas.
client_unit_exe = executable('client-unit-tests', 'clients/test_agenda.cpp',
  dependencies : [agenda_dep, gtest_dep],
  cpp_args : test_cpp_args,
  override_options : test_build_options)
test('clients', client_unit_exe, suite : 'clients')

# The GLES2 painter's shaders, checked by the reference GLSL compiler: there is no GPU here.
glslang = find_program('glslangValidator')
foreach shader : ['mesh.vert', 'mesh.frag', 'mesh_external.frag']
  test('gles2-shader-' + shader, glslang,
    args : [meson.project_source_root() / 'compositor/render/shaders' / shader],
    suite : 'compositor')
endforeach

# The real compositor, headless on pixman, with real clients.
gtk_dep = dependency('gtk+-3.0', include_type : 'system')
gtk_buttons = executable('gtk-buttons', 'clients/gtk_buttons.c', dependencies : [gtk_dep],
  c_args : ['-Wno-pedantic'])
gtk_dialog = executable('gtk-dialog', 'clients/gtk_dialog.c', dependencies : [gtk_dep],
  c_args : ['-Wno-pedantic'])
pointer_script = executable('pointer-script', 'clients/pointer_script.c', 'clients/client_util.c', virtual_pointer_client_sources,
  dependencies : [wayland_client_dep])
layer_panel = executable('layer-panel', 'clients/layer_panel.c', 'clients/client_util.c', layer_shell_client_sources,
  dependencies : [wayland_client_dep])
bad_client = executable('bad-client', 'clients/bad_client.c', 'clients/client_util.c', 'clients/simple_window.c', xdg_shell_client_sources,
  dependencies : [wayland_client_dep])
shortcuts_client = executable('shortcuts-client', 'clients/shortcuts_client.c', 'clients/client_util.c', 'clients/keymap_util.c', 'clients/simple_window.c', shortcuts_inhibit_client_sources,
  dependencies : [wayland_client_dep, xkbcommon_client_dep])
drag_client = executable('drag-client', 'clients/drag_client.c', 'clients/client_util.c', 'clients/simple_window.c', xdg_shell_client_sources,
  dependencies : [wayland_client_dep])
output_power = executable('output-power', 'clients/output_power.c', 'clients/client_util.c', output_power_client_sources,
  dependencies : [wayland_client_dep])
input_method = executable('input-method', 'clients/input_method.c', 'clients/client_util.c', 'clients/keymap_util.c', input_method_client_sources,
  dependencies : [wayland_client_dep, xkbcommon_client_dep])
gio_dep = dependency('gio-2.0', include_type : 'system')
portal_screenshot = executable('portal-screenshot', 'clients/portal_screenshot.c', dependencies : [gio_dep],
  c_args : ['-Wno-pedantic'])
coordinate_client = executable('coordinate-client', 'clients/coordinate_client.c', 'clients/client_util.c', xdg_shell_client_sources,
  dependencies : [wayland_client_dep])
popup_client = executable('popup-client', 'clients/popup_client.c', 'clients/client_util.c', 'clients/simple_window.c', xdg_shell_client_sources,
  dependencies : [wayland_client_dep])
session_locker = executable('session-locker', 'clients/session_locker.c', 'clients/client_util.c', session_lock_client_sources,
  dependencies : [wayland_client_dep])
xcb_client_dep = dependency('xcb')
x_window = executable('x-window', 'clients/x_window.c', dependencies : [xcb_client_dep])

compositor_test_exe = executable('compositor-tests',
  'compositor/harness.cpp', 'compositor/picture_checks.cpp', 'compositor/interaction_helpers.cpp',
  'compositor/test_clients.cpp', 'compositor/test_input.cpp', 'compositor/test_robustness.cpp',
  'compositor/test_protocols.cpp', 'compositor/test_session.cpp', 'compositor/test_operations.cpp',
  'compositor/test_persistence.cpp', 'compositor/test_layout.cpp', 'compositor/test_vnc.cpp',
  'compositor/test_widgets.cpp', 'compositor/test_laser_pointers.cpp',
  'compositor/test_interaction.cpp', 'compositor/test_content_modes.cpp',
  'compositor/test_session_keys.cpp', 'compositor/test_hotplug.cpp', 'compositor/test_touch.cpp', 'compositor/test_privileged.cpp',
  'compositor/test_faults.cpp', 'compositor/test_taskbar.cpp', 'compositor/test_output_power.cpp', 'compositor/test_input_method.cpp', 'compositor/test_portal.cpp', 'compositor/test_tablet.cpp', 'compositor/test_gestures.cpp', 'compositor/test_apps.cpp', 'compositor/test_operation_schema.cpp', 'compositor/test_shipped_bindings.cpp', 'compositor/test_window_states.cpp', 'compositor/shipped_config.cpp',
  cpp_args : test_cpp_args + ['-DBUBBLES_SCENES="' + meson.current_source_dir() / 'sensing/scenes' + '"',
              '-DBUBBLES_DEFAULT_CONFIG="' + meson.project_source_root() / 'data/config' + '"'],
  dependencies : [gtest_dep, json_dep, cairo_dep, operation_schema_dep],
  override_options : test_build_options)
compositor_test_env = [
  'BUBBLES=' + bubbles_exe.full_path(),
  'BUBBLECTL=' + bubblectl.full_path(),
  'GTK_BUTTONS=' + gtk_buttons.full_path(),
  'GTK_DIALOG=' + gtk_dialog.full_path(),
  'POINTER_SCRIPT=' + pointer_script.full_path(),
  'LAYER_PANEL=' + layer_panel.full_path(),
  'OUTPUT_POWER=' + output_power.full_path(),
  'INPUT_METHOD=' + input_method.full_path(),
  'PORTAL_SCREENSHOT=' + portal_screenshot.full_path(),
  'BAD_CLIENT=' + bad_client.full_path(),
  'COORDINATE_CLIENT=' + coordinate_client.full_path(),
  'POPUP_CLIENT=' + popup_client.full_path(),
  'X_WINDOW=' + x_window.full_path(),
  'SESSION_LOCKER=' + session_locker.full_path(),
  'SHORTCUTS_CLIENT=' + shortcuts_client.full_path(),
  'DRAG_CLIENT=' + drag_client.full_path(),
  'BUBBLE_VNC=' + bubble_vnc.full_path(),
  'BUBBLE_CLOCK=' + bubble_clock.full_path(),
  'BUBBLE_AGENDA=' + bubble_agenda.full_path(),
  'BAD_VNC_SERVER=' + meson.current_source_dir() / 'clients/bad_vnc_server.py',
  'BUBBLES_ARTEFACTS=' + meson.current_build_dir() / 'artefacts',
]
compositor_test_depends = [bubbles_exe, bubblectl, gtk_buttons, gtk_dialog, pointer_script, layer_panel, bad_client,
             coordinate_client, popup_client, x_window, session_locker, shortcuts_client, drag_client,
             bubble_vnc, bubble_clock, bubble_agenda]
# The integration suite in shards that meson runs side by side (a test mostly waits for
# clients and frames, so two at a time on two cores take little longer than one): gtest deals
# the tests out round the shards by GTEST_SHARD_INDEX. `meson test --suite integration` runs
# them all; one shard alone is `meson test compositor-2of4`.
compositor_shards = 4
foreach k : range(compositor_shards)
  test('compositor-@0@of@1@'.format(k + 1, compositor_shards), compositor_test_exe,
    suite : ['compositor', 'integration'], timeout : 900,
    env : compositor_test_env + ['GTEST_TOTAL_SHARDS=@0@'.format(compositor_shards),
                                 'GTEST_SHARD_INDEX=@0@'.format(k)],
    depends : compositor_test_depends)
endforeach

# The apps probe: real apps of Debian 12 started from bubbles (slow; `make test-apps`, which
# installs them first). Not in the default run: `meson test --suite apps`.
apps_probe_exe = executable('apps-probe',
  'compositor/harness.cpp', 'compositor/picture_checks.cpp', 'compositor/apps_probe.cpp',
  cpp_args : test_cpp_args,
  dependencies : [gtest_dep, json_dep, cairo_dep],
  override_options : test_build_options)
test('apps', apps_probe_exe, suite : 'apps', timeout : 900, is_parallel : false,
  env : compositor_test_env,
  depends : compositor_test_depends)
