// SPDX-License-Identifier: MIT
#include "results_file.hpp"

namespace pathfinder::study {

namespace detail {

policy_snapshot parse_snapshot(const std::vector<std::string_view> &f, const grid &cells,
                               const std::string &file, std::size_t line) {
    const auto fail = [&](const std::string &what) {
        return parse_error{parse_failure{file, line, 0, what}};
    };
    if (csv_count(f[9], file, line) != static_cast<std::uint64_t>(cells.width()) ||
        csv_count(f[10], file, line) != static_cast<std::uint64_t>(cells.height())) {
        throw fail(fmt::format("the snapshot is {} x {}, the map {} x {}", f[9], f[10],
                               cells.width(), cells.height()));
    }
    const std::size_t n = cells.size();
    policy_snapshot snap;
    for (std::string_view rest = f[11];;) {
        const auto space = rest.find(' ');
        const std::string_view token = rest.substr(0, space);
        snap.max_q.push_back(token == "-" ? std::numeric_limits<double>::quiet_NaN()
                                          : csv_number(token, file, line));
        if (space == std::string_view::npos) { break; }
        rest.remove_prefix(space + 1);
    }
    if (snap.max_q.size() != n) {
        throw fail(fmt::format("max_q: expected {} values, got {}", n, snap.max_q.size()));
    }
    if (f[12].size() != n) {
        throw fail(fmt::format("greedy_action: expected {} characters, got {}", n, f[12].size()));
    }
    for (const char c : f[12]) {
        if (c != '-' && (c < '0' || c > '3')) {
            throw fail("greedy_action: " + quote_token(std::string_view{&c, 1}) +
                       " is not 0-3 or -");
        }
        snap.arrows.push_back(c == '-' ? -1 : c - '0');
    }
    for (std::string_view rest = f[13]; !rest.empty();) {
        const auto space = rest.find(' ');
        const std::uint64_t id = csv_count(rest.substr(0, space), file, line);
        if (id >= n) { throw fail(fmt::format("greedy_path: cell {} is outside the map", id)); }
        snap.path.push_back(cells.position(static_cast<cell_id>(id)));
        if (space == std::string_view::npos) { break; }
        rest.remove_prefix(space + 1);
    }
    for (std::string_view rest = f[14];;) {
        const auto space = rest.find(' ');
        snap.visits.push_back(csv_count(rest.substr(0, space), file, line));
        if (space == std::string_view::npos) { break; }
        rest.remove_prefix(space + 1);
    }
    if (snap.visits.size() != n) {
        throw fail(fmt::format("visits: expected {} counts, got {}", n, snap.visits.size()));
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (snap.visits[i] != 0 && !cells.passable(cells.position(static_cast<cell_id>(i)))) {
            throw fail(fmt::format("visits: blocked cell {} was visited", i));
        }
    }
    return snap;
}

} // namespace detail

namespace {

/// `header`, then the rows `rows(d, r)` of every run of kind `kind` with a result, in plan
/// order.
std::string by_run_csv(const study_data &d, std::string_view header,
                       std::string (*rows)(const study_data &, const run_spec &),
                       run_kind kind = run_kind::main) {
    std::string out{header};
    for (const run_spec &r : d.runs) {
        if (r.kind == kind && d.results[r.index].done) { out += rows(d, r); }
    }
    return out;
}

/// True when two records of a run agree (a run in two shards, or twice in one journal).
bool same_result(const run_result &a, const run_result &b) {
    const robustness_row &p = a.robustness, &q = b.robustness;
    const adaptation_row &u = a.adaptation, &v = b.adaptation;
    const bool same_steps =
        p.mean_steps == q.mean_steps || (std::isnan(p.mean_steps) && std::isnan(q.mean_steps));
    return a.success == b.success && a.steps == b.steps &&
           a.episodes_trained == b.episodes_trained && a.curve.size() == b.curve.size() &&
           a.snapshot == b.snapshot && p.successes == q.successes && same_steps &&
           p.mean_discounted == q.mean_discounted && p.trained == q.trained && u.found == v.found &&
           u.before_steps == v.before_steps && u.fine_tuned == v.fine_tuned &&
           u.to_optimal.episodes == v.to_optimal.episodes;
}

} // namespace

std::string run_row(const study_data &d, const run_spec &r) {
    const run_result &x = d.results[r.index];
    std::string out;
    fmt::format_to(
        std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},", r.index,
        d.maps[r.map].name, to_string(r.learner), d.settings.reward_models[r.rewards].name,
        detail::shortest(r.q_init), detail::shortest(r.alpha), detail::shortest(r.gamma),
        detail::shortest(r.epsilon0), r.episodes, r.seed_index, r.seed, x.success ? 1 : 0, x.steps);
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},,{:.3f}\n",
                   x.optimal_steps, x.success ? std::to_string(x.deviation()) : std::string{},
                   x.episodes_trained, x.stopped_early ? 1 : 0, to_string(x.reason),
                   x.training_steps, detail::shortest(x.greedy_return), x.to_success.episodes,
                   x.to_success.censored ? 1 : 0, x.to_optimal.episodes,
                   x.to_optimal.censored ? 1 : 0, detail::shortest(x.coverage),
                   detail::shortest(x.coverage_excess), d.timing ? x.train_ms : 0.0);
    return out;
}

std::string runs_csv(const study_data &d) {
    std::string out{runs_csv_header};
    for (std::size_t m = 0; m < d.maps.size(); ++m) {
        const astar_result &a = d.astar[m];
        fmt::format_to(std::back_inserter(out),
                       ",{},astar,,,,,,,,,{},{},{},{},,,,,,,,,,,,{},{:.4f}\n", d.maps[m].name,
                       a.found ? 1 : 0, a.steps, d.maps[m].optimal_steps(),
                       static_cast<std::int64_t>(a.steps) - d.maps[m].optimal_steps(), a.expansions,
                       d.timing ? a.time_ms : 0.0);
    }
    for (const run_spec &r : d.runs) {
        if (r.kind == run_kind::main && d.results[r.index].done) { out += run_row(d, r); }
    }
    return out;
}

std::string sensitivity_row(const study_data &d, const run_spec &r) { return run_row(d, r); }

std::string robustness_run_row(const study_data &d, const run_spec &r) {
    const robustness_row &x = d.results[r.index].robustness;
    return fmt::format("{},{},{},{},{},{},{},{},{},{}\n", r.index, d.maps[r.map].name,
                       detail::shortest(robustness_slips[r.slip]), robustness_policies[r.policy],
                       x.runs, x.successes,
                       std::isnan(x.mean_steps) ? std::string{} : detail::shortest(x.mean_steps),
                       detail::shortest(x.mean_discounted), x.trained, x.optimal_steps);
}

std::string adaptation_run_row(const study_data &d, const run_spec &r) {
    const adaptation_row &x = d.results[r.index].adaptation;
    return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.index,
                       d.maps[r.map].name, adaptation_changes[r.change], x.found ? 1 : 0, x.cell.x,
                       x.cell.y, x.old_optimum, x.new_optimum, x.astar_steps,
                       detail::shortest(d.timing ? x.astar_us : 0.0), x.trained,
                       x.before_success ? 1 : 0, x.before_steps, x.to_success.episodes,
                       x.to_success.censored ? 1 : 0, x.to_optimal.episodes,
                       x.to_optimal.censored ? 1 : 0, x.fine_tuned);
}

std::array<std::string, run_file_count> run_rows(const study_data &d, const run_spec &r) {
    std::array<std::string, run_file_count> rows{};
    switch (r.kind) {
    case run_kind::sensitivity:
        rows[sensitivity_run_file] = sensitivity_row(d, r);
        break;
    case run_kind::robustness:
        rows[robustness_run_file] = robustness_run_row(d, r);
        break;
    case run_kind::adaptation:
        rows[adaptation_run_file] = adaptation_run_row(d, r);
        break;
    default:
        rows[curves_run_file] = curve_rows(d, r);
        rows[checks_run_file] = check_rows(d, r);
        rows[snapshots_run_file] = snapshot_row(d, r);
        rows[runs_run_file] = run_row(d, r);
    }
    return rows;
}

std::string run_file_text(const study_data &d, run_file file) {
    switch (file) {
    case curves_run_file:
        return curves_by_run_csv(d);
    case checks_run_file:
        return checks_by_run_csv(d);
    case snapshots_run_file:
        return snapshots_by_run_csv(d);
    case sensitivity_run_file:
        return by_run_csv(d, sensitivity_by_run_header, sensitivity_row, run_kind::sensitivity);
    case robustness_run_file:
        return by_run_csv(d, robustness_by_run_header, robustness_run_row, run_kind::robustness);
    case adaptation_run_file:
        return by_run_csv(d, adaptation_by_run_header, adaptation_run_row, run_kind::adaptation);
    default:
        return runs_csv(d);
    }
}

std::string curve_rows(const study_data &d, const run_spec &r) {
    const run_result &x = d.results[r.index];
    std::string out;
    const std::string key = run_key(d.settings, r);
    const std::uint64_t size = curve_block_size(r.episodes, d.settings.curve_points);
    for (std::size_t b = 0; b < x.curve.size(); ++b) {
        const curve_block &c = x.curve[b];
        fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{}\n", key, b, b * size,
                       c.episodes, c.successes, c.steps, detail::shortest(c.returns));
    }
    return out;
}

std::string curves_by_run_csv(const study_data &d) {
    return by_run_csv(d, curves_by_run_header, curve_rows);
}

std::string check_rows(const study_data &d, const run_spec &r) {
    const run_result &x = d.results[r.index];
    std::string out;
    const std::string key = run_key(d.settings, r);
    for (const greedy_check &c : x.checks) {
        fmt::format_to(std::back_inserter(out), "{},{},{},{}\n", key, c.episode, c.success ? 1 : 0,
                       c.steps);
    }
    return out;
}

std::string checks_by_run_csv(const study_data &d) {
    return by_run_csv(d, checks_by_run_header, check_rows);
}

std::string snapshot_row(const study_data &d, const run_spec &r) {
    const policy_snapshot &snap = d.results[r.index].snapshot;
    if (snap.empty()) { return {}; }
    const grid &cells = d.maps[r.map].cells;
    std::string out = run_key(d.settings, r);
    fmt::format_to(std::back_inserter(out), ",{},{},", cells.width(), cells.height());
    for (std::size_t i = 0; i < snap.max_q.size(); ++i) {
        if (i > 0) { out += ' '; }
        if (std::isnan(snap.max_q[i])) {
            out += '-';
        } else {
            fmt::format_to(std::back_inserter(out), "{}",
                           snap.max_q[i]); // shortest text that reads back exactly
        }
    }
    out += ',';
    for (const int a : snap.arrows) {
        out += a >= 0 && a <= 3 ? static_cast<char>('0' + a) : '-';
    }
    out += ',';
    for (std::size_t k = 0; k < snap.path.size(); ++k) {
        if (k > 0) { out += ' '; }
        out += std::to_string(cells.id(snap.path[k]));
    }
    out += ',';
    for (std::size_t i = 0; i < snap.visits.size(); ++i) {
        if (i > 0) { out += ' '; }
        out += std::to_string(snap.visits[i]);
    }
    out += '\n';
    return out;
}

std::string snapshots_by_run_csv(const study_data &d) {
    return by_run_csv(d, snapshots_by_run_header, snapshot_row);
}

void write_run_files(const std::filesystem::path &dir, const study_data &d) {
    // runs.csv last: a directory with a runs.csv holds the other files too.
    for (const run_file f :
         {curves_run_file, checks_run_file, snapshots_run_file, sensitivity_run_file,
          robustness_run_file, adaptation_run_file, runs_run_file}) {
        write_file_atomically(dir / run_file_names[f], run_file_text(d, f));
    }
}

read_summary read_run_files(const std::filesystem::path &dir, study_data &d,
                            std::uint64_t max_bytes) {
    run_texts texts;
    for (std::size_t i = 0; i < run_file_count; ++i) {
        const auto f = static_cast<run_file>(i);
        const bool optional = i >= sensitivity_run_file;
        std::error_code ec;
        if (optional && !std::filesystem::exists(dir / run_file_names[f], ec)) { continue; }
        auto read =
            pathfinder::read_file_capped(dir / run_file_names[f], max_bytes, "study output file");
        if (!read) { throw parse_error{read.error()}; }
        texts.of(f) = std::move(read.value());
    }
    return read_run_texts(texts, dir, d);
}

read_summary read_run_texts(const run_texts &texts, const std::filesystem::path &dir, study_data &d,
                            bool drop_bad_runs) {
    const study_settings &s = d.settings;
    std::unordered_map<std::string, std::size_t> index;
    index.reserve(d.runs.size());
    for (const auto &r : d.runs) {
        index.emplace(run_key(s, r), r.index);
    }
    read_summary summary;
    const std::string runs_file = (dir / "runs.csv").string();
    std::vector<run_result> fresh(d.results.size());
    std::vector<std::string> bad(d.results.size()); // the first problem of a run, when dropped
    // A row's problems: thrown as a parse_error naming the file and line, or (drop_bad_runs, the
    // journal) the run is dropped and redone.
    const auto guarded = [&](std::size_t run, auto body) {
        if (!drop_bad_runs) {
            body();
            return;
        }
        try {
            body();
        } catch (const parse_error &e) {
            if (bad[run].empty()) { bad[run] = e.what(); }
        }
    };
    const auto flag = [](std::string_view field, const std::string &file, std::size_t line,
                         const char *name) {
        if (field != "0" && field != "1") {
            throw parse_error{parse_failure{
                file, line, 0, std::string{name} + ": expected 0 or 1, got " + quote_token(field)}};
        }
        return field == "1";
    };
    const auto at_most = [](std::uint64_t v, std::uint64_t high, const std::string &file,
                            std::size_t line, const char *name) {
        if (v > high) {
            throw parse_error{
                parse_failure{file, line, 0, fmt::format("{}: {} is above {}", name, v, high)}};
        }
        return v;
    };
    // runs.csv and sensitivity_by_run.csv share their columns; a sensitivity run's key is its
    // main run's with the kind in front (run_key), and it trained its whole budget.
    const auto read_runs_rows = [&](const std::string &text, std::string_view header,
                                    const std::string &rows_file, const std::string &prefix) {
        detail::for_each_csv_row(
            text, header, rows_file, [&](std::size_t line, const std::vector<std::string_view> &f) {
                if (f.size() != runs_csv_columns) {
                    throw parse_error{
                        parse_failure{rows_file, line, 0,
                                      "expected " + std::to_string(runs_csv_columns) + " columns"}};
                }
                if (prefix.empty() && f[2] == "astar") { return; }
                const std::string key = prefix + detail::join_key(f, detail::runs_key_columns);
                const auto it = index.find(key);
                if (it == index.end()) {
                    ++summary.foreign;
                    return;
                }
                const run_spec &r = d.runs[it->second];
                guarded(r.index, [&]() {
                    const auto fail = [&](const std::string &what) {
                        return parse_error{parse_failure{rows_file, line, 0, what}};
                    };
                    if (detail::csv_count(f[0], rows_file, line) != r.index) {
                        throw fail(fmt::format("run: expected {}", r.index));
                    }
                    run_result x;
                    x.done = true;
                    x.success = flag(f[11], rows_file, line, "success");
                    x.steps = static_cast<std::uint32_t>(
                        at_most(detail::csv_count(f[12], rows_file, line), s.max_steps, rows_file,
                                line, "steps"));
                    const std::int32_t optimal = d.maps[r.map].optimal_steps();
                    if (detail::csv_count(f[13], rows_file, line) !=
                        static_cast<std::uint64_t>(optimal)) {
                        throw fail(fmt::format("optimal_steps: expected {} (the map's)", optimal));
                    }
                    x.optimal_steps = optimal;
                    if (f[14] != (x.success ? std::to_string(x.deviation()) : std::string{})) {
                        throw fail("deviation: does not match steps - optimal_steps");
                    }
                    x.episodes_trained = at_most(detail::csv_count(f[15], rows_file, line),
                                                 r.episodes, rows_file, line, "episodes_trained");
                    if (x.episodes_trained == 0) {
                        throw fail("episodes_trained: a run trains at least one episode");
                    }
                    x.stopped_early = flag(f[16], rows_file, line, "stopped_early");
                    x.reason =
                        f[17] == "plateau"         ? stop_reason::plateau
                        : f[17] == "greedy_stable" ? stop_reason::greedy_stable
                        : f[17] == "budget"
                            ? stop_reason::budget
                            : throw fail("stop_reason: expected budget, plateau or greedy_stable");
                    if (x.stopped_early != (x.reason != stop_reason::budget) ||
                        (x.reason == stop_reason::budget && x.episodes_trained != r.episodes)) {
                        throw fail("stopped_early, stop_reason and episodes_trained disagree");
                    }
                    x.training_steps =
                        at_most(detail::csv_count(f[18], rows_file, line),
                                x.episodes_trained * static_cast<std::uint64_t>(s.max_steps),
                                rows_file, line, "training_steps");
                    x.greedy_return = detail::csv_number(f[19], rows_file, line);
                    const auto censored = [&](std::size_t at, const char *name) {
                        const censored_count c{at_most(detail::csv_count(f[at], rows_file, line),
                                                       x.episodes_trained, rows_file, line, name),
                                               flag(f[at + 1], rows_file, line, name)};
                        if (c.censored && c.episodes != x.episodes_trained) {
                            throw fail(std::string{name} + ": censored below episodes_trained");
                        }
                        return c;
                    };
                    x.to_success = censored(20, "to_success");
                    x.to_optimal = censored(22, "to_optimal");
                    x.coverage = detail::csv_number(f[24], rows_file, line);
                    if (!(x.coverage >= 0.0 && x.coverage <= 1.0)) {
                        throw fail("coverage: outside [0, 1]");
                    }
                    x.coverage_excess = detail::csv_number(f[25], rows_file, line);
                    if (!(x.coverage_excess >= 0.0)) { throw fail("coverage_excess: below 0"); }
                    x.train_ms = detail::csv_number(f[27], rows_file, line);
                    if (!(x.train_ms >= 0.0)) { throw fail("train_ms: below 0"); }
                    if (r.kind == run_kind::sensitivity && x.stopped_early) {
                        throw fail("a sensitivity run trains its whole budget");
                    }
                    fresh[r.index] = std::move(x);
                });
            });
    };
    read_runs_rows(texts.runs, runs_csv_header, runs_file, "");
    read_runs_rows(texts.sensitivity, sensitivity_by_run_header,
                   (dir / run_file_names[sensitivity_run_file]).string(), "sensitivity:");
    // The protocol runs' rows: the key (kind, map and the protocol's columns), the run index,
    // then each value range-checked.
    const auto protocol_row = [&](const std::vector<std::string_view> &f, std::size_t columns,
                                  run_file file_kind, const std::string &file,
                                  std::size_t line) -> const run_spec * {
        if (f.size() != columns) {
            throw parse_error{
                parse_failure{file, line, 0, "expected " + std::to_string(columns) + " columns"}};
        }
        const auto it = index.find(detail::row_key(file_kind, f));
        if (it == index.end()) {
            ++summary.foreign;
            return nullptr;
        }
        return &d.runs[it->second];
    };
    const auto integer_in = [](std::string_view field, std::int64_t low, std::int64_t high,
                               const std::string &file, std::size_t line, const char *name) {
        const auto v = pathfinder::parse_integer(field);
        if (!v || *v < low || *v > high) {
            throw parse_error{parse_failure{file, line, 0,
                                            fmt::format("{}: {} is not an integer in [{}, {}]",
                                                        name, quote_token(field), low, high)}};
        }
        return *v;
    };
    const std::string robustness_file = (dir / run_file_names[robustness_run_file]).string();
    detail::for_each_csv_row(
        texts.robustness, robustness_by_run_header, robustness_file,
        [&](std::size_t line, const std::vector<std::string_view> &f) {
            const run_spec *found = protocol_row(f, 10, robustness_run_file, robustness_file, line);
            if (found == nullptr) { return; }
            const run_spec &r = *found;
            guarded(r.index, [&]() {
                const std::string &file = robustness_file;
                if (detail::csv_count(f[0], file, line) != r.index) {
                    throw parse_error{
                        parse_failure{file, line, 0, fmt::format("run: expected {}", r.index)}};
                }
                const auto cells = static_cast<std::int64_t>(d.maps[r.map].cells.size());
                robustness_row x;
                x.map = r.map;
                x.slip = robustness_slips[r.slip];
                x.policy = r.policy;
                x.runs = static_cast<std::uint32_t>(integer_in(
                    f[4], robustness_executions, robustness_executions, file, line, "executions"));
                x.successes = static_cast<std::uint32_t>(
                    integer_in(f[5], 0, x.runs, file, line, "successes"));
                x.mean_steps = f[6].empty() ? std::numeric_limits<double>::quiet_NaN()
                                            : detail::csv_number(f[6], file, line);
                if (f[6].empty() != (x.successes == 0) ||
                    !(f[6].empty() || (x.mean_steps >= 1.0 && x.mean_steps <= s.max_steps))) {
                    throw parse_error{parse_failure{
                        file, line, 0,
                        "mean_steps_success: expected the mean steps of the successes (empty "
                        "without one)"}};
                }
                x.mean_discounted = detail::csv_number(f[7], file, line);
                x.trained = at_most(detail::csv_count(f[8], file, line), r.episodes, file, line,
                                    "episodes_trained");
                if ((x.trained == 0) != (r.policy != 0)) {
                    throw parse_error{parse_failure{
                        file, line, 0, "episodes_trained: only the learned policy trains"}};
                }
                x.optimal_steps = static_cast<std::int32_t>(
                    integer_in(f[9], -1, cells, file, line, "optimal_steps"));
                fresh[r.index].done = true;
                fresh[r.index].robustness = x;
            });
        });
    const std::string adaptation_file = (dir / run_file_names[adaptation_run_file]).string();
    detail::for_each_csv_row(
        texts.adaptation, adaptation_by_run_header, adaptation_file,
        [&](std::size_t line, const std::vector<std::string_view> &f) {
            const run_spec *found = protocol_row(f, 18, adaptation_run_file, adaptation_file, line);
            if (found == nullptr) { return; }
            const run_spec &r = *found;
            guarded(r.index, [&]() {
                const std::string &file = adaptation_file;
                if (detail::csv_count(f[0], file, line) != r.index) {
                    throw parse_error{
                        parse_failure{file, line, 0, fmt::format("run: expected {}", r.index)}};
                }
                const grid &cells = d.maps[r.map].cells;
                const auto n = static_cast<std::int64_t>(cells.size());
                adaptation_row x;
                x.map = r.map;
                x.change = r.change;
                x.found = flag(f[3], file, line, "found");
                x.cell.x = static_cast<std::int32_t>(
                    integer_in(f[4], 0, cells.width() - 1, file, line, "cell_x"));
                x.cell.y = static_cast<std::int32_t>(
                    integer_in(f[5], 0, cells.height() - 1, file, line, "cell_y"));
                x.old_optimum =
                    static_cast<std::int32_t>(integer_in(f[6], -1, n, file, line, "old_optimum"));
                x.new_optimum =
                    static_cast<std::int32_t>(integer_in(f[7], -1, n, file, line, "new_optimum"));
                x.astar_steps =
                    static_cast<std::uint32_t>(integer_in(f[8], 0, n, file, line, "astar_steps"));
                x.astar_us = detail::csv_number(f[9], file, line);
                if (!(x.astar_us >= 0.0)) {
                    throw parse_error{parse_failure{file, line, 0, "astar_us: below 0"}};
                }
                x.trained = at_most(detail::csv_count(f[10], file, line), r.episodes, file, line,
                                    "episodes_trained");
                if (x.trained == 0) {
                    throw parse_error{parse_failure{
                        file, line, 0, "episodes_trained: a run trains at least one episode"}};
                }
                x.before_success = flag(f[11], file, line, "before_success");
                x.before_steps = static_cast<std::uint32_t>(at_most(
                    detail::csv_count(f[12], file, line), s.max_steps, file, line, "before_steps"));
                x.fine_tuned = at_most(detail::csv_count(f[17], file, line), r.episodes, file, line,
                                       "fine_tune_episodes");
                const auto censored = [&](std::size_t at, const char *name) {
                    const censored_count c{at_most(detail::csv_count(f[at], file, line),
                                                   x.fine_tuned, file, line, name),
                                           flag(f[at + 1], file, line, name)};
                    if (c.censored && c.episodes != x.fine_tuned) {
                        throw parse_error{parse_failure{file, line, 0,
                                                        std::string{name} +
                                                            ": censored below fine_tune_episodes"}};
                    }
                    return c;
                };
                x.to_success = censored(13, "to_success");
                x.to_optimal = censored(15, "to_optimal");
                fresh[r.index].done = true;
                fresh[r.index].adaptation = x;
            });
        });
    // The rows of a run's curves, checks or snapshot whose run has a runs.csv row.
    const auto for_each_run_row = [&](const std::string &text, std::string_view header,
                                      std::size_t columns, const std::string &file, auto row) {
        detail::for_each_csv_row(
            text, header, file, [&](std::size_t line, const std::vector<std::string_view> &f) {
                if (f.size() != columns) {
                    if (drop_bad_runs) {
                        return;
                    } // the journal reader checked every row's key already
                    throw parse_error{parse_failure{
                        file, line, 0, "expected " + std::to_string(columns) + " columns"}};
                }
                const auto it = index.find(detail::join_key(f, detail::curves_key_columns));
                if (it != index.end() && fresh[it->second].done) {
                    guarded(it->second, [&]() { row(it->second, line, f); });
                }
            });
    };
    const std::string curves_file = (dir / "curves_by_run.csv").string();
    for_each_run_row(
        texts.curves, curves_by_run_header, 15, curves_file,
        [&](std::size_t run, std::size_t line, const std::vector<std::string_view> &f) {
            const run_spec &r = d.runs[run];
            const std::uint64_t size = curve_block_size(r.episodes, s.curve_points);
            auto &curve = fresh[run].curve;
            const std::uint64_t b = detail::csv_count(f[9], curves_file, line);
            // Block 0 starts a run's record anew: a journal can hold the blocks of a run twice when
            // a kill fell between its rows and its runs row (the run was then run again).
            if (b == 0) { curve.clear(); }
            if (b != curve.size()) {
                throw parse_error{parse_failure{curves_file, line, 0, "curve blocks out of order"}};
            }
            if (detail::csv_count(f[10], curves_file, line) != b * size) {
                throw parse_error{parse_failure{
                    curves_file, line, 0, fmt::format("first_episode: expected {}", b * size)}};
            }
            const std::uint64_t episodes = at_most(detail::csv_count(f[11], curves_file, line),
                                                   size, curves_file, line, "block_episodes");
            const std::uint64_t successes = at_most(detail::csv_count(f[12], curves_file, line),
                                                    episodes, curves_file, line, "successes");
            const std::uint64_t steps = at_most(detail::csv_count(f[13], curves_file, line),
                                                episodes * static_cast<std::uint64_t>(s.max_steps),
                                                curves_file, line, "steps");
            curve.push_back(curve_block{episodes, successes, steps,
                                        detail::csv_number(f[14], curves_file, line)});
        });
    const std::string checks_file = (dir / "checks_by_run.csv").string();
    for_each_run_row(
        texts.checks, checks_by_run_header, 12, checks_file,
        [&](std::size_t run, std::size_t line, const std::vector<std::string_view> &f) {
            auto &checks = fresh[run].checks;
            const std::uint64_t episode = detail::csv_count(f[9], checks_file, line);
            if (!checks.empty() && episode <= checks.back().episode) {
                checks.clear();
            } // a run recorded again
            const std::uint64_t expected =
                (checks.size() + 1) * static_cast<std::uint64_t>(s.greedy_stop.every);
            if (episode != expected || episode > fresh[run].episodes_trained) {
                throw parse_error{parse_failure{
                    checks_file, line, 0,
                    fmt::format("episode: {} is not the next greedy check of the run", episode)}};
            }
            checks.push_back(greedy_check{
                episode, flag(f[10], checks_file, line, "success"),
                static_cast<std::uint32_t>(at_most(detail::csv_count(f[11], checks_file, line),
                                                   s.max_steps, checks_file, line, "steps"))});
        });
    const std::string snapshots_file = (dir / "snapshots_by_run.csv").string();
    for_each_run_row(
        texts.snapshots, snapshots_by_run_header, 15, snapshots_file,
        [&](std::size_t run, std::size_t line, const std::vector<std::string_view> &f) {
            // A snapshot recorded again (a run run twice) replaces the earlier one.
            policy_snapshot snap =
                detail::parse_snapshot(f, d.maps[d.runs[run].map].cells, snapshots_file, line);
            if (snap.path.size() > static_cast<std::size_t>(s.max_steps) + 1 ||
                (!snap.path.empty() && snap.path.front() != d.maps[d.runs[run].map].start)) {
                throw parse_error{parse_failure{snapshots_file, line, 0,
                                                "greedy_path: not a rollout from the start"}};
            }
            fresh[run].snapshot = std::move(snap);
        });
    // What a run's rows must add up to: its curve covers the episodes it trained, block by
    // block; it has every greedy check; the first algorithm's runs have a snapshot.
    for (std::size_t i = 0; i < fresh.size(); ++i) {
        run_result &x = fresh[i];
        // Only a main run has curves, checks and a snapshot (the protocol kinds have one row).
        if (!x.done || !bad[i].empty() || d.runs[i].kind != run_kind::main) { continue; }
        const run_spec &r = d.runs[i];
        const std::uint64_t size = curve_block_size(r.episodes, s.curve_points);
        std::uint64_t total = 0;
        bool blocks = x.curve.size() == (x.episodes_trained + size - 1) / size;
        for (std::size_t b = 0; b < x.curve.size() && blocks; ++b) {
            total += x.curve[b].episodes;
            blocks = b + 1 == x.curve.size() || x.curve[b].episodes == size;
        }
        std::string problem;
        if (!blocks || total != x.episodes_trained) {
            problem = "its curve blocks do not add up to the episodes it trained";
        } else if (x.checks.size() !=
                   (s.greedy_stop.checks() ? x.episodes_trained / s.greedy_stop.every : 0)) {
            problem = "its greedy checks are incomplete";
        } else if (x.snapshot.empty() == captures_snapshot(s, r)) {
            problem = captures_snapshot(s, r) ? "it has no policy snapshot"
                                              : "it has a policy snapshot it should not have";
        }
        if (problem.empty()) { continue; }
        if (!drop_bad_runs) {
            throw parse_error{
                parse_failure{runs_file, 0, 0, "run " + run_key(s, r) + ": " + problem}};
        }
        bad[i] = problem;
    }
    for (std::size_t i = 0; i < fresh.size(); ++i) {
        if (!fresh[i].done) { continue; }
        if (!bad[i].empty()) {
            ++summary.dropped;
            continue;
        }
        run_result &old = d.results[i];
        if (old.done && !same_result(old, fresh[i])) {
            throw parse_error{parse_failure{runs_file, 0, 0,
                                            "run " + run_key(s, d.runs[i]) +
                                                " is recorded twice with different results"}};
        }
        if (!old.done) {
            old = std::move(fresh[i]);
            ++summary.loaded;
        }
    }
    return summary;
}

} // namespace pathfinder::study
