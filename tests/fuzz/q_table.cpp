// SPDX-License-Identifier: MIT
// Fuzz target: the Q-table loader, for double and float tables. A table read writes back and
// reads back identical; seekable and non-seekable streams accept the same files; a loaded table
// drives a greedy rollout on a corridor of as many cells as it has states.
#include <cstddef>
#include <cstdint>
#include <ios>
#include <istream>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>

#include "fuzz_support.hpp"
#include "pathfinder/rl/q_table.hpp"

using namespace pathfinder;

namespace {

template<typename Scalar>
void check(const std::string &text) {
    using table_type = basic_q_table<Scalar>;
    const read_options limits{fuzz::fuzz_max_cells};
    std::istringstream in{text};
    const auto parsed = table_type::try_read(in, "fuzz.qtable", std::nullopt, limits);
    testing::pipe_buffer pipe{text};
    std::istream piped{&pipe};
    const auto from_pipe = table_type::try_read(piped, "fuzz.qtable", std::nullopt, limits);
    PATHFINDER_FUZZ_CHECK(parsed.has_value() == from_pipe.has_value());
    if (!parsed) {
        PATHFINDER_FUZZ_CHECK(parsed.error().message.size() < 300);
        return;
    }
    const table_type &table = parsed.value();
    PATHFINDER_FUZZ_CHECK(from_pipe.value() == table);
    PATHFINDER_FUZZ_CHECK(table.states() <= static_cast<std::size_t>(fuzz::fuzz_max_cells));
    PATHFINDER_FUZZ_CHECK(table.matrix().allFinite());
    std::stringstream out;
    table.write(out);
    const auto back = table_type::try_read(out, "written.qtable", table.states(), limits);
    PATHFINDER_FUZZ_CHECK(back.has_value());
    PATHFINDER_FUZZ_CHECK(back.value() == table);
    if constexpr (std::is_same_v<Scalar, double>) {
        // The table as a policy on a corridor of states() cells, start left, goal right.
        if (table.states() >= 2 && table.states() <= fuzz::max_checked_cells) {
            const grid corridor{static_cast<std::int32_t>(table.states()), 1};
            environment_config config;
            config.max_steps = 64;
            const environment env{corridor, point{0, 0},
                                  point{static_cast<std::int32_t>(table.states()) - 1, 0}, config};
            const greedy_result greedy = evaluate_greedy(table, env, 1);
            PATHFINDER_FUZZ_CHECK(greedy.steps <= 64);
            PATHFINDER_FUZZ_CHECK(!greedy.success || greedy.steps >= table.states() - 1);
        }
    }
}

} // namespace

PATHFINDER_FUZZ_TARGET(q_table) {
    const std::string text{fuzz::as_text(data, size)};
    check<double>(text);
    check<float>(text);
    return 0;
}
