"""Exact simplification of a tree: before simulation (design §5b, "Cost") and for printing.

:func:`simplify_program` is what the simulator runs. Two rewrites keep behaviour bit-for-bit:
folding subtrees that read no input into one constant, and dropping the dead branch of a
ternary whose condition is constant. Folding calls the same compiled ``apply_op`` that the
simulator's interpreter calls, so the folded value is exactly what the interpreter would
compute. The result is a raw program (it may hold non-finite constants, which a ``Tree``
genotype may not), and the genotype is left untouched.

:func:`simplify_for_display` goes further, for people and never for the simulator. Its
rewrites return the interpreter's value bit for bit on every input vector of a chosen domain
(:data:`currigen.gp._intervals.INPUT_DOMAINS`: any double, any finite input, or every input
within its range); only a zero may change its sign, which no operator can observe (division is
protected, and ``log``, ``sign``, comparisons and the ternary treat -0 as 0). The rewrites:

- ``x + 0``, ``x - 0``, ``x * 1``, ``x / 1`` become ``x`` (``0 + x`` and ``1 * x`` too);
- ``max(x, x)`` and ``min(x, x)`` become ``x``; for finite ``x``, ``x - x``, ``x > x`` and
  ``x < x`` become 0, and ``x / x`` becomes 1;
- a node whose sound interval bounds (:mod:`currigen.gp._intervals`) leave one value becomes
  that constant (``sign(x - 7)`` for ``x`` in [-1, 1]), and ``max``/``min`` whose operands'
  bounds do not overlap become the operand that always wins;
- a ternary whose condition the bounds decide, or whose branches are identical, becomes that
  branch; a ternary nested in a branch of one with the same condition loses its dead branch;
- ``tanh(u) ? a : b`` is decided by ``u`` (tanh keeps the sign, and maps NaN to NaN), and
  ``(x - x) ? a : b``, ``(x > x) ? a : b`` and ``(x < x) ? a : b`` become ``b``;
- operators whose children became constants are folded with ``apply_op``.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from currigen.gp._input_space import InputSpace, space_for
from currigen.gp._intervals import Interval, apply, constant, input_box
from currigen.gp._nodes import Node, to_node, to_program
from currigen.gp._opcodes import ADD, ARITY, CONST, DIV, GT, IF, LT, MAX, MIN, MUL, SUB, TANH, VAR
from currigen.gp._scalar import apply_op

_ARITY = ARITY


@numba.njit(cache=True)
def simplify_program(ops: np.ndarray, vals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Returns the exactly simplified ``(ops, vals)`` of a prefix program."""
    n = ops.shape[0]
    is_const = np.zeros(n, dtype=np.bool_)
    value = np.zeros(n, dtype=np.float64)
    end = np.zeros(n, dtype=np.int64)
    stack = np.zeros(n + 1, dtype=np.int64)  # root indices of finished child subtrees
    sp = 0
    for i in range(n - 1, -1, -1):
        op = ops[i]
        if op == CONST:
            is_const[i] = True
            value[i] = vals[i]
            end[i] = i + 1
        elif op == VAR:
            end[i] = i + 1
        else:
            a = _ARITY[op]
            c0 = stack[sp - 1]
            c1 = stack[sp - 2] if a > 1 else c0
            c2 = stack[sp - 3] if a > 2 else c0
            last = c0 if a == 1 else (c1 if a == 2 else c2)
            end[i] = end[last]
            sp -= a
            if op == IF:
                if is_const[c0]:
                    chosen = c1 if value[c0] > 0.0 else c2
                    if is_const[chosen]:
                        is_const[i] = True
                        value[i] = value[chosen]
            else:
                ok = is_const[c0] and (a < 2 or is_const[c1])
                if ok:
                    is_const[i] = True
                    value[i] = apply_op(op, value[c0], value[c1], value[c0])
        stack[sp] = i
        sp += 1

    out_ops = np.empty(n, dtype=np.int8)
    out_vals = np.empty(n, dtype=np.float64)
    m = 0
    work = np.zeros(n + 1, dtype=np.int64)
    wp = 1
    work[0] = 0
    while wp > 0:
        wp -= 1
        i = work[wp]
        op = ops[i]
        if is_const[i]:
            out_ops[m] = CONST
            out_vals[m] = value[i]
            m += 1
            continue
        if op == IF:
            c0 = i + 1
            c1 = end[c0]
            c2 = end[c1]
            if is_const[c0]:
                work[wp] = c1 if value[c0] > 0.0 else c2
                wp += 1
                continue
            out_ops[m] = op
            out_vals[m] = vals[i]
            m += 1
            work[wp] = c2
            work[wp + 1] = c1
            work[wp + 2] = c0
            wp += 3
            continue
        out_ops[m] = op
        out_vals[m] = vals[i]
        m += 1
        a = _ARITY[op]
        if a == 1:
            work[wp] = i + 1
            wp += 1
        elif a == 2:
            work[wp] = end[i + 1]
            work[wp + 1] = i + 1
            wp += 2
    return out_ops[:m].copy(), out_vals[:m].copy()


def simplify_for_display(
    ops: np.ndarray, vals: np.ndarray, domain: str = "any", space: InputSpace | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Returns the program after :func:`simplify_program` and the display rewrites above.

    The result computes the same value as ``(ops, vals)`` on every input vector of ``domain``
    (see :data:`currigen.gp._intervals.INPUT_DOMAINS`; ``in-range`` takes the bounds of
    ``space``, by default every double); it is meant for printing, and the simulator never
    runs it.
    """
    return to_program(display_node(ops, vals, domain, space))


def display_node(
    ops: np.ndarray, vals: np.ndarray, domain: str = "any", space: InputSpace | None = None
) -> Node:
    """The nested form of :func:`simplify_for_display`."""
    box = input_box(domain, space_for(ops, vals, space))
    folded_ops, folded_vals = simplify_program(
        np.ascontiguousarray(ops, dtype=np.int8), np.ascontiguousarray(vals, dtype=np.float64)
    )
    return _rewrite_bottom_up(to_node(folded_ops, folded_vals), box)


def _rewrite_bottom_up(root: Node, box: tuple[Interval, ...]) -> Node:
    # Post-order without recursion: children are rewritten (and bounded) before their parent.
    done: dict[int, tuple[Node, Interval]] = {}
    pending: list[tuple[Node, bool]] = [(root, False)]
    while pending:
        node, expanded = pending.pop()
        if node.op == CONST:
            done[id(node)] = (node, constant(node.value))
        elif node.op == VAR:
            done[id(node)] = (node, box[int(node.value)])
        elif expanded:
            kids = [done[id(child)] for child in node.children]
            done[id(node)] = _rewrite(node.op, [k[0] for k in kids], [k[1] for k in kids])
        else:
            pending.append((node, True))
            pending.extend((child, False) for child in node.children)
    return done[id(root)][0]


def _rewrite(op: int, kids: list[Node], bounds: list[Interval]) -> tuple[Node, Interval]:
    """A node with rewritten children, after the rules; returns it with its bounds."""
    if op == IF:
        return _rewrite_ternary(kids, bounds)
    if all(k.is_const for k in kids):  # fold exactly as simplify_program does
        value = apply_op(op, kids[0].value, kids[-1].value, kids[0].value)
        return Node(CONST, value), constant(value)
    node = Node(op, 0.0, tuple(kids))
    own = apply(op, bounds[0], bounds[-1], bounds[0])
    if own.point is not None:  # the same value for every input of the domain
        return Node(CONST, own.point), own
    if len(kids) == 1:
        return node, own
    (x, y), (bx, by) = kids, bounds
    if (op in (ADD, SUB) and _is(y, 0.0)) or (op in (MUL, DIV) and _is(y, 1.0)):
        return x, bx
    if (op == ADD and _is(x, 0.0)) or (op == MUL and _is(x, 1.0)):
        return y, by
    if x == y:
        if op in (MAX, MIN):
            return x, bx
        if _finite(bx) and op in (SUB, GT, LT):  # x - x is 0 unless x is inf or NaN
            return Node(CONST, 0.0), constant(0.0)
        if _finite(bx) and op == DIV:  # x / x is 1, and 1 by protection where x = 0
            return Node(CONST, 1.0), constant(1.0)
    if op in (MAX, MIN) and not (bx.nan or by.nan):
        if (op == MAX and bx.lo >= by.hi) or (op == MIN and bx.hi <= by.lo):
            return x, bx  # x wins for every input (on a tie both are the same number)
        if (op == MAX and by.lo >= bx.hi) or (op == MIN and by.hi <= bx.lo):
            return y, by
    return node, own


def _finite(bound: Interval) -> bool:
    return not bound.nan and -math.inf < bound.lo and bound.hi < math.inf


def _is(node: Node, value: float) -> bool:
    return node.is_const and node.value == value


def _rewrite_ternary(kids: list[Node], bounds: list[Interval]) -> tuple[Node, Interval]:
    (c, a, b), (bc, ba, bb) = kids, bounds
    while c.op == TANH:  # tanh keeps the sign and NaN
        c = c.children[0]
    if c.is_const or bc.positive() or bc.not_positive():
        taken = c.value > 0.0 if c.is_const else bc.positive()
        return (a, ba) if taken else (b, bb)
    if c.op in (GT, LT, SUB) and c.children[0] == c.children[1]:
        return b, bb  # x - x is 0 or NaN, never > 0
    if a == b:
        return a, ba
    # The bound of an undecided inner ternary covers both its branches, so it still bounds
    # the branch that is kept.
    if a.op == IF and a.children[0] == c:
        return _rewrite_ternary([c, a.children[1], b], [bc, ba, bb])
    if b.op == IF and b.children[0] == c:
        return _rewrite_ternary([c, a, b.children[2]], [bc, ba, bb])
    return Node(IF, 0.0, (c, a, b)), apply(IF, bc, ba, bb)
