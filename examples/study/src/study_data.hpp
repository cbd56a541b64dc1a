// SPDX-License-Identifier: MIT
// What a study holds before anything is summarised or written: the settings, the maps, A*, the
// plan and the results. Aggregation (summary, findings, quality) reads this header, not a
// writer's.
#ifndef PATHFINDER_STUDY_STUDY_DATA_HPP
#define PATHFINDER_STUDY_STUDY_DATA_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fwd.hpp"
#include "runner.hpp"
#include "runs.hpp"
#include "settings.hpp"

namespace pathfinder::study {

/// Everything a study output holds before the reports are made from it: the settings, the maps,
/// A* per map, the plan (built once by prepare_study: make_plan) and the results of the runs
/// that were run.
struct study_data {
    study_settings settings{};            ///< The resolved settings.
    std::vector<study_map> maps{};        ///< Loaded maps, in settings order.
    std::vector<astar_result> astar{};    ///< A* per map.
    std::vector<std::uint64_t> budgets{}; ///< The plan's budgets, sorted, without repeats.
    std::uint64_t largest_budget{0};      ///< The plan's largest budget (0 without budgets).
    std::vector<run_spec> runs{};         ///< The plan's runs: every run of every kind.
    std::vector<run_result> results{};    ///< By run index; done == false for runs not run.
    bool timing{true};                    ///< False: train_ms and A* times are written as 0.

    /// Number of runs with a result.
    [[nodiscard]] std::size_t done() const noexcept {
        std::size_t n = 0;
        for (const auto &r : results) {
            n += r.done ? 1 : 0;
        }
        return n;
    }
    /// Number of runs of kind `k` in the plan.
    [[nodiscard]] std::size_t count(run_kind k) const noexcept {
        std::size_t n = 0;
        for (const auto &r : runs) {
            n += r.kind == k ? 1 : 0;
        }
        return n;
    }
    /// Number of runs of kind `k` with a result.
    [[nodiscard]] std::size_t done(run_kind k) const noexcept {
        std::size_t n = 0;
        for (const auto &r : runs) {
            n += r.kind == k && results[r.index].done ? 1 : 0;
        }
        return n;
    }
};

} // namespace pathfinder::study

#endif
