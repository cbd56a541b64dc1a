#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Renders every SVG in DIR (the figures of a pathfinder_study --quick run) to PNG with
# rsvg-convert and checks on the rendered images that nothing is cut off (#23, item 10). Each
# figure is rendered twice on a canvas grown by PAD pixels each side:
#   A. as written;
#   B. with every clip-path attribute removed (so whatever a plot's clip would cut shows), and
#      everything but the white background clipped to the canvas shrunk by MARGIN pixels.
# A and B must be the same image: nothing is drawn outside the canvas or within MARGIN pixels of
# its edge, and no clip path cuts a mark (say a marker on a plot's frame). The renderer's PNG
# encoder is deterministic, so equal files mean equal pixels; where they differ, the PNGs are
# decoded and the differing pixels reported. Each PNG's size is checked against its SVG's too.
# Exits 77 (ctest SKIP_RETURN_CODE) when rsvg-convert (Debian: librsvg2-bin) or python3 is absent.
# Usage: render_figures.sh DIR WORK
#        render_figures.sh --self-test WORK   (the check on three hand-made figures: one whole,
#                                              one with text off the canvas, one with a marker
#                                              half outside its plot's clip)
set -euo pipefail
dir=$1
work=$2
margin=2
pad=10
if ! command -v rsvg-convert > /dev/null; then
  echo "SKIPPED: rsvg-convert is not installed (Debian: librsvg2-bin)"
  exit 77
fi
if ! command -v python3 > /dev/null; then
  echo "SKIPPED: python3 is not installed (it rewrites the SVGs and reads the PNGs)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
checker=$work/check.py
cat > "$checker" <<'PYTHON'
import re
import sys
import zlib
from pathlib import Path

figures, work = Path(sys.argv[1]), Path(sys.argv[2])
margin, pad, mode = int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
ROOT = re.compile(r'<svg ([^>]*)width="(\d+)" height="(\d+)" viewBox="0 0 \d+ \d+"')
BACKGROUND = re.compile(r'(<rect x="0" y="0" width="\d+" height="\d+" fill="#ffffff"/>\n)')


def grown(text, w, h):
    """`text` on a canvas grown by `pad` each side, the content where it was."""
    return ROOT.sub(lambda m: f'<svg {m[1]}width="{w + 2 * pad}" height="{h + 2 * pad}" '
                    f'viewBox="{-pad} {-pad} {w + 2 * pad} {h + 2 * pad}"', text, count=1)


def unclipped_inside(text, w, h):
    """B: no clip paths; everything after the background clipped to the shrunk canvas."""
    text = re.sub(r' clip-path="url\(#[^"]*\)"', "", text)
    inset = (f'<defs><clipPath id="render-check-inset"><rect x="{margin}" y="{margin}" '
             f'width="{w - 2 * margin}" height="{h - 2 * margin}"/></clipPath></defs>\n'
             f'<g clip-path="url(#render-check-inset)">\n')
    text = BACKGROUND.sub(lambda m: m[1] + inset, text, count=1)
    return text.replace("</svg>", "</g>\n</svg>")


def read_png(path):
    """(width, height, bytes a pixel, rows): rows of 8-bit RGB or RGBA pixels."""
    data = path.read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    at, idat, header = 8, b"", None
    while at < len(data):
        length = int.from_bytes(data[at:at + 4], "big")
        kind = data[at + 4:at + 8]
        body = data[at + 8:at + 8 + length]
        at += 12 + length
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    width, height = int.from_bytes(header[0:4], "big"), int.from_bytes(header[4:8], "big")
    if header[8] != 8 or header[9] not in (2, 6) or header[12] != 0:
        raise ValueError(f"{path}: expected 8-bit RGB(A), not interlaced")
    bpp = 4 if header[9] == 6 else 3
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind = raw[start]
        row = bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = row[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                row[i] = (row[i] + a) & 0xFF
            elif kind == 2:
                row[i] = (row[i] + b) & 0xFF
            elif kind == 3:
                row[i] = (row[i] + ((a + b) >> 1)) & 0xFF
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else (b if pb <= pc else c))) & 0xFF
        rows.append(row)
        previous = row
    return width, height, bpp, rows


def size_of(svg):
    size = ROOT.search(svg.read_text(encoding="utf-8"))
    if size is None:
        return None
    return int(size[2]), int(size[3])


if mode == "prepare":
    # WORK/NAME.a.svg and WORK/NAME.b.svg for every figure.
    for svg in sorted(figures.glob("*.svg")):
        text = svg.read_text(encoding="utf-8")
        size = size_of(svg)
        if size is None or BACKGROUND.search(text) is None:
            print(f"FAILED: {svg.name}: no root <svg> with width, height and viewBox 0 0 W H, "
                  "or no white background")
            sys.exit(1)
        w, h = size
        (work / f"{svg.stem}.a.svg").write_text(grown(text, w, h), encoding="utf-8")
        (work / f"{svg.stem}.b.svg").write_text(grown(unclipped_inside(text, w, h), w, h),
                                                encoding="utf-8")
    sys.exit(0)

failures, checked = [], 0
for svg in sorted(figures.glob("*.svg")):
    name = svg.stem
    w, h = size_of(svg)
    a, b = work / f"{name}.a.png", work / f"{name}.b.png"
    checked += 1
    header = a.read_bytes()[16:24]
    got = (int.from_bytes(header[0:4], "big"), int.from_bytes(header[4:8], "big"))
    if got != (w + 2 * pad, h + 2 * pad):
        failures.append(f"{name}: the PNG is {got[0]} x {got[1]}, not the SVG's {w} x {h} "
                        f"grown by {pad} each side")
        continue
    if a.read_bytes() == b.read_bytes():
        continue
    width, height, bpp, rows_a = read_png(a)
    rows_b = read_png(b)[3]
    differ = [(x - pad, y - pad) for y, (ra, rb) in enumerate(zip(rows_a, rows_b)) if ra != rb
              for x in range(width) if ra[x * bpp:(x + 1) * bpp] != rb[x * bpp:(x + 1) * bpp]]
    if not differ:
        continue
    xs, ys = [p[0] for p in differ], [p[1] for p in differ]
    edge = min(xs) < margin or min(ys) < margin or max(xs) >= w - margin or max(ys) >= h - margin
    where = "outside the canvas or within its margin" if edge else "cut by a clip path"
    failures.append(f"{name} ({w} x {h}): {len(differ)} pixels {where}, in x {min(xs)}..{max(xs)}"
                    f", y {min(ys)}..{max(ys)}")
for f in failures:
    print("FAILED:", f)
print(f"{checked} figures rendered with rsvg-convert; {len(failures)} with content cut off")
sys.exit(1 if failures or checked == 0 else 0)
PYTHON

if [ "$dir" = --self-test ]; then
  mkdir -p "$work/figures"
  head='<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="120" height="80" viewBox="0 0 120 80" font-size="12">
<rect x="0" y="0" width="120" height="80" fill="#ffffff"/>'
  frame='<defs><clipPath id="c"><rect x="20" y="20" width="60" height="40"/></clipPath></defs>
<rect x="20" y="20" width="60" height="40" fill="none" stroke="#000000"/>'
  printf '%s\n%s\n<circle cx="50" cy="40" r="4" clip-path="url(#c)"/>\n<text x="10" y="75">whole</text>\n</svg>\n' \
    "$head" "$frame" > "$work/figures/whole.svg"
  printf '%s\n%s\n<text x="90" y="40">off the edge</text>\n</svg>\n' "$head" "$frame" > "$work/figures/edge.svg"
  printf '%s\n%s\n<g clip-path="url(#c)"><circle cx="80" cy="40" r="4"/></g>\n</svg>\n' "$head" "$frame" \
    > "$work/figures/clipped.svg"
  set +e
  out=$(RENDER_CHECK_ANY_FIGURES=1 bash "$0" "$work/figures" "$work/run")
  code=$?
  set -e
  echo "$out"
  if [ $code -eq 77 ]; then exit 77; fi
  if [ $code -ne 1 ] ||
    ! grep -q '^FAILED: edge (120 x 80): .* outside the canvas or within its margin' <<< "$out" ||
    ! grep -q '^FAILED: clipped (120 x 80): .* cut by a clip path, in x 80\.\.8[0-9]' <<< "$out" ||
    grep -q '^FAILED: whole' <<< "$out" ||
    ! grep -q '^3 figures rendered with rsvg-convert; 2 with content cut off' <<< "$out"; then
    echo "FAILED: the check did not find exactly the two defects (exit $code)"
    exit 1
  fi
  echo "self-test passed: the text off the canvas and the clipped marker found, the whole figure passed"
  exit 0
fi

shopt -s nullglob
svgs=("$dir"/*.svg)
if [ ${#svgs[@]} -eq 0 ]; then
  echo "FAILED: no SVG files in $dir"
  exit 1
fi
# Every kind of figure the study writes is among them, the paper's Fig. 2 and Fig. 3
# counterparts first (a kind that disappears would otherwise pass unchecked); the self-test's
# hand-made figures are not a study's (RENDER_CHECK_ANY_FIGURES=1).
for kind in paper_fig2_learning_curves paper_fig3_steps curve_return_ curve_steps_ \
  success_vs_episodes steps_box_ q_heatmap_ paths_ convergence_ sample_complexity_ \
  robustness_success robustness_steps adaptation; do
  [ "${RENDER_CHECK_ANY_FIGURES:-0}" = 1 ] && break
  found=("$dir/$kind"*.svg)
  if [ ${#found[@]} -eq 0 ]; then
    echo "FAILED: no figure $kind*.svg in $dir"
    exit 1
  fi
done
python3 "$checker" "$dir" "$work" "$margin" "$pad" prepare
for svg in "${svgs[@]}"; do
  name=$(basename "$svg" .svg)
  rsvg-convert "$work/$name.a.svg" -o "$work/$name.a.png"
  rsvg-convert "$work/$name.b.svg" -o "$work/$name.b.png"
done
python3 "$checker" "$dir" "$work" "$margin" "$pad" check
