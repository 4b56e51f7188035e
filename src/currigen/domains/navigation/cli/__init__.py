"""Navigation's own commands: ``arena``, ``bench``, ``train``, ``evaluate`` and ``policy``.

The ``currigen`` command lists them beside the core's through the domain registry
(:func:`currigen.domains.domain_commands`), which names this table by its ``"module:attr"``
path; each command's module is imported only when the command is used, so this module imports
nothing.
"""

from __future__ import annotations

#: command name -> ("module:attribute" of the click command, its one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "arena": (
        "currigen.domains.navigation.cli.arena:arena",
        "Check, draw, list, repair, generate and export arena files.",
    ),
    "bench": (
        "currigen.domains.navigation.cli.bench:bench",
        "Measure simulator and optimizer speed.",
    ),
    "evaluate": (
        "currigen.domains.navigation.cli.evaluate:evaluate",
        "Evaluate a saved policy on arenas.",
    ),
    "policy": (
        "currigen.domains.navigation.cli.policy:policy",
        "Print a saved policy as a formula, LaTeX or Python.",
    ),
    "train": (
        "currigen.domains.navigation.cli.train:train",
        "Optimize one MAP-Elites stage on a bag of arenas.",
    ),
}
