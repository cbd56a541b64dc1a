// SPDX-License-Identifier: MIT
// Small maps and helpers shared by the rl tests.
#ifndef PATHFINDER_TESTS_RL_RL_TEST_SUPPORT_HPP
#define PATHFINDER_TESTS_RL_RL_TEST_SUPPORT_HPP

#include <string_view>

#include "pathfinder/grid/ascii_map.hpp"
#include "pathfinder/rl.hpp"

namespace pathfinder::test {

/// A 5 x 4 map with walls; the shortest path S -> G takes 7 steps.
inline constexpr std::string_view small_map = "S..#.\n"
                                              ".#...\n"
                                              ".#.#.\n"
                                              "...#G\n";

/// An 8 x 6 maze-like map for the greedy-path test.
inline constexpr std::string_view maze_map = "S...#...\n"
                                             ".##.#.#.\n"
                                             ".#..#.#.\n"
                                             ".#.##.#.\n"
                                             ".#......\n"
                                             "...#.##G\n";

/// An environment_config with the `success` rewards (goal +1, step 0), the model several tests'
/// hand computations use.
inline environment_config success_config() {
    environment_config config;
    config.rewards = rewards_of(reward_preset::success);
    return config;
}

/// The environment of an ASCII map with its S and G.
inline environment make_environment(std::string_view text, const environment_config &config = {}) {
    const ascii_map map = parse_ascii_map(text);
    return environment{map.map, *map.start, *map.goal, config};
}

} // namespace pathfinder::test

#endif
