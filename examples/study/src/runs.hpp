// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_RUNS_HPP
#define PATHFINDER_STUDY_RUNS_HPP

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fwd.hpp"
#include "pathfinder/core/error.hpp"
#include "pathfinder/core/point.hpp"
#include "pathfinder/core/random.hpp"
#include "pathfinder/grid/grid.hpp"
#include "pathfinder/grid/map_file.hpp"
#include "pathfinder/rl/optimum.hpp"
#include "run_kinds.hpp"
#include "settings.hpp"
#include "study_file.hpp"

namespace pathfinder::study {

/// One run of the study plan. A main or sensitivity run is a map, a learner, one configuration
/// and one seed; a robustness run a map, a slip and a policy; an adaptation run a map and a
/// change (their learner, alpha, gamma, epsilon0, episodes and seed are the ones the protocol
/// trains with: see make_plan).
struct run_spec {
    std::size_t index{0};                     ///< Position in the plan (0-based).
    run_kind kind{run_kind::main};            ///< What the run does.
    std::size_t map{0};                       ///< Index into study_settings::maps.
    algorithm learner{algorithm::q_learning}; ///< The learner.
    std::size_t rewards{0};                   ///< Index into study_settings::reward_models.
    double q_init{0.0};                       ///< Initial Q value.
    double alpha{0.1};                        ///< Step size.
    double gamma{0.99};                       ///< Discount.
    double epsilon0{0.3};                     ///< Initial exploration rate.
    std::uint64_t episodes{500};              ///< Training budget.
    std::uint64_t seed_index{0};              ///< 0 .. seeds - 1.
    std::uint64_t seed{0};                    ///< derive_seed(root_seed, seed_index).
    std::size_t slip{0};                      ///< Robustness runs: index into robustness_slips.
    std::size_t policy{0};                    ///< Robustness runs: index into robustness_policies.
    std::size_t change{0};                    ///< Adaptation runs: index into adaptation_changes.
};

/// The seed of seed index `i`: derive_seed(root_seed, i). It depends on nothing else, so every
/// configuration of a map sees the same seeds (a paired design), and a run's seed does not
/// depend on which thread, shard or invocation runs it.
[[nodiscard]] constexpr std::uint64_t run_seed(std::uint64_t root_seed,
                                               std::uint64_t seed_index) noexcept {
    return derive_seed(root_seed, seed_index);
}

/// The study plan, built once from the settings: the budgets and every run of every kind.
struct study_plan {
    /// The training budgets, sorted and without repeats (whatever order a study file gives).
    std::vector<std::uint64_t> budgets{};
    /// The largest budget (0 without budgets): what the sensitivity, robustness and adaptation
    /// runs train for.
    std::uint64_t largest_budget{0};
    /// Every run, run.index its position: the main runs first (map x algorithm x rewards x
    /// q_init x alpha x gamma x epsilon0 x budget x seed, the seed varying fastest, each axis in
    /// the settings' order), then the sensitivity runs (the main runs of the largest budget, in
    /// the same order; none when no stopping rule is on or budget_sensitivity is off), the
    /// robustness runs (map x slip x policy) and the adaptation runs (map x change).
    std::vector<run_spec> runs{};

    /// The number of runs of kind `k`.
    [[nodiscard]] std::size_t count(run_kind k) const noexcept {
        std::size_t n = 0;
        for (const run_spec &r : runs) {
            n += r.kind == k ? 1 : 0;
        }
        return n;
    }
};

/// The plan of a study (see study_plan). The protocol runs train Q-learning under the `cost`
/// preset with alpha, gamma and epsilon0 of the first configuration for the largest budget,
/// robustness seeded derive_seed(derive_seed(derive_seed(root_seed, 0x51197), map), slip index),
/// adaptation derive_seed(derive_seed(root_seed, 0xada7), map); a sensitivity run has the seed of
/// its main run.
[[nodiscard]] study_plan make_plan(const study_settings &s);

/// The main runs of the study (make_plan's first runs), in plan order.
[[nodiscard]] std::vector<run_spec> enumerate_runs(const study_settings &s);

/// True when the settings stop runs early (the greedy rule with a patience, or the plateau
/// rule), and so when sensitivity runs can differ from the main runs of the largest budget.
[[nodiscard]] constexpr bool stops_early(const study_settings &s) noexcept {
    return s.greedy_stop.stops() || s.early_stop.enabled();
}

/// A slice of a study: the K-th (1-based) of N. Run i belongs to slice (i mod N) + 1, so the
/// slices are disjoint, cover every run, and each gets a similar mix of maps and budgets.
struct shard {
    std::uint64_t index{1}; ///< K, 1 .. count.
    std::uint64_t count{1}; ///< N, at least 1.

    /// True when run `run_index` belongs to this slice.
    [[nodiscard]] constexpr bool contains(std::size_t run_index) const noexcept {
        return count <= 1 || run_index % count == index - 1;
    }
    /// True for the whole study (1/1).
    [[nodiscard]] constexpr bool whole() const noexcept { return count <= 1; }
};

/// Parses "K/N" (1 <= K <= N); nothing when malformed.
[[nodiscard]] std::optional<shard> parse_shard(std::string_view text);

/// The runs of `runs` in slice `part`, in enumeration order.
[[nodiscard]] std::vector<run_spec> select_shard(const std::vector<run_spec> &runs, shard part);

/// A loaded study map with its start, goal and the optimum of its environment.
struct study_map {
    std::string name; ///< File name without the extension (the `map` column).
    std::string path; ///< The file as given in the settings.
    grid cells;       ///< The cells.
    point start{};    ///< Start (the map's S or the settings' override).
    point goal{};     ///< Goal.
    /// The map the A* reference searches: planning_map under the study's rewards (hazards
    /// blocked, terrain weighed as the rewards weigh it); the cells themselves on a map without
    /// hazards or terrain.
    grid planning{};
    /// The optimum of the environment as configured (environment_optimum under the study's
    /// rewards and first gamma): hazard-free, or value iteration's where no hazard-free path
    /// exists.
    environment_optimum_result optimum{};
    /// Steps of the optimum (-1 when the goal cannot be reached).
    [[nodiscard]] std::int32_t optimal_steps() const noexcept { return optimum.steps; }
    /// True when the map has hazard cells.
    [[nodiscard]] bool has_hazards() const noexcept { return cells.has_hazards(); }
};

/// Loads the study's maps and their optima; a map that cannot be read or has no usable start and
/// goal is a parse_error naming the map file. The optimum uses the first reward model's rewards:
/// the models of a study weigh terrain alike (the presets have terrain off, custom rewards make
/// the only model), and every model's hazards are impassable.
[[nodiscard]] std::vector<study_map> load_study_maps(const study_settings &s);

/// The key of a main run's row in runs.csv: map, algorithm, rewards, q_init, alpha, gamma,
/// epsilon0, episodes and seed, as written in the file.
[[nodiscard]] std::string main_key(const study_settings &s, const run_spec &r);

/// The key that identifies a run of any kind in the run files (resume, merge): main_key for a
/// main run; for the other kinds the kind's name, a colon and its key columns as written in its
/// file (sensitivity: main_key; robustness: map, slip, policy; adaptation: map, change), so the
/// keys of all kinds are distinct.
[[nodiscard]] std::string run_key(const study_settings &s, const run_spec &r);

} // namespace pathfinder::study

#endif
