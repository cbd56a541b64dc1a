// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_FINDINGS_HPP
#define PATHFINDER_STUDY_FINDINGS_HPP

// The study's answers, computed once from the results (study_findings) and written by pure
// formatters: sample_complexity.csv, coverage.csv, convergence.csv and their report sections.
// Maps are the unit of replication: every value is first averaged over the seeds of a map, and
// every interval is a 95 % t interval over those per-map values (seeds nested inside maps).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "aggregate.hpp"
#include "fwd.hpp"
#include "pathfinder/stats/proportion.hpp"
#include "pathfinder/stats/survival.hpp"
#include "study_data.hpp"

namespace pathfinder::study {

/// A mean over maps with its 95 % t interval and the number of maps behind it.
struct over_maps {
    std::size_t maps{0};   ///< Maps with a defined per-map value.
    mean_interval value{}; ///< Mean of the per-map values and its interval (NaN without maps).
};

/// One group of runs: a map size, a reward model and a training budget.
struct group_key {
    std::string size;          ///< "WxH".
    std::size_t rewards{0};    ///< Index into study_settings::reward_models.
    std::uint64_t episodes{0}; ///< Budget.
};

/// Sample complexity and solution quality of one group (sample_complexity.csv).
struct complexity_row {
    group_key key{};
    std::size_t runs{0};      ///< Runs with a result.
    std::size_t successes{0}; ///< Of which the final greedy policy reached the goal.
    double wilson_low{0.0};   ///< Wilson 95 % interval of successes / runs (runs as trials).
    double wilson_high{0.0};  ///< Its upper bound.
    over_maps success{};      ///< Per-map success rate (fraction), over maps.
    over_maps to_success{}; ///< Per-map mean episodes to the first greedy success (censored at the
                            ///< episodes trained).
    std::size_t to_success_censored{0}; ///< Runs that never had a successful greedy check.
    over_maps to_optimal{}; ///< Per-map mean episodes to a greedy optimal path (censored likewise).
    std::size_t to_optimal_censored{0}; ///< Runs whose greedy path never was optimal at a check.
    over_maps optimal{}; ///< Per-map fraction of runs whose final greedy path is optimal.
    over_maps
        excess{}; ///< Per-map mean excess over A* (steps / optimum - 1) of the successful runs.
    over_maps episodes_trained{};  ///< Per-map mean episodes trained.
    std::size_t stopped_greedy{0}; ///< Runs stopped by the greedy rule.
    /// Of those, runs whose stable greedy path reached the goal but is longer than A*'s: the
    /// rule's false stops (the budget's remaining episodes might have found the optimum).
    std::size_t stopped_longer{0};
    /// Episodes to the first greedy success as censored data: the Kaplan-Meier estimate over the
    /// group's runs (a run that never succeeded is censored at the episodes it trained).
    stats::kaplan_meier_result to_success_km{};
    /// Episodes to a greedy optimal path, likewise.
    stats::kaplan_meier_result to_optimal_km{};
};

/// Coverage of the final greedy policies of one group (coverage.csv).
struct coverage_row {
    group_key key{};
    std::size_t runs{0};  ///< Runs with a result.
    over_maps coverage{}; ///< Per-map mean fraction of free cells from which the greedy policy
                          ///< reaches the goal.
    over_maps excess{};   ///< Per-map mean of the greedy paths' mean excess from those cells.
};

/// The greedy checks of one group at one check episode (convergence.csv).
struct convergence_row {
    group_key key{};
    std::uint64_t episode{0}; ///< Episodes trained at the check.
    std::size_t runs{
        0}; ///< Runs with a state at this episode (every run: stopped runs keep their last check).
    std::size_t stopped{0}; ///< Of which had stopped before (their last check carried forward).
    over_maps success{};    ///< Per-map fraction of greedy checks that reached the goal.
    over_maps excess{};     ///< Per-map mean excess of the successful checks.
};

/// Per reward model, all sizes pooled: greedy success at the smallest and the largest budget
/// (Wilson 95 % intervals, runs as trials) and the excess over A* at the largest.
struct budget_contrast {
    std::size_t rewards{0};            ///< Index into study_settings::reward_models.
    std::uint64_t low_budget{0};       ///< The smallest budget.
    std::uint64_t high_budget{0};      ///< The largest budget.
    stats::proportion_interval low{};  ///< Success at the smallest budget.
    stats::proportion_interval high{}; ///< Success at the largest budget.
    /// The budgets differ and the intervals do not overlap, the larger budget above.
    bool rises{false};
    /// Mean over the sizes of their mean excess over maps at the largest budget; NaN when no
    /// size has a successful run there.
    double high_excess{0.0};
};

/// The stop rule at the largest budget for one map size (or "all") and reward model: each main
/// run (the study's stopping rules) paired with its sensitivity run (the same map, configuration
/// and seed trained to the budget, which follows the same episodes up to the main run's stop),
/// so "would training on have found the optimum" is answered run by run (early_stopping.csv).
struct stop_rule_row {
    std::string size;              ///< "WxH", or "all".
    std::size_t rewards{0};        ///< Index into study_settings::reward_models.
    std::uint64_t episodes{0};     ///< The largest budget.
    std::size_t pairs{0};          ///< Main runs whose sensitivity run has a result too.
    std::size_t stopped{0};        ///< Of which stopped early.
    std::size_t stopped_longer{0}; ///< Stopped on a greedy path to the goal longer than optimal.
    std::size_t stopped_failed{0}; ///< Stopped on a greedy policy that misses the goal.
    /// stopped_longer / stopped with its Wilson 95 % interval: the rule's false-stop rate.
    stats::proportion_interval false_stop{};
    /// Of the false stops, the runs whose sensitivity run ends optimal: training on found it.
    std::size_t found_on{0};
    stats::proportion_interval found_on_rate{}; ///< found_on / stopped_longer, Wilson 95 %.
    /// Stopped on an optimal path whose sensitivity run ends longer or failing: what training
    /// on would have lost.
    std::size_t lost_on{0};
    std::size_t early_success{0}; ///< Main runs (stopping on) whose greedy policy succeeds.
    std::size_t early_optimal{0}; ///< ... and is optimal.
    std::size_t full_success{0};  ///< Sensitivity runs whose greedy policy succeeds.
    std::size_t full_optimal{0};  ///< ... and is optimal.
    double early_excess{0.0};     ///< Mean steps / optimum - 1 of the successful main runs.
    double full_excess{0.0};      ///< The same of the successful sensitivity runs.
    double early_episodes{0.0};   ///< Mean episodes the main runs trained.
};

/// Everything the study's new outputs say, computed once from the results.
struct study_findings {
    std::vector<complexity_row> complexity{}; ///< Size x rewards x budget, in settings order.
    std::vector<coverage_row> coverage{};     ///< Same order.
    /// Per group, by check episode, up to the first check by which every run had stopped.
    std::vector<convergence_row> convergence{};
    std::vector<budget_contrast> contrasts{}; ///< Per reward model with runs at both budgets.
    /// Per map size (then "all") and reward model with pairs: the stop rule at the largest
    /// budget; empty without sensitivity runs.
    std::vector<stop_rule_row> stop_rule{};
};

/// over_maps of per-map values; NaN entries (maps without a defined value) are left out.
[[nodiscard]] over_maps mean_over_maps(const std::vector<double> &per_map);

/// Computes the findings from `runs`, the runs of `d` that have results in run-index order
/// (study_summary::by_index; sums follow that order). Groups follow the order of the map
/// sizes as they first appear in the settings, then reward models, then budgets; a map's
/// per-map value is the mean over its seeds (and over the other axes inside the group, e.g.
/// alpha, when they have several values).
[[nodiscard]] study_findings compute_findings(const study_data &d,
                                              const std::vector<const run_spec *> &runs);

/// sample_complexity.csv (see docs/study.md for the columns).
[[nodiscard]] std::string sample_complexity_csv(const study_data &d, const study_findings &f);
/// coverage.csv.
[[nodiscard]] std::string coverage_csv(const study_data &d, const study_findings &f);

/// table_coverage.tex: coverage.csv as a LaTeX tabular (mean [95 % interval over maps]).
[[nodiscard]] std::string coverage_tex(const study_data &d, const study_findings &f);
/// convergence.csv.
[[nodiscard]] std::string convergence_csv(const study_data &d, const study_findings &f);
/// The report's sections on convergence and sample complexity, solution quality and coverage
/// (Markdown), each number from `f`.
[[nodiscard]] std::string findings_md(const study_data &d, const study_findings &f);
/// early_stopping.csv: the stop_rule rows (see docs/study.md for the columns).
[[nodiscard]] std::string early_stopping_csv(const study_data &d, const study_findings &f);
/// The budget section's paragraph and table on the stop rule (from study_findings::stop_rule;
/// empty without sensitivity runs), part of findings_md.
[[nodiscard]] std::string stop_rule_md(const study_data &d, const study_findings &f);
/// The LaTeX table of sample complexity (table_sample_complexity.tex).
[[nodiscard]] std::string sample_complexity_tex(const study_data &d, const study_findings &f);

} // namespace pathfinder::study

#endif
