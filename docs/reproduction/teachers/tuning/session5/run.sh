# Fifth session (issue 7): the commands behind results.jsonl, in the order they ran.
# lab.py writes one JSON line per seed; summ.py prints medians and Mann-Whitney p against a base tag.
# "main venv" = the code of main (bc689ed); "interior venv" = main + interior-targets.patch.
# Each run trains with test_cases = lab_one.txt and is scored afterwards on the 50 lab arenas.

# main venv
python lab.py --spec file:campaigns/paper-appendix.txt --tag appendix_10k --evals 10000 --seeds 1-4
python lab.py --spec 'py:labt5:interior:{}'            --tag tin2_10k     --evals 10000 --seeds 1-6  # every target interior
python lab.py --spec procedural                          --tag v2_2k       --evals 2000 --seeds 1-8
python lab.py --spec 'py:labt5:interior:{}'              --tag tin2_2k     --evals 2000 --seeds 1-8
python lab.py --spec 'py:labt5:interior:{"share":0.5}'   --tag tinh_2k     --evals 2000 --seeds 1-8  # half interior
python lab.py --spec 'procedural:w_alignment=1'          --tag align1_2k   --evals 2000 --seeds 1-8
python lab.py --spec 'procedural:w_hardness=0.5'         --tag hard05_2k   --evals 2000 --seeds 1-8
python lab.py --spec 'procedural:n_fresh=48'             --tag fresh48_2k  --evals 2000 --seeds 1-8
python lab.py --spec 'procedural:w_novelty=1.5'          --tag nov15_2k    --evals 2000 --seeds 1-8
python lab.py --spec file:campaigns/paper-appendix.txt   --tag appx_2k     --evals 2000 --seeds 1-8
python lab.py --spec expert                              --tag expert_2k   --evals 2000 --seeds 1-8
# interior venv (the patch makes plain `procedural` draw half of its targets in the interior)
python lab.py --spec 'procedural:n_fresh=48'   --tag tinhf48_10k   --evals 10000 --seeds 1-8
python lab.py --spec 'procedural:w_lookahead=5' --tag tinhlook5_10k --evals 10000 --seeds 1-8
python lab.py --spec procedural                --tag ship_2k       --evals 2000  --seeds 1-8  # = tinh_2k, checked
python lab.py --spec procedural                --tag ship_10k      --evals 10000 --seeds 1-8
# main venv
python lab.py --spec 'procedural:w_alignment=1' --tag align1_10k --evals 10000 --seeds 1-8
python lab.py --spec 'py:labt5:sym:{}' --tag sym_2k  --evals 2000  --seeds 1-8
python lab.py --spec 'py:labt5:sym:{}' --tag sym_10k --evals 10000 --seeds 1-8   # stopped after 5 seeds
# v2_10k and expert_10k are the earlier sessions' rows (v2nc_10k + v2more_10k, expert_10k), copied.
python lab.py --spec 'py:labt5:lastlook:{}' --tag lastlook_10k --evals 10000 --seeds 1-8   # main venv
# afterwards, main venv, the lab patch instead of the interior venv:
python lab.py --spec procedural --tag v2_2k --evals 2000 --seeds 9-16
python lab.py --spec 'py:labt5:interior:{"share":0.5}' --tag tinh_2k --evals 2000 --seeds 9-16
python lab.py --spec expert --tag expert_2k --evals 2000 --seeds 9-16
python lab.py --spec 'py:labt5:interior:{"share":0.5}' --tag tinh_10k_b --evals 10000 --seeds 9-12   # stopped after 2 seeds
