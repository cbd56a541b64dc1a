// SPDX-License-Identifier: MIT
#include "question_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "pathfinder/stats/proportion.hpp"
#include "figures.hpp"
#include "svg/line_chart.hpp"

namespace pathfinder::experiment {

std::vector<figure_file> write_question_figures(const std::filesystem::path &out_dir, const study_data &d,
                                                const study_findings &f, const std::vector<robustness_row> &robust) {
    const std::filesystem::path dir = out_dir / "figures";
    std::filesystem::create_directories(dir);
    std::vector<figure_file> files;
    const auto &models = d.settings.reward_models;
    if (d.settings.episodes.empty()) { return files; }
    const std::uint64_t budget = *std::max_element(d.settings.episodes.begin(), d.settings.episodes.end());
    std::vector<std::string> sizes;
    for (const auto &r : f.complexity) {
        if (std::find(sizes.begin(), sizes.end(), r.key.size) == sizes.end()) { sizes.push_back(r.key.size); }
    }
    for (std::size_t k = 0; k < models.size(); ++k) {
        // Convergence: greedy success of the periodic checks against the episodes trained, largest budget.
        svg::line_chart chart;
        chart.title = fmt::format("Convergence, {} rewards, {} episodes: greedy success per map size", models[k].name, budget);
        chart.x_label = "episodes trained";
        chart.y_label = "greedy success (95 % CI over maps)";
        chart.y_min = 0.0;
        chart.y_max = 1.0;
        std::vector<std::vector<double>> rows;
        for (std::size_t z = 0; z < sizes.size() && z < 4; ++z) {
            svg::series line;
            line.label = sizes[z];
            for (const auto &v : f.convergence) {
                if (v.key.rewards != k || v.key.episodes != budget || v.key.size != sizes[z]) { continue; }
                line.x.push_back(static_cast<double>(v.episode));
                line.y.push_back(v.success.value.mean);
                line.low.push_back(v.success.value.low);
                line.high.push_back(v.success.value.high);
                rows.push_back({static_cast<double>(z), static_cast<double>(v.episode), v.success.value.mean,
                                v.success.value.low, v.success.value.high, static_cast<double>(v.stopped)});
            }
            chart.lines.push_back(std::move(line));
        }
        const std::string stem = "convergence_" + models[k].name;
        detail::write_figure(dir, stem, svg::render(chart), {"series", "episode", "mean", "ci_low", "ci_high", "stopped"}, rows);
        files.push_back({"figures/" + stem + ".svg",
                         fmt::format("greedy success of the periodic checks against episodes trained ({} rewards, {} "
                                     "episodes); runs stopped early keep their last check (column stopped)",
                                     models[k].name, budget)});

        // Sample complexity: episodes to a greedy optimal path against the budget.
        svg::line_chart sc;
        sc.title = fmt::format("Sample complexity, {} rewards: episodes to a greedy optimal path", models[k].name);
        sc.x_label = "training budget (episodes)";
        sc.y_label = "episodes to optimal (censored at the budget)";
        sc.log_x = true;
        rows.clear();
        for (std::size_t z = 0; z < sizes.size() && z < 4; ++z) {
            svg::series line;
            line.label = sizes[z];
            for (const auto &r : f.complexity) {
                if (r.key.rewards != k || r.key.size != sizes[z]) { continue; }
                line.x.push_back(static_cast<double>(r.key.episodes));
                line.y.push_back(r.to_optimal.value.mean);
                line.low.push_back(r.to_optimal.value.low);
                line.high.push_back(r.to_optimal.value.high);
                rows.push_back({static_cast<double>(z), static_cast<double>(r.key.episodes), r.to_optimal.value.mean,
                                r.to_optimal.value.low, r.to_optimal.value.high, static_cast<double>(r.to_optimal_censored)});
            }
            sc.lines.push_back(std::move(line));
        }
        const std::string sc_stem = "sample_complexity_" + models[k].name;
        detail::write_figure(dir, sc_stem, svg::render(sc), {"series", "budget", "mean", "ci_low", "ci_high", "censored"}, rows);
        files.push_back({"figures/" + sc_stem + ".svg",
                         fmt::format("episodes to a greedy optimal path per map size ({} rewards), 95 % CI over maps; "
                                     "censored runs count with the episodes they trained",
                                     models[k].name)});
    }

    // Robustness: success and steps / optimum against slip, one line per policy.
    if (!robust.empty()) {
        svg::line_chart success, steps;
        success.title = "Robustness: success under slip per policy (Wilson 95 %, all maps)";
        success.x_label = "slip probability";
        success.y_label = "success rate";
        success.y_min = 0.0;
        success.y_max = 1.0;
        steps.title = "Robustness: steps of successful executions / A* optimum";
        steps.x_label = "slip probability";
        steps.y_label = "mean steps / optimum (over maps)";
        std::vector<std::vector<double>> rows_success, rows_steps;
        for (std::size_t p = 0; p < std::size(robustness_policies); ++p) {
            svg::series a, b;
            a.label = b.label = robustness_policies[p];
            for (const double slip : robustness_slips) {
                std::size_t n = 0, good = 0, maps = 0;
                double ratio = 0.0;
                for (const auto &r : robust) {
                    if (r.policy != p || r.slip != slip) { continue; }
                    n += r.runs;
                    good += r.successes;
                    if (!std::isnan(r.mean_steps)) {
                        ratio += r.mean_steps / d.maps[r.map].optimal_steps();
                        ++maps;
                    }
                }
                if (n == 0) { continue; }
                const auto w = stats::wilson_interval(good, n);
                a.x.push_back(slip);
                a.y.push_back(w.estimate);
                a.low.push_back(w.low);
                a.high.push_back(w.high);
                rows_success.push_back({static_cast<double>(p), slip, w.estimate, w.low, w.high});
                if (maps > 0) {
                    b.x.push_back(slip);
                    b.y.push_back(ratio / static_cast<double>(maps));
                    rows_steps.push_back({static_cast<double>(p), slip, ratio / static_cast<double>(maps)});
                }
            }
            success.lines.push_back(std::move(a));
            steps.lines.push_back(std::move(b));
        }
        svg::series reference; // the A* optimum as a reference line
        reference.label = "A* optimum";
        for (const double slip : robustness_slips) {
            reference.x.push_back(slip);
            reference.y.push_back(1.0);
        }
        steps.lines.push_back(std::move(reference));
        detail::write_figure(dir, "robustness_success", svg::render(success), {"policy", "slip", "rate", "ci_low", "ci_high"},
                             rows_success);
        files.push_back({"figures/robustness_success.svg",
                         "success under slip of the learned policy, A* open loop, A* replanning and the VI optimum"});
        detail::write_figure(dir, "robustness_steps", svg::render(steps), {"policy", "slip", "ratio"}, rows_steps);
        files.push_back({"figures/robustness_steps.svg",
                         "mean steps of successful executions relative to the A* optimum (reference line at 1)"});
    }
    return files;
}

} // namespace pathfinder::experiment
