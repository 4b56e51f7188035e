"""Where ``evaluate`` and ``policy show`` get their policy: a policy file or a JGEA tree string.

A policy file records the profile it was evolved under (none: ``paper``); a tree written in
JGEA's syntax is read in the ``jgea`` profile's input order unless ``--profile`` says
otherwise. A policy file is not run under another profile than its own: its inputs would mean
other things (``docs/fidelity.md``, "Inputs").
"""

from __future__ import annotations

from pathlib import Path

from currigen.domains.navigation.cli._common import CliError, load_policy_file

TREE_HELP = (
    "A policy written in JGEA's tree syntax (Tree.toString(), e.g. '+(x1;*(0.5;x0))'; inputs "
    "x0..x20 or i01..i21, in the jgea profile's order), or a .txt file holding one. Instead "
    "of POLICY."
)


def read_tree_text(value: str):
    """The tree of ``--tree``: the string itself, or the one tree in a ``.txt`` file."""
    from currigen.gp import TreeFormatError
    from currigen.gp._jgea_syntax import parse_jgea_tree

    text = value
    if value.strip().endswith(".txt"):
        path = Path(value.strip()).expanduser()
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise CliError(f"--tree {value}: cannot read it ({exc}); pass a UTF-8 file") from None
        lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.startswith("#")]
        if len(lines) != 1:
            raise CliError(
                f"--tree {value}: holds {len(lines)} trees; a .txt file holds exactly one line "
                "(lines starting with # are comments)"
            )
        text = lines[0]
    try:
        return parse_jgea_tree(text)
    except TreeFormatError as exc:
        raise CliError(f"--tree: {exc}") from None


def policy_and_profile(policy: str | None, tree_text: str | None, profile: str | None):
    """``(tree, profile name)`` of POLICY or ``--tree`` and ``--profile``.

    Raises:
        CliError: neither or both sources, or a policy file under another profile.
    """
    from currigen.domains.navigation._profile import DEFAULT_PROFILE, JGEA

    if (policy is None) == (tree_text is None):
        raise CliError("give a POLICY file or --tree STRING (one of them)")
    if tree_text is not None:
        return read_tree_text(tree_text), profile or JGEA  # the syntax is JGEA's
    loaded = load_policy_file(policy)
    recorded = str(loaded.meta.get("profile", DEFAULT_PROFILE))
    if profile is not None and profile != recorded:
        raise CliError(
            f"{policy} was evolved under the {recorded!r} profile and its inputs mean other "
            f"things under {profile!r} (docs/fidelity.md); drop --profile or pass --profile "
            f"{recorded}"
        )
    return loaded.tree, recorded
