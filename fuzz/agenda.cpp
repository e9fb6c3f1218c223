// The agenda widget's reader: iCalendar or plain text, every event kept readable, every line
// it cannot read reported with its number.
#include "fuzz_target.hpp"

#include "clients/widgets/agenda.hpp"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    const std::string text(fuzz::as_text(data, size));
    const widgets::Agenda agenda = widgets::parse_agenda(text);
    const int lines = int(std::count(text.begin(), text.end(), '\n')) + 1;
    for (const auto& problem : agenda.problems) {
        fuzz::require(problem.line >= 0 && problem.line <= lines, "a problem names a line of it");
        fuzz::require(!problem.message.empty(), "a problem says what is wrong");
    }
    (void)widgets::upcoming(agenda, 1'800'000'000, 7);
    return 0;
}
