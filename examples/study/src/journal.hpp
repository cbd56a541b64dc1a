// SPDX-License-Identifier: MIT
// The study journal: every finished run is appended to the output directory the moment it
// finishes, so an interruption of any kind (Ctrl-C twice, kill -9, a full disk) loses at most
// the runs still in flight, and --resume picks up from it.
#ifndef PATHFINDER_EXPERIMENT_JOURNAL_HPP
#define PATHFINDER_EXPERIMENT_JOURNAL_HPP

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>

#include "results_file.hpp"

namespace pathfinder::experiment {

/// Name of the journal's directory inside a study's output directory. It holds runs.csv,
/// curves_by_run.csv, checks_by_run.csv and snapshots_by_run.csv in the formats of the files of
/// the same names, appended run by run (a run's curve, check and snapshot rows first, then its
/// runs row, so a run counts only once all of it is there).
inline constexpr const char *journal_directory = "journal";

/// Appends finished runs to the journal of an output directory. Thread-safe.
class run_journal {
public:
    /// Opens the journal of `out_dir` for appending, creating the directories and the files
    /// (with their headers) when missing. Throws std::runtime_error naming the file and the
    /// system's reason when the directory cannot be written: this is the writability probe a
    /// study makes before its first run.
    explicit run_journal(const std::filesystem::path &out_dir);
    run_journal(const run_journal &) = delete;
    run_journal &operator=(const run_journal &) = delete;
    /// Closes the files.
    ~run_journal();

    /// Appends one finished run (its curves_by_run.csv, checks_by_run.csv and
    /// snapshots_by_run.csv rows, then its runs.csv row) and hands them to the operating system
    /// at once (fflush), so a killed process keeps them. Returns an empty string, or a message
    /// naming the file and the system's reason (a full disk); after a failure every later append
    /// fails too.
    [[nodiscard]] std::string append(const std::string &curve_rows, const std::string &check_rows,
                                     const std::string &snapshot_rows, const std::string &run_row);

    /// Closes the journal and deletes it (once the final files hold everything).
    void remove();

    /// The journal's directory.
    [[nodiscard]] const std::filesystem::path &directory() const noexcept { return dir_; }

private:
    std::filesystem::path dir_;
    std::FILE *curves_{nullptr};
    std::FILE *checks_{nullptr};
    std::FILE *snapshots_{nullptr};
    std::FILE *runs_{nullptr};
    std::string failure_{};
    std::mutex mutex_{};
};

/// Reads the journal of `out_dir` (if there is one) into d.results, like read_run_files; a
/// last line cut short by a kill is dropped, and a run whose runs row is missing does not count.
read_summary read_journal(const std::filesystem::path &out_dir, study_data &d);

} // namespace pathfinder::experiment

#endif
