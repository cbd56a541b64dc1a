// SPDX-License-Identifier: MIT
#include "figures.hpp"

#include "paper_figures.hpp"

#include <stdexcept>

namespace pathfinder::study {

namespace {

/// The configurations of map `m` with budget `budget`, in the summary's order.
std::vector<const config_group *> configs_of(const study_summary &sum, std::size_t m,
                                             std::uint64_t budget) {
    std::vector<const config_group *> out;
    for (const config_group &c : sum.configs) {
        if (c.first->map == m && c.first->episodes == budget) { out.push_back(&c); }
    }
    return out;
}

/// The configurations' learning curves grouped for a figure: the axes that differ among them
/// (`varies`), the axes that group them into panels (`grouping`: reward model, then learner,
/// alpha, gamma, epsilon0, q_init, added until no group holds more than four; none when they
/// all fit one chart) and the groups, each a list of indices into `configs`, in order.
struct curve_grouping {
    std::vector<std::vector<std::string>> parts{}; ///< config_parts of each configuration.
    std::vector<bool> varies{};   ///< Per axis: not the same in every configuration.
    std::vector<bool> grouping{}; ///< Per axis: one panel per value.
    std::vector<std::vector<std::size_t>> groups{}; ///< The panels' configurations.
};

/// The grouping of `configs` (curve_grouping).
curve_grouping group_curves(const study_settings &s,
                            const std::vector<const config_group *> &configs,
                            bool by_reward_model) {
    curve_grouping g;
    for (const config_group *c : configs) {
        g.parts.push_back(detail::config_parts(s, *c->first));
    }
    g.varies.assign(detail::config_axes, false);
    g.grouping.assign(detail::config_axes, false);
    for (std::size_t k = 0; k < detail::config_axes; ++k) {
        for (const auto &p : g.parts) {
            g.varies[k] = g.varies[k] || p[k] != g.parts.front()[k];
        }
    }
    const auto regroup = [&] {
        g.groups.clear();
        std::vector<std::string> keys;
        for (std::size_t i = 0; i < g.parts.size(); ++i) {
            const std::string key = detail::join_parts(g.parts[i], g.grouping, "\n");
            const auto at =
                static_cast<std::size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
            if (at == keys.size()) {
                keys.push_back(key);
                g.groups.emplace_back();
            }
            g.groups[at].push_back(i);
        }
    };
    // Returns of different reward models are different quantities: never on one axis.
    if (by_reward_model && g.varies[1]) { g.grouping[1] = true; }
    regroup();
    for (const std::size_t k : {std::size_t{1}, std::size_t{0}, std::size_t{3}, std::size_t{4},
                                std::size_t{5}, std::size_t{2}}) {
        const auto largest =
            std::max_element(g.groups.begin(), g.groups.end(),
                             [](const auto &a, const auto &b) { return a.size() < b.size(); });
        if (largest == g.groups.end() || largest->size() <= svg::max_series_per_panel) { break; }
        if (!g.varies[k]) { continue; }
        g.grouping[k] = true;
        regroup();
    }
    return g;
}

/// The learning curves (mean return or mean steps) of the configurations of map `m` with budget
/// `budget`; appends the .dat rows (panel, series, episode, mean, ci_low, ci_high, seeds).
std::string curve_figure(const study_data &d, const study_summary &sum, std::size_t m,
                         std::uint64_t budget, bool steps, std::vector<std::vector<double>> &rows) {
    const std::vector<const config_group *> configs = configs_of(sum, m, budget);
    const curve_grouping grouping = group_curves(d.settings, configs, !steps);
    // The axis ends where the longest-training configuration ended, not at the budget.
    std::uint64_t trained = 0;
    for (const config_group *c : configs) {
        trained = std::max(trained, c->most_episodes);
    }
    if (trained == 0) { trained = budget; }
    std::vector<bool> in_label(detail::config_axes);
    for (std::size_t k = 0; k < detail::config_axes; ++k) {
        in_label[k] = grouping.varies[k] && !grouping.grouping[k];
    }
    const bool any_label = std::find(in_label.begin(), in_label.end(), true) != in_label.end();
    std::vector<svg::line_chart> charts;
    std::size_t series_index = 0;
    for (std::size_t p = 0; p < grouping.groups.size(); ++p) {
        svg::line_chart chart;
        chart.x_label = "episode";
        chart.x_end = static_cast<double>(trained);
        // Bands in every panel: a panel whose curve stopped after a few blocks would otherwise
        // get error bars beside a panel with bands.
        chart.intervals = svg::interval_style::band;
        const std::string &model =
            d.settings.reward_models[configs[grouping.groups[p].front()]->first->rewards].name;
        chart.y_label = steps ? "steps" : "return (" + model + " rewards)";
        if (steps) {
            chart.y_min = 0.0;
            chart.references.push_back({fmt::format("A* optimum ({} steps)", d.astar[m].steps),
                                        static_cast<double>(d.astar[m].steps)});
        }
        chart.title = fmt::format("({}) {}", static_cast<char>('a' + p % 26),
                                  detail::join_parts(grouping.parts[grouping.groups[p].front()],
                                                     grouping.grouping, ", "));
        for (const std::size_t i : grouping.groups[p]) {
            const config_group &c = *configs[i];
            svg::series line;
            // What differs within the panel; when nothing does, the learner (the caption gives
            // the settings they share).
            line.label = any_label ? detail::join_parts(grouping.parts[i], in_label)
                                   : std::string{to_string(c.first->learner)};
            for (const curve_point &q : c.curve) {
                const double x = 0.5 * static_cast<double>(q.first + q.last) + 1.0;
                const mean_interval &v = steps ? q.steps : q.returns;
                line.x.push_back(x);
                line.y.push_back(v.mean);
                line.low.push_back(v.low);
                line.high.push_back(v.high);
                rows.push_back({static_cast<double>(p), static_cast<double>(series_index), x,
                                v.mean, v.low, v.high, static_cast<double>(q.seeds)});
            }
            if (c.most_episodes > 0 && c.most_episodes < budget) {
                line.stopped_at = static_cast<double>(c.most_episodes);
            }
            chart.lines.push_back(std::move(line));
            ++series_index;
        }
        charts.push_back(std::move(chart));
    }
    const std::string title = fmt::format(
        "{}: {} per training episode, budget {} episodes (mean over seeds, 95 % bootstrap band)",
        d.maps[m].name, steps ? "steps" : "return", budget);
    // The settings every configuration of the figure shares (learner, rewards, alpha, ...).
    std::vector<bool> shared(detail::config_axes);
    for (std::size_t k = 0; k < detail::config_axes; ++k) {
        shared[k] = !grouping.varies[k];
    }
    const std::string common =
        configs.empty() ? std::string{} : detail::join_parts(grouping.parts.front(), shared, ", ");
    const std::string caption = fmt::format(
        "Training episodes (exploring), not the greedy policy{}. Training ended by episode {}, "
        "the most any run trained{}, and the axis with it. A cross marks the last block of a "
        "configuration whose every "
        "seed stopped early. Bands: percentile bootstrap over the seeds, inside the range the "
        "values can take.",
        common.empty() ? "" : "; " + common, trained,
        trained < budget ? " (greedy early stopping)" : "");
    if (charts.size() == 1) {
        charts.front().title = title;
        charts.front().caption = caption;
        return svg::render(charts.front());
    }
    svg::line_panels panels;
    panels.title = title;
    panels.caption = caption;
    panels.panels = std::move(charts);
    panels.shared_axes = steps; // returns differ in scale between reward models
    return svg::render(panels);
}

/// Success against the budget: a panel per reward model and map family, a line per map size
/// (and learner), Wilson intervals; appends the .dat rows.
std::string success_figure(const study_data &d, const study_summary &sum,
                           std::vector<std::vector<double>> &rows) {
    const bool several_learners = d.settings.algorithms.size() > 1;
    std::vector<std::string> families;
    for (const budget_point &p : sum.by_budget) {
        if (std::find(families.begin(), families.end(), p.family) == families.end()) {
            families.push_back(p.family);
        }
    }
    svg::line_panels fig;
    fig.title = "Greedy success rate against the training budget, per reward model and map family "
                "(Wilson 95 %)";
    fig.columns = std::max<std::size_t>(1, std::min<std::size_t>(3, families.size()));
    fig.panel_width = 400;
    std::size_t series_index = 0;
    for (std::size_t w = 0; w < d.settings.reward_models.size(); ++w) {
        for (const std::string &family : families) {
            svg::line_chart panel;
            panel.title = fmt::format("({}) {} rewards, {} maps",
                                      static_cast<char>('a' + fig.panels.size() % 26),
                                      d.settings.reward_models[w].name, family);
            panel.x_label = "episodes (budget)";
            panel.y_label = "success (%)";
            panel.log_x = true;
            panel.y_min = 0.0;
            panel.y_max = 100.0;
            panel.y_margin = 0.04;
            for (std::size_t k = 0; k < sum.by_budget.size();) {
                const budget_point &first = sum.by_budget[k];
                std::size_t j = k;
                svg::series line;
                line.label = (several_learners ? std::string{to_string(first.learner)} + " "
                                               : std::string{}) +
                             first.size;
                const bool mine = first.rewards == w && first.family == family;
                for (;
                     j < sum.by_budget.size() && sum.by_budget[j].learner == first.learner &&
                     sum.by_budget[j].rewards == first.rewards &&
                     sum.by_budget[j].family == first.family && sum.by_budget[j].size == first.size;
                     ++j) {
                    const budget_point &p = sum.by_budget[j];
                    if (!mine || p.g.runs == 0) { continue; }
                    line.x.push_back(static_cast<double>(p.episodes));
                    line.y.push_back(100.0 * p.success.estimate);
                    line.low.push_back(100.0 * p.success.low);
                    line.high.push_back(100.0 * p.success.high);
                    rows.push_back({static_cast<double>(fig.panels.size()),
                                    static_cast<double>(series_index),
                                    static_cast<double>(p.episodes), 100.0 * p.success.estimate,
                                    100.0 * p.success.low, 100.0 * p.success.high,
                                    static_cast<double>(p.g.runs)});
                }
                k = j;
                if (!line.x.empty()) {
                    panel.lines.push_back(std::move(line));
                    ++series_index;
                }
            }
            if (!panel.lines.empty()) { fig.panels.push_back(std::move(panel)); }
        }
    }
    fig.caption = "Success of the final greedy policy, pooled over the maps of a family and size "
                  "and the other axes; "
                  "Wilson 95 % intervals with runs as trials (seeds and maps are not independent "
                  "trials, so they are "
                  "narrower than intervals over maps; see sample_complexity.csv).";
    return svg::render(fig);
}

} // namespace

// The box plots of greedy steps on `maps` after `budget` episodes: a panel per reward model, a
// box per map (and learner) over its successful runs (seeds and the other settings pooled),
// "successes/runs" under its name (with `drop` removed from the name), A*'s optimum as a dashed
// mark across it; appends the .dat rows (panel, group, steps, astar_steps). The caller titles it.
svg::box_panels detail::steps_boxes(const study_data &d, const study_summary &sum,
                                    const std::vector<std::size_t> &maps, std::uint64_t budget,
                                    const std::string &drop,
                                    std::vector<std::vector<double>> &rows) {
    const study_settings &s = d.settings;
    svg::box_panels fig;
    for (std::size_t w = 0; w < s.reward_models.size(); ++w) {
        svg::box_plot plot;
        plot.title = fmt::format("({}) {} rewards", static_cast<char>('a' + w % 26),
                                 s.reward_models[w].name);
        plot.y_label = "greedy steps";
        plot.reference_label = "A* optimum of the map";
        for (const std::size_t m : maps) {
            std::string name = d.maps[m].name;
            if (const auto at = drop.empty() ? std::string::npos : name.find(drop);
                at != std::string::npos) {
                name.erase(at, drop.size());
            }
            for (std::size_t l = 0; l < s.algorithms.size(); ++l) {
                svg::box_group box;
                box.reference = static_cast<double>(d.astar[m].steps);
                std::size_t runs = 0;
                for (const config_group &c : sum.configs) {
                    const run_spec &r = *c.first;
                    if (r.map == m && r.learner == s.algorithms[l] && r.rewards == w &&
                        r.episodes == budget) {
                        box.values.insert(box.values.end(), c.g.steps.begin(), c.g.steps.end());
                        runs += c.g.runs;
                    }
                }
                // The box's success share stands under its name: a path length means little
                // without how often there was a path.
                box.label =
                    (s.algorithms.size() > 1 ? std::string{to_string(s.algorithms[l])} + " " + name
                                             : name) +
                    fmt::format(" {}/{}", box.values.size(), runs);
                for (const double v : box.values) {
                    rows.push_back({static_cast<double>(w), static_cast<double>(plot.groups.size()),
                                    v, box.reference});
                }
                plot.groups.push_back(std::move(box));
            }
        }
        fig.panels.push_back(std::move(plot));
    }
    const auto boxes = maps.size() * s.algorithms.size();
    fig.panel_width = std::max(720, 80 * static_cast<int>(boxes) + 90);
    fig.panel_height = 340;
    fig.caption = "Each box: the greedy steps of the runs that reached the goal, over seeds and "
                  "the other settings of that reward model (alpha, gamma, epsilon0, q_init); "
                  "under its map, the runs that reached the goal of all its runs. The axis is "
                  "scaled to the whiskers; values beyond it are counted at the edge (their "
                  "values are in the .dat file).";
    return fig;
}

std::vector<figure_file> write_figures(const std::filesystem::path &out_dir, const study_data &d,
                                       const study_summary &sum) {
    const std::filesystem::path dir = out_dir / "figures";
    std::filesystem::create_directories(dir);
    // The paper's Fig. 2 and Fig. 3 counterparts first: the report's list starts with them.
    std::vector<figure_file> files = write_paper_figures(out_dir, d, sum);
    const study_settings &s = d.settings;

    // Learning curves for the two largest budgets.
    std::vector<std::uint64_t> budgets = s.episodes;
    std::sort(budgets.begin(), budgets.end());
    budgets.erase(std::unique(budgets.begin(), budgets.end()), budgets.end());
    budgets.erase(budgets.begin(), budgets.end() - static_cast<std::ptrdiff_t>(
                                                       std::min<std::size_t>(2, budgets.size())));
    for (const std::uint64_t budget : budgets) {
        for (std::size_t m = 0; m < d.maps.size(); ++m) {
            for (const bool steps : {false, true}) {
                std::vector<std::vector<double>> rows;
                const std::string picture = curve_figure(d, sum, m, budget, steps, rows);
                const std::string stem = fmt::format("curve_{}_{}_{}", steps ? "steps" : "return",
                                                     budget, d.maps[m].name);
                detail::write_figure(
                    dir, stem, picture,
                    {"panel", "series", "episode", "mean", "ci_low", "ci_high", "seeds"}, rows);
                files.push_back(
                    {"figures/" + stem + ".svg",
                     fmt::format("learning curve ({}) on {} with {} episodes; series numbered in "
                                 "legend order",
                                 steps ? "mean steps" : "mean return", d.maps[m].name, budget)});
            }
        }
    }

    // Success rate against the budget, per reward model, map family and size.
    {
        std::vector<std::vector<double>> rows;
        const std::string picture = success_figure(d, sum, rows);
        detail::write_figure(
            dir, "success_vs_episodes", picture,
            {"panel", "series", "episodes", "success_pct", "ci_low", "ci_high", "runs"}, rows);
        files.push_back({"figures/success_vs_episodes.svg",
                         "greedy success rate (%) against the episode budget with Wilson 95 % "
                         "intervals, a panel per "
                         "reward model and map family, a line per map size"});
    }

    std::vector<std::string> sizes;
    const auto size_of = [](const study_map &m) {
        return fmt::format("{}x{}", m.cells.width(), m.cells.height());
    };
    for (const study_map &m : d.maps) {
        if (std::find(sizes.begin(), sizes.end(), size_of(m)) == sizes.end()) {
            sizes.push_back(size_of(m));
        }
    }
    // Box plots of greedy steps at the largest budget: one figure per map size, one panel per
    // reward model, a box per map and learner, A*'s optimum as a dashed mark over each box.
    const std::uint64_t largest =
        s.episodes.empty() ? 0 : *std::max_element(s.episodes.begin(), s.episodes.end());
    for (const std::string &size : sizes) {
        std::vector<std::size_t> maps;
        for (std::size_t m = 0; m < d.maps.size(); ++m) {
            if (size_of(d.maps[m]) == size) { maps.push_back(m); }
        }
        std::vector<std::vector<double>> rows;
        // The title names the size: random_10x10_03 is labelled random_03.
        svg::box_panels fig = detail::steps_boxes(d, sum, maps, largest, "_" + size, rows);
        fig.title = fmt::format("Greedy path length on the {} maps after {} episodes: the "
                                "successful runs of each map against A*'s optimum",
                                size, largest);
        const std::string stem = "steps_box_" + size;
        detail::write_figure(dir, stem, svg::render(fig),
                             {"panel", "group", "steps", "astar_steps"}, rows);
        files.push_back({"figures/" + stem + ".svg",
                         fmt::format("box plot of greedy steps per {} map after {} episodes, a "
                                     "panel per reward model, A*'s optimum as a dashed mark",
                                     size, largest)});
    }

    // Heat map and paths of the best configuration, per map.
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        const run_spec *r = sum.best[m];
        if (r == nullptr) { continue; }
        const run_result &result = d.results[r->index];
        const policy_snapshot &snap = result.snapshot;
        if (snap.empty()) {
            throw std::runtime_error{"run " + run_key(s, *r) +
                                     " has no policy snapshot to draw (snapshots_by_run.csv)"};
        }
        const study_map &map = d.maps[m];
        const std::string what =
            fmt::format("{}, {} episodes, seed index {}", detail::config_label(s, *r), r->episodes,
                        r->seed_index);
        svg::heat_map heat;
        heat.title = fmt::format("{}: max_a Q and greedy actions ({})", map.name, what);
        heat.width = map.cells.width();
        heat.height = map.cells.height();
        heat.values = snap.max_q;
        heat.arrows = snap.arrows;
        heat.value_label = "max_a Q(s, a)";
        heat.start = map.start;
        heat.goal = map.goal;
        // Cells the run never visited in training keep q0 (often the goal's colour): grey,
        // outside the scale, from the run's visit counts.
        heat.visits = snap.visits;
        heat.unvisited_label = "never visited in training";
        std::vector<std::vector<double>> rows;
        for (std::int32_t y = 0; y < map.cells.height(); ++y) {
            for (std::int32_t x = 0; x < map.cells.width(); ++x) {
                const auto id =
                    static_cast<std::size_t>(y) * static_cast<std::size_t>(map.cells.width()) +
                    static_cast<std::size_t>(x);
                rows.push_back({static_cast<double>(x), static_cast<double>(y), snap.max_q[id],
                                static_cast<double>(snap.arrows[id]),
                                static_cast<double>(snap.visits[id])});
            }
        }
        detail::write_figure(dir, "q_heatmap_" + map.name, svg::render(heat),
                             {"x", "y", "max_q", "greedy_action", "visits"}, rows);
        files.push_back(
            {"figures/q_heatmap_" + map.name + ".svg",
             fmt::format("max_a Q per cell with greedy arrows on {} ({})", map.name, what)});

        svg::map_figure fig;
        fig.title = fmt::format("{}: A* ({} steps) and the learned greedy path ({} steps{})",
                                map.name, d.astar[m].steps, result.steps,
                                result.success ? "" : ", did not reach the goal");
        fig.map = &map.cells;
        fig.paths.push_back({"A*", d.astar[m].path, {}});
        fig.paths.push_back({std::string{to_string(r->learner)} + " greedy", snap.path, {}});
        fig.start = map.start;
        fig.goal = map.goal;
        rows.clear();
        for (std::size_t layer = 0; layer < fig.paths.size(); ++layer) {
            const auto &cells = fig.paths[layer].cells;
            for (std::size_t k = 0; k < cells.size(); ++k) {
                rows.push_back({static_cast<double>(layer), static_cast<double>(k),
                                static_cast<double>(cells[k].x), static_cast<double>(cells[k].y)});
            }
        }
        detail::write_figure(dir, "paths_" + map.name, svg::render(fig),
                             {"layer", "step", "x", "y"}, rows);
        files.push_back(
            {"figures/paths_" + map.name + ".svg",
             fmt::format("the learned greedy path (layer 1) over A*'s (layer 0) on {} ({})",
                         map.name, what)});
    }
    return files;
}

} // namespace pathfinder::study
