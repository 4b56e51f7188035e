"""MAP-Elites on a bag of cases (design §5), for any domain and any genotype.

Evaluation belongs to the caller, as in pyribs: :class:`MapElitesStage` hands out solutions
with ``ask()`` and takes their :class:`BagEvaluation` (per-case fitness, quality, "solved" and
descriptors) with ``tell()``; :func:`run_stage` is that loop around an evaluation callback. The
archive is a pyribs :class:`~ribs.archives.GridArchive` with the method's ``f(new) <= f(old)``
replacement rule (or JGEA's strict one). A stage starts from fresh solutions or warm-starts
from the previous stage's :class:`ArchiveSnapshot`, then evaluates batches of mutants of
uniformly drawn elites until the budget is spent, recording the best-so-far solution on every
case after each iteration.

For the curriculum loop, a domain describes its side as a :class:`BagProblem` (evaluation,
genotype, descriptor ranges, pictures, policy format) and plugs in
:class:`MapElitesOptimizer` and :class:`MapElitesAssessor` unchanged. Navigation does so in
:mod:`currigen.domains.navigation`; GP trees are :class:`currigen.gp.TreeGenotype`.
"""

from currigen.qd._archive import ARCHIVE_FORMAT, ArchiveSnapshot, BagArchive, Elite
from currigen.qd._assessor import MapElitesAssessor
from currigen.qd._config import MapElitesConfig
from currigen.qd._evaluation import BagEvaluation, EvaluateBag
from currigen.qd._genotype import Genotype
from currigen.qd._optimizer import MapElitesOptimizer, MapElitesState
from currigen.qd._problem import BagProblem
from currigen.qd._stage import (
    IterationInfo,
    MapElitesStage,
    StageResult,
    run_stage,
    seeded_population,
    warm_start_population,
)

__all__ = [
    "ARCHIVE_FORMAT",
    "ArchiveSnapshot",
    "BagArchive",
    "BagEvaluation",
    "BagProblem",
    "Elite",
    "EvaluateBag",
    "Genotype",
    "IterationInfo",
    "MapElitesAssessor",
    "MapElitesConfig",
    "MapElitesOptimizer",
    "MapElitesStage",
    "MapElitesState",
    "StageResult",
    "run_stage",
    "seeded_population",
    "warm_start_population",
]
