// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_RL_CURRICULUM_HPP
#define PATHFINDER_RL_CURRICULUM_HPP

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "../config/config.hpp"
#include "../core/random.hpp"
#include "../grid/grid.hpp"
#include "dqn.hpp"
#include "fwd.hpp"
#include "multi_map_environment.hpp"

namespace pathfinder {

/// One stage of a curriculum: the maps it trains on and the validation episodes that decide
/// promotion. `size` and the density range describe how the maps were made (for reports); the
/// maps themselves come from the caller, so any map generator can be used.
struct curriculum_stage {
    std::string name{};             ///< Label in reports.
    std::int32_t size{0};           ///< Map side (reporting only).
    double density_low{0.0};        ///< Lowest wall density (reporting only).
    double density_high{0.0};       ///< Highest wall density (reporting only).
    std::vector<grid> train_maps{}; ///< Maps training episodes are drawn from.
    std::vector<grid>
        validation_maps{}; ///< Maps of the validation episodes (disjoint from train_maps).
    std::vector<episode_task>
        validation{}; ///< Fixed greedy validation episodes on validation_maps.
};

/// Which weights train_curriculum hands back besides the agent's last ones.
enum class checkpoint_selection : std::uint8_t {
    last, ///< None: the trained agent is the agent as training ends.
    best  ///< Also the best validated checkpoint of the last stage, by checkpoint_rule.
};

/// The model-selection rule over the validations of the last stage (checkpoint_selection::best):
/// a checkpoint *qualifies* when its validation success is >= min_success; the best is the
/// qualifying one of lowest validation mean excess over the optimum, and when none qualifies,
/// the one of highest validation success; ties go to the later checkpoint.
struct checkpoint_rule {
    double min_success{0.95}; ///< Success a checkpoint needs to be ranked on excess, in (0, 1].
};

/// How train_curriculum runs.
struct curriculum_config {
    std::uint64_t total_steps{100000};      ///< Environment steps over all stages.
    std::uint64_t evaluation_period{10000}; ///< Steps between two validations.
    double promotion_threshold{0.9};        ///< Greedy validation success that promotes, in [0, 1].
    multi_map_config environment{}; ///< Rewards, step cap, window and min distance of every stage.
    std::uint64_t seed{0};          ///< Seed of the episode draws (the trainer's world generator).
    checkpoint_selection selection{checkpoint_selection::last}; ///< Keep the best checkpoint?
    checkpoint_rule rule{}; ///< The rule that ranks checkpoints (selection best).
};

/// One validation during training: the learning curve.
struct curriculum_evaluation {
    std::uint64_t step{0}; ///< Environment steps so far.
    std::size_t stage{0};  ///< Stage being trained.
    double success{0.0};   ///< Greedy success on the stage's validation episodes.
    /// Mean excess over the BFS optimum of the successful validation episodes (mean_excess).
    double mean_excess{0.0};
    double training_success{
        0.0};             ///< Success of the training episodes since the previous validation.
    bool promoted{false}; ///< This validation promoted to the next stage.
};

/// What train_curriculum did.
struct curriculum_result {
    std::vector<curriculum_evaluation> curve{}; ///< Every validation, in order.
    std::vector<std::uint64_t> promotions{};    ///< Step of each promotion (stage i -> i + 1).
    std::size_t final_stage{0};                 ///< Stage trained last.
    std::vector<dqn_episode> episodes{};        ///< Every training episode.
    /// Selection best: the index in `curve` of the selected checkpoint, empty when training
    /// never validated on the last stage (then only the last weights exist).
    std::optional<std::size_t> selected{};
    /// Selection best: the agent's policy_network() at the selected checkpoint (empty network
    /// otherwise).
    mlp selected_network{};
};

/// True when `candidate`, validated after `incumbent` on the same stage, is at least as good
/// under `rule` (see checkpoint_rule), so it replaces the incumbent: ties go to the later one.
[[nodiscard]] inline bool at_least_as_good(const curriculum_evaluation &candidate,
                                           const curriculum_evaluation &incumbent,
                                           const checkpoint_rule &rule) noexcept {
    const bool candidate_ok = candidate.success >= rule.min_success;
    const bool incumbent_ok = incumbent.success >= rule.min_success;
    if (candidate_ok != incumbent_ok) { return candidate_ok; }
    if (candidate_ok) { return candidate.mean_excess <= incumbent.mean_excess; }
    return candidate.success >= incumbent.success;
}

/// Index of the best validation of `curve` on `stage` under `rule` (the one train_curriculum
/// keeps when `stage` is the last), empty when none was on `stage`.
[[nodiscard]] inline std::optional<std::size_t>
select_checkpoint(const std::vector<curriculum_evaluation> &curve, std::size_t stage,
                  const checkpoint_rule &rule) noexcept {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < curve.size(); ++i) {
        if (curve[i].stage != stage) { continue; }
        if (!best || at_least_as_good(curve[i], curve[*best], rule)) { best = i; }
    }
    return best;
}

/// Trains `agent` through the stages in order for config.total_steps environment steps: every
/// config.evaluation_period steps the agent is rolled out greedily on the current stage's
/// validation episodes, and a success rate >= promotion_threshold moves training to the next
/// stage (the last stage trains for the rest of the budget). A run without curriculum is the
/// same call with the last stage alone and the same total_steps. `progress`, when set, is
/// called after each validation; returning false stops training there (a wall-clock budget).
/// Each validation records greedy success and mean excess over the optimum. With
/// config.selection best, the policy_network() weights of the best validation on the last stage
/// under config.rule are copied into result.selected_network (allocated once, before training), so
/// the agent ends with the last weights and the result holds the selected ones; selection
/// changes nothing else (the same seed trains the same agent either way).
/// Precondition: at least one stage with training maps; config.rule.min_success in (0, 1].
inline curriculum_result
train_curriculum(dqn_agent &agent, const std::vector<curriculum_stage> &stages,
                 const curriculum_config &config,
                 const std::function<bool(const curriculum_evaluation &)> &progress = {}) {
    PATHFINDER_ASSERT(!stages.empty(), "a curriculum needs a stage");
    PATHFINDER_ASSERT(config.evaluation_period >= 1, "the evaluation period must be at least 1");
    PATHFINDER_ASSERT(config.rule.min_success > 0.0 && config.rule.min_success <= 1.0,
                      "checkpoint_rule::min_success must be in (0, 1]");
    std::vector<multi_map_environment> train_envs, validation_envs;
    for (const auto &stage : stages) {
        train_envs.emplace_back(stage.train_maps, config.environment);
        validation_envs.emplace_back(stage.validation_maps.empty() ? stage.train_maps
                                                                   : stage.validation_maps,
                                     config.environment);
    }
    curriculum_result result;
    const bool keep_best = config.selection == checkpoint_selection::best;
    if (keep_best) { result.selected_network = agent.policy_network(); } // the one allocation
    const std::size_t last_stage = stages.size() - 1;
    std::size_t stage = 0;
    dqn_trainer trainer{agent, train_envs[0], config.seed};
    std::uint64_t done = 0;
    std::size_t episodes_seen = 0;
    while (done < config.total_steps) {
        const std::uint64_t chunk = std::min(config.evaluation_period, config.total_steps - done);
        trainer.run(chunk);
        done += chunk;
        const auto &episodes = trainer.episodes();
        std::size_t ok = 0;
        for (std::size_t i = episodes_seen; i < episodes.size(); ++i) {
            ok += episodes[i].success ? 1 : 0;
        }
        const std::size_t fresh = episodes.size() - episodes_seen;
        episodes_seen = episodes.size();
        curriculum_evaluation evaluation;
        evaluation.step = done;
        evaluation.stage = stage;
        evaluation.training_success =
            fresh == 0 ? 0.0 : static_cast<double>(ok) / static_cast<double>(fresh);
        const std::vector<dqn_rollout> rollouts =
            evaluate_dqn(agent, validation_envs[stage], stages[stage].validation);
        evaluation.success = success_rate(rollouts);
        evaluation.mean_excess = mean_excess(rollouts);
        if (keep_best && stage == last_stage &&
            (!result.selected ||
             at_least_as_good(evaluation, result.curve[*result.selected], config.rule))) {
            result.selected = result.curve.size();
            result.selected_network.copy_parameters(agent.policy_network());
        }
        if (stage + 1 < stages.size() && evaluation.success >= config.promotion_threshold) {
            evaluation.promoted = true;
            ++stage;
            trainer.set_environment(train_envs[stage]);
            result.promotions.push_back(done);
        }
        result.curve.push_back(evaluation);
        if (progress && !progress(evaluation)) { break; }
    }
    result.final_stage = stage;
    result.episodes = trainer.episodes();
    return result;
}

} // namespace pathfinder

#endif
