// SPDX-License-Identifier: MIT
// A small, independent XML well-formedness checker for the SVG tests: one root element, balanced
// and matching tags, names that are XML names, every attribute quoted and unique in its element,
// no raw '<' in attribute values, '&' only as a known entity, nothing but whitespace and
// comments outside the root. Not a full XML parser (no DTDs, CDATA or processing instructions
// after the declaration): the SVG writer emits none of those.
#ifndef PATHFINDER_TESTS_IO_XML_CHECK_HPP
#define PATHFINDER_TESTS_IO_XML_CHECK_HPP

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdio>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace pathfinder::test {

/// Empty when `doc` is well-formed, else what is wrong and where.
inline std::string xml_error(std::string_view doc) {
    std::size_t i = 0;
    const auto fail = [&](const std::string &what) {
        return what + " at offset " + std::to_string(i) + ": '" + std::string{doc.substr(i, 40)} +
               "'";
    };
    const auto name_start = [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_' || c == ':';
    };
    const auto name_char = [&](char c) {
        return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '-' ||
               c == '.';
    };
    const auto read_name = [&]() {
        const std::size_t start = i;
        if (i < doc.size() && name_start(doc[i])) {
            ++i;
            while (i < doc.size() && name_char(doc[i])) {
                ++i;
            }
        }
        return std::string{doc.substr(start, i - start)};
    };
    const auto skip_space = [&]() {
        while (i < doc.size() && std::isspace(static_cast<unsigned char>(doc[i])) != 0) {
            ++i;
        }
    };
    // Checks an entity reference starting at doc[at] == '&'; returns its length or 0.
    const auto entity = [&](std::size_t at) -> std::size_t {
        const std::size_t semi = doc.find(';', at);
        if (semi == std::string_view::npos || semi - at > 10) { return 0; }
        const std::string_view body = doc.substr(at + 1, semi - at - 1);
        if (body == "amp" || body == "lt" || body == "gt" || body == "quot" || body == "apos") {
            return semi - at + 1;
        }
        if (body.size() >= 2 && body[0] == '#') {
            const bool hex = body[1] == 'x';
            const std::string_view digits = body.substr(hex ? 2 : 1);
            if (digits.empty()) { return 0; }
            for (const char c : digits) {
                if (!(hex ? std::isxdigit(static_cast<unsigned char>(c))
                          : std::isdigit(static_cast<unsigned char>(c)))) {
                    return 0;
                }
            }
            return semi - at + 1;
        }
        return 0;
    };
    const auto check_chars = [&](std::size_t from, std::size_t to, bool attribute) -> std::string {
        for (std::size_t k = from; k < to; ++k) {
            const char c = doc[k];
            if (c == '<') { return "raw '<'"; }
            if (attribute && c == '>') { continue; }
            if (c == '&') {
                const std::size_t n = entity(k);
                if (n == 0) { return "bad entity"; }
                k += n - 1;
            }
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
                return "control character";
            }
        }
        return {};
    };

    if (doc.substr(0, 5) == "<?xml") {
        const std::size_t end = doc.find("?>");
        if (end == std::string_view::npos) { return fail("unterminated XML declaration"); }
        i = end + 2;
    }
    std::vector<std::string> open;
    int roots = 0;
    while (i < doc.size()) {
        if (doc[i] != '<') {
            const std::size_t next = std::min(doc.find('<', i), doc.size());
            if (open.empty()) {
                for (std::size_t k = i; k < next; ++k) {
                    if (std::isspace(static_cast<unsigned char>(doc[k])) == 0) {
                        return fail("text outside the root element");
                    }
                }
            } else if (const std::string e = check_chars(i, next, false); !e.empty()) {
                return fail(e + " in text");
            }
            i = next;
            continue;
        }
        if (doc.substr(i, 4) == "<!--") {
            const std::size_t end = doc.find("-->", i + 4);
            if (end == std::string_view::npos) { return fail("unterminated comment"); }
            if (doc.substr(i + 4, end - i - 4).find("--") != std::string_view::npos) {
                return fail("'--' inside a comment");
            }
            i = end + 3;
            continue;
        }
        if (doc.substr(i, 2) == "</") {
            i += 2;
            const std::string name = read_name();
            skip_space();
            if (i >= doc.size() || doc[i] != '>') { return fail("bad end tag"); }
            if (open.empty() || open.back() != name) {
                return fail("end tag </" + name + "> does not match <" +
                            (open.empty() ? std::string{} : open.back()) + ">");
            }
            open.pop_back();
            ++i;
            continue;
        }
        ++i;
        const std::string name = read_name();
        if (name.empty()) { return fail("bad tag name"); }
        if (open.empty() && ++roots > 1) { return fail("a second root element"); }
        std::set<std::string> attributes;
        bool self_closing = false;
        while (true) {
            const std::size_t before = i;
            skip_space();
            if (i >= doc.size()) { return fail("unterminated tag"); }
            if (doc[i] == '>') {
                ++i;
                break;
            }
            if (doc.substr(i, 2) == "/>") {
                i += 2;
                self_closing = true;
                break;
            }
            if (i == before) { return fail("no space before an attribute"); }
            const std::string attribute = read_name();
            if (attribute.empty()) { return fail("bad attribute name"); }
            if (!attributes.insert(attribute).second) {
                return fail("duplicate attribute " + attribute);
            }
            skip_space();
            if (i >= doc.size() || doc[i] != '=') { return fail("attribute without '='"); }
            ++i;
            skip_space();
            if (i >= doc.size() || (doc[i] != '"' && doc[i] != '\'')) {
                return fail("unquoted attribute");
            }
            const char quote = doc[i++];
            const std::size_t end = doc.find(quote, i);
            if (end == std::string_view::npos) { return fail("unterminated attribute"); }
            if (const std::string e = check_chars(i, end, true); !e.empty()) {
                return fail(e + " in attribute " + attribute);
            }
            i = end + 1;
        }
        if (!self_closing) { open.push_back(name); }
    }
    if (!open.empty()) { return "unclosed <" + open.back() + ">"; }
    if (roots != 1) { return "no root element"; }
    return {};
}

/// The box a <text> element of an SVG document covers, from its attributes and those it
/// inherits, measured with the study's font metrics.
struct text_box {
    double left{0};   ///< Smallest x.
    double top{0};    ///< Smallest y.
    double right{0};  ///< Largest x.
    double bottom{0}; ///< Largest y.
    std::string text; ///< The text, entities decoded.
};

namespace detail {

/// The value of attribute `name` in the start tag `tag`, or `fallback`.
inline std::string attribute(std::string_view tag, std::string_view name,
                             std::string fallback = {}) {
    for (std::size_t at = tag.find(name); at != std::string_view::npos;
         at = tag.find(name, at + 1)) {
        const bool starts = at > 0 && std::isspace(static_cast<unsigned char>(tag[at - 1])) != 0;
        const std::size_t eq = at + name.size();
        if (!starts || eq + 1 >= tag.size() || tag[eq] != '=' ||
            (tag[eq + 1] != '"' && tag[eq + 1] != '\'')) {
            continue;
        }
        const std::size_t end = tag.find(tag[eq + 1], eq + 2);
        if (end == std::string_view::npos) { return fallback; }
        return std::string{tag.substr(eq + 2, end - eq - 2)};
    }
    return fallback;
}

/// `text` with the five XML entities and numeric references decoded (ASCII ones only; others
/// become '?', one glyph).
inline std::string unescape(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '&') {
            out += text[i];
            continue;
        }
        const std::size_t semi = text.find(';', i);
        const std::string_view body = text.substr(i + 1, semi - i - 1);
        if (body == "amp") {
            out += '&';
        } else if (body == "lt") {
            out += '<';
        } else if (body == "gt") {
            out += '>';
        } else if (body == "quot") {
            out += '"';
        } else if (body == "apos") {
            out += '\'';
        } else if (!body.empty() && body[0] == '#') {
            const long v = body.size() > 1 && body[1] == 'x'
                               ? std::stol(std::string{body.substr(2)}, nullptr, 16)
                               : std::stol(std::string{body.substr(1)});
            out += v > 0 && v < 0x80 ? static_cast<char>(v) : '?';
        }
        i = semi;
    }
    return out;
}

} // namespace detail

/// Every <text> of `doc` (as render writes them: no <tspan>, coordinates in x and y or in a
/// transform "translate(tx ty) rotate(-90)") as the box it covers: its advance width by
/// `width(text, size, bold)` along the baseline, 0.76 em above it and 0.24 em below; font-size,
/// font-weight and text-anchor inherited from enclosing elements.
template<typename Width>
std::vector<text_box> text_boxes(std::string_view doc, Width width) {
    struct style {
        double size{12};
        bool bold{false};
        std::string anchor{"start"};
    };
    std::vector<style> stack{style{}};
    std::vector<text_box> boxes;
    for (std::size_t i = doc.find('<'); i != std::string_view::npos; i = doc.find('<', i + 1)) {
        if (doc.substr(i, 2) == "<?" || doc.substr(i, 2) == "<!") { continue; }
        const std::size_t close = doc.find('>', i);
        const std::string_view tag = doc.substr(i, close - i + 1);
        if (tag.substr(0, 2) == "</") {
            if (stack.size() > 1) { stack.pop_back(); }
            continue;
        }
        const bool self_closing = tag.size() >= 2 && tag[tag.size() - 2] == '/';
        style st = stack.back();
        st.size = std::stod(detail::attribute(tag, "font-size", std::to_string(st.size)));
        st.bold = detail::attribute(tag, "font-weight", st.bold ? "bold" : "normal") == "bold";
        st.anchor = detail::attribute(tag, "text-anchor", st.anchor);
        if (tag.substr(0, 6) == "<text ") {
            const std::size_t end = doc.find("</text>", close);
            text_box b;
            b.text = detail::unescape(doc.substr(close + 1, end - close - 1));
            const double w = width(b.text, st.size, st.bold);
            const double u0 = st.anchor == "middle" ? -w / 2 : (st.anchor == "end" ? -w : 0);
            const double v0 = -0.76 * st.size, v1 = 0.24 * st.size;
            const double x = std::stod(detail::attribute(tag, "x", "0")),
                         y = std::stod(detail::attribute(tag, "y", "0"));
            const std::string transform = detail::attribute(tag, "transform");
            if (transform.empty()) {
                b.left = x + u0;
                b.right = x + u0 + w;
                b.top = y + v0;
                b.bottom = y + v1;
            } else {
                // translate(tx ty) rotate(-90): the local point (x + u, y + v) goes to (tx + y + v,
                // ty - x - u).
                double tx = 0, ty = 0;
                char rest[32] = {};
                if (std::sscanf(transform.c_str(), "translate(%lf %lf) rotate(%31[^)])", &tx, &ty,
                                rest) != 3 ||
                    std::string{rest} != "-90") {
                    b.text = "unsupported transform " + transform;
                }
                b.left = tx + y + v0;
                b.right = tx + y + v1;
                b.top = ty - x - (u0 + w);
                b.bottom = ty - x - u0;
            }
            boxes.push_back(b);
            i = end;
            continue;
        }
        if (!self_closing) { stack.push_back(st); }
    }
    return boxes;
}

/// Empty when every text box of `doc` lies inside its canvas (the root's width and height) and
/// no two overlap by more than `tolerance` pixels each way; else the first problem found.
template<typename Width>
std::string layout_error(std::string_view doc, Width width, double tolerance = 0.01) {
    const std::size_t root = doc.find("<svg");
    if (root == std::string_view::npos) { return "no <svg> element"; }
    const std::string_view tag = doc.substr(root, doc.find('>', root) - root + 1);
    const double canvas_w = std::stod(detail::attribute(tag, "width", "0"));
    const double canvas_h = std::stod(detail::attribute(tag, "height", "0"));
    const auto boxes = text_boxes(doc, width);
    const auto describe = [](const text_box &b) {
        return "'" + b.text + "' [" + std::to_string(b.left) + ", " + std::to_string(b.right) +
               "] x [" + std::to_string(b.top) + ", " + std::to_string(b.bottom) + "]";
    };
    for (const text_box &b : boxes) {
        if (b.text.rfind("unsupported transform", 0) == 0) { return b.text; }
        if (b.left < -tolerance || b.top < -tolerance || b.right > canvas_w + tolerance ||
            b.bottom > canvas_h + tolerance) {
            return describe(b) + " leaves the " + std::to_string(canvas_w) + " x " +
                   std::to_string(canvas_h) + " canvas";
        }
    }
    for (std::size_t a = 0; a < boxes.size(); ++a) {
        for (std::size_t b = a + 1; b < boxes.size(); ++b) {
            const text_box &p = boxes[a], &q = boxes[b];
            if (p.text.empty() || q.text.empty()) { continue; }
            if (std::min(p.right, q.right) - std::max(p.left, q.left) > tolerance &&
                std::min(p.bottom, q.bottom) - std::max(p.top, q.top) > tolerance) {
                return describe(p) + " overlaps " + describe(q);
            }
        }
    }
    return {};
}

/// Number of non-overlapping occurrences of `needle` in `haystack`.
inline std::size_t count(std::string_view haystack, std::string_view needle) {
    std::size_t n = 0;
    for (std::size_t at = haystack.find(needle); at != std::string_view::npos;
         at = haystack.find(needle, at + needle.size())) {
        ++n;
    }
    return n;
}

} // namespace pathfinder::test

#endif
