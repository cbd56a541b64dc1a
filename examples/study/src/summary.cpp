// SPDX-License-Identifier: MIT
#include "summary.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include <fmt/core.h>

namespace pathfinder::study {

namespace {

/// A configuration's identity without its map: learner, rewards, q_init, alpha, gamma,
/// epsilon0, episodes.
using pooled_key =
    std::tuple<algorithm, std::size_t, double, double, double, double, std::uint64_t>;
/// A configuration's identity: the map, then pooled_key's fields.
using config_key = std::tuple<std::size_t, pooled_key>;

pooled_key pooled_key_of(const run_spec &r) {
    return {r.learner, r.rewards, r.q_init, r.alpha, r.gamma, r.epsilon0, r.episodes};
}

config_key config_key_of(const run_spec &r) { return {r.map, pooled_key_of(r)}; }

/// The configurations of every run of `d` (with a result or not), ordered by their smallest run
/// index, each with its runs by seed index and the results of those that were run.
std::vector<config_group> group_configs(const study_data &d) {
    std::map<config_key, std::size_t> slot;
    std::vector<config_group> groups;
    for (const run_spec &r : d.runs) {
        if (r.kind != run_kind::main) { continue; }
        const auto found = slot.emplace(config_key_of(r), groups.size());
        if (found.second) { groups.emplace_back(); }
        groups[found.first->second].runs.push_back(&r);
    }
    for (config_group &c : groups) {
        std::sort(c.runs.begin(), c.runs.end(), [](const run_spec *a, const run_spec *b) {
            return a->seed_index < b->seed_index;
        });
        c.first = c.runs.front();
        for (const run_spec *r : c.runs) {
            if (!d.results[r->index].done) { continue; }
            c.g.add(d.results[r->index]);
            c.most_episodes = std::max(c.most_episodes, d.results[r->index].episodes_trained);
        }
    }
    const auto smallest = [](const config_group &c) {
        std::size_t i = c.runs.front()->index;
        for (const run_spec *r : c.runs) {
            i = std::min(i, r->index);
        }
        return i;
    };
    std::sort(groups.begin(), groups.end(), [&](const config_group &a, const config_group &b) {
        return smallest(a) < smallest(b);
    });
    return groups;
}

/// The learning curve of a configuration (config_group::curve).
std::vector<curve_point> config_curve(const study_data &d, const config_group &c) {
    const std::uint64_t size = curve_block_size(c.first->episodes, d.settings.curve_points);
    std::vector<curve_point> points;
    for (std::size_t b = 0;; ++b) {
        std::vector<double> returns, steps, success;
        for (const run_spec *r : c.runs) {
            const run_result &x = d.results[r->index];
            if (!x.done || b >= x.curve.size() || x.curve[b].episodes == 0) { continue; }
            const curve_block &block = x.curve[b];
            const auto n = static_cast<double>(block.episodes);
            returns.push_back(block.returns / n);
            steps.push_back(static_cast<double>(block.steps) / n);
            success.push_back(static_cast<double>(block.successes) / n);
        }
        if (returns.empty()) { break; }
        curve_point p;
        p.first = b * size;
        p.last = std::min<std::uint64_t>((b + 1) * size, c.first->episodes) - 1;
        p.seeds = returns.size();
        p.returns = bootstrap95(returns);
        p.steps = bootstrap95(steps);
        p.success = group_summary::mean_of(success);
        points.push_back(p);
    }
    return points;
}

/// Table I: per map (then all maps), A* then each learner.
std::vector<summary_row> table_rows(const study_data &d,
                                    const std::vector<const run_spec *> &by_index) {
    const std::size_t learners = d.settings.algorithms.size();
    std::vector<summary_row> rows;
    for (std::size_t m = 0; m <= d.maps.size(); ++m) {
        const bool all = m == d.maps.size();
        const std::string map = all ? std::string{"all"} : d.maps[m].name;
        summary_row astar{map, "astar", {}};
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
            rows.push_back(summary_row{map, std::string{to_string(a)}, {}});
        }
    }
    for (const run_spec *r : by_index) {
        const auto learner = static_cast<std::size_t>(
            std::find(d.settings.algorithms.begin(), d.settings.algorithms.end(), r->learner) -
            d.settings.algorithms.begin());
        if (learner == learners) { continue; }
        rows[r->map * (learners + 1) + 1 + learner].g.add(d.results[r->index]);
        rows[d.maps.size() * (learners + 1) + 1 + learner].g.add(d.results[r->index]);
    }
    return rows;
}

/// Table II: the configurations pooled over the maps, in the order of their first appearance.
std::vector<pooled_config> pool_configs(const study_data &d,
                                        const std::vector<config_group> &configs,
                                        const std::vector<const run_spec *> &by_index) {
    std::map<pooled_key, std::size_t> slot;
    std::vector<pooled_config> pooled;
    for (const config_group &c : configs) {
        if (slot.emplace(pooled_key_of(*c.first), pooled.size()).second) {
            pooled.push_back(pooled_config{c.first, {}});
        }
    }
    for (const run_spec *r : by_index) {
        pooled[slot.at(pooled_key_of(*r))].g.add(d.results[r->index]);
    }
    return pooled;
}

/// The comparisons of study_summary::comparisons, from the groups already summarised.
std::vector<comparison> compare_all(const study_data &d, const study_summary &s) {
    std::vector<comparison> out;
    const double alpha = d.settings.stats_alpha;
    for (std::size_t l = 0; l < d.settings.algorithms.size(); ++l) {
        const algorithm a = d.settings.algorithms[l];
        const std::string name{to_string(a)};
        for (const config_group &c : s.configs) {
            if (c.first->learner != a) { continue; }
            comparison x = compare("config", d.maps[c.first->map].name, name, c.g.runs, c.g.optimal,
                                   c.g.steps, alpha);
            x.config = c.first;
            out.push_back(std::move(x));
        }
        std::vector<double> map_astar, map_learned;
        std::size_t all_runs = 0;
        for (std::size_t m = 0; m < d.maps.size(); ++m) {
            const group_summary &g = s.method(m, l);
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
        const group_summary &g = s.method(d.maps.size(), l);
        out.push_back(compare("all_runs", "all", name, g.runs, g.optimal, g.steps, alpha));
    }
    return out;
}

/// The best run of map `m` (see summarise_study).
const run_spec *best_run(const study_data &d, const std::vector<config_group> &configs,
                         std::size_t m) {
    if (d.settings.algorithms.empty()) { return nullptr; }
    const auto deviation = [](const group_summary &g) {
        return g.steps.empty() ? std::numeric_limits<double>::infinity() : g.mean_deviation();
    };
    const config_group *best = nullptr;
    for (const config_group &c : configs) {
        if (c.first->map != m || c.first->learner != d.settings.algorithms.front() ||
            c.g.runs == 0) {
            continue;
        }
        if (best == nullptr || c.g.success_pct() > best->g.success_pct() ||
            (c.g.success_pct() == best->g.success_pct() && deviation(c.g) < deviation(best->g))) {
            best = &c;
        }
    }
    if (best == nullptr) { return nullptr; }
    const run_spec *pick = nullptr;
    for (const run_spec *r : best->runs) {
        const run_result &x = d.results[r->index];
        if (x.done && x.success && (pick == nullptr || x.steps < d.results[pick->index].steps)) {
            pick = r;
        }
    }
    return pick != nullptr ? pick : best->first;
}

/// Success against the budget: per learner, reward model, map family and size, budget
/// (ascending), with Wilson intervals.
std::vector<budget_point> by_budget(const study_data &d,
                                    const std::vector<const run_spec *> &by_index) {
    const std::vector<std::uint64_t> &budgets = d.budgets;
    const auto size_of = [](const study_map &m) {
        return fmt::format("{}x{}", m.cells.width(), m.cells.height());
    };
    std::vector<std::pair<std::string, std::string>> kinds; // (family, size), first appearance
    for (const study_map &m : d.maps) {
        const std::pair<std::string, std::string> k{map_family_of(m.name), size_of(m)};
        if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) { kinds.push_back(k); }
    }
    std::vector<budget_point> points;
    std::map<std::tuple<algorithm, std::size_t, std::pair<std::string, std::string>, std::uint64_t>,
             std::size_t>
        slot;
    for (const algorithm a : d.settings.algorithms) {
        for (std::size_t w = 0; w < d.settings.reward_models.size(); ++w) {
            for (const auto &k : kinds) {
                for (const std::uint64_t e : budgets) {
                    slot.emplace(std::make_tuple(a, w, k, e), points.size());
                    points.push_back(budget_point{a, w, k.first, k.second, e, {}, {}});
                }
            }
        }
    }
    for (const run_spec *r : by_index) {
        const study_map &m = d.maps[r->map];
        const auto found = slot.find(
            std::make_tuple(r->learner, r->rewards,
                            std::make_pair(map_family_of(m.name), size_of(m)), r->episodes));
        if (found != slot.end()) { points[found->second].g.add(d.results[r->index]); }
    }
    constexpr double missing = std::numeric_limits<double>::quiet_NaN();
    for (budget_point &p : points) {
        if (p.g.runs > 0) {
            p.success = p.g.success_interval();
        } else {
            p.success.estimate = p.success.low = p.success.high = missing;
        }
    }
    return points;
}

/// Table II's pooling: per learner, reward model, scope (every map, then the paper-like maps)
/// and budget, over every other axis, with Wilson intervals.
std::vector<budget_point> table2_points(const study_data &d,
                                        const std::vector<const run_spec *> &by_index) {
    const std::vector<std::uint64_t> &budgets = d.budgets;
    const bool has_paper_maps = std::any_of(d.maps.begin(), d.maps.end(), [](const study_map &m) {
        return map_family_of(m.name) == "paper";
    });
    std::vector<budget_point> points;
    for (const algorithm a : d.settings.algorithms) {
        for (std::size_t w = 0; w < d.settings.reward_models.size(); ++w) {
            for (const char *scope : {"all", "paper"}) {
                if (std::string_view{scope} == "paper" && !has_paper_maps) { continue; }
                for (const std::uint64_t e : budgets) {
                    budget_point p{a, w, scope, "all", e, {}, {}};
                    for (const run_spec *r : by_index) {
                        const bool in_scope =
                            p.family == "all" || map_family_of(d.maps[r->map].name) == p.family;
                        if (r->learner == a && r->rewards == w && r->episodes == e && in_scope) {
                            p.g.add(d.results[r->index]);
                        }
                    }
                    if (p.g.runs == 0) { continue; }
                    p.success = p.g.success_interval();
                    points.push_back(std::move(p));
                }
            }
        }
    }
    return points;
}

} // namespace

study_summary summarise_study(const study_data &d) {
    study_summary s;
    s.learners = d.settings.algorithms.size();
    for (const run_spec &r : d.runs) {
        if (!d.results[r.index].done) { continue; }
        switch (r.kind) {
        case run_kind::main:
            s.by_index.push_back(&r);
            break;
        case run_kind::robustness:
            s.robustness.push_back(d.results[r.index].robustness);
            break;
        case run_kind::adaptation:
            s.adaptation.push_back(d.results[r.index].adaptation);
            if (!d.timing) { s.adaptation.back().astar_us = 0.0; }
            break;
        default: // the sensitivity runs enter the findings' stop-rule rows
            break;
        }
    }
    std::sort(s.by_index.begin(), s.by_index.end(),
              [](const run_spec *a, const run_spec *b) { return a->index < b->index; });
    s.configs = group_configs(d);
    for (config_group &c : s.configs) {
        c.curve = config_curve(d, c);
    }
    s.table = table_rows(d, s.by_index);
    s.pooled = pool_configs(d, s.configs, s.by_index);
    s.comparisons = compare_all(d, s);
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        s.best.push_back(best_run(d, s.configs, m));
    }
    s.by_budget = by_budget(d, s.by_index);
    s.table2 = table2_points(d, s.by_index);
    for (const run_spec *r : s.by_index) {
        s.all.add(d.results[r->index]);
    }
    s.findings = compute_findings(d, s.by_index);
    s.quality = solution_quality(d, s.by_index);
    return s;
}

} // namespace pathfinder::study
