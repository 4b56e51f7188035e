"""How long a curriculum run has left, from the stages it has timed so far.

A stage on a bag of k cases does not take k times as long as a stage on one: the kernel steps
every case of the bag together, and a stage has fixed costs (pictures, the test arenas). So the
estimate fits ``t(k) = a + b k`` to the stages timed in this process (the running stage counts
too, projected from its own pace once it is a tenth done), and adds the teacher's mean time for
every case still to ask for. With a single timed stage it can only assume time grows with the
episodes, ``t(k) = t1 k / k1``, which overestimates; the first stages make the early ETA rough,
later ones sharpen it. A stage that includes a one-time compilation (the first stage of a
first run) is never a sample: until a compiled stage has been timed there is no ETA at all.
"""

from __future__ import annotations

from collections.abc import Sequence

_PROJECT_FROM = 0.1  # share of a stage's budget after which its pace predicts its end


class RunEta:
    """Predicts the seconds a run has left.

    Args:
        bag_sizes: The number of cases of every optimizer stage, in order (``1 .. n`` for a
            progressive run, ``[n]`` for a batch run).
        first_stage: The first stage this process runs (later than 1 on resume).
    """

    def __init__(self, bag_sizes: Sequence[int], first_stage: int = 1):
        self.bag_sizes = list(bag_sizes)
        self.next_stage = first_stage  # the first stage not finished
        self._timed: list[tuple[int, float]] = []  # (bag size, seconds) of finished stages
        self._teacher: list[float] = []
        self._running: tuple[float, int, int, float] | None = None  # start, evals, budget, now
        self._setup_stage: int | None = None  # the stage that compiles: its time predicts nothing

    def stage_includes_setup(self, stage: int) -> None:
        """``stage`` includes one-time work (a JIT compilation): it is not timed."""
        self._setup_stage = stage

    def teacher_answered(self, seconds: float) -> None:
        self._teacher.append(seconds)

    def stage_started(self, stage: int, now: float) -> None:
        self.next_stage = stage
        self._running = (now, 0, 1, now)

    def stage_progress(self, evaluations: int, budget: int, now: float) -> None:
        if self._running is not None:
            self._running = (self._running[0], evaluations, budget, now)

    def stage_finished(self, stage: int, seconds: float) -> None:
        if stage != self._setup_stage:
            self._timed.append((self.bag_sizes[stage - 1], seconds))
        self.next_stage = stage + 1
        self._running = None

    def seconds_left(self) -> float | None:
        """The estimate, or None while nothing has been timed yet."""
        samples = list(self._timed)
        current, n = self.next_stage, len(self.bag_sizes)
        spent = projected = None
        if self._running is not None and current != self._setup_stage:
            started, evals, budget, now = self._running
            spent = now - started
            if evals >= _PROJECT_FROM * budget:
                projected = spent * budget / evals
                samples.append((self.bag_sizes[current - 1], projected))
        if not samples:
            return None
        predict = _fit(samples)
        left = sum(predict(self.bag_sizes[k - 1]) for k in range(current, n + 1))
        if spent is not None:  # the running stage: what its pace (or the fit) says is left
            total = projected if projected is not None else predict(self.bag_sizes[current - 1])
            left += max(0.0, total - spent) - predict(self.bag_sizes[current - 1])
        # One teacher answer before every later stage (a batch run asked for all beforehand).
        teacher = sum(self._teacher) / len(self._teacher) if self._teacher else 0.0
        return left + max(0, n - current) * teacher


def _fit(samples: list[tuple[int, float]]):
    """``t(k) = a + b k`` by least squares (b >= 0), or ``t1 k / k1`` from one bag size."""
    sizes = {k for k, _ in samples}
    if len(sizes) < 2:
        k1 = sum(k for k, _ in samples) / len(samples)
        t1 = sum(t for _, t in samples) / len(samples)
        return lambda k: t1 * k / k1
    n = len(samples)
    mean_k = sum(k for k, _ in samples) / n
    mean_t = sum(t for _, t in samples) / n
    var = sum((k - mean_k) ** 2 for k, _ in samples)
    slope = max(0.0, sum((k - mean_k) * (t - mean_t) for k, t in samples) / var)
    intercept = mean_t - slope * mean_k
    floor = min(t for _, t in samples)
    return lambda k: max(floor, intercept + slope * k)
