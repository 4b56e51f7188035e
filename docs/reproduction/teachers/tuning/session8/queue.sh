#!/bin/bash
# Every command of the eighth session's lab, in the order run (2026-12-21, main at 9d66948, 2
# workers of one thread each). It runs in the seventh session's folder (its lab.py, rescore.py and
# second foreign set; the lab sets are in ../), so copy labt8.py there first; the rows it added
# are this folder's results.jsonl and rescore_lab_foreign2.jsonl. builtin:test is read by none.
set -e
cd "$(dirname "$0")/../session7"
cp ../session8/labt8.py .
python lab.py --spec 'py:labt8:prefix:{"prefix": 4}' --tag ep4_10k --evals 10000 --seeds 1-8 --workers 2
python lab.py --spec 'py:labt8:prefix:{"prefix": 2}' --tag ep2_10k --evals 10000 --seeds 1-8 --workers 2
python rescore.py lab_foreign2.txt
# ep4 met the adoption rule on seeds 1-8, by small margins: eight more seeds, as for val48.
python lab.py --spec 'py:labt8:prefix:{"prefix": 4}' --tag ep4_10k --evals 10000 --seeds 9-16 --workers 2
python rescore.py lab_foreign2.txt
# The shipped option reproduces the lab class exactly (seeds 1 and 2, every digit).
python lab.py --spec 'procedural:expert_prefix=4' --tag ep4reg_10k --evals 10000 --seeds 1-2 --workers 2
# Then the other half of the expert curriculum: v2 first, the expert's last four arenas after.
python lab.py --spec 'py:labt8:suffix:{"suffix": 4}' --tag es4_10k --evals 10000 --seeds 1-8 --workers 2
python rescore.py lab_foreign2.txt
python ../session8/table.py 1-8
python ../session8/table.py 1-16
