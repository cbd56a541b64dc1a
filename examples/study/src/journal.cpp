// SPDX-License-Identifier: MIT
#include "journal.hpp"

#include <cerrno>
#include <stdexcept>
#include <system_error>

#include "pathfinder/core/atomic_file.hpp"

namespace pathfinder::experiment {

namespace {

/// `text` up to and including its last newline: a line cut short by a kill is dropped.
std::string whole_lines(std::string text) {
    const auto last = text.rfind('\n');
    text.resize(last == std::string::npos ? 0 : last + 1);
    return text;
}

std::FILE *open_for_append(const std::filesystem::path &file, std::string_view header) {
    std::error_code ec;
    const bool fresh = !std::filesystem::exists(file, ec) || std::filesystem::file_size(file, ec) == 0;
    if (!fresh) {
        // A kill can leave a last line cut short; appending after it would glue the next row
        // to it, so the file is cut back to its last whole line first.
        const std::string text = read_file(file);
        const std::string whole = whole_lines(text);
        if (whole.size() != text.size()) { std::filesystem::resize_file(file, whole.size(), ec); }
    }
    errno = 0;
    std::FILE *f = std::fopen(file.string().c_str(), "ab");
    if (f == nullptr) {
        throw std::runtime_error{file.string() + ": cannot open the journal for writing (" +
                                 pathfinder::detail::system_reason(errno) + ")"};
    }
    if (fresh && (std::fwrite(header.data(), 1, header.size(), f) != header.size() || std::fflush(f) != 0)) {
        const int code = errno;
        std::fclose(f);
        throw std::runtime_error{file.string() + ": cannot write the journal (" + pathfinder::detail::system_reason(code) + ")"};
    }
    return f;
}

} // namespace

run_journal::run_journal(const std::filesystem::path &out_dir) : dir_{out_dir / journal_directory} {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) {
        throw std::runtime_error{dir_.string() + ": cannot create the output directory (" + ec.message() + ")"};
    }
    curves_ = open_for_append(dir_ / "curves_by_run.csv", curves_by_run_header);
    try {
        checks_ = open_for_append(dir_ / "checks_by_run.csv", checks_by_run_header);
        snapshots_ = open_for_append(dir_ / "snapshots_by_run.csv", snapshots_by_run_header);
        runs_ = open_for_append(dir_ / "runs.csv", runs_csv_header);
    } catch (...) {
        std::fclose(curves_);
        if (checks_ != nullptr) { std::fclose(checks_); }
        if (snapshots_ != nullptr) { std::fclose(snapshots_); }
        throw;
    }
}

run_journal::~run_journal() {
    if (curves_ != nullptr) { std::fclose(curves_); }
    if (checks_ != nullptr) { std::fclose(checks_); }
    if (snapshots_ != nullptr) { std::fclose(snapshots_); }
    if (runs_ != nullptr) { std::fclose(runs_); }
}

std::string run_journal::append(const std::string &curve_rows, const std::string &check_rows,
                                const std::string &snapshot_rows, const std::string &run_row) {
    const std::lock_guard<std::mutex> lock{mutex_};
    if (!failure_.empty()) { return failure_; }
    const auto put = [this](std::FILE *f, const std::string &text, const char *name) {
        errno = 0;
        if (std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fflush(f) != 0) {
            failure_ = (dir_ / name).string() + ": cannot write the journal (" +
                       pathfinder::detail::system_reason(errno != 0 ? errno : EIO) + ")";
            return false;
        }
        return true;
    };
    if (put(curves_, curve_rows, "curves_by_run.csv") && put(checks_, check_rows, "checks_by_run.csv") &&
        put(snapshots_, snapshot_rows, "snapshots_by_run.csv")) {
        (void)put(runs_, run_row, "runs.csv");
    }
    return failure_;
}

void run_journal::remove() {
    const std::lock_guard<std::mutex> lock{mutex_};
    if (curves_ != nullptr) { std::fclose(curves_); }
    if (checks_ != nullptr) { std::fclose(checks_); }
    if (snapshots_ != nullptr) { std::fclose(snapshots_); }
    if (runs_ != nullptr) { std::fclose(runs_); }
    curves_ = checks_ = snapshots_ = runs_ = nullptr;
    failure_ = "the journal is closed";
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
}

read_summary read_journal(const std::filesystem::path &out_dir, study_data &d) {
    const auto dir = out_dir / journal_directory;
    std::error_code ec;
    for (const char *name : {"runs.csv", "curves_by_run.csv", "checks_by_run.csv", "snapshots_by_run.csv"}) {
        if (!std::filesystem::exists(dir / name, ec)) { return {}; }
    }
    run_texts texts;
    texts.runs = whole_lines(read_file(dir / "runs.csv"));
    texts.curves = whole_lines(read_file(dir / "curves_by_run.csv"));
    texts.checks = whole_lines(read_file(dir / "checks_by_run.csv"));
    texts.snapshots = whole_lines(read_file(dir / "snapshots_by_run.csv"));
    return read_run_texts(texts, dir, d);
}

} // namespace pathfinder::experiment
