"""The ninth session's effect table (session9/effect.py) for the lookahead oracle: its medians
against expert and random over the same seeds, Mann-Whitney p, Holm, A12 (below 0.5: the
oracle better), and how often a 10-repetition campaign would pass the issue's bar.

    python effect.py [SEEDS] [TAG]      (defaults 1-16 and oracle4_10k; run from this folder)
"""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "session9"))
from effect import FOLDERS, report  # noqa: E402

seeds = sys.argv[1] if len(sys.argv) > 1 else "1-16"
report(sys.argv[2] if len(sys.argv) > 2 else "oracle4_10k", (*FOLDERS, HERE), seeds)
