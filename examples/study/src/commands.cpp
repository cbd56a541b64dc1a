// SPDX-License-Identifier: MIT
#include "commands.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>

#include "pathfinder/core/atomic_file.hpp"
#include "journal.hpp"
#include "study.hpp"

namespace pathfinder::experiment {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

std::string to_string(shard part) { return std::to_string(part.index) + '/' + std::to_string(part.count); }

void require_same_study(const std::filesystem::path &dir, const std::string &expected, const std::string &what) {
    const auto file = dir / "study.toml";
    if (!std::filesystem::exists(file) || read_file(file) != expected) {
        throw command_error{fmt::format("{}: {} holds a different study (its study.toml differs from {})", what,
                                        dir.string(), what == "--resume" ? "this one's" : "the first directory's")};
    }
}

int run_study_command(const study_command &c, const command_context &context) {
    const auto t0 = std::chrono::steady_clock::now();
    study_settings settings = c.study_file ? load_study(*c.study_file) : study_settings{};
    if (settings.maps.empty()) { settings.maps = default_maps(c.data_root); }
    if (c.quick) { make_quick(settings); }
    if (c.seeds) { settings.seeds = *c.seeds; }
    study_data d = prepare_study(settings, c.timing);

    std::size_t resumed = 0;
    const bool has_files = std::filesystem::exists(c.out / "runs.csv");
    const bool has_journal = std::filesystem::exists(c.out / journal_directory / "runs.csv");
    if (!c.resume && has_journal) {
        throw command_error{fmt::format("{} holds the journal of an unfinished study; rerun with --resume to finish it, "
                                        "or use another --out",
                                        c.out.string())};
    }
    if (c.resume && (has_files || has_journal)) {
        // Resuming into another study's output would silently replace it: refuse.
        require_same_study(c.out, to_study_text(d.settings), "--resume");
        if (has_files) { resumed = read_run_files(c.out, d).loaded; }
        resumed += read_journal(c.out, d).loaded;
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
    fmt::print("pathfinder_study: {} runs{}{}, {} thread{}, output in {}\n", in_slice,
               c.part.whole() ? std::string{}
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
        if (ec) { throw command_error{c.out.string() + ": cannot create the output directory (" + ec.message() + ")"}; }
        write_file_atomically(c.out / "study.toml", to_study_text(d.settings));
    }
    run_journal journal{c.out};
    run_options run;
    run.threads = c.threads;
    run.on_finished = [&](const run_spec &r) {
        return journal.append(curve_rows(d, r), check_rows(d, r), snapshot_row(d, r), run_row(d, r));
    };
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
        throw std::runtime_error{fmt::format("{}; the runs finished before are kept in {}: make room and rerun with "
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
        write_partial_outputs(c.out, d, info);
        const int signal = context.stop_signal != nullptr ? context.stop_signal->load() : 0;
        fmt::print(stderr, "pathfinder_study: {}: {} of {} runs done, written to {}; rerun with --resume to finish\n",
                   signal != 0 ? "interrupted" : "stopped by --max-runs", resumed + finished, in_slice,
                   (c.out / "runs.csv").string());
        return signal != 0 ? 128 + signal : 3;
    }
    if (c.part.whole()) {
        write_study_outputs(c.out, d, info);
    } else {
        write_partial_outputs(c.out, d, info);
    }
    journal.remove(); // the final files now hold every run
    fmt::print("pathfinder_study: {} runs in {:.2f} s wall time ({} thread{}); {} in {}\n", in_slice, seconds_since(t0),
               c.threads, c.threads == 1 ? "" : "s",
               c.part.whole() ? "report.md and all results"
                              : "shard " + to_string(c.part) + " (combine with 'pathfinder_study merge')",
               c.out.string());
    return 0;
}

int run_merge_command(const merge_command &c, const command_context &context) {
    const auto t0 = std::chrono::steady_clock::now();
    if (c.shards.empty()) { throw command_error{"merge: no shard directories given"}; }
    for (const auto &dir : c.shards) {
        if (!std::filesystem::exists(dir / "study.toml") ||
            (!std::filesystem::exists(dir / "runs.csv") && !std::filesystem::exists(dir / journal_directory / "runs.csv"))) {
            throw command_error{"merge: " + dir.string() + " is not a pathfinder_study output (no study.toml or runs.csv)"};
        }
    }
    const std::filesystem::path first = c.shards.front() / "study.toml";
    const std::string text = read_file(first);
    for (const auto &dir : c.shards) { require_same_study(dir, text, "merge"); }
    study_data d = prepare_study(load_study(first), c.timing);
    for (const auto &dir : c.shards) {
        (void)read_run_files(dir, d);
        (void)read_journal(dir, d); // a shard stopped before its final files keeps its runs here
    }
    std::size_t missing = 0;
    std::string example;
    for (const auto &r : d.runs) {
        if (d.results[r.index].done) { continue; }
        if (missing++ == 0) { example = run_key(d.settings, r); }
    }
    if (missing != 0) {
        throw command_error{fmt::format("merge: {} of {} runs are in none of the shard directories (the first: {})",
                                        missing, d.runs.size(), example)};
    }
    run_info info;
    info.command = context.command_line;
    info.git_commit = context.git_commit;
    info.threads = c.threads;
    info.shard = "merged from " + std::to_string(c.shards.size()) + " directories";
    info.wall_seconds = seconds_since(t0);
    write_study_outputs(c.out, d, info);
    fmt::print("pathfinder_study merge: {} runs from {} directories in {:.2f} s; report.md and all results in {}\n",
               d.runs.size(), c.shards.size(), seconds_since(t0), c.out.string());
    return 0;
}

} // namespace pathfinder::experiment
