// SPDX-License-Identifier: MIT
// The egocentric observation, checked cell by cell on a hand-drawn map.
#include <catch2/catch.hpp>

#include <cstdint>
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

namespace {

/// Visit counts per cell id of a map `rows.size()` high, from rows of digits (a hand-drawn trail).
std::vector<std::uint8_t> counts_from(const std::vector<std::string> &rows) {
    std::vector<std::uint8_t> counts;
    for (const auto &row : rows) {
        for (const char c : row) {
            counts.push_back(static_cast<std::uint8_t>(c - '0'));
        }
    }
    return counts;
}

/// A k x k visit plane as rows of digits, each value times visit_saturation (so '0'-'4').
std::vector<std::string> visit_rows(const float *plane, int k) {
    std::vector<std::string> rows;
    for (int j = 0; j < k; ++j) {
        std::string row;
        for (int i = 0; i < k; ++i) {
            const float v = plane[j * k + i] * static_cast<float>(pathfinder::visit_saturation);
            REQUIRE(v == static_cast<float>(static_cast<int>(v))); // a whole number of quarters
            row += static_cast<char>('0' + static_cast<int>(v));
        }
        rows.push_back(row);
    }
    return rows;
}

} // namespace

TEST_CASE("observation: the visits layout is 4 k^2 + 4 and never collides with the standard one") {
    using pathfinder::observation_layout;
    CHECK(pathfinder::observation_size(9, observation_layout::standard) == 247);
    CHECK(pathfinder::observation_size(9, observation_layout::visits) == 328);
    CHECK(pathfinder::observation_size(3, observation_layout::visits) == 40);
    // 3 k^2 + 4 = 4 m^2 + 4 has no solution (sqrt(3 / 4) is irrational): checked for every odd
    // window up to 63, so a weight file's input width names its layout.
    // Likewise 3 k^2 = 5 m^2 and 4 k^2 = 5 m^2 for the foveated layout (5 k^2 + 4).
    CHECK(pathfinder::observation_size(9, observation_layout::foveated) == 409);
    for (int k = 1; k <= 63; k += 2) {
        for (int m = 1; m <= 63; m += 2) {
            CHECK(pathfinder::observation_size(k, observation_layout::standard) !=
                  pathfinder::observation_size(m, observation_layout::visits));
            CHECK(pathfinder::observation_size(k, observation_layout::standard) !=
                  pathfinder::observation_size(m, observation_layout::foveated));
            CHECK(pathfinder::observation_size(k, observation_layout::visits) !=
                  pathfinder::observation_size(m, observation_layout::foveated));
        }
    }
    // observation_shape_of inverts observation_size for every odd window and layout, and names
    // no shape for widths of none (checked below 3 * 65^2 + 4, the narrowest width of a window
    // over 63).
    std::vector<int> hits(pathfinder::observation_size(63, observation_layout::foveated) + 1, 0);
    for (int k = 1; k <= 63; k += 2) {
        for (const auto layout : {observation_layout::standard, observation_layout::visits,
                                  observation_layout::foveated}) {
            const std::size_t width = pathfinder::observation_size(k, layout);
            ++hits[width];
            const auto shape = pathfinder::observation_shape_of(width);
            CHECK(shape.window == k);
            CHECK(shape.layout == layout);
        }
    }
    for (std::size_t width = 0; width < pathfinder::observation_size(65); ++width) {
        if (hits[width] == 0) { CHECK(pathfinder::observation_shape_of(width).window == 0); }
    }
    CHECK(pathfinder::visit_value(0) == 0.0f);
    CHECK(pathfinder::visit_value(1) == 0.25f);
    CHECK(pathfinder::visit_value(3) == 0.75f);
    CHECK(pathfinder::visit_value(4) == 1.0f);
    CHECK(pathfinder::visit_value(200) == 1.0f);
}

TEST_CASE("observation: visit plane cell by cell on a hand-drawn trail, off-map cells 0") {
    const auto map = pathfinder::parse_ascii_map(hand_map);
    // The trail: counts per cell (walls at (1, 0) and (0, 2) never visited); the agent is on
    // (1, 1), visited 5 times, (2, 1) 8 times (both saturate at 4).
    const auto counts = counts_from({"102000", //
                                     "358100", //
                                     "010000", //
                                     "000000", //
                                     "000000"});
    const int k = 5;
    std::vector<float> obs(pathfinder::observation_size(k, pathfinder::observation_layout::visits) +
                               1,
                           -7.0f); // sentinel, also one past the end
    pathfinder::build_observation(map.map, pathfinder::point{1, 1}, *map.goal, k,
                                  pathfinder::observation_layout::visits, counts.data(),
                                  obs.data());
    // The standard prefix is build_observation's.
    std::vector<float> standard(pathfinder::observation_size(k));
    pathfinder::build_observation(map.map, pathfinder::point{1, 1}, *map.goal, k, standard.data());
    CHECK(std::vector<float>(obs.begin(), obs.begin() + 79) == standard);
    // Window x in [-1, 3], y in [-1, 3]: row y = -1 and column x = -1 are off the map.
    CHECK(visit_rows(obs.data() + 79, k) == std::vector<std::string>{"00000",   // y = -1
                                                                     "01020",   // y = 0
                                                                     "03441",   // y = 1
                                                                     "00100",   // y = 2
                                                                     "00000"}); // y = 3
    CHECK(obs[104] == -7.0f);
    // On the right edge, (5, 3), with a 3 x 3 window: x in [4, 6], y in [2, 4]; x = 6 is off.
    const auto edge = counts_from({"000000", "000000", "000000", "000021", "000030"});
    std::vector<float> plane(9, -7.0f);
    pathfinder::build_visit_plane(map.map, pathfinder::point{5, 3}, 3, edge.data(), plane.data());
    CHECK(visit_rows(plane.data(), 3) == std::vector<std::string>{"000", "210", "300"});
}

TEST_CASE("observation: the standard layout through the layout overload ignores the counts") {
    const auto map = pathfinder::parse_ascii_map(hand_map);
    std::vector<float> a(pathfinder::observation_size(3) + 1, -7.0f), b(a);
    pathfinder::build_observation(map.map, pathfinder::point{3, 2}, *map.goal, 3,
                                  pathfinder::observation_layout::standard, nullptr, a.data());
    pathfinder::build_observation(map.map, pathfinder::point{3, 2}, *map.goal, 3, b.data());
    CHECK(a == b);
    CHECK(a.back() == -7.0f);
}

TEST_CASE("observation: coarse wall plane block by block on a hand-drawn map, off-map as wall") {
    // Agent at (3, 3), k = 3: nine blocks of 3 x 3 cells covering x, y in [-1, 7]. Wall counts
    // per block counted by hand (off-map cells count as walls):
    //   (-1,-1): 3 off + (0,0) . (1,0) . + (0,1) . (1,1) # + 2 off = 6   (0,-1): 5   (1,-1): 6
    //   (-1, 0): 4                                                       (0, 0): 2   (1, 0): 4
    //   (-1, 1): 7                                                       (0, 1): 6   (1, 1): 8
    const auto map = pathfinder::parse_ascii_map("..#....\n"
                                                 ".##..#.\n"
                                                 ".....#.\n"
                                                 "#......\n"
                                                 "..##...\n"
                                                 ".....#.\n")
                         .map;
    std::vector<float> plane(10, -7.0f); // one past the end: a sentinel
    pathfinder::build_coarse_wall_plane(map, pathfinder::point{3, 3}, 3, plane.data());
    const int walls[9] = {6, 5, 6, 4, 2, 4, 7, 6, 8};
    for (int c = 0; c < 9; ++c) {
        CHECK(plane[static_cast<std::size_t>(c)] == Approx(walls[c] / 9.0));
    }
    CHECK(plane[9] == -7.0f);
    // Independently, for a 5 x 5 plane at every agent cell: each cell of the 15 x 15 neighbourhood
    // is assigned to its block by floor division and counted once.
    const int k = 5, r = 2;
    std::vector<float> wide(25);
    for (std::int32_t ay = 0; ay < map.height(); ++ay) {
        for (std::int32_t ax = 0; ax < map.width(); ++ax) {
            if (!map.passable(ax, ay)) { continue; }
            pathfinder::build_coarse_wall_plane(map, pathfinder::point{ax, ay}, k, wide.data());
            std::vector<int> counts(25, 0);
            for (std::int32_t dy = -3 * r - 1; dy <= 3 * r + 1; ++dy) {
                for (std::int32_t dx = -3 * r - 1; dx <= 3 * r + 1; ++dx) {
                    const int block_x = (dx + 3 * r + 1) / 3, block_y = (dy + 3 * r + 1) / 3;
                    counts[static_cast<std::size_t>(block_y * k + block_x)] +=
                        map.passable(ax + dx, ay + dy) ? 0 : 1;
                }
            }
            for (std::size_t c = 0; c < 25; ++c) {
                CHECK(wide[c] == Approx(counts[c] / 9.0));
            }
        }
    }
}

TEST_CASE("observation: the foveated layout is the visits layout, then the coarse wall plane") {
    const auto map = pathfinder::parse_ascii_map(hand_map);
    const auto counts = counts_from({"102000", "358100", "010000", "000000", "000000"});
    const int k = 3;
    using pathfinder::observation_layout;
    std::vector<float> foveated(pathfinder::observation_size(k, observation_layout::foveated) + 1,
                                -7.0f);
    std::vector<float> visits(pathfinder::observation_size(k, observation_layout::visits));
    std::vector<float> coarse(9);
    const pathfinder::point agent{1, 1};
    pathfinder::build_observation(map.map, agent, *map.goal, k, observation_layout::foveated,
                                  counts.data(), foveated.data());
    pathfinder::build_observation(map.map, agent, *map.goal, k, observation_layout::visits,
                                  counts.data(), visits.data());
    pathfinder::build_coarse_wall_plane(map.map, agent, k, coarse.data());
    CHECK(std::vector<float>(foveated.begin(), foveated.begin() + 40) == visits);
    CHECK(std::vector<float>(foveated.begin() + 40, foveated.begin() + 49) == coarse);
    CHECK(foveated[49] == -7.0f);
}
