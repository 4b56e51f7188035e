#!/bin/bash
# The lab runs of issue 7's third session, one at a time on one core (NUMBA_NUM_THREADS=1).
# Run from this folder after copying ../lab.py, ../lab_*.txt here (lab.py writes results.jsonl
# and runs/ next to itself). The v2 baseline of seeds 1-6 is ../results.jsonl's v2nc_10k,
# which base_10k seed 1 reproduced bit for bit.
set -e
export NUMBA_NUM_THREADS=1
lab() { python lab.py --evals 10000 --workers 1 "$@"; }
lab --spec procedural --tag base_10k --seeds 1-1
lab --spec procedural:focus=4 --tag focus4_10k --seeds 1-2
lab --spec procedural:w_transfer=1.5 --tag transfer_10k --seeds 1-1
lab --spec procedural:min_distance=0.35 --tag md35_10k --seeds 1-2
lab --spec procedural:w_relevance=2 --tag rel2_10k --seeds 1-1
lab --spec procedural:first_kind=open --tag open1_10k --seeds 1-4
lab --spec procedural --tag k32_10k --seeds 1-1 --top-k 32
lab --spec procedural:w_lookahead=5 --tag k32look5_10k --seeds 1-1 --top-k 32
lab --spec procedural:w_lookahead=5 --tag look5_10k --seeds 1-10
lab --spec procedural --tag v2more_10k --seeds 7-10
lab --spec procedural:w_regret=0,w_novelty=0,w_relevance=0,w_gap=0 --tag learn_10k --seeds 1-2
