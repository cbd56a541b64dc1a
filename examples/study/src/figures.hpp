// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_FIGURES_HPP
#define PATHFINDER_STUDY_FIGURES_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "aggregate.hpp"
#include "fwd.hpp"
#include "pathfinder/core/atomic_file.hpp"
#include "report.hpp"
#include "results_file.hpp"
#include "runner.hpp"
#include "summary.hpp"
#include "svg.hpp"
#include "tables.hpp"

namespace pathfinder::study {

namespace detail {

inline void write_figure(const std::filesystem::path &dir, const std::string &stem,
                         const std::string &svg, const std::vector<std::string> &columns,
                         const std::vector<std::vector<double>> &rows) {
    write_file_atomically(dir / (stem + ".svg"), svg);
    write_file_atomically(dir / (stem + ".dat"), svg::pgfplots_table(columns, rows));
}

/// The axes that tell two configurations of a map and budget apart, in the order the legend
/// names them: learner, reward model, q_init, alpha, gamma, epsilon0.
inline constexpr std::size_t config_axes = 6;

/// The value of every configuration axis of `r` as legend text: "q-learning", "cost rewards",
/// "q0=0", "a=0.1", "g=0.99", "e0=0.3".
[[nodiscard]] inline std::vector<std::string> config_parts(const study_settings &s,
                                                           const run_spec &r) {
    return {std::string{to_string(r.learner)}, s.reward_models[r.rewards].name + " rewards",
            "q0=" + shortest(r.q_init),        "a=" + shortest(r.alpha),
            "g=" + shortest(r.gamma),          "e0=" + shortest(r.epsilon0)};
}

/// The parts of `parts` whose axis is set in `axes`, joined by spaces.
[[nodiscard]] inline std::string join_parts(const std::vector<std::string> &parts,
                                            const std::vector<bool> &axes,
                                            const char *separator = " ") {
    std::string out;
    for (std::size_t k = 0; k < parts.size() && k < axes.size(); ++k) {
        if (axes[k]) { out += (out.empty() ? "" : separator) + parts[k]; }
    }
    return out;
}

/// The box plots of greedy steps on `maps` after `budget` episodes: a panel per reward model, a
/// box per map (and learner) over its successful runs (seeds and the other settings pooled),
/// "successes/runs" under its name (with `drop` removed from the name), A*'s optimum as a dashed
/// mark across it; appends the .dat rows (panel, group, steps, astar_steps). The caller titles it.
[[nodiscard]] svg::box_panels steps_boxes(const study_data &d, const study_summary &sum,
                                          const std::vector<std::size_t> &maps,
                                          std::uint64_t budget, const std::string &drop,
                                          std::vector<std::vector<double>> &rows);

/// The whole configuration of `r`: every axis (as in a figure's title).
[[nodiscard]] inline std::string config_label(const study_settings &s, const run_spec &r) {
    return join_parts(config_parts(s, r), std::vector<bool>(config_axes, true));
}

} // namespace detail

/// Writes every figure (SVG, and beside it the data as a pgfplots table with the same name and
/// .dat) into dir/figures and returns them, for report.md: learning curves (mean return and
/// mean steps with 95 % bands) for the two largest episode budgets on each map, one line per
/// configuration named by the axes that differ, the budget as the end of the axis, early stops
/// marked, A*'s optimum as a reference line of the steps curves, more than four configurations
/// in panels titled by reward model (then learner, alpha, ...); success rate against the budget
/// with Wilson intervals, a panel per reward model and map family, a line per map size; a box
/// plot of greedy steps per map and method, one figure per map size; and for each map the
/// max_a Q heat map with greedy arrows and the learned path over A*'s of its best run
/// (study_summary::best), drawn from the policy_snapshot the run kept (nothing is retrained).
/// Every value comes from `sum`; throws std::runtime_error when a best run has no snapshot.
std::vector<figure_file> write_figures(const std::filesystem::path &out_dir, const study_data &d,
                                       const study_summary &sum);

} // namespace pathfinder::study

#endif
