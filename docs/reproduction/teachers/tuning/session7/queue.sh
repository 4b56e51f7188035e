#!/bin/bash
# Every command of the seventh session's lab, in the order run (2026-12-21, main at 1b5bafc,
# 2 workers of one thread each). lab.py is a copy of session5/lab.py (its lab sets are in ../),
# so that its rows and runs land here; every row goes to results.jsonl.
# builtin:test is read by none of them.
set -e
cd "$(dirname "$0")"
cp ../session5/lab.py lab.py   # HERE.parent is the tuning folder, as it is for session5
python make_foreign2.py lab_foreign2.txt   # the second foreign set, fixed before any run was scored on it
python lab.py --spec procedural --tag v2chk_10k --evals 10000 --seeds 1-2 --workers 2
python lab.py --spec 'procedural:validation_size=48' --tag val48_10k --evals 10000 --seeds 1-8 --workers 2
python lab.py --spec 'procedural:n_fresh=48' --tag fresh48_10k --evals 10000 --seeds 1-8 --workers 2
python lab.py --spec procedural --tag v2chk_10k --evals 10000 --seeds 3-8 --workers 2
python lab.py --spec expert --tag expert7_10k --evals 10000 --seeds 1-8 --workers 2
python lab.py --spec random --tag random7_10k --evals 10000 --seeds 1-8 --workers 2
python lab.py --spec 'py:labt7:distinct:{}' --tag distinct_10k --evals 10000 --seeds 1-8 --workers 2
python lab.py --spec 'py:labt7:mixhalf:{}' --tag mixhalf_10k --evals 10000 --seeds 1-8 --workers 2
python rescore.py lab_foreign2.txt         # s* and the archive of every run on the second foreign set
python table.py                            # the table in ../README.md
python power.py ../../budget-10k/results.csv   # how many repetitions the bar would need
# Afterwards: eight more seeds of v2 and of the variant nearest the rule, then the tables again.
python lab.py --spec procedural --tag v2chk_10k --evals 10000 --seeds 9-16 --workers 2
python lab.py --spec 'procedural:validation_size=48' --tag val48_10k --evals 10000 --seeds 9-16 --workers 2
python rescore.py lab_foreign2.txt
python table.py        # seeds 1-8, unchanged
python table.py 1-16   # the 16-seed table
