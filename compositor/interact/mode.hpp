// The interaction modes (paper 6): what a pointer's press, motion and release do. Every
// pointer (the mouse, each laser, each touch point) has one of its own.
#pragma once

#include <optional>
#include <string>

namespace bubbles {

enum class Mode {
    navigate,  // input goes to the app under the pointer (mouse navigation, paper 6.4)
    move,      // drag a bubble (6.2)
    rotate,    // turn it about its centre by the angle the drag sweeps
    scale,     // scale it by how much nearer or farther from its centre the drag goes
    push,      // a flick gives it a velocity proportional to the gesture
    focus,     // drag the content under S (focus change, 6.1)
    potential, // a vertical drag varies V_delta (6.1)
    align,     // drag R (6.1): from inside S it moves, from the ring it turns and zooms about S
    clone,     // drag a copy out of a bubble (6.3)
    remove,    // a click deletes the bubble (6.3)
    trace,     // a closed curve drawn on empty table becomes a bubble (instantiation, 6.3)
    freeform,  // a drag of S's outline reshapes it (freeform editing, equation 5)
    group,     // clicks mark bubbles; a click at empty table bonds them (6.2)
    cut,       // a click takes the bubble into the cut buffer (6.3)
    paste,     // a click puts what was cut there (6.3)
    cycle,     // a click shows the next content in the bubble (6.4)
    annotate,  // a stroke drawn on a bubble stays on its content (6.4)
};

const char* mode_name(Mode mode);
std::optional<Mode> mode_named(const std::string& name);

} // namespace bubbles
