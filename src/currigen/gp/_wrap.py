"""Wrap a long one-line formula to a width, breaking where the nesting is shallowest.

A formula is text like ``max(a + b, c) - (x if y > 0 else z)``. It only breaks at a space,
and right after an operator only when nothing else fits, so continuation lines start with
their operator (``+ b``, ``else z``) and read on from the line above. Among the break points
that fit, the shallowest one in the last third of the line wins: the lines follow the
formula's structure instead of cutting a function call in two. A single token longer than the
width stays whole.
Because breaks fall between tokens, wrapped Python inside parentheses is still valid Python.
"""

from __future__ import annotations

_NO_BREAK_AFTER = ("+", "-", "*", "/", ">", "<", "if", "else", "=")
_AFTER_OPERATOR = 1000  # cost of a break right after one of those


def _break_points(text: str) -> list[tuple[int, int]]:
    """``(index of a space, cost)`` for every space; the cost is the parenthesis depth, plus
    a large penalty right after an operator (a last resort)."""
    points = []
    depth = token_start = 0
    for i, char in enumerate(text):
        if char in "([{":
            depth += 1
        elif char in ")]}":
            depth -= 1
        elif char == " ":
            if i > token_start:
                after_operator = text[token_start:i] in _NO_BREAK_AFTER
                points.append((i, depth + (_AFTER_OPERATOR if after_operator else 0)))
            token_start = i + 1
    return points


def wrap_formula(text: str, width: int = 100, indent: int = 4) -> list[str]:
    """The lines of ``text`` wrapped to ``width`` columns; continuations are indented.

    Args:
        text: A one-line formula (text or Python form).
        width: Maximum line length, including the indentation (at least ``indent + 20``).
        indent: Spaces before every continuation line.
    """
    width = max(width, indent + 20)
    points = _break_points(text)
    lines: list[str] = []
    start, prefix = 0, ""
    while len(prefix) + len(text) - start > width:
        room = width - len(prefix)
        fitting = [(i, d) for i, d in points if start < i <= start + room]
        if not fitting:  # a token longer than the line: break at the next point after it
            later = [i for i, _ in points if i > start]
            if not later:
                break
            cut = later[0]
        else:
            pool = [p for p in fitting if p[1] < _AFTER_OPERATOR] or fitting
            late = [p for p in pool if p[0] - start >= room * 2 // 3] or pool
            cut = min(late, key=lambda p: (p[1], -p[0]))[0]
        lines.append(prefix + text[start:cut])
        start, prefix = cut + 1, " " * indent
    lines.append(prefix + text[start:])
    return lines
