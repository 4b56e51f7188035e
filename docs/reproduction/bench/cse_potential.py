"""Would common-subexpression elimination shorten the trees' register code? Counts it.

Takes the 100 real archive trees ``currigen bench`` uses, prepares each as the kernels do (exact
simplification, then the range fold) and counts its instructions (non-leaf nodes) against the
distinct subtrees among them. A repeated subtree is work a CSE pass could share.

    python docs/reproduction/bench/cse_potential.py     (from the checkout, in its venv; ~10 s)

2026-12-23, sixteenth session: instructions 1543, distinct 1543, CSE removes 0.0%.
"""

from currigen.domains.navigation.bench import BenchConfig
from currigen.domains.navigation.bench._measure import realistic_trees
from currigen.gp._nodes import to_node
from currigen.domains.navigation.sim._compile import prepare_program


def count(ops, vals):
    """(instructions, distinct instructions) of one prefix program: its non-leaf nodes, and
    how many of them differ as subtrees (``Node`` tuples compare and hash by structure)."""
    instructions = []
    pending = [to_node(ops, vals)]
    while pending:
        node = pending.pop()
        if node.children:
            instructions.append(node)
            pending.extend(node.children)
    return len(instructions), len(set(instructions))


total = distinct = 0
for tree in realistic_trees(BenchConfig()):
    n, d = count(*prepare_program(tree.ops, tree.vals))
    total += n
    distinct += d
print(f"instructions {total}, distinct {distinct}, CSE removes {100 * (1 - distinct / total):.1f}%")
