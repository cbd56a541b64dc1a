#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A write that fails mid-study (here the file-size limit, EFBIG, standing in for a full disk):
# the study stops with a message naming the journal file, the system's reason and how to go on;
# the journal keeps the runs finished before; --resume without the limit then gives the same
# files, byte for byte, as a study that never failed.
# usage: full_disk.sh PROGRAM WORK_DIR [STUDY ARGS...]
set -uo pipefail
program=$1 work=$2
shift 2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "full_disk.sh: FAIL: $*" >&2; exit 1; }

"$program" "$@" --out "$work/reference" --threads 2 --no-timing > "$work/reference.log" 2>&1 || fail "reference run failed"
# 48 KiB per file: study.toml and the journal's first runs fit, the rest does not. SIGXFSZ is
# ignored so that the write fails with EFBIG instead of killing the program.
( trap '' XFSZ; ulimit -f 48; exec "$program" "$@" --out "$work/cut" --threads 2 --no-timing ) > "$work/cut.log" 2>&1
code=$?
echo "full_disk.sh: exit code $code: $(tail -n 1 "$work/cut.log")"
[ "$code" -ne 0 ] || fail "the study did not notice the failed write"
grep -q "journal/.*: cannot write the journal (File too large); the runs finished before are kept in .*journal: make room and rerun with --resume" "$work/cut.log" \
  || fail "the message does not name the file, the reason and how to resume"
kept=$(($(wc -l < "$work/cut/journal/runs.csv") - 1))
[ "$kept" -gt 0 ] || fail "the journal kept no run"
echo "full_disk.sh: the journal kept $kept runs"
"$program" "$@" --out "$work/cut" --threads 2 --no-timing --resume > "$work/resume.log" 2>&1 || fail "--resume failed: $(cat "$work/resume.log")"
status=0
for file in $(cd "$work/reference" && find . -type f ! -name manifest.json | sort); do
    cmp -s "$work/reference/$file" "$work/cut/$file" || { echo "full_disk.sh: $file differs after the resume" >&2; status=1; }
done
[ "$status" -eq 0 ] && echo "full_disk.sh: resumed output equals the uninterrupted one"
exit "$status"
