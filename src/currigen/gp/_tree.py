"""The ``Tree`` value type: a GP policy as two flat prefix arrays."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from currigen import _safe_json as safe_json
from currigen.gp._opcodes import ARITY, CONST, N_OPERATORS, NAME_TO_OP, NAMES, VAR
from currigen.gp._structure import subtree_end, tree_height

TREE_FORMAT = "currigen-tree/1"

#: Largest tree read from a file (a full ternary tree of the default height 10 has 29,524).
MAX_NODES = 1_000_000


class TreeFormatError(ValueError):
    """A tree's arrays or its JSON do not describe a well-formed tree."""


def _shown(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


def _node(i: int, node: Any) -> tuple[int, float]:
    """Opcode and value of one JSON node ``[name]`` or ``[name, number]``."""
    name = node[0] if isinstance(node, list) and node else None
    if not isinstance(name, str) or name not in NAME_TO_OP:
        raise TreeFormatError(
            f"node {i} is {_shown(node)}; expected [name] or [name, value] with name in "
            f"{', '.join(NAMES)}"
        )
    op = NAME_TO_OP[name]
    if op not in (CONST, VAR):
        if len(node) != 1:
            raise TreeFormatError(f"node {i} ({name}) is an operator and takes no value")
        return op, 0.0
    value = node[1] if len(node) == 2 else None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TreeFormatError(
            f"node {i} ({name}) needs one number: [{name!r}, x], got {_shown(node)}"
        )
    try:
        return op, float(value)
    except OverflowError:
        raise TreeFormatError(f"node {i} ({name}): {_shown(value)} is too large") from None


@dataclass(frozen=True, eq=False)
class Tree:
    """A GP tree in prefix order.

    Attributes:
        ops: ``(n,)`` int8 opcodes in prefix order (see ``currigen.gp.ADD`` and friends).
        vals: ``(n,)`` float64; the constant of a ``CONST`` leaf, the input index of a ``VAR``
            leaf (any whole number from 0: how many inputs there are is the domain's, checked
            by :func:`check_inputs`), 0 for operators.
    """

    ops: np.ndarray
    vals: np.ndarray
    _key: bytes = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        ops = np.ascontiguousarray(self.ops, dtype=np.int8)
        vals = np.ascontiguousarray(self.vals, dtype=np.float64)
        _validate(ops, vals)
        self._freeze(ops, vals)

    def _freeze(self, ops: np.ndarray, vals: np.ndarray) -> None:
        ops.flags.writeable = False
        vals.flags.writeable = False
        object.__setattr__(self, "ops", ops)
        object.__setattr__(self, "vals", vals)
        object.__setattr__(self, "_key", ops.tobytes() + vals.tobytes())

    @classmethod
    def _built(cls, ops: np.ndarray, vals: np.ndarray) -> Tree:
        """A tree from the builders and operators of this package, which only ever emit
        well-formed prefix arrays (int8, float64, C-contiguous); skips the validation that
        guards trees from outside (it would be a third of the cost of a mutation)."""
        tree = object.__new__(cls)
        tree._freeze(ops, vals)
        return tree

    @property
    def size(self) -> int:
        """Number of nodes."""
        return int(self.ops.shape[0])

    @property
    def height(self) -> int:
        """Height in nodes; a single leaf has height 1."""
        return tree_height(self.ops)

    @property
    def key(self) -> bytes:
        """Exact identity of the tree's content (equal keys mean equal trees)."""
        return self._key

    @property
    def digest(self) -> str:
        """Short sha256 of the content, for names and logs."""
        return hashlib.sha256(self._key).hexdigest()[:16]

    @property
    def n_constants(self) -> int:
        return int(np.count_nonzero(self.ops == CONST))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Tree) and self._key == other._key

    def __hash__(self) -> int:
        return hash(self._key)

    def __len__(self) -> int:
        return self.size

    def to_dict(self) -> dict[str, Any]:
        """Returns a JSON-ready prefix list: ``{"prefix": [["add"], ["var", 3], ...]}``."""
        nodes: list[list[Any]] = []
        for op, val in zip(self.ops.tolist(), self.vals.tolist(), strict=True):
            if op == CONST:
                nodes.append(["const", val])
            elif op == VAR:
                nodes.append(["var", int(val)])
            else:
                nodes.append([NAMES[op]])
        return {"format": TREE_FORMAT, "prefix": nodes}

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    @property
    def n_inputs_read(self) -> int:
        """One more than the largest input index the tree reads (0 if it reads none)."""
        var = self.ops == VAR
        return int(self.vals[var].max()) + 1 if var.any() else 0

    @classmethod
    def from_dict(cls, data: dict[str, Any], *, n_inputs: int | None = None) -> Tree:
        """Reads :meth:`to_dict`'s format; any other value raises :class:`TreeFormatError`.

        With ``n_inputs`` the tree must read inputs ``0 .. n_inputs - 1`` only."""
        if not isinstance(data, dict) or "prefix" not in data:
            raise TreeFormatError('a tree JSON object needs a "prefix" list of nodes')
        version = data.get("format", TREE_FORMAT)
        if version != TREE_FORMAT:
            raise TreeFormatError(
                f"the tree has format {_shown(version)}; this version of currigen reads "
                f"{TREE_FORMAT!r} (upgrade currigen to read newer files)"
            )
        prefix = data["prefix"]
        if not isinstance(prefix, list) or not prefix:
            raise TreeFormatError('"prefix" must be a non-empty list of nodes')
        if len(prefix) > MAX_NODES:
            raise TreeFormatError(f"the tree has {len(prefix):,} nodes, more than {MAX_NODES:,}")
        ops: list[int] = []
        vals: list[float] = []
        for i, node in enumerate(prefix):
            op, val = _node(i, node)
            ops.append(op)
            vals.append(val)
        tree = cls(np.array(ops, dtype=np.int8), np.array(vals, dtype=np.float64))
        return tree if n_inputs is None else check_inputs(tree, n_inputs)

    @classmethod
    def from_json(cls, text: str, *, n_inputs: int | None = None) -> Tree:
        try:
            data = safe_json.loads(text, source="tree")
        except safe_json.JSONInputError as exc:
            raise TreeFormatError(f"not valid JSON: {exc.reason}") from exc
        if isinstance(data, dict) and "tree" in data:
            data = data["tree"]  # a policy file (best.json) wraps the tree
        return cls.from_dict(data, n_inputs=n_inputs)


def _validate(ops: np.ndarray, vals: np.ndarray) -> None:
    if ops.ndim != 1 or ops.shape != vals.shape or ops.shape[0] == 0:
        raise TreeFormatError("ops and vals must be non-empty 1-D arrays of equal length")
    if ops.min() < 0 or ops.max() > VAR:
        raise TreeFormatError(f"opcodes must lie in 0..{VAR}")
    # A prefix array is well formed iff the running "open slots" count reaches 0 exactly at
    # the last node.
    need = np.cumsum(1 - ARITY[ops].astype(np.int64))  # slots filled minus slots opened
    if need[-1] != 1 or (need[:-1] >= 1).any():
        raise TreeFormatError("the prefix array does not form exactly one tree")
    var = ops == VAR
    if var.any():
        idx = vals[var]
        if not np.isfinite(idx).all() or (idx != np.floor(idx)).any() or idx.min() < 0:
            raise TreeFormatError("VAR leaves must hold an input index, a whole number from 0")
    if not np.isfinite(vals[ops == CONST]).all():
        raise TreeFormatError("constants must be finite")
    assert N_OPERATORS == CONST  # operators precede the two leaf kinds


def check_inputs(tree: Tree, n_inputs: int) -> Tree:
    """``tree`` itself, if it reads inputs ``0 .. n_inputs - 1`` only.

    Raises:
        TreeFormatError: it reads an input the domain does not have.
    """
    if tree.n_inputs_read > n_inputs:
        raise TreeFormatError(
            f"VAR leaves must hold an input index in 0..{n_inputs - 1}, and this tree reads "
            f"input {tree.n_inputs_read - 1}"
        )
    return tree


def subtree(tree: Tree, start: int) -> Tree:
    """Returns the subtree rooted at node ``start`` as its own tree."""
    end = subtree_end(tree.ops, start)
    return Tree(tree.ops[start:end].copy(), tree.vals[start:end].copy())
