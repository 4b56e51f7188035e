"""The candidate screen shared by the procedural and hybrid teachers.

A :class:`Screen` scores candidate cases with the probe of the live archive (the quality of s*
and of the top-k elites on each case) against the training bag and the teacher's validation
bag, and explains its pick in one paragraph. The procedural teacher's module docstring defines
every score.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.stats import spearmanr

from currigen.curriculum import CaseProbe, QualityScale


@dataclass(frozen=True)
class ScreenWeights:
    """How the screen's scores add up (see the procedural teacher's docstring)."""

    regret: float = 1.0
    learnability: float = 1.0
    novelty: float = 0.5
    relevance: float = 0.5
    gap: float = 0.5


@dataclass(frozen=True)
class Candidate:
    """A candidate case and where it came from (``kind`` is the domain's label, if any)."""

    case: object
    origin: str
    kind: str | None


@dataclass(frozen=True)
class Screened:
    """A candidate with its screen numbers (qualities in the domain's unit)."""

    candidate: Candidate
    star: float
    elite_best: float
    solid_share: float
    regret: float
    learnability: float
    novelty: float
    relevance: float
    gap: float
    score: float
    solved: bool
    similar: bool = False


def rank_corr(x: np.ndarray, y: np.ndarray) -> float:
    """Spearman correlation of two vectors, 0 when either is constant (no ranking at all)."""
    if len(x) < 3 or np.ptp(x) == 0 or np.ptp(y) == 0:
        return 0.0
    value = float(spearmanr(x, y).statistic)
    return value if np.isfinite(value) else 0.0


class Screen:
    """Scores candidates on the live archive; the bag and the validation bag are probed once.

    Args:
        probe: The feedback's probe (s* and the top-k elites, best first).
        bag: The training cases so far.
        validation: The teacher's validation bag (may be empty).
        validation_kinds: The kind of each validation case (None where unknown).
        scale: The domain's quality scale (thresholds for "optimal" and "solid").
        weights: How the scores combine.
        distance: The domain's ``case_distance(a, b)`` in ``[0, 1]``, if it has one; novelty is
            then half structural (distance to the nearest bag case) and half behavioural.
        min_distance: Candidates closer than this to a bag case are set aside as near-copies.
    """

    def __init__(
        self,
        *,
        probe: CaseProbe,
        bag: Sequence,
        validation: Sequence,
        validation_kinds: Sequence[str | None],
        scale: QualityScale,
        weights: ScreenWeights,
        distance=None,
        min_distance: float = 0.2,
    ):
        self.probe, self.scale, self.weights = probe, scale, weights
        self.bag, self.distance, self.min_distance = list(bag), distance, min_distance
        reference = probe([*bag, *validation])
        elites = np.asarray(reference.elites, dtype=np.float64)
        self.bag_sig = elites[:, : len(bag)]  # (k, |bag|)
        val = elites[:, len(bag) :]
        self.val_star = np.asarray(reference.best, dtype=np.float64)[len(bag) :]
        self.val_elite_mean = val.mean(axis=1) if val.shape[1] else np.zeros(len(elites))
        self.n_validation = val.shape[1]
        self._kind_gap: dict[str, float] = {}
        for kind in {k for k in validation_kinds if k is not None}:
            idx = [i for i, k in enumerate(validation_kinds) if k == kind]
            self._kind_gap[kind] = float(np.mean(np.minimum(self.val_star[idx], 1.0)))

    @property
    def validation_star_mean(self) -> float | None:
        """Mean quality of s* on the validation bag (None without one)."""
        return float(self.val_star.mean()) if self.n_validation else None

    def score(self, candidates: Sequence) -> list[Screened]:
        if not candidates:
            return []
        result = self.probe([c.case for c in candidates])
        star = np.asarray(result.best, dtype=np.float64)
        elites = np.asarray(result.elites, dtype=np.float64)
        w, out = self.weights, []
        for i, cand in enumerate(candidates):
            col = elites[:, i]
            p = float(np.mean(col < self.scale.solid_below))
            regret = float(min(star[i], 1.0) - min(col.min(), 1.0))
            learn = 4.0 * p * (1.0 - p)
            clipped = np.minimum(col, 1.0)
            novelty = float(
                np.min(np.mean(np.abs(np.minimum(self.bag_sig, 1.0) - clipped[:, None]), axis=0))
            )
            similar = False
            if self.distance is not None and self.bag:
                nearest = min(float(self.distance(cand.case, b)) for b in self.bag)
                similar = nearest < self.min_distance
                novelty = 0.5 * nearest + 0.5 * novelty
            relevance = rank_corr(col, self.val_elite_mean) if self.n_validation else 0.0
            gap = self._kind_gap.get(cand.kind, 0.0) if cand.kind is not None else 0.0
            total = (
                w.regret * regret
                + w.learnability * learn
                + w.novelty * novelty
                + w.relevance * relevance
                + w.gap * gap
            )
            out.append(
                Screened(
                    cand,
                    float(star[i]),
                    float(col.min()),
                    p,
                    regret,
                    learn,
                    novelty,
                    relevance,
                    gap,
                    float(total),
                    bool(star[i] < self.scale.optimal_below),
                    similar,
                )
            )
        return out

    def pick(self, scored: Sequence[Screened]) -> Screened:
        """The best scored candidate that s* does not solve yet and that is no near-copy of a
        bag case; failing that, the best one s* does not solve; failing that, the best."""
        every = list(range(len(scored)))
        fresh = [i for i in every if not scored[i].solved and not scored[i].similar]
        open_ = fresh or [i for i in every if not scored[i].solved] or every
        return scored[min(open_, key=lambda i: (-scored[i].score, i))]

    def explain(self, pick: Screened, scored: Sequence[Screened], *, stage: int, pool, replayed):
        """One paragraph: the pool, the winner and why, the runners-up, the validation bag."""
        solid = self.scale.solid_below
        n_solved = sum(s.solved for s in scored)
        n_similar = sum(s.similar and not s.solved for s in scored)
        k = len(self.bag_sig)
        ranked = sorted((s for s in scored if s is not pick), key=lambda s: -s.score)[:2]
        runners = "; ".join(f"{s.candidate.origin} ({s.score:.2f})" for s in ranked)
        parents = " and ".join(pool.parents)
        text = (
            f"Screened {len(scored)} candidates after stage {stage} on s* and the top {k} "
            f"elites: {pool.fresh} fresh cases across kinds and difficulties, {pool.edits} "
            f"edits of {parents} (where s* does worst) and {replayed} re-edits of the two best. "
            f"s* already solves {n_solved} of them"
            + (f" and {n_similar} more are near-copies of a training case" if n_similar else "")
            + f". Picked {pick.candidate.origin} with score "
            f"{pick.score:.2f}: s* ends at {pick.star:.3f}, the best elite at "
            f"{pick.elite_best:.3f}, {round(pick.solid_share * k)} of {k} elites are below "
            f"{solid:g} (learnability {pick.learnability:.2f}), regret {pick.regret:.3f}, "
            f"novelty {pick.novelty:.3f}, relevance {pick.relevance:+.2f}, gap {pick.gap:.3f}."
        )
        if runners:
            text += f" Runners-up: {runners}."
        if self.n_validation:
            solved = int(np.sum(self.val_star < self.scale.optimal_below))
            text += (
                f" On the teacher's validation bag ({self.n_validation} cases never trained on) "
                f"s* averages {self.validation_star_mean:.3f} and solves {solved}."
            )
        return text
