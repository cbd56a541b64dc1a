// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_PAPER_FIGURES_HPP
#define PATHFINDER_STUDY_PAPER_FIGURES_HPP

// The counterparts of the paper's Fig. 2 (learning curves for 2000 and 5000 episodes) and Fig. 3
// (a box plot of steps for Q-learning and A*). We do not have the paper's image: the mapping
// rests on its description of the figures (issue #5), and the captions say so.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "fwd.hpp"

namespace pathfinder::study {

/// The maps the paper's figures are drawn on: the paper-like maps (family "paper", study_WxH)
/// in the study's order; a study without them gets the first map of each size (at most four).
[[nodiscard]] std::vector<std::size_t> paper_figure_maps(const study_data &d);

/// Writes figures/paper_fig2_learning_curves.svg and figures/paper_fig3_steps.svg (each with its
/// .dat) into out_dir/figures and returns them, first in the report's figure list:
/// - Fig. 2: steps per training episode over the map's A* optimum (1 = optimal; mean over seeds
///   with the 95 % bootstrap band of curves.csv), a panel per reward model and budget (2000 and
///   5000 episodes when the study has both, else its two largest), a line per map of
///   paper_figure_maps, the first configuration of each (alpha, gamma, epsilon0, q_init the
///   first of their lists, the first learner); each panel's axis ends where its training ended.
/// - Fig. 3: the greedy steps of the successful runs at the largest budget, a box per map of
///   paper_figure_maps with A*'s optimum as a dashed mark and the success count under it, a
///   panel per reward model.
/// Every value comes from `sum`; nothing is recomputed.
std::vector<figure_file> write_paper_figures(const std::filesystem::path &out_dir,
                                             const study_data &d, const study_summary &sum);

} // namespace pathfinder::study

#endif
