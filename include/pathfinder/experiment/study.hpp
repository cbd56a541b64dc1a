// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_EXPERIMENT_STUDY_HPP
#define PATHFINDER_EXPERIMENT_STUDY_HPP

#include <filesystem>
#include <string>
#include <vector>

#include "../io/atomic_file.hpp"
#include "aggregate.hpp"
#include "figures.hpp"
#include "fwd.hpp"
#include "report.hpp"
#include "results_file.hpp"
#include "runner.hpp"
#include "runs.hpp"
#include "settings.hpp"
#include "study_file.hpp"
#include "tables.hpp"

namespace pathfinder::experiment {

/// A study ready to run: the maps loaded, A* run on each, every run enumerated, no results yet.
/// Throws parse_error for a map that cannot be used.
[[nodiscard]] inline study_data prepare_study(const study_settings &settings, bool timing = true) {
    study_data d;
    d.settings = settings;
    d.timing = timing;
    d.maps = load_study_maps(settings);
    for (const auto &m : d.maps) { d.astar.push_back(run_astar(m, timing ? 200 : 1)); } // untimed: one search
    d.runs = enumerate_runs(settings);
    d.results.assign(d.runs.size(), run_result{});
    return d;
}

/// The files of a shard (or of an interrupted run): runs.csv, curves_by_run.csv, study.txt and
/// manifest.json, enough for `merge` and `--resume`.
inline void write_partial_outputs(const std::filesystem::path &dir, const study_data &d, const run_info &info) {
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    io::write_file_atomically(dir / "study.txt", to_study_text(d.settings));
    io::write_file_atomically(dir / "manifest.json", manifest_json(d, info));
}

/// Every output of a study into `dir`, each file written atomically: runs.csv,
/// curves_by_run.csv, study.txt, curves.csv, summary.csv, success_by_config.csv,
/// table_summary.tex, stats.csv, stats.md, figures/*.svg with *.dat, report.md and, last,
/// manifest.json. Apart from manifest.json (threads, wall time, command) and the timing columns
/// of runs.csv, the files depend only on the results, so they are the same byte for byte
/// whatever the thread count, sharding or resumption.
inline void write_study_outputs(const std::filesystem::path &dir, const study_data &d, const run_info &info) {
    std::filesystem::create_directories(dir);
    write_run_files(dir, d);
    io::write_file_atomically(dir / "study.txt", to_study_text(d.settings));
    io::write_file_atomically(dir / "curves.csv", curves_csv(d));
    io::write_file_atomically(dir / "summary.csv", summary_csv(d));
    io::write_file_atomically(dir / "success_by_config.csv", success_by_config_csv(d));
    io::write_file_atomically(dir / "table_summary.tex", table_summary_tex(d));
    const std::vector<comparison> rows = comparisons(d);
    io::write_file_atomically(dir / "stats.csv", stats_csv(rows));
    io::write_file_atomically(dir / "stats.md", stats_md(d, rows));
    const std::vector<figure_file> figures = write_figures(dir, d);
    io::write_file_atomically(dir / "report.md", report_md(d, rows, figures, info));
    io::write_file_atomically(dir / "manifest.json", manifest_json(d, info));
}

} // namespace pathfinder::experiment

#endif
