// SPDX-License-Identifier: MIT
// The observation builders and the multi-map environment's reset draws, held bit for bit to
// cell-by-cell references (the straightforward loops the row-wise builders and the allocation-free
// draw replaced) over seeded random maps and random walks.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "pathfinder/core/random.hpp"
#include "pathfinder/rl/multi_map_environment.hpp"
#include "pathfinder/rl/observation.hpp"
#include "pathfinder/search/distance_field.hpp"

namespace {

using pathfinder::grid;
using pathfinder::point;

/// build_observation's table, one cell at a time through the grid's checked accessors.
void reference_observation(const grid &map, point agent, point goal, std::int32_t k, float *out) {
    const std::int32_t r = (k - 1) / 2;
    const auto plane = static_cast<std::size_t>(k * k);
    std::size_t c = 0;
    for (std::int32_t j = -r; j <= r; ++j) {
        for (std::int32_t i = -r; i <= r; ++i, ++c) {
            const std::int32_t x = agent.x + i;
            const std::int32_t y = agent.y + j;
            const bool on_map = map.contains(x, y);
            out[c] = on_map && map.passable(x, y) ? 0.0f : 1.0f;
            out[plane + c] = on_map && map.hazard(x, y) ? 1.0f : 0.0f;
            out[2 * plane + c] = x == goal.x && y == goal.y ? 1.0f : 0.0f;
        }
    }
    // The tail, axis by axis: the offset over the map's side, then over its length.
    const float offset[2] = {static_cast<float>(goal.x - agent.x),
                             static_cast<float>(goal.y - agent.y)};
    const float side[2] = {static_cast<float>(map.width()), static_cast<float>(map.height())};
    const float length = std::sqrt(offset[0] * offset[0] + offset[1] * offset[1]);
    for (std::size_t axis = 0; axis < 2; ++axis) {
        out[3 * plane + axis] = offset[axis] / side[axis];
        out[3 * plane + 2 + axis] = length > 0.0f ? offset[axis] / length : 0.0f;
    }
}

/// build_visit_plane's table, one cell at a time.
void reference_visit_plane(const grid &map, point agent, std::int32_t k,
                           const std::vector<std::uint8_t> &visits, float *out) {
    const std::int32_t r = (k - 1) / 2;
    std::size_t c = 0;
    for (std::int32_t j = -r; j <= r; ++j) {
        for (std::int32_t i = -r; i <= r; ++i, ++c) {
            const point p{agent.x + i, agent.y + j};
            out[c] = map.contains(p) ? pathfinder::visit_value(visits[map.id(p)]) : 0.0f;
        }
    }
}

/// A width x height map with walls of probability `density`, some cells costing more than 1
/// and, when `hazards`, some hazard marks.
grid random_map(pathfinder::rng &random, std::int32_t width, std::int32_t height, double density,
                bool hazards) {
    grid map{width, height};
    for (std::int32_t y = 0; y < height; ++y) {
        for (std::int32_t x = 0; x < width; ++x) {
            if (random.bernoulli(density)) {
                map.set_blocked(x, y);
            } else if (random.bernoulli(0.1)) {
                map.set_cost(x, y, static_cast<std::uint8_t>(2 + random.uniform_below(200)));
            }
            if (hazards && random.bernoulli(0.1)) { map.set_hazard(x, y); }
        }
    }
    return map;
}

/// detail::draw_pair as first written: vectors of free cells and candidates, bfs_distances.
bool reference_draw_pair(const grid &map, std::int32_t min_distance, pathfinder::rng &generator,
                         pathfinder::episode_task &task) {
    std::vector<pathfinder::cell_id> free;
    for (pathfinder::cell_id i = 0; i < map.size(); ++i) {
        if (map.passable(i)) { free.push_back(i); }
    }
    if (free.size() < 2) { return false; }
    pathfinder::episode_task best{task.map, {}, {}, 0};
    for (int attempt = 0; attempt < 64; ++attempt) {
        const point start =
            map.position(free[generator.uniform_below(static_cast<std::uint32_t>(free.size()))]);
        const std::vector<std::int32_t> steps = pathfinder::bfs_distances(map, start);
        std::vector<pathfinder::cell_id> candidates;
        for (pathfinder::cell_id i = 0; i < map.size(); ++i) {
            if (steps[i] >= min_distance && steps[i] > 0) { candidates.push_back(i); }
            if (steps[i] > best.optimal_steps) {
                best = pathfinder::episode_task{task.map, start, map.position(i), steps[i]};
            }
        }
        if (!candidates.empty()) {
            const pathfinder::cell_id goal =
                candidates[generator.uniform_below(static_cast<std::uint32_t>(candidates.size()))];
            task = pathfinder::episode_task{task.map, start, map.position(goal), steps[goal]};
            return true;
        }
    }
    if (best.optimal_steps == 0) { return false; }
    task = best;
    return true;
}

bool same_task(const pathfinder::episode_task &a, const pathfinder::episode_task &b) {
    return a.map == b.map && a.start == b.start && a.goal == b.goal &&
           a.optimal_steps == b.optimal_steps;
}

} // namespace

TEST_CASE("observation: every layout equals the cell-by-cell reference bit for bit over random "
          "walks (fixed seed)") {
    pathfinder::rng random{20261222}; // fixed seed
    const std::int32_t windows[] = {1, 3, 5, 9, 11, 17};
    std::size_t compared = 0;
    for (int trial = 0; trial < 120; ++trial) {
        const auto width = static_cast<std::int32_t>(1 + random.uniform_below(14));
        const auto height = static_cast<std::int32_t>(1 + random.uniform_below(14));
        const grid map =
            random_map(random, width, height, 0.3 * random.uniform01(), trial % 3 == 0);
        const std::int32_t k = windows[trial % 6];
        // The goal anywhere in a band around the map: on it mostly, sometimes off it (the goal
        // plane marks the goal's offset whether or not the cell is on the map).
        const point goal{
            static_cast<std::int32_t>(random.uniform_below(static_cast<std::uint32_t>(width + 2))) -
                1,
            static_cast<std::int32_t>(
                random.uniform_below(static_cast<std::uint32_t>(height + 2))) -
                1};
        point agent{
            static_cast<std::int32_t>(random.uniform_below(static_cast<std::uint32_t>(width))),
            static_cast<std::int32_t>(random.uniform_below(static_cast<std::uint32_t>(height)))};
        std::vector<std::uint8_t> visits(map.size(), 0);
        const std::size_t standard = pathfinder::observation_size(k);
        const std::size_t full =
            pathfinder::observation_size(k, pathfinder::observation_layout::lookahead);
        std::vector<float> got(full), copied(full), want(full),
            scratch(static_cast<std::size_t>(k * k));
        pathfinder::wall_image walls;
        walls.assign(map, (k - 1) / 2);
        for (int step = 0; step < 40; ++step) {
            std::uint8_t &count = visits[map.id(agent)];
            count = static_cast<std::uint8_t>(
                count == 255 ? 255 : count + 1 + random.uniform_below(3) * (count < 200));
            for (const auto layout :
                 {pathfinder::observation_layout::standard, pathfinder::observation_layout::visits,
                  pathfinder::observation_layout::lookahead}) {
                if (layout == pathfinder::observation_layout::lookahead && k < 3) { continue; }
                const std::size_t size = pathfinder::observation_size(k, layout);
                std::fill(got.begin(), got.end(), -7.0f); // every float must be written
                std::fill(copied.begin(), copied.end(), -7.0f);
                std::fill(want.begin(), want.end(), -7.0f);
                pathfinder::build_observation(map, agent, goal, k, layout, visits.data(),
                                              got.data());
                pathfinder::build_observation(map, walls, agent, goal, k, layout, visits.data(),
                                              copied.data());
                reference_observation(map, agent, goal, k, want.data());
                if (layout != pathfinder::observation_layout::standard) {
                    reference_visit_plane(map, agent, k, visits, want.data() + standard);
                }
                if (layout == pathfinder::observation_layout::lookahead) {
                    pathfinder::build_lookahead_values(map, agent, goal, k, scratch.data(),
                                                       want.data() + size - 4);
                }
                INFO("trial " << trial << ", step " << step << ", window " << k << ", map " << width
                              << " x " << height << ", agent (" << agent.x << ", " << agent.y
                              << ")");
                REQUIRE(std::memcmp(got.data(), want.data(), full * sizeof(float)) == 0);
                REQUIRE(std::memcmp(copied.data(), want.data(), full * sizeof(float)) == 0);
                ++compared;
            }
            // A random move that stays on the map (walls are walked through: the builders take
            // any cell of the map).
            const std::uint32_t a = random.uniform_below(4);
            const point next{agent.x + (a == 1) - (a == 3), agent.y + (a == 2) - (a == 0)};
            if (map.contains(next)) { agent = next; }
        }
    }
    CHECK(compared > 12000);
}

TEST_CASE("multi_map_environment: reset and draw_tasks draw the reference's tasks and leave the "
          "generator where it does (fixed seed)") {
    pathfinder::rng random{7}; // fixed seed
    std::size_t fallbacks = 0;
    for (int trial = 0; trial < 60; ++trial) {
        std::vector<grid> maps;
        const auto count = 1 + random.uniform_below(4);
        for (std::uint32_t m = 0; m < count; ++m) {
            const auto side = static_cast<std::int32_t>(2 + random.uniform_below(15));
            maps.push_back(random_map(random, side,
                                      static_cast<std::int32_t>(2 + random.uniform_below(15)),
                                      0.6 * random.uniform01(), false));
        }
        maps.push_back(random_map(random, 6, 5, 0.2, false)); // some map has a connected pair
        maps.back().set_blocked(0, 0, false);
        maps.back().set_blocked(1, 0, false);
        // Large minimum distances make draw_pair fall back to the farthest pair seen.
        const auto min_distance =
            static_cast<std::int32_t>(1 + random.uniform_below(trial % 4 == 0 ? 40 : 6));
        const std::uint64_t seed = random();
        const std::vector<pathfinder::episode_task> drawn =
            pathfinder::draw_tasks(maps, 50, min_distance, seed);
        pathfinder::rng reference_generator{seed};
        std::vector<pathfinder::episode_task> expected;
        std::size_t failures = 0;
        while (expected.size() < 50 && failures < 64 * 50 + 64) {
            pathfinder::episode_task task;
            task.map = reference_generator.uniform_below(static_cast<std::uint32_t>(maps.size()));
            if (reference_draw_pair(maps[task.map], min_distance, reference_generator, task)) {
                expected.push_back(task);
            } else {
                ++failures;
            }
        }
        REQUIRE(drawn.size() == expected.size());
        for (std::size_t i = 0; i < drawn.size(); ++i) {
            INFO("trial " << trial << ", task " << i);
            REQUIRE(same_task(drawn[i], expected[i]));
            fallbacks += drawn[i].optimal_steps < min_distance ? 1 : 0;
        }

        pathfinder::multi_map_config config;
        config.min_distance = min_distance;
        pathfinder::multi_map_environment env{maps, config};
        pathfinder::rng generator{seed + 1};
        pathfinder::rng reference{seed + 1};
        for (int episode = 0; episode < 30; ++episode) {
            env.reset(generator);
            pathfinder::episode_task task;
            for (;;) {
                task.map = reference.uniform_below(static_cast<std::uint32_t>(maps.size()));
                if (reference_draw_pair(maps[task.map], min_distance, reference, task)) { break; }
            }
            INFO("trial " << trial << ", episode " << episode);
            REQUIRE(same_task(env.task(), task));
            REQUIRE(env.position() == task.start);
            REQUIRE(generator() == reference()); // the same draws consumed
        }
    }
    CHECK(fallbacks > 0); // the farthest-pair fallback was exercised
}

TEST_CASE("multi_map_environment: observations over random walks with resets equal the "
          "cell-by-cell reference bit for bit (fixed seed)") {
    pathfinder::rng random{99}; // fixed seed
    std::size_t compared = 0;
    for (int trial = 0; trial < 24; ++trial) {
        std::vector<grid> maps;
        for (int m = 0; m < 3; ++m) { // maps of different sizes, so the wall image is rebuilt
            const auto width = static_cast<std::int32_t>(2 + random.uniform_below(12));
            const auto height = static_cast<std::int32_t>(2 + random.uniform_below(12));
            grid map = random_map(random, width, height, 0.25, trial % 2 == 0);
            map.set_blocked(0, 0, false);
            map.set_blocked(1, 0, false);
            maps.push_back(map);
        }
        pathfinder::multi_map_config config;
        config.window = static_cast<std::int32_t>(3 + 2 * random.uniform_below(5));
        config.layout = static_cast<pathfinder::observation_layout>(trial % 3);
        config.max_steps = 30;
        pathfinder::multi_map_environment env{maps, config};
        const std::int32_t k = config.window;
        const std::size_t size = env.observation_width();
        const std::size_t standard = pathfinder::observation_size(k);
        std::vector<float> got(size), want(size), scratch(static_cast<std::size_t>(k * k));
        std::vector<std::uint8_t> visits;
        pathfinder::rng generator{random()};
        env.reset(generator);
        for (int step = 0; step < 300; ++step) {
            env.observe(got.data());
            const grid &map = env.map();
            visits.assign(env.visit_counts(), env.visit_counts() + map.size());
            reference_observation(map, env.position(), env.task().goal, k, want.data());
            if (config.layout != pathfinder::observation_layout::standard) {
                reference_visit_plane(map, env.position(), k, visits, want.data() + standard);
            }
            if (config.layout == pathfinder::observation_layout::lookahead) {
                pathfinder::build_lookahead_values(map, env.position(), env.task().goal, k,
                                                   scratch.data(), want.data() + size - 4);
            }
            INFO("trial " << trial << ", step " << step);
            REQUIRE(std::memcmp(got.data(), want.data(), size * sizeof(float)) == 0);
            ++compared;
            if (env.step(random.uniform_below(4)).done()) {
                if (random.bernoulli(0.5)) {
                    env.reset(generator);
                } else { // a fixed task on another map, as VectorEnv's reset(options) does
                    pathfinder::episode_task task = env.task();
                    task.map = random.uniform_below(3);
                    task.start = point{0, 0};
                    task.goal = point{1, 0};
                    env.reset(task);
                }
            }
        }
    }
    CHECK(compared == 24 * 300);
}
