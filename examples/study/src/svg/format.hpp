// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_IO_SVG_FORMAT_HPP
#define PATHFINDER_IO_SVG_FORMAT_HPP

#include <array>
#include <clocale>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pathfinder::experiment::svg {

/// The Okabe-Ito colour-blind-safe palette, ordered for lines on white: blue, vermillion,
/// bluish green, orange, reddish purple, sky blue, black, yellow.
inline constexpr std::array<std::string_view, 8> okabe_ito{
    "#0072B2", "#D55E00", "#009E73", "#E69F00", "#CC79A7", "#56B4E9", "#000000", "#F0E442"};

/// Escapes `text` for XML character data and attribute values: & < > " ' become entities;
/// control characters XML 1.0 forbids (below U+0020 except tab, LF, CR) become spaces.
[[nodiscard]] inline std::string escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
                out += ' ';
            } else {
                out += c;
            }
        }
    }
    return out;
}

namespace detail {

/// printf-formats one finite double; the decimal point is '.' whatever the C locale says.
[[nodiscard]] inline std::string printf_number(const char *format, double value) {
    char buffer[64];
    const int n = std::snprintf(buffer, sizeof buffer, format, value);
    std::string out{buffer, n > 0 ? static_cast<std::size_t>(n) : std::size_t{0}};
    if (const std::lconv *lc = std::localeconv();
        lc != nullptr && lc->decimal_point != nullptr && lc->decimal_point[0] != '.' &&
        lc->decimal_point[0] != 0) {
        for (char &c : out) {
            if (c == lc->decimal_point[0]) { c = '.'; }
        }
    }
    if (out == "-0") { out = "0"; }
    return out;
}

/// A number for people and tables: "%.<digits>g"; non-finite values as nan, inf, -inf.
[[nodiscard]] inline std::string label_number(double value, int digits = 6) {
    if (std::isnan(value)) { return "nan"; }
    if (std::isinf(value)) { return value > 0 ? "inf" : "-inf"; }
    const char *format = digits <= 6 ? "%.6g" : "%.10g";
    return printf_number(format, value);
}

/// A coordinate: two decimals, trailing zeros dropped. Never writes NaN or infinity: callers
/// skip non-finite data, and as a last guard a non-finite value is written as 0.
[[nodiscard]] inline std::string px(double value) {
    if (!std::isfinite(value)) { return "0"; }
    if (value > 1e7) { value = 1e7; }
    if (value < -1e7) { value = -1e7; }
    std::string out = printf_number("%.2f", value);
    if (out.find('.') != std::string::npos) {
        while (!out.empty() && out.back() == '0') { out.pop_back(); }
        if (!out.empty() && out.back() == '.') { out.pop_back(); }
    }
    if (out == "-0") { out = "0"; }
    return out;
}

/// An sRGB colour, 0-255 a channel.
struct rgb {
    double r{0}; ///< Red.
    double g{0}; ///< Green.
    double b{0}; ///< Blue.
};

/// The colour `t` in [0, 1] of the way from `a` to `b`, linear in sRGB.
[[nodiscard]] constexpr rgb mix(rgb a, rgb b, double t) noexcept {
    return rgb{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

/// "#rrggbb" of `c`, channels rounded and clamped.
[[nodiscard]] inline std::string hex(rgb c) {
    const auto channel = [](double v) {
        const double clamped = v < 0 ? 0 : (v > 255 ? 255 : v);
        return static_cast<unsigned>(std::lround(clamped));
    };
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
    return buffer;
}

/// Relative luminance of `c` in [0, 1] (the simple Rec. 709 weights on sRGB values).
[[nodiscard]] constexpr double luminance(rgb c) noexcept {
    return (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255;
}

/// The viridis colour map (perceptually uniform, colour-blind safe) at `t` in [0, 1].
[[nodiscard]] inline rgb viridis(double t) noexcept {
    constexpr rgb stops[] = {{68, 1, 84},    {72, 36, 117},  {65, 68, 135},  {53, 95, 141},
                             {42, 120, 142}, {33, 145, 140}, {34, 168, 132}, {68, 191, 112},
                             {122, 209, 81}, {189, 223, 38}, {253, 231, 37}};
    if (!(t > 0)) { return stops[0]; }
    if (t >= 1) { return stops[10]; }
    const double at = t * 10;
    const auto i = static_cast<std::size_t>(at);
    return mix(stops[i], stops[i + 1], at - static_cast<double>(i));
}

/// Roughly how wide `text` is at `font_size` in a sans-serif font (for layout only).
[[nodiscard]] inline double text_width(std::string_view text, double font_size) noexcept {
    std::size_t glyphs = 0;
    for (const char c : text) { glyphs += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0; }
    return static_cast<double>(glyphs) * font_size * 0.58;
}

/// Opens an SVG 1.1 document of `width` x `height` pixels with a white background and a
/// <title> (omitted when `title` is empty).
inline void open_document(std::string &out, int width, int height, std::string_view title) {
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"";
    out += std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 ";
    out += std::to_string(width) + " " + std::to_string(height) + "\"";
    out += " font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
    if (!title.empty()) { out += "<title>" + escape(title) + "</title>\n"; }
    out += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(width) + "\" height=\"" +
           std::to_string(height) + "\" fill=\"#ffffff\"/>\n";
}

/// Closes the document opened by open_document.
inline void close_document(std::string &out) { out += "</svg>\n"; }

/// Appends a <text> element; `content` is escaped, `attributes` are written as given.
inline void text(std::string &out, double x, double y, std::string_view content,
                 std::string_view attributes = {}) {
    out += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\"";
    if (!attributes.empty()) {
        out += ' ';
        out += attributes;
    }
    out += '>';
    out += escape(content);
    out += "</text>\n";
}

/// Appends the figure title centred at the top, if any.
inline void title(std::string &out, int width, std::string_view content) {
    if (!content.empty()) {
        text(out, width / 2.0, 24, content, "font-size=\"16\" font-weight=\"bold\" text-anchor=\"middle\"");
    }
}

/// Appends an empty element `name` with numeric geometry attributes, then `attributes` as given.
inline void element(std::string &out, std::string_view name,
                    std::initializer_list<std::pair<std::string_view, double>> geometry,
                    std::string_view attributes) {
    out += '<';
    out += name;
    for (const auto &[key, value] : geometry) {
        out += ' ';
        out += key;
        out += "=\"" + px(value) + '"';
    }
    if (!attributes.empty()) {
        out += ' ';
        out += attributes;
    }
    out += "/>\n";
}

/// Appends a <rect>.
inline void rect(std::string &out, double x, double y, double w, double h,
                 std::string_view attributes) {
    element(out, "rect", {{"x", x}, {"y", y}, {"width", w}, {"height", h}}, attributes);
}

/// Appends a <line>.
inline void line(std::string &out, double x1, double y1, double x2, double y2,
                 std::string_view attributes) {
    element(out, "line", {{"x1", x1}, {"y1", y1}, {"x2", x2}, {"y2", y2}}, attributes);
}

/// Appends a <circle>.
inline void circle(std::string &out, double cx, double cy, double r, std::string_view attributes) {
    element(out, "circle", {{"cx", cx}, {"cy", cy}, {"r", r}}, attributes);
}

/// The "no data" note, centred at (x, y).
inline void no_data(std::string &out, double x, double y) {
    text(out, x, y, "no data", "class=\"no-data\" fill=\"#666666\" font-size=\"14\" text-anchor=\"middle\"");
}

/// A whole 320 x 200 figure that only says "no data", for inputs with nothing to draw.
[[nodiscard]] inline std::string no_data_document(std::string_view figure_title) {
    std::string out;
    open_document(out, 320, 200, figure_title);
    title(out, 320, figure_title);
    no_data(out, 160, 100);
    close_document(out);
    return out;
}

} // namespace detail

/// A whitespace-separated table for pgfplots' \addplot table: a header row of `columns`, then one
/// line per row; numbers as "%.10g" (C locale), non-finite values as nan, inf, -inf. Whitespace in
/// a column name becomes '_', an empty name becomes "c<index>". A row shorter than the header is
/// padded with nan and values beyond the header are left out, so the table stays rectangular.
[[nodiscard]] inline std::string pgfplots_table(const std::vector<std::string> &columns,
                                                const std::vector<std::vector<double>> &rows) {
    std::string out;
    for (std::size_t c = 0; c < columns.size(); ++c) {
        if (c != 0) { out += ' '; }
        std::string name = columns[c];
        if (name.empty()) { name = "c" + std::to_string(c); }
        for (char &ch : name) {
            if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\v' || ch == '\f') {
                ch = '_';
            }
        }
        out += name;
    }
    out += '\n';
    for (const auto &row : rows) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (c != 0) { out += ' '; }
            out += detail::label_number(c < row.size() ? row[c] : std::nan(""), 10);
        }
        out += '\n';
    }
    return out;
}

} // namespace pathfinder::experiment::svg

#endif
