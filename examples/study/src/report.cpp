// SPDX-License-Identifier: MIT
#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aggregate.hpp"
#include "pathfinder/config/version.hpp"
#include "pathfinder/search/distance_field.hpp"
#include "results_file.hpp"
#include "schema.hpp"
#include "summary.hpp"
#include "tables.hpp"

namespace pathfinder::study {

namespace detail {

[[nodiscard]] const comparison *find_comparison(const std::vector<comparison> &rows,
                                                std::string_view scope, std::string_view learner,
                                                std::string_view map = "all") {
    for (const auto &c : rows) {
        if (c.scope == scope && c.learner == learner && c.map == map) { return &c; }
    }
    return nullptr;
}

} // namespace detail

std::string manifest_json(const study_data &d, const run_info &info) {
    const study_settings &s = d.settings;
    using json = nlohmann::ordered_json;
    json m = json::object();
    m["program"] = "pathfinder_study";
    m["pathfinder_version"] = PATHFINDER_VERSION_STRING;
    m["git_commit"] = info.git_commit ? json(*info.git_commit) : json(nullptr);
    m["command"] = info.command;
    m["threads"] = info.threads;
    // Milliseconds, as every time in the outputs; --no-timing writes 0.
    m["wall_seconds"] = std::round(info.wall_seconds * 1000.0) / 1000.0;
    m["shard"] = info.shard;
    m["complete"] = info.complete;
    m["timing_recorded"] = d.timing;
    m["runs_total"] = d.runs.size();
    m["runs_with_results"] = d.done();
    json settings = settings_json(s);
    // How the settings are used, in words, beside them.
    if (s.decay == epsilon_decay::exponential) {
        settings["epsilon_schedule_rule"] =
            "epsilon0 * exp(-kappa t), kappa = ln 2 / (episodes / 2)";
    }
    settings["seed_rule"] = "seed of seed index i = derive_seed(root_seed, i)";
    settings["reward_check"] = "value iteration on every map, reward model and gamma before any "
                               "run: the optimal policy from the start must reach the goal";
    m["settings"] = std::move(settings);
    json maps = json::array();
    for (std::size_t i = 0; i < d.maps.size(); ++i) {
        const study_map &map = d.maps[i];
        maps.push_back({{"name", map.name},
                        {"file", map.path},
                        {"width", map.cells.width()},
                        {"height", map.cells.height()},
                        {"walls", map.cells.size() - map.cells.passable_count()},
                        {"start", {map.start.x, map.start.y}},
                        {"goal", {map.goal.x, map.goal.y}},
                        {"optimal_steps", map.optimal_steps()},
                        {"astar_expansions", d.astar[i].expansions}});
    }
    m["maps"] = std::move(maps);
    json seeds = json::array();
    for (std::uint64_t i = 0; i < s.seeds; ++i) {
        seeds.push_back(run_seed(s.root_seed, i));
    }
    m["seed_values"] = std::move(seeds);
    m["files"] = info.files;
    // Invalid UTF-8 in a name (a map path, the command line) becomes U+FFFD, not an exception.
    return m.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

namespace {

/// The Setup item on the optimum of maps with hazards: A* treats them as impassable (what the
/// walk through them would take), and where no hazard-free path exists, value iteration's
/// optimum. Empty when no map has hazards.
std::string optimum_md(const study_data &d) {
    std::vector<const study_map *> hazardous;
    for (const study_map &m : d.maps) {
        if (m.has_hazards()) { hazardous.push_back(&m); }
    }
    if (hazardous.empty()) { return {}; }
    std::string o =
        "- Hazards: a hazard cell ends the episode or sends the agent back to the start, so no "
        "path of the "
        "environment crosses one; the optimum (A*, the planner baselines, every CSV's optimum) is "
        "the "
        "optimum of the environment as configured, over the cells without hazards: " +
        detail::join(
            hazardous,
            [](const study_map *m) {
                const std::int32_t through =
                    bfs_distances(m->cells, m->start)[m->cells.id(m->goal)];
                if (!m->optimum.hazard_free) {
                    return fmt::format(
                        "{} has no hazard-free path, so its optimum is value iteration's ({})",
                        m->name,
                        m->optimum.found ? fmt::format("{} steps", m->optimum.steps)
                                         : std::string{"the goal cannot be reached"});
                }
                return fmt::format("{} {} steps ({} through the hazards)", m->name,
                                   m->optimum.steps,
                                   through < 0 ? std::string{"no path"} : std::to_string(through));
            }) +
        ".\n";
    return o;
}

/// Table II beside the paper's: the greedy success rate per budget pooled as the paper pools
/// it, on every map and on the paper-like maps, with a verdict per row. Empty when no budget of
/// the study is one of the paper's.
std::string table2_against_paper_md(const study_data &d, const study_summary &sum) {
    std::string rows;
    for (const budget_point &p : sum.table2) {
        const auto *budget = std::find(std::begin(paper::table2_episodes),
                                       std::end(paper::table2_episodes), p.episodes);
        if (budget == std::end(paper::table2_episodes)) { continue; }
        const double paper_pct =
            paper::table2_success_pct[budget - std::begin(paper::table2_episodes)];
        const double low = 100.0 * p.success.low, high = 100.0 * p.success.high;
        const double ours = 100.0 * p.success.estimate;
        const std::string verdict =
            paper_pct >= low && paper_pct <= high
                ? std::string{"agrees (the paper's value is inside our interval)"}
                : fmt::format("ours {} by {:.1f} points", ours > paper_pct ? "higher" : "lower",
                              std::abs(ours - paper_pct));
        rows += fmt::format("| {} | {} | {} | {} | {:.1f} | {:.1f} [{:.1f}, {:.1f}] | {} | {} |\n",
                            to_string(p.learner), d.settings.reward_models[p.rewards].name,
                            p.family == "all" ? "every map" : "the three paper-like maps",
                            p.episodes, paper_pct, ours, low, high, p.g.runs, verdict);
    }
    if (rows.empty()) { return {}; }
    return "\n## Table II beside the paper's\n\n"
           "The paper's Table II: greedy success 78.4 / 88.7 / 94.5 / 100 % after 500 / 1000 / "
           "2000 / 5000 training episodes, pooled over its configurations. Ours, pooled the same "
           "way (every configuration and seed of a learner and reward model), on every map and "
           "on the three paper-like maps alone, with a Wilson 95 % interval over runs (runs of "
           "one map are not independent, so it is narrower than an interval over maps would be); "
           "the verdict says whether the paper's value lies inside it. The paper's own grid is "
           "`data/studies/paper.toml`.\n\n"
           "| algorithm | rewards | maps | episodes | paper % | ours % [Wilson 95 %] | runs | "
           "verdict |\n|---|---|---|---|---|---|---|---|\n" +
           rows;
}

} // namespace

std::string report_md(const study_data &d, const study_summary &sum,
                      const std::vector<figure_file> &figures, const run_info &info,
                      const std::string &findings) {
    const study_settings &s = d.settings;
    using detail::shortest;
    const auto shortest_text = [](double v) { return detail::shortest(v); };
    const auto pct = [](double v) {
        return std::isnan(v) ? std::string{"-"} : fmt::format("{:.2f} %", v);
    };
    const auto rate = [](const group_summary &g) { // a success rate with its Wilson 95 % interval
        if (g.runs == 0) { return std::string{"-"}; }
        const auto w = g.success_interval();
        return fmt::format("{:.1f} % [{:.1f}, {:.1f}]", 100.0 * w.estimate, 100.0 * w.low,
                           100.0 * w.high);
    };
    std::string o = "# " + s.name + ": report\n\n";
    o += "Generated by `pathfinder_study` (pathfinder " PATHFINDER_VERSION_STRING;
    o += info.git_commit ? ", commit " + info.git_commit->substr(0, 12) : std::string{};
    o += "). Every number below is computed from [runs.csv](runs.csv); the exact settings are in "
         "[manifest.json](manifest.json) and [study.toml](study.toml) (a study file that reruns "
         "this study).\n\n";
    o += "## Setup\n\n";
    o += fmt::format("- Maps: {}.\n", detail::join(d.maps, [](const study_map &m) {
                         return fmt::format("{} ({} x {}, {} walls, A* {} steps)", m.name,
                                            m.cells.width(), m.cells.height(),
                                            m.cells.size() - m.cells.passable_count(),
                                            m.optimal_steps());
                     }));
    const double terrain =
        s.reward_models.empty() ? 0.0 : s.reward_models.front().rewards.terrain_weight;
    const bool weighed =
        terrain > 0.0 && std::any_of(d.maps.begin(), d.maps.end(),
                                     [](const study_map &m) { return m.cells.weighted(); });
    o += "- Learners: " +
         detail::join(s.algorithms, [](algorithm a) { return std::string{to_string(a)}; }) +
         "; A* (4-connected, " +
         (weighed ? "a move into a cell of terrain cost c weighing 1 + " + shortest(terrain) +
                        " (c - 1) as the rewards weigh it"
                  : std::string{"unit costs"}) +
         ", Manhattan heuristic) as the optimum.\n";
    o += optimum_md(d);
    o += "- Grid: alpha {" + detail::join(s.alphas, shortest_text) + "} x gamma {" +
         detail::join(s.gammas, shortest_text) + "} x epsilon0 {" +
         detail::join(s.epsilons, shortest_text) + "} x episodes {" +
         detail::join(s.episodes, [](std::uint64_t e) { return std::to_string(e); }) + "}; " +
         std::to_string(s.seeds) + " seeds per configuration (root seed " +
         std::to_string(s.root_seed) + "); " + std::to_string(d.count(run_kind::main)) + " runs.\n";
    o += "- Epsilon: " + std::string{to_string(s.decay)} +
         (s.decay == epsilon_decay::exponential
              ? " decay, epsilon0 exp(-kappa t) with kappa = ln 2 / (episodes / 2)"
              : "") +
         "; at most " + std::to_string(s.max_steps) +
         " steps an episode; greedy evaluation (epsilon = 0) under the same cap.\n";
    o += "- Rewards (an axis): " +
         detail::join(s.reward_models,
                      [](const reward_model &m) {
                          return fmt::format("{} (goal {}, step {}, bump {} = step + {})", m.name,
                                             detail::shortest(m.rewards.goal),
                                             detail::shortest(m.rewards.step),
                                             detail::shortest(m.rewards.bump()),
                                             detail::shortest(m.rewards.bump_extra));
                      }) +
         "; Q-table initialised to {" + detail::join(s.q_inits, shortest_text) + "}; slip " +
         shortest(s.slip) +
         ". A bump is a step that did not move, so it costs at least a step. Before any run, value "
         "iteration checked "
         "that the optimal policy reaches the goal on every map under every reward model and "
         "gamma.\n";
    if (s.greedy_stop.checks()) {
        o += fmt::format(
            "- Greedy checks: every {} episodes one greedy rollout without learning; {}.\n",
            s.greedy_stop.every,
            s.greedy_stop.stops()
                ? fmt::format("training stops after {} consecutive checks that reached the "
                              "goal with the same steps",
                              s.greedy_stop.patience)
                : std::string{"they never stop training"});
    }
    if (s.early_stop.enabled()) {
        const group_summary &all = sum.all;
        o += fmt::format("- Reward-plateau stopping: after episode k >= max(2 x {0}, {1}) when the "
                         "mean return of the last {0} "
                         "episodes differs from that of the {0} before by at most {2} (under "
                         "`success` the training "
                         "success rate, under `cost` the mean episode length); a stopping rule "
                         "fired in {3} of {4} runs, "
                         "after {5:.0f} episodes on average.\n",
                         s.early_stop.window, s.early_stop.min_episodes,
                         shortest(s.early_stop.tolerance), all.stopped_early, all.runs,
                         all.runs == 0 ? 0.0 : all.mean_episodes_trained());
    } else {
        o += "- Reward-plateau stopping: off.\n";
    }
    if (!info.complete) {
        o += fmt::format(
            "\n**Incomplete:** only {} of {} runs have results; the numbers below cover those.\n",
            d.done(), d.runs.size());
    }

    if (!findings.empty()) { o += "\n" + findings; }
    o += "\n## Table I: success rate and path length per method\n\n";
    o += "Mean and SD of the greedy steps over the runs whose greedy policy reached the goal. The "
         "paper reports that "
         "Q-learning's paths are 5-10 % longer than A*'s; its per-map values are not available to "
         "us, so that claim is "
         "the column to compare with. Also in [summary.csv](summary.csv) and "
         "[table_summary.tex](table_summary.tex).\n\n";
    o += "| map | method | runs | success [Wilson 95 %] | mean steps | SD | longer than A* | paper "
         "|\n|---|---|---|---|---|---|---|---|\n";
    for (const auto &row : sum.table) {
        const group_summary &g = row.g;
        o += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", row.map,
                         row.method == "astar" ? "A*" : row.method, g.runs,
                         row.method == "astar" ? pct(g.success_pct()) : rate(g),
                         detail::md(g.mean_steps()), detail::md(g.sd_steps()), pct(g.pct_longer()),
                         row.method == "astar"        ? "optimal"
                         : row.method == "q-learning" ? "5-10 % longer"
                                                      : "-");
    }

    o += "\n## Table II: success rate by configuration\n\n";
    o += "All maps together (per map: [success_by_config.csv](success_by_config.csv)).\n\n";
    o += "| algorithm | rewards | q_init | alpha | gamma | epsilon0 | episodes | runs | success | "
         "mean episodes trained | longer than A* |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const pooled_config &p : sum.pooled) {
        const run_spec &c = *p.first;
        const group_summary &g = p.g;
        o += fmt::format(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", to_string(c.learner),
            s.reward_models[c.rewards].name, shortest(c.q_init), shortest(c.alpha),
            shortest(c.gamma), shortest(c.epsilon0), c.episodes, g.runs, rate(g),
            g.runs == 0 ? std::string{"-"} : fmt::format("{:.0f}", g.mean_episodes_trained()),
            pct(g.pct_longer()));
    }

    o += table2_against_paper_md(d, sum);

    o += "\n## The paper's paired comparison (a labelled reconstruction of its numbers)\n\n";
    o += "Differences are A* steps minus learned steps (the paper's sign). The paper's W = 0.964 "
         "(p = 0.6369), t = -2.0788 "
         "(p = 0.1732) and d = 1.20 are consistent only with three pairs (e.g. the differences -7, "
         "-3, -1 give W = 27/28, "
         "p = 0.636887, t = -2.078805 with df 2, p = 0.173189, d_z = -1.2002), i.e. one pair per "
         "map. We compute that "
         "comparison the same way. The column over every successful run is descriptive only: "
         "the runs of one map share the map, so they are not independent pairs and its p-value "
         "is no evidence (pseudo-replication). All comparisons: [stats.md](stats.md), "
         "[stats.csv](stats.csv).\n\n";
    o += "| quantity | paper | ours: one pair per map | ours: every successful run "
         "(descriptive) |\n|---|---|---|---|\n";
    std::vector<std::string> verdicts;
    for (std::size_t l = 0; l < s.algorithms.size(); ++l) {
        const std::string name{to_string(s.algorithms[l])};
        const comparison *per_map_c = detail::find_comparison(sum.comparisons, "paper", name);
        const comparison *all_c = detail::find_comparison(sum.comparisons, "all_runs", name);
        const auto cell = [](const comparison *c, auto field) -> std::string {
            if (c == nullptr) { return "-"; }
            if (!c->test) {
                return "not defined: " + c->note.substr(c->note.rfind(';') == std::string::npos
                                                            ? 0
                                                            : c->note.rfind(';') + 2);
            }
            return field(*c->test);
        };
        o += fmt::format("| {}: pairs | 3 (implied) | {} | {} |\n", name,
                         per_map_c ? per_map_c->n : 0, all_c ? all_c->n : 0);
        o += fmt::format("| {}: paths longer than A* | 5-10 % | {} | {} |\n", name,
                         per_map_c ? pct(per_map_c->pct_longer()) : "-",
                         all_c ? pct(all_c->pct_longer()) : "-");
        o +=
            fmt::format("| {}: Shapiro-Wilk W, p | 0.964, 0.6369 | {} | {} |\n", name,
                        cell(per_map_c,
                             [](const stats::paired_comparison &t) {
                                 return fmt::format("{:.4f}, {:.4g}", t.normality.w, t.normality.p);
                             }),
                        cell(all_c, [](const stats::paired_comparison &t) {
                            return fmt::format("{:.4f}, {:.4g}", t.normality.w, t.normality.p);
                        }));
        o += fmt::format("| {}: paired t, p | -2.0788, 0.1732 | {} | {} |\n", name,
                         cell(per_map_c,
                              [](const stats::paired_comparison &t) {
                                  return fmt::format("{:.4f}, {:.4g}", t.t_test.t, t.t_test.p);
                              }),
                         cell(all_c, [](const stats::paired_comparison &t) {
                             return fmt::format("{:.4f}, {:.4g}", t.t_test.t, t.t_test.p);
                         }));
        o += fmt::format("| {}: test chosen, p | paired t, 0.1732 | {} | {} |\n", name,
                         cell(per_map_c,
                              [](const stats::paired_comparison &t) {
                                  return fmt::format("{}, {:.4g}", stats::to_string(t.chosen), t.p);
                              }),
                         cell(all_c, [](const stats::paired_comparison &t) {
                             return fmt::format("{}, {:.4g}", stats::to_string(t.chosen), t.p);
                         }));
        o += fmt::format("| {}: Cohen's d (d_z) | 1.20 | {} | {} |\n", name,
                         cell(per_map_c,
                              [](const stats::paired_comparison &t) {
                                  return fmt::format("{:.3f}", t.effects.d_z);
                              }),
                         cell(all_c, [](const stats::paired_comparison &t) {
                             return fmt::format("{:.3f}", t.effects.d_z);
                         }));

        // What agrees and what does not, in words.
        const group_summary &g = sum.method(d.maps.size(), l);
        const double min_dev = g.min_deviation();
        verdicts.push_back(fmt::format(
            "{}: no successful learned path is shorter than A*'s (smallest deviation {}){}.", name,
            min_dev, min_dev < 0 ? " -- VIOLATED: a bug" : ", as it must be"));
        if (per_map_c != nullptr && per_map_c->test) {
            const auto &t = *per_map_c->test;
            const bool significant = t.p < s.stats_alpha;
            verdicts.push_back(fmt::format(
                "{}: the paper-style comparison (one pair per map, {} pairs) gives {} p = {:.4g}: "
                "{} at {}, {} the paper (p = 0.1732, not significant). Its d_z = {:.2f} against "
                "the paper's d = 1.20 (sign aside). Path lengths are judged by the excess of "
                "section 2, not by this test: with one pair per map it has little power, and "
                "pooling every run instead would treat the seeds of one map as independent.",
                name, per_map_c->n, stats::to_string(t.chosen), t.p,
                significant ? "significant" : "not significant", shortest(s.stats_alpha),
                significant ? "unlike" : "like", t.effects.d_z));
            const bool w_close = std::abs(t.normality.w - paper::shapiro_w) < 0.01;
            const bool ours_normal = t.normality.p >= s.stats_alpha;
            verdicts.push_back(fmt::format(
                "{}: Shapiro-Wilk on the {} per-map differences gives W = {:.4f} (p = {:.4g}) "
                "against the paper's W = 0.964 (p = 0.6369): {}; {}. The paired t = {:.4f} (df "
                "{}) is {} the paper's -2.0788.",
                name, per_map_c->n, t.normality.w, t.normality.p,
                w_close ? "close" : "not the same value",
                ours_normal ? "neither rejects normality"
                            : "the paper's does not reject normality, ours does",
                t.t_test.t, t.t_test.df,
                std::abs(t.t_test.t - paper::t) < 0.1 ? "close to" : "unlike"));
        } else if (per_map_c != nullptr) {
            verdicts.push_back(name + ": the paper-style comparison is not defined here (" +
                               per_map_c->note + ").");
        }
        if (per_map_c != nullptr && per_map_c->n != 3) {
            verdicts.push_back(fmt::format("{}: the paper's statistics imply 3 pairs; this study "
                                           "has {} map(s) with successes.",
                                           name, per_map_c->n));
        }
    }
    if (s.early_stop.enabled()) {
        const group_summary &all = sum.all;
        std::uint64_t smallest = 0;
        for (const std::uint64_t e : s.episodes) {
            smallest = smallest == 0 ? e : std::min(smallest, e);
        }
        const double mean_trained = all.runs == 0 ? 0.0 : all.mean_episodes_trained();
        if (mean_trained < static_cast<double>(smallest)) {
            verdicts.push_back(
                fmt::format("Early stopping ended training after {:.0f} episodes on average, fewer "
                            "than the smallest budget ({}), so the "
                            "episodes axis (Table II) changes little: a consequence of the plateau "
                            "rule with a success-only return. "
                            "Run with early_stop = off in a study file to see the budgets in full.",
                            mean_trained, smallest));
        }
    }
    o += "\n### What agrees and what does not\n\n";
    for (const std::string &v : longer_claim_verdicts(d, sum.quality)) {
        o += "- The paper's 5-10 % longer paths, " + v + " (section 2).\n";
    }
    for (const auto &v : verdicts) {
        o += "- " + v + "\n";
    }

    o += "\n## Figures\n\nEach SVG has the data behind it beside it as a pgfplots table (same "
         "name, `.dat`).\n\n";
    for (const auto &f : figures) {
        std::string dat = f.file.substr(0, f.file.rfind('.')) + ".dat";
        o += fmt::format("- [{}]({}) ([data]({})): {}\n", f.file, f.file, dat, f.caption);
    }
    o += "\n## Files\n\n"
         "- [runs.csv](runs.csv): one row per run (and per map for A*); "
         "[curves_by_run.csv](curves_by_run.csv): the "
         "learning-curve blocks of each run.\n"
         "- [curves.csv](curves.csv): learning curves over seeds; [summary.csv](summary.csv), "
         "[success_by_config.csv](success_by_config.csv), [table_summary.tex](table_summary.tex): "
         "Tables I and II.\n"
         "- [stats.csv](stats.csv), [stats.md](stats.md): the paired comparisons; "
         "[manifest.json](manifest.json): "
         "versions, settings, seeds, threads, wall time.\n";
    return o;
}

} // namespace pathfinder::study
