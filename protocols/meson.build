# Protocol code: the XML that bubbles owns or carries, and the system protocols whose headers
# wlroots' own headers include.
wayland_scanner = find_program(dependency('wayland-scanner', native : true).get_variable('wayland_scanner'))
wl_protocol_dir = dependency('wayland-protocols').get_variable('pkgdatadir')

server_protocols = {
  'xdg-shell' : wl_protocol_dir / 'stable/xdg-shell/xdg-shell.xml',
  'pointer-constraints-unstable-v1' : wl_protocol_dir / 'unstable/pointer-constraints/pointer-constraints-unstable-v1.xml',
  'tablet-unstable-v2' : wl_protocol_dir / 'unstable/tablet/tablet-unstable-v2.xml',
  'wlr-layer-shell-unstable-v1' : files('wlr-layer-shell-unstable-v1.xml')[0],
  'bubbles-control-unstable-v1' : files('bubbles-control-unstable-v1.xml')[0],
  'wlr-output-power-management-unstable-v1' : files('wlr-output-power-management-unstable-v1.xml')[0],
  'ext-session-lock-v1' : wl_protocol_dir / 'staging/ext-session-lock/ext-session-lock-v1.xml',
}

server_protocol_sources = []
foreach name, xml : server_protocols
  server_protocol_sources += custom_target(name + '-server-header',
    input : xml, output : name + '-protocol.h',
    command : [wayland_scanner, 'server-header', '@INPUT@', '@OUTPUT@'])
endforeach
server_protocol_headers = server_protocol_sources
# Only the protocols bubbles serves itself need their interface code here; wlroots carries
# the rest.
foreach name : ['bubbles-control-unstable-v1', 'wlr-output-power-management-unstable-v1',
                'ext-session-lock-v1']
  server_protocol_sources += custom_target(name + '-server-code',
    input : server_protocols[name], output : name + '-protocol.c',
    command : [wayland_scanner, 'private-code', '@INPUT@', '@OUTPUT@'])
endforeach

# Client code: bubblectl's control protocol, and the protocols of the test clients.
client_protocols = {
  'bubbles-control-unstable-v1' : 'bubbles-control-unstable-v1.xml',
  'wlr-virtual-pointer-unstable-v1' : 'wlr-virtual-pointer-unstable-v1.xml',
  'wlr-layer-shell-unstable-v1' : 'wlr-layer-shell-unstable-v1.xml',
  'xdg-shell' : wl_protocol_dir / 'stable/xdg-shell/xdg-shell.xml',
  'keyboard-shortcuts-inhibit-unstable-v1' : wl_protocol_dir / 'unstable/keyboard-shortcuts-inhibit/keyboard-shortcuts-inhibit-unstable-v1.xml',
  'wlr-output-power-management-unstable-v1' : 'wlr-output-power-management-unstable-v1.xml',
  'input-method-unstable-v2' : 'input-method-unstable-v2.xml',
  'ext-session-lock-v1' : wl_protocol_dir / 'staging/ext-session-lock/ext-session-lock-v1.xml',
}
client_protocol_code = {}
foreach name, xml : client_protocols
  client_protocol_code += {name : [
    custom_target(name + '-client-header', input : xml, output : name + '-client-protocol.h',
      command : [wayland_scanner, 'client-header', '@INPUT@', '@OUTPUT@']),
    custom_target(name + '-client-code', input : xml, output : name + '-client-protocol.c',
      command : [wayland_scanner, 'private-code', '@INPUT@', '@OUTPUT@']),
  ]}
endforeach
client_protocol_sources = client_protocol_code['bubbles-control-unstable-v1']
virtual_pointer_client_sources = client_protocol_code['wlr-virtual-pointer-unstable-v1']
# The layer-shell protocol names xdg_popup, so its clients link the xdg-shell code too.
layer_shell_client_sources = client_protocol_code['wlr-layer-shell-unstable-v1'] + client_protocol_code['xdg-shell']
xdg_shell_client_sources = client_protocol_code['xdg-shell']
shortcuts_inhibit_client_sources = client_protocol_code['keyboard-shortcuts-inhibit-unstable-v1'] + client_protocol_code['xdg-shell']
toolkit_protocol_sources = client_protocol_code['xdg-shell']
output_power_client_sources = client_protocol_code['wlr-output-power-management-unstable-v1']
input_method_client_sources = client_protocol_code['input-method-unstable-v2']
session_lock_client_sources = client_protocol_code['ext-session-lock-v1']
