// SPDX-License-Identifier: MIT
// The hybrid agent (global plan + local policy) and the local policies: seeded episodes
// reproduce; the collisions reported are those a replay of the walk finds; success only on the
// goal; with no obstacles and full knowledge it walks the A* optimum; a collision-free walk is
// never shorter than the hindsight optimum; the trained Q-learning local policy avoids
// collisions better than the A* local policy on held-out episodes.
#include "catch.hpp"

#include <cstdint>
#include <vector>

#include "pathfinder/core/random.hpp"
#include "pathfinder/grid/generate.hpp"
#include "pathfinder/rl/dynamic_environment.hpp"
#include "pathfinder/rl/hindsight_optimum.hpp"
#include "pathfinder/rl/hybrid_agent.hpp"
#include "pathfinder/rl/local_policies.hpp"
#include "pathfinder/rl/moving_obstacles.hpp"
#include "pathfinder/search/astar.hpp"

using namespace pathfinder;

namespace {

grid hybrid_map(std::uint64_t seed, std::int32_t side = 30, double density = 0.2) {
    obstacle_map_spec spec;
    spec.width = spec.height = side;
    spec.density = density;
    spec.goal = {side - 1, side - 1};
    spec.seed = seed;
    return random_obstacle_map(spec);
}

/// Steps that collide in a replay of `walk` against a fresh copy of `obstacles`.
std::uint32_t replayed_collisions(const std::vector<point> &walk, moving_obstacles obstacles) {
    obstacles.reset();
    std::uint32_t n = 0;
    for (std::size_t t = 1; t < walk.size(); ++t) {
        obstacles.step();
        n += collides(walk[t - 1], walk[t], obstacles.previous(), obstacles.positions()) ? 1 : 0;
    }
    return n;
}

/// Checks one episode against the world: a legal walk (4-adjacent or waiting, never in a wall),
/// collisions as replayed, success exactly when the walk ends on the goal within the cap, and
/// no collision-free success shorter than the hindsight optimum.
void check_episode(const dynamic_environment &env, const dynamic_episode_result &r) {
    REQUIRE(r.walk.size() == r.steps + 1);
    REQUIRE(r.decision_micros.size() == r.steps);
    for (std::size_t t = 1; t < r.walk.size(); ++t) {
        REQUIRE(env.map().passable(r.walk[t]));
        REQUIRE(std::abs(r.walk[t].x - r.walk[t - 1].x) + std::abs(r.walk[t].y - r.walk[t - 1].y) <=
                1);
    }
    REQUIRE(r.collisions == replayed_collisions(r.walk, env.obstacles()));
    REQUIRE(r.success == (r.walk.back() == env.goal()));
    if (r.success) {
        for (std::size_t t = 0; t + 1 < r.walk.size(); ++t) {
            REQUIRE(r.walk[t] != env.goal()); // the episode ends on arrival
        }
    }
    REQUIRE(r.truncated == (!r.success && r.steps == env.config().max_steps));
    if (r.success && r.collisions == 0) {
        const hindsight_result best = hindsight_optimum(env);
        REQUIRE(best.found);
        REQUIRE(static_cast<std::int64_t>(r.steps) >= best.steps);
    }
}

} // namespace

TEST_CASE("Hybrid agent: with no obstacles and full knowledge it walks the A* optimum",
          "[dynamic]") {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) { // fixed seeds
        const grid map = hybrid_map(seed, 40, 0.3);
        const point start{0, 0}, goal{39, 39};
        const search_result plain =
            find_path(map, start, goal, search_options{{connectivity::four}});
        REQUIRE(plain.found());
        dynamic_environment env{map, start, goal, moving_obstacles{}};
        for (const std::uint64_t slice : {std::uint64_t{0}, std::uint64_t{16}}) {
            astar_local_policy local{256};
            hybrid_config config;
            config.slice_expansions = slice;
            basic_hybrid_agent<std::uint8_t, astar_local_policy> agent{map, local, config};
            const dynamic_episode_result r = run_dynamic_episode(env, agent);
            check_episode(env, r);
            REQUIRE(r.success);
            REQUIRE(r.steps == static_cast<std::uint32_t>(plain.cost));
            REQUIRE(r.agent.global_plans == 1);
            REQUIRE(r.agent.stuck_replans == 0);
        }
        // The planners' own answer (no global plan, A* to the goal every step) does as well.
        astar_local_policy peer;
        hybrid_config none;
        none.planner = global_planner::none;
        basic_hybrid_agent<std::uint8_t, astar_local_policy> replanner{map, peer, none};
        const dynamic_episode_result r = run_dynamic_episode(env, replanner);
        REQUIRE(r.success);
        REQUIRE(r.steps == static_cast<std::uint32_t>(plain.cost));
    }
}

TEST_CASE("Hybrid agent: seeded episodes reproduce, collisions are the replayed ones, success "
          "only on the goal",
          "[dynamic]") {
    q_local_policy learned{7};
    q_local_training training;
    training.episodes = 600;
    training.seed = 11; // training maps and episodes apart from the ones below
    (void)train_q_local_policy(learned, training);
    q_local_policy twin{7}; // the same seed and training: the same table, the same decisions
    (void)train_q_local_policy(twin, training);
    for (std::uint64_t seed = 1; seed <= 12; ++seed) { // fixed seeds
        const grid map = hybrid_map(100 + seed);
        const point start{0, 0}, goal{29, 29};
        moving_obstacles_config motion;
        motion.count = 20;
        motion.motion = seed % 2 == 0 ? obstacle_motion::random_walk : obstacle_motion::patrol;
        motion.seed = seed;
        dynamic_environment_config world;
        world.max_steps = 300;
        world.on_collision = seed % 3 == 0 ? collision_mode::terminate : collision_mode::penalise;
        dynamic_environment env{map, start, goal, moving_obstacles{map, motion, {start, goal}},
                                world};
        hybrid_config config;
        config.sensor_radius = seed % 4 == 0 ? 3 : 0;
        config.planner = seed % 5 == 0 ? global_planner::jump_point : global_planner::a_star;
        astar_local_policy local{256};
        basic_hybrid_agent<std::uint8_t, astar_local_policy> agent{map, local, config};
        const dynamic_episode_result a = run_dynamic_episode(env, agent);
        check_episode(env, a);
        const dynamic_episode_result b = run_dynamic_episode(env, agent);
        REQUIRE(a.walk == b.walk);
        REQUIRE(a.collisions == b.collisions);
        basic_hybrid_agent<std::uint8_t, q_local_policy> q_agent{map, learned, config};
        const dynamic_episode_result q = run_dynamic_episode(env, q_agent);
        check_episode(env, q);
        basic_hybrid_agent<std::uint8_t, q_local_policy> q_again{map, twin, config};
        const dynamic_episode_result q2 = run_dynamic_episode(env, q_again);
        REQUIRE(q2.walk == q.walk);
        if (world.on_collision == collision_mode::terminate && a.collisions > 0) {
            REQUIRE(!a.success);
        }
    }
}

TEST_CASE("Hybrid agent: the trained Q-learning local policy reaches the goal on held-out maps "
          "and collides less than the A* local policy",
          "[dynamic]") {
    // Trained on generated 24 x 24 maps (seed 3); evaluated on 30 x 30 maps of other seeds with
    // 25 random walkers (fixed seeds 1..16): what the paper's claim needs of it, learned once
    // and carried to unseen maps.
    q_local_policy learned{3};
    q_local_training training;
    training.episodes = 2000;
    training.seed = 3;
    (void)train_q_local_policy(learned, training);
    std::uint32_t q_success = 0, a_success = 0, q_collisions = 0, a_collisions = 0;
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
        const grid map = hybrid_map(500 + seed);
        moving_obstacles_config motion;
        motion.count = 25;
        motion.seed = seed;
        dynamic_environment_config world;
        world.max_steps = 400;
        dynamic_environment env{
            map, {0, 0}, {29, 29}, moving_obstacles{map, motion, {{0, 0}, {29, 29}}}, world};
        basic_hybrid_agent<std::uint8_t, q_local_policy> q_agent{map, learned, hybrid_config{}};
        const dynamic_episode_result q = run_dynamic_episode(env, q_agent);
        check_episode(env, q);
        astar_local_policy local{256};
        basic_hybrid_agent<std::uint8_t, astar_local_policy> a_agent{map, local, hybrid_config{}};
        const dynamic_episode_result a = run_dynamic_episode(env, a_agent);
        q_success += q.success ? 1 : 0;
        a_success += a.success ? 1 : 0;
        q_collisions += q.collisions;
        a_collisions += a.collisions;
    }
    INFO("Q-learning: " << q_success << " successes, " << q_collisions
                        << " collisions; A*: " << a_success << ", " << a_collisions);
    REQUIRE(q_success >= 15);
    REQUIRE(a_success >= 15);
    REQUIRE(q_collisions < a_collisions);
}
