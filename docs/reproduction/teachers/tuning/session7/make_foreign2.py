"""A second foreign set: 40 arenas of 8 families our generator does not make (seed 777).

It stands in for "arena kinds that no shipped set holds": caves, combs, tetromino fields,
funnels, islands, diagonal lines, plus lattices and a start boxed in a ring. Start and target
are drawn uniformly among the free cells of one connected region, at least 7 cells apart, so
targets are as often inside the arena as on its border. Never derived from builtin:test.
"""
from __future__ import annotations

import sys

import numpy as np
from scipy import ndimage

from currigen.domains.navigation.arena import parse_grid

N = 15


def place(rng, wall: np.ndarray, start_in=None, target_in=None):
    """Start and target in the largest 4-connected free region, >= 7 cells apart (Manhattan)."""
    labels, n = ndimage.label(~wall)  # the default structure is 4-connected
    largest = 1 + int(np.argmax(ndimage.sum_labels(np.ones_like(labels), labels, range(1, n + 1))))
    pool = [tuple(int(v) for v in x) for x in np.argwhere(labels == largest)]
    starts = [c for c in pool if start_in is None or start_in(c)]
    targets = [c for c in pool if target_in is None or target_in(c)]
    for _ in range(500):
        s = starts[rng.integers(len(starts))]
        t = targets[rng.integers(len(targets))]
        if abs(s[0] - t[0]) + abs(s[1] - t[1]) >= 7:
            return s, t
    return None


def text(wall, s, t) -> str:
    rows = np.where(wall, "w", "e")
    rows[s], rows[t] = "s", "t"
    return "|".join("".join(r) for r in rows)


def cave(rng):
    w = rng.random((N, N)) < 0.42
    for _ in range(4):
        p = np.pad(w, 1, constant_values=True)
        n = sum(np.roll(np.roll(p, a, 0), b, 1) for a in (-1, 0, 1) for b in (-1, 0, 1))[1:-1, 1:-1]
        w = n >= 5
    return w, None, None


def comb(rng):
    w = np.zeros((N, N), bool)
    r = int(rng.integers(5, 10))
    c0, c1 = (0, 12) if rng.random() < 0.5 else (3, 15)
    w[r, c0:c1] = True
    for c in range(c0 + 1, c1, int(rng.integers(2, 4))):
        up, down = int(rng.integers(2, 5)), int(rng.integers(2, 5))
        if rng.random() < 0.7:
            w[max(0, r - up):r, c] = True
        if rng.random() < 0.7:
            w[r + 1:r + 1 + down, c] = True
    return w, None, None


TETRO = [
    [(0, 0), (1, 0), (2, 0), (2, 1)],  # L
    [(0, 0), (0, 1), (0, 2), (1, 1)],  # T
    [(0, 0), (0, 1), (1, 1), (1, 2)],  # S
    [(0, 0), (0, 1), (1, 0), (1, 1)],  # O
    [(0, 0), (1, 0), (2, 0), (3, 0)],  # I
]


def tetrominoes(rng):
    w = np.zeros((N, N), bool)
    for _ in range(int(rng.integers(6, 11))):
        shape = TETRO[rng.integers(len(TETRO))]
        k = int(rng.integers(4))
        cells = shape
        for _ in range(k):
            cells = [(c, -r) for r, c in cells]
        r0, c0 = int(rng.integers(1, N - 4)), int(rng.integers(1, N - 4))
        mr, mc = min(r for r, _ in cells), min(c for _, c in cells)
        for r, c in cells:
            w[r0 + r - mr, c0 + c - mc] = True
    return w, None, None


def funnel(rng):
    w = np.zeros((N, N), bool)
    neck = int(rng.integers(1, 3))
    top = int(rng.integers(2, 5))
    for i in range(7 - neck // 2):
        row = top + i
        w[row, i] = w[row, N - 1 - i] = True
        if i + 1 < 7 - neck // 2:  # a step down to the next row: a continuous staircase
            w[row, i + 1] = w[row, N - 2 - i] = True
    w = w if rng.random() < 0.5 else w[::-1]
    return w, None, None


def island(rng):
    w = np.zeros((N, N), bool)
    h, wd = int(rng.integers(5, 9)), int(rng.integers(5, 9))
    r0, c0 = int(rng.integers(2, N - h - 1)), int(rng.integers(2, N - wd - 1))
    w[r0:r0 + h, c0:c0 + wd] = True
    if rng.random() < 0.5:  # a notch: a dead end cut into the island
        side = int(rng.integers(4))
        mid_r, mid_c = r0 + h // 2, c0 + wd // 2
        if side == 0:
            w[mid_r, c0:mid_c] = False
        elif side == 1:
            w[mid_r, mid_c:c0 + wd] = False
        elif side == 2:
            w[r0:mid_r, mid_c] = False
        else:
            w[mid_r:r0 + h, mid_c] = False
    # start and target on opposite sides of the island
    sr = (lambda c: c[1] < c0) if rng.random() < 0.5 else (lambda c: c[0] < r0)
    tr = (lambda c: c[1] >= c0 + wd) if sr((r0, c0 - 1)) else (lambda c: c[0] >= r0 + h)
    return w, sr, tr


def diagonal(rng):
    w = np.zeros((N, N), bool)
    for _ in range(int(rng.integers(1, 4))):
        r, c = int(rng.integers(0, N)), int(rng.integers(0, N))
        dr, dc = (1 if rng.random() < 0.5 else -1), (1 if rng.random() < 0.5 else -1)
        length = int(rng.integers(6, 12))
        gap = int(rng.integers(2, length - 2))
        for i in range(length):
            rr, cc = r + i * dr, c + i * dc
            if 0 <= rr < N and 0 <= cc < N and not (gap <= i < gap + 2):
                w[rr, cc] = True
                if 0 <= cc + dc < N:  # thicken so the robot cannot slip between corners
                    w[rr, cc + dc] = True
    return w, None, None


def plus_lattice(rng):
    w = np.zeros((N, N), bool)
    step = int(rng.integers(4, 6))
    off = int(rng.integers(1, 3))
    arm = int(rng.integers(1, 3))
    for r in range(off + 1, N - 1, step):
        for c in range(off + 1, N - 1, step):
            w[max(0, r - arm):r + arm + 1, c] = True
            w[r, max(0, c - arm):c + arm + 1] = True
    return w, None, None


def boxed_start(rng):
    w = np.zeros((N, N), bool)
    h, wd = int(rng.integers(5, 8)), int(rng.integers(5, 8))
    r0, c0 = int(rng.integers(1, N - h)), int(rng.integers(1, N - wd))
    w[r0, c0:c0 + wd] = w[r0 + h - 1, c0:c0 + wd] = True
    w[r0:r0 + h, c0] = w[r0:r0 + h, c0 + wd - 1] = True
    side = int(rng.integers(4))
    if side == 0:
        w[r0, c0 + 1 + int(rng.integers(wd - 2))] = False
    elif side == 1:
        w[r0 + h - 1, c0 + 1 + int(rng.integers(wd - 2))] = False
    elif side == 2:
        w[r0 + 1 + int(rng.integers(h - 2)), c0] = False
    else:
        w[r0 + 1 + int(rng.integers(h - 2)), c0 + wd - 1] = False
    inside = lambda c: r0 < c[0] < r0 + h - 1 and c0 < c[1] < c0 + wd - 1  # noqa: E731
    outside = lambda c: not (r0 <= c[0] < r0 + h and c0 <= c[1] < c0 + wd)  # noqa: E731
    if rng.random() < 0.5:
        return w, inside, outside
    return w, outside, inside


FAMILIES = {"cave": cave, "comb": comb, "tetro": tetrominoes, "funnel": funnel,
            "island": island, "diagonal": diagonal, "plus": plus_lattice, "boxed": boxed_start}


def main(out: str, per_family: int = 5, seed: int = 777) -> None:
    rng = np.random.default_rng(seed)
    lines = []
    for name, make in FAMILIES.items():
        made = 0
        while made < per_family:
            wall, s_in, t_in = make(rng)
            st = place(rng, wall, s_in, t_in)
            if st is None:
                continue
            grid = text(wall, *st)
            arena = parse_grid(grid, name=f"f2_{name}{made}")  # validates (reachable target)
            lines.append(f"{arena.name} {arena.grid}")
            made += 1
    open(out, "w").write("\n".join(lines) + "\n")
    print(f"wrote {len(lines)} arenas to {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "lab_foreign2.txt")
