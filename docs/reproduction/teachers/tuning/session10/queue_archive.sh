#!/bin/bash
# The tenth session's second probe (2026-12-22): the lookahead oracle of queue.sh with the
# "archive" rule, which keeps the candidate whose archive-best on the oracle's validation bag
# is lowest (the measure on which v2 does not beat the expert), then its bags replayed and
# scored like queue.sh's. builtin:test is read by none of it.
# Usage: bash queue_archive.sh [WORKDIR] (default /tmp/currigen-lab10a).
set -e
HERE="$(cd "$(dirname "$0")" && pwd)"
TUNING="$HERE/.."
WORK="${1:-/tmp/currigen-lab10a}"
mkdir -p "$WORK"
cp "$TUNING"/lab.py "$TUNING"/lab_*.txt "$TUNING"/session7/rescore.py \
   "$TUNING"/session7/lab_foreign2.txt "$HERE"/oracle.py "$HERE"/labt10.py "$WORK"/
cd "$WORK"
python oracle.py oracle4a 4 1-16 2 archive
python lab.py --spec 'py:labt10:replay:{"tag": "oracle4a"}' --tag oracle4a_10k --evals 10000 \
    --seeds 1-16 --workers 2
python rescore.py lab_foreign2.txt
mkdir -p "$HERE/oracle"
cp -r oracle/oracle4a "$HERE/oracle/"
echo "rows: $WORK/results.jsonl and $WORK/rescore_lab_foreign2.jsonl"
