"""Session-5 lab variants: v2 with target placement changed by patching Canvas.place_pair."""
import numpy as np
from currigen.domains.navigation.arena import _canvas

_orig = _canvas.Canvas.place_pair
def _ring(c): return min(c[0], c[1], 14 - c[0], 14 - c[1])

def patch(min_ring=2, share=1.0, start_too=False):
    def place_pair(self, rng, difficulty, *, starts=None, targets=None, min_separation=4):
        if share >= 1.0 or rng.random() < share:
            region = targets if targets else {(r, c) for r in range(15) for c in range(15)}
            inner = {c for c in region if _ring(c) >= min_ring}
            if self.free_cells(inner):
                targets = inner
            if start_too:
                sreg = starts if starts else {(r, c) for r in range(15) for c in range(15)}
                sin = {c for c in sreg if _ring(c) >= min_ring}
                if self.free_cells(sin):
                    starts = sin
        return _orig(self, rng, difficulty, starts=starts, targets=targets, min_separation=min_separation)
    _canvas.Canvas.place_pair = place_pair

def interior(seed, min_ring=2, share=1.0, start_too=False, **kw):
    patch(min_ring, share, start_too)
    from currigen.teachers.procedural import ProceduralTeacher, ScreenWeights
    w = {k[2:]: v for k, v in kw.items() if k.startswith("w_")}
    rest = {k: v for k, v in kw.items() if not k.startswith("w_")}
    return ProceduralTeacher(seed=seed, weights=ScreenWeights(**w) if w else None, **rest)


def sym(seed, n_worst=2, **kw):
    """v2 plus the 7 turned/mirrored copies of the n_worst bag cases in every pool."""
    import numpy as np
    from currigen.domains.navigation.arena import parse_grid
    from currigen.domains.navigation.arena._canvas import transform
    from currigen.teachers.procedural import ProceduralTeacher, ScreenWeights, _Pool
    from currigen.teachers._screen import Candidate

    class Sym(ProceduralTeacher):
        def _pool(self, fb, bag, rng, name, taken, kinds=None):
            pool = super()._pool(fb, bag, rng, name, taken, kinds=kinds)
            domain = self.context.domain
            worst = sorted(range(len(bag)), key=lambda i: (-fb.quality[i], i))[:n_worst]
            extra = []
            for i in worst:
                grid = np.array([list(r) for r in bag[i].rows])
                for k in range(1, 8):
                    rows = transform(grid, k)
                    case = parse_grid("|".join("".join(r) for r in rows), name=name)
                    text = domain.case_text(case)
                    if text not in taken:
                        taken.add(text)
                        extra.append(Candidate(case, f"symmetry {k} of {fb.case_names[i]}", None))
            return _Pool(pool.candidates + extra, fresh=pool.fresh, edits=pool.edits,
                         parents=pool.parents, kinds=pool.kinds)

    w = {k[2:]: v for k, v in kw.items() if k.startswith("w_")}
    rest = {k: v for k, v in kw.items() if not k.startswith("w_")}
    return Sym(seed=seed, weights=ScreenWeights(**w) if w else None, **rest)


def lastlook(seed, last_stage=7, lookahead=5.0, **kw):
    """v2, but the last proposal (after stage ``last_stage``) adds w_lookahead: the final bag
    decides which elite becomes s*, so only there is the validation lookahead weighed."""
    import dataclasses
    from currigen.teachers.procedural import ProceduralTeacher, ScreenWeights

    class LastLook(ProceduralTeacher):
        def _screen(self, fb, rng, name):
            if fb.stage >= last_stage:
                saved = self.weights
                self.weights = dataclasses.replace(saved, lookahead=lookahead)
                try:
                    return super()._screen(fb, rng, name)
                finally:
                    self.weights = saved
            return super()._screen(fb, rng, name)

    return LastLook(seed=seed, **kw)
