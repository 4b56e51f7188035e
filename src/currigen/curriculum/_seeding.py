"""Seeds derived from the run seed and a position, never from call history.

Every random choice of a run comes from ``SeedSequence(seed, spawn_key=(stream, stage))``, so
the stage-k optimizer seed (or the teacher's stage-k generator) is the same whether the run
went straight through or was resumed at stage k.
"""

from __future__ import annotations

import numpy as np

_OPTIMIZER, _TEACHER, _FALLBACK, _VALIDATION, _SELECTION = 0, 1, 2, 3, 4


def _derive(seed: int, stream: int, stage: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(int(seed), spawn_key=(stream, int(stage)))


def stage_seed(seed: int, stage: int) -> int:
    """The optimizer seed of stage ``stage`` (1-based), a 63-bit int."""
    return int(_derive(seed, _OPTIMIZER, stage).generate_state(1, np.uint64)[0] >> np.uint64(1))


def teacher_seed(seed: int) -> int:
    """The seed a teacher factory receives."""
    return int(_derive(seed, _TEACHER, 0).generate_state(1, np.uint64)[0] >> np.uint64(1))


def teacher_rng(seed: int, stage: int) -> np.random.Generator:
    """A teacher's generator for the proposal of stage ``stage``."""
    return np.random.default_rng(_derive(seed, _TEACHER, stage))


def fallback_rng(seed: int, stage: int) -> np.random.Generator:
    """The generator for a fallback case drawn by the loop at stage ``stage``."""
    return np.random.default_rng(_derive(seed, _FALLBACK, stage))


def validation_seed(seed: int) -> int:
    """The seed of the validation bag of modality ``v`` when the run names none."""
    return int(_derive(seed, _VALIDATION, 0).generate_state(1, np.uint64)[0] >> np.uint64(1))


def selection_seed(seed: int) -> int:
    """The seed of the selection bag that picks s_v (a stream of its own: drawing it changes no
    other random choice of the run)."""
    return int(_derive(seed, _SELECTION, 0).generate_state(1, np.uint64)[0] >> np.uint64(1))
