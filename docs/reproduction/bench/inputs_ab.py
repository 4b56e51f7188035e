"""Two ways of assembling the tree's inputs, side by side with the committed kernel.

The "rest" of a robot-step (what the kernel takes beyond the tree, the rays and the collision
test; `currigen bench`'s split) is 74-87 ns of about 250 on this machine. Its input assembly
looks like the most avoidable part: every mean of the last five readings indexes the history
ring modulo 5, and every used input row goes through two comparisons to find its kind. Two
variants (kernel_ab.py), each keeping the order of every sum, so the records are identical:

- *doubled history*: each reading is written twice, five slots apart, so the five readings of
  a mean are contiguous and need no modulo;
- *split rows*: the used rows are split once per program into plain, trend and mean rows,
  each filled by its own loop without the kind tests;
- *both* together.

    python docs/reproduction/bench/inputs_ab.py [REPEATS]   (from the checkout, in its venv)

Measured 2026-12-22 (thirteenth session), 20 repeats, identical records: 8 arenas 244-248
ns/step for all four (doubled 1.004x, split 1.000x, both 0.989x); one arena 279-284 ns (1.008x,
0.990x, 0.995x). Two more calls (10 repeats, and 20 after the split-rows transform was rewritten
as three small edits) gave 0.99-1.01x too. Within this machine's noise, so neither was kept:
the input assembly is not where the rest goes.
"""

import sys

from kernel_ab import compare, edit, load

# The kernel these variants were written against and measured on (the kernel has changed since).
REV = "f82f1a7"


OLD_MEAN = """                    acc = hist[j, old, i]
                    for h in range(1, HISTORY):
                        acc += hist[j, (old + h) % HISTORY, i]"""
NEW_MEAN = """                    acc = hist[j, old, i]
                    for h in range(1, HISTORY):
                        acc += hist[j, old + h, i]"""
OLD_ALLOC = "hist = np.empty((n, HISTORY, N_READINGS))"
NEW_ALLOC = "hist = np.empty((n, 2 * HISTORY, N_READINGS))"
OLD_WRITE = """                    if k == 0:
                        for h in range(HISTORY):
                            hist[j, h, i] = obs[i]
                    else:
                        hist[j, slot, i] = obs[i]"""
NEW_WRITE = """                    if k == 0:
                        for h in range(2 * HISTORY):
                            hist[j, h, i] = obs[i]
                    else:
                        hist[j, slot, i] = obs[i]
                        hist[j, slot + HISTORY, i] = obs[i]"""


def doubled(text):
    for old, new in ((OLD_MEAN, NEW_MEAN), (OLD_ALLOC, NEW_ALLOC), (OLD_WRITE, NEW_WRITE)):
        text = edit(text, old, new)
    return text


# The used rows, split by kind: each kind's loop replaces one branch of the committed loop (the
# "if True:" lines keep the indentation of the code under them).
ROWS = (
    ("            for u in used_rows:\n                if u < N_READINGS:",
     "            for u in plain_rows:\n                if True:"),
    ("                elif u < 2 * N_READINGS:",
     "            for u in trend_rows:\n                if True:"),
    ("                else:\n                    i = u - 2 * N_READINGS",
     "            for u in mean_rows:\n                if True:\n"
     "                    i = u - 2 * N_READINGS"),
)  # fmt: skip
OLD_SETUP = "    half = cap / 2.0\n"
NEW_SETUP = """    half = cap / 2.0
    plain_rows = used_rows[used_rows < N_READINGS]
    trend_rows = used_rows[(used_rows >= N_READINGS) & (used_rows < 2 * N_READINGS)]
    mean_rows = used_rows[used_rows >= 2 * N_READINGS]
"""


def split_rows(text):
    for old, new in ROWS:
        text = edit(text, old, new)
    return edit(text, OLD_SETUP, NEW_SETUP)


variants = {
    "at " + REV: load("in_main", lambda t: t, REV),
    "doubled history": load("in_dbl", doubled, REV),
    "split rows": load("in_split", split_rows, REV),
    "both": load("in_both", lambda t: split_rows(doubled(t)), REV),
}
compare(variants, int(sys.argv[1]) if len(sys.argv) > 1 else 10, "at " + REV)
