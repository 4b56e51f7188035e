"""A saturated tanh without the libm call, side by side with the committed kernel.

glibc's ``tanh`` returns exactly +-1.0 for every ``|x| >= 22`` (its own branch, no ``expm1``),
so answering those operands with ``copysign(1.0, x)`` gives the same bits; tanh and its expm1
are 14% of the kernel under perf (kernel_profile.md). Two variants (kernel_ab.py): the wheel
speeds' tanh of the tree output only, and that plus the trees' own tanh instructions.

    python docs/reproduction/bench/tanh_saturation_ab.py [REPEATS]   (from the checkout, in its venv)

Measured 2026-12-22 (tenth session), 20 repeats: identical records; 8 arenas 251 ns/step for
all three (1.002x and 1.004x), one arena 284-285 ns (0.998x, 0.997x). Saturated operands are
too rare in real archive trees to matter, so it was not kept.
"""
import sys

from kernel_ab import compare, load

WHEELS = (
    "return steering_speeds(math.tanh(out), v_max)",
    "return steering_speeds(math.copysign(1.0, out) if abs(out) >= 22.0 else math.tanh(out), v_max)",
)
MEMO = (
    "    if x == reg[m, j] and x != 0.0:\n        return reg[m + 1, j]\n    y = math.tanh(x)",
    "    if abs(x) >= 22.0:\n        return math.copysign(1.0, x)\n"
    "    if x == reg[m, j] and x != 0.0:\n        return reg[m + 1, j]\n    y = math.tanh(x)",
)


def saturate_wheels(text):
    return text.replace(*WHEELS)


def saturate_both(text):
    return saturate_wheels(text).replace(*MEMO)


variants = {
    "committed": load("tanh_main", lambda t: t),
    "saturated wheel tanh": load("tanh_wheels", saturate_wheels),
    "saturated wheel and tree tanh": load("tanh_both", saturate_both),
}
compare(variants, int(sys.argv[1]) if len(sys.argv) > 1 else 20, "committed")
