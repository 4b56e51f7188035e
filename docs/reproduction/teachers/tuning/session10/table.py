"""The tenth session's lab table: the lookahead oracles (oracle.py with its two rules, replayed
by labt10.replay) beside v2, expert and random of the seventh to ninth sessions, medians over
seeds, Mann-Whitney p against v2 (v2chk_10k); the eighth session's table code.

python table.py [LO-HI]: only seeds LO..HI (default 1-8)."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "session8"))
from table import BASE, print_table  # noqa: E402

TAGS = [BASE, "expert7_10k", "random7_10k", "oracle4_10k", "oracle4a_10k"]
FOLDERS = (HERE.parent / "session7", HERE.parent / "session8", HERE.parent / "session9", HERE)

print_table(TAGS, FOLDERS, sys.argv[1] if len(sys.argv) > 1 else "1-8")
