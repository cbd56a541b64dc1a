// SPDX-License-Identifier: MIT
// Fuzz target: the MovingAI `.map` reader. A parsed map writes back and reads back identical;
// a stream that cannot seek (no length check) accepts exactly what a seekable one accepts; A*
// and JPS agree with Dijkstra and BFS on it; a short training run stays finite.
#include <cstddef>
#include <cstdint>
#include <ios>
#include <istream>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "pathfinder/grid/movingai.hpp"

using namespace pathfinder;

PATHFINDER_FUZZ_TARGET(movingai_map) {
    const std::string text{fuzz::as_text(data, size)};
    const read_options limits{fuzz::fuzz_max_cells};
    // The first byte, when odd, reads swamps as blocked: both options get exercised.
    const movingai_options options{size == 0 || (data[0] & 1u) == 0};
    std::istringstream in{text};
    const auto parsed = try_read_movingai_map(in, "fuzz.map", options, limits);
    testing::pipe_buffer pipe{text};
    std::istream piped{&pipe};
    const auto from_pipe = try_read_movingai_map(piped, "fuzz.map", options, limits);
    PATHFINDER_FUZZ_CHECK(parsed.has_value() == from_pipe.has_value());
    if (!parsed) {
        PATHFINDER_FUZZ_CHECK(!parsed.error().message.empty());
        PATHFINDER_FUZZ_CHECK(parsed.error().message.size() < 300);
        return 0;
    }
    const grid &map = parsed.value();
    PATHFINDER_FUZZ_CHECK(from_pipe.value() == map);
    PATHFINDER_FUZZ_CHECK(map.size() <= static_cast<std::size_t>(fuzz::fuzz_max_cells));
    PATHFINDER_FUZZ_CHECK(!map.weighted() && !map.has_hazards());
    std::ostringstream out;
    write_movingai_map(out, map);
    std::istringstream back_in{out.str()};
    const auto back = try_read_movingai_map(back_in, "written.map", options, limits);
    PATHFINDER_FUZZ_CHECK(back.has_value());
    PATHFINDER_FUZZ_CHECK(back.value() == map);
    point first, last;
    if (!fuzz::passable_ends(map, first, last)) { return 0; }
    fuzz::check_searches(map, first, last);
    fuzz::check_training(map, first, last);
    return 0;
}
