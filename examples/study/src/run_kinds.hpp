// SPDX-License-Identifier: MIT
// The kinds of run in a study plan, and what a run of each protocol kind finds. Every run of
// every kind is one entry of the plan (runs.hpp, make_plan), executed by the same pool, journal,
// shards and merge; this header holds what the runner, the run files and the writers share.
#ifndef PATHFINDER_STUDY_RUN_KINDS_HPP
#define PATHFINDER_STUDY_RUN_KINDS_HPP

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "pathfinder/core/point.hpp"
#include "pathfinder/rl/trainer.hpp"

namespace pathfinder::study {

/// What a run of the plan does.
enum class run_kind : std::uint8_t {
    /// map x learner x rewards x q_init x alpha x gamma x epsilon0 x budget x seed, with the
    /// study's stopping rules: the runs of runs.csv.
    main,
    /// A run of the largest budget trained to its end (no stopping rule; greedy checks still
    /// recorded), paired with the main run of the same map, configuration and seed, which
    /// follows the same episodes up to its stop: what training on would have found
    /// (sensitivity_by_run.csv, early_stopping.csv).
    sensitivity,
    /// map x slip x policy: one policy executed under slip (robustness.hpp).
    robustness,
    /// map x change: a learner trained, the map changed, the learner fine-tuned (adaptation.hpp).
    adaptation,
};

/// The kind's name in messages and docs: main, sensitivity, robustness, adaptation.
[[nodiscard]] constexpr std::string_view to_string(run_kind k) noexcept {
    switch (k) {
    case run_kind::sensitivity:
        return "sensitivity";
    case run_kind::robustness:
        return "robustness";
    case run_kind::adaptation:
        return "adaptation";
    default:
        return "main";
    }
}

/// The kinds, in plan order.
inline constexpr run_kind run_kinds[] = {run_kind::main, run_kind::sensitivity,
                                         run_kind::robustness, run_kind::adaptation};

/// The slip probabilities the robustness protocol uses.
inline constexpr double robustness_slips[] = {0.0, 0.1, 0.2};

/// Executions per policy, map and slip (R).
inline constexpr std::uint32_t robustness_executions = 100;

/// The executed policies, in output order.
inline constexpr const char *robustness_policies[] = {"learned", "astar_open_loop",
                                                      "astar_replanning", "vi_optimum"};

/// R executions of one policy on one map under one slip: what a robustness run finds.
struct robustness_row {
    std::size_t map{0};          ///< Index into study_data::maps.
    double slip{0.0};            ///< p.
    std::size_t policy{0};       ///< Index into robustness_policies.
    std::uint32_t runs{0};       ///< R.
    std::uint32_t successes{0};  ///< Executions that reached the goal.
    double mean_steps{0.0};      ///< Mean steps of the successful executions (NaN when none).
    double mean_discounted{0.0}; ///< Mean discounted return (gamma of the first configuration).
    std::uint64_t trained{0};    ///< Episodes the learned policy trained (0 for the others).
    /// The optimum of the protocol's environment (environment_optimum under the cost preset:
    /// hazards impassable, terrain off); -1 when none.
    std::int32_t optimal_steps{0};
};

/// The two map changes of the adaptation protocol, in output order.
inline constexpr const char *adaptation_changes[] = {"block_corridor", "open_shortcut"};

/// What one change of one map did: what an adaptation run finds.
struct adaptation_row {
    std::size_t map{0};    ///< Index into study_data::maps.
    std::size_t change{0}; ///< Index into adaptation_changes.
    bool found{false};     ///< The map has such a cell.
    point cell{};          ///< The cell blocked or opened.
    /// The environment's optimum before (environment_optimum, the cost preset).
    std::int32_t old_optimum{0};
    std::int32_t new_optimum{0};  ///< And after.
    std::uint32_t astar_steps{0}; ///< A*'s path on the changed map.
    /// A*'s mean time of one search on it, microseconds (written as 0 under --no-timing).
    double astar_us{0.0};
    std::uint64_t trained{0}; ///< Episodes of the original training.
    /// The learned greedy policy, unchanged, reaches the goal on the new map.
    bool before_success{false};
    std::uint32_t before_steps{0}; ///< Its steps (the cap when it did not).
    censored_count to_success{};   ///< Fine-tuning episodes to a greedy success.
    censored_count to_optimal{};   ///< Fine-tuning episodes to a greedy optimal path.
    std::uint64_t fine_tuned{0};   ///< Fine-tuning episodes run.
};

} // namespace pathfinder::study

#endif
