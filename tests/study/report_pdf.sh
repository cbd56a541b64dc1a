#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Compiles the report.tex of a pathfinder_study output with pdflatex (#23): a copy of OUT in
# WORK, report.tex as the study wrote it (or, while the study does not write it yet, made from
# report.md by `test_study "[.report_tex]"`, which also checks that a written one is the same),
# then scripts/report_pdf.sh. Checks on report.log: pdflatex succeeded; no undefined reference
# or citation, no missing character, no overfull box wider than 1 pt, no float lost; every
# figure report.tex draws was included (none missing) and there is at least one; the PDF has
# at least as many pages as it draws figures / 2 and is not empty.
# Exits 77 (ctest SKIP_RETURN_CODE) when pdflatex or rsvg-convert is not installed.
# Usage: report_pdf.sh OUT WORK TEST_STUDY SOURCE_DIR
set -euo pipefail
out=$1
work=$2
test_study=$3
source_dir=$4
for tool in pdflatex rsvg-convert; do
  if ! command -v "$tool" > /dev/null; then
    echo "SKIPPED: $tool is not installed (Debian: texlive-latex-base, texlive-latex-recommended," \
      "librsvg2-bin)"
    exit 77
  fi
done
rm -rf "$work"
mkdir -p "$work"
cp -r "$out"/. "$work"/
PATHFINDER_REPORT_DIR=$work "$test_study" "[.report_tex]" > "$work/test_study.log" 2>&1 || {
  cat "$work/test_study.log"
  echo "FAIL: report.tex could not be made from report.md (or differs from the study's)"
  exit 1
}
"$source_dir/scripts/report_pdf.sh" "$work"
log=$work/report.log
fail=0
problem() {
  echo "FAIL: $*"
  fail=1
}
grep -n "LaTeX Warning: \(Reference\|Citation\).*undefined" "$log" && problem "undefined references"
grep -n "Missing character" "$log" && problem "a character the font does not have"
grep -n "Float(s) lost\|Too many unprocessed floats" "$log" && problem "floats lost"
# Overfull boxes beyond 1 pt: text or a table sticking out into the margin.
awk '/^Overfull \\[hv]box \(/ {
  width = $3; gsub(/[(pt]/, "", width);
  if (width + 0 > 1.0) { print; bad = 1 } }
  END { exit bad ? 1 : 0 }' "$log" || problem "overfull boxes wider than 1 pt (above)"
drawn=$(grep -o 'includegraphics\[[^]]*\]{figures/[^}]*\.pdf}' "$work/report.tex" | wc -l)
included=$(grep -c "^pathfinder-figure-included: " "$log" || true)
missing=$(grep -c "^pathfinder-figure-missing: " "$log" || true)
[ "$drawn" -gt 0 ] || problem "report.tex draws no figure"
[ "$missing" -eq 0 ] || problem "$missing figures missing from the PDF"
[ "$included" -eq "$drawn" ] || problem "$included figures included of the $drawn report.tex draws"
for figure in paper_fig2_learning_curves paper_fig3_steps; do
  grep -q "^pathfinder-figure-included: figures/$figure.pdf" "$log" ||
    problem "the paper's counterpart figures/$figure.pdf is not in the PDF"
done
pages=$(sed -n 's/^Output written on report.pdf (\([0-9]*\) pages\?,.*/\1/p' "$log")
[ -n "$pages" ] || problem "no 'Output written on report.pdf' in the log"
if [ -n "$pages" ] && [ "$pages" -lt $(((drawn + 1) / 2)) ]; then
  problem "$pages pages for $drawn figures"
fi
[ -s "$work/report.pdf" ] || problem "report.pdf is empty"
if [ "$fail" -ne 0 ]; then
  exit 1
fi
echo "report.pdf: $pages pages, $included figures included, no undefined reference, no overfull box"
