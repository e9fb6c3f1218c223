// Outputs of the compositor's own making, as sway's create_output makes them: a headless
// output beside the others (a second table area for a projector not plugged in yet, or a
// screen to share over VNC), and its unplugging, which a real output does by itself.
#pragma once

#include <optional>
#include <string>

namespace bubbles {

class Server;

// Adds a headless output of the configuration's headless size; name is set to its name.
// On a session without a headless backend, one is added beside the others.
std::optional<std::string> create_virtual_output(Server& server, std::string& name);
// Takes away a headless output as if it were unplugged: its panels are closed and its
// bubbles come to the outputs that remain.
std::optional<std::string> unplug_virtual_output(Server& server, const std::string& name);

} // namespace bubbles
