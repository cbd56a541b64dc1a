// SPDX-License-Identifier: MIT
#include "paper_figures.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "figures.hpp"
#include "settings.hpp"

namespace pathfinder::study {

namespace {

/// What the captions say of the mapping to the paper's figures.
constexpr const char *mapping_note =
    "the mapping rests on the paper's description of its figures, not on its image";

/// The budgets of Fig. 2: 2000 and 5000 when the study has both (the paper's), else its two
/// largest (or its one).
std::vector<std::uint64_t> fig2_budgets(const study_settings &s) {
    std::vector<std::uint64_t> budgets = s.episodes;
    std::sort(budgets.begin(), budgets.end());
    budgets.erase(std::unique(budgets.begin(), budgets.end()), budgets.end());
    const auto has = [&](std::uint64_t e) {
        return std::binary_search(budgets.begin(), budgets.end(), e);
    };
    if (has(2000) && has(5000)) { return {2000, 5000}; }
    budgets.erase(budgets.begin(), budgets.end() - static_cast<std::ptrdiff_t>(
                                                       std::min<std::size_t>(2, budgets.size())));
    return budgets;
}

/// The configuration Fig. 2 draws for map `m`, reward model `w` and `budget`: the first of the
/// summary's order with the first learner (so alpha, gamma, epsilon0 and q_init the first of
/// their lists); null when there is none.
const config_group *fig2_config(const study_data &d, const study_summary &sum, std::size_t m,
                                std::size_t w, std::uint64_t budget) {
    for (const config_group &c : sum.configs) {
        const run_spec &r = *c.first;
        if (r.map == m && r.rewards == w && r.episodes == budget &&
            r.learner == d.settings.algorithms.front()) {
            return &c;
        }
    }
    return nullptr;
}

/// Fig. 2's counterpart; appends its .dat rows (panel, series, episode, ratio, ci_low, ci_high,
/// seeds, optimum).
std::string fig2(const study_data &d, const study_summary &sum,
                 const std::vector<std::size_t> &maps, const std::vector<std::uint64_t> &budgets,
                 std::vector<std::vector<double>> &rows, std::string &settings_text) {
    const study_settings &s = d.settings;
    svg::line_panels fig;
    fig.columns = std::max<std::size_t>(1, budgets.size());
    fig.panel_width = 480;
    fig.panel_height = 360;
    // Each panel's x axis ends where its own training ended, so the panels keep their own
    // ranges; the vertical axes are made equal below, so the budgets compare.
    fig.shared_axes = false;
    double top = 1.0;
    std::size_t series_index = 0;
    for (std::size_t w = 0; w < s.reward_models.size(); ++w) {
        for (const std::uint64_t budget : budgets) {
            svg::line_chart panel;
            panel.title = fmt::format("({}) {} rewards, budget {} episodes",
                                      static_cast<char>('a' + fig.panels.size() % 26),
                                      s.reward_models[w].name, budget);
            panel.x_label = "training episode";
            panel.y_label = "steps / A* optimum";
            panel.y_min = 0.0;
            panel.references.push_back({"A* optimum (ratio 1)", 1.0});
            panel.intervals = svg::interval_style::band;
            std::uint64_t trained = 0;
            for (const std::size_t m : maps) {
                const config_group *c = fig2_config(d, sum, m, w, budget);
                if (c == nullptr || maps.size() > svg::max_series_per_panel) { continue; }
                if (settings_text.empty()) {
                    settings_text = fmt::format(
                        "{}, alpha {}, gamma {}, epsilon0 {}, q0 {}", to_string(c->first->learner),
                        detail::shortest(c->first->alpha), detail::shortest(c->first->gamma),
                        detail::shortest(c->first->epsilon0), detail::shortest(c->first->q_init));
                }
                const double optimum = static_cast<double>(d.astar[m].steps);
                svg::series line;
                line.label = d.maps[m].name + fmt::format(" (optimum {})", d.astar[m].steps);
                for (const curve_point &q : c->curve) {
                    const double x = 0.5 * static_cast<double>(q.first + q.last) + 1.0;
                    line.x.push_back(x);
                    line.y.push_back(q.steps.mean / optimum);
                    line.low.push_back(q.steps.low / optimum);
                    line.high.push_back(q.steps.high / optimum);
                    if (std::isfinite(line.high.back())) { top = std::max(top, line.high.back()); }
                    rows.push_back({static_cast<double>(fig.panels.size()),
                                    static_cast<double>(series_index), x, line.y.back(),
                                    line.low.back(), line.high.back(), static_cast<double>(q.seeds),
                                    optimum});
                }
                if (c->most_episodes > 0 && c->most_episodes < budget) {
                    line.stopped_at = static_cast<double>(c->most_episodes);
                }
                trained = std::max(trained, c->most_episodes);
                panel.lines.push_back(std::move(line));
                ++series_index;
            }
            panel.x_end = static_cast<double>(trained == 0 ? budget : trained);
            if (!panel.lines.empty()) { fig.panels.push_back(std::move(panel)); }
        }
    }
    for (svg::line_chart &panel : fig.panels) {
        panel.y_max = top;
    }
    std::string budget_text;
    for (std::size_t k = 0; k < budgets.size(); ++k) {
        budget_text += (k == 0 ? "" : " and ") + std::to_string(budgets[k]);
    }
    fig.title = fmt::format(
        "Counterpart of the paper's Fig. 2: learning curves for {} episodes "
        "on the {} maps (mean over seeds, 95 % bootstrap band)",
        budget_text, map_family_of(d.maps[maps.front()].name) == "paper" ? "paper-like" : "first");
    fig.caption = fmt::format(
        "Steps of each training episode (exploring, not the greedy policy) over the map's A* "
        "optimum; {}. Each panel's axis ends where its training ended (greedy early stopping "
        "ends a budget early: a cross marks a curve whose every seed had stopped). The paper's "
        "Fig. 2 shows learning curves for 2000 and 5000 episodes; {}.",
        settings_text, mapping_note);
    return svg::render(fig);
}

} // namespace

std::vector<std::size_t> paper_figure_maps(const study_data &d) {
    std::vector<std::size_t> maps;
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        if (map_family_of(d.maps[m].name) == "paper") { maps.push_back(m); }
    }
    if (!maps.empty()) {
        if (maps.size() > svg::max_series_per_panel) { maps.resize(svg::max_series_per_panel); }
        return maps;
    }
    std::vector<std::string> sizes;
    for (std::size_t m = 0; m < d.maps.size() && maps.size() < svg::max_series_per_panel; ++m) {
        const std::string size =
            fmt::format("{}x{}", d.maps[m].cells.width(), d.maps[m].cells.height());
        if (std::find(sizes.begin(), sizes.end(), size) == sizes.end()) {
            sizes.push_back(size);
            maps.push_back(m);
        }
    }
    return maps;
}

std::vector<figure_file> write_paper_figures(const std::filesystem::path &out_dir,
                                             const study_data &d, const study_summary &sum) {
    const std::filesystem::path dir = out_dir / "figures";
    std::filesystem::create_directories(dir);
    std::vector<figure_file> files;
    const std::vector<std::size_t> maps = paper_figure_maps(d);
    const study_settings &s = d.settings;
    if (maps.empty() || s.episodes.empty() || s.algorithms.empty()) { return files; }
    const bool paper_maps = map_family_of(d.maps[maps.front()].name) == "paper";
    std::string map_names;
    for (std::size_t k = 0; k < maps.size(); ++k) {
        map_names += (k == 0 ? "" : ", ") + d.maps[maps[k]].name;
    }

    {
        std::vector<std::vector<double>> rows;
        std::string settings_text;
        const std::vector<std::uint64_t> budgets = fig2_budgets(s);
        const std::string picture = fig2(d, sum, maps, budgets, rows, settings_text);
        detail::write_figure(
            dir, "paper_fig2_learning_curves", picture,
            {"panel", "series", "episode", "ratio", "ci_low", "ci_high", "seeds", "optimum"}, rows);
        files.push_back(
            {"figures/paper_fig2_learning_curves.svg",
             fmt::format("counterpart of the paper's Fig. 2 (learning curves for 2000 and 5000 "
                         "episodes; {}): steps per training episode over the A* optimum on {}, a "
                         "panel per reward model and budget ({}), the axes ending where training "
                         "ended",
                         mapping_note, map_names, settings_text)});
    }
    {
        const std::uint64_t largest = *std::max_element(s.episodes.begin(), s.episodes.end());
        std::vector<std::vector<double>> rows;
        svg::box_panels fig = detail::steps_boxes(d, sum, maps, largest, "", rows);
        fig.title = fmt::format("Counterpart of the paper's Fig. 3: greedy steps of {} against "
                                "A*'s optimum on the {} maps after {} episodes",
                                s.algorithms.size() == 1 ? std::string{to_string(s.algorithms[0])}
                                                         : std::string{"the learners"},
                                paper_maps ? "paper-like" : "first", largest);
        fig.caption += std::string{" The paper's Fig. 3 is a box plot of steps for Q-learning "
                                   "and A*; "} +
                       mapping_note + ".";
        detail::write_figure(dir, "paper_fig3_steps", svg::render(fig),
                             {"panel", "group", "steps", "astar_steps"}, rows);
        files.push_back(
            {"figures/paper_fig3_steps.svg",
             fmt::format("counterpart of the paper's Fig. 3 (a box plot of steps for Q-learning "
                         "and A*; {}): greedy steps of the successful runs on {} after {} "
                         "episodes, a panel per reward model, A*'s optimum as a dashed mark, the "
                         "successes under each map",
                         mapping_note, map_names, largest)});
    }
    return files;
}

} // namespace pathfinder::study
