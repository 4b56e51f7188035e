"""Policy files (``best.json``): a tree plus what is known about it.

``currigen train`` and ``currigen run`` write the same format, and ``currigen evaluate`` and
``currigen policy show`` read it.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from currigen import _safe_json as safe_json
from currigen._atomic import atomic_write_text
from currigen.gp._formula import to_infix
from currigen.gp._tree import TREE_FORMAT, Tree, TreeFormatError

POLICY_FORMAT = "currigen-policy/1"


@dataclass(frozen=True)
class PolicyFile:
    """A saved policy.

    Attributes:
        tree: The GP tree.
        meta: Free-form facts (fitness on the training bag, per-case results, descriptors,
            where it came from). Values must be JSON-ready.
        input_names: What the ``formula`` field calls the inputs (the domain's names); by
            default ``x0, x1, ...``.
    """

    tree: Tree
    meta: dict[str, Any] = field(default_factory=dict)
    input_names: tuple[str, ...] | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": POLICY_FORMAT,
            "size": self.tree.size,
            "height": self.tree.height,
            "formula": to_infix(self.tree, self.input_names),
            **self.meta,
            "tree": self.tree.to_dict(),
        }


def save_policy(
    path: str | Path, tree: Tree, *, input_names: tuple[str, ...] | None = None, **meta: Any
) -> None:
    """Writes a policy file atomically; its ``formula`` calls the inputs ``input_names``."""
    policy = PolicyFile(tree, meta, input_names)
    atomic_write_text(Path(path), json.dumps(policy.to_dict(), indent=1))


def load_policy(path: str | Path, *, n_inputs: int | None = None) -> PolicyFile:
    """Reads a policy file (or a bare tree JSON); with ``n_inputs``, its tree must read only
    inputs ``0 .. n_inputs - 1`` (the domain's).

    Raises:
        TreeFormatError: The file is missing, unreadable, not JSON (or nested absurdly deep),
            of another format version, or holds no valid tree; the message names the file and
            what to do.
    """
    path = Path(path)
    try:
        data = safe_json.load_file(path)
    except FileNotFoundError:
        raise TreeFormatError(
            f"no policy file at {path}; pass the best.json written by `currigen train` or "
            "`currigen run`"
        ) from None
    except safe_json.JSONInputError as exc:
        raise TreeFormatError(f"{path} is not a JSON policy file ({exc.reason})") from None
    if not isinstance(data, dict):
        raise TreeFormatError(f"{path} holds JSON but not a policy object")
    version = data.get("format", POLICY_FORMAT)
    if version not in (POLICY_FORMAT, TREE_FORMAT):
        raise TreeFormatError(
            f"{path} has format {str(version)[:60]!r}; this version of currigen reads "
            f"{POLICY_FORMAT!r} (a newer currigen wrote it, or it is not a policy file)"
        )
    tree_data = data.get("tree", data)
    try:
        tree = Tree.from_dict(tree_data, n_inputs=n_inputs)
    except TreeFormatError as exc:
        raise TreeFormatError(f"{path}: {exc}") from None
    meta = {
        k: v for k, v in data.items() if k not in ("tree", "format", "size", "height", "formula")
    }
    return PolicyFile(tree, meta)
