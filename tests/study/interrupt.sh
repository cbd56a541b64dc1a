#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The study's interruption guarantee, measured: an interruption while a study runs, then
# --resume, must give the same files, byte for byte, as a run that was never interrupted
# (--no-timing; manifest.json aside), and the journal must have kept the runs finished before.
# MODE sigint2: two SIGINTs 50 ms apart (the second one ends the program at once);
# MODE kill9: SIGKILL (nothing of the program runs: only what the journal already holds is kept,
# and a row cut short by the kill must be dropped on resume).
# usage: interrupt.sh MODE PROGRAM WORK_DIR [STUDY ARGS...]
set -uo pipefail
mode=$1 program=$2 work=$3
shift 3
case "$mode" in sigint2|kill9) ;; *) echo "interrupt.sh: MODE must be sigint2 or kill9, got '$mode'" >&2; exit 2 ;; esac
rm -rf "$work" && mkdir -p "$work"
fail() { echo "interrupt.sh: FAIL: $*" >&2; exit 1; }

"$program" "$@" --out "$work/reference" --threads 2 --no-timing > "$work/reference.log" 2>&1 || fail "reference run failed"
total=$(($(wc -l < "$work/reference/runs.csv") - 1))

"$program" "$@" --out "$work/cut" --threads 2 --no-timing > "$work/cut.log" 2>&1 &
pid=$!
journal="$work/cut/journal/runs.csv"
for _ in $(seq 1 2000); do
    if [ -f "$journal" ] && [ "$(wc -l < "$journal")" -gt 10 ]; then break; fi
    sleep 0.005
done
if [ "$mode" = sigint2 ]; then
    kill -INT "$pid" 2>/dev/null
    sleep 0.05
    kill -INT "$pid" 2>/dev/null
else
    kill -KILL "$pid" 2>/dev/null
fi
wait "$pid"
code=$?
kept=$(($(wc -l < "$journal") - 1))
echo "interrupt.sh: exit code $code after $mode; the journal kept $kept runs (the study has $total rows in runs.csv)"
[ "$code" -ne 0 ] || echo "interrupt.sh: note: the study finished before the signals arrived (a fast machine)"
[ -d "$work/cut/journal" ] || [ "$code" -eq 0 ] || fail "no journal after the interruption"

"$program" "$@" --out "$work/cut" --threads 2 --no-timing --resume > "$work/resume.log" 2>&1 || fail "--resume failed: $(cat "$work/resume.log")"
[ ! -d "$work/cut/journal" ] || fail "the journal is still there after the study finished"
status=0
for file in $(cd "$work/reference" && find . -type f ! -name manifest.json | sort); do
    cmp -s "$work/reference/$file" "$work/cut/$file" || { echo "interrupt.sh: $file differs after the resume" >&2; status=1; }
done
[ "$status" -eq 0 ] && echo "interrupt.sh: interrupted + resumed output equals the uninterrupted one"
exit "$status"
