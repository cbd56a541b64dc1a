// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_SVG_HEAT_MAP_HPP
#define PATHFINDER_STUDY_SVG_HEAT_MAP_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "axis.hpp"
#include "format.hpp"
#include "pathfinder/core/point.hpp"

namespace pathfinder::study::svg {

/// A heat map over grid cells (say max_a Q per cell) with optional arrows (the greedy action),
/// in the viridis colour map with a colour-scale legend; cells the agent never visited (from real
/// visit counts, not from their values) are drawn apart, outside the scale and without an arrow.
struct heat_map {
    std::string title;          ///< Figure title (also the SVG <title>).
    std::int32_t width{0};      ///< Columns.
    std::int32_t height{0};     ///< Rows.
    std::vector<double> values; ///< Row-major, y * width + x; NaN (or infinite): a blocked cell.
    std::vector<int> arrows{};  ///< Empty, or one per cell: -1 none, 0 up, 1 right, 2 down, 3 left.
    std::string value_label{};  ///< Title of the colour scale.
    int cell_size{24};          ///< Pixels a cell (values < 1 mean 24).
    std::optional<point> start{}; ///< Start cell, marked "S".
    std::optional<point> goal{};  ///< Goal cell, marked "G".
    /// Empty, or one count per cell (say the training visits, train_result::visits): a finite
    /// cell with 0 visits is drawn in a neutral grey, outside the colour scale (its value never
    /// was learned, so it would otherwise take the colour of the initial value), and its arrow is
    /// left out. Counts of the wrong size are ignored.
    std::vector<std::uint64_t> visits{};
    std::string unvisited_label{"never visited"}; ///< Legend text of those cells.
};

namespace detail {

/// Colour of blocked cells in heat maps and maps.
inline constexpr rgb blocked_colour{38, 38, 38};

/// Colour of the cells heat_map::visits counts as never visited: a neutral grey, not in viridis.
inline constexpr rgb unvisited_colour{205, 205, 205};

/// The start (a white disc with "S") or goal (a black square with "G") mark centred at (x, y)
/// in a cell `size` pixels wide; the letter only when the cell is at least 10 pixels.
inline void start_goal_mark(std::string &out, bool is_start, double x, double y, double size) {
    if (is_start) {
        circle(out, x, y, size * 0.38,
               "class=\"start\" fill=\"#ffffff\" stroke=\"#000000\" stroke-width=\"2\"");
    } else {
        rect(out, x - size * 0.36, y - size * 0.36, size * 0.72, size * 0.72,
             "class=\"goal\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"1\"");
    }
    if (size >= 10) {
        text(out, x, y + size * 0.2, is_start ? "S" : "G",
             "font-size=\"" + px(size * 0.55) +
                 "\" font-weight=\"bold\" text-anchor=\"middle\" fill=\"" +
                 (is_start ? "#000000" : "#ffffff") + "\"");
    }
}

/// Width of a figure whose content is `content` pixels wide: wider for a long title, up to 720
/// pixels (or the content's width), beyond which the title wraps.
[[nodiscard]] inline int figure_width(double content, std::string_view figure_title) {
    const double wanted = text_width(figure_title, title_size, true) + 24;
    return static_cast<int>(
        std::ceil(std::max(content, std::min(wanted, std::max(content, 720.0)))));
}

/// Direction (dx, dy) of arrow code `a` (0 up, 1 right, 2 down, 3 left).
inline void arrow_direction(int a, double &dx, double &dy) noexcept {
    constexpr double xs[] = {0, 1, 0, -1};
    constexpr double ys[] = {-1, 0, 1, 0};
    dx = xs[a];
    dy = ys[a];
}

/// Path data of an arrow centred at (cx, cy) pointing along (dx, dy), `size` pixels long.
[[nodiscard]] inline std::string arrow_path(double cx, double cy, double dx, double dy,
                                            double size) {
    const double half = size * 0.32;
    const double head = size * 0.16;
    const double tx = cx + dx * half, ty = cy + dy * half;
    return "M" + px(cx - dx * half) + " " + px(cy - dy * half) + " L" + px(tx) + " " + px(ty) +
           " M" + px(tx - dx * head - dy * head) + " " + px(ty - dy * head + dx * head) + " L" +
           px(tx) + " " + px(ty) + " L" + px(tx - dx * head + dy * head) + " " +
           px(ty - dy * head - dx * head);
}

} // namespace detail

/// Renders `map` as a standalone SVG 1.1 document: one <rect class="cell"> a cell and one
/// <path class="arrow"> an arrow. A size that does not match `values` (or an empty map) renders a
/// "no data" figure; `arrows` of the wrong size are ignored.
[[nodiscard]] inline std::string render(const heat_map &map) {
    using namespace detail;
    const double cs = map.cell_size >= 1 ? map.cell_size : 24;
    const bool valid = map.width > 0 && map.height > 0 &&
                       map.values.size() == static_cast<std::size_t>(map.width) *
                                                static_cast<std::size_t>(map.height);
    std::string out;
    const double left = 16;
    if (!valid) { return no_data_document(map.title); }
    const bool counted = map.visits.size() == map.values.size();
    const auto unvisited = [&](std::size_t i) {
        return counted && map.visits[i] == 0 && std::isfinite(map.values[i]);
    };
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    bool any_unvisited = false;
    for (std::size_t i = 0; i < map.values.size(); ++i) {
        const double v = map.values[i];
        if (unvisited(i)) {
            any_unvisited = true;
        } else if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    const bool any = lo <= hi;
    // The colour scale spans nice round values around the data, labelled at each tick.
    const axis_scale scale = any ? nice_scale(lo, hi, 5) : axis_scale{};
    std::vector<std::string> tick_text;
    double tick_w = 0;
    for (const double t : scale.ticks) {
        tick_text.push_back(label_number(t));
        tick_w = std::max(tick_w, text_width(tick_text.back(), 11));
    }
    const double map_w = cs * map.width, map_h = cs * map.height;
    const double bar_h = std::max(120.0, std::min(map_h, 240.0));
    // Legend rows under the bar: blocked, then the unvisited cells, start and goal when drawn.
    // (kind, text): 0 blocked, 1 unvisited, 2 start, 3 goal.
    std::vector<std::pair<int, std::string>> rows{{0, "blocked"}};
    if (any_unvisited) { rows.emplace_back(1, map.unvisited_label); }
    if (map.start) { rows.emplace_back(2, "start"); }
    if (map.goal) { rows.emplace_back(3, "goal"); }
    double legend_text = std::max(tick_w, text_width(map.value_label, 12) - 22);
    for (const auto &r : rows) {
        legend_text = std::max(legend_text, text_width(r.second, 11));
    }
    const double legend_w = 20 + 16 + 6 + legend_text + 16;
    const int width = figure_width(left + map_w + legend_w, map.title);
    const double top = title_height(width, map.title);
    const double legend_h = 18 + bar_h + 14 + 18 * static_cast<double>(rows.size());
    const int height = static_cast<int>(std::ceil(std::max(top + map_h, top + legend_h) + 16));
    open_document(out, width, height, map.title);
    title(out, width, map.title);

    const auto fraction = [&](double v) {
        return scale.high > scale.low ? (v - scale.low) / (scale.high - scale.low) : 0.5;
    };
    const bool arrows = map.arrows.size() == map.values.size();
    std::string arrow_out;
    out += "<g class=\"cells\" stroke=\"none\">\n";
    for (std::int32_t y = 0; y < map.height; ++y) {
        for (std::int32_t x = 0; x < map.width; ++x) {
            const std::size_t i =
                static_cast<std::size_t>(y) * static_cast<std::size_t>(map.width) +
                static_cast<std::size_t>(x);
            const double v = map.values[i];
            const bool never = unvisited(i);
            const rgb colour = never               ? unvisited_colour
                               : !std::isfinite(v) ? blocked_colour
                                                   : viridis(fraction(v));
            rect(out, left + x * cs, top + y * cs, cs, cs,
                 std::string{"class=\""} + (never ? "cell unvisited" : "cell") + "\" fill=\"" +
                     hex(colour) + "\"");
            if (arrows && !never && map.arrows[i] >= 0 && map.arrows[i] <= 3) {
                double dx = 0, dy = 0;
                arrow_direction(map.arrows[i], dx, dy);
                arrow_out += "<path class=\"arrow\" d=\"" +
                             arrow_path(left + (x + 0.5) * cs, top + (y + 0.5) * cs, dx, dy, cs) +
                             "\" stroke=\"" + (luminance(colour) > 0.45 ? "#000000" : "#ffffff") +
                             "\"/>\n";
            }
        }
    }
    out += "</g>\n";
    if (!arrow_out.empty()) {
        out += "<g class=\"arrows\" fill=\"none\" stroke-width=\"" + px(std::max(1.0, cs * 0.07)) +
               "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n" + arrow_out + "</g>\n";
    }
    rect(out, left, top, map_w, map_h, "fill=\"none\" stroke=\"#000000\"");
    if (map.start) {
        start_goal_mark(out, true, left + (map.start->x + 0.5) * cs,
                        top + (map.start->y + 0.5) * cs, cs);
    }
    if (map.goal) {
        start_goal_mark(out, false, left + (map.goal->x + 0.5) * cs, top + (map.goal->y + 0.5) * cs,
                        cs);
    }
    if (!any) { no_data(out, left + map_w / 2, top + map_h / 2); }

    // Colour scale legend.
    const double bx = left + map_w + 20;
    const double by = top + 18;
    out += "<g class=\"legend\" font-size=\"11\">\n";
    if (!map.value_label.empty()) { text(out, bx, top + 8, map.value_label, "font-size=\"12\""); }
    if (any) {
        out += "<defs><linearGradient id=\"heat-scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
        for (int k = 0; k <= 10; ++k) {
            out += "<stop offset=\"" + px(k / 10.0) + "\" stop-color=\"" + hex(viridis(k / 10.0)) +
                   "\"/>";
        }
        out += "</linearGradient></defs>\n";
        rect(out, bx, by, 16, bar_h,
             "class=\"scale\" fill=\"url(#heat-scale)\" stroke=\"#000000\"");
        // Tick labels every second... tick when they would touch.
        const double row = 11 * (font_ascent + font_descent) + 2;
        const std::size_t ticks = scale.ticks.size();
        const double spacing = ticks > 1 ? bar_h / static_cast<double>(ticks - 1) : bar_h;
        const std::size_t stride =
            spacing >= row ? 1 : static_cast<std::size_t>(std::ceil(row / spacing));
        for (std::size_t k = 0; k < ticks; ++k) {
            const double ty = by + bar_h * (1 - fraction(scale.ticks[k]));
            line(out, bx + 16, ty, bx + 20, ty, "stroke=\"#000000\"");
            if (k % stride == 0) {
                text(out, bx + 22, ty + 4, tick_text[k], "class=\"scale-tick\"");
            }
        }
    }
    double ry = by + bar_h + 14;
    for (const auto &[kind, label] : rows) {
        if (kind >= 2) {
            start_goal_mark(out, kind == 2, bx + 8, ry + 6, 14);
        } else {
            rect(out, bx, ry, 16, 12,
                 "fill=\"" + hex(kind == 0 ? blocked_colour : unvisited_colour) +
                     "\" stroke=\"#000000\" stroke-width=\"0.5\"");
        }
        text(out, bx + 22, ry + 10, label);
        ry += 18;
    }
    out += "</g>\n";
    close_document(out);
    return out;
}

} // namespace pathfinder::study::svg

#endif
