"""A second, tiny domain that proves the loop knows nothing about navigation.

"Guess a number": a case is an integer target in 0..100, written as its decimal text. A policy
is one real number x; its quality on a case is ``|x - target| / 100`` (lower is better). The
optimizer is a seeded (1 + lambda) search over x with an archive of the best guesses.
"""

from __future__ import annotations

import json
import re
import struct
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from currigen.curriculum import (
    Assessment,
    CaseError,
    CaseProblem,
    CaseScore,
    DomainDescription,
    DomainPlugin,
    ProbeResult,
    Progression,
    QualityScale,
    StageMetrics,
    StageOutcome,
)

SECRET_TESTS = (17, 63, 88)  # held-out targets; the teacher must never see them


@dataclass(frozen=True)
class NumberCase:
    name: str
    target: int


def tiny_png(payload: bytes) -> bytes:
    """A valid 1x1 PNG whose text chunk carries ``payload`` (so content hashes differ)."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0)
    pixels = zlib.compress(b"\x00\x80")
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"tEXt", b"c\x00" + payload)
        + chunk(b"IDAT", pixels)
        + chunk(b"IEND", b"")
    )


class NumberDomain:
    name = "number"
    case_key = "number"

    def describe(self) -> DomainDescription:
        return DomainDescription(
            name="number",
            case_key="number",
            case_noun="target number",
            task="A policy guesses one number; it should be close to every target in the bag.",
            quality="|guess - target| / 100",
            scale=QualityScale(unit="fraction", optimal_below=0.01, solid_below=0.05),
            case_format="an integer from 0 to 100 written in decimal",
            constraints=("0 <= number <= 100",),
            advice=("vary the targets",),
            example="42",
        )

    def parse_case(self, text: str, *, name: str) -> NumberCase:
        text = text.strip()
        if not re.fullmatch(r"\d{1,3}", text) or int(text) > 100:
            raise CaseError(
                [CaseProblem("not-a-number", f"{text!r} is not an integer in 0..100; write one")]
            )
        return NumberCase(name, int(text))

    def case_text(self, case: NumberCase) -> str:
        return str(case.target)

    def repair_case(self, text: str, *, name: str):
        digits = re.findall(r"\d+", text)
        if not digits:
            raise CaseError([CaseProblem("no-digits", "no digits to repair from")])
        value = min(100, int(digits[0]))
        return NumberCase(name, value), (f"read {value} from {text!r}",)

    def random_case(self, rng: np.random.Generator, *, name: str) -> NumberCase:
        return NumberCase(name, int(rng.integers(0, 101)))

    def mutate_case(self, case: NumberCase, rng: np.random.Generator, *, name: str):
        step = int(rng.integers(1, 11)) * (1 if rng.random() < 0.5 else -1)
        return NumberCase(name, int(np.clip(case.target + step, 0, 100)))

    def load_cases(self, spec: str) -> list[NumberCase]:
        if spec == "builtin:test":
            return [NumberCase(f"secret{i}", t) for i, t in enumerate(SECRET_TESTS)]
        lines = Path(spec).read_text().split()
        return [self.parse_case(t, name=f"f{i}") for i, t in enumerate(lines)]

    def render_cases(self, cases: Sequence[NumberCase], *, titles=None) -> bytes:
        return tiny_png(",".join(str(c.target) for c in cases).encode())


@dataclass(frozen=True)
class NumberState:
    elites: tuple[float, ...]  # best first
    progression: dict
    quality: tuple[float, ...]


def _quality(x: np.ndarray, cases: Sequence[NumberCase]) -> np.ndarray:
    targets = np.array([c.target for c in cases], dtype=float)
    return np.abs(np.asarray(x, dtype=float)[:, None] - targets[None, :]) / 100.0


class NumberOptimizer:
    def run_stage(self, cases, *, case_names, evaluations, seed, warm_start, on_progress=None):
        rng = np.random.default_rng(seed)
        pool = list(warm_start.elites) if warm_start is not None else []
        pool += list(rng.uniform(0, 100, size=max(1, 10 - len(pool))))
        used, history, best = 0, [], None
        while used < evaluations:
            batch = np.array(pool[: evaluations - used])
            scores = _quality(batch, cases).mean(axis=1)
            used += len(batch)
            ranked = sorted(zip(scores.tolist(), batch.tolist(), strict=True))[:8]
            if best is not None:
                ranked = sorted(set(ranked) | set(best))[:8]
            best = ranked
            q = _quality(np.array([best[0][1]]), cases)[0]
            history.append((used, q.tolist()))
            if on_progress:
                on_progress(used, q.tolist())
            pool = [x + rng.normal(0, 5) for _, x in best for _ in range(2)]
        elites = tuple(x for _, x in best)
        q = _quality(np.array([elites[0]]), cases)[0]
        quality = np.array([h[1] for h in history])
        prog = Progression(
            evaluations=np.array([h[0] for h in history]),
            fitness=quality,
            quality=quality,
            best_fitness=quality.mean(axis=1),
            archive_size=np.full(len(history), len(elites)),
        )
        state = NumberState(elites, {}, tuple(q.tolist()))
        return StageOutcome(evaluations=used, state=(state, prog))

    def save_state(self, outcome: StageOutcome, folder: Path) -> None:
        folder.mkdir(parents=True, exist_ok=True)
        state, p = outcome.state
        (folder / "archive.json").write_text(json.dumps({"elites": list(state.elites)}))
        (folder / "best.json").write_text(json.dumps({"x": state.elites[0]}))
        (folder / "progression.json").write_text(
            json.dumps({"evaluations": p.evaluations.tolist(), "quality": p.quality.tolist()})
        )

    def load_state(self, folder: Path) -> NumberState:
        elites = tuple(json.loads((folder / "archive.json").read_text())["elites"])
        prog = json.loads((folder / "progression.json").read_text())
        return NumberState(elites, prog, ())

    def save_best(self, state: NumberState, path: Path) -> None:
        path.write_text(json.dumps({"x": state.elites[0]}))

    def render_progression(self, state: NumberState, case_names) -> bytes:
        return tiny_png(json.dumps([state.progression, list(case_names)]).encode())

    def render_behaviour(self, state: NumberState, cases, case_names) -> bytes:
        return tiny_png(f"{state.elites[0]}:{[c.target for c in cases]}".encode())

    def probe(self, state: NumberState, *, top_k: int = 8):
        elites = np.array(state.elites[:top_k])

        def score(cases) -> ProbeResult:
            q = _quality(elites, cases)
            return ProbeResult(best=q[0], elites=q)

        return score


class NumberAssessor:
    def __init__(self, test_cases: Sequence[NumberCase]):
        self._test = list(test_cases)

    def assess(self, state: NumberState, cases, case_names, *, picture=True) -> Assessment:
        train = _quality(np.array([state.elites[0]]), cases)[0]
        test = _quality(np.array([state.elites[0]]), self._test)[0]
        archive_test = _quality(np.array(state.elites), self._test).mean(axis=1).min()

        def rows(names, q):
            return [
                CaseScore(name=n, fitness=float(v), quality=float(v), solved=bool(v < 0.01))
                for n, v in zip(names, q, strict=True)
            ]

        metrics = StageMetrics(
            f_train=float(train.mean()),
            f_test=float(test.mean()),
            archive_best_test=float(archive_test),
            quality_mean=float(train.mean()),
            train=rows(case_names, train),
            test=rows([c.name for c in self._test], test),
        )
        return Assessment(metrics=metrics, test_png=tiny_png(b"test") if picture else None)


def number_plugin(test_spec: str = "builtin:test", options=None) -> DomainPlugin:
    domain = NumberDomain()
    return DomainPlugin(domain, NumberOptimizer(), NumberAssessor(domain.load_cases(test_spec)))
