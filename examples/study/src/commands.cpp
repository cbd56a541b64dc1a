// SPDX-License-Identifier: MIT
#include "commands.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "cli.hpp"
#include "journal.hpp"
#include "pathfinder/core/atomic_file.hpp"
#include "study.hpp"

namespace pathfinder::study {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The study.toml in `dir`, or nothing when there is none or it cannot be read.
std::optional<std::string> study_text_in(const std::filesystem::path &dir) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(dir / "study.toml", ec)) { return std::nullopt; }
    auto text =
        pathfinder::read_file_capped(dir / "study.toml", std::uint64_t{16} << 20, "study file");
    if (!text) { return std::nullopt; }
    return std::move(text.value());
}

/// The study of `settings`, loaded, its memory checked against `max_memory` before its runs
/// are enumerated (cli::usage_error naming `source` and --max-memory when it is above).
study_data prepare_within(const study_settings &settings, bool timing, unsigned threads,
                          std::uint64_t max_memory, const std::string &source) {
    return prepare_study(settings, timing, [&](const std::vector<study_map> &maps) {
        const study_cost cost = estimate_study_cost(settings, maps, threads);
        cli::memory_budget{max_memory}.check(source + ": the study (" + cost.cause + ")",
                                             cost.bytes);
    });
}

/// Runs `write`; a failure (a full disk) is rethrown saying that the finished runs are kept in
/// `journal` and how to go on.
template<typename Write>
void write_or_explain(const std::filesystem::path &journal, Write write) {
    try {
        write();
    } catch (const std::filesystem::filesystem_error &e) {
        // Not the library's raw "filesystem error: cannot create directories: ... [a] [b]".
        const std::string where =
            e.path1().empty() ? std::string{"the output"} : e.path1().string();
        throw std::runtime_error{
            fmt::format("cannot write {}: {}; the finished runs are kept in {}: make room and "
                        "rerun with --resume",
                        where, e.code().message(), journal.string())};
    } catch (const std::runtime_error &e) {
        throw std::runtime_error{
            fmt::format("{}; the finished runs are kept in {}: make room and rerun with --resume",
                        e.what(), journal.string())};
    }
}

/// The plan's runs by kind, for the first line: "1320 main, 330 sensitivity, ...".
std::string plan_text(const study_data &d) {
    std::string text;
    for (const run_kind k : run_kinds) {
        const std::size_t n = d.count(k);
        if (n == 0) { continue; }
        text += (text.empty() ? "" : ", ") + std::to_string(n) + ' ' + std::string{to_string(k)};
    }
    return text + " in the plan";
}

} // namespace

std::string to_string(shard part) {
    return std::to_string(part.index) + '/' + std::to_string(part.count);
}

void require_same_study(const std::filesystem::path &dir, const std::string &expected,
                        const std::string &what) {
    if (study_text_in(dir) != expected) {
        throw command_error{
            fmt::format("{}: {} holds a different study (its study.toml differs from {})", what,
                        dir.string(), what == "--resume" ? "this one's" : "the first directory's")};
    }
}

int run_study_command(const study_command &c, const command_context &context) {
    const auto t0 = std::chrono::steady_clock::now();
    study_settings settings = c.study_file ? load_study(*c.study_file) : study_settings{};
    if (settings.maps.empty()) { settings.maps = default_maps(c.data_root); }
    if (c.quick) { make_quick(settings); }
    if (c.seeds) { settings.seeds = *c.seeds; }
    study_data d =
        prepare_within(settings, c.timing, c.threads, c.max_memory,
                       c.study_file ? c.study_file->string() : std::string{"the default study"});

    std::size_t resumed = 0;
    const bool has_files = std::filesystem::exists(c.out / "runs.csv");
    const bool has_journal = std::filesystem::is_directory(c.out / journal_directory);
    if (!c.resume && has_journal) {
        throw command_error{fmt::format(
            "{} holds the journal of an unfinished study; rerun with --resume to finish it, "
            "or use another --out",
            c.out.string())};
    }
    if (c.resume && (has_files || has_journal)) {
        // Resuming into another study's output would silently replace it: refuse.
        require_same_study(c.out, to_study_text(d.settings), "--resume");
        if (has_files) { resumed = read_run_files(c.out, d, c.max_memory).loaded; }
        const journal_summary journal = read_journal(c.out, d, c.max_memory);
        resumed += journal.loaded;
        if (has_journal) {
            fmt::print("pathfinder_study: --resume: the journal holds {} complete run{}; {} "
                       "incomplete or inconsistent "
                       "run{} will be run again\n",
                       journal.loaded, journal.loaded == 1 ? "" : "s", journal.redone,
                       journal.redone == 1 ? "" : "s");
        }
        for (const auto &r : d.runs) {
            if (!c.part.contains(r.index) && d.results[r.index].done) {
                d.results[r.index] = run_result{};
                --resumed;
            }
        }
    }
    std::vector<std::size_t> todo;
    std::size_t in_slice = 0;
    for (const auto &r : select_shard(d.runs, c.part)) {
        ++in_slice;
        if (!d.results[r.index].done) { todo.push_back(r.index); }
    }
    fmt::print("pathfinder_study: {} runs ({}){}{}, {} thread{}, output in {}\n", in_slice,
               plan_text(d),
               c.part.whole()
                   ? std::string{}
                   : " (shard " + to_string(c.part) + " of " + std::to_string(d.runs.size()) + ")",
               resumed ? fmt::format(", {} already done", resumed) : std::string{}, c.threads,
               c.threads == 1 ? "" : "s", c.out.string());
    std::fflush(stdout);

    // The journal is opened before the first run: it is the probe that the output directory can
    // be written (a read-only directory, a file named by --out), and from here on every
    // finished run is on disk the moment it finishes. study.toml goes first, so a resume can
    // check it is the same study.
    if (!c.resume || !std::filesystem::exists(c.out / "study.toml")) {
        std::error_code ec;
        std::filesystem::create_directories(c.out, ec);
        if (ec) {
            throw command_error{c.out.string() + ": cannot create the output directory (" +
                                ec.message() + ")"};
        }
        write_file_atomically(c.out / "study.toml", to_study_text(d.settings));
    }
    run_journal journal{c.out};
    run_options run;
    run.threads = c.threads;
    run.on_finished = [&](const run_spec &r) { return journal.append(r.index, run_rows(d, r)); };
    run.stop = context.stop;
    run.max_runs = c.max_runs;
    if (context.progress) {
        run.progress = [&](std::size_t done) { context.progress(resumed + done, in_slice); };
    }
    std::size_t finished = 0;
    try {
        finished = run_runs(d.settings, d.maps, d.runs, todo, d.results, run);
    } catch (const std::runtime_error &e) {
        // A journal write failed (a full disk): what was written is kept, and says how to go on.
        throw std::runtime_error{
            fmt::format("{}; the runs finished before are kept in {}: make room and rerun with "
                        "--resume",
                        e.what(), journal.directory().string())};
    }

    run_info info;
    info.command = context.command_line;
    info.git_commit = context.git_commit;
    info.threads = c.threads;
    info.shard = to_string(c.part);
    info.complete = finished == todo.size();
    info.wall_seconds = seconds_since(t0);
    if (!info.complete) {
        write_or_explain(journal.directory(), [&]() { write_partial_outputs(c.out, d, info); });
        const int signal = context.stop_signal != nullptr ? context.stop_signal->load() : 0;
        fmt::print(stderr,
                   "pathfinder_study: {}: {} of {} runs done, written to {}; rerun with --resume "
                   "to finish\n",
                   signal != 0 ? "interrupted" : "stopped by --max-runs", resumed + finished,
                   in_slice, (c.out / "runs.csv").string());
        return signal != 0 ? 128 + signal : 3;
    }
    write_or_explain(journal.directory(), [&]() {
        if (c.part.whole()) {
            write_study_outputs(c.out, d, info);
        } else {
            write_partial_outputs(c.out, d, info);
        }
    });
    journal.remove(); // the final files now hold every run
    fmt::print("pathfinder_study: {} runs in {:.2f} s wall time ({} thread{}); {} in {}\n",
               in_slice, seconds_since(t0), c.threads, c.threads == 1 ? "" : "s",
               c.part.whole()
                   ? "report.md and all results"
                   : "shard " + to_string(c.part) + " (combine with 'pathfinder_study merge')",
               c.out.string());
    return 0;
}

int run_merge_command(const merge_command &c, const command_context &context) {
    const auto t0 = std::chrono::steady_clock::now();
    if (c.shards.empty()) { throw command_error{"merge: no shard directories given"}; }
    for (const auto &dir : c.shards) {
        if (!std::filesystem::exists(dir / "study.toml") ||
            (!std::filesystem::exists(dir / "runs.csv") &&
             !std::filesystem::exists(dir / journal_directory / "runs.csv"))) {
            throw command_error{"merge: " + dir.string() +
                                " is not a pathfinder_study output (no study.toml or runs.csv)"};
        }
    }
    const std::filesystem::path first = c.shards.front() / "study.toml";
    const std::string text = study_text_in(c.shards.front()).value_or(std::string{});
    for (const auto &dir : c.shards) {
        require_same_study(dir, text, "merge");
    }
    // An unfinished study in --out would be overwritten and could no longer be resumed.
    const bool out_journal = std::filesystem::is_directory(c.out / journal_directory);
    if (out_journal && study_text_in(c.out) != text) {
        throw command_error{fmt::format(
            "merge: {} holds the unfinished journal of another study (its study.toml "
            "differs): merging there would leave it impossible to resume; use another --out",
            c.out.string())};
    }
    study_data d =
        prepare_within(load_study(first), c.timing, c.threads, c.max_memory, first.string());
    for (const auto &dir : c.shards) {
        if (std::filesystem::exists(dir / "runs.csv")) {
            (void)read_run_files(dir, d, c.max_memory);
        }
        (void)read_journal(
            dir, d, c.max_memory); // a shard stopped before its final files keeps its runs here
    }
    std::size_t missing = 0;
    std::string example;
    for (const auto &r : d.runs) {
        if (d.results[r.index].done) { continue; }
        if (missing++ == 0) { example = run_key(d.settings, r); }
    }
    if (missing != 0) {
        throw command_error{
            fmt::format("merge: {} of {} runs are in none of the shard directories (the first: {})",
                        missing, d.runs.size(), example)};
    }
    run_info info;
    info.command = context.command_line;
    info.git_commit = context.git_commit;
    info.threads = c.threads;
    info.shard = "merged from " + std::to_string(c.shards.size()) + " directories";
    info.wall_seconds = seconds_since(t0);
    write_study_outputs(c.out, d, info);
    if (out_journal) { // the same study's journal: the merged files now hold all of its runs
        std::error_code ignored;
        std::filesystem::remove_all(c.out / journal_directory, ignored);
    }
    fmt::print("pathfinder_study merge: {} runs from {} directories in {:.2f} s; report.md and all "
               "results in {}\n",
               d.runs.size(), c.shards.size(), seconds_since(t0), c.out.string());
    return 0;
}

} // namespace pathfinder::study
