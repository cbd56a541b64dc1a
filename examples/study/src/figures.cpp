// SPDX-License-Identifier: MIT
#include "figures.hpp"

#include <stdexcept>

namespace pathfinder::experiment {

std::vector<figure_file> write_figures(const std::filesystem::path &out_dir, const study_data &d, const study_summary &sum) {
    const std::filesystem::path dir = out_dir / "figures";
    std::filesystem::create_directories(dir);
    std::vector<figure_file> files;
    const study_settings &s = d.settings;
    const bool several_learners = s.algorithms.size() > 1;

    // Learning curves for the two largest budgets.
    std::vector<std::uint64_t> budgets = s.episodes;
    std::sort(budgets.begin(), budgets.end());
    budgets.erase(budgets.begin(), budgets.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(2, budgets.size())));
    for (const std::uint64_t budget : budgets) {
        for (std::size_t m = 0; m < d.maps.size(); ++m) {
            for (const bool steps : {false, true}) {
                svg::line_chart chart;
                chart.title = fmt::format("{}: {} per episode, {} episodes (mean over seeds, 95 % interval)", d.maps[m].name,
                                          steps ? "steps" : "return", budget);
                chart.x_label = "episode";
                chart.y_label = steps ? "steps" : "return (1 = reached the goal)";
                std::vector<std::vector<double>> rows;
                std::size_t series_index = 0;
                for (const config_group &c : sum.configs) {
                    const run_spec &r = *c.first;
                    if (r.map != m || r.episodes != budget) { continue; }
                    svg::series line;
                    line.label = detail::config_label(r, several_learners);
                    for (const curve_point &p : c.curve) {
                        const double x = 0.5 * static_cast<double>(p.first + p.last) + 1.0;
                        const mean_interval &v = steps ? p.steps : p.returns;
                        line.x.push_back(x);
                        line.y.push_back(v.mean);
                        line.low.push_back(v.low);
                        line.high.push_back(v.high);
                        rows.push_back({static_cast<double>(series_index), x, v.mean, v.low, v.high, static_cast<double>(p.seeds)});
                    }
                    chart.lines.push_back(std::move(line));
                    ++series_index;
                }
                const std::string stem = fmt::format("curve_{}_{}_{}", steps ? "steps" : "return", budget, d.maps[m].name);
                detail::write_figure(dir, stem, svg::render(chart), {"series", "episode", "mean", "ci_low", "ci_high", "seeds"}, rows);
                files.push_back({"figures/" + stem + ".svg",
                                 fmt::format("learning curve ({}) on {} with {} episodes; series numbered in legend order",
                                             steps ? "mean steps" : "mean return", d.maps[m].name, budget)});
            }
        }
    }

    // Success rate against the budget, per map and learner.
    {
        svg::line_chart chart;
        chart.title = "Greedy success rate against the training budget (all configurations)";
        chart.x_label = "episodes (budget)";
        chart.y_label = "success (%)";
        chart.log_x = true;
        chart.y_min = 0.0;
        chart.y_max = 100.0;
        std::vector<std::vector<double>> rows;
        std::size_t series_index = 0;
        const std::size_t budgets_count = s.episodes.size();
        for (std::size_t k = 0; k < sum.by_budget.size(); k += budgets_count) {
            const budget_point &first = sum.by_budget[k];
            svg::series line;
            line.label = several_learners ? d.maps[first.map].name + " " + std::string{to_string(first.learner)} : d.maps[first.map].name;
            for (std::size_t j = k; j < k + budgets_count; ++j) {
                const budget_point &p = sum.by_budget[j];
                line.x.push_back(static_cast<double>(p.episodes));
                line.y.push_back(p.g.success_pct());
                rows.push_back({static_cast<double>(series_index), static_cast<double>(p.episodes), p.g.success_pct()});
            }
            chart.lines.push_back(std::move(line));
            ++series_index;
        }
        detail::write_figure(dir, "success_vs_episodes", svg::render(chart), {"series", "episodes", "success_pct"}, rows);
        files.push_back({"figures/success_vs_episodes.svg", "greedy success rate (%) against the episode budget, per map"});
    }

    // Box plot of greedy steps: A* and each learner, per map.
    {
        svg::box_plot plot;
        plot.title = "Greedy path length per map: A* and the learned policies (successful runs)";
        plot.y_label = "steps";
        std::vector<std::vector<double>> rows;
        for (std::size_t m = 0; m < d.maps.size(); ++m) {
            plot.groups.push_back({"A* " + d.maps[m].name, {static_cast<double>(d.astar[m].steps)}});
            rows.push_back({static_cast<double>(plot.groups.size() - 1), static_cast<double>(d.astar[m].steps)});
            for (std::size_t l = 0; l < s.algorithms.size(); ++l) {
                const group_summary &g = sum.method(m, l);
                plot.groups.push_back({std::string{to_string(s.algorithms[l])} + " " + d.maps[m].name, g.steps});
                for (const double v : g.steps) { rows.push_back({static_cast<double>(plot.groups.size() - 1), v}); }
            }
        }
        plot.width = std::max(720, 120 * static_cast<int>(plot.groups.size()));
        detail::write_figure(dir, "steps_box", svg::render(plot), {"group", "steps"}, rows);
        files.push_back({"figures/steps_box.svg", "box plot of greedy steps per map: A* (one value) and each learner's successful runs"});
    }

    // Heat map and paths of the best configuration, per map.
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        const run_spec *r = sum.best[m];
        if (r == nullptr) { continue; }
        const run_result &result = d.results[r->index];
        const policy_snapshot &snap = result.snapshot;
        if (snap.empty()) {
            throw std::runtime_error{"run " + run_key(s, *r) + " has no policy snapshot to draw (snapshots_by_run.csv)"};
        }
        const study_map &map = d.maps[m];
        const std::string what = fmt::format("{}, {} episodes, seed index {}", detail::config_label(*r, true), r->episodes, r->seed_index);
        svg::heat_map heat;
        heat.title = fmt::format("{}: max_a Q and greedy actions ({})", map.name, what);
        heat.width = map.cells.width();
        heat.height = map.cells.height();
        heat.values = snap.max_q;
        heat.arrows = snap.arrows;
        heat.value_label = "max_a Q(s, a)";
        std::vector<std::vector<double>> rows;
        for (std::int32_t y = 0; y < map.cells.height(); ++y) {
            for (std::int32_t x = 0; x < map.cells.width(); ++x) {
                const auto id = static_cast<std::size_t>(y) * static_cast<std::size_t>(map.cells.width()) + static_cast<std::size_t>(x);
                rows.push_back({static_cast<double>(x), static_cast<double>(y), snap.max_q[id], static_cast<double>(snap.arrows[id])});
            }
        }
        detail::write_figure(dir, "q_heatmap_" + map.name, svg::render(heat), {"x", "y", "max_q", "greedy_action"}, rows);
        files.push_back({"figures/q_heatmap_" + map.name + ".svg",
                         fmt::format("max_a Q per cell with greedy arrows on {} ({})", map.name, what)});

        svg::map_figure fig;
        fig.title = fmt::format("{}: A* ({} steps) and the learned greedy path ({} steps{})", map.name, d.astar[m].steps,
                                result.steps, result.success ? "" : ", did not reach the goal");
        fig.map = &map.cells;
        fig.paths.push_back({"A*", d.astar[m].path, {}});
        fig.paths.push_back({std::string{to_string(r->learner)} + " greedy", snap.path, {}});
        fig.start = map.start;
        fig.goal = map.goal;
        rows.clear();
        for (std::size_t layer = 0; layer < fig.paths.size(); ++layer) {
            const auto &cells = fig.paths[layer].cells;
            for (std::size_t k = 0; k < cells.size(); ++k) {
                rows.push_back({static_cast<double>(layer), static_cast<double>(k), static_cast<double>(cells[k].x), static_cast<double>(cells[k].y)});
            }
        }
        detail::write_figure(dir, "paths_" + map.name, svg::render(fig), {"layer", "step", "x", "y"}, rows);
        files.push_back({"figures/paths_" + map.name + ".svg",
                         fmt::format("the learned greedy path (layer 1) over A*'s (layer 0) on {} ({})", map.name, what)});
    }
    return files;
}

} // namespace pathfinder::experiment
