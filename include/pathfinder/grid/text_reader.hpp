// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_GRID_TEXT_READER_HPP
#define PATHFINDER_GRID_TEXT_READER_HPP

#include <charconv>
#include <cstdlib>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "../core/error.hpp"
#include "grid.hpp"

namespace pathfinder {

/// The cell budget of the map readers and of scaled scenario maps when the caller sets none:
/// 2^24 cells (4096 x 4096, 16 MiB of one-byte cells; every MovingAI benchmark map fits).
/// A file that declares more is refused before anything is allocated; `read_options::max_cells`
/// raises it up to max_grid_cells.
inline constexpr std::int64_t default_max_cells = std::int64_t{1} << 24;

/// The most problems try_read_scenario keeps when the caller sets none: 2^20 (a MovingAI
/// benchmark `.scen` has a few thousand). Longer files can be streamed (for_each_scenario_problem).
inline constexpr std::size_t default_max_scenario_problems = std::size_t{1} << 20;

/// Readers compare a declared size with the bytes left in the input (remaining_bytes) only when
/// what they would allocate for it reaches this many bytes (64 KiB): a small file that ends
/// early gets the more precise message of the row where it ends instead.
inline constexpr std::uint64_t length_check_bytes = std::uint64_t{1} << 16;

/// Limits every text reader checks before it allocates, so a hostile or corrupt file is refused
/// with a message naming the file and the limit instead of exhausting memory.
struct read_options {
    /// Most cells of a map (or of a scaled scenario map, or states of a Q-table); values above
    /// max_grid_cells are treated as max_grid_cells.
    std::int64_t max_cells{default_max_cells};
    /// Most problems of a `.scen` read whole.
    std::size_t max_scenario_problems{default_max_scenario_problems};

    /// max_cells clamped to [0, max_grid_cells].
    [[nodiscard]] constexpr std::int64_t cell_limit() const noexcept {
        return max_cells < 0 ? 0 : (max_cells > max_grid_cells ? max_grid_cells : max_cells);
    }
};

} // namespace pathfinder

namespace pathfinder::detail {

/// Reads a text stream line by line, counting lines, dropping a trailing '\r' and a leading
/// UTF-8 byte-order mark, so every reader reports positions the same way and accepts files
/// written on Windows.
class line_reader {
public:
    line_reader(std::istream &in, std::string_view file) : in_{in}, file_{file} {}

    /// Next line into `line`; false at end of input.
    bool next(std::string &line) {
        if (!std::getline(in_, line)) { return false; }
        ++line_;
        if (line_ == 1) { skip_bom(line); }
        if (!line.empty() && line.back() == '\r') { line.pop_back(); }
        return true;
    }
    /// 1-based number of the line last returned.
    [[nodiscard]] std::size_t line() const noexcept { return line_; }
    /// A failure at the current line.
    [[nodiscard]] parse_failure fail(std::string message, std::size_t column = 0) const {
        return parse_failure{std::string{file_}, line_, column, std::move(message)};
    }
    /// A failure at an explicit line.
    [[nodiscard]] parse_failure fail_at(std::size_t line, std::size_t column, std::string message) const {
        return parse_failure{std::string{file_}, line, column, std::move(message)};
    }
    /// The file name given by the caller.
    [[nodiscard]] std::string_view file() const noexcept { return file_; }

private:
    std::istream &in_;
    std::string_view file_;
    std::size_t line_{0};
};

/// Splits on spaces and tabs; each token keeps its 1-based column.
struct token {
    std::string_view text;
    std::size_t column;
};

[[nodiscard]] inline std::vector<token> split_fields(std::string_view line) {
    std::vector<token> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) { ++i; }
        if (i >= line.size()) { break; }
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') { ++i; }
        fields.push_back(token{line.substr(start, i - start), start + 1});
    }
    return fields;
}

/// Parses a whole token as a decimal integer.
[[nodiscard]] inline std::optional<std::int64_t> parse_integer(std::string_view text) {
    std::int64_t value = 0;
    const char *first = text.data();
    const char *last = text.data() + text.size();
    if (first != last && *first == '+') { ++first; }
    const auto [end, ec] = std::from_chars(first, last, value);
    if (ec != std::errc{} || end != last || first == last) { return std::nullopt; }
    return value;
}

/// Parses a whole token as a finite decimal number (no NaN, no infinity).
[[nodiscard]] inline std::optional<double> parse_finite(std::string_view text) {
    if (text.empty() || text.size() > 64) { return std::nullopt; }
    const std::string copy{text}; // strtod needs a terminated string; from_chars<double> is not in GCC < 11
    char *end = nullptr;
    const double value = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size()) { return std::nullopt; }
    if (!(value == value) || value > 1.7976931348623157e308 || value < -1.7976931348623157e308) {
        return std::nullopt;
    }
    return value;
}

/// Quotes a character for a message: 'c', or \xNN when unprintable.
[[nodiscard]] inline std::string quote_char(char c) {
    const auto code = static_cast<unsigned char>(c);
    if (code >= 0x20 && code < 0x7F) { return std::string{'\''} + c + '\''; }
    static constexpr char digits[] = "0123456789ABCDEF";
    return std::string{"'\\x"} + digits[code >> 4] + digits[code & 15] + '\'';
}

} // namespace pathfinder::detail

#endif
