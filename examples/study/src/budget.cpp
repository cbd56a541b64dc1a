// SPDX-License-Identifier: MIT
#include "budget.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "runner.hpp"

namespace pathfinder::study {

namespace {

// Bytes of one row in the output files' text (a conservative figure for the key columns and
// numbers; the files are built in memory before they are written).
constexpr double run_row_text = 400.0;
constexpr double curve_row_text = 160.0;
constexpr double check_row_text = 120.0;
constexpr double snapshot_cell_text = 34.0; // a max_q number, an action, a visit count, separators
constexpr double path_cell_text = 11.0;

} // namespace

study_cost estimate_study_cost(const study_settings &s, const std::vector<study_map> &maps,
                               unsigned threads) {
    // Runs of one (map, algorithm, budget): the other axes times the seeds.
    const double per_budget =
        static_cast<double>(s.reward_models.size()) * static_cast<double>(s.q_inits.size()) *
        static_cast<double>(s.alphas.size()) * static_cast<double>(s.gammas.size()) *
        static_cast<double>(s.epsilons.size()) * static_cast<double>(s.seeds);
    double fixed = 0.0, curves = 0.0, checks = 0.0, snapshots = 0.0, paths = 0.0, runs = 0.0;
    double largest_map = 0.0;
    const double path_cells = static_cast<double>(s.max_steps) + 1.0;
    for (const study_map &m : maps) {
        const auto cells = static_cast<double>(m.cells.size());
        largest_map = std::max(largest_map, cells);
        for (std::size_t a = 0; a < s.algorithms.size(); ++a) {
            for (const std::uint64_t episodes : s.episodes) {
                const double n = per_budget;
                runs += n;
                fixed +=
                    n * (static_cast<double>(sizeof(run_spec) + sizeof(run_result)) + run_row_text);
                const double blocks =
                    std::min(static_cast<double>(s.curve_points), static_cast<double>(episodes));
                curves += n * blocks * (static_cast<double>(sizeof(curve_block)) + curve_row_text);
                if (s.greedy_stop.checks()) {
                    const double count = static_cast<double>(episodes / s.greedy_stop.every);
                    checks +=
                        n * count * (static_cast<double>(sizeof(greedy_check)) + check_row_text);
                }
                if (a == 0) { // captures_snapshot: the first algorithm's runs
                    snapshots +=
                        n * cells *
                        (static_cast<double>(sizeof(double) + sizeof(int) + sizeof(std::uint64_t)) +
                         snapshot_cell_text);
                    paths += n * path_cells * (static_cast<double>(sizeof(point)) + path_cell_text);
                }
            }
        }
    }
    const double largest_budget =
        s.episodes.empty()
            ? 0.0
            : static_cast<double>(*std::max_element(s.episodes.begin(), s.episodes.end()));
    // The other kinds of the plan: a sensitivity run per main run of the largest budget (its row
    // only: no curve, check or snapshot is kept, but while it trains a worker holds its checks,
    // one every greedy_stop.every episodes of the whole budget), and the robustness (map x slip
    // x policy) and adaptation (map x change) runs, a row each.
    const double sensitivity = s.budget_sensitivity && stops_early(s)
                                   ? static_cast<double>(maps.size()) *
                                         static_cast<double>(s.algorithms.size()) * per_budget
                                   : 0.0;
    const double protocol =
        static_cast<double>(maps.size()) *
        static_cast<double>(std::size(robustness_slips) * std::size(robustness_policies) +
                            std::size(adaptation_changes));
    runs += sensitivity + protocol;
    fixed += (sensitivity + protocol) *
             (static_cast<double>(sizeof(run_spec) + sizeof(run_result)) + run_row_text);
    if (sensitivity > 0.0 && s.greedy_stop.checks()) {
        checks += static_cast<double>(std::max(1u, threads)) *
                  (largest_budget / static_cast<double>(s.greedy_stop.every)) *
                  static_cast<double>(sizeof(greedy_check));
    }
    // A worker's Q-table (two for Double Q-learning) and, with the plateau rule, its last returns
    // (the trainer keeps at most 4 W of them, whatever the budget).
    const double tables =
        static_cast<double>(std::max(1u, threads)) * largest_map * 4.0 * sizeof(double) * 2.0;
    const double plateau =
        s.early_stop.enabled()
            ? static_cast<double>(std::max(1u, threads)) *
                  std::min(largest_budget, 4.0 * static_cast<double>(s.early_stop.window)) *
                  sizeof(double)
            : 0.0;
    study_cost cost;
    cost.runs = runs;
    cost.bytes = fixed + curves + checks + snapshots + paths + tables + plateau;
    // Name what asks for the most.
    const double top = std::max({fixed + curves, checks, snapshots + tables, paths, plateau});
    if (top == checks) {
        cost.cause = fmt::format("episodes up to {:.0f} with a greedy check every {}",
                                 largest_budget, s.greedy_stop.every);
    } else if (top == plateau) {
        cost.cause =
            fmt::format("early_stop keeping the last {} returns a worker", 4 * s.early_stop.window);
    } else if (top == paths) {
        cost.cause = fmt::format("max_steps {} (greedy paths kept per run)", s.max_steps);
    } else if (top == snapshots + tables) {
        cost.cause = fmt::format("maps of up to {:.0f} cells", largest_map);
    } else {
        cost.cause = fmt::format("{:.0f} runs", runs);
    }
    return cost;
}

} // namespace pathfinder::study
