#!/bin/bash
# The tenth session's lab commands (2026-12-22, 2 workers of one thread each): the lookahead
# oracle of oracle.py (4 candidates per stage, each trained for a full stage and scored on the
# oracle's own validation bag by RULE), then its chosen bags replayed as real runs
# (labt10.replay) and scored on the lab set and the second foreign set like every other lab row.
# builtin:test is read by none of it.
# Usage: bash queue.sh [WORKDIR] [TAG] [RULE]
#   defaults /tmp/currigen-lab10, oracle4, sum (f(s*; V) + archive-best(V));
#   the second probe was: bash queue.sh /tmp/currigen-lab10a oracle4a archive
# It assembles one work folder, because lab.py, oracle.py and rescore.py each read and write
# beside themselves; the rows and bags it makes are copied back into this folder at the end.
set -e
HERE="$(cd "$(dirname "$0")" && pwd)"
TUNING="$HERE/.."
WORK="${1:-/tmp/currigen-lab10}"
TAG="${2:-oracle4}"
RULE="${3:-sum}"
mkdir -p "$WORK"
cp "$TUNING"/lab.py "$TUNING"/lab_*.txt "$TUNING"/session7/rescore.py \
   "$TUNING"/session7/lab_foreign2.txt "$HERE"/oracle.py "$HERE"/labt10.py "$WORK"/
cd "$WORK"
python oracle.py "$TAG" 4 1-16 2 "$RULE"
python lab.py --spec "py:labt10:replay:{\"tag\": \"$TAG\"}" --tag "${TAG}_10k" --evals 10000 \
    --seeds 1-16 --workers 2
python rescore.py lab_foreign2.txt
mkdir -p "$HERE/oracle"
cp -r "oracle/$TAG" "$HERE/oracle/"
echo "rows: $WORK/results.jsonl and $WORK/rescore_lab_foreign2.jsonl"
