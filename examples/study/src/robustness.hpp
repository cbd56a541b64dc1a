// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_ROBUSTNESS_HPP
#define PATHFINDER_STUDY_ROBUSTNESS_HPP

// Robustness under slip (question 3 of issue #10): on every map, for slip p in {0, 0.1, 0.2},
// four policies are executed R times from the start under slip p (rl/robustness.hpp's
// execute_policy, common random numbers across policies): the learned policy trained under that
// slip (Q-learning, the `cost` preset, the study's largest budget, alpha, gamma and epsilon0 of
// the first configuration, greedy early stopping), A* open loop (its planned actions replayed), A*
// replanning after every deviation, and value iteration's optimum of the slippery MDP. Each map x
// slip x policy is a run of the study plan (run_kind::robustness), executed with the others.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fwd.hpp"
#include "run_kinds.hpp"
#include "study_data.hpp"

namespace pathfinder::study {

/// Runs robustness run `r` (run_kind::robustness) on `map`: for the learned policy, Q-learning
/// trained under the run's slip (the `cost` preset, r.alpha, r.gamma, r.epsilon0, r.episodes,
/// greedy early stopping against the protocol's optimum, seed r.seed) and then executed; for the
/// planners and the VI optimum, the execution alone. The executions draw from
/// derive_seed(r.seed, 7), the same for the four policies of a map and slip (common random
/// numbers). Deterministic: nothing but the run's own seed is drawn from.
[[nodiscard]] robustness_row run_robustness_case(const study_settings &s, const run_spec &r,
                                                 const study_map &map);

/// The rows of one slip and policy pooled over the maps: runs and successes summed (for a
/// Wilson interval), and per map its success rate and its mean successful steps over the
/// environment's optimum (robustness_row::optimal_steps; NaN without a success). The report and the
/// robustness figures both read this.
struct robustness_pool {
    std::size_t runs{0};                   ///< Executions over every map.
    std::size_t successes{0};              ///< Of which reached the goal.
    std::vector<double> success_per_map{}; ///< successes / runs, map by map.
    std::vector<double>
        steps_ratio_per_map{}; ///< mean_steps / optimum, map by map (NaN: no success).
};

/// pool_robustness: the rows of `rows` with this slip and policy, pooled.
[[nodiscard]] robustness_pool pool_robustness(const study_data &d,
                                              const std::vector<robustness_row> &rows, double slip,
                                              std::size_t policy);

/// robustness.csv: one row per map x slip x policy (see docs/study.md for the columns).
[[nodiscard]] std::string robustness_csv(const study_data &d,
                                         const std::vector<robustness_row> &rows);

/// The report section: per slip and policy, success (Wilson over executions, t interval over
/// maps of the per-map rates) and mean steps, with the verdicts next to the paper's claim.
[[nodiscard]] std::string robustness_md(const study_data &d,
                                        const std::vector<robustness_row> &rows);

/// Success per slip and policy (all maps, Wilson 95 %) as a LaTeX tabular (table_robustness.tex).
[[nodiscard]] std::string robustness_tex(const std::vector<robustness_row> &rows);

} // namespace pathfinder::study

#endif
