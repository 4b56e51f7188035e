"""What the 21 controller inputs of a formula mean (design §3, ``docs/inputs.md``).

A policy reads 7 sensor values, each normalized to [-1, 1], plus the trend and the mean of each
over the last steps. This module is the one place that explains them; ``currigen policy show``,
the report and ``docs/inputs.md`` all print from it (a test keeps the page equal to
:func:`glossary_markdown`). :data:`NAVIGATION_INPUTS` hands their names, symbols and ranges to
the domain-neutral formula code of :mod:`currigen.gp`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from currigen.gp import N_INPUTS, InputSpace


@dataclass(frozen=True)
class InputInfo:
    """One controller input.

    Attributes:
        index: Position in the input vector (0..20).
        name: Name in text formulas (``m_ray_p90``).
        latex: Symbol in LaTeX formulas (``\\bar{r}_{+90}``).
        kind: ``"reading"``, ``"trend"`` or ``"mean"``.
        meaning: One sentence for people.
        low, high: The range the controller can feed in.
    """

    index: int
    name: str
    latex: str
    kind: str
    meaning: str
    low: float
    high: float

    @property
    def range_text(self) -> str:
        return f"[{self.low:g}, {self.high:g}]"


# (name, LaTeX symbol, what the reading measures), in sensor order
_READINGS = (
    ("ray_m90", "r_{-90}", "wall distance along the ray at -90° (right)"),
    ("ray_m45", "r_{-45}", "wall distance along the ray at -45° (front right)"),
    ("ray_0", "r_{0}", "wall distance along the ray straight ahead"),
    ("ray_p45", "r_{+45}", "wall distance along the ray at +45° (front left)"),
    ("ray_p90", "r_{+90}", "wall distance along the ray at +90° (left)"),
    ("target_dist", "d_{t}", "distance to the target"),
    ("target_angle", r"\theta_{t}", "angle from the heading to the target"),
)


def _build() -> tuple[InputInfo, ...]:
    out = []
    for suffix, symbol, text in _READINGS:
        out.append(InputInfo(len(out), suffix, symbol, "reading", f"{text}, now", -1.0, 1.0))
    for suffix, symbol, _ in _READINGS:
        meaning = f"trend of {suffix}: now minus 4 steps (0.4 s) ago"
        latex = rf"\Delta {symbol}"
        out.append(InputInfo(len(out), "d_" + suffix, latex, "trend", meaning, -2.0, 2.0))
    for suffix, symbol, _ in _READINGS:
        base, _, sub = symbol.partition("_")
        meaning = f"mean of {suffix} over the last 5 steps (0.5 s)"
        latex = rf"\bar{{{base}}}_{sub}"
        out.append(InputInfo(len(out), "m_" + suffix, latex, "mean", meaning, -1.0, 1.0))
    assert len(out) == N_INPUTS  # the kernel feeds currigen.gp.N_INPUTS values
    return tuple(out)


#: How the 7 readings are scaled to [-1, 1] (design §3).
SCALES = (
    "Rays and target_dist: -1 at 0 m, 0 at 0.25 m, +1 at 0.5 m or more (capped).",
    "target_angle: angle / 180°, 0 ahead, +0.5 to the left, -0.5 to the right, -1 behind.",
)

#: The 21 inputs in input order.
INPUTS: tuple[InputInfo, ...] = _build()

#: Name of every input, in input order (the names of formulas and policy files).
INPUT_NAMES: tuple[str, ...] = tuple(info.name for info in INPUTS)

#: LaTeX symbol of every input, in input order.
LATEX_NAMES: tuple[str, ...] = tuple(info.latex for info in INPUTS)

# Rays and the target distance are capped, then scaled with exact arithmetic, so they never
# leave [-1, 1] (nor their trends [-2, 2]); the wrapped target angle can round an ulp past
# +-pi, so the bounds of the three angle inputs get this relative margin.
_ANGLE_MARGIN = 1e-9


def _widened(info: InputInfo) -> tuple[float, float]:
    m = _ANGLE_MARGIN if info.name.endswith("target_angle") else 0.0
    return info.low * (1 + m), info.high * (1 + m)


#: The inputs as :mod:`currigen.gp` prints and simplifies them: names, symbols and the bounds
#: (with the angle margin) that the ``in-range`` input domain assumes.
NAVIGATION_INPUTS = InputSpace(
    names=INPUT_NAMES,
    latex=LATEX_NAMES,
    low=tuple(_widened(info)[0] for info in INPUTS),
    high=tuple(_widened(info)[1] for info in INPUTS),
    summary="the 21 controller inputs",
    order="docs/inputs.md",
)

#: How to read a formula's operators and its output; printed under every formula.
CONVENTIONS = (
    "a' is the tree output: 0 drives straight at full speed, a' > 0 turns right (clockwise), "
    "a' < 0 turns left, |a'| >= 3 nearly spins in place (wheels follow tanh a').",
    "Protected operators: every division x/y is 1 where y = 0; log(x) is 0 where x <= 0; "
    "sign(u) is -1, 0 or 1; (a if c > 0 else b) is the ternary c ? a : b.",
)


def input_glossary(used: Iterable[str] | None = None) -> tuple[InputInfo, ...]:
    """The inputs, in input order; only those named in ``used`` when it is given."""
    if used is None:
        return INPUTS
    wanted = set(used)
    unknown = wanted - set(INPUT_NAMES)
    if unknown:
        raise ValueError(
            f"unknown input names {sorted(unknown)}; the inputs are {', '.join(INPUT_NAMES)}"
        )
    return tuple(info for info in INPUTS if info.name in wanted)


def glossary_lines(used: Iterable[str] | None = None) -> list[str]:
    """One aligned line per input: name, range, meaning."""
    infos = input_glossary(used)
    width = max((len(info.name) for info in infos), default=0)
    return [f"{info.name:<{width}}  {info.range_text:<8}  {info.meaning}" for info in infos]


def glossary_markdown() -> str:
    """The glossary as a Markdown table (the body of ``docs/inputs.md``)."""
    rows = [
        "| # | name | LaTeX | range | meaning |",
        "|---:|---|---|---|---|",
    ]
    for info in INPUTS:
        rows.append(
            f"| {info.index} | `{info.name}` | ${info.latex}$ | {info.range_text} | "
            f"{info.meaning} |"
        )
    return "\n".join(rows) + "\n"
