// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_EXPERIMENT_RESULTS_FILE_HPP
#define PATHFINDER_EXPERIMENT_RESULTS_FILE_HPP

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "../core/error.hpp"
#include "../io/atomic_file.hpp"
#include "fwd.hpp"
#include "runner.hpp"
#include "runs.hpp"
#include "settings.hpp"

namespace pathfinder::experiment {

/// Everything a study output holds before the reports are made from it: the settings, the maps,
/// A* per map, every run of the enumeration and the results of those that were run.
struct study_data {
    study_settings settings{};            ///< The resolved settings.
    std::vector<study_map> maps{};        ///< Loaded maps, in settings order.
    std::vector<astar_result> astar{};    ///< A* per map.
    std::vector<run_spec> runs{};         ///< The full enumeration.
    std::vector<run_result> results{};    ///< By run index; done == false for runs not run.
    bool timing{true};                    ///< False: train_ms and A* times are written as 0.

    /// Number of runs with a result.
    [[nodiscard]] std::size_t done() const noexcept {
        std::size_t n = 0;
        for (const auto &r : results) { n += r.done ? 1 : 0; }
        return n;
    }
};

/// Header of runs.csv.
inline constexpr std::string_view runs_csv_header =
    "run,map,algorithm,alpha,gamma,epsilon0,episodes,seed_index,seed,success,steps,optimal_steps,deviation,"
    "episodes_trained,stopped_early,training_steps,greedy_return,expansions,train_ms\n";

/// Header of curves_by_run.csv.
inline constexpr std::string_view curves_by_run_header =
    "map,algorithm,alpha,gamma,epsilon0,episodes,seed,block,first_episode,block_episodes,successes,steps,returns\n";

/// runs.csv: one row per map with algorithm = astar (steps, expansions, mean search time in
/// train_ms), then one row per run that has a result, in run-index order. deviation is empty
/// for a failed run (steps is then the step cap).
[[nodiscard]] inline std::string runs_csv(const study_data &d) {
    std::string out{runs_csv_header};
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        const astar_result &a = d.astar[m];
        fmt::format_to(std::back_inserter(out), ",{},astar,,,,,,,{},{},{},{},,,,,{},{:.4f}\n", d.maps[m].name, a.found ? 1 : 0,
                       a.steps, d.maps[m].optimal_steps(), static_cast<std::int64_t>(a.steps) - d.maps[m].optimal_steps(),
                       a.expansions, d.timing ? a.time_ms : 0.0);
    }
    for (const run_spec &r : d.runs) {
        const run_result &x = d.results[r.index];
        if (!x.done) { continue; }
        fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},", r.index, d.maps[r.map].name,
                       to_string(r.learner), detail::shortest(r.alpha), detail::shortest(r.gamma),
                       detail::shortest(r.epsilon0), r.episodes, r.seed_index, r.seed, x.success ? 1 : 0, x.steps);
        fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},,{:.3f}\n", x.optimal_steps,
                       x.success ? std::to_string(x.deviation()) : std::string{}, x.episodes_trained,
                       x.stopped_early ? 1 : 0, x.training_steps, detail::shortest(x.greedy_return),
                       d.timing ? x.train_ms : 0.0);
    }
    return out;
}

/// curves_by_run.csv: the learning-curve blocks of every run with a result (the raw material
/// of curves.csv, kept so that --resume and merge can rebuild the curves without rerunning).
[[nodiscard]] inline std::string curves_by_run_csv(const study_data &d) {
    std::string out{curves_by_run_header};
    for (const run_spec &r : d.runs) {
        const run_result &x = d.results[r.index];
        if (!x.done) { continue; }
        const std::string key = run_key(d.settings, r);
        const std::uint64_t size = curve_block_size(r.episodes, d.settings.curve_points);
        for (std::size_t b = 0; b < x.curve.size(); ++b) {
            const curve_block &c = x.curve[b];
            fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{}\n", key, b, b * size, c.episodes, c.successes,
                           c.steps, detail::shortest(c.returns));
        }
    }
    return out;
}

/// Writes runs.csv and curves_by_run.csv into `dir`, atomically.
inline void write_run_files(const std::filesystem::path &dir, const study_data &d) {
    io::write_file_atomically(dir / "curves_by_run.csv", curves_by_run_csv(d));
    io::write_file_atomically(dir / "runs.csv", runs_csv(d));
}

namespace detail {

/// The comma-separated fields of a CSV line (no quoting: the study writes none).
[[nodiscard]] inline std::vector<std::string_view> csv_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t begin = 0;
    for (;;) {
        const auto comma = line.find(',', begin);
        fields.push_back(line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
        if (comma == std::string_view::npos) { return fields; }
        begin = comma + 1;
    }
}

/// Calls `row(line_number, fields)` for every data line of a CSV text after checking its header.
template<typename Row>
void for_each_csv_row(std::string_view text, std::string_view header, const std::string &file, Row row) {
    std::size_t begin = 0;
    std::size_t line_no = 0;
    while (begin < text.size()) {
        auto end = text.find('\n', begin);
        if (end == std::string_view::npos) { end = text.size(); }
        std::string_view line = text.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r') { line.remove_suffix(1); }
        ++line_no;
        begin = end + 1;
        if (line_no == 1) {
            if (std::string{line} + "\n" != header) {
                throw parse_error{parse_failure{file, 1, 0, "not a pathfinder_study file: unexpected header"}};
            }
            continue;
        }
        if (line.empty()) { continue; }
        row(line_no, csv_fields(line));
    }
}

[[nodiscard]] inline std::uint64_t csv_count(std::string_view field, const std::string &file, std::size_t line) {
    const auto v = to_count(std::string{field});
    if (!v) { throw parse_error{parse_failure{file, line, 0, "'" + std::string{field} + "' is not a count"}}; }
    return *v;
}

[[nodiscard]] inline double csv_number(std::string_view field, const std::string &file, std::size_t line) {
    const auto v = to_number(std::string{field});
    if (!v) { throw parse_error{parse_failure{file, line, 0, "'" + std::string{field} + "' is not a number"}}; }
    return *v;
}

/// The run key (map,algorithm,alpha,gamma,epsilon0,episodes,seed) from the fields at `columns`.
[[nodiscard]] inline std::string join_key(const std::vector<std::string_view> &f, const std::size_t (&columns)[7]) {
    std::string key;
    for (std::size_t i = 0; i < 7; ++i) {
        if (i > 0) { key += ','; }
        key += f[columns[i]];
    }
    return key;
}

/// Where the key columns are in runs.csv (seed_index sits between episodes and seed).
inline constexpr std::size_t runs_key_columns[7] = {1, 2, 3, 4, 5, 6, 8};
/// Where the key columns are in curves_by_run.csv.
inline constexpr std::size_t curves_key_columns[7] = {0, 1, 2, 3, 4, 5, 6};

} // namespace detail

/// What read_run_files found.
struct read_summary {
    std::size_t loaded{0};   ///< Runs of the enumeration read back.
    std::size_t foreign{0};  ///< Rows whose key is not a run of this study (ignored).
};

/// Reads runs.csv and curves_by_run.csv from `dir` into d.results, matching rows to runs by
/// their key columns (map, algorithm, alpha, gamma, epsilon0, episodes, seed). A run found
/// twice with different numbers is an error (two shards that disagree); the same row twice is
/// fine. Throws parse_error naming file and line for a malformed file.
inline read_summary read_run_files(const std::filesystem::path &dir, study_data &d) {
    std::unordered_map<std::string, std::size_t> index;
    index.reserve(d.runs.size());
    for (const auto &r : d.runs) { index.emplace(run_key(d.settings, r), r.index); }
    read_summary summary;
    const std::string runs_file = (dir / "runs.csv").string();
    std::vector<run_result> fresh(d.results.size());
    detail::for_each_csv_row(io::read_file(dir / "runs.csv"), runs_csv_header, runs_file,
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
    const std::string curves_file = (dir / "curves_by_run.csv").string();
    detail::for_each_csv_row(io::read_file(dir / "curves_by_run.csv"), curves_by_run_header, curves_file,
                             [&](std::size_t line, const std::vector<std::string_view> &f) {
        if (f.size() != 13) { throw parse_error{parse_failure{curves_file, line, 0, "expected 13 columns"}}; }
        const auto it = index.find(detail::join_key(f, detail::curves_key_columns));
        if (it == index.end() || !fresh[it->second].done) { return; }
        auto &curve = fresh[it->second].curve;
        const auto b = static_cast<std::size_t>(detail::csv_count(f[7], curves_file, line));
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

#endif
