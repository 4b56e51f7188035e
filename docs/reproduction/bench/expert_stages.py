"""The lab scripts' 8-stage run on the expert curriculum, batch by batch.

It runs the stages as ``currigen bench --full-run`` does (warm starts, one shared evaluator),
but simulates every batch with its trajectories and hands it to the caller before the stage is
told, so a script can look at the archive as it was before the batch:

    for stage_i, bag, stage, batches in expert_stages(problem, evals):
        for children, batch in batches:
            ...  # the stage is told this batch when the loop asks for the next one
"""

from collections.abc import Iterator

from currigen.domains.navigation.arena import load_builtin
from currigen.domains.navigation._optimizer import bag_evaluation
from currigen.qd._stage import MapElitesStage


def expert_stages(problem, evals: int, stages: int = 8) -> Iterator[tuple]:
    """Yields ``(stage number, its bag of arenas, the MapElitesStage, its batches)``; the next
    stage warm-starts from this one's archive once its batches are used up."""
    arenas = load_builtin("expert")
    warm = None
    for stage_i in range(1, stages + 1):
        bag = arenas[:stage_i]
        stage = MapElitesStage(
            genotype=problem.genotype,
            case_names=[f"s{i}" for i in range(stage_i)],
            descriptor_ranges=problem.descriptor_ranges,
            evaluations=evals,
            seed=stage_i,
            config=problem.options.map_elites,
            warm_start=warm,
        )
        yield stage_i, bag, stage, _batches(problem, stage, bag)
        warm = stage.result().archive


def _batches(problem, stage: MapElitesStage, bag) -> Iterator[tuple]:
    while not stage.done:
        children = stage.ask()
        batch = problem.evaluator.evaluate(children, bag, trajectories=True)
        yield children, batch
        stage.tell(bag_evaluation(batch, bag))
