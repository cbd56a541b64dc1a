// SPDX-License-Identifier: MIT
// Moving obstacles and the dynamic world: reproducible, never inside walls, moving as documented;
// collisions counted and charged against hand-worked examples.
#include "catch.hpp"

#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

#include "pathfinder/core/random.hpp"
#include "pathfinder/grid/ascii_map.hpp"
#include "pathfinder/grid/generate.hpp"
#include "pathfinder/rl/dynamic_environment.hpp"
#include "pathfinder/rl/moving_obstacles.hpp"

using namespace pathfinder;

namespace {

grid walk_map(std::uint64_t seed) {
    obstacle_map_spec spec;
    spec.width = 20;
    spec.height = 15;
    spec.density = 0.25;
    spec.goal = {19, 14};
    spec.seed = seed;
    return random_obstacle_map(spec);
}

std::vector<std::vector<point>> trace(moving_obstacles obstacles, int steps) {
    std::vector<std::vector<point>> out{obstacles.positions()};
    for (int t = 0; t < steps; ++t) {
        obstacles.step();
        out.push_back(obstacles.positions());
    }
    return out;
}

/// Obstacle patrolling `route`.
moving_obstacles patrol(std::vector<point> route) {
    return moving_obstacles{std::vector<std::vector<point>>{std::move(route)}};
}

int manhattan(point a, point b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }

} // namespace

TEST_CASE("Moving obstacles: same seed, same motion; never in a wall, one cell a step at most",
          "[dynamic]") {
    for (const obstacle_motion motion : {obstacle_motion::random_walk, obstacle_motion::patrol}) {
        for (std::uint64_t seed = 1; seed <= 5; ++seed) { // fixed seeds
            const grid map = walk_map(seed);
            moving_obstacles_config config;
            config.count = 10;
            config.motion = motion;
            config.seed = seed;
            const std::vector<point> clear{{0, 0}, {19, 14}};
            const moving_obstacles a{map, config, clear};
            const auto first = trace(a, 300);
            REQUIRE(first == trace(moving_obstacles{map, config, clear}, 300));
            moving_obstacles_config other = config;
            other.seed = seed + 100;
            REQUIRE(first != trace(moving_obstacles{map, other, clear}, 300));
            // Obstacle i's motion does not depend on how many there are.
            moving_obstacles_config more = config;
            more.count = 15;
            const auto larger = trace(moving_obstacles{map, more, clear}, 300);
            for (std::size_t t = 0; t < first.size(); ++t) {
                REQUIRE(std::vector<point>(larger[t].begin(), larger[t].begin() + 10) == first[t]);
                for (std::size_t i = 0; i < first[t].size(); ++i) {
                    REQUIRE(map.passable(first[t][i]));
                    if (t > 0) { REQUIRE(manhattan(first[t][i], first[t - 1][i]) <= 1); }
                    if (t == 0) {
                        REQUIRE(first[0][i] != clear[0]);
                        REQUIRE(first[0][i] != clear[1]);
                    }
                }
            }
            // A walker also stays put sometimes; a patroller on a route of n >= 2 cells never does.
            std::size_t stays = 0;
            for (std::size_t t = 1; t < first.size(); ++t) {
                stays += first[t][0] == first[t - 1][0] ? 1 : 0;
            }
            if (motion == obstacle_motion::patrol && a.route(0).size() >= 2) {
                REQUIRE(stays == 0);
            } else if (motion == obstacle_motion::random_walk) {
                REQUIRE(stays > 0);
            }
        }
    }
}

TEST_CASE("Moving obstacles: a patroller goes back and forth along its route", "[dynamic]") {
    const grid map = walk_map(3);
    moving_obstacles_config config;
    config.count = 6;
    config.motion = obstacle_motion::patrol;
    config.seed = 9;
    config.patrol_length = 5;
    moving_obstacles obstacles{map, config};
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const auto &route = obstacles.route(i);
        REQUIRE(moving_obstacles::valid_route(map, route));
        REQUIRE(route.size() <= 5);
        REQUIRE(route.front() == obstacles.positions()[i]);
    }
    // Route of n cells: indices 0 1 .. n-1 n-2 .. 1 0 1 ... (period 2 (n - 1)), by hand for n = 3.
    const std::size_t expected[] = {0, 1, 2, 1, 0, 1, 2, 1, 0};
    for (std::uint64_t t = 0; t < 9; ++t) {
        REQUIRE(moving_obstacles::patrol_index(3, t) == expected[t]);
        REQUIRE(moving_obstacles::patrol_index(1, t) == 0);
    }
    for (std::uint64_t t = 1; t <= 40; ++t) {
        obstacles.step();
        for (std::size_t i = 0; i < obstacles.size(); ++i) {
            const auto &route = obstacles.route(i);
            REQUIRE(obstacles.positions()[i] ==
                    route[moving_obstacles::patrol_index(route.size(), t)]);
        }
    }
    obstacles.reset();
    REQUIRE(obstacles.time() == 0);
    REQUIRE(obstacles.positions()[0] == obstacles.route(0).front());
}

// The hand-worked corridor: 0 1 2 3 4 on one row, start 0, goal 4, the agent moving right.
TEST_CASE("Dynamic world: collisions counted and charged as worked out by hand", "[dynamic]") {
    const grid corridor = parse_ascii_map(".....\n").map;
    dynamic_environment_config config; // step -1, goal 0, collision -10, penalise

    SECTION("entering a cell an obstacle enters, twice, then reaching the goal") {
        // Patrol 2,3: at times 0 1 2 3 4 the obstacle is on 2 3 2 3 2. The agent goes 0 1 2 3 4:
        // step 1 (1 vs 3) clear, step 2 (2 vs 2) collides, step 3 (3 vs 3) collides, step 4
        // (4 vs 2) reaches the goal. Reward -1, -11, -11, 0.
        dynamic_environment env{corridor, {0, 0}, {4, 0}, patrol({{2, 0}, {3, 0}}), config};
        const double rewards[] = {-1.0, -11.0, -11.0, 0.0};
        const bool collided[] = {false, true, true, false};
        for (int i = 0; i < 4; ++i) {
            const dynamic_step_result r = env.step(dynamic_action::right);
            REQUIRE(r.agent == point{i + 1, 0});
            REQUIRE(r.collided == collided[i]);
            REQUIRE(r.reward == rewards[i]);
            REQUIRE(r.terminated == (i == 3));
        }
        REQUIRE(env.collisions() == 2);
        REQUIRE(env.steps() == 4);
        REQUIRE(env.success());
    }
    SECTION("swapping places collides; entering a cell just left does not") {
        // Swap: the obstacle patrols 1,0; the agent moves 0 -> 1 while it moves 1 -> 0.
        dynamic_environment swap{corridor, {0, 0}, {4, 0}, patrol({{1, 0}, {0, 0}}), config};
        REQUIRE(swap.step(dynamic_action::right).collided);
        // Following: the obstacle patrols 1,2 and leaves 1 as the agent enters it.
        dynamic_environment follow{corridor, {0, 0}, {4, 0}, patrol({{1, 0}, {2, 0}}), config};
        REQUIRE(!follow.step(dynamic_action::right).collided);
        // Waiting where an obstacle arrives collides too (it ends the step on the agent's cell).
        dynamic_environment hit{corridor, {1, 0}, {4, 0}, patrol({{2, 0}, {1, 0}}), config};
        REQUIRE(hit.step(dynamic_action::wait).collided);
        // A bump stays in place like a wait (the map edge is above).
        const dynamic_step_result bump = follow.step(dynamic_action::up);
        REQUIRE(bump.bumped);
        REQUIRE(bump.agent == point{1, 0});
    }
    SECTION("a terminating collision ends the episode as a failure") {
        config.on_collision = collision_mode::terminate;
        dynamic_environment env{corridor, {0, 0}, {4, 0}, patrol({{2, 0}, {3, 0}}), config};
        REQUIRE(!env.step(dynamic_action::right).done());
        const dynamic_step_result r = env.step(dynamic_action::right);
        REQUIRE(r.collided);
        REQUIRE(r.terminated);
        REQUIRE(!r.reached);
        REQUIRE(env.done());
        REQUIRE(!env.success());
        REQUIRE(env.collisions() == 1);
    }
    SECTION("the step cap truncates") {
        config.max_steps = 3;
        dynamic_environment env{corridor, {0, 0}, {4, 0}, moving_obstacles{}, config};
        REQUIRE(!env.step(dynamic_action::wait).done());
        REQUIRE(!env.step(dynamic_action::wait).done());
        const dynamic_step_result r = env.step(dynamic_action::wait);
        REQUIRE(r.truncated);
        REQUIRE(!env.success());
    }
}
