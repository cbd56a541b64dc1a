// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_SVG_BOX_PLOT_HPP
#define PATHFINDER_STUDY_SVG_BOX_PLOT_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "axis.hpp"
#include "format.hpp"

namespace pathfinder::study::svg {

/// One box of a box plot.
struct box_group {
    std::string label;          ///< Text under the box.
    std::vector<double> values; ///< The sample; non-finite values are left out.
    /// A reference value for this box (say A*'s optimum on its map), drawn as a short dashed
    /// line across the box's slot; NaN for none.
    double reference{std::nan("")};
};

/// A box plot: Tukey boxes (quartiles by R's type 7, whiskers to the most extreme values within
/// 1.5 IQR of the box, the values beyond as dots) with the mean as a diamond, and per box an
/// optional reference mark. The vertical axis is scaled to the whiskers, means and references
/// (with a margin), never to the outliers: outliers beyond it are drawn as an arrow at the edge
/// with their count.
struct box_plot {
    std::string title;                        ///< Figure title (also the SVG <title>).
    std::string y_label;                      ///< Vertical axis label.
    std::vector<box_group> groups;            ///< The boxes, left to right.
    int width{720};                           ///< Figure width in pixels (at least 240).
    int height{440};                          ///< Figure height in pixels (at least 180).
    std::string reference_label{"reference"}; ///< What the reference marks are, for the key.
};

/// Several box plots on one canvas, one above the other (small multiples, say one per reward
/// model), with one title, one key and one caption. Each panel's title is its subtitle; its own
/// width and height are ignored: every panel is `panel_width` x `panel_height` (at least 240 x
/// 180).
struct box_panels {
    std::string title;            ///< Figure title (also the SVG <title>).
    std::vector<box_plot> panels; ///< The panels, top to bottom.
    int panel_width{720};         ///< Width of every panel in pixels.
    int panel_height{380};        ///< Height of every panel in pixels.
    std::string caption{};        ///< A note under the key, wrapped.
};

/// What a box shows for one sample.
struct box_summary {
    std::size_t count{0};              ///< Number of finite values.
    double q1{std::nan("")};           ///< First quartile (R type 7).
    double median{std::nan("")};       ///< Median.
    double q3{std::nan("")};           ///< Third quartile (R type 7).
    double low_whisker{std::nan("")};  ///< Smallest value >= q1 - 1.5 IQR.
    double high_whisker{std::nan("")}; ///< Largest value <= q3 + 1.5 IQR.
    double mean{std::nan("")};         ///< Arithmetic mean.
    std::vector<double> outliers{};    ///< Values beyond the whiskers, ascending.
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
    values.erase(
        std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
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

namespace detail {

/// How a box plot writes its group labels.
struct group_labels {
    std::vector<std::vector<std::string>> lines; ///< Per group, its lines (empty: thinned out).
    bool rotated{false};                         ///< Written vertically, reading upwards.
    double height{0};                            ///< Pixels they take under the axis.
};

/// Size of group labels.
inline constexpr double group_label_size = 12;
/// Line height of horizontal group labels.
inline constexpr double group_label_line = 15;

/// The group labels of `groups` in slots `slot` pixels wide: horizontal on one line when every
/// label fits its slot, else on two lines when that makes every one fit, else rotated and at most
/// `max_rotated` pixels long (shortened with "..."), every second, third... one when the slots
/// are narrower than a line of text.
[[nodiscard]] inline group_labels layout_group_labels(const std::vector<box_group> &groups,
                                                      double slot, double max_rotated) {
    group_labels out;
    const double room = slot - 6;
    bool one_line = true, two_lines = true;
    for (const box_group &g : groups) {
        one_line = one_line && text_width(g.label, group_label_size) <= room;
        const auto wrapped = wrap_text(g.label, group_label_size, room, 2);
        std::string joined;
        for (const auto &l : wrapped) {
            joined += (joined.empty() ? "" : " ") + l;
        }
        std::string words;
        for (std::size_t i = 0; i < g.label.size();) {
            const std::size_t space = std::min(g.label.find(' ', i), g.label.size());
            if (space > i) { words += (words.empty() ? "" : " ") + g.label.substr(i, space - i); }
            i = space + 1;
        }
        two_lines = two_lines && joined == words;
    }
    if (one_line || two_lines) {
        std::size_t most = 0;
        for (const box_group &g : groups) {
            out.lines.push_back(one_line ? std::vector<std::string>{g.label}
                                         : wrap_text(g.label, group_label_size, room, 2));
            most = std::max(most, out.lines.back().size());
        }
        out.height = 10 + group_label_line * static_cast<double>(most);
        return out;
    }
    out.rotated = true;
    const double line_height = group_label_size * (font_ascent + font_descent) + 3;
    const std::size_t stride =
        slot >= line_height ? 1 : static_cast<std::size_t>(std::ceil(line_height / slot));
    double longest = 0;
    for (std::size_t i = 0; i < groups.size(); ++i) {
        if (i % stride != 0) {
            out.lines.emplace_back();
            continue;
        }
        out.lines.push_back({fit_text(groups[i].label, group_label_size, max_rotated)});
        longest = std::max(longest, text_width(out.lines.back().front(), group_label_size));
    }
    out.height = 10 + longest + 4;
    return out;
}

/// One entry of a box plot's key: its text and the mark's width before it.
struct key_entry {
    int mark;         ///< 0 box, 1 whisker, 2 mean, 3 outlier, 4 reference, 5 beyond the axis.
    std::string text; ///< What it says.
};

/// Where each key entry goes when they flow in rows `width` pixels wide from `x0`.
[[nodiscard]] inline std::vector<std::pair<double, std::size_t>>
key_layout(const std::vector<key_entry> &entries, double x0, double width) {
    std::vector<std::pair<double, std::size_t>> at;
    double x = x0;
    std::size_t row = 0;
    for (const key_entry &e : entries) {
        const double w = 20 + text_width(e.text, tick_size);
        if (x > x0 && x + w > x0 + width) {
            x = x0;
            ++row;
        }
        at.emplace_back(x, row);
        x += w + 16;
    }
    return at;
}

/// The vertical axis of boxes `boxes` with references from `groups`: their whiskers and the
/// references with a 6 % margin, grown to nice ticks, and 2 % beyond the ticks at both ends.
/// Outliers and means do not set it.
[[nodiscard]] inline axis_scale box_axis(const std::vector<box_summary> &boxes,
                                         const std::vector<box_group> &groups, bool &any) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (boxes[i].count > 0) {
            lo = std::min(lo, boxes[i].low_whisker);
            hi = std::max(hi, boxes[i].high_whisker);
        }
        if (i < groups.size() && std::isfinite(groups[i].reference)) {
            lo = std::min(lo, groups[i].reference);
            hi = std::max(hi, groups[i].reference);
        }
    }
    any = lo <= hi;
    if (!any) { return nice_scale(0, 1); }
    const double pad = std::max((hi - lo) * 0.06, std::abs(hi) * 1e-3);
    axis_scale scale = nice_scale(lo - pad, hi + pad);
    // 2 % of room beyond the nice ends (the ticks stay), so that an outlier or a mean on a tick
    // at the end is drawn inside the frame, not on it.
    const double room = (scale.high - scale.low) * 0.02;
    scale.low -= room;
    scale.high += room;
    return scale;
}

/// A triangle pointing up (`up`) or down with its tip at (x, y), `s` pixels tall.
[[nodiscard]] inline std::string edge_arrow(double x, double y, double s, bool up) {
    const double base = up ? y + s : y - s;
    return "M" + px(x) + " " + px(y) + " L" + px(x + s * 0.6) + " " + px(base) + " L" +
           px(x - s * 0.6) + " " + px(base) + " Z";
}

/// What a drawn box plot showed, for its key.
struct boxes_drawn {
    bool reference{false}; ///< Some box has a reference mark.
    bool beyond{false};    ///< Some value lies beyond the axis.
};

/// Height of the subtitle `text` of a panel `w` pixels wide (0 without one).
[[nodiscard]] inline double box_subtitle_height(std::string_view text, double w) {
    const auto lines = wrap_text(text, 13, w - 20, 2, true);
    return lines.empty() ? 0 : 6 + 17 * static_cast<double>(lines.size());
}

/// Draws the boxes of `plot` into the rectangle (x0, y0, w, h): its title as a subtitle when
/// `subtitle`, the axis, the boxes, the group labels under them.
inline boxes_drawn draw_boxes(std::string &out, const box_plot &plot, double x0, double y0,
                              double w, double h, bool subtitle, std::size_t id) {
    boxes_drawn drawn;
    std::vector<box_summary> boxes;
    for (const box_group &g : plot.groups) {
        boxes.push_back(summarize(g.values));
        drawn.reference = drawn.reference || std::isfinite(g.reference);
    }
    double head = 8;
    if (subtitle) {
        const auto lines = wrap_text(plot.title, 13, w - 20, 2, true);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            text(out, x0 + w / 2, y0 + 4 + 13 * font_ascent + 17 * static_cast<double>(i), lines[i],
                 "class=\"subtitle\" font-size=\"13\" font-weight=\"bold\" text-anchor=\"middle\"");
        }
        head += box_subtitle_height(plot.title, w);
    }
    bool any = false;
    plot_area area;
    area.y = box_axis(boxes, plot.groups, any);
    // What lies beyond the top of the axis is named in a strip above the frame (a line for the
    // count, one for the mean): the notes never cover a box.
    const auto notes_of = [&](const box_summary &b, bool up) {
        std::vector<std::string> notes;
        if (b.count == 0) { return notes; }
        std::size_t n = 0;
        for (const double v : b.outliers) {
            n += (up ? v > area.y.high : v < area.y.low) ? 1 : 0;
        }
        if (n > 0) { notes.push_back(std::to_string(n) + (up ? " above" : " below")); }
        if (up ? b.mean > area.y.high : b.mean < area.y.low) {
            notes.push_back("mean " + printf_number("%.4g", b.mean));
        }
        return notes;
    };
    std::size_t strip = 0;
    for (const box_summary &b : boxes) {
        strip = std::max(strip, notes_of(b, true).size());
    }
    head += 11 * static_cast<double>(strip) + (strip > 0 ? 2 : 0);
    area.top = y0 + head;
    double y_label_x = 0;
    area.left = axis_left(area.y, !plot.y_label.empty(), x0, y_label_x);
    area.width = std::max(40.0, x0 + w - area.left - 16);
    const double slot =
        plot.groups.empty() ? area.width : area.width / static_cast<double>(plot.groups.size());
    const group_labels labels =
        layout_group_labels(plot.groups, slot, std::max(40.0, (h - head) * 0.3));
    area.height = std::max(60.0, h - head - labels.height - 6);
    const double bottom = area.top + area.height;

    axes(out, area, {}, plot.y_label, false, y_label_x);
    const std::string clip = "box-clip-" + std::to_string(id);
    // Marks may reach a few pixels past the frame (a mean on the edge), never the axis labels.
    out += "<defs><clipPath id=\"" + clip + "\"><rect x=\"" + px(area.left) + "\" y=\"" +
           px(area.top - 6) + "\" width=\"" + px(area.width) + "\" height=\"" +
           px(area.height + 12) + "\"/></clipPath></defs>\n";
    const double box_width = std::min(60.0, slot * 0.55);
    const auto beyond = [&](double v) { return v > area.y.high || v < area.y.low; };
    for (std::size_t i = 0; i < plot.groups.size(); ++i) {
        const box_summary &b = boxes[i];
        const double x = area.left + (static_cast<double>(i) + 0.5) * slot;
        const std::string colour{okabe_ito[i % okabe_ito.size()]};
        const auto &label = labels.lines[i];
        if (labels.rotated && !label.empty()) {
            const double tx = x + (font_ascent - font_descent) * group_label_size / 2;
            out += "<text class=\"group-label\" x=\"0\" y=\"0\" font-size=\"12\" "
                   "text-anchor=\"end\" transform=\"translate(" +
                   px(tx) + " " + px(bottom + 10) + ") rotate(-90)\">" + escape(label.front()) +
                   "</text>\n";
        } else {
            for (std::size_t l = 0; l < label.size(); ++l) {
                text(out, x,
                     bottom + 6 + group_label_size * font_ascent +
                         group_label_line * static_cast<double>(l),
                     label[l], "class=\"group-label\" font-size=\"12\" text-anchor=\"middle\"");
            }
        }
        line(out, x, bottom, x, bottom + 5, "stroke=\"#000000\"");
        if (std::isfinite(plot.groups[i].reference) && !beyond(plot.groups[i].reference)) {
            const double ry = area.map_y(plot.groups[i].reference);
            line(out, x - slot * 0.45, ry, x + slot * 0.45, ry,
                 "class=\"reference\" stroke=\"#555555\" stroke-width=\"1.5\" "
                 "stroke-dasharray=\"5 3\"");
        }
        if (b.count == 0) {
            // Mid-height, unless the reference mark runs there: then clear of it.
            double y = area.top + area.height / 2;
            if (std::isfinite(plot.groups[i].reference) && !beyond(plot.groups[i].reference)) {
                const double ry = area.map_y(plot.groups[i].reference);
                if (std::abs(ry - y) < 18) { y = ry - 18 > area.top + 14 ? ry - 10 : ry + 22; }
            }
            text(out, x, y, fit_text("no data", 12, slot - 2),
                 "class=\"no-data\" fill=\"#666666\" text-anchor=\"middle\"");
            continue;
        }
        out += "<g class=\"box\" stroke=\"#000000\" stroke-width=\"1.2\" clip-path=\"url(#" + clip +
               ")\">\n";
        const double cap = box_width * 0.5;
        line(out, x, area.map_y(b.low_whisker), x, area.map_y(b.q1), "class=\"whisker\"");
        line(out, x, area.map_y(b.q3), x, area.map_y(b.high_whisker), "class=\"whisker\"");
        line(out, x - cap / 2, area.map_y(b.low_whisker), x + cap / 2, area.map_y(b.low_whisker),
             "class=\"cap\"");
        line(out, x - cap / 2, area.map_y(b.high_whisker), x + cap / 2, area.map_y(b.high_whisker),
             "class=\"cap\"");
        rect(out, x - box_width / 2, area.map_y(b.q3), box_width,
             area.map_y(b.q1) - area.map_y(b.q3),
             "class=\"quartiles\" fill=\"" + colour + "\" fill-opacity=\"0.35\"");
        line(out, x - box_width / 2, area.map_y(b.median), x + box_width / 2, area.map_y(b.median),
             "class=\"median\" stroke-width=\"2.5\"");
        if (!beyond(b.mean)) {
            out += "<path class=\"mean\" d=\"" +
                   diamond(x, area.map_y(b.mean), std::min(4.5, slot * 0.3)) +
                   "\" fill=\"#ffffff\"/>\n";
        }
        for (const double v : b.outliers) {
            if (!beyond(v)) {
                circle(out, x, area.map_y(v), 2.5,
                       "class=\"outlier\" fill=\"none\" stroke=\"" + colour + "\"");
            }
        }
        out += "</g>\n";
        // Values beyond the axis: an arrow at the edge and their count (and the mean, if it is
        // off the axis too): above the frame for the top, inside it for the bottom.
        for (const bool up : {true, false}) {
            const std::vector<std::string> notes = notes_of(b, up);
            if (notes.empty()) { continue; }
            drawn.beyond = true;
            const double tip = up ? area.top + 1 : bottom - 1;
            out += "<path class=\"off-scale\" d=\"" + edge_arrow(x, tip, 7, up) + "\" fill=\"" +
                   colour + "\" stroke=\"#000000\" stroke-width=\"0.8\"/>\n";
            for (std::size_t k = 0; k < notes.size(); ++k) {
                const double ty = up ? area.top - 3 - 10 * font_descent -
                                           11 * static_cast<double>(notes.size() - 1 - k)
                                     : bottom - 9 - 3 - 10 * font_descent -
                                           11 * static_cast<double>(notes.size() - 1 - k);
                text(out, x, ty, fit_text(notes[k], 10, slot - 4),
                     "class=\"off-scale-count\" font-size=\"10\" text-anchor=\"middle\"");
            }
        }
    }
    if (!any) { no_data(out, area.left + area.width / 2, area.top + area.height / 2); }
    return drawn;
}

/// The key entries of box plots that drew `drawn`.
[[nodiscard]] inline std::vector<key_entry> box_key(const boxes_drawn &drawn,
                                                    const std::string &reference_label) {
    std::vector<key_entry> key{{0, "quartiles (R type 7), median"},
                               {1, "whiskers: 1.5 IQR"},
                               {2, "mean"},
                               {3, "outliers"}};
    if (drawn.reference) { key.push_back({4, reference_label}); }
    if (drawn.beyond) { key.push_back({5, "values beyond the axis (count)"}); }
    return key;
}

/// Height of `key` flowed `width` pixels wide.
[[nodiscard]] inline double box_key_height(const std::vector<key_entry> &key, double width) {
    return 16 * static_cast<double>(key_layout(key, 12, width).back().second + 1) + 8;
}

/// Draws `key` in rows `width` pixels wide from (x0, top).
inline void draw_box_key(std::string &out, const std::vector<key_entry> &key, double x0, double top,
                         double width) {
    const auto key_at = key_layout(key, x0, width);
    out += "<g class=\"legend\" font-size=\"11\">\n";
    for (std::size_t k = 0; k < key.size(); ++k) {
        const double x = key_at[k].first;
        const double y = top + 12 + 16 * static_cast<double>(key_at[k].second);
        switch (key[k].mark) {
        case 0:
            rect(out, x, y - 8, 14, 10, "fill=\"#bbbbbb\" stroke=\"#000000\"");
            break;
        case 1:
            line(out, x + 7, y - 9, x + 7, y + 1, "stroke=\"#000000\"");
            line(out, x + 3, y - 9, x + 11, y - 9, "stroke=\"#000000\"");
            break;
        case 2:
            out += "<path d=\"" + diamond(x + 7, y - 4, 4.5) +
                   "\" fill=\"#ffffff\" stroke=\"#000000\"/>\n";
            break;
        case 3:
            circle(out, x + 7, y - 4, 2.5, "fill=\"none\" stroke=\"#000000\"");
            break;
        case 4:
            line(out, x, y - 4, x + 14, y - 4,
                 "stroke=\"#555555\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"");
            break;
        default:
            out += "<path d=\"" + edge_arrow(x + 7, y - 9, 9, true) +
                   "\" fill=\"#bbbbbb\" stroke=\"#000000\" stroke-width=\"0.8\"/>\n";
        }
        text(out, x + 20, y, key[k].text);
    }
    out += "</g>\n";
}

} // namespace detail

/// Renders `plot` as a standalone SVG 1.1 document. Group labels go horizontally when they fit
/// their slot (on two lines if need be), else vertically; the key at the bottom flows into rows.
[[nodiscard]] inline std::string render(const box_plot &plot) {
    using namespace detail;
    const int width = std::max(plot.width, 240);
    int height = std::max(plot.height, 180);
    const double top = title_height(width, plot.title);
    // The key's size does not depend on the boxes beyond two flags: lay it out for all entries.
    std::vector<box_summary> boxes;
    boxes_drawn flags;
    for (const box_group &g : plot.groups) {
        boxes.push_back(summarize(g.values));
        flags.reference = flags.reference || std::isfinite(g.reference);
    }
    bool any = false;
    const axis_scale y = box_axis(boxes, plot.groups, any);
    for (const box_summary &b : boxes) {
        if (b.count == 0) { continue; }
        const bool outlier_off =
            !b.outliers.empty() && (b.outliers.front() < y.low || b.outliers.back() > y.high);
        flags.beyond = flags.beyond || outlier_off || b.mean < y.low || b.mean > y.high;
    }
    const auto key = box_key(flags, plot.reference_label);
    const double key_h = box_key_height(key, width - 24);
    // Room for a plot of at least 80 pixels over the group labels.
    double label_room = 0;
    {
        double y_label_x = 0;
        const double left = axis_left(y, !plot.y_label.empty(), 0, y_label_x);
        const double slot = plot.groups.empty() ? width - left - 16
                                                : std::max(40.0, width - left - 16) /
                                                      static_cast<double>(plot.groups.size());
        label_room =
            layout_group_labels(plot.groups, slot, std::max(40.0, (height - top) * 0.3)).height;
    }
    height = std::max(height, static_cast<int>(std::ceil(top + 80 + label_room + 6 + key_h + 8)));
    std::string out;
    open_document(out, width, height, plot.title);
    title(out, width, plot.title);
    const double plot_h = height - top - key_h - 8;
    draw_boxes(out, plot, 0, top - 8, width, plot_h + 8, false, 0);
    draw_box_key(out, key, 12, top + plot_h, width - 24);
    close_document(out);
    return out;
}

/// Renders `panels` as one standalone SVG 1.1 document: the title across the top, the panels
/// one above the other, one key and the caption under them.
[[nodiscard]] inline std::string render(const box_panels &panels) {
    using namespace detail;
    const std::size_t columns = 1;
    const double pw = std::max(panels.panel_width, 240);
    const double ph = std::max(panels.panel_height, 180);
    const std::size_t count = std::max<std::size_t>(panels.panels.size(), 1);
    const std::size_t rows = (count + columns - 1) / columns;
    const double width = pw * static_cast<double>(std::min(columns, count));
    const double top = title_height(width, panels.title);
    // Draw the panels first (their flags decide the key), then the key and caption below.
    std::string body;
    boxes_drawn flags;
    std::string reference_label = "reference";
    for (std::size_t p = 0; p < panels.panels.size(); ++p) {
        body += "<g class=\"panel\">\n";
        const boxes_drawn d =
            draw_boxes(body, panels.panels[p], pw * static_cast<double>(p % columns),
                       top - 8 + ph * static_cast<double>(p / columns), pw, ph, true, p);
        body += "</g>\n";
        flags.reference = flags.reference || d.reference;
        flags.beyond = flags.beyond || d.beyond;
        if (d.reference) { reference_label = panels.panels[p].reference_label; }
    }
    const auto key = box_key(flags, reference_label);
    const double key_top = top - 8 + ph * static_cast<double>(rows) + 4;
    const double key_h = box_key_height(key, width - 24);
    const auto caption = wrap_text(panels.caption, 11, width - 24, 6);
    const double height =
        key_top + key_h + (caption.empty() ? 0 : 4 + 14 * static_cast<double>(caption.size())) + 8;
    std::string out;
    open_document(out, static_cast<int>(std::ceil(width)), static_cast<int>(std::ceil(height)),
                  panels.title);
    title(out, width, panels.title);
    if (panels.panels.empty()) { no_data(out, width / 2, top + ph / 2); }
    out += body;
    draw_box_key(out, key, 12, key_top, width - 24);
    for (std::size_t i = 0; i < caption.size(); ++i) {
        text(out, 12, key_top + key_h + 4 + 11 * font_ascent + 14 * static_cast<double>(i),
             caption[i], "class=\"caption\" font-size=\"11\" fill=\"#333333\"");
    }
    close_document(out);
    return out;
}

} // namespace pathfinder::study::svg

#endif
