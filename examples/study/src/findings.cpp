// SPDX-License-Identifier: MIT
#include "findings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <fmt/core.h>

#include "cells.hpp"
#include "pathfinder/stats/proportion.hpp"

namespace pathfinder::study {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string size_of(const study_map &m) {
    return fmt::format("{}x{}", m.cells.width(), m.cells.height());
}

/// The map sizes in the order they first appear among the maps.
std::vector<std::string> sizes_in_order(const study_data &d) {
    std::vector<std::string> sizes;
    for (const auto &m : d.maps) {
        const std::string s = size_of(m);
        if (std::find(sizes.begin(), sizes.end(), s) == sizes.end()) { sizes.push_back(s); }
    }
    return sizes;
}

/// Per-map sums of one group.
struct map_sums {
    std::size_t runs{0}, successes{0}, optimal{0}, excess_n{0};
    double to_success{0.0}, to_optimal{0.0}, excess{0.0}, trained{0.0}, coverage{0.0},
        coverage_excess{0.0};
};

/// The per-map value `value(sums)` of every map with `keep(sums)`, NaN for the others.
template<typename Keep, typename Value>
std::vector<double> per_map(const std::vector<map_sums> &sums, Keep keep, Value value) {
    std::vector<double> out;
    for (const auto &s : sums) {
        out.push_back(s.runs > 0 && keep(s) ? value(s) : nan);
    }
    return out;
}

/// A mean over maps as three CSV cells: mean, low, high.
std::string cells(const over_maps &v) {
    return detail::cell(v.value.mean) + ',' + detail::cell(v.value.low) + ',' +
           detail::cell(v.value.high);
}

/// "m [l, h]" with `digits` decimals, "-" when undefined.
std::string shown(const over_maps &v, int digits = 1, double scale = 1.0) {
    if (v.maps == 0 || std::isnan(v.value.mean)) { return "-"; }
    return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", scale * v.value.mean, digits,
                       scale * v.value.low, digits, scale * v.value.high, digits);
}

/// A Kaplan-Meier median for the report: "m [low, high]", "not reached" when fewer than half the
/// runs got there, a bound beyond the data as `beyond` ("-" in Markdown, "--" in LaTeX).
std::string km_shown(const stats::kaplan_meier_result &k, const char *beyond = "-") {
    if (std::isnan(k.median)) { return "not reached"; }
    const auto bound = [beyond](double v) {
        return std::isnan(v) ? std::string{beyond} : fmt::format("{:.0f}", v);
    };
    return fmt::format("{:.0f} [{}, {}]", k.median, bound(k.median_low), bound(k.median_high));
}

/// True when the run belongs to the group.
bool in_group(const study_data &d, const run_spec &r, const group_key &k) {
    return r.rewards == k.rewards && r.episodes == k.episodes && size_of(d.maps[r.map]) == k.size;
}

/// The groups in their order: sizes, then reward models, then budgets.
std::vector<group_key> groups_of(const study_data &d) {
    std::vector<group_key> keys;
    for (const std::string &size : sizes_in_order(d)) {
        for (std::size_t k = 0; k < d.settings.reward_models.size(); ++k) {
            for (const std::uint64_t e : d.settings.episodes) {
                keys.push_back(group_key{size, k, e});
            }
        }
    }
    return keys;
}

/// The greedy check of `x` in force after `episode` episodes: the last check at or before it;
/// null before the first.
const greedy_check *check_at(const run_result &x, std::uint64_t episode) {
    const greedy_check *found = nullptr;
    for (const auto &c : x.checks) {
        if (c.episode > episode) { break; }
        found = &c;
    }
    return found;
}

/// The stop rule's rows (study_findings::stop_rule): per size, then all sizes, and reward
/// model, the main runs of the largest budget paired with their sensitivity runs.
std::vector<stop_rule_row> stop_rule_rows(const study_data &d) {
    std::unordered_map<std::string, std::size_t> main_of; // main_key -> main run index
    for (const run_spec &r : d.runs) {
        if (r.kind == run_kind::main && r.episodes == d.largest_budget) {
            main_of.emplace(main_key(d.settings, r), r.index);
        }
    }
    std::vector<std::string> sizes = sizes_in_order(d);
    sizes.emplace_back("all");
    std::vector<stop_rule_row> rows;
    for (const std::string &size : sizes) {
        for (std::size_t k = 0; k < d.settings.reward_models.size(); ++k) {
            stop_rule_row row;
            row.size = size;
            row.rewards = k;
            row.episodes = d.largest_budget;
            double early_excess = 0.0, full_excess = 0.0, trained = 0.0;
            for (const run_spec &full : d.runs) {
                if (full.kind != run_kind::sensitivity || full.rewards != k ||
                    (size != "all" && size_of(d.maps[full.map]) != size)) {
                    continue;
                }
                const auto it = main_of.find(main_key(d.settings, full));
                if (it == main_of.end()) { continue; }
                const run_result &x = d.results[it->second], &y = d.results[full.index];
                if (!x.done || !y.done) { continue; }
                const auto optimal = static_cast<std::uint32_t>(x.optimal_steps);
                const bool x_optimal = x.success && x.steps == optimal;
                const bool y_optimal = y.success && y.steps == optimal;
                ++row.pairs;
                trained += static_cast<double>(x.episodes_trained);
                row.early_success += x.success ? 1 : 0;
                row.early_optimal += x_optimal ? 1 : 0;
                row.full_success += y.success ? 1 : 0;
                row.full_optimal += y_optimal ? 1 : 0;
                if (x.success) { early_excess += static_cast<double>(x.steps) / optimal - 1.0; }
                if (y.success) { full_excess += static_cast<double>(y.steps) / optimal - 1.0; }
                if (!x.stopped_early) { continue; }
                ++row.stopped;
                row.stopped_failed += x.success ? 0 : 1;
                row.lost_on += x_optimal && !y_optimal ? 1 : 0;
                if (x.success && !x_optimal) {
                    ++row.stopped_longer;
                    row.found_on += y_optimal ? 1 : 0;
                }
            }
            if (row.pairs == 0) { continue; }
            const auto rate = [](std::size_t hits, std::size_t n) {
                if (n > 0) { return stats::wilson_interval(hits, n); }
                stats::proportion_interval none;
                none.estimate = none.low = none.high = nan;
                return none;
            };
            row.false_stop = rate(row.stopped_longer, row.stopped);
            row.found_on_rate = rate(row.found_on, row.stopped_longer);
            row.early_excess = row.early_success == 0
                                   ? nan
                                   : early_excess / static_cast<double>(row.early_success);
            row.full_excess =
                row.full_success == 0 ? nan : full_excess / static_cast<double>(row.full_success);
            row.early_episodes = trained / static_cast<double>(row.pairs);
            rows.push_back(std::move(row));
        }
    }
    return rows;
}

} // namespace

over_maps mean_over_maps(const std::vector<double> &values) {
    std::vector<double> defined;
    for (const double v : values) {
        if (!std::isnan(v)) { defined.push_back(v); }
    }
    over_maps out;
    out.maps = defined.size();
    if (defined.empty()) {
        out.value = mean_interval{nan, nan, nan};
        return out;
    }
    out.value = bootstrap95(defined);
    return out;
}

study_findings compute_findings(const study_data &d, const std::vector<const run_spec *> &runs) {
    study_findings f;
    const std::uint32_t every = d.settings.greedy_stop.every;
    for (const group_key &key : groups_of(d)) {
        std::vector<map_sums> sums(d.maps.size());
        complexity_row row;
        row.key = key;
        std::vector<stats::survival_observation> to_success, to_optimal;
        for (const run_spec *run : runs) {
            const run_spec &r = *run;
            const run_result &x = d.results[r.index];
            if (!x.done || !in_group(d, r, key)) { continue; }
            map_sums &s = sums[r.map];
            ++s.runs;
            ++row.runs;
            s.trained += static_cast<double>(x.episodes_trained);
            s.to_success += static_cast<double>(x.to_success.episodes);
            s.to_optimal += static_cast<double>(x.to_optimal.episodes);
            to_success.push_back(
                {static_cast<double>(x.to_success.episodes), !x.to_success.censored});
            to_optimal.push_back(
                {static_cast<double>(x.to_optimal.episodes), !x.to_optimal.censored});
            row.to_success_censored += x.to_success.censored ? 1 : 0;
            row.to_optimal_censored += x.to_optimal.censored ? 1 : 0;
            const bool greedy_stop = x.reason == stop_reason::greedy_stable;
            row.stopped_greedy += greedy_stop ? 1 : 0;
            row.stopped_longer +=
                greedy_stop && x.success && x.steps > static_cast<std::uint32_t>(x.optimal_steps)
                    ? 1
                    : 0;
            s.coverage += x.coverage;
            s.coverage_excess += x.coverage_excess;
            if (x.success) {
                ++s.successes;
                ++row.successes;
                s.optimal += x.steps == static_cast<std::uint32_t>(x.optimal_steps) ? 1 : 0;
                s.excess +=
                    static_cast<double>(x.steps) / static_cast<double>(x.optimal_steps) - 1.0;
                ++s.excess_n;
            }
        }
        if (row.runs == 0) { continue; }
        if (auto km = stats::try_kaplan_meier(to_success)) { row.to_success_km = km.value(); }
        if (auto km = stats::try_kaplan_meier(to_optimal)) { row.to_optimal_km = km.value(); }
        const auto all = [](const map_sums &) { return true; };
        const auto n = [](const map_sums &s) { return static_cast<double>(s.runs); };
        const stats::proportion_interval w = stats::wilson_interval(row.successes, row.runs);
        row.wilson_low = w.low;
        row.wilson_high = w.high;
        row.success = mean_over_maps(
            per_map(sums, all, [&](const map_sums &s) { return s.successes / n(s); }));
        row.to_success = mean_over_maps(
            per_map(sums, all, [&](const map_sums &s) { return s.to_success / n(s); }));
        row.to_optimal = mean_over_maps(
            per_map(sums, all, [&](const map_sums &s) { return s.to_optimal / n(s); }));
        row.optimal =
            mean_over_maps(per_map(sums, all, [&](const map_sums &s) { return s.optimal / n(s); }));
        row.excess = mean_over_maps(per_map(
            sums, [](const map_sums &s) { return s.excess_n > 0; },
            [](const map_sums &s) { return s.excess / static_cast<double>(s.excess_n); }));
        row.episodes_trained =
            mean_over_maps(per_map(sums, all, [&](const map_sums &s) { return s.trained / n(s); }));
        f.complexity.push_back(row);

        coverage_row c;
        c.key = key;
        c.runs = row.runs;
        c.coverage = mean_over_maps(
            per_map(sums, all, [&](const map_sums &s) { return s.coverage / n(s); }));
        c.excess = mean_over_maps(
            per_map(sums, all, [&](const map_sums &s) { return s.coverage_excess / n(s); }));
        f.coverage.push_back(c);

        if (every == 0) { continue; }
        for (std::uint64_t t = every; t <= key.episodes; t += every) {
            convergence_row v;
            v.key = key;
            v.episode = t;
            std::vector<std::size_t> count(d.maps.size(), 0), good(d.maps.size(), 0),
                excess_n(d.maps.size(), 0);
            std::vector<double> excess(d.maps.size(), 0.0);
            for (const run_spec *run : runs) {
                const run_spec &r = *run;
                const run_result &x = d.results[r.index];
                if (!x.done || !in_group(d, r, key)) { continue; }
                const greedy_check *check = check_at(x, t);
                if (check == nullptr) { continue; }
                ++v.runs;
                v.stopped += x.episodes_trained < t ? 1 : 0;
                ++count[r.map];
                if (check->success) {
                    ++good[r.map];
                    excess[r.map] +=
                        static_cast<double>(check->steps) / static_cast<double>(x.optimal_steps) -
                        1.0;
                    ++excess_n[r.map];
                }
            }
            if (v.runs == 0) { continue; }
            std::vector<double> success_per_map, excess_per_map;
            for (std::size_t m = 0; m < d.maps.size(); ++m) {
                success_per_map.push_back(count[m] == 0 ? nan
                                                        : static_cast<double>(good[m]) /
                                                              static_cast<double>(count[m]));
                excess_per_map.push_back(
                    excess_n[m] == 0 ? nan : excess[m] / static_cast<double>(excess_n[m]));
            }
            v.success = mean_over_maps(success_per_map);
            v.excess = mean_over_maps(excess_per_map);
            f.convergence.push_back(v);
            // Once every run has stopped, later checks would only repeat their last state: the
            // rows end here, so they grow with the episodes trained, not with the budget.
            if (v.stopped == v.runs) { break; }
        }
    }
    const auto &budgets = d.settings.episodes;
    if (budgets.empty()) { return f; }
    const std::uint64_t lo = *std::min_element(budgets.begin(), budgets.end());
    const std::uint64_t hi = *std::max_element(budgets.begin(), budgets.end());
    for (std::size_t k = 0; k < d.settings.reward_models.size(); ++k) {
        std::size_t n_lo = 0, s_lo = 0, n_hi = 0, s_hi = 0;
        std::vector<double> excess_hi;
        for (const complexity_row &r : f.complexity) {
            if (r.key.rewards != k) { continue; }
            if (r.key.episodes == lo) {
                n_lo += r.runs;
                s_lo += r.successes;
            }
            if (r.key.episodes == hi) {
                n_hi += r.runs;
                s_hi += r.successes;
                if (r.excess.maps > 0) { excess_hi.push_back(r.excess.value.mean); }
            }
        }
        if (n_lo == 0 || n_hi == 0) { continue; }
        budget_contrast c;
        c.rewards = k;
        c.low_budget = lo;
        c.high_budget = hi;
        c.low = stats::wilson_interval(s_lo, n_lo);
        c.high = stats::wilson_interval(s_hi, n_hi);
        c.rises = lo != hi && c.low.high < c.high.low;
        c.high_excess = nan;
        if (!excess_hi.empty()) {
            double mean = 0.0;
            for (const double v : excess_hi) {
                mean += v;
            }
            c.high_excess = mean / static_cast<double>(excess_hi.size());
        }
        f.contrasts.push_back(c);
    }
    f.stop_rule = stop_rule_rows(d);
    return f;
}

std::string sample_complexity_csv(const study_data &d, const study_findings &f) {
    std::string out = "size,rewards,episodes,maps,runs,successes,success_wilson_low,success_wilson_"
                      "high,success_mean,success_low,"
                      "success_high,to_success_mean,to_success_low,to_success_high,to_success_"
                      "censored,to_optimal_mean,to_optimal_low,"
                      "to_optimal_high,to_optimal_censored,optimal_mean,optimal_low,optimal_high,"
                      "excess_maps,excess_mean,excess_low,"
                      "excess_high,episodes_trained_mean,episodes_trained_low,episodes_trained_"
                      "high,stopped_greedy,stopped_longer,to_success_km_median,to_success_km_low,"
                      "to_success_km_high,to_optimal_km_median,to_optimal_km_low,"
                      "to_optimal_km_high\n";
    for (const complexity_row &r : f.complexity) {
        const auto km = [](const stats::kaplan_meier_result &k) {
            return detail::cell(k.median) + ',' + detail::cell(k.median_low) + ',' +
                   detail::cell(k.median_high);
        };
        out += fmt::format(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.key.size,
            d.settings.reward_models[r.key.rewards].name, r.key.episodes, r.success.maps, r.runs,
            r.successes, detail::cell(r.wilson_low), detail::cell(r.wilson_high), cells(r.success),
            cells(r.to_success), r.to_success_censored, cells(r.to_optimal), r.to_optimal_censored,
            cells(r.optimal), r.excess.maps, cells(r.excess), cells(r.episodes_trained),
            r.stopped_greedy, r.stopped_longer, km(r.to_success_km), km(r.to_optimal_km));
    }
    return out;
}

std::string early_stopping_csv(const study_data &d, const study_findings &f) {
    std::string out =
        "size,rewards,episodes,pairs,stopped,stopped_longer,stopped_failed,false_stop_rate,false_"
        "stop_low,false_stop_high,found_on,found_on_rate,found_on_low,found_on_high,lost_on,early_"
        "success_rate,early_success_low,early_success_high,early_optimal_rate,early_optimal_low,"
        "early_optimal_high,early_excess_mean,early_episodes_mean,full_success_rate,full_success_"
        "low,full_success_high,full_optimal_rate,full_optimal_low,full_optimal_high,full_excess_"
        "mean,full_episodes\n";
    const auto interval = [](const stats::proportion_interval &p) {
        return detail::cell(p.estimate) + ',' + detail::cell(p.low) + ',' + detail::cell(p.high);
    };
    for (const stop_rule_row &r : f.stop_rule) {
        out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.size,
                           d.settings.reward_models[r.rewards].name, r.episodes, r.pairs, r.stopped,
                           r.stopped_longer, r.stopped_failed, interval(r.false_stop), r.found_on,
                           interval(r.found_on_rate), r.lost_on,
                           interval(stats::wilson_interval(r.early_success, r.pairs)),
                           interval(stats::wilson_interval(r.early_optimal, r.pairs)),
                           detail::cell(r.early_excess) + ',' + detail::cell(r.early_episodes),
                           interval(stats::wilson_interval(r.full_success, r.pairs)),
                           interval(stats::wilson_interval(r.full_optimal, r.pairs)),
                           detail::cell(r.full_excess) + ',' + std::to_string(r.episodes));
    }
    return out;
}

std::string coverage_csv(const study_data &d, const study_findings &f) {
    std::string out = "size,rewards,episodes,maps,runs,coverage_mean,coverage_low,coverage_high,"
                      "excess_mean,excess_low,"
                      "excess_high\n";
    for (const coverage_row &r : f.coverage) {
        out += fmt::format("{},{},{},{},{},{},{}\n", r.key.size,
                           d.settings.reward_models[r.key.rewards].name, r.key.episodes,
                           r.coverage.maps, r.runs, cells(r.coverage), cells(r.excess));
    }
    return out;
}

std::string convergence_csv(const study_data &d, const study_findings &f) {
    std::string out = "size,rewards,episodes,check_episode,maps,runs,stopped,success_mean,success_"
                      "low,success_high,"
                      "excess_maps,excess_mean,excess_low,excess_high\n";
    for (const convergence_row &r : f.convergence) {
        out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.key.size,
                           d.settings.reward_models[r.key.rewards].name, r.key.episodes, r.episode,
                           r.success.maps, r.runs, r.stopped, cells(r.success), r.excess.maps,
                           cells(r.excess));
    }
    return out;
}

namespace {

/// "p [l, h]" of a proportion in percent, "-" without trials.
std::string percent(const stats::proportion_interval &p) {
    if (p.trials == 0 || std::isnan(p.estimate)) { return "-"; }
    return fmt::format("{:.1f} [{:.1f}, {:.1f}]", 100.0 * p.estimate, 100.0 * p.low,
                       100.0 * p.high);
}

} // namespace

std::string stop_rule_md(const study_data &d, const study_findings &f) {
    if (f.stop_rule.empty()) { return {}; }
    const auto &models = d.settings.reward_models;
    std::string o = fmt::format(
        "**The stop rule against training to the end.** Every run of the largest budget ({} "
        "episodes) is trained a second time with no stopping rule (the sensitivity runs of the "
        "plan: the same map, configuration and seed, so the two follow the same episodes up to "
        "the first one's stop). A false stop is a run stopped early on a greedy path that reaches "
        "the goal but is longer than the optimum; the next column says how often the run trained "
        "to the end ended on an optimal path instead, the one after how often a stop on an optimal "
        "path was lost by training on. Rates with Wilson 95 % intervals, runs as trials; excess: "
        "mean of steps / optimum - 1 over the successful runs "
        "([early_stopping.csv](early_stopping.csv)).\n\n",
        d.largest_budget);
    o += "| size | rewards | runs | stopped early | false stops % [Wilson] | of those, optimal "
         "when trained on % [Wilson] | optimal stops lost | optimal %: stopped / trained on | "
         "success %: stopped / trained on | excess %: stopped / trained on | episodes: stopped / "
         "trained on |\n";
    o += "|---|---|---:|---:|---|---|---:|---|---|---|---|\n";
    const auto excess = [](double v) {
        return std::isnan(v) ? std::string{"-"} : fmt::format("{:.2f}", 100.0 * v);
    };
    for (const stop_rule_row &r : f.stop_rule) {
        const auto pct = [&r](std::size_t k) {
            return 100.0 * static_cast<double>(k) / static_cast<double>(r.pairs);
        };
        o += fmt::format(
            "| {} | {} | {} | {} | {} ({} of {}) | {} ({} of {}) | {} | {:.1f} / {:.1f} | {:.1f} "
            "/ {:.1f} | {} / {} | {:.0f} / {} |\n",
            r.size, models[r.rewards].name, r.pairs, r.stopped, percent(r.false_stop),
            r.stopped_longer, r.stopped, percent(r.found_on_rate), r.found_on, r.stopped_longer,
            r.lost_on, pct(r.early_optimal), pct(r.full_optimal), pct(r.early_success),
            pct(r.full_success), excess(r.early_excess), excess(r.full_excess), r.early_episodes,
            r.episodes);
    }
    o += "\n";
    for (const stop_rule_row &r : f.stop_rule) {
        if (r.size != "all" || r.stopped == 0) { continue; }
        o += fmt::format(
            "- `{}`: {} of {} runs stopped early, {} of them on a longer path (false-stop rate "
            "{} %); training on to {} episodes found the optimum for {} of those {}, and lost it "
            "for {} runs stopped on an optimal path. Trained to the end, {:.1f} % of the runs end "
            "optimal against {:.1f} % with the stop rule, for {:.0f} times the episodes.\n",
            models[r.rewards].name, r.stopped, r.pairs, r.stopped_longer, percent(r.false_stop),
            r.episodes, r.found_on, r.stopped_longer, r.lost_on,
            100.0 * static_cast<double>(r.full_optimal) / static_cast<double>(r.pairs),
            100.0 * static_cast<double>(r.early_optimal) / static_cast<double>(r.pairs),
            static_cast<double>(r.episodes) / r.early_episodes);
    }
    o += "\n";
    return o;
}

std::string findings_md(const study_data &d, const study_findings &f) {
    const auto &models = d.settings.reward_models;
    std::string o;
    o += "## 1. Convergence and sample complexity\n\n";
    o += "The paper: success rises with the training budget (its Table II: the greedy policy "
         "reaches the goal more "
         "often after more episodes) and Q-learning converges to paths close to A*'s. Here maps "
         "are the unit: each "
         "value is averaged over a map's seeds, then over maps, with a 95 % percentile bootstrap "
         "interval over maps in brackets (it stays inside the quantity's range); the "
         "Wilson interval treats runs as independent trials. Episodes to the first greedy success "
         "and to a greedy "
         "optimal path come from the periodic greedy checks (resolution " +
         std::to_string(d.settings.greedy_stop.every) +
         " episodes); a run in which it never happened is censored at the episodes it trained, "
         "so these are Kaplan-Meier medians over the group's runs with their 95 % bounds "
         "(Greenwood, log scale; \"-\": beyond the data), the censored runs counted. See "
         "[sample_complexity.csv](sample_complexity.csv) and "
         "[convergence.csv](convergence.csv).\n\n";
    o += "| size | rewards | budget | maps | runs | success % (Wilson) | success % over maps | "
         "episodes to success: Kaplan-Meier median [95 %] (censored) | episodes to optimal: "
         "median [95 %] (censored) | optimal % | excess over A* % | episodes "
         "trained | stopped by the greedy rule (on a longer path) |\n";
    o += "|---|---|---:|---:|---:|---|---|---|---|---|---|---|---|\n";
    for (const complexity_row &r : f.complexity) {
        o += fmt::format(
            "| {} | {} | {} | {} | {} | {:.1f} [{:.1f}, {:.1f}] | {} | {} ({}) | {} ({}) | {} | {} "
            "| {} | {} ({}) |\n",
            r.key.size, models[r.key.rewards].name, r.key.episodes, r.success.maps, r.runs,
            100.0 * static_cast<double>(r.successes) / static_cast<double>(r.runs),
            100.0 * r.wilson_low, 100.0 * r.wilson_high, shown(r.success, 1, 100.0),
            km_shown(r.to_success_km), r.to_success_censored, km_shown(r.to_optimal_km),
            r.to_optimal_censored, shown(r.optimal, 1, 100.0), shown(r.excess, 2, 100.0),
            shown(r.episodes_trained, 0), r.stopped_greedy, r.stopped_longer);
    }
    o += "\nThe budget axis is not the episodes trained: the greedy rule stops a run once its "
         "greedy path is stable, so a budget is an upper bound (the episodes-trained column says "
         "what each trained), and the exponential decay halves epsilon at half the budget, so a "
         "larger budget also explores longer at every episode. The last column counts the rule's "
         "false stops: runs stopped on a stable greedy path that reaches the goal but is longer "
         "than A*'s. A study file with `greedy_stop = \"off\"` trains every budget in full.\n";
    o += "\n";
    // Next to the paper, per reward model: success at the smallest and the largest budget (all
    // sizes pooled) and the excess at the largest.
    for (const budget_contrast &c : f.contrasts) {
        o += fmt::format("- `{}`: greedy success {:.1f} % [{:.1f}, {:.1f}] after {} episodes and "
                         "{:.1f} % [{:.1f}, {:.1f}] "
                         "after {}: {}.",
                         models[c.rewards].name, 100.0 * c.low.estimate, 100.0 * c.low.low,
                         100.0 * c.low.high, c.low_budget, 100.0 * c.high.estimate,
                         100.0 * c.high.low, 100.0 * c.high.high, c.high_budget,
                         c.rises ? "it rises with the budget, as in the paper"
                                 : "the intervals overlap or success falls, so the paper's rise "
                                   "with the budget is not "
                                   "reproduced");
        if (!std::isnan(c.high_excess)) {
            o += fmt::format(" At {} episodes the successful greedy paths are {:.2f} % longer than "
                             "A*'s (mean of the "
                             "sizes' means over maps){}.",
                             c.high_budget, 100.0 * c.high_excess,
                             c.high_excess > 0.0
                                 ? " (the paper's 5-10 % claim is judged once, in section 2)"
                                 : ": optimal");
        }
        o += "\n";
    }
    if (!d.settings.episodes.empty()) { o += "\n"; }
    o += stop_rule_md(d, f);
    o += "## Coverage\n\n";
    o += "The paper attributes the learned policy's failures to noisy values in rarely visited "
         "areas. Coverage is the "
         "fraction of free cells from which the final greedy policy reaches the goal, and the mean "
         "excess of those "
         "greedy paths over the shortest; per-map means over seeds, then over maps with a 95 % t "
         "interval "
         "([coverage.csv](coverage.csv)).\n\n";
    o += "| size | rewards | budget | maps | coverage % | excess from those cells % "
         "|\n|---|---|---:|---:|---|---|\n";
    for (const coverage_row &r : f.coverage) {
        o += fmt::format("| {} | {} | {} | {} | {} | {} |\n", r.key.size,
                         models[r.key.rewards].name, r.key.episodes, r.coverage.maps,
                         shown(r.coverage, 1, 100.0), shown(r.excess, 2, 100.0));
    }
    o += "\n";
    return o;
}

namespace {

/// shown() for a LaTeX cell: an en dash when undefined.
std::string tex_over_maps(const over_maps &v, int digits, double scale) {
    const std::string text = shown(v, digits, scale);
    return text == "-" ? "--" : text;
}

} // namespace

std::string sample_complexity_tex(const study_data &d, const study_findings &f) {
    // The same statistics as report.md's table: rates and excess over maps with percentile
    // bootstrap intervals, episodes to optimal as a Kaplan-Meier median over runs.
    std::string o = "% Generated by pathfinder_study: sample complexity per size, reward model and "
                    "budget; success and excess: means over maps with 95 % percentile bootstrap "
                    "intervals; episodes to the first greedy optimal path: Kaplan-Meier median "
                    "over runs with its 95 % interval (Greenwood, log scale; -- beyond the data), "
                    "then the censored runs.\n";
    o += "\\begin{tabular}{llrrlll}\n\\hline\n";
    o += "Size & Rewards & Budget & Maps & Success (\\%) & Episodes to optimal (censored) & "
         "Excess (\\%) \\\\\n\\hline\n";
    for (const complexity_row &r : f.complexity) {
        const std::string to_optimal = km_shown(r.to_optimal_km, "--");
        o += fmt::format("{} & {} & {} & {} & {} & {} ({}) & {} \\\\\n", r.key.size,
                         tex_text(d.settings.reward_models[r.key.rewards].name), r.key.episodes,
                         r.success.maps, tex_over_maps(r.success, 1, 100.0), to_optimal,
                         r.to_optimal_censored, tex_over_maps(r.excess, 2, 100.0));
    }
    o += "\\hline\n\\end{tabular}\n";
    return o;
}

std::string coverage_tex(const study_data &d, const study_findings &f) {
    std::string o = "% Generated by pathfinder_study: coverage of the final greedy policies (free "
                    "cells from which "
                    "they reach the goal) and their mean excess from those cells, per size, reward "
                    "model and budget; "
                    "95 % percentile bootstrap intervals over maps.\n";
    o += "\\begin{tabular}{llrrrll}\n\\hline\n";
    o += "Size & Rewards & Budget & Maps & Runs & Coverage (\\%) & Excess (\\%) \\\\\n\\hline\n";
    for (const coverage_row &r : f.coverage) {
        o += fmt::format("{} & {} & {} & {} & {} & {} & {} \\\\\n", r.key.size,
                         tex_text(d.settings.reward_models[r.key.rewards].name), r.key.episodes,
                         r.coverage.maps, r.runs, tex_over_maps(r.coverage, 1, 100.0),
                         tex_over_maps(r.excess, 2, 100.0));
    }
    o += "\\hline\n\\end{tabular}\n";
    return o;
}

} // namespace pathfinder::study
