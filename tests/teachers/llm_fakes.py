"""Shared pieces of the LLM-teacher tests: canned answers, provider settings, a fast optimizer.

The fast plug-in pairs the real navigation *domain* (so grids are parsed, rejected and repaired
for real) with a stand-in optimizer whose quality numbers are a pure function of the arenas, so
a whole run takes milliseconds and the fault tests can afford one run each.
"""

from __future__ import annotations

import hashlib
import json
import os
import struct
import zlib
from pathlib import Path

import numpy as np

from currigen.curriculum import (
    Assessment,
    CaseScore,
    DomainPlugin,
    ProbeResult,
    RunConfig,
    StageMetrics,
    StageOutcome,
)
from currigen.domains.navigation import NavigationDomain
from currigen.domains.navigation.arena import load_builtin

KEY_ENV = "CURRIGEN_TEST_KEY"
# currigen selftest plants a fresh key of its own and searches every file and log for it.
SECRET = os.environ.get("CURRIGEN_SELFTEST_SECRET", "sk-test-SECRET123")

GRIDS = [a.grid for a in load_builtin("expert")]


def answer(grid: str, understood: str = "Read it.", reasoning: str = "Next skill.") -> str:
    """A well-formed teacher answer."""
    return json.dumps({"grid": grid, "understood": understood, "reasoning": reasoning})


def rows_of(grid: str) -> list[str]:
    return grid.split("|")


def with_short_rows(grid: str, *rows: int) -> str:
    """``grid`` with one character dropped from each of ``rows``."""
    out = rows_of(grid)
    for r in rows:
        out[r] = out[r][1:]
    return "|".join(out)


def with_cell(grid: str, row: int, col: int, char: str) -> str:
    out = [list(r) for r in rows_of(grid)]
    out[row][col] = char
    return "|".join("".join(r) for r in out)


def walled_in_target(grid: str = GRIDS[0]) -> str:
    """A grid whose target is boxed in by walls (no path from the start)."""
    out = [list(r) for r in rows_of(grid)]
    (tr, tc) = next((r, c) for r, row in enumerate(out) for c, ch in enumerate(row) if ch == "t")
    for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        r, c = tr + dr, tc + dc
        if 0 <= r < 15 and 0 <= c < 15:
            out[r][c] = "w"
    return "|".join("".join(r) for r in out)


def provider(fake, name: str = "openai", **overrides) -> dict:
    """Provider settings for the fake server: short timeout, quick retries."""
    base = fake.openai_base_url if name == "openai" else fake.anthropic_base_url
    settings = {
        "provider": name,
        "model": "fake-model",
        "base_url": base,
        "api_key_env": KEY_ENV,
        "timeout_s": 2.0,
        "max_retries": 2,
        "backoff_base_s": 0.01,
        "backoff_max_s": 0.05,
    }
    settings.update(overrides)
    return settings


def config(fake, *, name="openai", feedback="npb", stages=3, teacher="llm", **kw) -> RunConfig:
    prov = kw.pop("provider_overrides", {})
    return RunConfig(
        teacher=teacher,
        feedback=feedback,
        provider=provider(fake, name, **prov),
        stages=stages,
        evaluations=10,
        seed=5,
        **kw,
    )


# What a request put on the wire ------------------------------------------------------------
def user_texts(request) -> list[str]:
    """Texts of the user turns of one recorded request (either wire format)."""
    out = []
    for m in request.body["messages"]:
        if m["role"] != "user":
            continue
        content = m["content"]
        if isinstance(content, str):
            out.append(content)
        else:
            out.append("".join(p.get("text", "") for p in content if p.get("type") == "text"))
    return out


def image_counts(request) -> list[int]:
    """Images attached to each message of one recorded request (either wire format)."""
    counts = []
    for m in request.body["messages"]:
        content = m["content"]
        parts = content if isinstance(content, list) else []
        counts.append(sum(p.get("type") in ("image", "image_url") for p in parts))
    return counts


# A fast stand-in optimizer over real arenas ---------------------------------------------------
def _png(payload: bytes) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"tEXt", b"c\x00" + payload)
        + chunk(b"IDAT", zlib.compress(b"\x00\x80"))
        + chunk(b"IEND", b"")
    )


def _quality(grid: str, stage_seed: int) -> float:
    digest = hashlib.sha256(f"{grid}:{stage_seed}".encode()).digest()
    return int.from_bytes(digest[:4], "big") % 5000 / 10000.0


class StubOptimizer:
    """Quality of case i after a stage is a hash of its grid and the stage seed."""

    def run_stage(self, cases, *, case_names, evaluations, seed, warm_start, on_progress=None):
        q = [_quality(c.grid, seed) for c in cases]
        return StageOutcome(evaluations=evaluations, state={"quality": q, "seed": seed})

    def save_state(self, outcome, folder: Path) -> None:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "state.json").write_text(json.dumps(outcome.state))

    def load_state(self, folder: Path):
        return json.loads((folder / "state.json").read_text())

    def save_best(self, state, path: Path) -> None:
        path.write_text(json.dumps({"stub": state["seed"]}))

    def best_json(self, state):
        return {"stub": state["seed"]}

    def render_progression(self, state, case_names) -> bytes:
        return _png(f"progression:{state['seed']}:{list(case_names)}".encode())

    def render_behaviour(self, state, cases, case_names) -> bytes:
        return _png(f"behaviour:{state['seed']}:{[c.grid for c in cases]}".encode())

    def probe(self, state, *, top_k: int = 8):
        def score(cases):
            return ProbeResult(best=np.zeros(len(cases)), elites=np.zeros((1, len(cases))))

        return score


class StubAssessor:
    def assess(self, state, cases, case_names, *, picture=True) -> Assessment:
        rows = [
            CaseScore(name=n, fitness=q, quality=q, solved=q < 0.05)
            for n, q in zip(case_names, state["quality"], strict=True)
        ]
        mean = float(np.mean(state["quality"]))
        metrics = StageMetrics(
            f_train=mean,
            f_test=None,
            archive_best_test=None,
            quality_mean=mean,
            train=rows,
            test=[],
        )
        return Assessment(metrics=metrics, test_png=None)


def fast_plugin() -> DomainPlugin:
    """The navigation domain with the stand-in optimizer and assessor."""
    return DomainPlugin(NavigationDomain(), StubOptimizer(), StubAssessor())
