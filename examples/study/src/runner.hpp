// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_RUNNER_HPP
#define PATHFINDER_STUDY_RUNNER_HPP

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "fwd.hpp"
#include "pathfinder/core/point.hpp"
#include "pathfinder/rl/environment.hpp"
#include "pathfinder/rl/trainer.hpp"
#include "runs.hpp"
#include "settings.hpp"

namespace pathfinder::study {

/// Training statistics of a block of consecutive episodes of one run (a learning-curve point).
struct curve_block {
    std::uint64_t episodes{0};  ///< Episodes of the block actually trained.
    std::uint64_t successes{0}; ///< Of which reached the goal.
    std::uint64_t steps{0};     ///< Sum of their step counts.
    double returns{0.0};        ///< Sum of their returns.
};

/// A trained agent's greedy picture, captured when its run ends (for the figures, so nothing is
/// retrained to draw them): max_a Q per cell, the greedy action per cell, the greedy path and
/// how often training visited each cell.
struct policy_snapshot {
    std::vector<double> max_q{}; ///< Per cell (y * width + x); NaN on blocked cells.
    /// Per cell: the first action of a greedy rollout from the cell, by the learner's own rule
    /// (q_table::greedy, ties from rng(derive_seed(seed, 3)) as in evaluate_greedy and
    /// greedy_coverage); 0 up, 1 right, 2 down, 3 left; -1 on blocked and terminal cells.
    std::vector<int> arrows{};
    std::vector<point> path{}; ///< The greedy rollout from the start (the run's evaluation).
    /// Per cell: the training visits (train_result::visits; 0 on cells never explored, whose
    /// Q values are still q_init).
    std::vector<std::uint64_t> visits{};

    /// True when nothing was captured.
    [[nodiscard]] bool empty() const noexcept { return max_q.empty(); }
    /// Same cells, the same values (NaN equal to NaN), the same arrows and path.
    [[nodiscard]] friend bool operator==(const policy_snapshot &a,
                                         const policy_snapshot &b) noexcept {
        if (a.max_q.size() != b.max_q.size() || a.arrows != b.arrows || a.path != b.path ||
            a.visits != b.visits) {
            return false;
        }
        for (std::size_t i = 0; i < a.max_q.size(); ++i) {
            if (!(a.max_q[i] == b.max_q[i] || (std::isnan(a.max_q[i]) && std::isnan(b.max_q[i])))) {
                return false;
            }
        }
        return true;
    }
    /// Negation of ==.
    [[nodiscard]] friend bool operator!=(const policy_snapshot &a,
                                         const policy_snapshot &b) noexcept {
        return !(a == b);
    }
};

/// What one run found.
struct run_result {
    bool done{false};       ///< False for a run not (yet) run.
    bool success{false};    ///< The greedy policy reached the goal.
    std::uint32_t steps{0}; ///< Greedy steps (the step cap when it did not).
    std::int32_t optimal_steps{
        0}; ///< The map's optimum (study_map::optimal_steps: hazard-free, terrain weighed).
    std::uint64_t episodes_trained{
        0};                    ///< Episodes run (fewer than the budget after early stopping).
    bool stopped_early{false}; ///< Early stopping fired.
    stop_reason reason{
        stop_reason::budget};        ///< Why training ended (budget, plateau, greedy_stable).
    std::uint64_t training_steps{0}; ///< Environment steps over all training episodes.
    double greedy_return{0.0};       ///< Undiscounted return of the greedy rollout.
    double train_ms{0.0}; ///< Wall-clock training time (differs between runs of the program).
    std::vector<curve_block>
        curve{}; ///< Per block of ceil(episodes / curve_points) episodes, the trained ones.
    /// Episodes to the first greedy check that reached the goal (censored at episodes_trained).
    censored_count to_success{};
    /// Episodes to the first greedy check whose path was optimal (censored at episodes_trained).
    censored_count to_optimal{};
    /// Fraction of the free cells from which the final greedy policy reaches the goal.
    double coverage{0.0};
    /// Mean relative excess (steps / shortest - 1) of the greedy paths from those cells.
    double coverage_excess{0.0};
    std::vector<greedy_check>
        checks{}; ///< The periodic greedy checks (every greedy_stop.every episodes).
    /// The trained policy's picture: runs of the study's first algorithm only (see
    /// captures_snapshot), empty for the others.
    policy_snapshot snapshot{};
    /// What a robustness run found (that kind only).
    robustness_row robustness{};
    /// What an adaptation run found (that kind only).
    adaptation_row adaptation{};

    /// steps - optimal_steps (meaningful on success only).
    [[nodiscard]] std::int64_t deviation() const noexcept {
        return static_cast<std::int64_t>(steps) - static_cast<std::int64_t>(optimal_steps);
    }
};

/// A* on one map's planning map (4-connected; hazards blocked, terrain weighed as the study's
/// rewards weigh it: the learning environment's moves).
struct astar_result {
    bool found{false};           ///< A path exists.
    std::uint32_t steps{0};      ///< Moves on the path.
    std::uint64_t expansions{0}; ///< Nodes expanded.
    double time_ms{0.0};         ///< Mean wall-clock time of one search.
    std::vector<point> path{};   ///< Start to goal.
};

/// Episodes per curve block of a run of `episodes` episodes: ceil(episodes / points).
[[nodiscard]] constexpr std::uint64_t curve_block_size(std::uint64_t episodes,
                                                       std::uint32_t points) noexcept {
    return points == 0 ? episodes : (episodes + points - 1) / points;
}

/// The environment configuration of the study's runs with reward model `rewards`.
[[nodiscard]] environment_config study_environment(const study_settings &s,
                                                   std::size_t rewards) noexcept;

/// Checks, before any run, that every map, reward model and gamma of the study makes reaching
/// the goal optimal (check_goal_reachable): throws a parse_error naming the map file, the reward
/// model and gamma, and saying why (value iteration's verdict) for the first that does not.
void check_rewards(const study_settings &s, const std::vector<study_map> &maps);

/// True when run `r` keeps a policy_snapshot: the main runs of the study's first algorithm, the
/// one whose best run per map the figures draw.
[[nodiscard]] bool captures_snapshot(const study_settings &s, const run_spec &r) noexcept;

/// Trains and evaluates one run: the learner of `r` with the run's alpha, gamma and q_init, the
/// epsilon schedule from epsilon0, the study's early stopping rules (greedy checks against the
/// map's optimum `optimal`, and the reward plateau when on) and the run's seed (the trainer
/// derives its generators from it), then one greedy rollout seeded by the same seed. Uses no
/// generator but its own, so the result depends on the run alone; the coverage of the final
/// greedy policy is measured with the same seed. When captures_snapshot(s, r), the result
/// also holds the trained policy's picture.
/// A sensitivity run is trained the same way without a stopping rule (the plateau rule off, the
/// greedy checks kept with patience 0, so they still say when the greedy path first became
/// optimal) and keeps no curve, check or snapshot (only its runs.csv-shaped row is recorded).
[[nodiscard]] run_result execute_run(const study_settings &s, const run_spec &r,
                                     const environment &env, std::int32_t optimal);

/// Runs one robustness or adaptation run `r` on `map` (see robustness.hpp, adaptation.hpp):
/// deterministic, the run's seed alone drives it; A*'s time of an adaptation run is measured
/// over 200 searches (written as 0 under --no-timing).
[[nodiscard]] run_result execute_protocol_run(const study_settings &s, const run_spec &r,
                                              const study_map &map);

/// A* (4-connected, Manhattan heuristic) on the map's planning map (study_map::planning: hazards
/// blocked, unit costs unless terrain is on) from its start to its goal; the time is the mean over
/// `repeats` searches.
[[nodiscard]] astar_result run_astar(const study_map &m, int repeats = 200);

/// How run_runs works.
struct run_options {
    unsigned threads{1};                    ///< Worker threads (at least 1).
    const std::atomic<bool> *stop{nullptr}; ///< When set, no new run is started.
    std::uint64_t max_runs{
        std::numeric_limits<std::uint64_t>::max()}; ///< Start at most this many runs.
    /// Called on the calling thread about every `progress_interval` with the number of runs
    /// finished (and once at the end); may be empty.
    std::function<void(std::size_t done)> progress{};
    std::chrono::milliseconds progress_interval{200}; ///< See progress.
    /// Called on the worker thread once a run's result is stored (the journal appends it
    /// there). A non-empty return is an error (a full disk): no new run is started and
    /// run_runs throws it as std::runtime_error once the runs in flight are done.
    std::function<std::string(const run_spec &)> on_finished{};
};

/// Runs `todo` (indices into `runs`, runs of any kind) on a pool of threads and stores each result
/// in results[run.index], so the results do not depend on the thread count or on the order in which
/// runs finish. Workers take the next run from an atomic counter and stop taking runs when
/// *options.stop becomes true or options.max_runs have been started; runs already started are
/// finished. Returns the number of runs finished. An exception in a run is rethrown here.
std::size_t run_runs(const study_settings &s, const std::vector<study_map> &maps,
                     const std::vector<run_spec> &runs, const std::vector<std::size_t> &todo,
                     std::vector<run_result> &results, const run_options &options = {});

} // namespace pathfinder::study

#endif
