"""A shared work counter for the batch kernel's threads: dynamic scheduling by hand.

Why: numba's ``prange`` hands each thread one contiguous block of iterations, and
``numba.parallel_chunksize`` did not change that here (numba 0.68, OpenMP and workqueue
layers alike; ``docs/reproduction/bench/README.md`` records it). Programs differ in cost
by 10x, and the evaluator orders them costliest first, so one thread got all the expensive
ones: two threads ran a full run only 1.65x faster than one. Instead, the kernel starts one
worker per thread and each worker claims the next program from this counter until none is
left. Which thread runs a program never changes its result.

numba has no atomic operations for the CPU, so :func:`claim_next` emits LLVM's ``atomicrmw``
itself.
"""

from __future__ import annotations

from numba.core import cgutils, types
from numba.extending import intrinsic


@intrinsic
def claim_next(typingctx, counter):
    """Atomically adds 1 to ``counter[0]`` (an int64 array) and returns its old value."""
    if not (isinstance(counter, types.Array) and counter.dtype == types.int64):
        return None

    def codegen(context, builder, signature, args):
        array_type = signature.args[0]
        array = context.make_array(array_type)(context, builder, args[0])
        zero = context.get_constant(types.intp, 0)
        ptr = cgutils.get_item_pointer(context, builder, array_type, array, [zero])
        one = context.get_constant(types.int64, 1)
        # Monotonic is enough: the counter orders nothing else, each program's inputs are
        # written before the parallel region starts and its outputs read after it ends.
        return builder.atomic_rmw("add", ptr, one, "monotonic")

    return types.int64(counter), codegen
