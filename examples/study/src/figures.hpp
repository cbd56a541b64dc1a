// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_EXPERIMENT_FIGURES_HPP
#define PATHFINDER_EXPERIMENT_FIGURES_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "pathfinder/core/atomic_file.hpp"
#include "svg.hpp"
#include "aggregate.hpp"
#include "fwd.hpp"
#include "report.hpp"
#include "results_file.hpp"
#include "runner.hpp"
#include "summary.hpp"
#include "tables.hpp"

namespace pathfinder::experiment {

namespace detail {

inline void write_figure(const std::filesystem::path &dir, const std::string &stem, const std::string &svg,
                         const std::vector<std::string> &columns, const std::vector<std::vector<double>> &rows) {
    write_file_atomically(dir / (stem + ".svg"), svg);
    write_file_atomically(dir / (stem + ".dat"), svg::pgfplots_table(columns, rows));
}

[[nodiscard]] inline std::string config_label(const run_spec &r, bool with_learner) {
    return (with_learner ? std::string{to_string(r.learner)} + " " : std::string{}) +
           fmt::format("a={} g={} e0={}", shortest(r.alpha), shortest(r.gamma), shortest(r.epsilon0));
}

} // namespace detail

/// Writes every figure (SVG, and beside it the data as a pgfplots table with the same name and
/// .dat) into dir/figures and returns them, for report.md: learning curves (mean return and
/// mean steps with 95 % bands) for the two largest episode budgets on each map, success rate
/// against the budget, a box plot of greedy steps per map and method, and for each map the
/// max_a Q heat map with greedy arrows and the learned path over A*'s of its best run
/// (study_summary::best), drawn from the policy_snapshot the run kept (nothing is retrained).
/// Every value comes from `sum`; throws std::runtime_error when a best run has no snapshot.
std::vector<figure_file> write_figures(const std::filesystem::path &out_dir, const study_data &d, const study_summary &sum);

} // namespace pathfinder::experiment

#endif
