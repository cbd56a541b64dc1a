// SPDX-License-Identifier: MIT
// A small, independent XML well-formedness checker for the SVG tests: one root element, balanced
// and matching tags, names that are XML names, every attribute quoted and unique in its element,
// no raw '<' in attribute values, '&' only as a known entity, nothing but whitespace and
// comments outside the root. Not a full XML parser (no DTDs, CDATA or processing instructions
// after the declaration): the SVG writer emits none of those.
#ifndef PATHFINDER_TESTS_IO_XML_CHECK_HPP
#define PATHFINDER_TESTS_IO_XML_CHECK_HPP

#include <cctype>
#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace pathfinder::test {

/// Empty when `doc` is well-formed, else what is wrong and where.
inline std::string xml_error(std::string_view doc) {
    std::size_t i = 0;
    const auto fail = [&](const std::string &what) {
        return what + " at offset " + std::to_string(i) + ": '" +
               std::string{doc.substr(i, 40)} + "'";
    };
    const auto name_start = [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_' || c == ':';
    };
    const auto name_char = [&](char c) {
        return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '.';
    };
    const auto read_name = [&]() {
        const std::size_t start = i;
        if (i < doc.size() && name_start(doc[i])) {
            ++i;
            while (i < doc.size() && name_char(doc[i])) { ++i; }
        }
        return std::string{doc.substr(start, i - start)};
    };
    const auto skip_space = [&]() {
        while (i < doc.size() && std::isspace(static_cast<unsigned char>(doc[i])) != 0) { ++i; }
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
                if (!(hex ? std::isxdigit(static_cast<unsigned char>(c)) : std::isdigit(static_cast<unsigned char>(c)))) {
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
            if (!attributes.insert(attribute).second) { return fail("duplicate attribute " + attribute); }
            skip_space();
            if (i >= doc.size() || doc[i] != '=') { return fail("attribute without '='"); }
            ++i;
            skip_space();
            if (i >= doc.size() || (doc[i] != '"' && doc[i] != '\'')) { return fail("unquoted attribute"); }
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
