// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_CORE_ERROR_HPP
#define PATHFINDER_CORE_ERROR_HPP

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <string>
#include <string_view>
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

/// Most characters of an offending token that an error message quotes (quote_token): a longer
/// token is cut there and followed by "..." and its length, so a huge token never floods stderr.
inline constexpr std::size_t max_quoted_chars = 60;

/// `token` in single quotes for an error message, at most `max_chars` bytes of it: a longer
/// token is cut (never inside a UTF-8 sequence) and followed by "...' (N bytes)". Every reader
/// quotes through this one function.
[[nodiscard]] inline std::string quote_token(std::string_view token, std::size_t max_chars = max_quoted_chars) {
    if (token.size() <= max_chars) {
        std::string text;
        text.reserve(token.size() + 2);
        text += '\'';
        text += token;
        text += '\'';
        return text;
    }
    std::size_t cut = max_chars;
    // Back up over UTF-8 continuation bytes (10xxxxxx) so the cut falls between characters.
    while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0u) == 0x80u) { --cut; }
    std::string text;
    text.reserve(cut + 32);
    text += '\'';
    text += token.substr(0, cut);
    text += "...' (";
    text += std::to_string(token.size());
    text += " bytes)";
    return text;
}

/// The UTF-8 byte-order mark some editors put at the start of a text file.
inline constexpr std::string_view utf8_bom{"\xEF\xBB\xBF", 3};

/// Removes a leading UTF-8 byte-order mark from `text`; true when there was one. Every text
/// reader calls this on its first line (or whole text) so a file saved "with BOM" reads the
/// same as one without.
inline bool skip_bom(std::string_view &text) noexcept {
    if (text.substr(0, utf8_bom.size()) != utf8_bom) { return false; }
    text.remove_prefix(utf8_bom.size());
    return true;
}

/// Removes a leading UTF-8 byte-order mark from `line`; true when there was one.
inline bool skip_bom(std::string &line) {
    if (line.compare(0, utf8_bom.size(), utf8_bom) != 0) { return false; }
    line.erase(0, utf8_bom.size());
    return true;
}

/// Bytes left in `in` from its current position to its end, or nothing when the stream cannot
/// tell (a pipe, a stream that does not seek). The position is left where it was. Readers use it
/// to refuse a header that declares more data than the file holds before allocating for it.
[[nodiscard]] inline std::optional<std::uint64_t> remaining_bytes(std::istream &in) {
    if (!in) { return std::nullopt; }
    const std::istream::pos_type here = in.tellg();
    if (here == std::istream::pos_type(-1)) {
        in.clear(in.rdstate() & ~std::ios::failbit);
        return std::nullopt;
    }
    in.seekg(0, std::ios::end);
    const std::istream::pos_type end = in.tellg();
    in.clear(in.rdstate() & ~std::ios::failbit);
    in.seekg(here);
    if (end == std::istream::pos_type(-1) || end < here || !in) {
        in.clear(in.rdstate() & ~std::ios::failbit);
        in.seekg(here);
        return std::nullopt;
    }
    return static_cast<std::uint64_t>(end - here);
}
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
