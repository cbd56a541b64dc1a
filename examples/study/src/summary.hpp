// SPDX-License-Identifier: MIT
// The study summary: everything the writers (tables, report, figures) show, computed once from
// the results by summarise_study. The writers format it and compute nothing of their own.
#ifndef PATHFINDER_STUDY_SUMMARY_HPP
#define PATHFINDER_STUDY_SUMMARY_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "aggregate.hpp"
#include "findings.hpp"
#include "fwd.hpp"
#include "pathfinder/stats/proportion.hpp"
#include "quality.hpp"
#include "run_kinds.hpp"
#include "study_data.hpp"

namespace pathfinder::study {

/// One learning-curve point over the seeds of a configuration.
struct curve_point {
    std::uint64_t first{0};  ///< First episode of the block (0-based).
    std::uint64_t last{0};   ///< Last episode of the block (inclusive).
    std::size_t seeds{0};    ///< Seeds that trained at least one episode of the block.
    mean_interval returns{}; ///< Mean return per episode over those seeds.
    mean_interval steps{};   ///< Mean steps per episode over those seeds.
    double success{0.0};     ///< Mean over those seeds of their success fraction in the block.
};

/// One configuration: the runs that differ only by their seed. Its identity is the run's map,
/// learner, rewards, q_init, alpha, gamma, epsilon0 and episodes, never its position.
struct config_group {
    const run_spec *first{nullptr};       ///< Its run with the smallest seed index.
    std::vector<const run_spec *> runs{}; ///< Every run of it, by seed index.
    group_summary g{};                    ///< What its runs with results found.
    /// Its learning curve: one point per block of ceil(episodes / curve_points) episodes, over
    /// the seeds that trained in the block (early stopping ends some seeds sooner).
    std::vector<curve_point> curve{};
    /// The most episodes any of its runs with a result trained: where its curve ends (below the
    /// budget when every seed stopped early).
    std::uint64_t most_episodes{0};
};

/// One row of the paper's Table I.
struct summary_row {
    std::string map;    ///< Map name or "all".
    std::string method; ///< astar or an algorithm.
    group_summary g;    ///< Its runs.
};

/// A configuration over every map (the report's Table II): the runs that share learner,
/// rewards, q_init, alpha, gamma, epsilon0 and episodes.
struct pooled_config {
    const run_spec *first{nullptr}; ///< The first run of the first map's configuration.
    group_summary g{};              ///< What its runs found, over all maps.
};

/// The runs of one learner and reward model on the maps of one family and size with one budget
/// (success against the budget).
struct budget_point {
    algorithm learner{};       ///< The learner.
    std::size_t rewards{0};    ///< Index into study_settings::reward_models.
    std::string family{};      ///< Map family (map_family_of): random, detour or paper.
    std::string size{};        ///< Map size "WxH".
    std::uint64_t episodes{0}; ///< The budget.
    group_summary g{};         ///< Its runs, over the maps and every other axis.
    /// The greedy success rate's Wilson 95 % interval with runs as trials; NaN without runs.
    stats::proportion_interval success{};
};

/// Everything the writers show, computed once from a study's results.
struct study_summary {
    /// The runs with a result, by run index (the order every pooled group adds its runs in).
    std::vector<const run_spec *> by_index{};
    /// The configurations, ordered by the smallest run index among their runs (the enumeration's
    /// order, whatever the order of study_data::runs).
    std::vector<config_group> configs{};
    /// Table I: per map (then "all"), A* and then each learner of the settings.
    std::vector<summary_row> table{};
    /// Table II: the configurations over every map, in the order of the configurations.
    std::vector<pooled_config> pooled{};
    /// Every paired comparison of A* against a learner (see summarise_study).
    std::vector<comparison> comparisons{};
    /// Per map: the run its figures show (see summarise_study), null when it has none.
    std::vector<const run_spec *> best{};
    /// Per learner, reward model, map family and size (in the order they first appear among the
    /// maps) and budget (ascending): the greedy success against the budget.
    std::vector<budget_point> by_budget{};
    /// Success against the budget as the paper's Table II pools it (every configuration and
    /// seed): per learner, reward model and budget, over every map (family "all") and over the
    /// paper-like maps alone (family "paper", when the study has them); size is "all".
    std::vector<budget_point> table2{};
    group_summary all{};       ///< Every run with a result.
    study_findings findings{}; ///< Convergence, sample complexity, coverage, stop rule.
    /// What the robustness runs found, in plan order (map x slip x policy).
    std::vector<robustness_row> robustness{};
    /// What the adaptation runs found, in plan order (map x change); astar_us 0 without timing.
    std::vector<adaptation_row> adaptation{};
    std::vector<quality_row> quality{}; ///< Solution quality and sensitivity.
    std::size_t learners{0}; ///< Learners of the settings (Table I has 1 + learners rows a map).

    /// Table I's group of learner number `learner` (its position in the settings) on map `map`,
    /// or over all maps when map is the number of maps.
    [[nodiscard]] const group_summary &method(std::size_t map, std::size_t learner) const noexcept {
        return table[map * (learners + 1) + 1 + learner].g;
    }
};

/// Summarises the runs of `d` that have results, once:
/// - configurations grouped by identity (config_group), their curves, Table I and II;
/// - the comparisons, for each learner: per configuration (pairs: the successful seeds), per
///   map (all successful runs of the map), the paper's global comparison (one pair per map: A*
///   steps against the learner's mean steps over its successful runs), all successful runs
///   pooled;
/// - the best run of each map, the one rule the figures use: among the first learner's
///   configurations of the map with a result, the highest success rate, then the smallest mean
///   deviation from A* (a configuration without successes counts as infinitely far), then the
///   first in enumeration order; of it, the successful seed with the fewest steps (the smallest
///   seed index on ties), or its first seed when none succeeded;
/// - success against the budget (with Wilson intervals), the findings and solution quality;
/// - the rows of the robustness and adaptation runs.
/// Only main runs enter the groups and tables; the other kinds have their own members. Nothing
/// depends on the order of d.runs: pooled groups add their runs in run-index order.
[[nodiscard]] study_summary summarise_study(const study_data &d);

} // namespace pathfinder::study

#endif
