// SPDX-License-Identifier: MIT
// Fuzz target: the auto-detecting loader (map_file.hpp). It gives what the reader of the format
// it detected gives, and the parsed map passes the search and training checks.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "pathfinder/grid/map_file.hpp"

using namespace pathfinder;

PATHFINDER_FUZZ_TARGET(map_file) {
    const std::string text{fuzz::as_text(data, size)};
    const read_options limits{fuzz::fuzz_max_cells};
    std::istringstream in{text};
    const auto loaded = try_read_map(in, "fuzz.map", {}, limits);
    if (!loaded) {
        PATHFINDER_FUZZ_CHECK(loaded.error().message.size() < 300);
        return 0;
    }
    const loaded_map &map = loaded.value();
    if (map.format == map_format::movingai) {
        std::istringstream direct_in{text};
        const auto direct = try_read_movingai_map(direct_in, "fuzz.map", {}, limits);
        PATHFINDER_FUZZ_CHECK(direct.has_value() && direct.value() == map.map);
        PATHFINDER_FUZZ_CHECK(!map.start && !map.goal);
    } else {
        const auto direct = try_parse_ascii_map(text, "fuzz.map", limits);
        PATHFINDER_FUZZ_CHECK(direct.has_value() && direct.value().map == map.map);
        PATHFINDER_FUZZ_CHECK(direct.value().start == map.start && direct.value().goal == map.goal);
    }
    point first, last;
    if (!fuzz::passable_ends(map.map, first, last)) { return 0; }
    const point start = map.start.value_or(first);
    const point goal = map.goal.value_or(last);
    fuzz::check_searches(map.map, start, goal);
    fuzz::check_training(map.map, start, goal);
    return 0;
}
