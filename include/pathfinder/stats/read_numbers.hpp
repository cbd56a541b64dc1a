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

namespace detail {

[[nodiscard]] constexpr bool is_number_separator(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f' || c == ',';
}

/// Parses one whole token as a finite double; returns an empty message on success.
[[nodiscard]] inline std::string parse_number_token(std::string_view token, double &value) {
    std::string_view digits = token;
    if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') { digits.remove_prefix(1); }
    const char *first = digits.data();
    const char *last = digits.data() + digits.size();
    const std::from_chars_result result = std::from_chars(first, last, value, std::chars_format::general);
    if (result.ec == std::errc::result_out_of_range) {
        return "'" + std::string{token} + "' is out of the range of a double";
    }
    if (result.ec != std::errc{} || result.ptr != last) { return "'" + std::string{token} + "' is not a number"; }
    if (!std::isfinite(value)) {
        return "'" + std::string{token} + "' is not a finite number (NaN and infinity are not allowed)";
    }
    return {};
}

} // namespace detail

/// Reads numbers separated by whitespace, commas or newlines from `text`; `#` starts a comment
/// that runs to the end of the line. Accepts decimal and scientific notation with an optional
/// sign; rejects NaN, infinity, out-of-range values and anything else with a failure naming
/// `source`, the 1-based line and the offending token (its column in the message).
[[nodiscard]] inline parse_result<number_list> try_parse_numbers(std::string_view text,
                                                                 std::string_view source = "<string>") {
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
        double value = 0.0;
        std::string message = detail::parse_number_token(text.substr(start, i - start), value);
        if (!message.empty()) {
            message += " (column " + std::to_string(start - line_start + 1) + ")";
            return parse_failure{std::string{source}, line, 0, std::move(message)};
        }
        list.values.push_back(value);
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
    parse_result<number_list> result = try_parse_numbers(text, source);
    if (!result) { throw parse_error{result.error()}; }
    return std::move(result).value();
}

/// Throwing form of try_read_numbers: throws pathfinder::parse_error.
[[nodiscard]] inline number_list read_numbers(const std::string &path) {
    parse_result<number_list> result = try_read_numbers(path);
    if (!result) { throw parse_error{result.error()}; }
    return std::move(result).value();
}
#endif

} // namespace pathfinder::stats

#endif
