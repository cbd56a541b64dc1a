// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_CORE_ATOMIC_FILE_HPP
#define PATHFINDER_CORE_ATOMIC_FILE_HPP

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

#include "../config/config.hpp"
#include "error.hpp"

#if defined(_WIN32)
#include <process.h>
#define PATHFINDER_DETAIL_PROCESS_ID() static_cast<long>(_getpid())
#else
#include <unistd.h>
#define PATHFINDER_DETAIL_PROCESS_ID() static_cast<long>(getpid())
#endif

namespace pathfinder {

/// Writes `contents` to `path` atomically without throwing: into a temporary file beside it,
/// flushed, then renamed over `path`. A reader, or a run killed half-way, sees the old file or
/// the new one, never a half-written one. Returns an empty string on success, else a message
/// naming the file.
[[nodiscard]] inline std::string try_write_file_atomically(const std::filesystem::path &path,
                                                           std::string_view contents) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path temporary = path;
    // Process id and a per-process counter: two writers of the same file never share a temporary.
    temporary += ".tmp." + std::to_string(PATHFINDER_DETAIL_PROCESS_ID()) + "." +
                 std::to_string(counter.fetch_add(1)) + "~";
    std::error_code ignored;
    {
        std::ofstream out{temporary, std::ios::binary | std::ios::trunc};
        if (!out) { return temporary.string() + ": cannot create the file"; }
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.close(); // a full disk can show only at close
        if (!out) {
            std::filesystem::remove(temporary, ignored);
            return temporary.string() + ": write failed";
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary, ignored);
        return path.string() + ": cannot replace the file: " + ec.message();
    }
    return {};
}

#if PATHFINDER_HAS_EXCEPTIONS
/// Writes `contents` to `path` atomically (see try_write_file_atomically); throws
/// std::runtime_error naming the file on failure.
inline void write_file_atomically(const std::filesystem::path &path, std::string_view contents) {
    if (auto error = try_write_file_atomically(path, contents); !error.empty()) {
        throw std::runtime_error{error};
    }
}

/// Reads a whole file; throws std::runtime_error naming it when it cannot be opened (missing,
/// a directory, unreadable).
[[nodiscard]] inline std::string read_file(const std::filesystem::path &path) {
    auto in = detail::open_input(path);
    if (!in) { throw std::runtime_error{in.error().to_string()}; }
    return std::string{std::istreambuf_iterator<char>{in.value()}, std::istreambuf_iterator<char>{}};
}
#endif

} // namespace pathfinder

#endif
