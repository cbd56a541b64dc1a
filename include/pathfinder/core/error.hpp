// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_CORE_ERROR_HPP
#define PATHFINDER_CORE_ERROR_HPP

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <string>
#include <type_traits>
#include <utility>

#include "../config/config.hpp"

namespace pathfinder {

/// Where and why a file could not be read: the value carried by `parse_error` and returned by
/// the non-throwing readers. Line and column are 1-based; 0 means "not tied to a position".
struct parse_failure {
    std::string file;        ///< File name as given by the caller ("<string>" for in-memory text).
    std::size_t line{0};     ///< 1-based line, 0 when the problem is the file as a whole.
    std::size_t column{0};   ///< 1-based column, 0 when the problem is a whole line.
    std::string message;     ///< What is wrong, in words.

    /// "file:line:column: message", the form compilers use, so editors can jump to it.
    [[nodiscard]] std::string to_string() const {
        std::string text = file;
        if (line != 0) {
            text += ':' + std::to_string(line);
            if (column != 0) { text += ':' + std::to_string(column); }
        }
        text += ": ";
        text += message;
        return text;
    }
};

/// The one exception type for malformed input files (maps, scenarios, Q-tables, study files).
class parse_error : public std::runtime_error {
public:
    /// Wraps a failure; what() is `failure.to_string()`.
    explicit parse_error(parse_failure failure)
        : std::runtime_error{failure.to_string()}, failure_{std::move(failure)} {}

    /// File name.
    [[nodiscard]] const std::string &file() const noexcept { return failure_.file; }
    /// 1-based line, 0 when not tied to a line.
    [[nodiscard]] std::size_t line() const noexcept { return failure_.line; }
    /// 1-based column, 0 when not tied to a column.
    [[nodiscard]] std::size_t column() const noexcept { return failure_.column; }
    /// The message without the position prefix.
    [[nodiscard]] const std::string &message() const noexcept { return failure_.message; }
    /// The whole failure record.
    [[nodiscard]] const parse_failure &failure() const noexcept { return failure_; }

private:
    parse_failure failure_;
};

/// Either a value or a `parse_failure`: what the non-throwing readers return. Kept minimal
/// (C++17 has no std::expected).
template<typename Value>
class parse_result {
public:
    /// A success.
    parse_result(Value value) : value_{std::move(value)}, ok_{true} {} // NOLINT: implicit by design
    /// A failure.
    parse_result(parse_failure failure) : failure_{std::move(failure)}, ok_{false} {} // NOLINT

    /// True when a value is held.
    [[nodiscard]] bool has_value() const noexcept { return ok_; }
    /// Same as has_value().
    [[nodiscard]] explicit operator bool() const noexcept { return ok_; }
    /// The value; precondition: has_value().
    [[nodiscard]] Value &value() & noexcept { return value_; }
    /// The value; precondition: has_value().
    [[nodiscard]] const Value &value() const & noexcept { return value_; }
    /// The value, moved out; precondition: has_value().
    [[nodiscard]] Value &&value() && noexcept { return std::move(value_); }
    /// The failure; precondition: !has_value().
    [[nodiscard]] const parse_failure &error() const noexcept { return failure_; }

private:
    Value value_{};
    parse_failure failure_{};
    bool ok_;
};

#if PATHFINDER_HAS_EXCEPTIONS
/// Throws the exception of a parse_failure, parse_error. Other modules overload
/// `throw_failure` for their own failure type in their own namespace (e.g.
/// `stats::throw_failure(const stats::stats_failure &)`); value_or_throw finds it by
/// argument-dependent lookup.
[[noreturn]] inline void throw_failure(const parse_failure &failure) { throw parse_error{failure}; }

/// The value held by `result` (a parse_result or another module's result type), or throws the
/// exception of its failure through `throw_failure`: the one body of every throwing wrapper of
/// a non-throwing `try_` function. Only with exceptions enabled.
template<typename Result>
[[nodiscard]] auto value_or_throw(Result &&result) -> std::decay_t<decltype(std::forward<Result>(result).value())> {
    if (!result) { throw_failure(result.error()); }
    return std::forward<Result>(result).value();
}
#endif

namespace detail {

/// Why `path` could not be opened for reading, as a parse_failure: it does not exist, it is a
/// directory, or it cannot be read.
[[nodiscard]] inline parse_failure open_failure(const std::filesystem::path &path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) { return parse_failure{path.string(), 0, 0, "no such file"}; }
    if (std::filesystem::is_directory(path, ec)) {
        return parse_failure{path.string(), 0, 0, "is a directory, not a file"};
    }
    return parse_failure{path.string(), 0, 0, "cannot open the file"};
}

/// `path` opened for binary reading, or why it cannot be (see open_failure). A directory is
/// refused here: an ifstream opens one without complaint and fails only at the first read.
[[nodiscard]] inline parse_result<std::ifstream> open_input(const std::filesystem::path &path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) { return open_failure(path); }
    std::ifstream in{path, std::ios::binary};
    if (!in) { return open_failure(path); }
    return parse_result<std::ifstream>{std::move(in)};
}

} // namespace detail

} // namespace pathfinder

#endif
