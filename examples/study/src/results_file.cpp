// SPDX-License-Identifier: MIT
#include "results_file.hpp"

namespace pathfinder::experiment {

std::string run_row(const study_data &d, const run_spec &r) {
    const run_result &x = d.results[r.index];
    std::string out;
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},", r.index, d.maps[r.map].name,
                   to_string(r.learner), detail::shortest(r.alpha), detail::shortest(r.gamma),
                   detail::shortest(r.epsilon0), r.episodes, r.seed_index, r.seed, x.success ? 1 : 0, x.steps);
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},,{:.3f}\n", x.optimal_steps,
                   x.success ? std::to_string(x.deviation()) : std::string{}, x.episodes_trained,
                   x.stopped_early ? 1 : 0, x.training_steps, detail::shortest(x.greedy_return),
                   d.timing ? x.train_ms : 0.0);
    return out;
}

std::string runs_csv(const study_data &d) {
    std::string out{runs_csv_header};
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        const astar_result &a = d.astar[m];
        fmt::format_to(std::back_inserter(out), ",{},astar,,,,,,,{},{},{},{},,,,,{},{:.4f}\n", d.maps[m].name, a.found ? 1 : 0,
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

void write_run_files(const std::filesystem::path &dir, const study_data &d) {
    write_file_atomically(dir / "curves_by_run.csv", curves_by_run_csv(d));
    write_file_atomically(dir / "runs.csv", runs_csv(d));
}

read_summary read_run_files(const std::filesystem::path &dir, study_data &d) {
    return read_run_texts(read_file(dir / "runs.csv"), (dir / "runs.csv").string(), read_file(dir / "curves_by_run.csv"),
                          (dir / "curves_by_run.csv").string(), d);
}

read_summary read_run_texts(const std::string &runs_text, const std::string &runs_file, const std::string &curves_text,
                            const std::string &curves_file, study_data &d) {
    std::unordered_map<std::string, std::size_t> index;
    index.reserve(d.runs.size());
    for (const auto &r : d.runs) { index.emplace(run_key(d.settings, r), r.index); }
    read_summary summary;
    std::vector<run_result> fresh(d.results.size());
    detail::for_each_csv_row(runs_text, runs_csv_header, runs_file,
                             [&](std::size_t line, const std::vector<std::string_view> &f) {
        if (f.size() != 19) { throw parse_error{parse_failure{runs_file, line, 0, "expected 19 columns"}}; }
        if (f[2] == "astar") { return; }
        const std::string key = detail::join_key(f, detail::runs_key_columns);
        const auto it = index.find(key);
        if (it == index.end()) {
            ++summary.foreign;
            return;
        }
        run_result x;
        x.done = true;
        x.success = detail::csv_count(f[9], runs_file, line) != 0;
        x.steps = static_cast<std::uint32_t>(detail::csv_count(f[10], runs_file, line));
        x.optimal_steps = static_cast<std::int32_t>(detail::csv_count(f[11], runs_file, line));
        x.episodes_trained = detail::csv_count(f[13], runs_file, line);
        x.stopped_early = detail::csv_count(f[14], runs_file, line) != 0;
        x.training_steps = detail::csv_count(f[15], runs_file, line);
        x.greedy_return = detail::csv_number(f[16], runs_file, line);
        x.train_ms = detail::csv_number(f[18], runs_file, line);
        fresh[it->second] = std::move(x);
    });
    detail::for_each_csv_row(curves_text, curves_by_run_header, curves_file,
                             [&](std::size_t line, const std::vector<std::string_view> &f) {
        if (f.size() != 13) { throw parse_error{parse_failure{curves_file, line, 0, "expected 13 columns"}}; }
        const auto it = index.find(detail::join_key(f, detail::curves_key_columns));
        if (it == index.end() || !fresh[it->second].done) { return; }
        auto &curve = fresh[it->second].curve;
        const auto b = static_cast<std::size_t>(detail::csv_count(f[7], curves_file, line));
        // Block 0 starts a run's record anew: a journal can hold the blocks of a run twice when
        // a kill fell between its curve rows and its runs row (the run was then run again).
        if (b == 0) { curve.clear(); }
        if (b != curve.size()) { throw parse_error{parse_failure{curves_file, line, 0, "curve blocks out of order"}}; }
        curve.push_back(curve_block{detail::csv_count(f[9], curves_file, line), detail::csv_count(f[10], curves_file, line),
                                    detail::csv_count(f[11], curves_file, line), detail::csv_number(f[12], curves_file, line)});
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
