// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STATS_READ_NUMBERS_HPP
#define PATHFINDER_STATS_READ_NUMBERS_HPP

#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "../config/config.hpp"
#include "../core/error.hpp"

namespace pathfinder::stats {

/// Numbers read from a text, with the line each came from (for messages about them).
struct number_list {
    std::vector<double> values;      ///< The numbers, in the order of the text.
    std::vector<std::size_t> lines;  ///< 1-based line of each value.
    std::size_t line_count{0};       ///< Number of lines in the text (0 for an empty text).
};

/// Why a token is not a finite number (parse_finite).
enum class number_error {
    none,         ///< a finite number
    not_a_number, ///< not a number in decimal or scientific notation
    out_of_range, ///< a number beyond the range of a double (e.g. 1e999)
    not_finite    ///< NaN or infinity
};

/// Outcome of parse_finite: the value, or why there is none.
struct parsed_number {
    double value{0};                         ///< The number (0 on failure).
    number_error error{number_error::none};  ///< number_error::none on success.

    /// True for a finite number.
    [[nodiscard]] explicit operator bool() const noexcept { return error == number_error::none; }
};

/// Longest part of an offending token a message quotes; longer tokens end in "...".
inline constexpr std::size_t quoted_token_max = 60;

/// `token` in single quotes for a message, cut after quoted_token_max characters with "...".
[[nodiscard]] inline std::string quote_token(std::string_view token) {
    if (token.size() <= quoted_token_max) { return "'" + std::string{token} + "'"; }
    return "'" + std::string{token.substr(0, quoted_token_max)} + "...'";
}

/// Parses one whole token as a finite double: decimal or scientific notation with an optional
/// sign (a leading '+' is accepted, C locale always: from_chars). The one number parse of the
/// statistics reader, for other readers to reuse.
[[nodiscard]] inline parsed_number parse_finite(std::string_view token) noexcept {
    std::string_view digits = token;
    if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') { digits.remove_prefix(1); }
    const char *first = digits.data();
    const char *last = digits.data() + digits.size();
    double value = 0.0;
    const std::from_chars_result result = std::from_chars(first, last, value, std::chars_format::general);
    // Trailing characters make a token "not a number" even when its numeric prefix is out of
    // range ("1e999x"); from_chars reports the range first.
    if (result.ptr != last || (result.ec != std::errc{} && result.ec != std::errc::result_out_of_range)) {
        return {0.0, number_error::not_a_number};
    }
    if (result.ec == std::errc::result_out_of_range) { return {0.0, number_error::out_of_range}; }
    if (!std::isfinite(value)) { return {0.0, number_error::not_finite}; }
    return {value, number_error::none};
}

/// The message for a token parse_finite refused with `error`, quoting at most
/// quoted_token_max characters of it: "'1.5x' is not a number"; empty for number_error::none.
[[nodiscard]] inline std::string number_error_message(number_error error, std::string_view token) {
    switch (error) {
    case number_error::none: return {};
    case number_error::out_of_range: return quote_token(token) + " is out of the range of a double";
    case number_error::not_finite:
        return quote_token(token) + " is not a finite number (NaN and infinity are not allowed)";
    case number_error::not_a_number: break;
    }
    return quote_token(token) + " is not a number";
}

namespace detail {

[[nodiscard]] constexpr bool is_number_separator(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f' || c == ',';
}

} // namespace detail

/// Reads numbers separated by whitespace, commas or newlines from `text`; `#` starts a comment
/// that runs to the end of the line. Each number is read by parse_finite; NaN, infinity,
/// out-of-range values and anything else are a failure naming `source`, the 1-based line and
/// the offending token (at most quoted_token_max characters of it; its column in the message).
[[nodiscard]] inline parse_result<number_list> try_parse_numbers(std::string_view text,
                                                                 std::string_view source = "<string>") {
    (void)skip_bom(text); // a file saved "with BOM" reads as one without
    number_list list;
    std::size_t line = 1;
    std::size_t line_start = 0;
    // A comma needs a number on each side on its line: "1,,2" or a trailing "3," is a missing
    // value, not a separator to skip. `pending_comma` is the column of a comma still waiting
    // for its number (0: none); `number_before` says a number came since the line's start or
    // its last comma.
    std::size_t pending_comma = 0;
    bool number_before = false;
    const auto missing_value = [&](std::size_t column) {
        return parse_failure{std::string{source}, line, 0,
                             "missing value around ',' (column " + std::to_string(column) + ")"};
    };
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '\n' || c == '#') {
            if (pending_comma != 0) { return missing_value(pending_comma); }
            if (c == '#') {
                while (i < text.size() && text[i] != '\n') { ++i; }
                continue;
            }
            ++line;
            line_start = ++i;
            number_before = false;
            continue;
        }
        if (c == ',') {
            const std::size_t column = i - line_start + 1;
            if (pending_comma != 0) { return missing_value(pending_comma); }
            if (!number_before) { return missing_value(column); }
            pending_comma = column;
            number_before = false;
            ++i;
            continue;
        }
        if (detail::is_number_separator(c)) {
            ++i;
            continue;
        }
        const std::size_t start = i;
        while (i < text.size() && !detail::is_number_separator(text[i]) && text[i] != '#') { ++i; }
        const std::string_view token = text.substr(start, i - start);
        const parsed_number number = parse_finite(token);
        if (!number) {
            return parse_failure{std::string{source}, line, 0,
                                 number_error_message(number.error, token) + " (column " +
                                     std::to_string(start - line_start + 1) + ")"};
        }
        list.values.push_back(number.value);
        list.lines.push_back(line);
        pending_comma = 0;
        number_before = true;
    }
    if (pending_comma != 0) { return missing_value(pending_comma); }
    list.line_count = text.empty() ? 0 : (text.back() == '\n' ? line - 1 : line);
    return list;
}

/// Reads the file at `path` as try_parse_numbers does; a file that cannot be opened is a
/// failure at line 0.
[[nodiscard]] inline parse_result<number_list> try_read_numbers(const std::string &path) {
    auto opened = pathfinder::detail::open_input(path);
    if (!opened) { return opened.error(); }
    std::ifstream &in = opened.value();
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) { return parse_failure{path, 0, 0, "cannot read the file"}; }
    return try_parse_numbers(text.str(), path);
}

#if PATHFINDER_HAS_EXCEPTIONS
/// Throwing form of try_parse_numbers: throws pathfinder::parse_error.
[[nodiscard]] inline number_list parse_numbers(std::string_view text, std::string_view source = "<string>") {
    return value_or_throw(try_parse_numbers(text, source));
}

/// Throwing form of try_read_numbers: throws pathfinder::parse_error.
[[nodiscard]] inline number_list read_numbers(const std::string &path) {
    return value_or_throw(try_read_numbers(path));
}
#endif

} // namespace pathfinder::stats

#endif
