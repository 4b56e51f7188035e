"""Four changes suggested by the instruction-level profile, side by side with the committed kernel.

kernel_ip_profile.py (kernel_profile.md, thirteenth session) showed where ``_simulate_program``'s
samples fall. Each variant below keeps every operation and its order, so the records are
identical (kernel_ab.py checks it), and targets one finding:

- *no views in _note_pose*: the exact-repeat check is passed ``ring[j]`` and ``match[j]``, two
  array views a step, whose reference counts numba keeps (NRT_incref/decref are 6.9% of the
  JIT samples); this variant passes the whole arrays and ``j``;
- *single-exit collision*: ``_collides`` returns from inside its loops, and an inlined function
  that does keeps a reference count on its array arguments; this variant has one exit;
- *min chain*: in ``_cast`` the nearest hit is carried through four selects per segment; this
  variant first builds the segment's candidate (its distance or ``cap``) from what does not
  depend on the running best, then keeps the smaller, so one select per segment depends on the
  one before;
- *multiply by 1/half*: the hottest single instruction is the division of a ray's distance by
  half the sensor range; when that is a power of two (0.25 m by default), multiplying by its
  inverse gives the same bits.

    python docs/reproduction/bench/step_variants_ab.py [REPEATS]   (from the checkout, in its venv)

Measured 2026-12-22 (thirteenth session), 16 interleaved repeats, identical records. On 8 arenas
the variants were 1.001x, 0.990x, 1.003x and 1.009x (242-246 ns per step), and on one arena
1.000x, 0.997x, 1.004x and 1.011x (276-280 ns). Earlier calls of each, with 10-12 repeats,
gave the same: 0.99-1.01x. None was kept. The samples sit where the pipeline waits, but
removing that work does not shorten the wait.
"""

import sys

from kernel_ab import compare, load


def sub(text, old, new):
    if "def _simulate_program" not in text:
        return text
    assert old in text, old[:80]
    return text.replace(old, new)


def no_views(t):
    t = sub(
        t,
        "period = _note_pose(ring[j], match[j], k + 1, nx, ny, nth, d, blocked, moved[j])",
        "period = _note_pose(ring, match, j, k + 1, nx, ny, nth, d, blocked, moved[j])",
    )
    t = sub(
        t,
        '''def _note_pose(ring, match, m, x, y, th, d, blocked, moved):
    """Records pose m (after step m-1) and returns the period of an exact repeat, or 0."""
    r = m % _RING
    ring[r, 0] = x
    ring[r, 1] = y
    ring[r, 2] = th
    ring[r, 3] = d
    ring[r, 4] = 1.0 if blocked else 0.0
    if moved:
        # Cycles are looked for only while the robot stands still (where they occur).
        match[:] = 0
        return 0
    for q in range(1, MAX_PERIOD + 1):
        if q > m:
            break
        p = (m - q) % _RING
        if ring[p, 0] == x and ring[p, 1] == y and ring[p, 2] == th:
            match[q] += 1
            if match[q] >= HISTORY:
                return q
        else:
            match[q] = 0
    return 0''',
        '''def _note_pose(ring, match, j, m, x, y, th, d, blocked, moved):
    """Records pose m (after step m-1) and returns the period of an exact repeat, or 0."""
    r = m % _RING
    ring[j, r, 0] = x
    ring[j, r, 1] = y
    ring[j, r, 2] = th
    ring[j, r, 3] = d
    ring[j, r, 4] = 1.0 if blocked else 0.0
    if moved:
        # Cycles are looked for only while the robot stands still (where they occur).
        for q in range(MAX_PERIOD + 1):
            match[j, q] = 0
        return 0
    for q in range(1, MAX_PERIOD + 1):
        if q > m:
            break
        p = (m - q) % _RING
        if ring[j, p, 0] == x and ring[j, p, 1] == y and ring[j, p, 2] == th:
            match[j, q] += 1
            if match[j, q] >= HISTORY:
                return q
        else:
            match[j, q] = 0
    return 0''',
    )
    return t


OLD_COLL = """    for s in range(h0, h1):
        ddy = py - hseg[s, 0]
        if abs(ddy) <= radius:
            if hseg[s, 1] <= px <= hseg[s, 2]:
                return True
            ddx = hseg[s, 1] - px if px < hseg[s, 1] else px - hseg[s, 2]
            if math.sqrt(ddx * ddx + ddy * ddy) <= radius:
                return True
    for s in range(v0, v1):
        ddx = px - vseg[s, 0]
        if abs(ddx) <= radius:
            if vseg[s, 1] <= py <= vseg[s, 2]:
                return True
            ddy = vseg[s, 1] - py if py < vseg[s, 1] else py - vseg[s, 2]
            if math.sqrt(ddx * ddx + ddy * ddy) <= radius:
                return True
    return False"""
NEW_COLL = """    # One exit, so that numba can drop the reference counts of the array arguments.
    hit = False
    s = h0
    while not hit and s < h1:
        ddy = py - hseg[s, 0]
        if abs(ddy) <= radius:
            if hseg[s, 1] <= px <= hseg[s, 2]:
                hit = True
            else:
                ddx = hseg[s, 1] - px if px < hseg[s, 1] else px - hseg[s, 2]
                hit = math.sqrt(ddx * ddx + ddy * ddy) <= radius
        s += 1
    s = v0
    while not hit and s < v1:
        ddx = px - vseg[s, 0]
        if abs(ddx) <= radius:
            if vseg[s, 1] <= py <= vseg[s, 2]:
                hit = True
            else:
                ddy = vseg[s, 1] - py if py < vseg[s, 1] else py - vseg[s, 2]
                hit = math.sqrt(ddx * ddx + ddy * ddy) <= radius
        s += 1
    return hit"""


def single_exit(t):
    if "def _collides" in t:
        assert OLD_COLL in t
        t = t.replace(OLD_COLL, NEW_COLL)
    return t


OLD_H = """            hit = (t >= 0.0) & (t < best) & (hseg[s, 1] <= x) & (x <= hseg[s, 2])
            best = t if hit else best"""
NEW_H = """            ok = (t >= 0.0) & (hseg[s, 1] <= x) & (x <= hseg[s, 2])
            cand = t if ok else cap
            best = cand if cand < best else best"""
OLD_V = """            hit = (t >= 0.0) & (t < best) & (vseg[s, 1] <= y) & (y <= vseg[s, 2])
            best = t if hit else best"""
NEW_V = """            ok = (t >= 0.0) & (vseg[s, 1] <= y) & (y <= vseg[s, 2])
            cand = t if ok else cap
            best = cand if cand < best else best"""


def min_chain(t):
    if "def _cast(" in t:
        assert OLD_H in t and OLD_V in t
        t = t.replace(OLD_H, NEW_H).replace(OLD_V, NEW_V)
    return t


OLD_HALF = "                    obs[r] = d / half - 1.0"
NEW_HALF = "                    obs[r] = (d * inv_half if half_pow2 else d / half) - 1.0"
OLD_SET = "    half = cap / 2.0\n"
NEW_SET = """    half = cap / 2.0
    inv_half = 1.0 / half
    half_pow2 = math.frexp(half)[0] == 0.5  # then d / half == d * (1 / half) exactly
"""


def mul_half(t):
    if "def _simulate_program" in t:
        assert OLD_HALF in t and OLD_SET in t
        t = t.replace(OLD_HALF, NEW_HALF).replace(OLD_SET, NEW_SET, 1)
    return t


variants = {
    "committed": load("sv_main", lambda t: t),
    "no views in _note_pose": load("sv_views", no_views),
    "single-exit collision": load("sv_coll", single_exit),
    "min chain": load("sv_min", min_chain),
    "min chain, multiply by 1/half": load("sv_half", lambda t: mul_half(min_chain(t))),
}
compare(variants, int(sys.argv[1]) if len(sys.argv) > 1 else 12, "committed")
