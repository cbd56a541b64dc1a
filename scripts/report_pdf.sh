#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Makes DIR/report.pdf from a pathfinder_study output DIR: converts the figures report.tex draws
# (figures/NAME.svg -> figures/NAME.pdf, rsvg-convert from Debian's librsvg2-bin), then runs
# pdflatex twice (texlive-latex-base and texlive-latex-recommended; the second pass settles the
# longtables' column widths). Prints the seconds each step took.
# Usage: scripts/report_pdf.sh DIR      (exit 2: DIR has no report.tex; 3: a tool is missing)
set -euo pipefail
dir=${1:?usage: report_pdf.sh DIR}
if [ ! -f "$dir/report.tex" ]; then
  echo "report_pdf: $dir/report.tex: no such file (run pathfinder_study --out $dir first)" >&2
  exit 2
fi
for tool in rsvg-convert pdflatex; do
  if ! command -v "$tool" > /dev/null; then
    echo "report_pdf: $tool is not installed (Debian: librsvg2-bin; texlive-latex-base and" \
      "texlive-latex-recommended)" >&2
    exit 3
  fi
done
cd "$dir"
start=$(date +%s.%N)
converted=0
for pdf in $(grep -o 'includegraphics\[[^]]*\]{figures/[^}]*\.pdf}' report.tex |
  sed 's/.*{\(figures\/[^}]*\.pdf\)}/\1/' | sort -u); do
  svg=${pdf%.pdf}.svg
  if [ ! -f "$svg" ]; then
    echo "report_pdf: $dir/$svg: no such file (report.tex draws it)" >&2
    exit 2
  fi
  rsvg-convert -f pdf -o "$pdf" "$svg"
  converted=$((converted + 1))
done
converted_at=$(date +%s.%N)
for pass in 1 2; do
  if ! pdflatex -interaction=nonstopmode -halt-on-error report.tex > /dev/null; then
    echo "report_pdf: pdflatex failed on $dir/report.tex (pass $pass); the end of report.log:" >&2
    tail -n 30 report.log >&2
    exit 1
  fi
done
done_at=$(date +%s.%N)
awk -v dir="$dir" -v n="$converted" -v a="$start" -v b="$converted_at" -v c="$done_at" 'BEGIN {
  printf "report_pdf: %s/report.pdf: %d figures converted in %.2f s, pdflatex (2 passes) %.2f s\n",
    dir, n, b - a, c - b }'
