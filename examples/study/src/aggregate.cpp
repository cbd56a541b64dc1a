// SPDX-License-Identifier: MIT
#include "aggregate.hpp"

namespace pathfinder::experiment {

std::size_t config_of(const study_data &d, const run_spec &r) noexcept {
    return r.index / static_cast<std::size_t>(d.settings.seeds);
}

std::vector<group_summary> summarise_configs(const study_data &d) {
    std::vector<group_summary> groups(d.runs.size() / static_cast<std::size_t>(d.settings.seeds));
    for (const auto &r : d.runs) {
        if (d.results[r.index].done) { groups[config_of(d, r)].add(d.results[r.index]); }
    }
    return groups;
}

mean_interval interval95(const std::vector<double> &values) {
    mean_interval m;
    m.mean = group_summary::mean_of(values);
    m.low = m.high = m.mean;
    if (values.size() < 2) { return m; }
    const double sd = stats::standard_deviation(values);
    if (!(sd > 0.0)) { return m; }
    stats::detail::t_interval(m.mean, sd / std::sqrt(static_cast<double>(values.size())),
                              static_cast<double>(values.size() - 1), stats::t_test_options{}, m.low, m.high);
    return m;
}

comparison compare(std::string scope, std::string map, std::string learner, std::size_t runs,
                                        const std::vector<double> &astar, const std::vector<double> &learned,
                                        double alpha) {
    comparison c;
    c.scope = std::move(scope);
    c.map = std::move(map);
    c.learner = std::move(learner);
    c.runs = runs;
    c.n = astar.size();
    c.mean_astar = group_summary::mean_of(astar);
    c.mean_learned = group_summary::mean_of(learned);
    if (c.n < 3) {
        c.note = "fewer than 3 successful pairs";
        return c;
    }
    if (c.n > stats::shapiro_wilk_max_n) {
        c.note = "more than 5000 pairs (Shapiro-Wilk's limit)";
        return c;
    }
    bool constant = true;
    for (std::size_t i = 1; i < c.n; ++i) { constant = constant && astar[i] - learned[i] == astar[0] - learned[0]; }
    if (constant) {
        c.note = fmt::format("every difference is {}: no test is defined", astar[0] - learned[0]);
        return c;
    }
    try {
        c.test = stats::compare_paired(astar, learned, alpha);
    } catch (const stats::stats_error &error) {
        c.note = error.what();
    }
    return c;
}

std::vector<comparison> comparisons(const study_data &d) {
    std::vector<comparison> out;
    const double alpha = d.settings.stats_alpha;
    const auto groups = summarise_configs(d);
    for (const algorithm a : d.settings.algorithms) {
        const std::string name{to_string(a)};
        for (std::size_t i = 0; i < d.runs.size(); i += static_cast<std::size_t>(d.settings.seeds)) {
            const run_spec &r = d.runs[i];
            if (r.learner != a) { continue; }
            const group_summary &g = groups[config_of(d, r)];
            comparison c = compare("config", d.maps[r.map].name, name, g.runs, g.optimal, g.steps, alpha);
            c.config = &r;
            out.push_back(std::move(c));
        }
        std::vector<double> map_astar, map_learned;
        std::size_t all_runs = 0;
        for (std::size_t m = 0; m < d.maps.size(); ++m) {
            const group_summary g = summarise(d, [&](const run_spec &r) { return r.map == m && r.learner == a; });
            all_runs += g.runs;
            out.push_back(compare("map", d.maps[m].name, name, g.runs, g.optimal, g.steps, alpha));
            if (!g.steps.empty()) {
                map_astar.push_back(static_cast<double>(d.maps[m].optimal_steps()));
                map_learned.push_back(g.mean_steps());
            }
        }
        comparison paper = compare("paper", "all", name, all_runs, map_astar, map_learned, alpha);
        paper.note = "one pair per map: A* steps vs the mean steps of the successful runs" +
                     (paper.note.empty() ? std::string{} : "; " + paper.note);
        out.push_back(std::move(paper));
        const group_summary g = summarise(d, [&](const run_spec &r) { return r.learner == a; });
        out.push_back(compare("all_runs", "all", name, g.runs, g.optimal, g.steps, alpha));
    }
    return out;
}

} // namespace pathfinder::experiment
