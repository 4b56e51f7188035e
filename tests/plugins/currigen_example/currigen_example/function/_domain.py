"""Target curves as the cases of the loop: text, checks, repair, generators, pictures."""

import io
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from currigen.curriculum import CaseError, CaseProblem, DomainDescription, QualityScale

MAX_TERMS, LIMIT = 4, 2.0
X = np.linspace(-1.0, 1.0, 21)  # where a curve is compared, (21,)
HELD_OUT = {"line": (0.5, -1.0), "bowl": (-0.5, 0.0, 1.5), "wave": (0.0, 1.5, 0.0, -1.5)}


@dataclass(frozen=True)
class Curve:
    """``y(x) = sum_k coefficients[k] x^k``."""

    name: str
    coefficients: tuple[float, ...]

    def values(self) -> np.ndarray:
        """``(21,)`` y at the comparison points."""
        return sum(c * X**k for k, c in enumerate(self.coefficients))


def _numbers(text: str) -> list[str]:
    return re.findall(r"[-+]?\d+(?:\.\d+)?", text)


class FunctionDomain:
    name = "function"
    case_key = "coefficients"

    def describe(self) -> DomainDescription:
        return DomainDescription(
            name=self.name,
            case_key=self.case_key,
            case_noun="target curve",
            task="A formula of x must follow every target curve on x in [-1, 1].",
            quality="Mean absolute gap between the formula and the curve (lower is better).",
            scale=QualityScale(unit="y units", optimal_below=0.05, solid_below=0.2),
            case_format="Coefficients c0, c1, ... of c0 + c1 x + c2 x^2 + c3 x^3, comma separated.",
            constraints=(f"1 to {MAX_TERMS} numbers", f"each between -{LIMIT:g} and {LIMIT:g}"),
            advice=("start flat, then add slope and curvature",),
            example="0.5, 1",
        )

    def parse_case(self, text: str, *, name: str) -> Curve:
        parts = [p.strip() for p in text.split(",") if p.strip()]
        problems = []
        if not 1 <= len(parts) <= MAX_TERMS:
            problems.append(CaseProblem("terms", f"give 1 to {MAX_TERMS} coefficients"))
        values = []
        for i, part in enumerate(parts):
            try:
                value = float(part)
            except ValueError:
                problems.append(CaseProblem("number", f"{part!r} is not a number", f"term {i}"))
                continue
            if not -LIMIT <= value <= LIMIT:
                problems.append(CaseProblem("range", f"{value} is outside ±{LIMIT:g}", f"term {i}"))
            values.append(value)
        if problems:
            raise CaseError(problems)
        return Curve(name, tuple(values))

    def case_text(self, case: Curve) -> str:
        return ", ".join(f"{c:g}" for c in case.coefficients)

    def repair_case(self, text: str, *, name: str):
        numbers = [float(n) for n in _numbers(text)][:MAX_TERMS]
        if not numbers:
            raise CaseError([CaseProblem("empty", "no number to repair from")])
        fixed = tuple(float(np.clip(n, -LIMIT, LIMIT)) for n in numbers)
        return Curve(name, fixed), (f"kept {len(fixed)} coefficient(s) within ±{LIMIT:g}",)

    def random_case(self, rng: np.random.Generator, *, name: str) -> Curve:
        terms = int(rng.integers(1, MAX_TERMS + 1))
        return Curve(name, tuple(float(v) for v in rng.integers(-4, 5, terms) / 2))

    def mutate_case(self, case: Curve, rng: np.random.Generator, *, name: str) -> Curve:
        values = list(case.coefficients) + [0.0] * (MAX_TERMS - len(case.coefficients))
        k = int(rng.integers(MAX_TERMS))
        values[k] = float(np.clip(values[k] + rng.choice([-0.5, 0.5]), -LIMIT, LIMIT))
        return Curve(name, tuple(values))

    def load_cases(self, spec: str) -> list[Curve]:
        if spec == "builtin:test":
            return [Curve(n, c) for n, c in HELD_OUT.items()]
        lines = Path(spec).read_text(encoding="utf-8").splitlines()
        rows = [ln.split(None, 1) for ln in lines if ln.strip() and not ln.startswith("#")]
        return [self.parse_case(text, name=name) for name, text in rows]

    def render_cases(self, cases: Sequence[Curve], *, titles=None) -> bytes:
        return draw_curves([c.values() for c in cases])


def draw_curves(curves: Sequence[np.ndarray], *, size: int = 160) -> bytes:
    """One small panel per ``(21,)`` curve (y in [-4, 4]), as PNG bytes."""
    image = Image.new("RGB", (size * max(len(curves), 1), size), "white")
    pen = ImageDraw.Draw(image)
    for i, y in enumerate(curves):
        ys = np.clip(np.nan_to_num(np.asarray(y, float)), -4, 4)
        points = [
            (i * size + k * (size - 1) / 20, (4 - v) * (size - 1) / 8) for k, v in enumerate(ys)
        ]
        pen.line(points, fill=(0, 114, 178), width=2)
    buffer = io.BytesIO()
    image.save(buffer, "PNG")
    return buffer.getvalue()
