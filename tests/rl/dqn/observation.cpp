// SPDX-License-Identifier: MIT
// The egocentric observation, checked cell by cell on a hand-drawn map.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "pathfinder/grid/ascii_map.hpp"
#include "pathfinder/rl/observation.hpp"

namespace {

// 6 x 5, a hazard at (2, 1); G at (4, 3).
constexpr const char *hand_map = ".#....\n"
                                 "..X...\n"
                                 "#...#.\n"
                                 "....G.\n"
                                 ".....#\n";

/// The plane as rows of '1'/'0', row by row, for readable comparisons.
std::vector<std::string> plane(const std::vector<float> &obs, int k, int channel) {
    std::vector<std::string> rows;
    for (int j = 0; j < k; ++j) {
        std::string row;
        for (int i = 0; i < k; ++i) {
            const float v = obs[static_cast<std::size_t>(channel * k * k + j * k + i)];
            REQUIRE((v == 0.0f || v == 1.0f));
            row += v == 1.0f ? '1' : '0';
        }
        rows.push_back(row);
    }
    return rows;
}

} // namespace

TEST_CASE("observation: layout size is 3 k^2 + 4") {
    CHECK(pathfinder::observation_size(1) == 7);
    CHECK(pathfinder::observation_size(5) == 79);
    CHECK(pathfinder::observation_size(9) == 247);
}

TEST_CASE("observation: 5 x 5 window near the top-left edge, goal inside") {
    const auto map = pathfinder::parse_ascii_map(hand_map);
    const int k = 5;
    std::vector<float> obs(pathfinder::observation_size(k),
                           -7.0f); // sentinel: every float is written
    pathfinder::build_observation(map.map, pathfinder::point{1, 1}, *map.goal, k, obs.data());
    // Window covers x in [-1, 3], y in [-1, 3]; column x = -1 and row y = -1 are off the map.
    CHECK(plane(obs, k, 0) == std::vector<std::string>{"11111",   //
                                                       "10100",   // .#..
                                                       "10000",   // ..X.  (hazard is passable)
                                                       "11000",   // #...
                                                       "10000"}); // ....
    CHECK(plane(obs, k, 1) ==
          std::vector<std::string>{"00000", "00000", "00010", "00000", "00000"});
    // The goal (4, 3) is at offset (3, 2): outside the window (r = 2) on x.
    CHECK(plane(obs, k, 2) ==
          std::vector<std::string>{"00000", "00000", "00000", "00000", "00000"});
    CHECK(obs[75] == Approx(3.0 / 6.0));
    CHECK(obs[76] == Approx(2.0 / 5.0));
    CHECK(obs[77] == Approx(3.0 / std::sqrt(13.0)));
    CHECK(obs[78] == Approx(2.0 / std::sqrt(13.0)));
}

TEST_CASE("observation: goal inside the window, bottom-right corner off the map") {
    const auto map = pathfinder::parse_ascii_map(hand_map);
    const int k = 5;
    std::vector<float> obs(pathfinder::observation_size(k), -7.0f);
    pathfinder::build_observation(map.map, pathfinder::point{4, 4}, *map.goal, k, obs.data());
    // x in [2, 6], y in [2, 6]: x = 6 and y = 5, 6 are off the map; (4, 2) and (5, 4) are walls.
    CHECK(plane(obs, k, 0) == std::vector<std::string>{"00101", // ..#.|
                                                       "00001", // ..G.|
                                                       "00011", // ...#|
                                                       "11111", "11111"});
    CHECK(plane(obs, k, 1) ==
          std::vector<std::string>{"00000", "00000", "00000", "00000", "00000"});
    CHECK(plane(obs, k, 2) ==
          std::vector<std::string>{"00000", "00100", "00000", "00000", "00000"});
    CHECK(obs[75] == 0.0f);
    CHECK(obs[76] == Approx(-1.0 / 5.0));
    CHECK(obs[77] == 0.0f);
    CHECK(obs[78] == -1.0f);
}

TEST_CASE("observation: on the goal the direction is zero, window 1 sees only the agent cell") {
    const auto map = pathfinder::parse_ascii_map(hand_map);
    std::vector<float> obs(pathfinder::observation_size(1), -7.0f);
    pathfinder::build_observation(map.map, *map.goal, *map.goal, 1, obs.data());
    CHECK(obs == std::vector<float>{0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f});
    pathfinder::build_observation(map.map, pathfinder::point{2, 1}, *map.goal, 1, obs.data());
    CHECK(obs[0] == 0.0f);
    CHECK(obs[1] == 1.0f); // standing on the hazard
    CHECK(obs[2] == 0.0f);
}
