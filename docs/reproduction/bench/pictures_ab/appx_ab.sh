#!/bin/bash
# `currigen run --teacher file:campaigns/paper-appendix.txt` on seeds 1-3 (8 x 10,000, per-stage
# test assessment), as shipped (every picture and the report) and with --pictures sent
# --no-report, interleaved per seed; wall times from the shell. It writes run_* and times.txt in
# the current folder: run it in a scratch folder with APPX=/path/to/campaigns/paper-appendix.txt.
CURRIGEN=${CURRIGEN:-currigen}; APPX=${APPX:-campaigns/paper-appendix.txt}
for seed in 1 2 3; do
  for v in default sent; do
    rm -rf run_${v}_$seed
    extra=(); [ $v = sent ] && extra=(--pictures sent --no-report)
    s=$(date +%s.%N)
    $CURRIGEN run --teacher file:$APPX --seed $seed --quiet --out run_${v}_$seed "${extra[@]}" > log_${v}_$seed.txt 2>&1
    e=$(date +%s.%N)
    echo "$v seed $seed $(echo "$e - $s" | bc) s $(date -u +%H:%M:%S)" >> times.txt
  done
done
