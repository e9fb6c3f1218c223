// The scripts bubblectl plays (`laser play`, `touch play`): CSV rows whose first column is
// t_ms, milliseconds from the start, never going back; a first line naming the columns,
// blank lines and '#' lines are skipped.
#pragma once

#include <string>
#include <vector>

namespace bubbles {

struct TimedRow {
    int line = 0;              // in the file, for messages
    std::vector<double> value; // every column, t_ms first
};

// The rows of a file of `columns` numbers each; empty, or the error ("FILE:LINE: ...") with
// no rows. `layout` names the columns for the message ("t_ms,laser,x,y,button").
std::string read_timed_rows(const std::string& path, const std::string& layout,
                            std::vector<TimedRow>& rows);

} // namespace bubbles
