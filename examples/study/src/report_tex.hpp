// SPDX-License-Identifier: MIT
#ifndef PATHFINDER_STUDY_REPORT_TEX_HPP
#define PATHFINDER_STUDY_REPORT_TEX_HPP

// report.tex: report.md typeset for pdflatex, so the PDF says word for word what report.md says
// (every verdict is quoted from the one place that computed it, never recomputed), with the
// study's figures drawn in the sections they belong to. The figures are the SVGs converted to
// PDF with rsvg-convert (scripts/report_pdf.sh), one drawing per figure: the one the rendered
// check looks at. Needs only texlive-latex-base and texlive-latex-recommended.

#include <string>
#include <string_view>

namespace pathfinder::study {

/// The LaTeX of one line of report.md's inline Markdown: `code` as \texttt, **bold** as \textbf,
/// [text](target) as its text, "quotes" as TeX quotes, the ten special characters escaped, the
/// few non-ASCII characters the report may hold (dashes, <=, >=, +-, x, mu) as their LaTeX, any
/// other as "?". Lines may break after an underscore or a slash (long file and map names).
[[nodiscard]] std::string latex_inline(std::string_view markdown);

/// report.tex from the text of report.md (report_md): the title; "Verdicts at a glance" quoting
/// the items of "What agrees and what does not"; then every section of report.md in its order,
/// its paragraphs, lists and tables (booktabs longtables whose columns are sized to fit the page);
/// the figures of the report's figure list placed at the end of the section they answer (the
/// paper's Fig. 2 counterpart, success against the budget, convergence and sample complexity in
/// section 1; the Fig. 3 counterpart and the box plots in section 2; the paper-like maps' heat
/// maps and paths in Coverage; robustness in 3; adaptation in 4), each as figures/NAME.pdf with
/// the report's caption. The per-map learning curves, heat maps and paths of other maps are
/// counted, not drawn. A figure whose PDF is missing compiles as a framed note saying how to make
/// it; pdflatex's log names every figure included ("pathfinder-figure-included: FILE").
[[nodiscard]] std::string report_tex(std::string_view report_markdown);

} // namespace pathfinder::study

#endif
