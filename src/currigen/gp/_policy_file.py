"""Policy files (``best.json``): a tree plus what is known about it.

``currigen train`` and ``currigen run`` write the same format, and ``currigen evaluate`` and
``currigen policy show`` read it.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from currigen._atomic import atomic_write_text
from currigen.gp._formula import to_infix
from currigen.gp._tree import Tree, TreeFormatError

POLICY_FORMAT = "currigen-policy/1"


@dataclass(frozen=True)
class PolicyFile:
    """A saved policy.

    Attributes:
        tree: The GP tree.
        meta: Free-form facts (fitness on the training bag, per-case results, descriptors,
            where it came from). Values must be JSON-ready.
    """

    tree: Tree
    meta: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": POLICY_FORMAT,
            "size": self.tree.size,
            "height": self.tree.height,
            "formula": to_infix(self.tree),
            **self.meta,
            "tree": self.tree.to_dict(),
        }


def save_policy(path: str | Path, tree: Tree, **meta: Any) -> None:
    """Writes a policy file atomically."""
    atomic_write_text(Path(path), json.dumps(PolicyFile(tree, meta).to_dict(), indent=1))


def load_policy(path: str | Path) -> PolicyFile:
    """Reads a policy file (or a bare tree JSON).

    Raises:
        TreeFormatError: The file is missing, not JSON, or holds no valid tree; the message
            names the file and what to do.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise TreeFormatError(
            f"no policy file at {path}; pass the best.json written by `currigen train` or "
            "`currigen run`"
        ) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise TreeFormatError(f"{path} is not a JSON policy file ({exc})") from None
    if not isinstance(data, dict):
        raise TreeFormatError(f"{path} holds JSON but not a policy object")
    tree_data = data.get("tree", data)
    try:
        tree = Tree.from_dict(tree_data)
    except TreeFormatError as exc:
        raise TreeFormatError(f"{path}: {exc}") from None
    meta = {
        k: v for k, v in data.items() if k not in ("tree", "format", "size", "height", "formula")
    }
    return PolicyFile(tree, meta)
