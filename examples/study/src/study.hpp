// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_STUDY_HPP
#define PATHFINDER_STUDY_STUDY_HPP

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "adaptation.hpp"
#include "aggregate.hpp"
#include "budget.hpp"
#include "figures.hpp"
#include "findings.hpp"
#include "fwd.hpp"
#include "pathfinder/core/atomic_file.hpp"
#include "quality.hpp"
#include "question_figures.hpp"
#include "report.hpp"
#include "results_file.hpp"
#include "robustness.hpp"
#include "run_kinds.hpp"
#include "runner.hpp"
#include "runs.hpp"
#include "settings.hpp"
#include "study_file.hpp"
#include "summary.hpp"
#include "tables.hpp"

namespace pathfinder::study {

/// A study ready to run: the maps loaded, A* run on each, every run enumerated, no results yet.
/// Throws parse_error for a map that cannot be used. `before_runs`, when set, is called with
/// the loaded maps before anything is allocated for the runs (the memory budget's check, see
/// estimate_study_cost); what it throws goes through.
[[nodiscard]] study_data
prepare_study(const study_settings &settings, bool timing = true,
              const std::function<void(const std::vector<study_map> &)> &before_runs = {});

/// The files of a shard (or of an interrupted run): the run files (run_file_names), study.toml
/// and manifest.json, enough for `merge` and `--resume`.
void write_partial_outputs(const std::filesystem::path &dir, const study_data &d,
                           const run_info &info);

/// Every output of a study into `dir`, each file written atomically, from one study_summary:
/// the run files (run_file_names), study.toml, early_stopping.csv, curves.csv,
/// summary.csv, success_by_config.csv, table_summary.tex, stats.csv, stats.md, figures/*.svg
/// with *.dat, report.md and, last, manifest.json. Apart from manifest.json (threads, wall time,
/// command) and the timing columns of runs.csv, the files depend only on the results, so they are
/// the same byte for byte whatever the thread count, sharding or resumption.
void write_study_outputs(const std::filesystem::path &dir, const study_data &d,
                         const run_info &info);

} // namespace pathfinder::study

#endif
