// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "catch.hpp"
#include "pathfinder/search/distance_field.hpp"
#include "rl_test_support.hpp"

using namespace pathfinder;

namespace {

/// max over passable non-terminal states and all actions of |Q(s, a) - Q*(s, a)|.
template<typename Table>
double max_norm_error(const Table &table, const value_iteration_result &vi,
                      const environment &env) {
    double error = 0.0;
    for (std::uint32_t s = 0; s < env.states(); ++s) {
        if (!env.passable(s) || env.terminal(s)) { continue; }
        for (std::uint32_t a = 0; a < 4; ++a) {
            error = std::max(error, std::abs(static_cast<double>(table(s, a)) - vi.q(s, a)));
        }
    }
    return error;
}

template<typename Learner>
std::vector<unsigned char> table_bytes(const Learner &learner) {
    const auto table = learner.table();
    std::vector<unsigned char> bytes(table.bytes());
    std::memcpy(bytes.data(), table.matrix().data(), bytes.size());
    return bytes;
}

} // namespace

namespace {

/// Trains Q-learning (alpha 0.5 unless scheduled, gamma 0.9, uniform-random behaviour, so every
/// pair is visited often) on the small map and returns its max-norm distance to Q*.
double q_learning_error(const environment_config &config, std::uint64_t episodes,
                        std::optional<schedule> alpha, std::uint64_t seed) {
    const environment env = test::make_environment(test::small_map, config);
    const value_iteration_result vi = value_iteration(env, {0.9, 1e-14, 100000});
    REQUIRE(vi.converged);
    q_learning learner{env.states(), learner_params{0.5, 0.9, 0.0}};
    train_config training;
    training.episodes = episodes;
    training.epsilon = constant_schedule{1.0};
    training.alpha = alpha;
    training.seed = seed;
    training.greedy_stop = greedy_stopping{0, 0}; // all episodes
    (void)train(learner, env, training);
    return max_norm_error(learner.table(), vi, env);
}

} // namespace

TEST_CASE("Q-learning converges to value iteration's Q* on a small deterministic map (fixed seed)",
          "[rl][trainer][convergence]") {
    // Fixed seed 11. On a deterministic map every update contracts the error, so the bound can
    // be tight.
    environment_config config = test::success_config();
    config.max_steps = 200;
    CHECK(q_learning_error(config, 2000, std::nullopt, 11) < 1e-9);
}

TEST_CASE("Q-learning converges to value iteration's Q* on a small slippery map (fixed seed)",
          "[rl][trainer][convergence]") {
    // Fixed seed 12, slip 0.2. With stochastic targets the error shrinks with alpha: alpha
    // decays linearly from 0.5 to 0.002 over 20000 episodes. Values lie in [0, 1]; the bound
    // 0.02 is about 2.5 times the error measured at this seed (0.0082).
    environment_config config = test::success_config();
    config.slip = 0.2;
    config.max_steps = 100;
    const double error = q_learning_error(config, 20000, linear_schedule{0.5, 0.002, 20000}, 12);
    INFO("max-norm error " << error);
    CHECK(error < 0.02);
}

TEST_CASE("after enough episodes the greedy path length equals the BFS optimum (fixed seeds)",
          "[rl][trainer]") {
    // Seeds 1..5, the library's defaults (cost rewards, q_init 0, exponential epsilon from 1, the
    // greedy stopping rule).
    const ascii_map map = parse_ascii_map(test::maze_map);
    const environment env{map.map, *map.start, *map.goal};
    const std::int32_t optimum = bfs_distances(map.map, *map.start)[env.goal_state()];
    REQUIRE(optimum == 14);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        q_learning learner{env.states()};
        train_config training;
        training.episodes = 3000;
        training.seed = seed;
        (void)train(learner, env, training);
        const greedy_result greedy = evaluate_greedy(learner, env, seed);
        INFO("seed " << seed);
        CHECK(greedy.success);
        CHECK(greedy.steps == static_cast<std::uint32_t>(optimum));
        CHECK(greedy.path.size() == greedy.steps + 1);
        CHECK(greedy.path.front() == *map.start);
        CHECK(greedy.path.back() == *map.goal);
        CHECK(greedy.episode_return == 1.0 - static_cast<double>(optimum)); // -1 a step, goal 0
    }
}

TEMPLATE_TEST_CASE("same seed, same table, bit for bit", "[rl][trainer][determinism]", q_learning,
                   sarsa, expected_sarsa, double_q_learning, basic_q_learning<float>) {
    environment_config config;
    config.slip = 0.1;
    const environment env = test::make_environment(test::maze_map, config);
    const auto run = [&env](std::uint64_t seed) {
        epsilon_greedy behaviour;
        auto learner =
            make_learner<TestType>(env.states(), learner_params{}, behaviour, derive_seed(seed, 2));
        train_config training;
        training.episodes = 200;
        training.seed = seed;
        const train_result result = train(learner, env, training, behaviour);
        return std::make_pair(table_bytes(learner), result.training_steps);
    };
    const auto first = run(42);
    const auto second = run(42);
    CHECK(first.first == second.first);
    CHECK(first.second == second.second);
    CHECK(run(43).first != first.first);
}

TEST_CASE("the trainer records every episode", "[rl][trainer]") {
    const environment env = test::make_environment(test::small_map, test::success_config());
    q_learning learner{env.states()};
    train_config training;
    training.episodes = 100;
    training.seed = 5;
    training.greedy_stop = greedy_stopping{0, 0};
    const train_result result = train(learner, env, training);
    REQUIRE(result.episodes.size() == 100);
    CHECK(result.episodes_trained == 100);
    CHECK_FALSE(result.stopped_early);
    std::uint64_t steps = 0;
    const exponential_schedule epsilon = exponential_schedule::halving_at_midpoint(1.0, 100);
    for (std::size_t i = 0; i < result.episodes.size(); ++i) {
        const episode_record &record = result.episodes[i];
        steps += record.steps;
        CHECK(record.epsilon == epsilon(i));
        CHECK(record.success == (record.episode_return == 1.0));
        CHECK(record.truncated == !record.success);
        CHECK((record.truncated ? record.steps == env.max_steps() : record.steps >= 7));
    }
    CHECK(result.episodes[50].epsilon == Approx(0.5));
    CHECK(result.training_steps == steps);

    training.record_episodes = false;
    q_learning other{env.states()};
    const train_result unrecorded = train(other, env, training);
    CHECK(unrecorded.episodes.empty());
    CHECK(unrecorded.training_steps == steps);
    CHECK(other.table() == learner.table());
}

TEST_CASE("early stopping: the documented plateau rule", "[rl][trainer]") {
    const early_stopping rule{3, 0.1, 0};
    CHECK_FALSE(early_stopping{}.enabled());
    CHECK_FALSE(early_stopping{}.should_stop({1, 1, 1, 1, 1, 1, 1, 1}));
    CHECK_FALSE(rule.should_stop({0, 0, 0, 0, 0}));         // fewer than 2 W episodes
    CHECK(rule.should_stop({0, 0, 0, 0, 0, 0}));            // means 0 and 0
    CHECK_FALSE(rule.should_stop({0, 0, 0, 1, 0, 0}));      // means 0 and 1/3
    CHECK(rule.should_stop({5, 1, 1, 1, 1, 1, 1}));         // only the last 2 W episodes count
    CHECK_FALSE(rule.should_stop({5, 0, 0, 0, 1, 1, 1}));   // 0 vs 1
    CHECK_FALSE(rule.should_stop({5, 0, 0, 0, 1, 0, 0}));   // 0 vs 1/3
    CHECK(rule.should_stop({0, 1, 1, 1, 1, 1, 1.3}));       // 1 vs 1.1: change 0.1 <= 0.1
    CHECK_FALSE(rule.should_stop({0, 1, 1, 1, 1, 1, 1.4})); // change 0.1333 > 0.1
    const early_stopping patient{3, 0.1, 10};
    CHECK_FALSE(patient.should_stop(std::vector<double>(9, 0.0)));
    CHECK(patient.should_stop(std::vector<double>(10, 0.0)));
}

TEST_CASE("early stopping ends training on a plateau", "[rl][trainer]") {
    // Fixed seed 8: on the open corridor every episode succeeds, returns are all 1, so the rule
    // fires at the first chance, after 2 W = 20 episodes.
    const environment env = test::make_environment("S..G\n", test::success_config());
    q_learning learner{env.states()};
    train_config training;
    training.episodes = 1000;
    training.seed = 8;
    training.early_stop = early_stopping{10, 0.0, 0};
    const train_result result = train(learner, env, training);
    CHECK(result.stopped_early);
    CHECK(result.episodes_trained == 20);
    CHECK(result.episodes.size() == 20);
}

TEST_CASE("greedy evaluation reports truncation at the step cap", "[rl][trainer]") {
    environment_config config;
    config.max_steps = 25;
    const environment env = test::make_environment(test::small_map, config);
    q_table table{env.states()};
    table(env.start_state(), action::up) = 1.0; // always bump up: never arrives
    const greedy_result greedy = evaluate_greedy(table, env);
    CHECK_FALSE(greedy.success);
    CHECK(greedy.truncated);
    CHECK_FALSE(greedy.terminated);
    CHECK(greedy.steps == 25);
    CHECK(greedy.path.size() == 26);
}

TEST_CASE("count_visits: the counters add up to the episodes and steps, the goal's to the "
          "successes, walls and a walled-in cell stay at 0, and training is unchanged (fixed seed)",
          "[rl][trainer][visits]") {
    // The cell at (2, 2) is walled in: no episode can be there.
    constexpr std::string_view pocket_map = "S....\n"
                                            ".###.\n"
                                            ".#.#.\n"
                                            ".###G\n";
    const environment env = test::make_environment(pocket_map, test::success_config());
    train_config training;
    training.episodes = 300;
    training.seed = 11;
    training.greedy_stop = greedy_stopping{0, 0};
    q_learning plain{env.states()};
    const train_result without = train(plain, env, training);
    CHECK(without.visits.empty());

    training.count_visits = true;
    q_learning counted{env.states()};
    const train_result with = train(counted, env, training);
    REQUIRE(with.visits.size() == env.states());
    CHECK(counted.table() == plain.table()); // counting draws nothing and changes nothing
    std::uint64_t total = 0;
    for (const std::uint64_t v : with.visits) {
        total += v;
    }
    CHECK(total == with.episodes_trained + with.training_steps);
    std::uint64_t successes = 0;
    for (const episode_record &e : with.episodes) {
        successes += e.success ? 1 : 0;
    }
    REQUIRE(successes > 0);
    // The goal is terminal: entered once by every successful episode and by no other.
    CHECK(with.visits[env.goal_state()] == successes);
    CHECK(with.visits[env.start_state()] >= with.episodes_trained);
    for (std::uint32_t s = 0; s < env.states(); ++s) {
        if (!env.passable(s)) { CHECK(with.visits[s] == 0); }
    }
    CHECK(with.visits[2 * 5 + 2] == 0);
}
