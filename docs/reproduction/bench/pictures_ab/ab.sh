#!/bin/bash
# One repetition of paper.toml's offline methods, every picture drawn ("all", as before) against
# only the pictures the teachers are sent ("sent", the new campaign default): same code, one after
# the other. Usage: [ORDER="sent all"] [SUFFIX=_2] [OUT=DIR] bash ab.sh; appends to DIR/times.txt.
HERE=$(cd "$(dirname "$0")" && pwd)   # the campaign files sit beside this script
OUT=${OUT:-/tmp/pictures_ab}; mkdir -p "$OUT"; cd "$OUT"
C=${CURRIGEN:-currigen}
for v in ${ORDER:-all sent}; do
  rm -rf out_$v$SUFFIX
  s=$(date +%s.%N)
  $C campaign "$HERE/paper-1rep-$v.toml" --out out_$v$SUFFIX --methods expert,random,procedural --workers 2 > log_$v$SUFFIX.txt 2>&1
  e=$(date +%s.%N)
  echo "$v $(echo "$e - $s" | bc) s  $(date -u +%H:%M:%S)" >> times.txt
done
