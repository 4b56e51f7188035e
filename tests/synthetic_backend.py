"""A test-only campaign backend: made-up run directories in the documented format.

The campaign runner, the tidy tables, the statistics, the figures and the report only *read* run
directories. This module writes realistic-looking ones in milliseconds (summary, transcript,
images, per-stage files, archive) with invented numbers, so those parts can be tested on their
own. It lives with the tests because its numbers are fabricated: nothing a user can run reaches
it. A test selects it with ``run_campaign(..., backend="synthetic_backend")``; every run it
writes records ``backend = "synthetic (tests)"`` in ``config.json``, so neither a real campaign
nor ``currigen resume`` will ever take such a run for a real one. The metrics depend only on the
config (seed, teacher, feedback, administration), so any executor gives the same files.

Test-only config keys: ``synthetic_fail_at`` (raise after that many stages, leaving a run that
``resume`` can finish) and ``synthetic_error`` (always raise).
"""

from __future__ import annotations

import hashlib
import io
import json
import zlib
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image

from currigen import __version__
from currigen.curriculum import RUN_FORMAT

#: What this backend records as the ``backend`` of its campaigns and runs.
NAME = "synthetic (tests)"

TEST_ARENAS = ("open", "wall", "u_trap", "corridor", "maze", "rooms")
_QUALITY = {"expert": 0.14, "procedural": 0.16, "random": 0.34, "llm-static": 0.24}
_FEEDBACK_QUALITY = {"n": 0.26, "np": 0.2, "npb": 0.19, None: 0.22}
_FIELDS = ("feedback", "stages", "evaluations", "seed", "administration")


def png_bytes(rgb: np.ndarray) -> bytes:
    """Encode a ``(H, W, 3)`` uint8 array as PNG with Pillow (fast; no figure needed)."""
    buffer = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb, dtype=np.uint8), "RGB").save(buffer, "PNG")
    return buffer.getvalue()


def random_grid(rng: np.random.Generator) -> str:
    """A 15x15 grid string with some walls, one start and one target (not checked solvable)."""
    cells = np.where(rng.random((15, 15)) < 0.15, "w", "e")
    s, t = rng.choice(225, size=2, replace=False)
    cells[s // 15, s % 15], cells[t // 15, t % 15] = "s", "t"
    return "|".join("".join(row) for row in cells)


def draw_grid(grid: str, rng: np.random.Generator, *, cell: int = 8) -> np.ndarray:
    """A ``(15*cell, 15*cell, 3)`` picture of a grid with a wandering trajectory."""
    colours = {"w": (40, 40, 40), "e": (245, 245, 245), "s": (0, 114, 178), "t": (213, 94, 0)}
    rows = grid.split("|")
    img = np.array([[colours[c] for c in row] for row in rows], dtype=np.uint8)
    img = img.repeat(cell, 0).repeat(cell, 1)
    pos = np.array(divmod(grid.replace("|", "").index("s"), 15), float) * cell + cell / 2
    for _ in range(60):  # a trajectory-like polyline, to look like the real behaviour images
        pos = np.clip(pos + rng.normal(0, 2.0, 2), 0, 15 * cell - 1)
        img[int(pos[0]), int(pos[1])] = (0, 158, 115)
    return img


class _Writer:
    def __init__(self, out: Path) -> None:
        self.out = out
        self.seq = 0
        (out / "images").mkdir(parents=True, exist_ok=True)
        (out / "stages").mkdir(exist_ok=True)

    def image(self, rgb: np.ndarray) -> str:
        data = png_bytes(rgb)
        rel = f"images/{hashlib.sha256(data).hexdigest()}.png"
        (self.out / rel).write_bytes(data)
        return rel

    def message(self, stage: int, role: str, kind: str, text: str, images=(), usage=None) -> None:
        record = {
            "seq": self.seq,
            "stage": stage,
            "role": role,
            "kind": kind,
            "text": text,
            "images": list(images),
            "usage": usage,
            "attempt": 1,
            "time": f"2026-01-01T00:{self.seq // 60:02d}:{self.seq % 60:02d}Z",
        }
        with (self.out / "transcript.jsonl").open("a", encoding="utf-8") as f:
            f.write(json.dumps(record) + "\n")
        self.seq += 1


def _level(config: dict[str, Any]) -> float:
    teacher = str(config.get("teacher", "expert")).split(":", 1)[0]
    if teacher == "llm":
        return _FEEDBACK_QUALITY.get(config.get("feedback"), 0.22)
    base = _QUALITY.get(teacher, 0.2)
    return base - 0.02 if config.get("administration") == "batch" else base


def _cases(config: dict[str, Any], rng: np.random.Generator) -> list[str]:
    teacher = str(config.get("teacher", "expert"))
    if teacher.startswith("file:"):
        lines = Path(teacher[5:]).read_text(encoding="utf-8").splitlines()
        return [ln.split()[-1] for ln in lines if ln.strip() and not ln.startswith("#")]
    return [random_grid(rng) for _ in range(int(config.get("stages", 8)))]


def _metrics(level: float, k: int, n: int, cases: list[str], rng: np.random.Generator) -> dict:
    frac = k / n
    f_test = float(level + 0.3 * (1 - frac) + rng.normal(0, 0.03))
    f_train = float(0.6 * level * frac + abs(rng.normal(0, 0.02)))
    train = [
        {
            "name": f"s{i}",
            "fitness": f_train,
            "quality": 0.9 * f_train,
            "solved": f_train < 0.05,
            "extras": {"final_distance": 0.9 * f_train},
        }
        for i in range(len(cases))
    ]
    d = np.abs(rng.normal(f_test, 0.1, len(TEST_ARENAS)))
    test = [
        {
            "name": name,
            "fitness": float(x),
            "quality": float(0.9 * x),
            "solved": bool(x < 0.1),
            "extras": {"final_distance": float(0.9 * x)},
        }
        for name, x in zip(TEST_ARENAS, d, strict=True)
    ]
    archive_best = float(f_test - abs(rng.normal(0.06, 0.02)))
    return {
        "f_train": f_train,
        "f_test": f_test,
        "archive_best_test": archive_best,
        "f_val": float(f_train + abs(rng.normal(0.1, 0.02))),
        "f_val_test": float(archive_best + abs(rng.normal(0.04, 0.02))),
        "quality_mean": 0.9 * f_train,
        "train": train,
        "test": test,
    }


#: On a test set whose label holds "wide", these teachers do this much worse (a made-up shift,
#: so that a pair's verdict flips between sets).
_WIDE_SHIFT = {"expert": 0.35, "procedural": -0.1}


def _several_sets(metrics: dict, config: dict, k: int, n: int, rng) -> dict:
    """``metrics`` with one set per spec of ``config["test_cases"]`` (pooled at the top)."""
    from currigen.curriculum import set_label

    teacher = str(config.get("teacher", "expert")).split(":", 1)[0]
    sets, cases = [], []
    for spec in config["test_cases"]:
        label = set_label(spec)
        shift = _WIDE_SHIFT.get(teacher, 0.0) if "wide" in label else 0.0
        part = _metrics(_level(config) + shift, k, n, [], rng)
        for c in part["test"]:
            c["name"] = f"{label}/{c['name']}"
        cases += part["test"]
        keys = ("f_test", "archive_best_test", "f_val_test")
        sets.append(
            {
                "name": label,
                "cases": [c["name"] for c in part["test"]],
                **{key: part[key] for key in keys},
            }
        )
    pooled = {
        key: float(np.mean([x[key] for x in sets]))
        for key in ("f_test", "archive_best_test", "f_val_test")
    }
    return {**metrics, **pooled, "test": cases, "test_sets": sets}


def start(config: dict[str, Any], out_dir: Path, *, hostile_text: bool = False) -> None:
    """Write a complete synthetic run into ``out_dir`` (campaign backend entry point).

    Args:
        config: ``RunConfig``-like fields; see the module docstring for test-only keys.
        out_dir: The run directory.
        hostile_text: Put HTML/script in the teacher's text, to test escaping.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    provenance = {"format": RUN_FORMAT, "currigen_version": __version__, "backend": NAME}
    document = {**provenance, **config}
    (out_dir / "config.json").write_text(json.dumps(document, indent=2), encoding="utf-8")
    _continue(config, out_dir, hostile_text=hostile_text)


def resume(out_dir: Path) -> None:
    """Finish an interrupted synthetic run (campaign backend entry point)."""
    document = json.loads((out_dir / "config.json").read_text(encoding="utf-8"))
    config = {k: v for k, v in document.items() if k not in ("format", "currigen_version")}
    if config.pop("backend", None) != NAME:
        raise RuntimeError(f"{out_dir} was not written by the synthetic backend; not resuming it")
    config.pop("synthetic_fail_at", None)
    _continue(config, out_dir, hostile_text=False)


def _continue(config: dict[str, Any], out: Path, *, hostile_text: bool) -> None:
    if config.get("synthetic_error"):
        raise RuntimeError(str(config["synthetic_error"]))
    seed = int(config.get("seed", 0))
    # The teacher's name, not its argument: a file: path differs between campaign directories.
    teacher = str(config.get("teacher", "")).split(":", 1)[0]
    key = json.dumps([teacher, *(config.get(f) for f in _FIELDS)], default=str).encode()
    rng = np.random.default_rng([seed, zlib.crc32(key)])
    batch = config.get("administration") == "batch"
    cases = _cases(config, rng)
    evals = int(config.get("batch_evaluations" if batch else "evaluations", 1000))
    fail_at = config.get("synthetic_fail_at")
    # The transcript is rewritten in full, so a resumed run ends with the same files.
    (out / "transcript.jsonl").unlink(missing_ok=True)
    w = _Writer(out)
    w.message(0, "user", "context", "You design training arenas. Reply with JSON.")
    stages, n = [], 1 if batch else len(cases)
    for k in range(1, n + 1):
        bag = cases if batch else cases[:k]
        understood = (
            "The robot <b>reaches</b> most targets & fails in U-traps."
            if hostile_text
            else f"Stage {k}: the policy reaches the target on most cases."
        )
        reasoning = (
            "<script>alert('x')</script> add a longer wall"
            if hostile_text
            else "Add a wall between start and target to force a detour."
        )
        usage = {"input_tokens": 1200 * k, "output_tokens": 300, "cost_usd": 0.01 * k}
        # A transcript entry's stage is the last completed one: case k is answered at k - 1.
        w.message(
            k - 1,
            "assistant",
            "response",
            json.dumps({"grid": bag[-1], "understood": understood, "reasoning": reasoning}),
            usage=usage,
        )
        metrics = _metrics(_level(config), k, n, bag, rng)
        if not isinstance(config.get("test_cases", ""), str):
            metrics = _several_sets(metrics, config, k, n, rng)
        sdir = out / "stages" / f"stage_{k:02d}"
        sdir.mkdir(parents=True, exist_ok=True)
        imgs = {name: draw_grid(bag[-1], rng) for name in ("progression", "behaviour", "test")}
        for name, img in imgs.items():
            (sdir / f"{name}.png").write_bytes(png_bytes(img))
        elites = [
            {
                "descriptors": rng.uniform(-0.5, 0.5, 2).round(4).tolist(),
                "fitness": float(rng.uniform(metrics["f_train"], 0.6)),
            }
            for _ in range(40)
        ]
        archive = {"format": "currigen-archive/2", "bins": [10, 10],
                   "descriptor_ranges": [[-0.5, 0.5], [-0.5, 0.5]], "elites": elites}  # fmt: skip
        (sdir / "archive.json").write_text(json.dumps(archive), encoding="utf-8")
        (sdir / "metrics.json").write_text(json.dumps(metrics), encoding="utf-8")
        if k < n:
            sent = [w.image(imgs["progression"]), w.image(imgs["behaviour"])]
            w.message(k, "user", "feedback", f"Stage {k} done. Quality per case: ...", sent)
        stages.append(
            {
                "stage": k,
                "case_name": f"s{k - 1}",
                "case": bag[-1],
                "understood": understood,
                "reasoning": reasoning,
                "source": "teacher",
                "metrics": metrics,
                "evaluations": evals,
                "wall_time_s": 1.0 + k,
                "usage": usage,
                "images": {name: f"stages/stage_{k:02d}/{name}.png" for name in imgs},
            }
        )
        done = fail_at is not None and k >= int(fail_at)
        _summary(out, config, stages, "running" if done or k < n else "complete")
        if done:
            raise RuntimeError(f"synthetic interruption after stage {k}")
    (out / "best.json").write_text(json.dumps({"tree": {"ops": [11], "vals": [0.0]}}))
    (out / "best_validated.json").write_text(json.dumps({"tree": {"ops": [11], "vals": [0.5]}}))


def _summary(out: Path, config: dict, stages: list[dict], status: str) -> None:
    totals = {
        "wall_time_s": sum(s["wall_time_s"] for s in stages),
        "evaluations": sum(s["evaluations"] for s in stages),
        "input_tokens": sum(s["usage"]["input_tokens"] for s in stages),
        "output_tokens": sum(s["usage"]["output_tokens"] for s in stages),
        "cost_usd": sum(s["usage"]["cost_usd"] for s in stages),
    }
    summary = {
        "format": RUN_FORMAT,
        "status": status,
        "error": None,
        "config": config,
        "stages": stages,
        "totals": totals,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
