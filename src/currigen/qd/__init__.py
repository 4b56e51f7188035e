"""MAP-Elites over GP trees on a bag of cases (SPEC §5).

The archive is a pyribs :class:`~ribs.archives.GridArchive` over two descriptors (the mean
final x and y gap to the target across the bag), with the method's ``f(new) <= f(old)``
replacement rule. :func:`run_stage` runs one curriculum stage: ramped half-and-half or a warm
start from the previous stage's :class:`ArchiveSnapshot`, then batches of mutants of uniformly
drawn elites until the evaluation budget is spent, recording the best-so-far policy on every
case after each iteration.
"""

from currigen.qd._archive import ArchiveSnapshot, BagArchive, Elite, atomic_write_text
from currigen.qd._config import MapElitesConfig
from currigen.qd._stage import (
    IterationInfo,
    Progression,
    StageResult,
    run_stage,
    warm_start_population,
)

__all__ = [
    "ArchiveSnapshot",
    "BagArchive",
    "Elite",
    "IterationInfo",
    "MapElitesConfig",
    "Progression",
    "StageResult",
    "atomic_write_text",
    "run_stage",
    "warm_start_population",
]
