"""What the lookahead oracle saw (oracle/TAG/log_*.json): per stage, the median over seeds of
the picked candidate's validation score and of the spread between a stage's best and worst
candidate, beside the spread of the picked scores across seeds. If the spread within a stage is
small against the spread across seeds, no choice of arena moves a run much.

    python logs.py [TAG]      (default oracle4)"""

import collections
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
tag = sys.argv[1] if len(sys.argv) > 1 else "oracle4"
logs = sorted((HERE / "oracle" / tag).glob("log_*.json"))
by_stage = collections.defaultdict(list)  # stage -> [(picked entry, within-stage spread)]
for path in logs:
    stages = collections.defaultdict(list)
    for entry in json.loads(path.read_text()):
        stages[entry["stage"]].append(entry)
    for k, cands in stages.items():
        scores = [c["score"] for c in cands]
        by_stage[k].append((min(cands, key=lambda c: c["score"]), max(scores) - min(scores)))

print(f"{len(logs)} seeds of {tag}")
print(
    "| stage | picked score | f(s*; V) | archive-best(V) | best-worst within stage | "
    "picked score across seeds (IQR) |"
)
print("|---|---|---|---|---|---|")
for k in sorted(by_stage):
    picked = [p for p, _ in by_stage[k]]
    score = [p["score"] for p in picked]
    q1, q3 = np.percentile(score, [25, 75])
    print(
        f"| {k} | {np.median(score):.3f} | {np.median([p['f_star_val'] for p in picked]):.3f} "
        f"| {np.median([p['arch_val'] for p in picked]):.3f} "
        f"| {np.median([s for _, s in by_stage[k]]):.3f} | {q3 - q1:.3f} |"
    )
kinds = collections.Counter(p["kind"] for k in by_stage for p, _ in by_stage[k])
print("\npicked kinds:", ", ".join(f"{k} {n}" for k, n in kinds.most_common()))
