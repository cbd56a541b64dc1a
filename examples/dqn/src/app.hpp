// SPDX-License-Identifier: MIT
// pathfinder_dqn's shared parts: the map sets, the options every command shares, training over
// the rl/dqn parts, and the evaluation's rows, intervals and outputs. The commands are in
// train.cpp, eval.cpp and experiment.cpp. See docs/dqn.md.
#ifndef PATHFINDER_EXAMPLES_DQN_APP_HPP
#define PATHFINDER_EXAMPLES_DQN_APP_HPP

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "train_record.hpp"

#include "pathfinder/core/atomic_file.hpp"
#include "pathfinder/core/random.hpp"
#include "pathfinder/grid/ascii_map.hpp"
#include "pathfinder/grid/generate.hpp"
#include "pathfinder/rl/curriculum.hpp"
#include "pathfinder/rl/dqn.hpp"
#include "pathfinder/rl/q_learning.hpp"
#include "pathfinder/rl/trainer.hpp"
#include "pathfinder/search/astar.hpp"

namespace pathfinder::dqn_app {

namespace pf = pathfinder;

using json = nlohmann::ordered_json;
using steady = std::chrono::steady_clock;

namespace cli = pf::cli;
using cli::usage_error; // bad usage or input: cli::run prints the message and exits with 2

inline double seconds_since(steady::time_point start) {
    return std::chrono::duration<double>(steady::now() - start).count();
}

/// CPU seconds of the process since `start` (std::clock).
inline double cpu_seconds_since(std::clock_t start) {
    return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// ---------------------------------------------------------------------------------------------
// Map sets: the one function that makes them, so it can be switched to another generator.

/// `count` size x size maps, map i with a wall density drawn uniformly in [lo, hi] from
/// rng(derive_seed(seed, i)) and made by random_obstacle_map with seed derive_seed(seed, i)
/// (its corners (0, 0) and (size - 1, size - 1) connected).
inline std::vector<pf::grid> make_map_set(std::int32_t size, double lo, double hi,
                                          std::size_t count, std::uint64_t seed) {
    std::vector<pf::grid> maps;
    maps.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint64_t map_seed = pf::derive_seed(seed, i);
        pf::rng random{map_seed};
        const double density = lo + (hi - lo) * random.uniform01();
        maps.push_back(pf::random_obstacle_map(pf::obstacle_map_spec{
            size, size, density, {0, 0}, {size - 1, size - 1}, pf::derive_seed(map_seed, 1)}));
    }
    return maps;
}

// ---------------------------------------------------------------------------------------------
// Options.

/// Bytes `count` maps of side `size` take with their copies in the environments (the padded
/// cells, about four bytes each in all): what the budget counts for a map set.
inline double map_set_bytes(std::int32_t size, double count) {
    const double side = static_cast<double>(size) + 2.0;
    return count * side * side * 4.0;
}

/// Refuses a value longer than 100 bytes: every option but the file names and --hidden takes
/// a number or a short word, so a huge token is refused with a short message instead of being
/// echoed by CLI11's conversion errors.
inline const CLI::Validator short_value{[](std::string &text) -> std::string {
                                            if (text.size() <= 100) { return {}; }
                                            return "a value of " + std::to_string(text.size()) +
                                                   " bytes is too long ('" + cli::clip(text, 20) +
                                                   "')";
                                        },
                                        ""};

/// Adds short_value to every option of `app` but --help, the file names and --hidden.
inline void check_short_values(CLI::App &app) {
    for (CLI::Option *option : app.get_options()) {
        const std::string name = option->get_name();
        if (name == "--help" || name == "--out" || name == "--weights" || name == "--csv" ||
            name == "--train-record" || name == "--paths" || name == "--hidden" ||
            option->get_type_size() == 0) {
            continue;
        }
        option->check(short_value);
    }
}

/// Bytes an evaluation episode takes (its task, rollout and row, with room to spare).
constexpr double episode_bytes = 256.0;

struct density_range {
    double lo{0.15};
    double hi{0.25};
};

inline density_range parse_density(const std::string &text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) {
        throw usage_error{"--density: expected LO,HI, got '" + cli::clip(text) + "'"};
    }
    auto number = [&](const std::string &part) {
        char *end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(v)) {
            throw usage_error{"--density: '" + cli::clip(part) + "' is not a number"};
        }
        return v;
    };
    const density_range d{number(text.substr(0, comma)), number(text.substr(comma + 1))};
    if (!(d.lo >= 0.0 && d.lo <= d.hi && d.hi < 0.9)) {
        throw usage_error{"--density: need 0 <= LO <= HI < 0.9, got '" + cli::clip(text) + "'"};
    }
    return d;
}

inline std::vector<std::size_t> parse_hidden(const std::string &text) {
    std::vector<std::size_t> sizes;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto comma = text.find(',', start);
        const std::string part =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        char *end = nullptr;
        const unsigned long v = std::strtoul(part.c_str(), &end, 10);
        if (part.empty() || part[0] == '-' || *end != '\0' || v == 0 || v > 4096) {
            throw usage_error{"--hidden: expected sizes in [1, 4096] separated by commas, got '" +
                              cli::clip(text) + "'"};
        }
        sizes.push_back(v);
        if (comma == std::string::npos) { break; }
        start = comma + 1;
    }
    return sizes;
}

/// What every subcommand shares: the maps and episodes.
struct map_options {
    std::int32_t size{20};
    std::string density{"0.15,0.25"};
    std::uint64_t map_seed{1};
    std::int32_t min_distance{0}; // 0: size / 2
    std::uint32_t max_steps{0};   // 0: 5 * size (100 on the recipe's 20 x 20 maps)
    std::int32_t window{pf::default_observation_window};
    pf::observation_layout layout{pf::observation_layout::lookahead};
    double goal_reward{pf::multi_map_config{}.rewards.goal};
    double step_reward{pf::multi_map_config{}.rewards.step};
    double bump_extra{pf::multi_map_config{}.rewards.bump_extra};
    bool old_bump_flag{false}; // --bump-penalty, the old name of --bump-extra, was given
    double shaping{0.1};
    double gamma{0.99}; // set from the agent's --gamma, for the shaping term

    void add(CLI::App &app) {
        app.add_option("--size", size, "map side N (N x N maps)")->capture_default_str();
        app.add_option("--density", density, "wall density range LO,HI, each map's drawn uniformly")
            ->capture_default_str();
        app.add_option("--map-seed", map_seed, "seed of the map set")->capture_default_str();
        app.add_option("--min-distance", min_distance,
                       "fewest steps between start and goal (0: N / 2)")
            ->capture_default_str();
        app.add_option("--max-steps", max_steps, "episode step cap (0: 5 N)")
            ->capture_default_str();
        app.add_option("--goal-reward", goal_reward, "reward for entering the goal")
            ->capture_default_str();
        app.add_option("--step-reward", step_reward, "reward of an ordinary move")
            ->capture_default_str();
        app.add_option("--bump-extra", bump_extra,
                       "added to the step reward on a move into a wall or off the map (a bump is "
                       "a step that did not move; the study file's bump_extra)")
            ->capture_default_str();
        // The old name, whose "penalty" was added, not subtracted: refused in check().
        app.add_option_function<std::string>(
               "--bump-penalty", [this](const std::string &) { old_bump_flag = true; }, "")
            ->group("");
        app.add_option("--shaping", shaping,
                       "potential-based shaping weight on the Manhattan distance to the goal (0: "
                       "off)")
            ->capture_default_str();
    }
    void check() {
        if (old_bump_flag) {
            throw usage_error{"--bump-penalty was renamed --bump-extra (the same value: added to "
                              "the step reward on a bump)"};
        }
        if (size < 3 || size > 1024) {
            throw usage_error{"--size: must be in [3, 1024], got " + std::to_string(size)};
        }
        (void)parse_density(density);
        if (min_distance < 0) { throw usage_error{"--min-distance: must be >= 0"}; }
        if (min_distance == 0) { min_distance = size / 2; }
        if (max_steps == 0) { max_steps = 5u * static_cast<std::uint32_t>(size); }
        if (!(shaping >= 0.0 && shaping <= 100.0)) {
            throw usage_error{"--shaping: must be in [0, 100]"};
        }
        for (const double r : {goal_reward, step_reward, bump_extra, step_reward + bump_extra}) {
            if (!std::isfinite(r) || std::abs(r) > pf::max_reward_magnitude) {
                throw usage_error{"--goal-reward/--step-reward/--bump-extra: must be finite, at "
                                  "most 1e6 in magnitude"};
            }
        }
        if (window < 1 || window % 2 == 0 || window > pf::max_observation_window) {
            throw usage_error{"--window: must be odd in [1, 63], got " + std::to_string(window)};
        }
    }
    /// The observation encoder of --observation and --window (checked).
    [[nodiscard]] pf::observation_encoder encoder() const { return {layout, window}; }
    [[nodiscard]] pf::multi_map_config environment() const {
        pf::multi_map_config config;
        config.max_steps = max_steps;
        config.min_distance = min_distance;
        config.window = window;
        config.layout = layout;
        config.rewards.goal = goal_reward;
        config.rewards.step = step_reward;
        config.rewards.bump_extra = bump_extra;
        config.shaping = shaping;
        config.shaping_gamma = gamma;
        return config;
    }
};

/// --loop-penalty: the policy's loop breaking (loop_breaking_q_policy), on train and eval.
inline void add_loop_penalty(CLI::App &app, double &penalty, const std::string &default_text = "") {
    CLI::Option *option = app.add_option(
        "--loop-penalty", penalty,
        "loop breaking, part of the policy: greedy maximises Q minus this times the visit value "
        "of the cell each action leads to (the environment's visit counts; 0: off)" +
            default_text);
    if (default_text.empty()) { option->capture_default_str(); }
}

inline void check_loop_penalty(double penalty) {
    if (!(penalty >= 0.0 && penalty <= 1000.0)) {
        throw usage_error{"--loop-penalty: must be in [0, 1000]"};
    }
}

/// The recipe of record's loop penalty (train's default, and eval --lookahead-only's).
inline constexpr double recipe_loop_penalty = 0.05;

struct train_options {
    map_options maps;
    std::size_t train_maps{200};
    std::size_t validation_maps{20};
    std::size_t validation_episodes{100};
    std::vector<std::uint64_t> unseen_map_seeds{1000, 2000};
    std::size_t unseen_maps{50};
    std::uint64_t seed{1};
    // The defaults are the recipe of record (docs/dqn.md): 10 CPU minutes of one core.
    double minutes{30.0};
    double cpu_minutes{10.0}; // 0: no CPU-time budget
    std::string observation{"lookahead"};
    // 800 000 steps: the recipe's documented runs stopped at 770 000-840 000 steps by the CPU
    // budget; past about 850 000 a seed can collapse (seed 2: validation success 0.98 to 0.68),
    // and a step budget makes the default the same training on any machine (the CPU budget
    // stays as a cap).
    std::uint64_t steps{800000};
    std::uint64_t eval_period{10000};
    std::string out{};
    bool curriculum{true};
    double threshold{0.9};
    std::string hidden{"128,128"};
    double learning_rate{5e-4};
    double gamma{0.95};
    std::size_t batch{64};
    std::size_t replay{200000};
    std::uint64_t learning_starts{1000};
    std::uint32_t train_period{1};
    std::uint32_t target_period{1000};
    double tau{0.0};
    std::uint64_t epsilon_steps{80000}; // 0: steps / 3
    double epsilon_floor{0.05};
    double loop_penalty{recipe_loop_penalty};
    bool plain_dqn{false};
    std::int32_t conv_filters{0}; // 0: no convolutional front
    std::int32_t conv_kernel{3};
    bool progress{false};
    bool save_checkpoints{false};
    cli::memory_budget budget{};

    void add(CLI::App &app, bool with_out) {
        maps.add(app);
        app.add_option("--train-maps", train_maps, "maps in the training set")
            ->capture_default_str();
        app.add_option("--validation-maps", validation_maps,
                       "maps for the learning curve and promotion")
            ->capture_default_str();
        app.add_option("--validation-episodes", validation_episodes,
                       "greedy episodes per validation")
            ->capture_default_str();
        app.add_option("--unseen-map-seeds", unseen_map_seeds,
                       "map seeds of the unseen sets (--unseen-maps maps each) the target "
                       "validation maps are checked against (counts in train.json)")
            ->capture_default_str();
        app.add_option("--unseen-maps", unseen_maps, "maps per unseen set checked")
            ->capture_default_str();
        app.add_option("--seed", seed,
                       "agent seed (network, exploration, minibatches, episode draws)")
            ->capture_default_str();
        app.add_option("--minutes", minutes, "wall-clock training budget")->capture_default_str();
        app.add_option("--cpu-minutes", cpu_minutes,
                       "CPU-time budget of the process (0: none; the first budget reached stops)")
            ->capture_default_str();
        app.add_option("--observation", observation,
                       "observation encoder: standard (3 k^2 + 4 floats), visits (plus the "
                       "agent's trail, 4 k^2 + 4) or lookahead (visits plus four lookahead "
                       "values, a breadth-first search over the k x k view, 4 k^2 + 8; k >= 3); "
                       "written in the weights file's header")
            ->capture_default_str();
        app.add_option("--steps", steps,
                       "environment-step budget (training stops at the first budget reached)")
            ->capture_default_str();
        app.add_option("--eval-period", eval_period, "environment steps between validations")
            ->capture_default_str();
        if (with_out) {
            app.add_option("--out", out, "output directory (weights.txt, curve.csv, train.json)")
                ->required();
            cli::once(
                app.add_flag("--save-checkpoints", save_checkpoints,
                             "also write the weights of every target-stage validation to "
                             "OUT/checkpoints/step_N.txt (for analysis; the writing counts in the "
                             "time budgets)"));
        }
        cli::once(app.add_flag("--curriculum,!--no-curriculum", curriculum,
                               "train through smaller, sparser stages first (the default; "
                               "--no-curriculum: the target stage alone)"));
        app.add_option("--threshold", threshold,
                       "validation success that promotes a curriculum stage")
            ->capture_default_str();
        app.add_option("--window", maps.window, "observation window side k (odd)")
            ->capture_default_str();
        app.add_option("--hidden", hidden, "hidden layer sizes")->capture_default_str();
        app.add_option("--lr", learning_rate, "Adam learning rate")->capture_default_str();
        app.add_option("--gamma", gamma, "discount")->capture_default_str();
        app.add_option("--batch", batch, "minibatch size")->capture_default_str();
        app.add_option("--replay", replay, "replay buffer capacity")->capture_default_str();
        app.add_option("--learning-starts", learning_starts, "steps before the first update")
            ->capture_default_str();
        app.add_option("--train-period", train_period, "environment steps per gradient update")
            ->capture_default_str();
        app.add_option("--target-period", target_period, "updates between hard target updates")
            ->capture_default_str();
        app.add_option("--tau", tau, "Polyak rate (> 0 replaces hard updates)")
            ->capture_default_str();
        app.add_option("--epsilon-steps", epsilon_steps,
                       "steps of linear epsilon decay from 1 (0: steps / 3)")
            ->capture_default_str();
        app.add_option("--epsilon-floor", epsilon_floor, "final epsilon")->capture_default_str();
        cli::once(app.add_flag("--plain-dqn", plain_dqn, "max target instead of Double DQN"));
        app.add_option("--conv-filters", conv_filters,
                       "filters of a convolutional front over the observation's planes (0: "
                       "none, the MLP sees the observation)")
            ->capture_default_str();
        app.add_option("--conv-kernel", conv_kernel,
                       "kernel side of the convolutional front (odd, at most the window)")
            ->capture_default_str();
        add_loop_penalty(app, loop_penalty);
        cli::once(app.add_flag("--progress", progress, "progress on stderr when it is a terminal"));
        cli::add_memory_budget(app, budget);
    }
    /// Checks the settings; `both_schedules`: the experiment trains with and without curriculum,
    /// so the budget counts the curriculum's stages either way.
    void check(bool both_schedules = false) {
        maps.gamma = gamma;
        maps.check();
        if (train_maps < 1) { throw usage_error{"--train-maps: must be at least 1"}; }
        if (validation_maps < 1 || validation_episodes < 1) {
            throw usage_error{"--validation-maps/--validation-episodes: must be at least 1"};
        }
        if (!(minutes > 0.0) || !std::isfinite(minutes)) {
            throw usage_error{"--minutes: must be positive"};
        }
        if (!(cpu_minutes >= 0.0) || !std::isfinite(cpu_minutes)) {
            throw usage_error{"--cpu-minutes: must be >= 0"};
        }
        const auto layout = pf::observation_encoder::layout_named(observation);
        if (!layout) {
            throw usage_error{"--observation: expected standard, visits or lookahead, got '" +
                              cli::clip(observation) + "'" +
                              (observation == "planned" ? " (the planned layout is now named "
                                                          "lookahead)"
                                                        : "")};
        }
        maps.layout = *layout;
        if (maps.layout == pf::observation_layout::lookahead && maps.window < 3) {
            throw usage_error{"--observation lookahead: needs a window of at least 3"};
        }
        if (steps < 1) { throw usage_error{"--steps: must be at least 1"}; }
        if (eval_period < 1) { throw usage_error{"--eval-period: must be at least 1"}; }
        if (!(threshold >= 0.0 && threshold <= 1.0)) {
            throw usage_error{"--threshold: must be in [0, 1]"};
        }
        (void)parse_hidden(hidden);
        if (!(learning_rate > 0.0 && learning_rate < 1.0)) {
            throw usage_error{"--lr: must be in (0, 1)"};
        }
        if (!(gamma >= 0.0 && gamma <= 1.0)) { throw usage_error{"--gamma: must be in [0, 1]"}; }
        if (batch < 1 || batch > 65536) { throw usage_error{"--batch: must be in [1, 65536]"}; }
        if (replay < batch) { throw usage_error{"--replay: must be at least the batch size"}; }
        if (train_period < 1 || target_period < 1) {
            throw usage_error{"--train-period/--target-period: must be at least 1"};
        }
        if (!(tau >= 0.0 && tau <= 1.0)) { throw usage_error{"--tau: must be in [0, 1]"}; }
        if (conv_filters != 0 &&
            !pf::conv_front::valid(maps.encoder(), conv_kernel, conv_filters)) {
            throw usage_error{fmt::format(
                "--conv-filters {} --conv-kernel {}: expected filters in [1, {}] and an odd "
                "kernel in [1, {}] no wider than --window {}",
                conv_filters, conv_kernel, pf::max_conv_filters, pf::max_conv_kernel, maps.window)};
        }
        if (!(epsilon_floor >= 0.0 && epsilon_floor <= 1.0)) {
            throw usage_error{"--epsilon-floor: must be in [0, 1]"};
        }
        if (epsilon_steps == 0) { epsilon_steps = std::max<std::uint64_t>(1, steps / 3); }
        check_loop_penalty(loop_penalty);
        check_budget(curriculum || both_schedules);
    }
    /// What the settings will allocate, checked against --max-memory before anything is built:
    /// the replay buffer at full capacity (it is allocated once, so that a training step never
    /// allocates), the networks with Adam's state and the pass buffers, and the map sets.
    void check_budget(bool with_curriculum) const {
        const pf::observation_encoder encoder = maps.encoder();
        const pf::dqn_cost cost = pf::estimate_dqn_cost(
            encoder, parse_hidden(hidden), learner_config(), conv_kernel, conv_filters);
        budget.check(
            fmt::format("--replay {} (at --window {}, {} a transition)", replay, maps.window,
                        pf::bytes_text(
                            pf::replay_buffer::bytes_for(1, static_cast<double>(encoder.width())))),
            cost.replay);
        budget.check(fmt::format("--hidden {} at --window {} (with --batch {})",
                                 cli::clip(hidden, 40), maps.window, batch),
                     cost.networks + cost.optimiser + cost.workspace);
        const double stages = with_curriculum ? 3.0 : 1.0;
        const double map_sets =
            map_set_bytes(maps.size, stages * (static_cast<double>(train_maps) +
                                               static_cast<double>(validation_maps)) +
                                         static_cast<double>(unseen_maps));
        budget.check(
            fmt::format(
                "the maps of --size {} (--train-maps {}, --validation-maps {}, --unseen-maps {})",
                maps.size, train_maps, validation_maps, unseen_maps),
            map_sets);
        budget.check("training (the replay, the networks and the maps together)",
                     cost.total() + map_sets);
    }
    /// The Q-network's settings (the online network from derive_seed(--seed, 0)).
    [[nodiscard]] pf::q_network_config network_config() const {
        pf::q_network_config config;
        config.hidden = parse_hidden(hidden);
        config.optimiser.learning_rate = learning_rate;
        config.seed = pf::derive_seed(seed, 0);
        config.conv_filters = conv_filters;
        config.conv_kernel = conv_kernel;
        return config;
    }
    /// The learner's settings (minibatches from derive_seed(--seed, 2)).
    [[nodiscard]] pf::double_dqn_config learner_config() const {
        pf::double_dqn_config config;
        config.gamma = gamma;
        config.batch_size = batch;
        config.replay_capacity = replay;
        config.learning_starts = learning_starts;
        config.train_period = train_period;
        config.target_period = target_period;
        config.tau = tau;
        config.double_q = !plain_dqn;
        config.seed = pf::derive_seed(seed, 2);
        return config;
    }
    /// Exploration: linear from 1 to --epsilon-floor over --epsilon-steps.
    [[nodiscard]] pf::schedule epsilon() const {
        return pf::linear_schedule{1.0, epsilon_floor, epsilon_steps};
    }
};

// ---------------------------------------------------------------------------------------------
// Training.

/// One stage's maps and validation episodes.
inline pf::curriculum_stage make_stage(const std::string &name, std::int32_t size, double lo,
                                       double hi, std::size_t train_maps,
                                       std::size_t validation_maps, std::size_t validation_episodes,
                                       std::int32_t min_distance, std::uint64_t map_seed) {
    pf::curriculum_stage stage{name, size, lo, hi, {}, {}, {}};
    stage.train_maps = make_map_set(size, lo, hi, train_maps, map_seed);
    stage.validation_maps =
        make_map_set(size, lo, hi, validation_maps, pf::derive_seed(map_seed, 0x5A11D));
    stage.validation = pf::draw_tasks(stage.validation_maps, validation_episodes, min_distance,
                                      pf::derive_seed(map_seed, 0x7A5C));
    return stage;
}

/// The stages: without curriculum the target stage alone; with it sizes N/2 and 3N/4 at a third
/// and two thirds of the densities, then the target.
inline std::vector<pf::curriculum_stage> make_stages(const train_options &o, bool curriculum) {
    const density_range d = parse_density(o.maps.density);
    const std::int32_t n = o.maps.size;
    std::vector<pf::curriculum_stage> stages;
    if (curriculum) {
        const std::int32_t s1 = std::max(5, n / 2), s2 = std::max(5, (3 * n) / 4);
        stages.push_back(make_stage("1", s1, d.lo / 3, d.hi / 3, o.train_maps, o.validation_maps,
                                    o.validation_episodes,
                                    std::max(1, std::min(o.maps.min_distance, s1 / 2)),
                                    pf::derive_seed(o.maps.map_seed, 101)));
        stages.push_back(make_stage("2", s2, 2 * d.lo / 3, 2 * d.hi / 3, o.train_maps,
                                    o.validation_maps, o.validation_episodes,
                                    std::max(1, std::min(o.maps.min_distance, s2 / 2)),
                                    pf::derive_seed(o.maps.map_seed, 102)));
    }
    stages.push_back(make_stage(curriculum ? "3" : "target", n, d.lo, d.hi, o.train_maps,
                                o.validation_maps, o.validation_episodes, o.maps.min_distance,
                                o.maps.map_seed));
    return stages;
}

struct curve_row {
    pf::curriculum_evaluation evaluation;
    double seconds{0.0};
};

/// Target-stage validation maps equal to a map of another set (each pair counted once).
struct validation_overlap {
    std::size_t training{0};                                     ///< Any stage's training maps.
    std::vector<std::pair<std::uint64_t, std::size_t>> unseen{}; ///< (map seed, count).
};

inline std::size_t count_equal(const std::vector<pf::grid> &a, const std::vector<pf::grid> &b) {
    std::size_t n = 0;
    for (const auto &x : a) {
        for (const auto &y : b) {
            n += x == y ? 1 : 0;
        }
    }
    return n;
}

inline validation_overlap count_overlaps(const train_options &o,
                                         const std::vector<pf::curriculum_stage> &stages) {
    validation_overlap overlap;
    const auto &validation = stages.back().validation_maps;
    for (const auto &stage : stages) {
        overlap.training += count_equal(validation, stage.train_maps);
    }
    const density_range d = parse_density(o.maps.density);
    for (const std::uint64_t seed : o.unseen_map_seeds) {
        overlap.unseen.emplace_back(
            seed,
            count_equal(validation, make_map_set(o.maps.size, d.lo, d.hi, o.unseen_maps, seed)));
    }
    return overlap;
}

/// The policies of a trained network: greedy with loop breaking, and epsilon-greedy over it.
using network_policy = pf::loop_breaking_q_policy<pf::q_network>;
using behaviour_policy = pf::epsilon_greedy_q_policy<network_policy>;

struct training_run {
    std::unique_ptr<pf::q_network> network;
    std::unique_ptr<pf::double_dqn> learner;
    validation_overlap overlap;
    pf::curriculum_result result;
    std::vector<curve_row> curve;
    std::vector<pf::curriculum_stage> stages;
    double seconds{0.0};
    double cpu_seconds{0.0};
    bool out_of_time{false};
};

/// Creates the output directory `dir`; a failure is a failure at run time (exit 1), as an
/// output that cannot be written.
inline void make_directory(const std::string &dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        throw std::runtime_error{"--out: cannot create the directory " + pf::quote_token(dir) +
                                 (ec ? ": " + ec.message() : "")};
    }
}

/// Trains a q_network with its double_dqn learner: the behaviour policy is epsilon-greedy
/// (exploration from derive_seed(--seed, 1)) over loop breaking (--loop-penalty) over the
/// network, validated with the loop-breaking greedy policy, through the curriculum's stages
/// (episodes from derive_seed(--seed, 7)) until a budget is reached.
inline training_run train(const train_options &o, bool curriculum) {
    training_run run;
    run.stages = make_stages(o, curriculum);
    const pf::observation_encoder encoder = o.maps.encoder();
    run.network = std::make_unique<pf::q_network>(encoder, o.network_config());
    run.learner = std::make_unique<pf::double_dqn>(*run.network, o.learner_config());
    const network_policy greedy{*run.network, static_cast<float>(o.loop_penalty)};
    behaviour_policy behaviour{greedy, o.epsilon(), pf::derive_seed(o.seed, 1)};
    pf::curriculum_config config;
    config.total_steps = o.steps;
    config.evaluation_period = o.eval_period;
    config.promotion_threshold = o.threshold;
    config.environment = o.maps.environment();
    config.seed = pf::derive_seed(o.seed, 7);
    run.overlap = count_overlaps(o, run.stages);
    const bool show = o.progress && isatty(STDERR_FILENO) != 0;
    const auto start = steady::now();
    const std::clock_t cpu_start = std::clock();
    const double budget = o.minutes * 60.0;
    const double cpu_budget = o.cpu_minutes * 60.0;
    run.result = pf::train_curriculum(
        behaviour, greedy, *run.learner, encoder, run.stages, config,
        [&](const pf::curriculum_evaluation &e) {
            const double t = seconds_since(start);
            run.curve.push_back(curve_row{e, t});
            if (o.save_checkpoints && e.stage + 1 == run.stages.size()) {
                const std::filesystem::path dir = std::filesystem::path{o.out} / "checkpoints";
                make_directory(dir.string());
                run.network->save(dir / ("step_" + std::to_string(e.step) + ".txt"));
            }
            if (show) {
                std::fprintf(
                    stderr,
                    "\r%s step %llu/%llu  stage %zu  validation %.3f  training %.3f  %.0f s   ",
                    curriculum ? "curriculum" : "train", static_cast<unsigned long long>(e.step),
                    static_cast<unsigned long long>(o.steps), e.stage + 1, e.success,
                    e.training_success, t);
                std::fflush(stderr);
            }
            // Stop when the next chunk would not fit in the budget (the chunks take similar time).
            const double per_chunk = t / static_cast<double>(run.curve.size());
            const double cpu = cpu_seconds_since(cpu_start);
            const double cpu_per_chunk = cpu / static_cast<double>(run.curve.size());
            if (t + per_chunk > budget || (cpu_budget > 0.0 && cpu + cpu_per_chunk > cpu_budget)) {
                run.out_of_time = e.step < o.steps;
                return false;
            }
            return true;
        });
    if (show) { std::fprintf(stderr, "\n"); }
    run.seconds = seconds_since(start);
    run.cpu_seconds = cpu_seconds_since(cpu_start);
    return run;
}

inline std::string curve_csv(const training_run &run) {
    std::string text = "step,stage,validation_success,training_success,promoted,seconds,"
                       "validation_mean_excess\n";
    for (const auto &row : run.curve) {
        text += fmt::format("{},{},{:.4f},{:.4f},{},{:.2f},{:.5f}\n", row.evaluation.step,
                            row.evaluation.stage + 1, row.evaluation.success,
                            row.evaluation.training_success, row.evaluation.promoted ? 1 : 0,
                            row.seconds, row.evaluation.mean_excess);
    }
    return text;
}

inline json training_json(const train_options &o, const training_run &run, bool curriculum) {
    json j;
    j["curriculum"] = curriculum;
    j["environment_steps"] = run.learner->transitions();
    j["gradient_updates"] = run.learner->updates();
    j["episodes"] = run.result.episodes.size();
    j["train_seconds"] = run.seconds;
    j["train_cpu_seconds"] = run.cpu_seconds;
    j["stopped_by_time"] = run.out_of_time;
    j["final_stage"] = run.result.final_stage + 1;
    j["promotions"] = run.result.promotions;
    j["final_validation_success"] = run.curve.empty() ? 0.0 : run.curve.back().evaluation.success;
    j["encoder"] = run.network->encoder().tag();
    j["network"] = run.network->tag().text();
    json overlap;
    overlap["training"] = run.overlap.training;
    for (const auto &[seed, n] : run.overlap.unseen) {
        overlap["map_seed_" + std::to_string(seed)] = n;
    }
    j["validation_maps_also_in"] = overlap;
    j["memory_bytes"] = {
        {"weights", run.network->parameter_bytes()},
        {"optimiser", run.network->optimiser_bytes()},
        {"replay", run.learner->replay().bytes()},
        {"workspace", run.network->workspace_bytes() + run.learner->workspace_bytes()}};
    j["settings"] = {{"size", o.maps.size},
                     {"density", o.maps.density},
                     {"train_maps", o.train_maps},
                     {"validation_maps", o.validation_maps},
                     {"validation_episodes", o.validation_episodes},
                     {"target_validation_maps", o.validation_maps},
                     {"eval_period", o.eval_period},
                     {"map_seed", o.maps.map_seed},
                     {"seed", o.seed},
                     {"steps", o.steps},
                     {"minutes", o.minutes},
                     {"cpu_minutes", o.cpu_minutes},
                     {"window", o.maps.window},
                     {"observation", o.observation},
                     {"hidden", o.hidden},
                     {"lr", o.learning_rate},
                     {"gamma", o.gamma},
                     {"batch", o.batch},
                     {"replay", o.replay},
                     {"target_period", o.target_period},
                     {"tau", o.tau},
                     {"epsilon_steps", o.epsilon_steps},
                     {"epsilon_floor", o.epsilon_floor},
                     {"loop_penalty", o.loop_penalty},
                     {"double_dqn", !o.plain_dqn},
                     {"conv_filters", o.conv_filters},
                     {"conv_kernel", o.conv_kernel},
                     {"min_distance", o.maps.min_distance},
                     {"max_steps", o.maps.max_steps},
                     {"goal_reward", o.maps.goal_reward},
                     {"step_reward", o.maps.step_reward},
                     {"bump_reward", o.maps.step_reward + o.maps.bump_extra},
                     {"shaping", o.maps.shaping}};
    return j;
}

// ---------------------------------------------------------------------------------------------
// Evaluation.

struct eval_row {
    std::size_t map{0};
    pf::point start{}, goal{};
    bool astar_found{false};
    std::int32_t optimal{0};
    bool success{false};
    std::uint32_t steps{0};

    /// (steps - optimal) / optimal: the excess over A* of a successful episode.
    [[nodiscard]] double excess() const noexcept {
        return (static_cast<double>(steps) - optimal) / optimal;
    }
};

/// Rollouts of `policy` (observations by `encoder`) on `tasks` and A* on each.
template<typename Policy>
inline std::vector<eval_row> evaluate(const Policy &policy, const pf::observation_encoder &encoder,
                                      const std::vector<pf::grid> &maps,
                                      const std::vector<pf::episode_task> &tasks,
                                      const pf::multi_map_config &env_config) {
    pf::multi_map_environment env{maps, env_config};
    const auto rollouts = pf::evaluate_policy(policy, encoder, env, tasks);
    std::vector<eval_row> rows;
    pf::search_options options;
    options.moves.connectivity = pf::connectivity::four;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        pf::astar searcher{maps[tasks[i].map], options};
        const pf::search_result &found = searcher.find_path(tasks[i].start, tasks[i].goal);
        eval_row row{tasks[i].map,
                     tasks[i].start,
                     tasks[i].goal,
                     found.found(),
                     found.found() ? static_cast<std::int32_t>(found.path.size()) - 1 : 0,
                     rollouts[i].success,
                     rollouts[i].steps};
        if (row.astar_found && row.optimal != tasks[i].optimal_steps) {
            throw std::logic_error{"A* and BFS disagree on an optimum"};
        }
        rows.push_back(row);
    }
    return rows;
}

/// Mean and 95 % t half-width.
struct interval {
    double mean{0.0};
    double half{0.0};
    std::size_t n{0};
};

inline interval t_interval(const std::vector<double> &x) {
    interval r;
    r.n = x.size();
    if (x.empty()) { return r; }
    double sum = 0;
    for (double v : x) {
        sum += v;
    }
    r.mean = sum / static_cast<double>(x.size());
    if (x.size() < 2) { return r; }
    double ss = 0;
    for (double v : x) {
        ss += (v - r.mean) * (v - r.mean);
    }
    const double sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
    const boost::math::students_t dist{static_cast<double>(x.size() - 1)};
    r.half = boost::math::quantile(boost::math::complement(dist, 0.025)) * sd /
             std::sqrt(static_cast<double>(x.size()));
    return r;
}

/// A proportion's 95 % interval, within [0, 1].
struct proportion_interval {
    double low{0.0};
    double high{0.0};
};

/// The name of the success intervals' method, for the outputs.
constexpr const char *success_interval_method =
    "Wilson score interval, its sample size cut by the design effect of episodes clustered on maps";

/// 95 % Wilson score interval of the success rate sum(ok) / sum(n) of episodes grouped by map
/// (ok[m] successes of n[m] episodes on map m), with the effective sample size n / deff, where
/// the design effect deff = max(1, var_cluster / var_binomial) compares the ratio estimator's
/// variance over maps, m / (m - 1) sum (ok_m - p n_m)^2 / n^2, with the binomial p (1 - p) / n
/// (Kish; Korn and Graubard 1998). Within [0, 1] by construction, also at p = 0 or 1.
inline proportion_interval clustered_wilson(const std::vector<double> &ok,
                                            const std::vector<double> &n) {
    double total = 0, successes = 0, maps = 0;
    for (std::size_t m = 0; m < n.size(); ++m) {
        total += n[m];
        successes += ok[m];
        maps += n[m] > 0 ? 1 : 0;
    }
    if (total <= 0) { return {0.0, 1.0}; }
    const double p = successes / total;
    double effective = total;
    const double binomial = p * (1 - p) / total;
    if (maps >= 2 && binomial > 0) {
        double ss = 0;
        for (std::size_t m = 0; m < n.size(); ++m) {
            ss += (ok[m] - p * n[m]) * (ok[m] - p * n[m]);
        }
        const double cluster = maps / (maps - 1) * ss / (total * total);
        effective = total / std::max(1.0, cluster / binomial);
    }
    const double z = boost::math::quantile(boost::math::complement(boost::math::normal{}, 0.025));
    const double z2n = z * z / effective;
    const double centre = (p + z2n / 2) / (1 + z2n);
    const double half = z / (1 + z2n) * std::sqrt(p * (1 - p) / effective + z2n / (4 * effective));
    // At 0 or at every success the bound is exactly 0 or 1 (the formula leaves a rounding error:
    // "2.8e-17" was printed).
    const double low = successes <= 0 ? 0.0 : std::max(0.0, centre - half);
    const double high = successes >= total ? 1.0 : std::min(1.0, centre + half);
    return {low, high};
}

struct eval_summary {
    std::size_t episodes{0};
    std::size_t successes{0};
    double success_rate{0.0};
    double astar_success_rate{0.0};
    double mean_excess{0.0};       // mean (steps - optimal) / optimal over successful episodes
    double mean_excess_steps{0.0}; // mean steps - optimal over successful episodes
    double mean_steps{0.0};
    std::size_t maps{0};
    proportion_interval success_ci{};
    proportion_interval astar_success_ci{};
    interval excess_over_maps{};
};

inline eval_summary summarise(const std::vector<eval_row> &rows, std::size_t map_count) {
    eval_summary s;
    s.episodes = rows.size();
    std::size_t ok = 0, found = 0;
    double excess = 0, excess_steps = 0, steps = 0;
    std::vector<double> map_ok(map_count, 0), map_n(map_count, 0), map_excess(map_count, 0),
        map_found(map_count, 0);
    for (const auto &r : rows) {
        found += r.astar_found ? 1 : 0;
        map_n[r.map] += 1;
        map_found[r.map] += r.astar_found ? 1 : 0;
        if (r.success) {
            ++ok;
            const double e = static_cast<double>(r.steps) - r.optimal;
            excess_steps += e;
            excess += r.excess();
            steps += r.steps;
            map_ok[r.map] += 1;
            map_excess[r.map] += r.excess();
        }
    }
    const double n = std::max<double>(1, static_cast<double>(rows.size()));
    s.successes = ok;
    s.success_rate = static_cast<double>(ok) / n;
    s.astar_success_rate = static_cast<double>(found) / n;
    if (ok != 0) {
        s.mean_excess = excess / static_cast<double>(ok);
        s.mean_excess_steps = excess_steps / static_cast<double>(ok);
        s.mean_steps = steps / static_cast<double>(ok);
    }
    std::vector<double> excess_per_map;
    for (std::size_t m = 0; m < map_count; ++m) {
        if (map_n[m] == 0) { continue; }
        ++s.maps;
        if (map_ok[m] > 0) { excess_per_map.push_back(map_excess[m] / map_ok[m]); }
    }
    s.success_ci = clustered_wilson(map_ok, map_n);
    s.astar_success_ci = clustered_wilson(map_found, map_n);
    s.excess_over_maps = t_interval(excess_per_map);
    return s;
}

/// "0.850 [0.790, 0.897]"-style text of an interval's ends.
inline std::string ends_text(double low, double high, double scale = 1.0, int digits = 3) {
    return fmt::format("[{:.{}f}, {:.{}f}]", scale * low, digits, scale * high, digits);
}

inline json summary_json(const eval_summary &s, double wall_ms) {
    const bool any = s.successes > 0; // excess figures are over successful episodes: none, null
    json j;
    j["success_rate"] = s.success_rate;
    j["mean_excess"] = any ? json(s.mean_excess) : json(nullptr);
    j["episodes"] = s.episodes;
    j["astar_success_rate"] = s.astar_success_rate;
    j["mean_excess_steps"] = any ? json(s.mean_excess_steps) : json(nullptr);
    j["mean_steps"] = any ? json(s.mean_steps) : json(nullptr);
    j["success_ci95_over_maps"] = {s.success_ci.low, s.success_ci.high};
    j["success_ci95_method"] = "wilson-clustered";
    j["excess_ci95_over_maps"] = any ? json{s.excess_over_maps.mean - s.excess_over_maps.half,
                                            s.excess_over_maps.mean + s.excess_over_maps.half}
                                     : json(nullptr);
    j["maps"] = s.maps;
    j["wall_ms"] = wall_ms;
    return j;
}

inline std::string rows_csv(const std::vector<eval_row> &rows) {
    std::string text =
        "map,start_x,start_y,goal_x,goal_y,astar_found,optimal_steps,dqn_success,dqn_steps\n";
    for (const auto &r : rows) {
        text += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.map, r.start.x, r.start.y, r.goal.x,
                            r.goal.y, r.astar_found ? 1 : 0, r.optimal, r.success ? 1 : 0, r.steps);
    }
    return text;
}

/// The Q-network of a weights file: its encoder from the file's header (format 3), hidden
/// sizes from its sizes line. Exits 2 (usage_error) naming the file when it is unreadable,
/// names no encoder (formats 1 and 2), or its network does not fit its encoder.
inline std::unique_ptr<pf::q_network> load_network(const std::string &path,
                                                   const cli::memory_budget &budget) {
    // The read network, the Q-network's online and target networks (each with its gradients)
    // and Adam's two moments: four networks' worth, checked before anything is allocated.
    const pf::mlp_read_limits limits{budget.bytes, 4, " (raise it with --max-memory)"};
    auto loaded = pf::try_load_q_network(path, std::nullopt, limits);
    if (!loaded) { throw usage_error{loaded.error().to_string()}; }
    return loaded.value().make();
}

/// Writes `text` to `path` atomically; a failure (a full disk, an unwritable directory) throws
/// std::runtime_error naming the file, which cli::run turns into exit 1 (a failure at run time).
inline void write_text(const std::filesystem::path &path, const std::string &text) {
    pf::write_file_atomically(path, text);
}

} // namespace pathfinder::dqn_app

#endif
