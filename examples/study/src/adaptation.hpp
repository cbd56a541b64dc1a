// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_ADAPTATION_HPP
#define PATHFINDER_STUDY_ADAPTATION_HPP

// Adaptation (question 4 of issue #10): on every map a learner is trained (Q-learning, the `cost`
// preset, the largest budget, greedy early stopping), then the map changes: a cell of the optimal
// corridor is blocked where a path remains (find_blocking_cell), or separately a shortcut opens
// (find_shortcut_cell). A* replans on the changed map (timed in microseconds), the learned policy
// is evaluated as it is, then fine-tuned (rl/adaptation.hpp's adapt, constant epsilon 0.1, the
// same budget and greedy checks) until its greedy policy succeeds and is optimal again. Each map x
// change is a run of the study plan (run_kind::adaptation), executed with the others.

#include <cstdint>
#include <string>
#include <vector>

#include "fwd.hpp"
#include "run_kinds.hpp"
#include "study_data.hpp"

namespace pathfinder::study {

/// Runs adaptation run `r` (run_kind::adaptation) on `map`: Q-learning trained on the map (the
/// `cost` preset, r.alpha, r.gamma, r.epsilon0, r.episodes, greedy early stopping, seed r.seed:
/// the same table for both changes of a map), then change r.change applied, A* timed on the
/// changed map (200 searches) and the learner fine-tuned (seed derive_seed(r.seed, 10 + change)).
[[nodiscard]] adaptation_row run_adaptation_case(const study_settings &s, const run_spec &r,
                                                 const study_map &map);

/// adaptation.csv (see docs/study.md for the columns).
[[nodiscard]] std::string adaptation_csv(const study_data &d,
                                         const std::vector<adaptation_row> &rows);

/// The report section "4. Adaptation".
[[nodiscard]] std::string adaptation_md(const study_data &d,
                                        const std::vector<adaptation_row> &rows);

/// Per change: maps, A* optimal, learned as is, fine-tuning to optimal, as a LaTeX tabular
/// (table_adaptation.tex).
[[nodiscard]] std::string adaptation_tex(const std::vector<adaptation_row> &rows);

} // namespace pathfinder::study

#endif
