// The configuration file: every line either applies or is reported with its file and line,
// whatever the text; the bindings and outputs it keeps are well formed.
#include "fuzz_target.hpp"

#include "compositor/config/config.hpp"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    const std::string text(fuzz::as_text(data, size));
    const Config config = Config::parse(text, "input");
    const int lines = int(std::count(text.begin(), text.end(), '\n')) + 1;
    for (const auto& problem : config.problems) {
        fuzz::require(problem.file == "input", "a problem names the file");
        fuzz::require(problem.line >= 1 && problem.line <= lines, "a problem names a line of it");
        fuzz::require(!problem.message.empty(), "a problem says what is wrong");
    }
    for (const auto& binding : config.bindings) {
        fuzz::require(binding.keysym != 0, "a binding kept has a key");
        if (binding.action.kind == BindingAction::Kind::exec)
            fuzz::require(!binding.action.command.empty(), "an exec binding has a command");
    }
    for (const auto& output : config.outputs) {
        fuzz::require(!output.name.empty(), "output settings kept name an output");
        if (output.scale) fuzz::require(*output.scale > 0, "an output's scale is positive");
        if (output.transform)
            fuzz::require(*output.transform >= 0 && *output.transform <= 7,
                          "a transform is one of 8");
    }
    return 0;
}
