#!/bin/bash
# The ninth session's lab commands (2026-12-22, 2 workers of one thread each), run in the
# seventh session's folder with its lab.py and rescore.py: first eight more seeds of the expert
# and random references, to measure how large v2's edge is (effect.py), then two lab variants
# (labt9.py). builtin:test is read by none. The rows they added are this folder's results.jsonl
# and rescore_lab_foreign2.jsonl.
set -e
cd "$(dirname "$0")/../session7"
python lab.py --spec expert --tag expert7_10k --evals 10000 --seeds 9-16 --workers 2
python lab.py --spec random --tag random7_10k --evals 10000 --seeds 9-16 --workers 2
python rescore.py lab_foreign2.txt
python ../session9/effect.py 1-16
# Then two ways of letting the screen combine v2 with the expert curriculum (labt9.py; copy it
# to ../session7 first). Adoption rule as in the seventh and eighth sessions: a lower median
# than v2 on both sets, for s* and for the archive-best, on seeds 1-8.
cp ../session9/labt9.py .
python lab.py --spec 'py:labt9:reorder:{}' --tag reorder_10k --evals 10000 --seeds 1-8 --workers 2
python lab.py --spec 'py:labt9:inpool:{}' --tag inpool_10k --evals 10000 --seeds 1-8 --workers 2
python rescore.py lab_foreign2.txt
python ../session9/table.py 1-8
