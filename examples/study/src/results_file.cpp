// SPDX-License-Identifier: MIT
#include "results_file.hpp"

namespace pathfinder::experiment {

std::string run_row(const study_data &d, const run_spec &r) {
    const run_result &x = d.results[r.index];
    std::string out;
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},", r.index, d.maps[r.map].name,
                   to_string(r.learner), d.settings.reward_models[r.rewards].name, detail::shortest(r.q_init),
                   detail::shortest(r.alpha), detail::shortest(r.gamma), detail::shortest(r.epsilon0), r.episodes,
                   r.seed_index, r.seed, x.success ? 1 : 0, x.steps);
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},,{:.3f}\n", x.optimal_steps,
                   x.success ? std::to_string(x.deviation()) : std::string{}, x.episodes_trained,
                   x.stopped_early ? 1 : 0, to_string(x.reason), x.training_steps, detail::shortest(x.greedy_return),
                   x.to_success.episodes, x.to_success.censored ? 1 : 0, x.to_optimal.episodes,
                   x.to_optimal.censored ? 1 : 0, detail::shortest(x.coverage), detail::shortest(x.coverage_excess),
                   d.timing ? x.train_ms : 0.0);
    return out;
}

std::string runs_csv(const study_data &d) {
    std::string out{runs_csv_header};
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        const astar_result &a = d.astar[m];
        fmt::format_to(std::back_inserter(out), ",{},astar,,,,,,,,,{},{},{},{},,,,,,,,,,,,{},{:.4f}\n", d.maps[m].name, a.found ? 1 : 0,
                       a.steps, d.maps[m].optimal_steps(), static_cast<std::int64_t>(a.steps) - d.maps[m].optimal_steps(),
                       a.expansions, d.timing ? a.time_ms : 0.0);
    }
    for (const run_spec &r : d.runs) {
        if (d.results[r.index].done) { out += run_row(d, r); }
    }
    return out;
}

std::string curve_rows(const study_data &d, const run_spec &r) {
    const run_result &x = d.results[r.index];
    std::string out;
    const std::string key = run_key(d.settings, r);
    const std::uint64_t size = curve_block_size(r.episodes, d.settings.curve_points);
    for (std::size_t b = 0; b < x.curve.size(); ++b) {
        const curve_block &c = x.curve[b];
        fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{}\n", key, b, b * size, c.episodes, c.successes,
                       c.steps, detail::shortest(c.returns));
    }
    return out;
}

std::string curves_by_run_csv(const study_data &d) {
    std::string out{curves_by_run_header};
    for (const run_spec &r : d.runs) {
        if (d.results[r.index].done) { out += curve_rows(d, r); }
    }
    return out;
}

std::string check_rows(const study_data &d, const run_spec &r) {
    const run_result &x = d.results[r.index];
    std::string out;
    const std::string key = run_key(d.settings, r);
    for (const greedy_check &c : x.checks) {
        fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", key, c.episode, c.success ? 1 : 0, c.steps);
    }
    return out;
}

std::string checks_by_run_csv(const study_data &d) {
    std::string out{checks_by_run_header};
    for (const run_spec &r : d.runs) {
        if (d.results[r.index].done) { out += check_rows(d, r); }
    }
    return out;
}

void write_run_files(const std::filesystem::path &dir, const study_data &d) {
    write_file_atomically(dir / "curves_by_run.csv", curves_by_run_csv(d));
    write_file_atomically(dir / "checks_by_run.csv", checks_by_run_csv(d));
    write_file_atomically(dir / "runs.csv", runs_csv(d));
}

read_summary read_run_files(const std::filesystem::path &dir, study_data &d) {
    run_texts texts;
    texts.runs = read_file(dir / "runs.csv");
    texts.curves = read_file(dir / "curves_by_run.csv");
    texts.checks = read_file(dir / "checks_by_run.csv");
    return read_run_texts(texts, dir, d);
}

read_summary read_run_texts(const run_texts &texts, const std::filesystem::path &dir, study_data &d) {
    std::unordered_map<std::string, std::size_t> index;
    index.reserve(d.runs.size());
    for (const auto &r : d.runs) { index.emplace(run_key(d.settings, r), r.index); }
    read_summary summary;
    const std::string runs_file = (dir / "runs.csv").string();
    std::vector<run_result> fresh(d.results.size());
    detail::for_each_csv_row(texts.runs, runs_csv_header, runs_file,
                             [&](std::size_t line, const std::vector<std::string_view> &f) {
        if (f.size() != runs_csv_columns) {
            throw parse_error{parse_failure{runs_file, line, 0, "expected " + std::to_string(runs_csv_columns) + " columns"}};
        }
        if (f[2] == "astar") { return; }
        const std::string key = detail::join_key(f, detail::runs_key_columns);
        const auto it = index.find(key);
        if (it == index.end()) {
            ++summary.foreign;
            return;
        }
        run_result x;
        x.done = true;
        x.success = detail::csv_count(f[11], runs_file, line) != 0;
        x.steps = static_cast<std::uint32_t>(detail::csv_count(f[12], runs_file, line));
        x.optimal_steps = static_cast<std::int32_t>(detail::csv_count(f[13], runs_file, line));
        x.episodes_trained = detail::csv_count(f[15], runs_file, line);
        x.stopped_early = detail::csv_count(f[16], runs_file, line) != 0;
        x.reason = f[17] == "plateau" ? stop_reason::plateau
                   : f[17] == "greedy_stable" ? stop_reason::greedy_stable
                   : f[17] == "budget" ? stop_reason::budget
                   : throw parse_error{parse_failure{runs_file, line, 0, "stop_reason: expected budget, plateau or greedy_stable"}};
        x.training_steps = detail::csv_count(f[18], runs_file, line);
        x.greedy_return = detail::csv_number(f[19], runs_file, line);
        x.to_success = censored_count{detail::csv_count(f[20], runs_file, line), detail::csv_count(f[21], runs_file, line) != 0};
        x.to_optimal = censored_count{detail::csv_count(f[22], runs_file, line), detail::csv_count(f[23], runs_file, line) != 0};
        x.coverage = detail::csv_number(f[24], runs_file, line);
        x.coverage_excess = detail::csv_number(f[25], runs_file, line);
        x.train_ms = detail::csv_number(f[27], runs_file, line);
        fresh[it->second] = std::move(x);
    });
    const std::string curves_file = (dir / "curves_by_run.csv").string();
    detail::for_each_csv_row(texts.curves, curves_by_run_header, curves_file,
                             [&](std::size_t line, const std::vector<std::string_view> &f) {
        if (f.size() != 15) { throw parse_error{parse_failure{curves_file, line, 0, "expected 15 columns"}}; }
        const auto it = index.find(detail::join_key(f, detail::curves_key_columns));
        if (it == index.end() || !fresh[it->second].done) { return; }
        auto &curve = fresh[it->second].curve;
        const auto b = static_cast<std::size_t>(detail::csv_count(f[9], curves_file, line));
        // Block 0 starts a run's record anew: a journal can hold the blocks of a run twice when
        // a kill fell between its rows and its runs row (the run was then run again).
        if (b == 0) { curve.clear(); }
        if (b != curve.size()) { throw parse_error{parse_failure{curves_file, line, 0, "curve blocks out of order"}}; }
        curve.push_back(curve_block{detail::csv_count(f[11], curves_file, line), detail::csv_count(f[12], curves_file, line),
                                    detail::csv_count(f[13], curves_file, line), detail::csv_number(f[14], curves_file, line)});
    });
    const std::string checks_file = (dir / "checks_by_run.csv").string();
    detail::for_each_csv_row(texts.checks, checks_by_run_header, checks_file,
                             [&](std::size_t line, const std::vector<std::string_view> &f) {
        if (f.size() != 12) { throw parse_error{parse_failure{checks_file, line, 0, "expected 12 columns"}}; }
        const auto it = index.find(detail::join_key(f, detail::curves_key_columns));
        if (it == index.end() || !fresh[it->second].done) { return; }
        auto &checks = fresh[it->second].checks;
        const std::uint64_t episode = detail::csv_count(f[9], checks_file, line);
        if (!checks.empty() && episode <= checks.back().episode) { checks.clear(); } // a run recorded again
        checks.push_back(greedy_check{episode,
                                                        detail::csv_count(f[10], checks_file, line) != 0,
                                                        static_cast<std::uint32_t>(detail::csv_count(f[11], checks_file, line))});
    });
    for (std::size_t i = 0; i < fresh.size(); ++i) {
        if (!fresh[i].done) { continue; }
        run_result &old = d.results[i];
        if (old.done && (old.success != fresh[i].success || old.steps != fresh[i].steps ||
                         old.episodes_trained != fresh[i].episodes_trained || old.curve.size() != fresh[i].curve.size())) {
            throw parse_error{parse_failure{runs_file, 0, 0, "run " + run_key(d.settings, d.runs[i]) +
                                                                 " is recorded twice with different results"}};
        }
        if (!old.done) {
            old = std::move(fresh[i]);
            ++summary.loaded;
        }
    }
    return summary;
}

} // namespace pathfinder::experiment
