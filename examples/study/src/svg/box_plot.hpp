// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_IO_SVG_BOX_PLOT_HPP
#define PATHFINDER_IO_SVG_BOX_PLOT_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "axis.hpp"
#include "format.hpp"

namespace pathfinder::experiment::svg {

/// One box of a box plot.
struct box_group {
    std::string label;          ///< Text under the box.
    std::vector<double> values; ///< The sample; non-finite values are left out.
};

/// A box plot: Tukey boxes (quartiles by R's type 7, whiskers to the most extreme values within
/// 1.5 IQR of the box, the values beyond as dots) with the mean as a diamond.
struct box_plot {
    std::string title;             ///< Figure title (also the SVG <title>).
    std::string y_label;           ///< Vertical axis label.
    std::vector<box_group> groups; ///< The boxes, left to right.
    int width{720};                ///< Figure width in pixels (at least 240).
    int height{440};               ///< Figure height in pixels (at least 180).
};

/// What a box shows for one sample.
struct box_summary {
    std::size_t count{0};                        ///< Number of finite values.
    double q1{std::nan("")};                     ///< First quartile (R type 7).
    double median{std::nan("")};                 ///< Median.
    double q3{std::nan("")};                     ///< Third quartile (R type 7).
    double low_whisker{std::nan("")};            ///< Smallest value >= q1 - 1.5 IQR.
    double high_whisker{std::nan("")};           ///< Largest value <= q3 + 1.5 IQR.
    double mean{std::nan("")};                   ///< Arithmetic mean.
    std::vector<double> outliers{};              ///< Values beyond the whiskers, ascending.
};

/// Quantile `p` in [0, 1] of ascending `sorted` by R's type 7: h = (n - 1) p, linear between
/// the order statistics around h. NaN for an empty sample.
[[nodiscard]] inline double quantile_type7(const std::vector<double> &sorted, double p) noexcept {
    if (sorted.empty()) { return std::nan(""); }
    const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= sorted.size()) { return sorted.back(); }
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

/// The box of `values` (non-finite values are dropped); all NaN when none is left.
[[nodiscard]] inline box_summary summarize(std::vector<double> values) {
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                 values.end());
    std::sort(values.begin(), values.end());
    box_summary s;
    s.count = values.size();
    if (values.empty()) { return s; }
    s.q1 = quantile_type7(values, 0.25);
    s.median = quantile_type7(values, 0.5);
    s.q3 = quantile_type7(values, 0.75);
    const double iqr = s.q3 - s.q1;
    const double low_fence = s.q1 - 1.5 * iqr;
    const double high_fence = s.q3 + 1.5 * iqr;
    double sum = 0;
    s.low_whisker = s.q1;
    s.high_whisker = s.q3;
    for (const double v : values) {
        sum += v;
        if (v < low_fence || v > high_fence) {
            s.outliers.push_back(v);
        } else {
            s.low_whisker = std::min(s.low_whisker, v);
            s.high_whisker = std::max(s.high_whisker, v);
        }
    }
    s.mean = sum / static_cast<double>(values.size());
    return s;
}

namespace detail {

/// A diamond marker path centred at (x, y), `r` from centre to corner.
[[nodiscard]] inline std::string diamond(double x, double y, double r) {
    return "M" + px(x) + " " + px(y - r) + " L" + px(x + r) + " " + px(y) + " L" + px(x) + " " +
           px(y + r) + " L" + px(x - r) + " " + px(y) + " Z";
}

} // namespace detail

/// Renders `plot` as a standalone SVG 1.1 document.
[[nodiscard]] inline std::string render(const box_plot &plot) {
    using namespace detail;
    const int width = std::max(plot.width, 240);
    const int height = std::max(plot.height, 180);
    std::vector<box_summary> boxes;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const box_group &g : plot.groups) {
        boxes.push_back(summarize(g.values));
        const box_summary &b = boxes.back();
        if (b.count == 0) { continue; }
        lo = std::min({lo, b.low_whisker, b.outliers.empty() ? lo : b.outliers.front()});
        hi = std::max({hi, b.high_whisker, b.outliers.empty() ? hi : b.outliers.back()});
    }
    const bool any = lo <= hi;
    plot_area area;
    // 2 % headroom so that marks on the extremes stay off the frame.
    const double pad = any ? (hi - lo) * 0.02 : 0;
    area.y = any ? nice_scale(lo - pad, hi + pad) : nice_scale(0, 1);
    area.top = plot.title.empty() ? 16 : 40;
    area.left = 12 + (plot.y_label.empty() ? 0 : 20) + widest_tick_label(area.y) + 10;
    area.width = std::max(40.0, width - area.left - 20);
    area.height = std::max(40.0, height - area.top - 28 - 30);

    std::string out;
    open_document(out, width, height, plot.title);
    title(out, width, plot.title);
    axes(out, area, {}, plot.y_label, false);
    const double slot = plot.groups.empty() ? area.width : area.width / static_cast<double>(plot.groups.size());
    const double box_width = std::min(60.0, slot * 0.55);
    const double bottom = area.top + area.height;
    for (std::size_t i = 0; i < plot.groups.size(); ++i) {
        const box_summary &b = boxes[i];
        const double x = area.left + (static_cast<double>(i) + 0.5) * slot;
        const std::string colour{okabe_ito[i % okabe_ito.size()]};
        text(out, x, bottom + 18, plot.groups[i].label, "class=\"group-label\" font-size=\"12\" text-anchor=\"middle\"");
        line(out, x, bottom, x, bottom + 5, "stroke=\"#000000\"");
        if (b.count == 0) {
            text(out, x, area.top + area.height / 2, "no data", "class=\"no-data\" fill=\"#666666\" text-anchor=\"middle\"");
            continue;
        }
        out += "<g class=\"box\" stroke=\"#000000\" stroke-width=\"1.2\">\n";
        const double cap = box_width * 0.5;
        line(out, x, area.map_y(b.low_whisker), x, area.map_y(b.q1), "class=\"whisker\"");
        line(out, x, area.map_y(b.q3), x, area.map_y(b.high_whisker), "class=\"whisker\"");
        line(out, x - cap / 2, area.map_y(b.low_whisker), x + cap / 2, area.map_y(b.low_whisker), "class=\"cap\"");
        line(out, x - cap / 2, area.map_y(b.high_whisker), x + cap / 2, area.map_y(b.high_whisker), "class=\"cap\"");
        rect(out, x - box_width / 2, area.map_y(b.q3), box_width, area.map_y(b.q1) - area.map_y(b.q3),
             "class=\"quartiles\" fill=\"" + colour + "\" fill-opacity=\"0.35\"");
        line(out, x - box_width / 2, area.map_y(b.median), x + box_width / 2, area.map_y(b.median),
             "class=\"median\" stroke-width=\"2.5\"");
        out += "<path class=\"mean\" d=\"" + diamond(x, area.map_y(b.mean), 4.5) +
               "\" fill=\"#ffffff\"/>\n";
        for (const double v : b.outliers) {
            circle(out, x, area.map_y(v), 2.5, "class=\"outlier\" fill=\"none\" stroke=\"" + colour + "\"");
        }
        out += "</g>\n";
    }
    if (!any) { no_data(out, area.left + area.width / 2, area.top + area.height / 2); }

    // Key: what the marks mean.
    out += "<g class=\"legend\" font-size=\"11\">\n";
    const double y = height - 12.0;
    double x = area.left;
    rect(out, x, y - 8, 14, 10, "fill=\"#bbbbbb\" stroke=\"#000000\"");
    text(out, x + 20, y, "quartiles (R type 7), median");
    x += 20 + text_width("quartiles (R type 7), median", 11) + 16;
    line(out, x, y - 9, x, y + 1, "stroke=\"#000000\"");
    line(out, x - 4, y - 9, x + 4, y - 9, "stroke=\"#000000\"");
    text(out, x + 10, y, "whiskers: 1.5 IQR");
    x += 10 + text_width("whiskers: 1.5 IQR", 11) + 16;
    out += "<path d=\"" + diamond(x, y - 4, 4.5) + "\" fill=\"#ffffff\" stroke=\"#000000\"/>\n";
    text(out, x + 10, y, "mean");
    x += 10 + text_width("mean", 11) + 16;
    circle(out, x, y - 4, 2.5, "fill=\"none\" stroke=\"#000000\"");
    text(out, x + 8, y, "outliers");
    out += "</g>\n";
    close_document(out);
    return out;
}

} // namespace pathfinder::experiment::svg

#endif
