// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_SETTINGS_HPP
#define PATHFINDER_STUDY_SETTINGS_HPP

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fwd.hpp"
#include "pathfinder/core/point.hpp"
#include "pathfinder/rl/environment.hpp"
#include "pathfinder/rl/trainer.hpp"
#include "pathfinder/schedule/schedules.hpp"

namespace pathfinder::study {

/// The tabular learners a study can train.
enum class algorithm : std::uint8_t {
    q_learning,     ///< Watkins' Q-learning (the paper's).
    sarsa,          ///< SARSA.
    expected_sarsa, ///< Expected SARSA.
    double_q,       ///< Double Q-learning.
};

/// The name used in study files and in runs.csv: q-learning, sarsa, expected-sarsa, double-q.
[[nodiscard]] constexpr std::string_view to_string(algorithm a) noexcept {
    switch (a) {
    case algorithm::sarsa:
        return "sarsa";
    case algorithm::expected_sarsa:
        return "expected-sarsa";
    case algorithm::double_q:
        return "double-q";
    default:
        return "q-learning";
    }
}

/// The algorithm of a name, or nothing for an unknown name.
[[nodiscard]] constexpr std::optional<algorithm>
algorithm_from_string(std::string_view name) noexcept {
    for (const algorithm a : {algorithm::q_learning, algorithm::sarsa, algorithm::expected_sarsa,
                              algorithm::double_q}) {
        if (to_string(a) == name) { return a; }
    }
    return std::nullopt;
}

/// How epsilon decays over training, from epsilon0 at episode 0.
enum class epsilon_decay : std::uint8_t {
    exponential, ///< epsilon0 * exp(-kappa t), kappa = ln 2 / (episodes / 2): halves at
                 ///< mid-training (the paper's).
    linear,      ///< From epsilon0 to 0 over the episodes.
    constant,    ///< epsilon0 throughout.
};

/// The name used in study files: exponential, linear, constant.
[[nodiscard]] constexpr std::string_view to_string(epsilon_decay d) noexcept {
    switch (d) {
    case epsilon_decay::linear:
        return "linear";
    case epsilon_decay::constant:
        return "constant";
    default:
        return "exponential";
    }
}

/// The epsilon schedule of a run of `episodes` episodes.
[[nodiscard]] constexpr schedule epsilon_schedule(epsilon_decay decay, double epsilon0,
                                                  std::uint64_t episodes) noexcept {
    switch (decay) {
    case epsilon_decay::linear:
        return linear_schedule{epsilon0, 0.0, episodes};
    case epsilon_decay::constant:
        return constant_schedule{epsilon0};
    default:
        return exponential_schedule::halving_at_midpoint(epsilon0, episodes);
    }
}

/// A named reward model, one value of the study's rewards axis.
struct reward_model {
    std::string name;      ///< The preset's name (success, cost, cost_goal100) or "custom".
    reward_config rewards; ///< Its rewards.

    /// Models are the same when their names are (a study lists a preset once).
    [[nodiscard]] friend bool operator==(const reward_model &a, const reward_model &b) noexcept {
        return a.name == b.name;
    }
};

/// The model of a preset: its name and rewards_of(preset).
[[nodiscard]] inline reward_model model_of(reward_preset preset) {
    return reward_model{reward_preset_name(preset), rewards_of(preset)};
}

/// Everything that defines a study. The defaults are the study of issue #10: the map sets
/// (default_maps: five random and five detour maps per size 10x10, 15x15, 20x20, plus the three
/// paper-like maps), Q-learning, the reward presets `success` and `cost` as an axis, Q-table
/// initialised to 0, alpha 0.1, gamma 0.99, epsilon0 0.3, budgets {500, 1000, 2000, 5000}
/// episodes, 5 seeds per map from root seed 42, at most 1000 steps an episode, exponential
/// epsilon decay, greedy early stopping (a greedy check every 50 episodes, stop after 5 equal
/// successful checks). The paper's grid (alpha {0.05, 0.1} x gamma {0.9, 0.99} x epsilon0
/// {0.3, 0.2}, 20 seeds) is the shipped study file data/studies/paper.toml; the default is
/// sized to run in a minute on two cores.
struct study_settings {
    /// A name for the reports.
    std::string name{"GameAI-Pathfinder reproduction"};
    /// Map files (ASCII or MovingAI); a map's name in the outputs is its file name without the
    /// extension. Empty: default_maps().
    std::vector<std::string> maps{};
    /// Overrides every map's start (needed for MovingAI maps, which have none).
    std::optional<point> start{};
    /// Overrides every map's goal.
    std::optional<point> goal{};
    /// The learners, in the order runs are enumerated.
    std::vector<algorithm> algorithms{algorithm::q_learning};
    /// Step sizes, each in (0, 1].
    std::vector<double> alphas{0.1};
    /// Discounts, each in [0, 1].
    std::vector<double> gammas{0.99};
    /// Initial exploration rates, each in [0, 1].
    std::vector<double> epsilons{0.3};
    /// Training budgets in episodes, each at least 1.
    std::vector<std::uint64_t> episodes{500, 1000, 2000, 5000};
    /// Independent seeds per configuration, at least 1.
    std::uint64_t seeds{5};
    /// Root seed: seed index i runs with derive_seed(root_seed, i).
    std::uint64_t root_seed{42};
    /// Step cap of every episode (training and greedy evaluation), at least 1.
    std::uint32_t max_steps{1000};
    /// The rewards axis, in the order runs are enumerated: the presets `success` (goal +1, step
    /// 0) and `cost` (every move -1, bumps included, goal 0) by default. A study file's explicit
    /// reward keys replace it by one model named "custom" made of `rewards`.
    std::vector<reward_model> reward_models{model_of(reward_preset::success),
                                            model_of(reward_preset::cost)};
    /// The custom rewards (a bump costs step + bump_extra), used when reward_models is {custom}.
    reward_config rewards{};
    /// Slip probability in [0, 1).
    double slip{0.0};
    /// Initial values of every Q entry, an axis (0: optimistic under the cost model).
    std::vector<double> q_inits{0.0};
    /// Epsilon decay.
    epsilon_decay decay{epsilon_decay::exponential};
    /// Early stopping on a reward plateau (off by default; see early_stopping for what it
    /// measures under each preset): stop when the mean return of the last W episodes is within
    /// the tolerance of that of the W before them.
    early_stopping early_stop{0, 0.01, 0};
    /// Early stopping on the greedy policy: a greedy check every K = 50 episodes, stop when P = 5
    /// consecutive checks reached the goal with the same steps. The checks are also the
    /// convergence curves and the episodes to first greedy success and to optimal.
    greedy_stopping greedy_stop{50, 5};
    /// Points per learning curve: the episodes of a run are grouped into this many blocks.
    std::uint32_t curve_points{50};
    /// Level at which Shapiro-Wilk rejects normality in the paired comparisons.
    double stats_alpha{0.05};
    /// Train every main run of the largest budget once more to its end, without a stopping rule
    /// (the plan's sensitivity runs), to measure what the stop rule gives up (early_stopping.csv).
    /// Off for a budget too large to train in full.
    bool budget_sensitivity{true};
};

/// The maps the default study uses, under `data_root` (the repository root), as absolute paths:
/// data/maps/{random,detour}_{10x10,15x15,20x20}_{00..04}.txt (pathfinder_make_maps), then the
/// three paper-like maps data/maps/study_{10x10,15x15,20x20}.txt.
[[nodiscard]] inline std::vector<std::string> default_maps(const std::string &data_root = ".") {
    std::vector<std::string> maps;
    const std::filesystem::path root = std::filesystem::absolute(data_root);
    for (const char *family : {"random", "detour"}) {
        for (const char *size : {"10x10", "15x15", "20x20"}) {
            for (int i = 0; i < 5; ++i) {
                const std::string name =
                    std::string{family} + "_" + size + "_0" + std::to_string(i) + ".txt";
                maps.push_back((root / "data" / "maps" / name).lexically_normal().generic_string());
            }
        }
    }
    for (const char *name : {"study_10x10.txt", "study_15x15.txt", "study_20x20.txt"}) {
        maps.push_back((root / "data" / "maps" / name).lexically_normal().generic_string());
    }
    return maps;
}

/// The family of a study map by its name: "random" or "detour" (the map-set files), "paper"
/// (the three paper-like maps, study_WxH), else "other" (a user's map).
[[nodiscard]] inline std::string map_family_of(const std::string &name) {
    if (name.rfind("random_", 0) == 0) { return "random"; }
    if (name.rfind("detour_", 0) == 0) { return "detour"; }
    if (name.rfind("study_", 0) == 0) { return "paper"; }
    return "other";
}

/// Replaces the grid axes of `settings` by the small grid of a smoke run (--quick): alpha
/// {0.1}, gamma {0.9, 0.99}, epsilon0 {0.3}, episodes {100, 300}, 5 seeds; maps, algorithms,
/// rewards and everything else are kept.
inline void make_quick(study_settings &settings) {
    settings.alphas = {0.1};
    settings.gammas = {0.9, 0.99};
    settings.epsilons = {0.3};
    settings.episodes = {100, 300};
    settings.seeds = 5;
}

} // namespace pathfinder::study

#endif
