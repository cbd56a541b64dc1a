// SPDX-License-Identifier: MIT
#include "report_tex.hpp"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include <fmt/format.h>

namespace pathfinder::study {

namespace {

/// The LaTeX of one ASCII character of running text, `code` inside \texttt.
void escape_char(std::string &out, char c, bool code) {
    switch (c) {
    case '\\':
        out += "\\textbackslash{}";
        break;
    case '{':
        out += "\\{";
        break;
    case '}':
        out += "\\}";
        break;
    case '$':
        out += "\\$";
        break;
    case '&':
        out += "\\&";
        break;
    case '#':
        out += "\\#";
        break;
    case '%':
        out += "\\%";
        break;
    case '_':
        out += "\\_\\allowbreak{}";
        break; // long map and column names may break here
    case '^':
        out += "\\^{}";
        break;
    case '~':
        out += "\\textasciitilde{}";
        break;
    case '<':
        out += "\\textless{}";
        break;
    case '>':
        out += "\\textgreater{}";
        break;
    case '|':
        out += "\\textbar{}";
        break;
    case '/':
        out += code ? "/\\allowbreak{}" : "/";
        break;
    case '-':
        out += code ? "-{}" : "-";
        break; // no -- ligature inside code
    default:
        out += c;
    }
}

/// The LaTeX of the UTF-8 sequence starting at s[i] (a non-ASCII byte); advances i past it.
std::string non_ascii(std::string_view s, std::size_t &i) {
    struct known {
        const char *utf8;
        const char *latex;
    };
    static constexpr known table[] = {
        {"\xE2\x80\x94", "---"},       {"\xE2\x80\x93", "--"},    {"\xE2\x89\xA4", "$\\leq$"},
        {"\xE2\x89\xA5", "$\\geq$"},   {"\xC2\xB1", "$\\pm$"},    {"\xC3\x97", "$\\times$"},
        {"\xC2\xB5", "$\\mu$"},        {"\xCE\xBC", "$\\mu$"},    {"\xE2\x88\x92", "$-$"},
        {"\xE2\x80\xA6", "\\ldots{}"}, {"\xE2\x80\x99", "'"},     {"\xE2\x80\x98", "`"},
        {"\xE2\x80\x9C", "``"},        {"\xE2\x80\x9D", "''"},    {"\xC2\xB0", "$^\\circ$"},
        {"\xCE\xB1", "$\\alpha$"},     {"\xCE\xB3", "$\\gamma$"}, {"\xCE\xB5", "$\\epsilon$"},
        {"\xE2\x86\x92", "$\\to$"},    {"\xC2\xA0", "~"},
    };
    for (const known &k : table) {
        const std::string_view u{k.utf8};
        if (s.substr(i, u.size()) == u) {
            i += u.size();
            return k.latex;
        }
    }
    // Unknown: one "?" for the whole sequence (a lead byte and its continuation bytes).
    ++i;
    while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) {
        ++i;
    }
    return "?";
}

/// Text without Markdown's markers (for measuring): code spans, bold and links as their text.
std::string plain_text(std::string_view md) {
    std::string out;
    for (std::size_t i = 0; i < md.size(); ++i) {
        const char c = md[i];
        if (c == '`' || (c == '*' && i + 1 < md.size() && md[i + 1] == '*')) {
            if (c == '*') { ++i; }
            continue;
        }
        if (c == ']' && i + 1 < md.size() && md[i + 1] == '(') {
            const auto close = md.find(')', i);
            if (close != std::string_view::npos) {
                i = close;
                continue;
            }
        }
        if (c != '[') { out += c; }
    }
    return out;
}

} // namespace

std::string latex_inline(std::string_view md) {
    std::string out;
    bool bold = false;
    for (std::size_t i = 0; i < md.size();) {
        const char c = md[i];
        if (c == '`') {
            const auto close = md.find('`', i + 1);
            if (close != std::string_view::npos) {
                out += "\\texttt{";
                for (std::size_t k = i + 1; k < close;) {
                    if (static_cast<unsigned char>(md[k]) >= 0x80) {
                        out += non_ascii(md, k);
                    } else {
                        escape_char(out, md[k++], true);
                    }
                }
                out += "}";
                i = close + 1;
                continue;
            }
        }
        if (c == '*' && i + 1 < md.size() && md[i + 1] == '*') {
            out += bold ? "}" : "\\textbf{";
            bold = !bold;
            i += 2;
            continue;
        }
        if (c == '[') {
            // [text](target): the text (a file name shown as itself is code).
            const auto mid = md.find("](", i);
            const auto close = mid == std::string_view::npos ? mid : md.find(')', mid);
            if (close != std::string_view::npos &&
                md.substr(i + 1, mid - i - 1).find('[') == std::string_view::npos) {
                const std::string_view text = md.substr(i + 1, mid - i - 1);
                const std::string_view target = md.substr(mid + 2, close - mid - 2);
                out += text == target ? "\\texttt{" + latex_inline(text) + "}" : latex_inline(text);
                i = close + 1;
                continue;
            }
        }
        if (c == '"') {
            const bool opening = out.empty() || out.back() == ' ' || out.back() == '(' ||
                                 out.back() == '{' || out.back() == '[';
            out += opening ? "``" : "''";
            ++i;
            continue;
        }
        if (static_cast<unsigned char>(c) >= 0x80) {
            out += non_ascii(md, i);
            continue;
        }
        escape_char(out, c, false);
        ++i;
    }
    if (bold) { out += "}"; }
    return out;
}

namespace {

/// One block of report.md.
struct block {
    enum class kind { heading, paragraph, list, table } what{kind::paragraph};
    int level{0};                               ///< Heading level (1: the title).
    std::string text{};                         ///< Heading or paragraph text.
    std::vector<std::string> items{};           ///< List items.
    std::vector<std::vector<std::string>> rows; ///< Table rows (the first is the header).
    std::vector<bool> right{};                  ///< Table: the column is right-aligned.
};

/// The cells of a Markdown table row "| a | b |".
std::vector<std::string> cells_of(std::string_view line) {
    std::vector<std::string> cells;
    if (!line.empty() && line.front() == '|') { line.remove_prefix(1); }
    if (!line.empty() && line.back() == '|') { line.remove_suffix(1); }
    std::size_t from = 0;
    while (from <= line.size()) {
        const auto bar = line.find('|', from);
        std::string_view cell =
            line.substr(from, bar == std::string_view::npos ? line.size() - from : bar - from);
        while (!cell.empty() && cell.front() == ' ') {
            cell.remove_prefix(1);
        }
        while (!cell.empty() && cell.back() == ' ') {
            cell.remove_suffix(1);
        }
        cells.emplace_back(cell);
        if (bar == std::string_view::npos) { break; }
        from = bar + 1;
    }
    return cells;
}

/// report.md as blocks: headings, paragraphs (lines joined), lists, tables.
std::vector<block> parse_blocks(std::string_view md) {
    std::vector<std::string_view> lines;
    for (std::size_t from = 0; from < md.size();) {
        const auto end = md.find('\n', from);
        lines.push_back(
            md.substr(from, end == std::string_view::npos ? md.size() - from : end - from));
        from = end == std::string_view::npos ? md.size() : end + 1;
    }
    std::vector<block> blocks;
    for (std::size_t i = 0; i < lines.size();) {
        const std::string_view line = lines[i];
        if (line.empty()) {
            ++i;
            continue;
        }
        block b;
        if (line.front() == '#') {
            b.what = block::kind::heading;
            while (static_cast<std::size_t>(b.level) < line.size() && line[b.level] == '#') {
                ++b.level;
            }
            std::string_view text = line.substr(static_cast<std::size_t>(b.level));
            while (!text.empty() && text.front() == ' ') {
                text.remove_prefix(1);
            }
            b.text = std::string{text};
            ++i;
        } else if (line.front() == '|') {
            b.what = block::kind::table;
            for (; i < lines.size() && !lines[i].empty() && lines[i].front() == '|'; ++i) {
                std::vector<std::string> cells = cells_of(lines[i]);
                const bool rule = std::all_of(cells.begin(), cells.end(), [](const std::string &c) {
                    return !c.empty() && c.find_first_not_of("-:") == std::string::npos;
                });
                if (rule && b.rows.size() == 1) {
                    for (const std::string &c : cells) {
                        b.right.push_back(c.back() == ':' && c.front() != ':');
                    }
                    continue;
                }
                b.rows.push_back(std::move(cells));
            }
        } else if (line.rfind("- ", 0) == 0) {
            b.what = block::kind::list;
            for (; i < lines.size() && !lines[i].empty(); ++i) {
                if (lines[i].rfind("- ", 0) == 0) {
                    b.items.emplace_back(lines[i].substr(2));
                } else if (!b.items.empty()) { // a continuation line
                    b.items.back() +=
                        " " + std::string{lines[i].substr(lines[i].find_first_not_of(' ') ==
                                                                  std::string_view::npos
                                                              ? lines[i].size()
                                                              : lines[i].find_first_not_of(' '))};
                } else {
                    break;
                }
            }
        } else {
            for (; i < lines.size() && !lines[i].empty() && lines[i].front() != '#' &&
                   lines[i].front() != '|' && lines[i].rfind("- ", 0) != 0;
                 ++i) {
                b.text += (b.text.empty() ? "" : " ") + std::string{lines[i]};
            }
        }
        blocks.push_back(std::move(b));
    }
    return blocks;
}

/// Width of `text` in points at `size` points, a little wider than Computer Modern sets it
/// (the advance widths in em of its Roman, rounded up; code spans in the 0.525 em typewriter).
double text_points(std::string_view text, double size) {
    double em = 0;
    for (const char c : text) {
        if (c == ' ' || c == '.' || c == ',' || c == ':' || c == ';' || c == '\'' || c == '!' ||
            c == 'i' || c == 'l' || c == 'j' || c == '|') {
            em += 0.3;
        } else if (c == 'f' || c == 't' || c == 'r' || c == '(' || c == ')' || c == '[' ||
                   c == ']' || c == '-') {
            em += 0.4;
        } else if (c == 'm' || c == 'w' || c == 'M' || c == 'W' || c == '%') {
            em += 0.85;
        } else if (c >= 'A' && c <= 'Z') {
            em += 0.75;
        } else if (static_cast<unsigned char>(c) >= 0x80) {
            em += 0.35; // a byte of a UTF-8 sequence: about one character in all
        } else {
            em += 0.53;
        }
    }
    return em * size * 1.12;
}

/// The widest piece of `text` that LaTeX cannot break: between spaces, and after "_", "-", "/".
double longest_piece(std::string_view text, double size) {
    double widest = 0;
    std::size_t from = 0;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        const bool end = i == text.size() || text[i] == ' ';
        const bool after = i < text.size() && (text[i] == '_' || text[i] == '-' || text[i] == '/');
        if (end || after) {
            const std::size_t to = after ? i + 1 : i;
            widest = std::max(widest, text_points(text.substr(from, to - from), size));
            from = i + 1;
        }
    }
    return widest;
}

/// The text width of report.tex (A4, 2 cm margins: 483.7 pt), less a little.
constexpr double text_width_pt = 481.0;
/// \tabcolsep of report.tex's tables.
constexpr double column_gap_pt = 3.0;

/// A table as a booktabs longtable whose p columns fit the text width: each column gets its
/// natural width when all fit, else the widths are capped at a common level (never below the
/// column's longest unbreakable piece), in the largest of \small, \footnotesize, \scriptsize
/// and \tiny that fits.
std::string table_tex(const block &b) {
    std::size_t columns = 0;
    for (const auto &row : b.rows) {
        columns = std::max(columns, row.size());
    }
    if (columns == 0) { return {}; }
    struct font {
        const char *command;
        double size;
    };
    constexpr font fonts[] = {
        {"\\small", 9.0}, {"\\footnotesize", 8.0}, {"\\scriptsize", 7.0}, {"\\tiny", 5.0}};
    // Each column is written 0.5 pt wider than measured (below).
    const double room = text_width_pt - (2.0 * column_gap_pt + 0.5) * static_cast<double>(columns);
    std::vector<double> widths(columns);
    std::size_t pick = columns <= 6 ? 0 : columns <= 9 ? 1 : 2;
    for (;; ++pick) {
        const double size = fonts[pick].size;
        std::vector<double> natural(columns, 0.0), least(columns, 0.0);
        for (std::size_t r = 0; r < b.rows.size(); ++r) {
            for (std::size_t k = 0; k < b.rows[r].size(); ++k) {
                const std::string text = plain_text(b.rows[r][k]);
                const double piece = longest_piece(text, size);
                least[k] = std::max(least[k], piece);
                // A header may wrap; a body cell is best whole.
                natural[k] = std::max(natural[k], r == 0 ? piece : text_points(text, size));
            }
        }
        const double least_sum = std::accumulate(least.begin(), least.end(), 0.0);
        if (least_sum > room && pick + 1 < std::size(fonts)) { continue; }
        if (std::accumulate(natural.begin(), natural.end(), 0.0) <= room) {
            widths = natural;
        } else {
            // The largest cap whose capped widths fit (bisection on the cap).
            double lo = 0, hi = *std::max_element(natural.begin(), natural.end());
            for (int step = 0; step < 60; ++step) {
                const double cap = 0.5 * (lo + hi);
                double sum = 0;
                for (std::size_t k = 0; k < columns; ++k) {
                    sum += std::max(least[k], std::min(natural[k], cap));
                }
                (sum <= room ? lo : hi) = cap;
            }
            for (std::size_t k = 0; k < columns; ++k) {
                widths[k] = std::max(least[k], std::min(natural[k], lo));
            }
        }
        break;
    }
    std::string spec = "@{}";
    for (std::size_t k = 0; k < columns; ++k) {
        const bool right = k < b.right.size() && b.right[k];
        spec += fmt::format(">{{{}\\arraybackslash}}p{{{:.1f}pt}}",
                            right ? "\\raggedleft" : "\\raggedright", widths[k] + 0.5);
    }
    spec += "@{}";
    const auto row_tex = [&](const std::vector<std::string> &row) {
        std::string out;
        for (std::size_t k = 0; k < columns; ++k) {
            out += (k == 0 ? "" : " & ") + (k < row.size() ? latex_inline(row[k]) : std::string{});
        }
        return out + " \\\\\n";
    };
    std::string out = std::string{"{"} + fonts[pick].command + "\n\\begin{longtable}{" + spec +
                      "}\n\\toprule\n" + row_tex(b.rows.front()) + "\\midrule\n\\endhead\n";
    for (std::size_t r = 1; r < b.rows.size(); ++r) {
        out += row_tex(b.rows[r]);
    }
    return out + "\\bottomrule\n\\end{longtable}}\n\n";
}

/// A figure of report.md's figure list.
struct listed_figure {
    std::string file;    ///< figures/NAME.svg
    std::string caption; ///< Its caption (Markdown).
};

/// Where a figure is drawn: the prefix of its section's heading, or "" when it is only counted.
std::string section_of(const std::string &file) {
    struct rule {
        const char *stem_prefix;
        const char *heading_prefix;
    };
    static constexpr rule rules[] = {
        {"figures/paper_fig2", "1."},
        {"figures/success_vs_episodes", "1."},
        {"figures/convergence_", "1."},
        {"figures/sample_complexity_", "1."},
        {"figures/paper_fig3", "2."},
        {"figures/steps_box_", "2."},
        {"figures/q_heatmap_study_", "Coverage"},
        {"figures/paths_study_", "Coverage"},
        {"figures/robustness_", "3."},
        {"figures/adaptation", "4."},
    };
    for (const rule &r : rules) {
        if (file.rfind(r.stem_prefix, 0) == 0) { return r.heading_prefix; }
    }
    return {};
}

/// The figures of report.md's "Figures" list: "- [figures/X.svg](...) ([data](...)): caption".
std::vector<listed_figure> figures_of(const std::vector<block> &blocks) {
    std::vector<listed_figure> out;
    bool in_figures = false;
    for (const block &b : blocks) {
        if (b.what == block::kind::heading) { in_figures = b.level == 2 && b.text == "Figures"; }
        if (!in_figures || b.what != block::kind::list) { continue; }
        for (const std::string &item : b.items) {
            const auto close = item.find("](");
            if (item.rfind("[figures/", 0) != 0 || close == std::string::npos) { continue; }
            listed_figure f;
            f.file = item.substr(1, close - 1);
            const auto colon = item.find("): ", close);
            f.caption = colon == std::string::npos ? std::string{} : item.substr(colon + 3);
            if (f.file.size() > 4 && f.file.compare(f.file.size() - 4, 4, ".svg") == 0) {
                out.push_back(std::move(f));
            }
        }
    }
    return out;
}

/// A figure where it stands (not a float: floats and longtables on one page overfill it), kept
/// whole on a page: figures/NAME.pdf, or a framed note when it has not been converted yet.
std::string figure_tex(const listed_figure &f) {
    const std::string pdf = f.file.substr(0, f.file.size() - 4) + ".pdf";
    return "\\par\\medskip\\noindent\\begin{minipage}{\\linewidth}\n\\centering\n\\IfFileExists{" +
           pdf + "}{\\includegraphics[width=\\linewidth,height=0.62\\textheight,keepaspectratio]{" +
           pdf + "}\\typeout{pathfinder-figure-included: " + pdf +
           "}}{\\fbox{\\parbox{0.9\\linewidth}{\\centering " + latex_inline("`" + pdf + "`") +
           " is missing: convert the SVGs to PDF first (scripts/report\\_pdf.sh does it).}}"
           "\\typeout{pathfinder-figure-missing: " +
           pdf + "}}\n\\captionof{figure}{" + latex_inline(f.caption) +
           "}\n\\end{minipage}\n\\par\\medskip\n\n";
}

} // namespace

std::string report_tex(std::string_view report_markdown) {
    const std::vector<block> blocks = parse_blocks(report_markdown);
    const std::vector<listed_figure> figures = figures_of(blocks);
    std::vector<bool> drawn(figures.size(), false);
    std::size_t counted = 0;
    for (const listed_figure &f : figures) {
        counted += section_of(f.file).empty() ? 1 : 0;
    }

    std::string o =
        "% Generated by pathfinder_study: report.md typeset for pdflatex (texlive-latex-base and\n"
        "% texlive-latex-recommended). The figures are the SVGs converted to PDF:\n"
        "%   for f in figures/*.svg; do rsvg-convert -f pdf -o \"${f%.svg}.pdf\" \"$f\"; done\n"
        "%   pdflatex report.tex\n"
        "% (scripts/report_pdf.sh DIR does both).\n"
        "\\documentclass[10pt,a4paper]{article}\n"
        "\\usepackage[margin=2cm]{geometry}\n"
        "\\usepackage{graphicx}\n\\usepackage{booktabs}\n\\usepackage{longtable}\n"
        "\\usepackage{array}\n\\usepackage{caption}\n"
        "\\setlength{\\tabcolsep}{" +
        fmt::format("{:.0f}", column_gap_pt) +
        "pt}\n"
        "\\sloppy\n\\begin{document}\n";

    // Verdicts at a glance: the items of "What agrees and what does not", quoted.
    const block *verdicts = nullptr;
    for (std::size_t i = 0; i + 1 < blocks.size(); ++i) {
        if (blocks[i].what == block::kind::heading &&
            blocks[i].text == "What agrees and what does not" &&
            blocks[i + 1].what == block::kind::list) {
            verdicts = &blocks[i + 1];
        }
    }

    bool titled = false;
    std::string section; // the heading of the section being written
    bool in_figure_list = false;
    const auto close_section = [&] {
        for (std::size_t k = 0; k < figures.size(); ++k) {
            const std::string where = section_of(figures[k].file);
            if (!drawn[k] && !where.empty() && section.rfind(where, 0) == 0) {
                o += figure_tex(figures[k]);
                drawn[k] = true;
            }
        }
    };
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const block &b = blocks[i];
        if (b.what == block::kind::heading && b.level == 2) {
            close_section();
            section = b.text;
            in_figure_list = b.level == 2 && b.text == "Figures";
        }
        if (b.what == block::kind::heading && b.level == 1 && !titled) {
            titled = true;
            o += "\\begin{center}\n{\\LARGE\\bfseries " + latex_inline(b.text) +
                 "\\par}\n\\end{center}\n\n";
            continue;
        }
        if (in_figure_list) {
            // The figure list becomes the figures not drawn in a section, and a count of the
            // per-map figures that stay in figures/ (listed in report.md).
            if (b.what == block::kind::heading) {
                o += "\\section*{" + latex_inline(b.text) + "}\n\n";
                o += fmt::format(
                    "The figures below are drawn in the sections they answer. {} further "
                    "figures (the learning curves of every map and budget, the heat maps and "
                    "paths of the other maps) are in \\texttt{{figures/}}, each with its data "
                    "as a pgfplots table, and listed in \\texttt{{report.md}}.\n\n",
                    counted);
                for (std::size_t k = 0; k < figures.size(); ++k) {
                    if (!drawn[k] && !section_of(figures[k].file).empty()) {
                        o += figure_tex(figures[k]);
                        drawn[k] = true;
                    }
                }
            }
            continue;
        }
        switch (b.what) {
        case block::kind::heading:
            o += std::string{b.level <= 2 ? "\\section*{" : "\\subsection*{"} +
                 latex_inline(b.text) + "}\n\n";
            break;
        case block::kind::paragraph:
            o += latex_inline(b.text) + "\n\n";
            break;
        case block::kind::list:
            o += "\\begin{itemize}\n";
            for (const std::string &item : b.items) {
                o += "\\item " + latex_inline(item) + "\n";
            }
            o += "\\end{itemize}\n\n";
            break;
        case block::kind::table:
            o += table_tex(b);
            break;
        }
        // The verdicts at a glance follow the report's opening paragraph.
        if (verdicts != nullptr && b.what == block::kind::paragraph && section.empty() && titled) {
            o += "\\section*{Verdicts at a glance}\n\nQuoted from ``What agrees and what does "
                 "not'' below, where each is argued.\n\n\\begin{itemize}\n";
            for (const std::string &item : verdicts->items) {
                o += "\\item " + latex_inline(item) + "\n";
            }
            o += "\\end{itemize}\n\n";
            verdicts = nullptr;
        }
    }
    close_section();
    // Figures whose section the report does not have.
    std::string left;
    for (std::size_t k = 0; k < figures.size(); ++k) {
        if (!drawn[k] && !section_of(figures[k].file).empty()) { left += figure_tex(figures[k]); }
    }
    if (!left.empty()) { o += "\\section*{More figures}\n\n" + left; }
    o += "\\end{document}\n";
    return o;
}

} // namespace pathfinder::study
