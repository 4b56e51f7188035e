"""Lab variants of the ninth session (never read builtin:test).

The seventh and eighth sessions found the expert curriculum level with v2 (its archives as
general, its s* a little worse), and that forcing its first or last arenas into v2's bag does
not help. Two more ways to combine them, letting the screen decide instead:

- ``inpool``: v2, with the expert arenas not yet in the bag added to every candidate pool;
- ``reorder``: the expert's eight arenas only, in the order the screen picks (stage 1 is the
  expert's first), so the bag ends up the expert's and only the order changes.
"""
from __future__ import annotations

from currigen.teachers._screen import Candidate
from currigen.teachers.expert import expert_cases
from currigen.teachers.procedural import ProceduralTeacher, _Pool


class ExpertInPool(ProceduralTeacher):
    def __init__(self, *, only_expert: bool = False, **kw):
        super().__init__(**kw)
        self.only_expert = only_expert

    def _remaining_expert(self, fb, taken):
        domain = self.context.domain
        used = set(fb.case_texts)
        out = []
        for case in expert_cases(domain):
            text = domain.case_text(case)
            if text in used:
                continue
            taken.add(text)
            out.append(Candidate(case, f"expert arena {getattr(case, 'name', '')}", None))
        return out

    def _propose(self, stage: int):
        if self.only_expert and (stage == 1 or self.feedback is None or self.feedback.probe is None):
            case = expert_cases(self.context.domain)[0]
            return self._proposal(case, "No feedback yet.", "The expert curriculum's first arena.")
        return super()._propose(stage)

    def _pool(self, fb, bag, rng, name, taken, kinds=None):
        expert = self._remaining_expert(fb, taken)
        if self.only_expert:
            return _Pool(expert or [], fresh=0, edits=0)
        pool = super()._pool(fb, bag, rng, name, taken, kinds=kinds)
        return _Pool(pool.candidates + expert, fresh=pool.fresh, edits=pool.edits,
                     parents=pool.parents, kinds=pool.kinds)

    def _screen(self, fb, rng, name):
        if not self.only_expert:
            return super()._screen(fb, rng, name)
        # Reorder only: no edit-and-replay (the bag must stay the expert's arenas).
        n_replay, self.n_replay = self.n_replay, 0
        try:
            return super()._screen(fb, rng, name)
        finally:
            self.n_replay = n_replay


def inpool(seed, **kw):
    return ExpertInPool(seed=seed, **kw)


def reorder(seed, **kw):
    return ExpertInPool(seed=seed, only_expert=True, min_distance=0.0, **kw)
