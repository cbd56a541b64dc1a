// SPDX-License-Identifier: MIT
// The hindsight optimum (space-time A*) against a brute-force breadth-first search over
// (cell, time) on small random instances, and against plain A* without obstacles.
#include "catch.hpp"

#include <cstdint>
#include <vector>

#include "pathfinder/core/random.hpp"
#include "pathfinder/grid/generate.hpp"
#include "pathfinder/rl/dynamic_environment.hpp"
#include "pathfinder/rl/hindsight_optimum.hpp"
#include "pathfinder/rl/moving_obstacles.hpp"
#include "pathfinder/search/astar.hpp"

using namespace pathfinder;

namespace {

/// The fewest steps by brute force: the set of cells the agent can be on at time t, grown one
/// step at a time with the four moves and waiting, a step kept when it ends on a free cell and
/// does not collide (collides, on the obstacles' positions recorded step by step); -1 when the
/// goal is not reached by the horizon.
std::int64_t brute_force(const grid &map, point start, point goal, moving_obstacles obstacles,
                         std::uint64_t horizon) {
    std::vector<std::vector<point>> at{obstacles.positions()};
    for (std::uint64_t t = 0; t < horizon; ++t) {
        obstacles.step();
        at.push_back(obstacles.positions());
    }
    std::vector<char> reach(map.size(), 0);
    reach[map.id(start)] = 1;
    if (start == goal) { return 0; }
    for (std::uint64_t t = 0; t < horizon; ++t) {
        std::vector<char> next(map.size(), 0);
        for (cell_id c = 0; c < map.size(); ++c) {
            if (reach[c] == 0) { continue; }
            const point p = map.position(c);
            for (std::uint32_t a = 0; a < dynamic_action::count; ++a) {
                const point q = action_target(p, a);
                if (!map.passable(q) || collides(p, q, at[t], at[t + 1])) { continue; }
                next[map.id(q)] = 1;
            }
        }
        reach.swap(next);
        if (reach[map.id(goal)] != 0) { return static_cast<std::int64_t>(t + 1); }
    }
    return -1;
}

} // namespace

TEST_CASE("Hindsight optimum: equals a brute-force search over (cell, time) on random "
          "instances",
          "[dynamic]") {
    // Fixed seeds 1..120: 8 x 8 maps of density 0.2, 1 to 6 obstacles of either motion, random
    // start and goal, horizon 40.
    std::size_t found = 0, waited = 0;
    for (std::uint64_t seed = 1; seed <= 120; ++seed) {
        rng draw{seed};
        obstacle_map_spec spec;
        spec.width = spec.height = 8;
        spec.density = 0.2;
        spec.start = {static_cast<std::int32_t>(draw.uniform_below(8)), 0};
        spec.goal = {static_cast<std::int32_t>(draw.uniform_below(8)), 7};
        spec.seed = seed;
        const grid map = random_obstacle_map(spec);
        moving_obstacles_config config;
        config.count = 1 + draw.uniform_below(6);
        config.motion = seed % 2 == 0 ? obstacle_motion::random_walk : obstacle_motion::patrol;
        config.seed = seed;
        config.patrol_length = 2 + static_cast<std::int32_t>(draw.uniform_below(6));
        const moving_obstacles obstacles{map, config, {spec.start, spec.goal}};
        const std::uint64_t horizon = 40;
        const obstacle_timeline timeline{map, obstacles, horizon};
        const hindsight_result r = hindsight_optimum(map, spec.start, spec.goal, timeline);
        const std::int64_t expected = brute_force(map, spec.start, spec.goal, obstacles, horizon);
        INFO("seed " << seed);
        REQUIRE(r.steps == expected);
        REQUIRE(r.found == (expected >= 0));
        if (!r.found) { continue; }
        ++found;
        // The walk replays in the environment without a collision and ends on the goal.
        dynamic_environment env{map, spec.start, spec.goal, obstacles};
        REQUIRE(r.path.size() == static_cast<std::size_t>(r.steps) + 1);
        REQUIRE(r.path.front() == spec.start);
        for (std::size_t t = 1; t < r.path.size(); ++t) {
            const dynamic_step_result step = env.step(action_towards(r.path[t - 1], r.path[t]));
            REQUIRE(step.agent == r.path[t]);
            REQUIRE(!step.collided);
            REQUIRE(!step.bumped);
        }
        REQUIRE(env.success());
        const search_result plain =
            find_path(map, spec.start, spec.goal, search_options{{connectivity::four}});
        REQUIRE(r.steps >= static_cast<std::int64_t>(plain.cost));
        waited += r.steps > static_cast<std::int64_t>(plain.cost) ? 1 : 0;
    }
    REQUIRE(found >= 100);
    REQUIRE(waited >= 5); // the obstacles do get in the way in some instances
}

TEST_CASE("Hindsight optimum: without obstacles, plain 4-connected A*'s cost", "[dynamic]") {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) { // fixed seeds
        obstacle_map_spec spec;
        spec.width = 40;
        spec.height = 30;
        spec.density = 0.3;
        spec.goal = {39, 29};
        spec.seed = seed;
        const grid map = random_obstacle_map(spec);
        const moving_obstacles none{map, moving_obstacles_config{}};
        const obstacle_timeline timeline{map, none, 2000};
        const hindsight_result r = hindsight_optimum(map, spec.start, spec.goal, timeline);
        const search_result plain =
            find_path(map, spec.start, spec.goal, search_options{{connectivity::four}});
        REQUIRE(r.found == plain.found());
        REQUIRE(r.steps == static_cast<std::int64_t>(plain.cost));
        // With the exact static distance as the heuristic it walks straight down the optimum.
        REQUIRE(r.expanded == static_cast<std::uint64_t>(r.steps));
    }
    // Unreachable goal: no walk, without search.
    grid walled{5, 1};
    walled.set_blocked(2, 0);
    const obstacle_timeline timeline{walled, moving_obstacles{}, 50};
    const hindsight_result r = hindsight_optimum(walled, {0, 0}, {4, 0}, timeline);
    REQUIRE(!r.found);
    REQUIRE(r.steps == -1);
}
