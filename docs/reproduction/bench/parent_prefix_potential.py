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
from expert_stages import expert_stages

from currigen.domains.navigation._optimizer import NavigationProblem
from currigen.domains.navigation.sim import SimConfig

EVALS = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
TREE_NS, STEP_NS = 52.0, 228.0  # kernel_profile.md: the tree's share of one robot-step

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
for stage_i, bag, _stage, batches in expert_stages(problem, EVALS):
    stage_shared = stage_steps = 0
    for children, batch in batches:
        # The parents this batch's ask mutated; cleared, so that a batch drawn without
        # mutation (a stage's first) finds none.
        sampled_parents = parents_of_batch.copy()
        parents_of_batch.clear()
        n_c = len(bag)
        # A warm-started stage's first batch mutates a quarter of itself: only later batches
        # are one child per sampled parent.
        paired = len(sampled_parents) == len(children)
        if paired:
            parents = problem.evaluator.evaluate(sampled_parents, bag, trajectories=True)
            # The evaluator's digests of the simplified programs: equal digests are what its
            # cache answers (x + 0 and x are one program), so such a child is never simulated.
            programs = problem.evaluator._programs_of
            same = [
                child[0] == parent[0]
                for child, parent in zip(programs(children), programs(sampled_parents), strict=True)
            ]
        else:
            same = [False] * len(children)
        simulated = (len(children) - sum(same)) * n_c * T
        totals["steps"] += simulated
        stage_steps += simulated
        if not paired:
            continue
        for i, same_program in enumerate(same):
            totals["episodes"] += n_c
            if same_program:
                totals["same"] += n_c
                continue
            totals["child_steps"] += n_c * T
            # Poses after steps 1..T; the first differing pose follows the first step whose
            # action differs, and every step before that one is shared.
            differs = np.any(batch.trajectories[i, :, 1:] != parents.trajectories[i, :, 1:], axis=2)
            for c in range(n_c):
                first = int(np.argmax(differs[c])) if differs[c].any() else T
                if first == T:
                    totals["neutral"] += 1
                else:
                    totals["changed"] += 1
                    divergence_steps.append(first)
                totals["shared"] += first
                stage_shared += first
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
print(
    f"robot-steps in a shared prefix: {shared:.1%} of the steps a real run simulates "
    f"({totals['shared'] / max(totals['child_steps'], 1):.1%} of mutated children's)"
)
print(
    f"most that reuse could save of simulation, the tree still running in shared steps: "
    f"{shared * (1 - TREE_NS / STEP_NS):.1%}"
)
