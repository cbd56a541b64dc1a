// SPDX-License-Identifier: MIT
// Fuzz target: the number reader of stats/read_numbers.hpp. Every value read is finite and tied
// to a line in order; written back with 17 digits the values read back bit for bit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_support.hpp"
#include "pathfinder/stats/read_numbers.hpp"

using namespace pathfinder;

PATHFINDER_FUZZ_TARGET(read_numbers) {
    const auto text = fuzz::as_text(data, size);
    const auto parsed = stats::try_parse_numbers(text, "fuzz.txt");
    if (!parsed) {
        PATHFINDER_FUZZ_CHECK(!parsed.error().message.empty());
        return 0;
    }
    const stats::number_list &list = parsed.value();
    PATHFINDER_FUZZ_CHECK(list.values.size() == list.lines.size());
    std::string written;
    char buffer[40];
    for (std::size_t i = 0; i < list.values.size(); ++i) {
        PATHFINDER_FUZZ_CHECK(std::isfinite(list.values[i]));
        PATHFINDER_FUZZ_CHECK(list.lines[i] >= 1 && list.lines[i] <= list.line_count);
        PATHFINDER_FUZZ_CHECK(i == 0 || list.lines[i] >= list.lines[i - 1]);
        std::snprintf(buffer, sizeof buffer, "%.17g\n", list.values[i]);
        written += buffer;
    }
    const auto again = stats::try_parse_numbers(written, "written.txt");
    PATHFINDER_FUZZ_CHECK(again.has_value());
    PATHFINDER_FUZZ_CHECK(again.value().values.size() == list.values.size());
    for (std::size_t i = 0; i < list.values.size(); ++i) {
        // Same bits, except that -0 and 0 compare equal.
        PATHFINDER_FUZZ_CHECK(again.value().values[i] == list.values[i]);
    }
    return 0;
}
