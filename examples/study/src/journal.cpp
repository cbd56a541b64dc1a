// SPDX-License-Identifier: MIT
#include "journal.hpp"

#include <array>
#include <cerrno>
#include <stdexcept>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "pathfinder/core/atomic_file.hpp"

namespace pathfinder::study {

namespace {

/// The journal's files: the run files, then commits.csv.
constexpr std::size_t journal_files = run_file_count + 1;

const char *file_name(std::size_t file) {
    return file < run_file_count ? run_file_names[file] : "commits.csv";
}

std::string_view header_of(std::size_t file) {
    return file < run_file_count ? run_file_headers[file] : journal_commits_header;
}

/// How many bytes of `text` are whole lines: a line cut short by a kill does not count.
std::size_t whole_length(std::string_view text) {
    const auto last = text.rfind('\n');
    return last == std::string_view::npos ? 0 : last + 1;
}

/// The text of a journal file as read back: its whole lines when it starts with its header,
/// else nothing (a file cut inside its header, or not a journal file).
std::string_view usable(std::string_view text, std::string_view header) {
    text = text.substr(0, whole_length(text));
    return text.size() < header.size() || text.substr(0, header.size()) != header
               ? std::string_view{}
               : text;
}

/// Opens a journal file for appending after cutting it back to its usable part (the header is
/// written anew when that is empty); `size` is its length then.
std::FILE *open_for_append(const std::filesystem::path &file, std::string_view header,
                           std::uint64_t &size) {
    std::error_code ec;
    std::string text;
    if (std::filesystem::exists(file, ec)) {
        auto read = pathfinder::read_file_capped(file, std::uint64_t{1} << 30, "journal file");
        if (!read) { throw std::runtime_error{read.error().to_string()}; }
        text = std::move(read.value());
    }
    const std::size_t keep = usable(text, header).size();
    errno = 0;
    std::FILE *f = std::fopen(file.string().c_str(), keep == 0 ? "wb" : "r+b");
    if (f == nullptr) {
        throw std::runtime_error{file.string() + ": cannot open the journal for writing (" +
                                 pathfinder::system_reason(errno) + ")"};
    }
    if (keep != text.size()) { std::filesystem::resize_file(file, keep, ec); }
    const bool ok =
        !ec && std::fseek(f, static_cast<long>(keep), SEEK_SET) == 0 &&
        (keep != 0 || std::fwrite(header.data(), 1, header.size(), f) == header.size()) &&
        std::fflush(f) == 0;
    if (!ok) {
        const int code = ec ? ec.value() : errno;
        std::fclose(f);
        throw std::runtime_error{file.string() + ": cannot write the journal (" +
                                 pathfinder::system_reason(code) + ")"};
    }
    size = keep == 0 ? header.size() : keep;
    return f;
}

} // namespace

run_journal::run_journal(const std::filesystem::path &out_dir) : dir_{out_dir / journal_directory} {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) {
        throw std::runtime_error{dir_.string() + ": cannot create the output directory (" +
                                 ec.message() + ")"};
    }
    try {
        for (std::size_t i = 0; i < file_count; ++i) {
            files_[i] = open_for_append(dir_ / file_name(i), header_of(i), sizes_[i]);
        }
    } catch (...) {
        close_locked();
        throw;
    }
    // The directory entries too (the journal's directory in the output directory, its files in
    // it): without them a power cut could lose the journal's files, not only its last second.
    // A file system that cannot sync a directory is not an error (sync_directory).
    (void)pathfinder::sync_directory(dir_);
    (void)pathfinder::sync_directory(out_dir);
    if (!out_dir.parent_path().empty()) { (void)pathfinder::sync_directory(out_dir.parent_path()); }
    // Sync at most once a second, whether or not more runs finish.
    syncer_ = std::thread{[this]() {
        std::unique_lock<std::mutex> lock{mutex_};
        while (!stopping_) {
            wake_.wait_for(lock, std::chrono::seconds{1});
            if (dirty_) { sync_locked(); }
        }
    }};
}

run_journal::~run_journal() {
    {
        const std::lock_guard<std::mutex> lock{mutex_};
        stopping_ = true;
    }
    wake_.notify_all();
    if (syncer_.joinable()) { syncer_.join(); }
    const std::lock_guard<std::mutex> lock{mutex_};
    if (dirty_) { sync_locked(); }
    close_locked();
}

void run_journal::sync_locked() noexcept {
    for (std::FILE *f : files_) {
        if (f != nullptr && !pathfinder::sync_file(f) && failure_.empty()) {
            failure_ = dir_.string() + ": cannot sync the journal (" +
                       pathfinder::system_reason(errno) + ")";
        }
    }
    dirty_ = false;
}

void run_journal::close_locked() noexcept {
    for (std::FILE *&f : files_) {
        if (f != nullptr) { std::fclose(f); }
        f = nullptr;
    }
}

std::string run_journal::append(std::size_t run,
                                const std::array<std::string, run_file_count> &rows) {
    const std::lock_guard<std::mutex> lock{mutex_};
    if (!failure_.empty()) { return failure_; }
    const auto put = [this](std::size_t file, const std::string &text) {
        errno = 0;
        if (std::fwrite(text.data(), 1, text.size(), files_[file]) != text.size() ||
            std::fflush(files_[file]) != 0) {
            failure_ = (dir_ / file_name(file)).string() + ": cannot write the journal (" +
                       pathfinder::system_reason(errno != 0 ? errno : EIO) + ")";
            return false;
        }
        sizes_[file] += text.size();
        return true;
    };
    std::string commit = std::to_string(run);
    std::uint64_t hash = fnv1a(commit + "\n");
    for (std::size_t i = 0; i < run_file_count; ++i) {
        fmt::format_to(std::back_inserter(commit), ",{},{}", sizes_[i], rows[i].size());
        hash = fnv1a(rows[i], hash);
        if (!rows[i].empty() && !put(i, rows[i])) { return failure_; }
    }
    fmt::format_to(std::back_inserter(commit), ",{:016x}\n", hash);
    dirty_ = true;
    (void)put(commits, commit); // last: the run counts only once everything above is there
    return failure_;
}

void run_journal::remove() {
    {
        const std::lock_guard<std::mutex> lock{mutex_};
        stopping_ = true;
    }
    wake_.notify_all();
    if (syncer_.joinable()) { syncer_.join(); }
    const std::lock_guard<std::mutex> lock{mutex_};
    close_locked();
    dirty_ = false;
    failure_ = "the journal is closed";
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
}

journal_summary read_journal(const std::filesystem::path &out_dir, study_data &d,
                             std::uint64_t max_bytes) {
    const auto dir = out_dir / journal_directory;
    journal_summary summary;
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) { return summary; }
    std::string texts[journal_files];
    std::string_view views[journal_files];
    for (std::size_t i = 0; i < journal_files; ++i) {
        if (!std::filesystem::exists(dir / file_name(i), ec)) { continue; }
        auto read = pathfinder::read_file_capped(dir / file_name(i), max_bytes, "journal file");
        if (!read) { throw parse_error{read.error()}; }
        texts[i] = std::move(read.value());
        views[i] = usable(texts[i], header_of(i));
    }
    std::unordered_map<std::string, std::size_t> index;
    index.reserve(d.runs.size());
    for (const auto &r : d.runs) {
        index.emplace(run_key(d.settings, r), r.index);
    }

    // Every run the journal holds a trace of: a row in a run file or a commit record.
    std::unordered_set<std::size_t> traced;
    for (std::size_t i = 0; i < run_file_count; ++i) {
        const std::string_view text = views[i];
        for (std::size_t begin = text.find('\n');
             begin != std::string_view::npos && begin + 1 < text.size();) {
            const std::size_t end = text.find('\n', begin + 1);
            const auto f = detail::csv_fields(text.substr(begin + 1, end - begin - 1));
            const auto it = index.find(detail::row_key(static_cast<run_file>(i), f));
            if (it != index.end()) { traced.insert(it->second); }
            begin = end;
        }
    }
    // The commit records whose pieces are all there and match their checksum; the last one of
    // a run wins (a run recorded twice holds the same rows twice).
    using pieces_of_run = std::array<std::string_view, run_file_count>;
    std::unordered_map<std::size_t, pieces_of_run> committed;
    const std::string_view commits = views[run_file_count];
    for (std::size_t begin = commits.find('\n');
         begin != std::string_view::npos && begin + 1 < commits.size();) {
        const std::size_t end = commits.find('\n', begin + 1);
        const auto f = detail::csv_fields(commits.substr(begin + 1, end - begin - 1));
        begin = end;
        if (f.size() != journal_commits_columns) { continue; }
        const auto run = pathfinder::parse_count(f[0]);
        if (!run || *run >= d.runs.size()) { continue; }
        traced.insert(static_cast<std::size_t>(*run));
        pieces_of_run pieces{};
        std::uint64_t hash = fnv1a(std::string{f[0]} + "\n");
        bool whole = true;
        for (std::size_t i = 0; i < run_file_count && whole; ++i) {
            const auto at = pathfinder::parse_count(f[1 + 2 * i]);
            const auto bytes = pathfinder::parse_count(f[2 + 2 * i]);
            whole = at && bytes && *at <= views[i].size() && *bytes <= views[i].size() - *at &&
                    (*at == 0 || views[i][*at - 1] == '\n') &&
                    (*bytes == 0 || views[i][*at + *bytes - 1] == '\n');
            if (whole) {
                pieces[i] = views[i].substr(*at, *bytes);
                hash = fnv1a(pieces[i], hash);
            }
        }
        const run_spec &spec = d.runs[*run];
        if (!whole || f[journal_commits_columns - 1] != fmt::format("{:016x}", hash) ||
            pieces[primary_file(spec.kind)].empty()) {
            continue;
        }
        // Every row of the pieces must be the run's own.
        const std::string key = run_key(d.settings, spec);
        bool own = true;
        for (std::size_t i = 0; i < run_file_count && own; ++i) {
            for (std::size_t b = 0; b < pieces[i].size() && own;) {
                const std::size_t e = pieces[i].find('\n', b);
                own = detail::row_key(static_cast<run_file>(i),
                                      detail::csv_fields(pieces[i].substr(b, e - b))) == key;
                b = e + 1;
            }
        }
        if (own) { committed[static_cast<std::size_t>(*run)] = pieces; }
    }
    run_texts found;
    for (std::size_t i = 0; i < run_file_count; ++i) {
        found.of(static_cast<run_file>(i)) = std::string{run_file_headers[i]};
    }
    for (std::size_t run = 0; run < d.runs.size(); ++run) {
        const auto it = committed.find(run);
        if (it == committed.end() || d.results[run].done) { continue; }
        for (std::size_t i = 0; i < run_file_count; ++i) {
            found.of(static_cast<run_file>(i)) += it->second[i];
        }
    }
    const std::vector<bool> before = [&]() {
        std::vector<bool> done(d.results.size());
        for (std::size_t i = 0; i < d.results.size(); ++i) {
            done[i] = d.results[i].done;
        }
        return done;
    }();
    summary.loaded = read_run_texts(found, dir, d, true).loaded;
    for (const std::size_t run : traced) {
        if (!d.results[run].done && !before[run]) { ++summary.redone; }
    }
    return summary;
}

} // namespace pathfinder::study
