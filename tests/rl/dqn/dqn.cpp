// SPDX-License-Identifier: MIT
// The DQN's parts (rl/dqn/): replay buffer, multi-map environment, Q-network and its weights
// file, Double-DQN learner, policies, the lookahead rule, the training loop and the curriculum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pathfinder/grid/ascii_map.hpp"
#include "pathfinder/rl.hpp" // the umbrella first: the forward declarations agree with the definitions
#include "pathfinder/rl/curriculum.hpp"
#include "pathfinder/rl/dqn.hpp"
#include "pathfinder/search/distance_field.hpp"

/// Heap allocations through operator new so far in this program (allocations.cpp).
std::size_t allocation_count() noexcept;

namespace {

namespace pf = pathfinder;

/// Three tiny fixed maps (5 x 5).
std::vector<pf::grid> tiny_maps() {
    return {pf::parse_ascii_map(".....\n.#.#.\n.....\n.#.#.\n.....\n").map,
            pf::parse_ascii_map("..#..\n..#..\n.....\n.##..\n.....\n").map,
            pf::parse_ascii_map(".....\n.###.\n...#.\n.#...\n.....\n").map};
}

pf::multi_map_config small_env() {
    pf::multi_map_config env;
    env.window = 5;
    env.max_steps = 40;
    env.min_distance = 2;
    return env;
}

/// A small, fast DQN of the parts, as pathfinder_dqn assembles them: a 2 x 32 network over
/// `encoder`, its Double-DQN learner, the loop-breaking greedy policy and epsilon-greedy over
/// it (seeds derived from `seed` as the program's).
struct small_dqn {
    using greedy_type = pf::loop_breaking_q_policy<pf::q_network>;
    using behaviour_type = pf::epsilon_greedy_q_policy<greedy_type>;

    pf::observation_encoder encoder;
    pf::q_network network;
    pf::double_dqn learner;
    greedy_type greedy;
    behaviour_type behaviour;

    small_dqn(pf::observation_encoder e, std::uint64_t seed, float loop_penalty = 0.0f,
              std::uint64_t learning_starts = 200)
        : encoder{e}, network{e, network_config(seed)}, learner{network,
                                                                learner_config(seed,
                                                                               learning_starts)},
          greedy{network, loop_penalty}, behaviour{greedy, pf::linear_schedule{1.0, 0.05, 4000},
                                                   pf::derive_seed(seed, 1)} {}

    static pf::q_network_config network_config(std::uint64_t seed) {
        pf::q_network_config config;
        config.hidden = {32, 32};
        config.optimiser.learning_rate = 1e-3;
        config.seed = pf::derive_seed(seed, 0);
        return config;
    }
    static pf::double_dqn_config learner_config(std::uint64_t seed, std::uint64_t learning_starts) {
        pf::double_dqn_config config;
        config.gamma = 0.95;
        config.batch_size = 32;
        config.replay_capacity = 5000;
        config.learning_starts = learning_starts;
        config.target_period = 200;
        config.seed = pf::derive_seed(seed, 2);
        return config;
    }
};

/// The standard encoder of small_env (5 x 5 window, 79 floats).
constexpr pf::observation_encoder small_standard{pf::observation_layout::standard, 5};

} // namespace

TEST_CASE("replay buffer: a ring that overwrites the oldest transition") {
    pathfinder::replay_buffer buffer{3, 2};
    for (int i = 0; i < 5; ++i) {
        const float o[2] = {static_cast<float>(i), 0.0f};
        const float n[2] = {static_cast<float>(i + 1), 1.0f};
        buffer.push(o, static_cast<std::uint32_t>(i % 4), 0.5f * static_cast<float>(i), n, i == 3);
    }
    CHECK(buffer.size() == 3);
    CHECK(buffer.pushed() == 5);
    // Oldest held is transition 2, then 3, then 4.
    for (std::size_t i = 0; i < 3; ++i) {
        const std::size_t s = buffer.slot(i);
        CHECK(buffer.observation(s)[0] == static_cast<float>(i + 2));
        CHECK(buffer.next_observation(s)[0] == static_cast<float>(i + 3));
        CHECK(buffer.action(s) == (i + 2) % 4);
        CHECK(buffer.reward(s) == 0.5f * static_cast<float>(i + 2));
        CHECK(buffer.terminated(s) == (i + 2 == 3));
    }
    pathfinder::rng generator{1};
    std::size_t slots[100];
    buffer.sample(100, generator, slots);
    for (std::size_t s : slots) {
        CHECK(s < 3);
    }
    // Observations and next observations (floats), actions, rewards (floats), flags.
    CHECK(buffer.bytes() == 3 * 2 * 4 * 2 + 3 + 3 * 4 + 3);
    CHECK(pathfinder::replay_buffer::bytes_for(3, 2) == static_cast<double>(buffer.bytes()));
}

TEST_CASE("replay buffer: last_slot is the slot the last push wrote, also when it wraps") {
    pathfinder::replay_buffer buffer{3, 1};
    for (int i = 0; i < 7; ++i) {
        const float o[1] = {static_cast<float>(i)};
        buffer.push(o, 0, static_cast<float>(i), o, false);
        CHECK(buffer.last_slot() == static_cast<std::size_t>(i % 3));
        CHECK(buffer.last_slot() == buffer.slot(buffer.size() - 1)); // the newest
        CHECK(buffer.reward(buffer.last_slot()) == static_cast<float>(i));
    }
}

TEST_CASE("multi-map environment: drawn pairs are connected, far enough apart, with BFS optimum") {
    const auto maps = tiny_maps();
    const auto tasks = pathfinder::draw_tasks(maps, 200, 4, 7); // fixed seed 7
    REQUIRE(tasks.size() == 200);
    std::vector<int> per_map(3, 0);
    for (const auto &t : tasks) {
        ++per_map[t.map];
        const auto steps = pathfinder::bfs_distances(maps[t.map], t.start);
        CHECK(steps[maps[t.map].id(t.goal)] == t.optimal_steps);
        CHECK(t.optimal_steps >= 4);
    }
    for (int n : per_map) {
        CHECK(n > 40);
    }
    CHECK(pathfinder::draw_tasks(maps, 200, 4, 7).front().start == tasks.front().start);
}

TEST_CASE("multi-map environment: bump, goal termination and step-cap truncation") {
    pathfinder::multi_map_config config;
    config.max_steps = 3;
    pathfinder::multi_map_environment env{{pathfinder::parse_ascii_map("...\n.#.\n...\n").map},
                                          config};
    env.reset(pathfinder::episode_task{0, {0, 0}, {2, 0}, 2});
    auto r = env.step(pathfinder::action::up); // off the map
    CHECK(r.outcome == pathfinder::step_outcome::bumped);
    CHECK(r.reward == config.rewards.bump());
    CHECK(env.position() == pathfinder::point{0, 0});
    r = env.step(pathfinder::action::right);
    CHECK(r.outcome == pathfinder::step_outcome::moved);
    CHECK(!r.done());
    r = env.step(pathfinder::action::right); // goal on the third step: terminated, not truncated
    CHECK(r.outcome == pathfinder::step_outcome::goal);
    CHECK(r.terminated);
    CHECK(!r.truncated);
    env.reset(pathfinder::episode_task{0, {0, 0}, {2, 2}, 4});
    (void)env.step(pathfinder::action::up);
    (void)env.step(pathfinder::action::down);
    r = env.step(pathfinder::action::right); // from (0, 1) into the wall (1, 1), on the third step
    CHECK(r.outcome == pathfinder::step_outcome::bumped);
    CHECK(r.truncated);
    CHECK(!r.terminated);
}

TEST_CASE("multi-map environment: the episode trail counts every step's cell, reset clears it") {
    pathfinder::multi_map_config config;
    config.window = 3;
    config.layout = pathfinder::observation_layout::visits;
    pathfinder::multi_map_environment env{{pathfinder::parse_ascii_map("....\n.#..\n....\n").map},
                                          config};
    CHECK(env.observation_width() == 40);
    env.reset(pathfinder::episode_task{0, {0, 0}, {3, 2}, 5});
    namespace action = pathfinder::action;
    // right to (1, 0); down bumps into the wall (1, 1), staying on (1, 0); left, right, right to
    // (2, 0); down to (2, 1).
    for (const auto a :
         {action::right, action::down, action::left, action::right, action::right, action::down}) {
        (void)env.step(a);
    }
    REQUIRE(env.position() == pathfinder::point{2, 1});
    // Hand count: (0, 0) start + 1, (1, 0) 3 (one of them the bump), (2, 0) 1, (2, 1) 1.
    const std::vector<std::string> expected{"2310", "0010", "0000"};
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 4; ++x) {
            INFO("cell " << x << ", " << y);
            CHECK(env.visits(pathfinder::point{x, y}) ==
                  static_cast<std::uint32_t>(expected[y][x] - '0'));
        }
    }
    CHECK(env.visits(pathfinder::point{-1, 0}) == 0);
    // The observation's visit plane around (2, 1): x in [1, 3], y in [0, 2].
    std::vector<float> obs(40, -7.0f);
    env.observe(obs.data());
    const std::vector<float> plane(obs.begin() + 31, obs.end());
    CHECK(plane == std::vector<float>{0.75f, 0.25f, 0.0f, 0.0f, 0.25f, 0.0f, 0.0f, 0.0f, 0.0f});
    // Bumping on the spot keeps counting and the plane saturates at 1; a reset clears the trail.
    for (int i = 0; i < 5; ++i) {
        (void)env.step(action::left); // into the wall (1, 1)
    }
    CHECK(env.visits(pathfinder::point{2, 1}) == 6);
    env.observe(obs.data());
    CHECK(obs[31 + 4] == 1.0f);
    env.reset(pathfinder::episode_task{0, {3, 0}, {0, 2}, 5});
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 4; ++x) {
            CHECK(env.visits(pathfinder::point{x, y}) == (x == 3 && y == 0 ? 1u : 0u));
        }
    }
}

TEST_CASE("multi-map environment: steps and observations allocate nothing, in every layout") {
    for (const auto layout :
         {pathfinder::observation_layout::standard, pathfinder::observation_layout::visits,
          pathfinder::observation_layout::lookahead}) {
        pathfinder::multi_map_config config;
        config.layout = layout;
        pathfinder::multi_map_environment env{tiny_maps(), config};
        std::vector<float> obs(env.observation_width());
        pathfinder::rng generator{3}; // fixed seed
        env.reset(generator);
        const std::size_t before = allocation_count();
        for (std::uint32_t i = 0; i < 500; ++i) {
            if (env.step(generator.uniform_below(4)).done()) {
                env.reset(env.task()); // a fixed-task reset: no drawing, no BFS
            }
            env.observe(obs.data());
        }
        CHECK(allocation_count() == before);
    }
    // The counter sees an allocation (so the checks above can fail).
    const std::size_t before = allocation_count();
    std::vector<int> control(3, 1);
    CHECK(allocation_count() > before);
    CHECK(control.size() == 3);
}

TEST_CASE("multi-map environment: potential-based shaping adds gamma phi(s') - phi(s)") {
    pathfinder::multi_map_config config;
    config.shaping = 0.5;
    config.shaping_gamma = 0.9;
    pathfinder::multi_map_environment env{{pathfinder::parse_ascii_map("...\n...\n").map}, config};
    env.reset(pathfinder::episode_task{0, {0, 0}, {2, 0}, 2});
    // phi = -0.5 |s - g|_1. Bump up at distance 2: 0.5 (2 - 0.9 * 2) = 0.1 on top of the bump.
    CHECK(env.step(pathfinder::action::up).reward == Approx(config.rewards.bump() + 0.1));
    // Right, 2 -> 1: 0.5 (2 - 0.9) = 0.55; down, 1 -> 2: 0.5 (1 - 1.8) = -0.4.
    CHECK(env.step(pathfinder::action::right).reward == Approx(config.rewards.step + 0.55));
    CHECK(env.step(pathfinder::action::down).reward == Approx(config.rewards.step - 0.4));
    (void)env.step(pathfinder::action::up);
    // Into the goal, 1 -> 0: 0.5.
    CHECK(env.step(pathfinder::action::right).reward == Approx(config.rewards.goal + 0.5));
}

TEST_CASE("fill_bfs_distances matches a brute-force relaxation and allocates nothing") {
    // Oracle: Bellman-Ford style relaxation to a fixed point over every cell (fixed map).
    const pathfinder::grid map =
        pathfinder::parse_ascii_map("..#....\n.##.##.\n...#...\n#.....#\n..#.#..\n").map;
    std::vector<std::int32_t> field(map.size());
    std::vector<pathfinder::cell_id> frontier(map.size());
    const pathfinder::point source{0, 0};
    const std::size_t before = allocation_count();
    pathfinder::fill_bfs_distances(map, source, field.data(), frontier.data());
    CHECK(allocation_count() == before);
    const std::int32_t far = 1 << 20;
    std::vector<std::int32_t> oracle(map.size(), far);
    oracle[map.id(source)] = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (pathfinder::cell_id i = 0; i < map.size(); ++i) {
            const pathfinder::point p = map.position(i);
            if (!map.passable(p)) { continue; }
            for (const pathfinder::point q :
                 {pathfinder::point{p.x + 1, p.y}, pathfinder::point{p.x - 1, p.y},
                  pathfinder::point{p.x, p.y + 1}, pathfinder::point{p.x, p.y - 1}}) {
                if (map.passable(q) && oracle[map.id(q)] + 1 < oracle[i]) {
                    oracle[i] = oracle[map.id(q)] + 1;
                    changed = true;
                }
            }
        }
    }
    for (pathfinder::cell_id i = 0; i < map.size(); ++i) {
        const std::int32_t expected = oracle[i] == far ? pathfinder::unreachable_steps : oracle[i];
        CHECK(field[i] == expected);
    }
}

TEST_CASE("dqn: terminated transitions do not bootstrap, truncated ones do") {
    // One transition repeated: the fixed point of the update is the closed-form Q.
    for (const bool terminated : {true, false}) {
        const pf::observation_encoder encoder{pf::observation_layout::standard, 1}; // 7 floats
        pf::q_network_config net_config = small_dqn::network_config(3);
        net_config.max_gradient_norm = 0.0f;
        pf::q_network network{encoder, net_config};
        pf::double_dqn_config config = small_dqn::learner_config(3, 1u << 30); // no auto updates
        config.target_period = 1;
        config.gamma = 0.5;
        pf::double_dqn learner{network, config};
        const float o[7] = {0.3f, -0.2f, 0.5f, 1.0f, 0.0f, 0.1f, -0.4f};
        // Next observation = this one, reward 1: terminated Q = 1; bootstrapped Q = 1 / (1 - 0.5)
        // = 2.
        CHECK(learner.observe(o, 2, 1.0f, o, terminated) == -1.0f); // stored, no update
        for (int i = 0; i < 3000; ++i) {
            (void)learner.learn();
        }
        float q[4];
        network.q_values(o, q);
        INFO("terminated " << terminated);
        CHECK(q[2] == Approx(terminated ? 1.0 : 2.0).epsilon(0.02));
    }
}

TEST_CASE("dqn: solves a tiny fixed map set to 100 % greedy success (fixed seed 1)") {
    // Greedy validation every 2000 steps on 60 fixed tasks (seed 99); training must reach 100 %
    // success, with paths within half a step of the optimum on average, by 30000 steps.
    const auto maps = tiny_maps();
    pf::multi_map_environment env{maps, small_env()};
    small_dqn dqn{small_standard, 1};
    pf::dqn_training_loop<small_dqn::behaviour_type, pf::double_dqn> loop{
        dqn.behaviour, dqn.learner, dqn.encoder, env, 2};
    const auto tasks = pf::draw_tasks(maps, 60, 2, 99);
    double success = 0.0, excess = 0.0;
    while (loop.steps() < 30000) {
        loop.run(2000);
        const auto rollouts = pf::evaluate_policy(dqn.greedy, dqn.encoder, env, tasks);
        success = pf::success_rate(rollouts);
        excess = 0.0;
        for (const auto &r : rollouts) {
            excess += r.steps - r.optimal_steps;
        }
        excess /= static_cast<double>(rollouts.size());
        if (success == 1.0 && excess < 0.5) { break; }
    }
    INFO("steps " << loop.steps() << ", success " << success << ", mean excess " << excess);
    CHECK(success == 1.0);
    CHECK(excess < 0.5);
    CHECK(dqn.learner.transitions() == loop.steps());
}

TEST_CASE("dqn: same seed, same weights bit for bit, another seed differs, in each encoder") {
    const auto maps = tiny_maps();
    for (const auto layout : {pf::observation_layout::standard, pf::observation_layout::visits,
                              pf::observation_layout::lookahead}) {
        const pf::observation_encoder encoder{layout, 5};
        auto train = [&](std::uint64_t seed) {
            pf::multi_map_environment env{maps, small_env()};
            small_dqn dqn{encoder, seed, 0.1f};
            pf::dqn_training_loop<small_dqn::behaviour_type, pf::double_dqn> loop{
                dqn.behaviour, dqn.learner, dqn.encoder, env, seed};
            loop.run(1500);
            return dqn.network.online();
        };
        const pf::mlp a = train(4), b = train(4), c = train(5);
        INFO("encoder " << encoder.tag());
        CHECK(a.inputs() == encoder.width());
        CHECK(a.same_parameters(b));
        CHECK(!a.same_parameters(c));
    }
}

TEST_CASE("dqn: the encoder's name and window round-trip through the weights file") {
    const auto dir = std::filesystem::temp_directory_path();
    const auto path = dir / "pathfinder_test_dqn_weights.txt";
    for (const auto layout : {pf::observation_layout::standard, pf::observation_layout::visits,
                              pf::observation_layout::lookahead}) {
        for (const std::int32_t window : {3, 5, 9}) {
            const pf::observation_encoder encoder{layout, window};
            const pf::q_network network{encoder, small_dqn::network_config(8)};
            network.save(path);
            std::ifstream in{path};
            std::string first, second;
            std::getline(in, first);
            std::getline(in, second);
            CHECK(first == "pathfinder-mlp 3 float");
            CHECK(second == "inputs " + std::string{encoder.name()} + ' ' + std::to_string(window));
            in.close();
            const auto loaded = pf::try_load_q_network(path);
            REQUIRE(loaded.has_value());
            CHECK(loaded.value().tag.encoder == encoder);
            CHECK(loaded.value().head.same_parameters(network.online()));
            CHECK(pf::try_load_q_network(path, encoder).has_value());
        }
    }
    CHECK(pf::observation_encoder::from_tag("lookahead 9") ==
          pf::observation_encoder{pf::observation_layout::lookahead, 9});
    for (const char *bad : {"lookahead 1", "visits 4", "visits 65", "foveated 9", "planned 9",
                            "visits", "visits 9 9", "visits x", ""}) {
        CHECK(!pf::observation_encoder::from_tag(bad));
    }
    std::filesystem::remove(path);
}

TEST_CASE("dqn: a wrong encoder or window is refused with file and reason") {
    const auto dir = std::filesystem::temp_directory_path();
    const auto path = dir / "pathfinder_test_dqn_encoder.txt";
    const pf::observation_encoder visits{pf::observation_layout::visits, 5};
    pf::q_network{visits, small_dqn::network_config(8)}.save(path);
    auto refusal = [&](const std::optional<pf::observation_encoder> &expected) {
        const auto loaded = pf::try_load_q_network(path, expected);
        REQUIRE(!loaded.has_value());
        return loaded.error().to_string();
    };
    const std::string name = pf::shown_file_name(path.string());
    CHECK(refusal(pf::observation_encoder{pf::observation_layout::lookahead, 5}) ==
          name + ":2: the weights are for encoder 'visits 5' where 'lookahead 5' was expected");
    CHECK(refusal(pf::observation_encoder{pf::observation_layout::visits, 7}) ==
          name + ":2: the weights are for encoder 'visits 5' where 'visits 7' was expected");
    // A file whose tag names another window than its inputs fit, and one that names none.
    pf::mlp net{std::vector<std::size_t>{visits.width(), 8, 4}, 1};
    net.set_input_tag("visits 7");
    net.save(path);
    CHECK(refusal(std::nullopt) == name + ":2: a network of sizes 104-8-4 does not fit encoder "
                                          "'visits 7' (200 inputs, 4 outputs)");
    net.set_input_tag("foveated 5");
    net.save(path);
    CHECK(refusal(std::nullopt)
              .rfind(name + ":2: the weights' encoder 'foveated 5' is not one "
                            "of standard, visits or lookahead",
                     0) == 0);
    pf::mlp{std::vector<std::size_t>{visits.width(), 8, 4}, 1}.save(path); // format 2
    CHECK(refusal(std::nullopt) == name + ":1: the weights name no observation encoder (format "
                                          "1 or 2); retrain with pathfinder_dqn train (format 3)");
    std::filesystem::remove(path);
}

namespace {

/// Two curriculum stages on the tiny maps: "easy" (map 0, 20 validation tasks, seed 1), "hard"
/// (maps 1 and 2, `hard_tasks` validation tasks, seed 2), each validated on its training maps.
std::pair<pf::curriculum_stage, pf::curriculum_stage> tiny_stages(std::size_t hard_tasks) {
    const auto maps = tiny_maps();
    pf::curriculum_stage easy{"easy", 5, 0.0, 0.0, {maps[0]}, {maps[0]}, {}};
    easy.validation = pf::draw_tasks(easy.validation_maps, 20, 2, 1);
    pf::curriculum_stage hard{"hard", 5, 0.2, 0.2, {maps[1], maps[2]}, {maps[1], maps[2]}, {}};
    hard.validation = pf::draw_tasks(hard.validation_maps, hard_tasks, 2, 2);
    return {easy, hard};
}

} // namespace

TEST_CASE("curriculum: promotion on validation success, equal step budget without it") {
    const auto [easy, hard] = tiny_stages(20);
    pf::curriculum_config config;
    config.total_steps = 6000;
    config.evaluation_period = 1000;
    config.promotion_threshold = 0.0; // promote at the first validation
    config.environment = small_env();
    auto run = [&](const std::vector<pf::curriculum_stage> &stages) {
        small_dqn dqn{small_standard, 1};
        auto result = pf::train_curriculum(dqn.behaviour, dqn.greedy, dqn.learner, dqn.encoder,
                                           stages, config);
        CHECK(dqn.learner.transitions() == 6000);
        return result;
    };
    const auto with = run({easy, hard});
    REQUIRE(with.promotions == std::vector<std::uint64_t>{1000});
    CHECK(with.final_stage == 1);
    REQUIRE(with.curve.size() == 6);
    CHECK(with.curve[0].promoted);
    CHECK(with.curve[1].stage == 1);
    config.promotion_threshold = 1.01; // never promotes
    const auto never = run({easy, hard});
    CHECK(never.promotions.empty());
    CHECK(never.final_stage == 0);
    const auto without = run({hard});
    CHECK(without.curve.size() == 6);
}

TEST_CASE("dqn: loop breaking takes Q less the penalty times the visit value of each move's cell") {
    // The agent at (1, 1) of a 3 x 3 map with a wall above it, after a walk that leaves
    // hand-counted visits: its own cell 2, right 4, down 1, left 0. The counts come from the
    // environment, not from an observation.
    const std::vector<pf::grid> maps{pf::parse_ascii_map(".#.\n...\n...\n").map};
    pf::multi_map_config config;
    config.window = 3;
    config.max_steps = 100;
    pf::multi_map_environment env{maps, config};
    env.reset(pf::episode_task{0, {2, 1}, {0, 0}, 3}); // start right of the centre: (2,1) = 1
    for (const std::uint32_t a :
         {pf::action::up, pf::action::down, pf::action::down, pf::action::left, pf::action::up}) {
        (void)env.step(a); // (2,1) bump -> 2, (2,2) 1, (2,2) bump -> 2, (1,2) 1, (1,1) 1
    }
    (void)env.step(pf::action::right); // (2,1) 3
    (void)env.step(pf::action::right); // bump at the map's edge: (2,1) 4
    (void)env.step(pf::action::left);  // (1,1) 2
    REQUIRE(env.position() == pf::point{1, 1});
    CHECK(env.visits({1, 1}) == 2);
    CHECK(env.visits({2, 1}) == 4);
    CHECK(env.visits({1, 2}) == 1);
    CHECK(env.visits({0, 1}) == 0);
    // Up is the wall: moving up stays on the agent's cell. By hand: up, right, down, left.
    const float visit[4] = {0.5f, 1.0f, 0.25f, 0.0f};
    const pf::observation_encoder encoder{pf::observation_layout::standard, 3};
    const pf::q_network network{encoder, small_dqn::network_config(6)};
    std::vector<float> obs(encoder.width());
    encoder.encode(env, obs.data());
    for (const float penalty : {0.0f, 0.05f, 0.3f, 1000.0f}) {
        const pf::loop_breaking_q_policy<pf::q_network> policy{network, penalty};
        float q[4];
        network.q_values(obs.data(), q);
        std::uint32_t expected = 0;
        for (std::uint32_t a = 1; a < 4; ++a) {
            if (q[a] - penalty * visit[a] > q[expected] - penalty * visit[expected]) {
                expected = a;
            }
        }
        INFO("penalty " << penalty << ", q " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]);
        CHECK(policy.act(env, obs.data()) == expected);
        if (penalty == 1000.0f) { CHECK(expected == 3); } // the only unvisited cell: left
        if (penalty == 0.0f) {
            CHECK(policy.act(env, obs.data()) ==
                  pf::greedy_q_policy<pf::q_network>{network}.act(env, obs.data()));
        }
    }
}

TEST_CASE("dqn: loop breaking gets an untrained greedy network out of its loops (fixed seed 11)") {
    // An untrained network's greedy policy is a fixed map from observations to actions: on an
    // open 5 x 5 map it walks into a wall or a cycle and stays there until the step cap. With a
    // large penalty every step goes to a least-visited neighbour instead, so the agent keeps
    // covering new cells and reaches the goal.
    const std::vector<pf::grid> maps{
        pf::parse_ascii_map(".....\n.....\n.....\n.....\n.....\n").map};
    pf::multi_map_config env_config;
    env_config.window = 3;
    env_config.max_steps = 200;
    pf::multi_map_environment env{maps, env_config};
    const std::vector<pf::episode_task> tasks{
        {0, {0, 0}, {4, 4}, 8}, {0, {4, 0}, {0, 4}, 8}, {0, {2, 2}, {0, 0}, 4}};
    const pf::observation_encoder encoder{pf::observation_layout::visits, 3};
    const pf::q_network network{encoder, small_dqn::network_config(11)};
    const pf::greedy_q_policy<pf::q_network> plain{network};
    const pf::loop_breaking_q_policy<pf::q_network> breaker{network, 1000.0f};
    const auto looped = pf::evaluate_policy(plain, encoder, env, tasks);
    const auto broken = pf::evaluate_policy(breaker, encoder, env, tasks);
    CHECK(pf::success_rate(looped) < 1.0);
    for (const auto &r : broken) {
        CHECK(r.success);
        CHECK(r.steps < 200);
    }
}

TEST_CASE("lookahead rule: its values are the lookahead encoder's, and with a whole-map view it "
          "walks A*'s length") {
    // The rule reads the environment; the lookahead encoder writes the same values into the
    // observation at [4 k^2 + 4, 4 k^2 + 8). On a 5 x 5 map a 9 x 9 window sees the whole map
    // from anywhere (no exits), so the values follow the BFS distance and every episode is
    // optimal (an oracle independent of the rule: the tasks' BFS optimum).
    const auto maps = tiny_maps();
    pf::multi_map_config config = small_env();
    pf::multi_map_environment env{maps, config};
    const pf::observation_encoder encoder{pf::observation_layout::lookahead, 9};
    const pf::lookahead_rule rule{9};
    std::vector<float> obs(encoder.width());
    const auto tasks = pf::draw_tasks(maps, 40, 2, 5); // fixed seed
    for (const auto &task : tasks) {
        env.reset(task);
        encoder.encode(env, obs.data());
        float q[4];
        rule.q_values(env, obs.data(), q);
        for (std::size_t a = 0; a < 4; ++a) {
            CHECK(q[a] == obs[pf::observation_size(9, pf::observation_layout::visits) + a]);
        }
    }
    const pf::lookahead_policy policy{rule, 0.05f};
    for (const auto &r : pf::evaluate_policy(policy, encoder, env, tasks)) {
        CHECK(r.success);
        CHECK(static_cast<std::int32_t>(r.steps) == r.optimal_steps);
    }
}

TEST_CASE("double dqn: each update is the Double-DQN update written out, bit for bit") {
    // The oracle: the update written out here from the network, loss and optimiser pieces, on
    // the transitions the test made (not the replay's copies of them), with minibatches from
    // the learner's sampler rng(seed) and y = r + gamma Q_target(o', argmax Q_online(o'))
    // (y = r when terminated). Fixed seeds 7 (network and minibatches) and 12 (transitions).
    using pf::mlp;
    const pf::observation_encoder encoder{pf::observation_layout::standard, 1}; // 7 floats
    constexpr std::size_t width = 7, count = 40;
    const pf::q_network_config net_config = small_dqn::network_config(7);
    pf::q_network network{encoder, net_config};
    pf::double_dqn_config config = small_dqn::learner_config(7, 1u << 30); // updates by learn()
    config.target_period = 3;
    pf::double_dqn learner{network, config};
    pf::rng draw{12};
    std::vector<std::vector<float>> obs(count, std::vector<float>(width)), next = obs;
    std::vector<std::uint32_t> actions(count);
    std::vector<float> rewards(count);
    std::vector<bool> terminal(count);
    for (std::size_t i = 0; i < count; ++i) {
        for (std::size_t j = 0; j < width; ++j) {
            obs[i][j] = static_cast<float>(draw.uniform01() * 2.0 - 1.0);
            next[i][j] = static_cast<float>(draw.uniform01() * 2.0 - 1.0);
        }
        actions[i] = draw.uniform_below(4);
        rewards[i] = static_cast<float>(draw.uniform01() - 0.5);
        terminal[i] = i % 5 == 4;
        (void)learner.observe(obs[i].data(), actions[i], rewards[i], next[i].data(), terminal[i]);
    }
    mlp online{width, net_config.hidden, 4, net_config.seed};
    mlp target = online;
    pf::adam optimiser{online, net_config.optimiser};
    pf::rng sampler{config.seed};
    const auto batch = static_cast<Eigen::Index>(config.batch_size);
    mlp::matrix x(width, batch), x_next(width, batch), y(1, batch), chosen(1, batch), dchosen,
        grad(4, batch);
    std::vector<std::size_t> picked(config.batch_size);
    const auto gamma = static_cast<float>(config.gamma);
    for (int update = 1; update <= 8; ++update) {
        for (Eigen::Index b = 0; b < batch; ++b) {
            picked[b] = sampler.uniform_below(static_cast<std::uint32_t>(count));
            for (std::size_t j = 0; j < width; ++j) {
                x(j, b) = obs[picked[b]][j];
                x_next(j, b) = next[picked[b]][j];
            }
        }
        const mlp::matrix q_online_next = online.forward(x_next);
        const mlp::matrix &q_target_next = target.forward(x_next);
        for (Eigen::Index b = 0; b < batch; ++b) {
            Eigen::Index best = 0;
            q_online_next.col(b).maxCoeff(&best);
            const float bootstrap = terminal[picked[b]] ? 0.0f : q_target_next(best, b);
            y(0, b) = rewards[picked[b]] + gamma * bootstrap;
        }
        const mlp::matrix &q = online.forward(x);
        for (Eigen::Index b = 0; b < batch; ++b) {
            chosen(0, b) = q(actions[picked[b]], b);
        }
        const float loss = pf::huber_loss(chosen, y, net_config.huber_delta, dchosen);
        grad.setZero();
        for (Eigen::Index b = 0; b < batch; ++b) {
            grad(actions[picked[b]], b) = dchosen(0, b);
        }
        online.backward(grad);
        online.clip_gradients(net_config.max_gradient_norm);
        optimiser.step(online);
        if (update % 3 == 0) { target.copy_parameters(online); }
        INFO("update " << update);
        CHECK(learner.learn() == loss);
        CHECK(network.online().same_parameters(online));
        CHECK(network.target().same_parameters(target));
    }
}

TEST_CASE("dqn: acting, storing and learning allocate nothing after warm-up, in each encoder") {
    for (const auto layout : {pf::observation_layout::standard, pf::observation_layout::visits,
                              pf::observation_layout::lookahead}) {
        INFO("layout " << static_cast<int>(layout));
        pf::multi_map_environment env{tiny_maps(), small_env()};
        small_dqn dqn{pf::observation_encoder{layout, 5}, 2, 0.1f, 50};
        std::vector<float> obs(dqn.encoder.width()), next(dqn.encoder.width());
        pf::rng generator{3}; // fixed seed
        env.reset(generator);
        dqn.encoder.encode(env, obs.data());
        auto step = [&] {
            const std::uint32_t a = dqn.behaviour.act(env, obs.data());
            const pf::step_result r = env.step(a);
            dqn.encoder.encode(env, next.data());
            (void)dqn.learner.observe(obs.data(), a, static_cast<float>(r.reward), next.data(),
                                      r.terminated);
            if (r.done()) {
                env.reset(env.task()); // a fixed-task reset: no drawing, no BFS
                dqn.encoder.encode(env, obs.data());
            } else {
                obs.swap(next);
            }
        };
        for (int i = 0; i < 100; ++i) {
            step(); // past learning_starts: the first update sizes the pass buffers
        }
        const std::size_t before = allocation_count();
        for (int i = 0; i < 500; ++i) {
            step();
        }
        CHECK(allocation_count() == before);
        CHECK(dqn.learner.updates() == 551);
    }
}

TEST_CASE("dqn: mean_excess averages (steps - optimum) / optimum over the successes") {
    // Hand arithmetic: successes 12 of 10 (0.2) and 9 of 9 (0); the failure (100 of 5) and the
    // rollout of optimum 0 are left out: (0.2 + 0) / 2 = 0.1.
    const std::vector<pathfinder::dqn_rollout> rollouts{
        {true, 12, 10}, {false, 100, 5}, {true, 9, 9}, {true, 3, 0}};
    CHECK(pathfinder::mean_excess(rollouts) == Approx(0.1));
    CHECK(pathfinder::mean_excess({{false, 4, 2}}) == 0.0);
    CHECK(pathfinder::mean_excess({}) == 0.0);
}

TEST_CASE("dqn: estimate_dqn_cost bounds what the parts hold, before they are built (#21)") {
    const pf::observation_encoder encoder{pf::observation_layout::standard, 3};
    pf::q_network_config net_config;
    net_config.hidden = {16, 8};
    pf::double_dqn_config config;
    config.batch_size = 32;
    config.replay_capacity = 500;
    config.learning_starts = 40;
    // Without a front, and with a convolutional front of 3 filters of 3 x 3.
    for (const std::int32_t filters : {0, 3}) {
        net_config.conv_filters = filters;
        net_config.conv_kernel = 3;
        const pf::dqn_cost cost =
            pf::estimate_dqn_cost(encoder, net_config.hidden, config, 3, filters);
        pf::q_network network{encoder, net_config};
        pf::double_dqn learner{network, config};
        // Training steps grow the pass buffers to the batch size: still within the estimate.
        std::vector<float> o(encoder.width(), 0.5f), next(encoder.width(), 0.25f);
        for (std::uint32_t i = 0; i < 100; ++i) {
            (void)learner.observe(o.data(), i % 4, -0.1f, next.data(), i % 7 == 0);
        }
        REQUIRE(learner.updates() > 0);
        const double replay = static_cast<double>(learner.replay().bytes());
        const double held =
            static_cast<double>(network.parameter_bytes() + network.optimiser_bytes() +
                                network.workspace_bytes() + learner.workspace_bytes()) +
            replay;
        INFO("conv filters " << filters);
        CHECK(replay <= cost.replay);
        CHECK(replay >= 0.9 * cost.replay);
        CHECK(held <= cost.total());
        CHECK(held >= 0.5 * cost.total());
    }
    // The replay cost of the reproducer, computed without overflow or allocation.
    pf::double_dqn_config huge;
    huge.replay_capacity = 30000000;
    const double big = pf::estimate_dqn_cost(encoder, {8}, huge).replay;
    CHECK(big > 7.6e9);
    CHECK(big < 7.8e9);
    CHECK(pf::replay_buffer::bytes_for(1e12, 31) == 1e12 * (2 * 31 * 4 + 6));
}
