#include "timed_rows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace bubbles {

std::string read_timed_rows(const std::string& path, const std::string& layout,
                            std::vector<TimedRow>& rows) {
    rows.clear();
    std::ifstream in(path);
    if (!in) return path + ": cannot be read";
    const size_t columns = size_t(std::count(layout.begin(), layout.end(), ',')) + 1;
    std::string line;
    int number = 0;
    std::vector<TimedRow> out;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#' || (number == 1 && line.rfind("t_ms", 0) == 0)) continue;
        std::istringstream fields(line);
        std::vector<std::string> f;
        for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
        const auto where = path + ":" + std::to_string(number) + ": ";
        if (f.size() != columns) return where + "a row is " + layout;
        TimedRow row{number, std::vector<double>(columns)};
        for (size_t k = 0; k < columns; ++k) {
            char* end = nullptr;
            const double v = std::strtod(f[k].c_str(), &end);
            if (f[k].empty() || *end != '\0' || !std::isfinite(v))
                return where + "'" + f[k] + "' is not a number";
            row.value[k] = v;
        }
        const double t = row.value.front();
        if (t < 0 || t > 3.6e6 || (!out.empty() && t < out.back().value.front()))
            return where + "t_ms must be 0 to 3600000 and never go back";
        out.push_back(std::move(row));
    }
    if (out.empty()) return path + ": has no rows";
    rows = std::move(out);
    return "";
}

} // namespace bubbles
