wayland_client_dep = dependency('wayland-client', include_type : 'system')

bubblectl = executable('bubblectl', 'bubblectl.cpp', client_protocol_sources,
  dependencies : [wayland_client_dep, json_dep, operation_schema_dep],
  install : true)

# The small toolkit of bubbles' own Wayland clients: a toplevel with shm buffers and the seat.
xkbcommon_client_dep = dependency('xkbcommon', include_type : 'system')
pangocairo_dep = dependency('pangocairo', include_type : 'system')
client_toolkit_lib = static_library('bubbles-client-toolkit',
  'toolkit/clipboard.cpp', 'toolkit/shm_buffer.cpp', 'toolkit/toplevel_window.cpp',
  toolkit_protocol_sources,
  include_directories : project_include,
  dependencies : [wayland_client_dep, xkbcommon_client_dep, cairo_dep])
client_toolkit_dep = declare_dependency(link_with : client_toolkit_lib,
  sources : toolkit_protocol_sources, include_directories : project_include,
  dependencies : [wayland_client_dep, xkbcommon_client_dep, cairo_dep])

vncclient_dep = dependency('libvncclient', include_type : 'system')
# The RFB side alone (no Wayland), also linked into the fuzz target for server streams.
vnc_connection_lib = static_library('bubbles-vnc-connection',
  'vnc/vnc_connection.cpp', 'vnc/password.cpp', 'vnc/text_encoding.cpp',
  include_directories : project_include, dependencies : [vncclient_dep, thread_dep])
vnc_connection_dep = declare_dependency(link_with : vnc_connection_lib,
  include_directories : project_include, dependencies : [vncclient_dep, thread_dep])
bubble_vnc = executable('bubble-vnc',
  'vnc/main.cpp', 'vnc/vnc_window.cpp', 'vnc/key_codes.cpp',
  dependencies : [client_toolkit_dep, vnc_connection_dep, pangocairo_dep],
  install : true)

# Widgets: plain Wayland clients drawn with cairo and pango.
widget_window_lib = static_library('bubbles-widget-window', 'widgets/widget_window.cpp',
  dependencies : [client_toolkit_dep, pangocairo_dep])
agenda_lib = static_library('bubbles-agenda', 'widgets/agenda.cpp',
  include_directories : project_include)
agenda_dep = declare_dependency(link_with : agenda_lib, include_directories : project_include)
bubble_clock = executable('bubble-clock', 'widgets/clock_main.cpp',
  link_with : widget_window_lib, dependencies : [client_toolkit_dep, pangocairo_dep],
  install : true)
bubble_agenda = executable('bubble-agenda', 'widgets/agenda_main.cpp',
  link_with : widget_window_lib, dependencies : [client_toolkit_dep, pangocairo_dep, agenda_dep],
  install : true)
