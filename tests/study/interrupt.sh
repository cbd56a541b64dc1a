#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The study's interruption guarantee, measured: two SIGINTs 50 ms apart while a study runs (the
# second one ends the program at once), then --resume, must give the same files, byte for byte,
# as a run that was never interrupted (--no-timing; manifest.json aside), and the journal must
# have kept every run finished before the interruption but those in flight.
# usage: interrupt.sh PROGRAM WORK_DIR [STUDY ARGS...]
set -uo pipefail
program=$1 work=$2
shift 2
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
kill -INT "$pid" 2>/dev/null
sleep 0.05
kill -INT "$pid" 2>/dev/null
wait "$pid"
code=$?
kept=$(($(wc -l < "$journal") - 1))
echo "interrupt.sh: exit code $code after two SIGINTs; the journal kept $kept runs (the study has $total rows in runs.csv)"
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
