// SPDX-License-Identifier: MIT
// What a study will hold in memory, computed from its settings and maps before anything is
// allocated for its runs, so that a study file cannot ask for more than --max-memory
// (docs/study.md, "Budgets and durability").
#ifndef PATHFINDER_STUDY_BUDGET_HPP
#define PATHFINDER_STUDY_BUDGET_HPP

#include <string>
#include <vector>

#include "fwd.hpp"
#include "runs.hpp"
#include "settings.hpp"

namespace pathfinder::study {

/// The memory a study needs at most, and what asks for most of it.
struct study_cost {
    double bytes{0.0}; ///< Upper bound in bytes (a double: a huge study does not overflow).
    double runs{0.0};  ///< Runs of the enumeration.
    /// The settings that dominate `bytes`, as a study file writes them ("episodes up to
    /// 1000000000000 with a greedy check every 50"), for the refusal message.
    std::string cause{};
};

/// The most a study of `settings` on `maps` can store, computed before the runs are
/// enumerated: for each run its spec and result, at most curve_points curve blocks, one greedy
/// check every greedy_stop.every episodes of its budget (the worst case: no early stop), the
/// policy snapshot of the first algorithm's runs (max_q and an action per cell, a greedy path of
/// up to max_steps + 1 cells, a visit count per cell), and the text of their rows in the output
/// files; the sensitivity, robustness and adaptation runs (a result and a row each, and for each
/// worker the greedy checks of a sensitivity run's whole budget); plus, for each of
/// `threads` workers, the Q-table being trained and, with the plateau rule on, one return per
/// episode of the largest budget. Per-episode data beyond that is summed into the curve blocks
/// as the episodes run, so it costs nothing here.
[[nodiscard]] study_cost estimate_study_cost(const study_settings &settings,
                                             const std::vector<study_map> &maps, unsigned threads);

} // namespace pathfinder::study

#endif
