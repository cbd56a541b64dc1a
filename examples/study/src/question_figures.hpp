// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_EXPERIMENT_QUESTION_FIGURES_HPP
#define PATHFINDER_EXPERIMENT_QUESTION_FIGURES_HPP

// The figures of the study's questions, drawn from the summaries alone (nothing is retrained):
// convergence and sample complexity per reward model (one panel each, one line per map size),
// robustness under slip (success and steps per policy).

#include <filesystem>
#include <vector>

#include "findings.hpp"
#include "fwd.hpp"
#include "report.hpp"
#include "robustness.hpp"

namespace pathfinder::experiment {

/// Writes figures/convergence_REWARDS.svg, figures/sample_complexity_REWARDS.svg (per reward
/// model), figures/robustness_success.svg and figures/robustness_steps.svg (each with a .dat
/// beside it) into out_dir and returns them for report.md.
std::vector<figure_file> write_question_figures(const std::filesystem::path &out_dir, const study_data &d,
                                                const study_findings &f, const std::vector<robustness_row> &robust);

} // namespace pathfinder::experiment

#endif
