// The CSV scripts bubblectl plays (`laser play`, `touch play`): rows of numbers in time
// order, or one error naming the line, never both.
#include "fuzz_target.hpp"

#include "compositor/util/timed_rows.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    static fuzz::InputFile file(".csv");
    const std::string& path = file.write(data, size);
    for (const char* layout : {"t_ms,laser,x,y,button", "t_ms,touch,x,y,down"}) {
        std::vector<TimedRow> rows;
        const std::string error = read_timed_rows(path, layout, rows);
        if (!error.empty()) {
            fuzz::require(rows.empty(), "a script with an error gives no rows");
            fuzz::require(error.rfind(path + ":", 0) == 0, "the error names the file and line");
            continue;
        }
        double last = -INFINITY;
        for (const auto& row : rows) {
            fuzz::require(row.value.size() == 5, "every row has every column");
            for (double v : row.value) fuzz::require(std::isfinite(v), "every value is finite");
            fuzz::require(row.value[0] >= last, "time never goes back");
            last = row.value[0];
        }
    }
    return 0;
}
