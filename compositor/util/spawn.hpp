// Starting programs from the compositor: detached (nobody has to reap them), with the
// compositor's environment and no signal mask inherited from its event loop.
#pragma once

#include <string>
#include <vector>

namespace bubbles {

// Runs argv[0] (looked up in PATH) with those arguments; false when it could not be forked.
// No shell is involved, so the arguments may hold anything.
bool spawn_detached(const std::vector<std::string>& argv);

// A program shipped with bubbles: next to the compositor's executable when installed, in the
// build tree's clients/ when run from there, otherwise just the name (found in PATH).
std::string companion_program(const std::string& name);

} // namespace bubbles
