wayland_client_dep = dependency('wayland-client', include_type : 'system')

bubblectl = executable('bubblectl', 'bubblectl.cpp', client_protocol_sources,
  dependencies : [wayland_client_dep, json_dep],
  install : true)
