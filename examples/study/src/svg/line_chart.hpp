// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_IO_SVG_LINE_CHART_HPP
#define PATHFINDER_IO_SVG_LINE_CHART_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "axis.hpp"
#include "format.hpp"

namespace pathfinder::experiment::svg {

/// One line of a line chart, with an optional shaded band (say a 95 % interval).
struct series {
    std::string label;          ///< Legend text; empty: not in the legend.
    std::vector<double> x;      ///< Horizontal values.
    std::vector<double> y;      ///< Vertical values, one per x.
    std::vector<double> low{};  ///< Lower edge of the band, one per x, or empty for no band.
    std::vector<double> high{}; ///< Upper edge of the band, one per x, or empty for no band.
};

/// A line chart: lines with optional bands, nice ticks, a legend on the right.
/// Non-finite points (and x <= 0 on a log axis) are left out, breaking the line there.
struct line_chart {
    std::string title;             ///< Figure title (also the SVG <title>).
    std::string x_label;           ///< Horizontal axis label.
    std::string y_label;           ///< Vertical axis label.
    std::vector<series> lines;     ///< The lines, drawn in the Okabe-Ito palette's order.
    bool log_x{false};             ///< Logarithmic horizontal axis.
    std::optional<double> y_min{}; ///< Fixed bottom of the vertical axis, else from the data.
    std::optional<double> y_max{}; ///< Fixed top of the vertical axis, else from the data.
    int width{720};                ///< Figure width in pixels (at least 240).
    int height{440};               ///< Figure height in pixels (at least 180).
};

namespace detail {

/// Stroke dash pattern of line `index`: solid for the first eight, then dashed variants.
[[nodiscard]] inline std::string_view dash_pattern(std::size_t index) noexcept {
    constexpr std::string_view patterns[] = {"", "6 3", "2 2", "8 3 2 3"};
    return patterns[(index / okabe_ito.size()) % 4];
}

/// Range of the finite values of `v` into [lo, hi] (for log axes, positive values only).
inline void extend_range(const std::vector<double> &v, std::size_t n, double &lo, double &hi,
                         bool positive_only = false) noexcept {
    for (std::size_t i = 0; i < std::min(n, v.size()); ++i) {
        if (std::isfinite(v[i]) && (!positive_only || v[i] > 0)) {
            lo = std::min(lo, v[i]);
            hi = std::max(hi, v[i]);
        }
    }
}

/// Appends `d` path data through the points where `ok(i)` holds, breaking at the others;
/// returns the indices of isolated points (drawn as dots by the caller).
template<typename Ok, typename X, typename Y>
std::vector<std::size_t> polyline_data(std::string &d, std::size_t n, Ok ok, X x, Y y) {
    std::vector<std::size_t> isolated;
    std::size_t run = 0;
    for (std::size_t i = 0; i <= n; ++i) {
        if (i < n && ok(i)) {
            d += run == 0 ? (d.empty() ? "M" : " M") : " L";
            d += px(x(i)) + " " + px(y(i));
            ++run;
        } else {
            if (run == 1) { isolated.push_back(i - 1); }
            run = 0;
        }
    }
    return isolated;
}

} // namespace detail

/// Renders `chart` as a standalone SVG 1.1 document.
[[nodiscard]] inline std::string render(const line_chart &chart) {
    using namespace detail;
    const int width = std::max(chart.width, 240);
    const int height = std::max(chart.height, 180);

    // Ranges of the data.
    const double inf = HUGE_VAL;
    double x_lo = inf, x_hi = -inf, y_lo = inf, y_hi = -inf;
    bool any = false;
    for (const series &s : chart.lines) {
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n; ++i) {
            if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!chart.log_x || s.x[i] > 0)) {
                any = true;
                x_lo = std::min(x_lo, s.x[i]);
                x_hi = std::max(x_hi, s.x[i]);
                y_lo = std::min(y_lo, s.y[i]);
                y_hi = std::max(y_hi, s.y[i]);
            }
        }
        if (s.low.size() >= n && s.high.size() >= n) {
            extend_range(s.low, n, y_lo, y_hi);
            extend_range(s.high, n, y_lo, y_hi);
        }
    }
    plot_area area;
    if (any) {
        area.x = chart.log_x ? log_scale(x_lo, x_hi) : nice_scale(x_lo, x_hi);
    } else {
        area.x = chart.log_x ? log_scale(1, 10) : nice_scale(0, 1);
    }
    const bool fixed_lo = chart.y_min && std::isfinite(*chart.y_min);
    const bool fixed_hi = chart.y_max && std::isfinite(*chart.y_max);
    if (!any) {
        y_lo = 0;
        y_hi = 1;
    }
    if (fixed_lo) { y_lo = *chart.y_min; }
    if (fixed_hi) { y_hi = *chart.y_max; }
    if (fixed_lo && !fixed_hi && y_hi <= y_lo) { y_hi = y_lo + 1; }
    if (fixed_hi && !fixed_lo && y_lo >= y_hi) { y_lo = y_hi - 1; }
    area.y = nice_scale(y_lo, y_hi);
    if (fixed_lo && fixed_hi && y_lo < y_hi) {
        area.y.low = y_lo;
        area.y.high = y_hi;
    } else if (fixed_lo && y_lo < area.y.high) {
        area.y.low = y_lo;
    } else if (fixed_hi && y_hi > area.y.low) {
        area.y.high = y_hi;
    }
    const double eps = (area.y.high - area.y.low) * 1e-9;
    area.y.ticks.erase(std::remove_if(area.y.ticks.begin(), area.y.ticks.end(),
                                      [&](double t) {
                                          return t < area.y.low - eps || t > area.y.high + eps;
                                      }),
                       area.y.ticks.end());

    // Layout.
    double legend_text = 0;
    for (const series &s : chart.lines) { legend_text = std::max(legend_text, text_width(s.label, 12)); }
    const double legend_width = legend_text > 0 ? std::min(48 + legend_text, width * 0.35) : 0;
    area.top = chart.title.empty() ? 16 : 40;
    area.left = 12 + (chart.y_label.empty() ? 0 : 20) + widest_tick_label(area.y) + 10;
    const double bottom = 28 + (chart.x_label.empty() ? 0 : 22) + 6;
    const double right = legend_width > 0 ? legend_width + 16 : 20;
    area.width = std::max(40.0, width - area.left - right);
    area.height = std::max(40.0, height - area.top - bottom);

    std::string out;
    open_document(out, width, height, chart.title);
    title(out, width, chart.title);
    axes(out, area, chart.x_label, chart.y_label);
    out += "<defs><clipPath id=\"plot-clip\">";
    out += "<rect x=\"" + px(area.left) + "\" y=\"" + px(area.top) + "\" width=\"" +
           px(area.width) + "\" height=\"" + px(area.height) + "\"/></clipPath></defs>\n";
    out += "<g class=\"data\" clip-path=\"url(#plot-clip)\">\n";
    for (std::size_t k = 0; k < chart.lines.size(); ++k) {
        const series &s = chart.lines[k];
        const std::size_t n = std::min(s.x.size(), s.y.size());
        if (s.low.size() < n || s.high.size() < n || n == 0) { continue; }
        std::string d;
        // One closed polygon per run of points with a finite band.
        std::size_t i = 0;
        while (i < n) {
            const auto ok = [&](std::size_t j) {
                return area.x_ok(s.x[j]) && std::isfinite(s.low[j]) && std::isfinite(s.high[j]);
            };
            if (!ok(i)) {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j < n && ok(j)) { ++j; }
            d += d.empty() ? "M" : " M";
            for (std::size_t a = i; a < j; ++a) {
                d += (a == i ? "" : " L") + px(area.map_x(s.x[a])) + " " + px(area.map_y(s.high[a]));
            }
            for (std::size_t a = j; a-- > i;) {
                d += " L" + px(area.map_x(s.x[a])) + " " + px(area.map_y(s.low[a]));
            }
            d += " Z";
            i = j;
        }
        if (!d.empty()) {
            out += "<path class=\"band\" d=\"" + d + "\" fill=\"" +
                   std::string{okabe_ito[k % okabe_ito.size()]} +
                   "\" fill-opacity=\"0.2\" stroke=\"none\"/>\n";
        }
    }
    for (std::size_t k = 0; k < chart.lines.size(); ++k) {
        const series &s = chart.lines[k];
        const std::string colour{okabe_ito[k % okabe_ito.size()]};
        const std::size_t n = std::min(s.x.size(), s.y.size());
        std::string d;
        const auto isolated = polyline_data(
            d, n, [&](std::size_t i) { return area.x_ok(s.x[i]) && std::isfinite(s.y[i]); },
            [&](std::size_t i) { return area.map_x(s.x[i]); },
            [&](std::size_t i) { return area.map_y(s.y[i]); });
        if (!d.empty()) {
            out += "<path class=\"line\" d=\"" + d + "\" fill=\"none\" stroke=\"" + colour +
                   "\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
            if (const auto dash = dash_pattern(k); !dash.empty()) {
                out += " stroke-dasharray=\"" + std::string{dash} + "\"";
            }
            out += "/>\n";
        }
        for (const std::size_t i : isolated) {
            circle(out, area.map_x(s.x[i]), area.map_y(s.y[i]), 2.5,
                   "class=\"point\" fill=\"" + colour + "\"");
        }
    }
    out += "</g>\n";
    if (!any) { no_data(out, area.left + area.width / 2, area.top + area.height / 2); }

    if (legend_width > 0) {
        out += "<g class=\"legend\">\n";
        const double x = area.left + area.width + 14;
        double y = area.top + 10;
        for (std::size_t k = 0; k < chart.lines.size(); ++k) {
            const series &s = chart.lines[k];
            if (s.label.empty()) { continue; }
            const std::string colour{okabe_ito[k % okabe_ito.size()]};
            if (!s.low.empty() && !s.high.empty()) {
                rect(out, x, y - 6, 26, 12, "fill=\"" + colour + "\" fill-opacity=\"0.2\"");
            }
            std::string attributes = "stroke=\"" + colour + "\" stroke-width=\"2\"";
            if (const auto dash = dash_pattern(k); !dash.empty()) {
                attributes += " stroke-dasharray=\"" + std::string{dash} + "\"";
            }
            line(out, x, y, x + 26, y, attributes);
            text(out, x + 32, y + 4, s.label);
            y += 18;
        }
        out += "</g>\n";
    }
    close_document(out);
    return out;
}

} // namespace pathfinder::experiment::svg

#endif
