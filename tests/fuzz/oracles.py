"""Independent validators the fuzz suites check the parsers against.

Written from the documented formats (docs/arenas.md, design §4), sharing no code with
``currigen``: a parser that accepts what these reject, or rejects what they accept, is wrong.
"""

from __future__ import annotations

import math
from typing import Any

SIZE = 15
OPERATOR_ARITY = {
    "add": 2, "sub": 2, "mul": 2, "div": 2, "log": 1, "max": 2, "min": 2, "tanh": 1,
    "gt": 2, "lt": 2, "if": 3,
}  # fmt: skip
N_INPUTS = 21


def canonical_grid(text: str) -> str | None:
    """The canonical form of a valid arena grid, or None when the text is not one.

    Valid means: after dropping whitespace around the whole text and around each row, 15 rows
    of 15 cells joined by '|', cells only s/t/w/e, exactly one s and one t, and t reachable
    from s through non-wall cells by steps up, down, left or right.
    """
    if not isinstance(text, str):
        return None
    rows = [row.strip() for row in text.strip().split("|")]
    if len(rows) != SIZE or any(len(row) != SIZE for row in rows):
        return None
    cells = "".join(rows)
    if set(cells) - set("stwe") or cells.count("s") != 1 or cells.count("t") != 1:
        return None
    start, goal = divmod(cells.index("s"), SIZE), divmod(cells.index("t"), SIZE)
    seen, frontier = {start}, [start]
    while frontier:
        r, c = frontier.pop()
        for nr, nc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            inside = 0 <= nr < SIZE and 0 <= nc < SIZE
            if inside and (nr, nc) not in seen and rows[nr][nc] != "w":
                seen.add((nr, nc))
                frontier.append((nr, nc))
    return "|".join(rows) if goal in seen else None


def tree_nodes(data: Any) -> list[tuple[str, float]] | None:
    """The ``(name, value)`` nodes of a valid ``currigen-tree/1`` object, or None.

    Valid means: ``prefix`` is a non-empty list of ``[operator]`` or ``["const", finite
    number]`` or ``["var", whole number in 0..20]`` (numbers are JSON numbers, not booleans or
    strings), forming exactly one tree in prefix order, and ``format``, when present, is
    ``currigen-tree/1``.
    """
    if not isinstance(data, dict) or not isinstance(data.get("prefix"), list):
        return None
    if data.get("format", "currigen-tree/1") != "currigen-tree/1" or not data["prefix"]:
        return None
    nodes, open_slots = [], 1
    for node in data["prefix"]:
        if open_slots == 0 or not isinstance(node, list) or not node:
            return None
        name = node[0]
        if not isinstance(name, str):
            return None
        if name in OPERATOR_ARITY and len(node) == 1:
            nodes.append((name, 0.0))
            open_slots += OPERATOR_ARITY[name] - 1
            continue
        if name not in ("const", "var") or len(node) != 2:
            return None
        value = node[1]
        if isinstance(value, bool) or not isinstance(value, int | float):
            return None
        try:
            value = float(value)
        except OverflowError:
            return None
        if not math.isfinite(value):
            return None
        if name == "var" and (value != int(value) or not 0 <= value < N_INPUTS):
            return None
        nodes.append((name, value))
        open_slots -= 1
    return nodes if open_slots == 0 else None
