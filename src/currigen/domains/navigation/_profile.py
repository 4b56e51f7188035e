"""Navigation's semantics profiles: whose reading of the method a run follows (design §8).

``paper`` follows the paper's text (design §3-§5b) and is the default. ``jgea`` follows the
authors' Java code, as ``docs/fidelity.md`` states point by point: jsdynsym's simulator and
JGEA's trees with the protected operators of the jar of 2026-01-11 (JGEA 15a32de1), and JGEA's
search (subtree mutation only, replacing every equal copy; a newcomer enters an occupied cell
only if strictly better; descriptors are the final offsets divided by the arena's extent, over
±0.25; the seeded warm start). ``jgea-jan29`` is ``jgea`` with the operators of 2026-01-29
(JGEA de5e0f4e: p÷(x, 0) = 1E9, plog(x <= 0) = -1E9, the ternary on x0 >= 0).

A profile is one of the plug-in's options (``optimizer.profile`` in a run's configuration), so
the curriculum loop passes it through without reading it. Results of two profiles are never
pooled: a run records its profile, and a campaign keeps its profiles apart.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

PAPER = "paper"
JGEA = "jgea"
JGEA_JAN29 = "jgea-jan29"


@dataclass(frozen=True)
class Profile:
    """One semantics profile.

    Attributes:
        name: ``paper``, ``jgea`` or ``jgea-jan29``.
        summary: One line on what it follows, for help texts and reports.
        operators: The JGEA jar whose protected operators the trees use (``"jan11"`` or
            ``"jan29"``); None for ``paper``.
    """

    name: str
    summary: str
    operators: str | None = None

    @property
    def is_jgea(self) -> bool:
        """Whether the run is the authors' code: their simulator and their search."""
        return self.operators is not None


PROFILES: dict[str, Profile] = {
    PAPER: Profile(PAPER, "the paper's text (design §3-§5b)"),
    JGEA: Profile(JGEA, "the authors' code: jsdynsym and JGEA, operators of 2026-01-11", "jan11"),
    JGEA_JAN29: Profile(
        JGEA_JAN29, "the authors' code, operators of 2026-01-29 (1E9, -1E9, x0 >= 0)", "jan29"
    ),
}

#: The profile of a run that names none (every run recorded before profiles existed).
DEFAULT_PROFILE = PAPER


def profile_named(name: Any) -> Profile:
    """The profile called ``name``.

    Raises:
        ValueError: an unknown name, listing the known ones.
    """
    profile = PROFILES.get(name) if isinstance(name, str) else None
    if profile is None:
        raise ValueError(
            f"unknown profile {str(name)[:40]!r}; choose one of {', '.join(PROFILES)} "
            f"({PAPER}: {PROFILES[PAPER].summary}; {JGEA}: {PROFILES[JGEA].summary})"
        )
    return profile


#: MAP-Elites settings of JGEA's MapElites as the authors ran it (``Solvers.mapElites``,
#: ``MapElites``, ``Archive.put``, ``Representation.seeded`` at JGEA 15a32de1).
JGEA_MAP_ELITES: dict[str, Any] = {
    "replace_on_tie": False,
    "warm_start": "seeded",
    "binning": "jgea",
}

#: The descriptors' domain in ``exp-files/winning.txt`` (f01742d8): ``min = -0.25; max = 0.25``.
JGEA_DESCRIPTOR_RANGE = (-0.25, 0.25)


def profile_defaults(profile: Profile) -> dict[str, Any]:
    """The plug-in options a profile sets unless the run sets them itself."""
    if not profile.is_jgea:
        return {}
    return {**JGEA_MAP_ELITES, "descriptor_range": JGEA_DESCRIPTOR_RANGE}


#: What input k means under the jgea profiles, as ``(name, range, meaning)`` (jsdynsym's
#: ``NavigationEnvironment`` and ``EnhancedInput``; ``docs/fidelity.md``, "Inputs").
JGEA_INPUTS: tuple[tuple[str, str, str], ...] = (
    ("x0", "[-1, 1]", "target distance, clipped to [0.02, 0.5] m"),
    ("x1", "[-1, 1]", "target angle fmod(atan2 - heading, 2 pi), over [-2 pi, 2 pi]"),
    ("x2..x6", "[-1, 1]", "rays at -1.57 .. 1.57 rad (y downward), clipped to [0.02, 0.5] m"),
    ("x7..x13", "[-20, 20]", "trends of x0..x6: (o - o_first) / (t - t_first) over 0.5 s"),
    ("x14..x20", "[-1, 1]", "means of x0..x6 over the last 0.5 s (5 or 6 samples)"),
)

#: How the output steers and what the protected operators give, per operator variant.
JGEA_CONVENTIONS = {
    "jan11": "p÷(x, 0) = 1; plog(x <= 0) = 0; ternary(c; a; b) = a when c > 0, else b.",
    "jan29": "p÷(x, 0) = 1E9; plog(x <= 0) = -1E9; ternary(c; a; b) = a when c >= 0, else b.",
}
JGEA_STEERING = (
    "y is the tree's output: left wheel 1 + 2 min(0, tanh y), right wheel 1 - 2 max(0, tanh y); "
    "NaN stops the robot. The first observation the tree sees is all zeros."
)


def profile_record(name: str) -> dict[str, str]:
    """What a record (a policy file, a train result) says of its profile: nothing for the
    default, so that the default's records stay as they were before profiles existed."""
    return {} if name == DEFAULT_PROFILE else {"profile": name}


def policy_record(name: str, tree: Any) -> dict[str, str]:
    """What a policy file of profile ``name`` says besides the tree: nothing for the default;
    otherwise the profile, and the tree in JGEA's syntax as its ``formula`` (the paper's
    formula would name the paper's inputs, which are not this profile's)."""
    if name == DEFAULT_PROFILE:
        return {}
    from currigen.gp._jgea_syntax import to_jgea_string

    return {"profile": name, "formula": to_jgea_string(tree)}


def profile_of(options: dict[str, Any] | None) -> str:
    """The profile name a run's plug-in options give (the default when they name none)."""
    return str((options or {}).get("profile", DEFAULT_PROFILE))


__all__ = [
    "DEFAULT_PROFILE",
    "JGEA",
    "JGEA_CONVENTIONS",
    "JGEA_INPUTS",
    "JGEA_STEERING",
    "JGEA_JAN29",
    "PAPER",
    "PROFILES",
    "Profile",
    "profile_defaults",
    "profile_named",
    "policy_record",
    "profile_of",
    "profile_record",
]
