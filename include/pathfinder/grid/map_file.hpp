// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_GRID_MAP_FILE_HPP
#define PATHFINDER_GRID_MAP_FILE_HPP

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "../config/config.hpp"
#include "../core/error.hpp"
#include "ascii_map.hpp"
#include "grid.hpp"
#include "movingai.hpp"

namespace pathfinder {

/// The formats load_map recognises.
enum class map_format : std::uint8_t {
    ascii,    ///< The study's ASCII format (ascii_map.hpp).
    movingai, ///< MovingAI `.map` (movingai.hpp).
};

/// A map read from a file of either format.
struct loaded_map {
    grid map;                   ///< The cells.
    std::optional<point> start; ///< `S` of an ASCII map; MovingAI maps have none.
    std::optional<point> goal;  ///< `G` of an ASCII map; MovingAI maps have none.
    map_format format{map_format::ascii}; ///< Which reader was used.
};

/// Reads a map of either format without throwing: a text whose first non-blank line starts with
/// `type ` is MovingAI, anything else ASCII (a leading UTF-8 byte-order mark is skipped either
/// way). `limits` is passed to the reader.
[[nodiscard]] inline parse_result<loaded_map> try_read_map(std::istream &in, std::string_view file,
                                                           movingai_options options = {},
                                                           read_options limits = {}) {
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    std::string_view body{text};
    skip_bom(body);
    const auto first = body.find_first_not_of(" \t\r\n");
    std::istringstream stream{text};
    if (first != std::string_view::npos && body.compare(first, 5, "type ") == 0) {
        auto result = try_read_movingai_map(stream, file, options, limits);
        if (!result) { return result.error(); }
        return loaded_map{std::move(result).value(), std::nullopt, std::nullopt, map_format::movingai};
    }
    auto result = try_read_ascii_map(stream, file, limits);
    if (!result) { return result.error(); }
    auto &ascii = result.value();
    return loaded_map{std::move(ascii.map), ascii.start, ascii.goal, map_format::ascii};
}

/// Loads a map file of either format without throwing.
[[nodiscard]] inline parse_result<loaded_map> try_load_map(const std::filesystem::path &path,
                                                           movingai_options options = {},
                                                           read_options limits = {}) {
    auto in = detail::open_input(path);
    if (!in) { return in.error(); }
    return try_read_map(in.value(), path.string(), options, limits);
}

#if PATHFINDER_HAS_EXCEPTIONS
/// Loads a map file of either format; throws parse_error naming file, line and column.
[[nodiscard]] inline loaded_map load_map(const std::filesystem::path &path, movingai_options options = {},
                                         read_options limits = {}) {
    return value_or_throw(try_load_map(path, options, limits));
}
#endif

} // namespace pathfinder

#endif
