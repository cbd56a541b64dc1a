// SPDX-License-Identifier: MIT
#include "tables.hpp"

namespace pathfinder::experiment {

std::vector<detail::curve_point> config_curve(const study_data &d, const run_spec &first) {
    const std::uint64_t size = curve_block_size(first.episodes, d.settings.curve_points);
    std::vector<detail::curve_point> points;
    for (std::size_t b = 0;; ++b) {
        std::vector<double> returns, steps, success;
        for (std::uint64_t s = 0; s < d.settings.seeds; ++s) {
            const run_result &x = d.results[first.index + s];
            if (!x.done || b >= x.curve.size() || x.curve[b].episodes == 0) { continue; }
            const curve_block &c = x.curve[b];
            const auto n = static_cast<double>(c.episodes);
            returns.push_back(c.returns / n);
            steps.push_back(static_cast<double>(c.steps) / n);
            success.push_back(static_cast<double>(c.successes) / n);
        }
        if (returns.empty()) { break; }
        detail::curve_point p;
        p.first = b * size;
        p.last = std::min<std::uint64_t>((b + 1) * size, first.episodes) - 1;
        p.seeds = returns.size();
        p.returns = interval95(returns);
        p.steps = interval95(steps);
        p.success = group_summary::mean_of(success);
        points.push_back(p);
    }
    return points;
}

std::string curves_csv(const study_data &d) {
    std::string out = "map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,block,first_episode,last_episode,seeds,mean_return,"
                      "return_ci_low,return_ci_high,mean_steps,steps_ci_low,steps_ci_high,success_rate\n";
    for (std::size_t i = 0; i < d.runs.size(); i += static_cast<std::size_t>(d.settings.seeds)) {
        const run_spec &r = d.runs[i];
        const auto points = config_curve(d, r);
        for (std::size_t b = 0; b < points.size(); ++b) {
            const auto &p = points[b];
            fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", d.maps[r.map].name,
                           to_string(r.learner), detail::config_cells(d.settings, r), b, p.first, p.last, p.seeds,
                           detail::cell(p.returns.mean), detail::cell(p.returns.low), detail::cell(p.returns.high),
                           detail::cell(p.steps.mean), detail::cell(p.steps.low), detail::cell(p.steps.high),
                           detail::cell(p.success));
        }
    }
    return out;
}

std::vector<summary_row> summary_rows(const study_data &d) {
    std::vector<summary_row> rows;
    for (std::size_t m = 0; m <= d.maps.size(); ++m) {
        const bool all = m == d.maps.size();
        summary_row astar{all ? "all" : d.maps[m].name, "astar", {}};
        for (std::size_t k = 0; k < d.maps.size(); ++k) {
            if (!all && k != m) { continue; }
            run_result x;
            x.done = true;
            x.success = d.astar[k].found;
            x.steps = d.astar[k].steps;
            x.optimal_steps = d.maps[k].optimal_steps();
            astar.g.add(x);
        }
        rows.push_back(std::move(astar));
        for (const algorithm a : d.settings.algorithms) {
            rows.push_back(summary_row{all ? "all" : d.maps[m].name, std::string{to_string(a)},
                                       summarise(d, [&](const run_spec &r) { return r.learner == a && (all || r.map == m); })});
        }
    }
    return rows;
}

std::string summary_csv(const study_data &d) {
    std::string out = "map,method,runs,successes,success_pct,mean_steps,sd_steps,mean_optimal_steps,mean_deviation,pct_longer\n";
    for (const auto &row : summary_rows(d)) {
        const group_summary &g = row.g;
        fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{}\n", row.map, row.method, g.runs, g.successes,
                       detail::cell(g.success_pct()), detail::cell(g.mean_steps()), detail::cell(g.sd_steps()),
                       detail::cell(group_summary::mean_of(g.optimal)), detail::cell(g.mean_deviation()),
                       detail::cell(g.pct_longer()));
    }
    return out;
}

std::string success_by_config_csv(const study_data &d) {
    std::string out = "map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,runs,successes,success_pct,mean_steps,sd_steps,"
                      "mean_deviation,pct_longer,mean_episodes_trained,stopped_early_pct\n";
    const auto groups = summarise_configs(d);
    for (std::size_t i = 0; i < d.runs.size(); i += static_cast<std::size_t>(d.settings.seeds)) {
        const run_spec &r = d.runs[i];
        const group_summary &g = groups[config_of(d, r)];
        const double n = static_cast<double>(g.runs);
        fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{}\n", d.maps[r.map].name,
                       to_string(r.learner), detail::config_cells(d.settings, r), g.runs, g.successes, detail::cell(g.success_pct()),
                       detail::cell(g.mean_steps()), detail::cell(g.sd_steps()), detail::cell(g.mean_deviation()),
                       detail::cell(g.pct_longer()), detail::cell(g.runs == 0 ? NAN : g.episodes_trained / n),
                       detail::cell(g.runs == 0 ? NAN : 100.0 * static_cast<double>(g.stopped_early) / n));
    }
    return out;
}

std::string table_summary_tex(const study_data &d) {
    const auto tex = [](double v, int decimals) { return std::isnan(v) ? std::string{"--"} : fmt::format("{:.{}f}", v, decimals); };
    std::string out = "% Generated by pathfinder_study: Table I (success rate and greedy path length per method).\n"
                      "\\begin{table}[t]\n  \\centering\n"
                      "  \\caption{Success rate and greedy path length (successful runs) per map and method.}\n"
                      "  \\label{tab:summary}\n  \\begin{tabular}{llrrrrr}\n    \\toprule\n"
                      "    Map & Method & Runs & Success (\\%) & Mean steps & SD & Longer than A* (\\%) \\\\\n    \\midrule\n";
    std::string last_map;
    for (const auto &row : summary_rows(d)) {
        if (!last_map.empty() && row.map != last_map) { out += "    \\midrule\n"; }
        last_map = row.map;
        std::string map = row.map;
        for (std::size_t p = map.find('_'); p != std::string::npos; p = map.find('_', p + 2)) { map.replace(p, 1, "\\_"); }
        const group_summary &g = row.g;
        fmt::format_to(std::back_inserter(out), "    {} & {} & {} & {} & {} & {} & {} \\\\\n", map,
                       row.method == "astar" ? "A*" : row.method, g.runs, tex(g.success_pct(), 1), tex(g.mean_steps(), 2),
                       tex(g.sd_steps(), 2), tex(g.pct_longer(), 2));
    }
    out += "    \\bottomrule\n  \\end{tabular}\n\\end{table}\n";
    return out;
}

std::string stats_csv(const study_data &d, const std::vector<comparison> &rows) {
    std::string out = "scope,map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,runs,n,mean_astar,mean_learned,mean_diff,pct_longer,"
                      "shapiro_W,shapiro_p,test,p,t,df,t_p,wilcoxon_V,wilcoxon_p,d_z,ci_low,ci_high,note\n";
    for (const auto &c : rows) {
        const std::string config = c.config != nullptr ? detail::config_cells(d.settings, *c.config) : std::string{",,,,,"};
        fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},", c.scope, c.map, c.learner, config, c.runs,
                       c.n, detail::cell(c.mean_astar, 8), detail::cell(c.mean_learned, 8),
                       detail::cell(c.mean_astar - c.mean_learned, 8), detail::cell(c.pct_longer(), 6));
        if (c.test) {
            const auto &t = *c.test;
            fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},", detail::cell(t.normality.w, 8),
                           detail::cell(t.normality.p, 8), stats::to_string(t.chosen), detail::cell(t.p, 8),
                           detail::cell(t.t_test.t, 8), detail::cell(t.t_test.df, 8), detail::cell(t.t_test.p, 8),
                           detail::cell(t.wilcoxon.v, 8), detail::cell(t.wilcoxon.p, 8), detail::cell(t.effects.d_z, 8),
                           detail::cell(t.t_test.ci_low, 8), detail::cell(t.t_test.ci_high, 8));
        } else {
            out += ",,none,,,,,,,,,,"; // the 12 test columns, test = none
        }
        std::string note = c.note;
        for (auto &ch : note) { ch = ch == ',' ? ';' : ch; }
        out += note + "\n";
    }
    return out;
}

std::string stats_md(const study_data &d, const std::vector<comparison> &rows) {
    std::string out = "# Paired comparisons: A* against the learned greedy paths\n\n"
                      "Generated by pathfinder_study. Differences are A* steps minus learned steps (the paper's sign: "
                      "negative means the learned path is longer); only runs whose greedy policy reached the goal form "
                      "pairs. Procedure (`stats::compare_paired`): Shapiro-Wilk on the differences; the paired t-test if "
                      "normality is not rejected at alpha = " +
                      detail::shortest(d.settings.stats_alpha) +
                      ", else the Wilcoxon signed-rank test; Cohen's d_z always.\n\n";
    const std::string head = "| map | algorithm | pairs | A* steps | learned steps | % longer | Shapiro-Wilk W, p | test | d_z |\n"
                             "|---|---|---|---|---|---|---|---|---|\n";
    const auto section = [&](const char *title, const char *scope, const char *text) {
        out += std::string{"## "} + title + "\n\n" + text + "\n\n" + head;
        for (const auto &c : rows) {
            if (c.scope == scope) { out += detail::md_comparison(c, false); }
        }
        out += "\n";
    };
    section("The paper's global comparison", "paper",
            "One pair per map: A*'s steps against the learner's mean steps over its successful runs (three pairs for "
            "three maps, which is what the paper's W = 0.964, p = 0.6369, t = -2.0788, p = 0.1732, d = 1.20 imply).");
    section("All successful runs pooled", "all_runs", "One pair per successful run: its map's A* steps against its steps.");
    section("Per map", "map", "One pair per successful run of the map.");
    out += "## Per map and configuration\n\nOne pair per successful seed; configuration = alpha / gamma / epsilon0 / "
           "episodes.\n\n| map | algorithm | configuration | pairs | A* steps | learned steps | % longer | "
           "Shapiro-Wilk W, p | test | d_z |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto &c : rows) {
        if (c.scope == "config") { out += detail::md_comparison(c, true); }
    }
    return out;
}

} // namespace pathfinder::experiment
