// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_RESULTS_FILE_HPP
#define PATHFINDER_STUDY_RESULTS_FILE_HPP

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "fwd.hpp"
#include "pathfinder/core/atomic_file.hpp"
#include "pathfinder/core/error.hpp"
#include "runner.hpp"
#include "runs.hpp"
#include "settings.hpp"
#include "study_data.hpp"

namespace pathfinder::study {

/// Header of runs.csv.
inline constexpr std::string_view runs_csv_header =
    "run,map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,seed_index,seed,success,steps,"
    "optimal_steps,"
    "deviation,episodes_trained,stopped_early,stop_reason,training_steps,greedy_return,to_success,"
    "to_success_censored,to_optimal,to_optimal_censored,coverage,coverage_excess,expansions,train_"
    "ms\n";

/// Columns of runs.csv.
inline constexpr std::size_t runs_csv_columns = 28;

/// Header of curves_by_run.csv.
inline constexpr std::string_view curves_by_run_header =
    "map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,seed,block,first_episode,block_"
    "episodes,successes,steps,"
    "returns\n";

/// Header of checks_by_run.csv.
inline constexpr std::string_view checks_by_run_header =
    "map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,seed,episode,success,steps\n";

/// Header of snapshots_by_run.csv.
inline constexpr std::string_view snapshots_by_run_header =
    "map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,seed,width,height,max_q,greedy_"
    "action,greedy_path,visits\n";

/// Header of sensitivity_by_run.csv: runs.csv's columns, one row per sensitivity run (the
/// largest budget trained to its end), `run` its index in the plan.
inline constexpr std::string_view sensitivity_by_run_header = runs_csv_header;

/// Header of robustness_by_run.csv: one row per robustness run (map x slip x policy), the
/// numbers robustness.csv is made from, each written so that it reads back exactly.
inline constexpr std::string_view robustness_by_run_header =
    "run,map,slip,policy,executions,successes,mean_steps_success,mean_discounted_return,episodes_"
    "trained,optimal_steps\n";

/// Header of adaptation_by_run.csv: one row per adaptation run (map x change), the numbers
/// adaptation.csv is made from.
inline constexpr std::string_view adaptation_by_run_header =
    "run,map,change,found,cell_x,cell_y,old_optimum,new_optimum,astar_steps,astar_us,episodes_"
    "trained,before_success,before_steps,to_success,to_success_censored,to_optimal,to_optimal_"
    "censored,fine_tune_episodes\n";

/// The run files: every run's rows go to some of them (a main run to the first four, each other
/// kind to its own), in this order in the journal and its commit records.
enum run_file : std::size_t {
    curves_run_file,      ///< curves_by_run.csv (main runs).
    checks_run_file,      ///< checks_by_run.csv (main runs).
    snapshots_run_file,   ///< snapshots_by_run.csv (the first algorithm's main runs).
    runs_run_file,        ///< runs.csv (main runs).
    sensitivity_run_file, ///< sensitivity_by_run.csv.
    robustness_run_file,  ///< robustness_by_run.csv.
    adaptation_run_file,  ///< adaptation_by_run.csv.
    run_file_count
};

/// The run files' names, by run_file.
inline constexpr const char *run_file_names[run_file_count] = {
    "curves_by_run.csv",      "checks_by_run.csv",     "snapshots_by_run.csv", "runs.csv",
    "sensitivity_by_run.csv", "robustness_by_run.csv", "adaptation_by_run.csv"};

/// The run files' headers, by run_file.
inline constexpr std::string_view run_file_headers[run_file_count] = {
    curves_by_run_header,      checks_by_run_header,     snapshots_by_run_header, runs_csv_header,
    sensitivity_by_run_header, robustness_by_run_header, adaptation_by_run_header};

/// The file that holds the one row every run of kind `k` has (runs.csv for a main run): a run
/// counts as recorded only with it.
[[nodiscard]] constexpr run_file primary_file(run_kind k) noexcept {
    return k == run_kind::sensitivity  ? sensitivity_run_file
           : k == run_kind::robustness ? robustness_run_file
           : k == run_kind::adaptation ? adaptation_run_file
                                       : runs_run_file;
}

/// The rows of run `r` (which must have a result) in each run file, empty where its kind writes
/// none: what the journal appends when the run finishes.
[[nodiscard]] std::array<std::string, run_file_count> run_rows(const study_data &d,
                                                               const run_spec &r);

/// The runs.csv row of run `r` (which must have a result), newline included.
[[nodiscard]] std::string run_row(const study_data &d, const run_spec &r);

/// The curves_by_run.csv rows of run `r` (which must have a result).
[[nodiscard]] std::string curve_rows(const study_data &d, const run_spec &r);

/// The checks_by_run.csv rows of run `r` (which must have a result).
[[nodiscard]] std::string check_rows(const study_data &d, const run_spec &r);

/// The snapshots_by_run.csv row of run `r` (which must have a result): empty when the run kept
/// no policy_snapshot. max_q: width x height numbers separated by spaces, row-major, each the
/// shortest text that reads back to the same double, `-` for a blocked cell; greedy_action: one
/// character per cell, `0`-`3` (up, right, down, left) or `-` for none; greedy_path: the cell
/// ids (y * width + x) of the greedy rollout, separated by spaces; visits: width x height
/// counts separated by spaces, the training visits of each cell (train_result::visits).
[[nodiscard]] std::string snapshot_row(const study_data &d, const run_spec &r);

/// The sensitivity_by_run.csv row of sensitivity run `r` (which must have a result).
[[nodiscard]] std::string sensitivity_row(const study_data &d, const run_spec &r);

/// The robustness_by_run.csv row of robustness run `r` (which must have a result).
[[nodiscard]] std::string robustness_run_row(const study_data &d, const run_spec &r);

/// The adaptation_by_run.csv row of adaptation run `r` (which must have a result); astar_us is
/// 0 when d.timing is off.
[[nodiscard]] std::string adaptation_run_row(const study_data &d, const run_spec &r);

/// runs.csv: one row per map with algorithm = astar (steps, expansions, mean search time in
/// train_ms), then one row per main run that has a result, in run-index order. deviation is
/// empty for a failed run (steps is then the step cap).
[[nodiscard]] std::string runs_csv(const study_data &d);

/// The text of run file `file` for the runs of `d` with a result, in run-index order (runs.csv
/// with its A* rows first).
[[nodiscard]] std::string run_file_text(const study_data &d, run_file file);

/// curves_by_run.csv: the learning-curve blocks of every run with a result (the raw material
/// of curves.csv, kept so that --resume and merge can rebuild the curves without rerunning).
[[nodiscard]] std::string curves_by_run_csv(const study_data &d);

/// checks_by_run.csv: the periodic greedy checks of every run with a result (episode, success,
/// steps), the raw material of the convergence curves.
[[nodiscard]] std::string checks_by_run_csv(const study_data &d);

/// snapshots_by_run.csv: the policy snapshots of every run with a result that kept one (the
/// first algorithm's: the figures draw them), so --resume and merge redraw the same figures.
[[nodiscard]] std::string snapshots_by_run_csv(const study_data &d);

/// The name of a stop reason in runs.csv: budget, plateau, greedy_stable.
[[nodiscard]] constexpr std::string_view to_string(stop_reason r) noexcept {
    return r == stop_reason::plateau         ? "plateau"
           : r == stop_reason::greedy_stable ? "greedy_stable"
                                             : "budget";
}

/// Writes every run file (run_file_names: runs.csv, curves_by_run.csv, checks_by_run.csv,
/// snapshots_by_run.csv, sensitivity_by_run.csv, robustness_by_run.csv, adaptation_by_run.csv)
/// into `dir`, atomically.
void write_run_files(const std::filesystem::path &dir, const study_data &d);

namespace detail {

/// The comma-separated fields of a CSV line (no quoting: the study writes none).
[[nodiscard]] inline std::vector<std::string_view> csv_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t begin = 0;
    for (;;) {
        const auto comma = line.find(',', begin);
        fields.push_back(line.substr(begin, comma == std::string_view::npos ? std::string_view::npos
                                                                            : comma - begin));
        if (comma == std::string_view::npos) { return fields; }
        begin = comma + 1;
    }
}

/// Calls `row(line_number, fields)` for every data line of a CSV text after checking its header.
template<typename Row>
void for_each_csv_row(std::string_view text, std::string_view header, const std::string &file,
                      Row row) {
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
                throw parse_error{
                    parse_failure{file, 1, 0, "not a pathfinder_study file: unexpected header"}};
            }
            continue;
        }
        if (line.empty()) { continue; }
        row(line_no, csv_fields(line));
    }
}

[[nodiscard]] inline std::uint64_t csv_count(std::string_view field, const std::string &file,
                                             std::size_t line) {
    const auto v = pathfinder::parse_count(field);
    if (!v) {
        throw parse_error{parse_failure{file, line, 0, quote_token(field) + " is not a count"}};
    }
    return *v;
}

[[nodiscard]] inline double csv_number(std::string_view field, const std::string &file,
                                       std::size_t line) {
    const auto v = pathfinder::parse_finite(field);
    if (!v) {
        throw parse_error{parse_failure{file, line, 0, quote_token(field) + " is not a number"}};
    }
    return v.value;
}

/// The run key (map,algorithm,rewards,q_init,alpha,gamma,epsilon0,episodes,seed) from the
/// fields at `columns`.
[[nodiscard]] inline std::string join_key(const std::vector<std::string_view> &f,
                                          const std::size_t (&columns)[9]) {
    std::string key;
    for (std::size_t i = 0; i < 9; ++i) {
        if (i > 0) { key += ','; }
        key += f[columns[i]];
    }
    return key;
}

/// Where the key columns are in runs.csv (seed_index sits between episodes and seed).
inline constexpr std::size_t runs_key_columns[9] = {1, 2, 3, 4, 5, 6, 7, 8, 10};
/// Where the key columns are in curves_by_run.csv and checks_by_run.csv.
inline constexpr std::size_t curves_key_columns[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};

/// The run key (run_key) a row of run file `file` with fields `f` names, or an empty string
/// when the row has too few fields to name one.
[[nodiscard]] inline std::string row_key(run_file file, const std::vector<std::string_view> &f) {
    switch (file) {
    case runs_run_file:
        return f.size() > 10 ? join_key(f, runs_key_columns) : std::string{};
    case sensitivity_run_file:
        return f.size() > 10 ? "sensitivity:" + join_key(f, runs_key_columns) : std::string{};
    case robustness_run_file:
        return f.size() > 3 ? "robustness:" + std::string{f[1]} + ',' + std::string{f[2]} + ',' +
                                  std::string{f[3]}
                            : std::string{};
    case adaptation_run_file:
        return f.size() > 2 ? "adaptation:" + std::string{f[1]} + ',' + std::string{f[2]}
                            : std::string{};
    default:
        return f.size() > 10 ? join_key(f, curves_key_columns) : std::string{};
    }
}

/// The policy_snapshot of a snapshots_by_run.csv row's fields `f` on `cells`; throws
/// parse_error naming `file` and `line` for a size that does not match the map, a token that is
/// not a number, an action that is not 0-3 or -, or a path cell outside the map.
[[nodiscard]] policy_snapshot parse_snapshot(const std::vector<std::string_view> &f,
                                             const grid &cells, const std::string &file,
                                             std::size_t line);

} // namespace detail

/// What read_run_files found.
struct read_summary {
    std::size_t loaded{0};  ///< Runs of the enumeration read back.
    std::size_t foreign{0}; ///< Rows whose key is not a run of this study (ignored).
    std::size_t dropped{0}; ///< Runs left out for a problem in their rows (drop_bad_runs only).
};

/// Reads the run files (run_file_names) from `dir` into d.results, matching rows to runs by their
/// key (run_key: for main runs the columns map, algorithm, rewards, q_init, alpha, gamma,
/// epsilon0, episodes, seed). A run file of the other kinds that is missing counts as empty (its
/// runs are then run again). A run found twice with different numbers is an error (two shards
/// that disagree); the same row twice is fine. Every value is range-checked against the study
/// (steps within max_steps, the map's optimum, episodes within the run's budget, curve blocks and
/// greedy checks that add up to the episodes trained, a snapshot exactly for the first
/// algorithm's runs, executions and successes of a robustness run...). Throws parse_error naming
/// file and line for a malformed file or a value out of range, and for a file larger than
/// `max_bytes`.
read_summary read_run_files(const std::filesystem::path &dir, study_data &d,
                            std::uint64_t max_bytes = std::uint64_t{1} << 30);

/// The texts of a study's run files.
struct run_texts {
    std::string runs{};        ///< runs.csv.
    std::string curves{};      ///< curves_by_run.csv.
    std::string checks{};      ///< checks_by_run.csv.
    std::string snapshots{};   ///< snapshots_by_run.csv.
    std::string sensitivity{}; ///< sensitivity_by_run.csv.
    std::string robustness{};  ///< robustness_by_run.csv.
    std::string adaptation{};  ///< adaptation_by_run.csv.

    /// The text of run file `f`.
    [[nodiscard]] std::string &of(run_file f) noexcept {
        switch (f) {
        case curves_run_file:
            return curves;
        case checks_run_file:
            return checks;
        case snapshots_run_file:
            return snapshots;
        case sensitivity_run_file:
            return sensitivity;
        case robustness_run_file:
            return robustness;
        case adaptation_run_file:
            return adaptation;
        default:
            return runs;
        }
    }
    /// The text of run file `f`.
    [[nodiscard]] const std::string &of(run_file f) const noexcept {
        return const_cast<run_texts &>(*this).of(f);
    }
};

/// read_run_files on texts already read; `dir` names the files in errors. A run's curve blocks
/// or checks that appear again (a journal that recorded a run twice) replace the earlier ones.
/// With `drop_bad_runs` (the journal), a run whose rows fail a check is left out (counted in
/// `dropped`) instead of throwing.
read_summary read_run_texts(const run_texts &texts, const std::filesystem::path &dir, study_data &d,
                            bool drop_bad_runs = false);

} // namespace pathfinder::study

#endif
