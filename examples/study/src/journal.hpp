// SPDX-License-Identifier: MIT
// The study journal: every finished run is appended to the output directory the moment it
// finishes, its rows first and then a commit record that carries where they are and their
// checksum, so an interruption of any kind (Ctrl-C twice, kill -9, a full disk, a power cut, a
// journal file cut short or edited) costs at most the runs it touched, and --resume redoes
// exactly those (docs/study.md, "Budgets and durability").
#ifndef PATHFINDER_STUDY_JOURNAL_HPP
#define PATHFINDER_STUDY_JOURNAL_HPP

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "results_file.hpp"

namespace pathfinder::study {

/// Name of the journal's directory inside a study's output directory. It holds the run files
/// (run_file_names: runs.csv, curves_by_run.csv, checks_by_run.csv, snapshots_by_run.csv,
/// sensitivity_by_run.csv, robustness_by_run.csv, adaptation_by_run.csv) in the formats of the
/// files of the same names, appended run by run, whatever the run's kind, and commits.csv: one
/// commit record per run, written after its rows (see journal_commits_header).
inline constexpr const char *journal_directory = "journal";

/// Header of the journal's commits.csv. A record names a run (its index), the byte offset and
/// length of its rows in each run file, in run_file order, and the FNV-1a 64-bit checksum (16 hex
/// digits) of the run index, a newline and those pieces of text in that order. A run counts as
/// done only with a record whose pieces are all there and match the checksum, and whose
/// kind's primary file (primary_file) holds its row.
inline constexpr std::string_view journal_commits_header =
    "run,curves_at,curves_bytes,checks_at,checks_bytes,snapshots_at,snapshots_bytes,runs_at,runs_"
    "bytes,sensitivity_at,sensitivity_bytes,robustness_at,robustness_bytes,adaptation_at,"
    "adaptation_bytes,checksum\n";

/// Columns of commits.csv.
inline constexpr std::size_t journal_commits_columns = 2 + 2 * run_file_count;

/// The FNV-1a 64-bit hash of `text`, continuing from `hash`.
[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view text,
                                            std::uint64_t hash = 0xcbf29ce484222325ull) noexcept {
    for (const char c : text) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 0x100000001b3ull;
    }
    return hash;
}

/// Appends finished runs to the journal of an output directory. Thread-safe. The files are
/// handed to the operating system after every run (fflush: a killed process keeps them) and
/// synced to the disk (fsync) at most once a second by a thread of the journal's own, so a
/// power cut loses at most the last second of finished runs.
class run_journal {
  public:
    /// Opens the journal of `out_dir` for appending, creating the directories and the files
    /// (with their headers) when missing. A file whose header is damaged is started anew and a
    /// last line cut short is cut off (the runs they held are then redone). Throws
    /// std::runtime_error naming the file and the system's reason when the directory cannot
    /// be written: this is the writability probe a study makes before its first run.
    explicit run_journal(const std::filesystem::path &out_dir);
    run_journal(const run_journal &) = delete;
    run_journal &operator=(const run_journal &) = delete;
    /// Syncs and closes the files.
    ~run_journal();

    /// Appends one finished run `run`: its rows in each run file (run_rows), then its commit
    /// record. Returns an empty string, or a message naming the file and the system's reason (a
    /// full disk); after a failure every later append fails too.
    [[nodiscard]] std::string append(std::size_t run,
                                     const std::array<std::string, run_file_count> &rows);

    /// Closes the journal and deletes it (once the final files hold everything).
    void remove();

    /// The journal's directory.
    [[nodiscard]] const std::filesystem::path &directory() const noexcept { return dir_; }

  private:
    /// The run files, then commits.csv.
    static constexpr std::size_t commits = run_file_count;
    static constexpr std::size_t file_count = run_file_count + 1;
    void sync_locked() noexcept;
    void close_locked() noexcept;

    std::filesystem::path dir_;
    std::FILE *files_[file_count] = {};
    std::uint64_t sizes_[file_count] = {};
    std::string failure_{};
    bool dirty_{false};
    bool stopping_{false};
    std::mutex mutex_{};
    std::condition_variable wake_{};
    std::thread syncer_{};
};

/// What read_journal found.
struct journal_summary {
    std::size_t loaded{0}; ///< Runs read back complete and consistent.
    /// Runs of the study the journal holds some trace of (rows, a commit) without a complete,
    /// consistent record: they are run again.
    std::size_t redone{0};
};

/// Reads the journal of `out_dir` (if there is one) into d.results: each run with a commit
/// record whose rows are all there, match its checksum and pass the checks of read_run_texts;
/// everything else in the journal is ignored (and counted in `redone`). Never throws for what
/// the files hold; a file larger than `max_bytes` is a parse_error naming it.
journal_summary read_journal(const std::filesystem::path &out_dir, study_data &d,
                             std::uint64_t max_bytes = std::uint64_t{1} << 30);

} // namespace pathfinder::study

#endif
