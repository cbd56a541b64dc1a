// SPDX-License-Identifier: MIT
// What every example program shares around CLI11: one style of --help and --version, one
// mapping of errors to exit codes (2 for bad usage or bad input, 1 for a failure), and the
// validators for the value kinds the programs take.
#ifndef PATHFINDER_EXAMPLES_COMMON_CLI_HPP
#define PATHFINDER_EXAMPLES_COMMON_CLI_HPP

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <system_error>
#include <vector>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "pathfinder/config/version.hpp"
#include "pathfinder/core/error.hpp"
#include "pathfinder/core/point.hpp"

namespace pathfinder::cli {

/// Exit code for bad usage or bad input.
inline constexpr int exit_usage = 2;
/// Exit code for a failure while working (an output that cannot be written, say).
inline constexpr int exit_failure = 1;

/// Thrown for a bad command line found after parsing; the program prints what() and exits 2.
class usage_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A CLI11 application with the programs' common settings: `--version`, and options that may be
/// given once only (a repeated flag is an error rather than silently the last value).
inline void configure(CLI::App &app) {
    app.set_version_flag("--version", std::string{"pathfinder "} + PATHFINDER_VERSION_STRING);
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::Throw);
    app.get_formatter()->column_width(28);
}

/// A flag that may appear once only (CLI11 flags accept repeats by default).
inline CLI::Option *once(CLI::Option *option) {
    return option->multi_option_policy(CLI::MultiOptionPolicy::Throw)->expected(0, 1);
}

/// `text`, cut to at most `limit` characters with an ellipsis, so a huge token never floods
/// stderr.
[[nodiscard]] inline std::string clip(std::string_view text, std::size_t limit = 60) {
    if (text.size() <= limit) { return std::string{text}; }
    return std::string{text.substr(0, limit)} + "...";
}

/// Parses a finite number; an error message naming the value when it is not one.
[[nodiscard]] inline std::string parse_finite(const std::string &text, double &out) {
    char *end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || end != text.c_str() + text.size()) {
        return "'" + clip(text) + "' is not a number";
    }
    if (!std::isfinite(v)) { return "'" + clip(text) + "' is not finite"; }
    out = v;
    return {};
}

/// Parses a non-negative decimal integer (digits only: no sign, no spaces, no overflow).
[[nodiscard]] inline std::string parse_count(const std::string &text, std::uint64_t &out) {
    const char *first = text.data(), *last = text.data() + text.size();
    const auto [end, ec] = std::from_chars(first, last, out);
    if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || end != last) {
        return "'" + clip(text) + "' is not a non-negative integer";
    }
    if (ec == std::errc::result_out_of_range) { return "'" + clip(text) + "' is too large"; }
    return {};
}

/// A bound as the messages show it ("1e+06").
[[nodiscard]] inline std::string bound_text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

/// A finite number in [low, high] (either end open): "must be in (0, 1], got 0" otherwise.
[[nodiscard]] inline CLI::Validator number_in(double low, bool low_open, double high, bool high_open) {
    return CLI::Validator{[=](std::string &text) -> std::string {
                              double v = 0.0;
                              std::string problem = parse_finite(text, v);
                              if (!problem.empty()) { return problem; }
                              const bool ok = (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
                              if (ok) { return {}; }
                              return std::string{"must be in "} + (low_open ? '(' : '[') + bound_text(low) + ", " +
                                     bound_text(high) + (high_open ? ')' : ']') + ", got " + clip(text);
                          },
                          ""};
}

/// Any finite number.
inline const CLI::Validator finite_number{[](std::string &text) -> std::string {
                                              double v = 0.0;
                                              return parse_finite(text, v);
                                          },
                                          ""};

/// A non-negative integer in [low, high]: "must be at least 1" or "must be in [1, 4096]".
[[nodiscard]] inline CLI::Validator count_in(std::uint64_t low, std::uint64_t high) {
    return CLI::Validator{[=](std::string &text) -> std::string {
                              std::uint64_t v = 0;
                              std::string problem = parse_count(text, v);
                              if (!problem.empty()) { return problem; }
                              if (v >= low && v <= high) { return {}; }
                              if (high == std::numeric_limits<std::uint64_t>::max()) {
                                  return "must be at least " + std::to_string(low);
                              }
                              return "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
                          },
                          ""};
}

/// One of `choices`: "unknown value 'x' (a, b, c)" otherwise (`noun` replaces "value").
[[nodiscard]] inline CLI::Validator one_of(const std::vector<std::string> &choices, const std::string &noun = "value") {
    std::string list;
    for (const auto &c : choices) { list += (list.empty() ? "" : ", ") + c; }
    return CLI::Validator{[choices, list, noun](std::string &text) -> std::string {
                              for (const auto &c : choices) {
                                  if (c == text) { return {}; }
                              }
                              return "unknown " + noun + " '" + clip(text) + "' (" + list + ")";
                          },
                          "{" + list + "}"};
}

/// Parses "X,Y" (non-negative integers) into `out`; an error message when malformed.
[[nodiscard]] inline std::string parse_point(const std::string &text, point &out) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) { return "expected X,Y, got '" + clip(text) + "'"; }
    std::uint64_t x = 0, y = 0;
    std::string problem = parse_count(text.substr(0, comma), x);
    if (problem.empty()) { problem = parse_count(text.substr(comma + 1), y); }
    if (!problem.empty()) { return problem; }
    if (x > 0x7FFFFFFF || y > 0x7FFFFFFF) { return "coordinate too large"; }
    out = point{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
    return {};
}

/// Adds an "X,Y" option bound to `target`.
inline CLI::Option *add_point(CLI::App &app, const std::string &name, std::optional<point> &target,
                              const std::string &help) {
    return app
        .add_option_function<std::string>(
            name,
            [&target, name](const std::string &text) {
                point p{};
                const std::string problem = parse_point(text, p);
                if (!problem.empty()) { throw CLI::ValidationError{name, problem}; }
                target = p;
            },
            help)
        ->type_name("X,Y");
}

/// A number for JSON as the programs have always printed it: integral values without ".0",
/// non-finite ones as null (JSON has no infinity).
[[nodiscard]] inline nlohmann::ordered_json json_number(double v) {
    if (!std::isfinite(v)) { return nullptr; }
    if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0) { return static_cast<std::int64_t>(v); }
    return v;
}

/// `value` as one line of JSON with ", " and ": " between items (the programs' style since the
/// first release), strings escaped by nlohmann/json, invalid UTF-8 replaced by U+FFFD.
[[nodiscard]] inline std::string json_line(const nlohmann::ordered_json &value) {
    constexpr auto replace = nlohmann::ordered_json::error_handler_t::replace;
    if (value.is_object()) {
        std::string out = "{";
        for (auto it = value.begin(); it != value.end(); ++it) {
            if (it != value.begin()) { out += ", "; }
            out += nlohmann::ordered_json(it.key()).dump(-1, ' ', false, replace) + ": " + json_line(it.value());
        }
        return out + "}";
    }
    if (value.is_array()) {
        std::string out = "[";
        for (std::size_t i = 0; i < value.size(); ++i) { out += (i ? "," : "") + json_line(value[i]); }
        return out + "]";
    }
    return value.dump(-1, ' ', false, replace);
}

/// Parses the command line and runs `body`, mapping every outcome to the programs' exit codes:
/// help and version print and return 0; a CLI11 error, a usage_error or a parse_error prints
/// one line and returns 2; running out of memory is a message and 2 (the input asked for too
/// much); any other exception prints one line and returns 1.
template<typename Body>
int run(CLI::App &app, int argc, char **argv, Body &&body) {
    const std::string name = app.get_name();
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp &e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion &e) {
        return app.exit(e);
    } catch (const CLI::ExtrasError &) {
        const auto extras = app.remaining();
        const std::string first = extras.empty() ? std::string{"?"} : extras.front();
        std::fprintf(stderr, "%s: unknown %s '%s' (see --help)\n", name.c_str(),
                     !first.empty() && first[0] == '-' ? "flag" : "argument", clip(first).c_str());
        return exit_usage;
    } catch (const CLI::ParseError &e) {
        std::string message = e.what();
        // CLI11 words a repeated option "X: At Most 1 required but received N".
        const auto repeated = message.find(": At Most 1 required but received ");
        if (repeated != std::string::npos) { message = message.substr(0, repeated) + ": given more than once"; }
        std::fprintf(stderr, "%s: %s (see --help)\n", name.c_str(), clip(message, 200).c_str());
        return exit_usage;
    }
    try {
        return body();
    } catch (const usage_error &e) {
        std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
        return exit_usage;
    } catch (const parse_error &e) {
        std::fprintf(stderr, "%s\n", e.what());
        return exit_usage;
    } catch (const std::bad_alloc &) {
        std::fprintf(stderr, "%s: out of memory (the input asks for more than this machine has; see the memory budgets "
                             "in docs/grid.md)\n",
                     name.c_str());
        return exit_usage;
    } catch (const std::exception &e) {
        std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
        return exit_failure;
    }
}

} // namespace pathfinder::cli

#endif
