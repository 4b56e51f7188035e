"""Lab variants of the seventh session (never read builtin:test)."""
from __future__ import annotations

from currigen.teachers.procedural import ProceduralTeacher, _Pool


class DistinctKinds(ProceduralTeacher):
    """v2, but fresh candidates of a kind already picked are set aside (while others remain):
    eight stages, eight different kinds, as the expert curriculum has. Edits keep competing."""

    def __init__(self, **kw):
        super().__init__(**kw)
        self._picked: list[str] = []

    def _pool(self, fb, bag, rng, name, taken, kinds=None):
        pool = super()._pool(fb, bag, rng, name, taken, kinds=kinds)
        keep = [c for c in pool.candidates if c.kind is None or c.kind not in self._picked]
        return _Pool(keep or pool.candidates, fresh=pool.fresh, edits=pool.edits,
                     parents=pool.parents, kinds=pool.kinds)

    def _screen(self, fb, rng, name):
        pick, reasoning = super()._screen(fb, rng, name)
        if pick.candidate.kind is not None:
            self._picked.append(pick.candidate.kind)
        return pick, reasoning

    def _fresh(self, rng, name, n, *, level=None, kinds=None):
        out = super()._fresh(rng, name, n, level=level, kinds=kinds)
        if n == 1 and not self._picked and out and out[0].kind:  # the first case
            self._picked.append(out[0].kind)
        return out


def distinct(seed, **kw):
    return DistinctKinds(seed=seed, **kw)


class MixtureHeavy(ProceduralTeacher):
    """v2, but every other fresh candidate is a mixture (the walls of two kinds laid over
    each other): more structure per case, so eight cases cover more motifs."""

    def _fresh(self, rng, name, n, *, level=None, kinds=None):
        if n == 1 or kinds is not None:
            return super()._fresh(rng, name, n, level=level, kinds=kinds)
        half = n // 2
        return (super()._fresh(rng, name, n - half, level=level)
                + super()._fresh(rng, name, half, level=level, kinds=("mixture",)))


def mixhalf(seed, **kw):
    return MixtureHeavy(seed=seed, **kw)
