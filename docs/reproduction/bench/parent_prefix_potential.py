"""How much of a child's episode repeats its parent's? Measures what reusing it could save.

A mutated child shares its parent's controller everywhere the mutation does not reach. While
the two robots stand in the same pose, every reading, and with it the five-step input history,
is the same, so the child's sensors need not be cast again: they can be read off the parent's
recorded episode until the first step at which the child's tree answers differently. From there
the child runs on its own. When it never answers differently, its whole record is the
parent's ("behaviourally neutral"), and only its tree had to be run.

This script runs the expert curriculum for 8 stages, as ``currigen bench --full-run`` does,
pairs each mutated child with the elite it came from, simulates both with trajectories, and
counts for every (child, arena) the steps before the poses first differ. A child whose
simplified program is its parent's is counted apart: the evaluator's cache already answers it
without simulating.

It prints the shares of child episodes that are the same program, neutral or changed, the
share of all simulated robot-steps that lie in a shared prefix, and the most that reuse could
save, given that in a shared step only the tree still runs (52 of the kernel's 228 ns per step
in ``kernel_profile.md``).

    python docs/reproduction/bench/parent_prefix_potential.py [EVALS_PER_STAGE]
"""

import sys

import numpy as np

from currigen.arena import load_builtin
from currigen.domains.navigation._optimizer import NavigationProblem, bag_evaluation
from currigen.qd._stage import MapElitesStage
from currigen.sim import SimConfig

EVALS = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
TREE_NS, STEP_NS = 52.0, 228.0  # kernel_profile.md: the tree's share of one robot-step

arenas = load_builtin("expert")
cfg = SimConfig()
problem = NavigationProblem(None)
genotype_type = type(problem.genotype)
mutate_all = genotype_type.mutate_all
parents_of_batch: list = []


def recording_mutate_all(self, rng, parents):
    parents_of_batch[:] = parents
    return mutate_all(self, rng, parents)


genotype_type.mutate_all = recording_mutate_all

T = cfg.steps
totals = dict(episodes=0, same=0, neutral=0, changed=0, steps=0, child_steps=0, shared=0)
divergence_steps: list[int] = []
warm = None
for stage_i in range(1, 9):
    bag = arenas[:stage_i]
    stage = MapElitesStage(
        genotype=problem.genotype,
        case_names=[f"s{i}" for i in range(stage_i)],
        descriptor_ranges=problem.descriptor_ranges,
        evaluations=EVALS,
        seed=stage_i,
        config=problem.options.map_elites,
        warm_start=warm,
    )
    stage_shared = stage_steps = 0
    while not stage.done:
        parents_of_batch.clear()
        children = stage.ask()
        batch = problem.evaluator.evaluate(children, bag, trajectories=True)
        n_c = len(bag)
        totals["steps"] += len(children) * n_c * T
        stage_steps += len(children) * n_c * T
        # A warm-started stage's first batch mutates a quarter of itself: only later batches
        # are one child per sampled parent.
        if len(parents_of_batch) == len(children):
            parents = problem.evaluator.evaluate(parents_of_batch, bag, trajectories=True)
            for i, (child, parent) in enumerate(zip(children, parents_of_batch, strict=True)):
                # The evaluator's digest of the simplified program: equal digests are what
                # its cache answers (x + 0 and x are one program).
                (child_digest, _), (parent_digest, _) = problem.evaluator._programs_of(
                    [child, parent]
                )
                same_program = child_digest == parent_digest
                for c in range(n_c):
                    totals["episodes"] += 1
                    if same_program:  # a cache hit in a real run: never simulated
                        totals["same"] += 1
                        totals["steps"] -= T
                        stage_steps -= T
                        continue
                    totals["child_steps"] += T
                    differs = np.any(
                        batch.trajectories[i, c, 1:] != parents.trajectories[i, c, 1:], axis=1
                    )
                    # Poses after steps 1..T; the first differing pose follows the first step
                    # whose action differs, and every step before that one is shared.
                    first = int(np.argmax(differs)) if differs.any() else T
                    if first == T:
                        totals["neutral"] += 1
                    else:
                        totals["changed"] += 1
                        divergence_steps.append(first)
                    totals["shared"] += first
                    stage_shared += first
        stage.tell(bag_evaluation(batch, bag))
    warm = stage.result().archive
    print(f"stage {stage_i}: {stage_shared / stage_steps:.1%} of its robot-steps in a shared "
          "prefix", flush=True)  # fmt: skip

e = totals["episodes"]
print(f"child episodes: {e}; same program {totals['same'] / e:.1%}, neutral "
      f"{totals['neutral'] / e:.1%}, changed {totals['changed'] / e:.1%}")  # fmt: skip
d = np.array(divergence_steps)
print(f"changed episodes: first differing step median {np.median(d):.0f}, quartiles "
      f"{np.percentile(d, 25):.0f}-{np.percentile(d, 75):.0f}, share at step 0 "
      f"{np.mean(d == 0):.1%} (of {T})")  # fmt: skip
shared = totals["shared"] / totals["steps"]
print(f"robot-steps in a shared prefix: {shared:.1%} of the steps a real run simulates "
      f"({totals['shared'] / max(totals['child_steps'], 1):.1%} of mutated children's)")
print(f"most that reuse could save of simulation, the tree still running in shared steps: "
      f"{shared * (1 - TREE_NS / STEP_NS):.1%}")
