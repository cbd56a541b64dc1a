// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_AGGREGATE_HPP
#define PATHFINDER_STUDY_AGGREGATE_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fwd.hpp"
#include "pathfinder/stats/bootstrap.hpp"
#include "pathfinder/stats/compare.hpp"
#include "pathfinder/stats/descriptive.hpp"
#include "pathfinder/stats/proportion.hpp"
#include "pathfinder/stats/t_test.hpp"
#include "study_data.hpp"

namespace pathfinder::study {

/// What the runs of one group (a configuration, a map, a method) found.
struct group_summary {
    std::size_t runs{0};           ///< Runs with a result.
    std::size_t successes{0};      ///< Of which the greedy policy reached the goal.
    std::vector<double> steps{};   ///< Greedy steps of the successful runs.
    std::vector<double> optimal{}; ///< A* steps of their maps, pair by pair.
    double episodes_trained{0.0};  ///< Sum over the runs.
    std::size_t stopped_early{0};  ///< Runs stopped by early stopping.

    /// Adds one run's result.
    void add(const run_result &r) {
        ++runs;
        episodes_trained += static_cast<double>(r.episodes_trained);
        stopped_early += r.stopped_early ? 1 : 0;
        if (r.success) {
            ++successes;
            steps.push_back(static_cast<double>(r.steps));
            optimal.push_back(static_cast<double>(r.optimal_steps));
        }
    }
    /// Success rate in percent (NaN without runs).
    [[nodiscard]] double success_pct() const noexcept {
        return runs == 0 ? std::numeric_limits<double>::quiet_NaN()
                         : 100.0 * static_cast<double>(successes) / static_cast<double>(runs);
    }
    /// Mean of `v`, NaN when empty.
    [[nodiscard]] static double mean_of(const std::vector<double> &v) {
        return v.empty() ? std::numeric_limits<double>::quiet_NaN() : stats::mean(v);
    }
    /// Sample standard deviation of `v`, NaN below two values.
    [[nodiscard]] static double sd_of(const std::vector<double> &v) {
        return v.size() < 2 ? std::numeric_limits<double>::quiet_NaN()
                            : stats::standard_deviation(v);
    }
    /// Mean greedy steps of the successful runs.
    [[nodiscard]] double mean_steps() const { return mean_of(steps); }
    /// Their standard deviation.
    [[nodiscard]] double sd_steps() const { return sd_of(steps); }
    /// Mean of steps - optimal over the successful runs.
    [[nodiscard]] double mean_deviation() const { return mean_of(steps) - mean_of(optimal); }
    /// The excess over A* in percent, the study's one definition of "longer than A*": 100 times
    /// the mean over the successful runs of steps / A* steps - 1 (NaN without one).
    [[nodiscard]] double pct_longer() const {
        if (steps.empty()) { return std::numeric_limits<double>::quiet_NaN(); }
        double sum = 0.0;
        for (std::size_t i = 0; i < steps.size(); ++i) {
            sum += steps[i] / optimal[i] - 1.0;
        }
        return 100.0 * sum / static_cast<double>(steps.size());
    }
    /// Mean episodes trained per run (NaN without runs).
    [[nodiscard]] double mean_episodes_trained() const noexcept {
        return runs == 0 ? std::numeric_limits<double>::quiet_NaN()
                         : episodes_trained / static_cast<double>(runs);
    }
    /// The smallest steps - optimal over the successful runs; 0 when there are none or all are
    /// positive.
    [[nodiscard]] double min_deviation() const noexcept {
        double least = 0.0;
        for (std::size_t i = 0; i < steps.size(); ++i) {
            least = std::min(least, steps[i] - optimal[i]);
        }
        return least;
    }
    /// The success rate's Wilson 95 % interval (runs as trials). Precondition: runs > 0.
    [[nodiscard]] stats::proportion_interval success_interval() const {
        return stats::wilson_interval(successes, runs);
    }
};

/// A mean with its 95 % t interval (stats::mean_interval).
using mean_interval = stats::mean_interval;

/// The replicates and seed of bootstrap95: fixed, so every output is reproducible and the same
/// whatever the thread count.
inline constexpr std::size_t bootstrap_replicates = 2000;
inline constexpr std::uint64_t bootstrap_seed = 0xb0075ULL;

/// The mean of `values` (units: maps, or the seeds of a configuration) with its 95 % percentile
/// bootstrap interval (bootstrap_replicates resamples of the units, bootstrap_seed): unlike a t
/// interval it never leaves the range of the values, so a rate stays in [0, 1] and a count at or
/// above 0 without clipping. One value, or equal values, give the point interval; none, NaN.
[[nodiscard]] mean_interval bootstrap95(const std::vector<double> &values);

/// One paired comparison of A* against a learner (differences A* - learner: the paper's sign,
/// negative when learned paths are longer).
struct comparison {
    std::string scope;   ///< config, map, paper (one pair per map: the paper's), all_runs.
    std::string map;     ///< Map name, or "all".
    std::string learner; ///< Algorithm name.
    const run_spec *config{nullptr}; ///< For scope config: a run of the configuration.
    std::size_t runs{0};             ///< Runs behind the comparison.
    std::size_t n{0};                ///< Pairs.
    double mean_astar{0.0};          ///< Mean A* steps over the pairs.
    double mean_learned{0.0};        ///< Mean learned steps over the pairs.
    double mean_excess{0.0};         ///< Mean over the pairs of learned / A* - 1.
    std::optional<stats::paired_comparison> test{}; ///< compare_paired(A*, learned), when defined.
    std::string note{}; ///< Why there is no test, or how the pairs were formed.

    /// The excess in percent (group_summary::pct_longer's definition): 100 mean_excess.
    [[nodiscard]] double pct_longer() const noexcept { return 100.0 * mean_excess; }
};

/// compare_paired(a, b) with the study's level, or a note saying why it is not defined.
[[nodiscard]] comparison compare(std::string scope, std::string map, std::string learner,
                                 std::size_t runs, const std::vector<double> &astar,
                                 const std::vector<double> &learned, double alpha);

} // namespace pathfinder::study

#endif
