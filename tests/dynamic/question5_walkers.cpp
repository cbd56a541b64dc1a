// SPDX-License-Identifier: MIT
// Question 5's own agents (examples/dynamic/src/walkers.hpp), against independent oracles: the
// planner walker walks what search/unknown_terrain.hpp's navigator walks (the library's own
// unknown-terrain agent, a separate implementation of the same rule), a shortest path when the
// map is known, and never looks at the obstacles; the table walker walks evaluate_greedy's
// path. Fixed seeds throughout.
#include "catch.hpp"

#include <cstdint>
#include <vector>

#include "pathfinder/core/random.hpp"
#include "pathfinder/grid/generate.hpp"
#include "pathfinder/rl/dynamic_environment.hpp"
#include "pathfinder/rl/environment.hpp"
#include "pathfinder/rl/hybrid_agent.hpp"
#include "pathfinder/rl/moving_obstacles.hpp"
#include "pathfinder/rl/q_learning.hpp"
#include "pathfinder/rl/trainer.hpp"
#include "pathfinder/search/distance_field.hpp"
#include "pathfinder/search/unknown_terrain.hpp"
#include "walkers.hpp"

using namespace pathfinder;

namespace {

grid walker_map(std::uint64_t seed, std::int32_t side) {
    obstacle_map_spec spec;
    spec.width = spec.height = side;
    spec.density = 0.25;
    spec.goal = {side - 1, side - 1};
    spec.seed = seed;
    return random_obstacle_map(spec);
}

dynamic_environment world(const grid &map, std::uint32_t obstacles, std::uint64_t seed) {
    moving_obstacles_config config;
    config.count = obstacles;
    config.seed = seed;
    const point goal{map.width() - 1, map.height() - 1};
    dynamic_environment_config rules;
    rules.max_steps = 2000;
    return dynamic_environment{
        map, {0, 0}, goal, moving_obstacles{map, config, {{0, 0}, goal}}, rules};
}

template<typename Planner, typename Options>
void check_against_navigator(Options options) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) { // fixed seeds
        const grid map = walker_map(seed, 24);
        const point goal{23, 23};
        const std::int32_t shortest = bfs_distances(map, point{0, 0})[map.id(goal)];
        for (const std::int32_t radius : {0, 1, 3}) {
            dynamic_environment env = world(map, 0, seed);
            question5::planner_walker<Planner> walker{map, radius, options};
            const dynamic_episode_result r = run_dynamic_episode(env, walker);
            REQUIRE(r.success);
            if (radius == 0) {
                CHECK(r.steps == static_cast<std::uint32_t>(shortest));
                CHECK(walker.stats().global_plans == 1);
                continue;
            }
            known_map known{map, sensor{radius}};
            Planner planner{known.map(), options};
            move_model four;
            four.connectivity = connectivity::four;
            const navigation_result oracle = navigate(map, known, planner, {0, 0}, goal, four);
            REQUIRE(oracle.reached());
            CHECK(r.walk == oracle.walk);
            CHECK(walker.stats().global_plans == oracle.plans);
            CHECK(walker.stats().global_expanded == oracle.expanded);
        }
    }
}

} // namespace

TEST_CASE("question 5: repeated A* walks what the unknown-terrain navigator walks") {
    search_options options;
    options.moves.connectivity = connectivity::four;
    check_against_navigator<repeated_astar>(options);
}

TEST_CASE("question 5: D* Lite walks what the unknown-terrain navigator walks") {
    incremental_options options;
    options.moves.connectivity = connectivity::four;
    check_against_navigator<dstar_lite_planner>(options);
}

TEST_CASE("question 5: a planner walker ignores the moving obstacles") {
    const grid map = walker_map(9, 20); // fixed seed
    search_options options;
    options.moves.connectivity = connectivity::four;
    dynamic_environment empty = world(map, 0, 9);
    question5::planner_walker<repeated_astar> alone{map, 3, options};
    const dynamic_episode_result without = run_dynamic_episode(empty, alone);
    dynamic_environment crowded = world(map, 40, 9);
    question5::planner_walker<repeated_astar> among{map, 3, options};
    const dynamic_episode_result with = run_dynamic_episode(crowded, among);
    CHECK(with.walk == without.walk);
    CHECK(without.collisions == 0);
    CHECK(with.collisions > 0); // 40 walkers on a 20 x 20 map: its walk meets some
}

TEST_CASE("question 5: the table walker walks the learned greedy path") {
    const grid map = walker_map(4, 12); // fixed seed
    const point goal{11, 11};
    const environment env{map, {0, 0}, goal};
    q_learning learner{env.states(), learner_params{0.1, 0.99, 0.0}};
    train_config config;
    config.episodes = 600;
    config.seed = 4;
    config.record_episodes = false;
    (void)train(learner, env, config);
    const greedy_result greedy = evaluate_greedy(learner, env, 17);
    REQUIRE(greedy.success);
    dynamic_environment dynamic = world(map, 0, 4);
    question5::table_walker walker{learner, map.width(), 17};
    const dynamic_episode_result r = run_dynamic_episode(dynamic, walker);
    CHECK(r.success);
    CHECK(r.walk == greedy.path);
    // A second episode repeats the first (the tie generator is reseeded at begin()).
    const dynamic_episode_result again = run_dynamic_episode(dynamic, walker);
    CHECK(again.walk == r.walk);
}
