"""Java's floating-point functions, for the JGEA-semantics kernel (design §8).

Why: the ``jgea`` profile reproduces the authors' Java simulator, and a 1-ulp difference in an
early ``atan2`` can later flip a comparison, a ternary or a collision
(``tests/data/oracle/README.md``). Java's ``StrictMath`` (and ``Math`` where HotSpot has no
intrinsic) is fdlibm 5.3; glibc's functions differ from it in the last bit now and then. So
``atan2``, ``asin`` and ``tanh`` are ports of fdlibm here, operation for operation; they run
inside numba kernels. ``sin``, ``cos`` and ``log`` stay the platform's: HotSpot uses its own
intrinsics for them, which no portable code reproduces, and glibc's agree with them nearly
always.

The min, max, signum and clip helpers follow ``java.lang.Math`` exactly, including NaN (any NaN
operand gives NaN) and the sign of zero (``min(0.0, -0.0)`` is ``-0.0``).

The fdlibm ports follow this notice, which its licence asks to keep:

    Copyright (C) 1993, 2004 by Sun Microsystems, Inc. All rights reserved.
    Developed at SunSoft, a Sun Microsystems, Inc. business.
    Permission to use, copy, modify, and distribute this software is freely granted, provided
    that this notice is preserved.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from llvmlite import ir
from numba.core import types
from numba.extending import intrinsic

# fdlibm's constants in its own decimal form; each reads back to the bit pattern fdlibm lists
# beside it (tests/domains/navigation/sim/test_jgea_math.py checks the functions bit for bit).
_PI_O_4 = 7.8539816339744827900e-01  # 0x3FE921FB 54442D18
_PI_O_2 = 1.5707963267948965580e00  # 0x3FF921FB 54442D18
_PI = 3.1415926535897931160e00  # 0x400921FB 54442D18
_PI_LO = 1.2246467991473531772e-16  # 0x3CA1A626 33145C07
_ATAN_HI = np.array(
    [
        4.63647609000806093515e-01,
        7.85398163397448278999e-01,
        9.82793723247329054082e-01,
        1.57079632679489655800e00,
    ]
)
_ATAN_LO = np.array(
    [
        2.26987774529616870924e-17,
        3.06161699786838301793e-17,
        1.39033110312309984516e-17,
        6.12323399573676603587e-17,
    ]
)
_AT = np.array(
    [
        3.33333333333329318027e-01,
        -1.99999999998764832476e-01,
        1.42857142725034663711e-01,
        -1.11111104054623557880e-01,
        9.09088713343650656196e-02,
        -7.69187620504482999495e-02,
        6.66107313738753120669e-02,
        -5.83357013379057348645e-02,
        4.97687799461593236017e-02,
        -3.65315727442169155270e-02,
        1.62858201153657823623e-02,
    ]
)
_PIO2_HI = 1.57079632679489655800e00
_PIO2_LO = 6.12323399573676603587e-17
_PIO4_HI = 7.85398163397448278999e-01
_PS = (
    1.66666666666666657415e-01,
    -3.25565818622400915405e-01,
    2.01212532134862925881e-01,
    -4.00555345006794114027e-02,
    7.91534994289814532176e-04,
    3.47933107596021167570e-05,
)
_QS = (
    -2.40339491173441421878e00,
    2.02094576023350569471e00,
    -6.88283971605453293030e-01,
    7.70381505559019352791e-02,
)
_O_THRESHOLD = 7.09782712893383973096e02
_LN2_HI = 6.93147180369123816490e-01
_LN2_LO = 1.90821492927058770002e-10
_INVLN2 = 1.44269504088896338700e00
_Q = (
    -3.33333333333331316428e-02,
    1.58730158725481460165e-03,
    -7.93650757867487942473e-05,
    4.00821782732936239552e-06,
    -2.01099218183624371326e-07,
)
_NEG_ZERO_BITS = -(1 << 63)
_LOW_MASK = 0xFFFFFFFF


@intrinsic
def _bits(typingctx, x):
    """The raw IEEE bits of a float64 as an int64 (Java's ``doubleToRawLongBits``)."""
    if not isinstance(x, types.Float):
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return types.int64(types.float64), codegen


@intrinsic
def _from_bits(typingctx, b):
    """The float64 of raw IEEE bits (Java's ``longBitsToDouble``)."""
    if not isinstance(b, types.Integer):
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return types.float64(types.int64), codegen


@numba.njit(cache=True, error_model="numpy", inline="always")
def _hi(x):
    """fdlibm's ``__HI``: the signed high 32-bit word."""
    return _bits(x) >> 32


@numba.njit(cache=True, error_model="numpy", inline="always")
def _with_hi(x, hi):
    """``x`` with its high word replaced by ``hi`` (fdlibm's ``__HI(x) = hi``)."""
    return _from_bits((np.int64(hi) << 32) | (_bits(x) & _LOW_MASK))


@numba.njit(cache=True, error_model="numpy")
def java_atan(x):
    """fdlibm ``atan`` (s_atan.c)."""
    hx = _hi(x)
    ix = hx & 0x7FFFFFFF
    if ix >= 0x44100000:  # |x| >= 2^66
        if x != x:
            return x + x
        return _ATAN_HI[3] + _ATAN_LO[3] if hx > 0 else -_ATAN_HI[3] - _ATAN_LO[3]
    if ix < 0x3FDC0000:  # |x| < 0.4375
        if ix < 0x3E200000:  # |x| < 2^-29
            return x
        ident = -1
    else:
        x = abs(x)
        if ix < 0x3FF30000:  # |x| < 1.1875
            if ix < 0x3FE60000:  # 7/16 <= |x| < 11/16
                ident = 0
                x = (2.0 * x - 1.0) / (2.0 + x)
            else:  # 11/16 <= |x| < 19/16
                ident = 1
                x = (x - 1.0) / (x + 1.0)
        elif ix < 0x40038000:  # |x| < 2.4375
            ident = 2
            x = (x - 1.5) / (1.0 + 1.5 * x)
        else:  # 2.4375 <= |x| < 2^66
            ident = 3
            x = -1.0 / x
    z = x * x
    w = z * z
    a = _AT
    s1 = z * (a[0] + w * (a[2] + w * (a[4] + w * (a[6] + w * (a[8] + w * a[10])))))
    s2 = w * (a[1] + w * (a[3] + w * (a[5] + w * (a[7] + w * a[9]))))
    if ident < 0:
        return x - x * (s1 + s2)
    z = _ATAN_HI[ident] - ((x * (s1 + s2) - _ATAN_LO[ident]) - x)
    return -z if hx < 0 else z


@numba.njit(cache=True, error_model="numpy")
def java_atan2(y, x):
    """fdlibm ``__ieee754_atan2`` (e_atan2.c): Java's ``Math.atan2``."""
    if x != x or y != y:
        return x + y
    if x == 1.0:
        return java_atan(y)
    hx = _hi(x)
    hy = _hi(y)
    ix = hx & 0x7FFFFFFF
    iy = hy & 0x7FFFFFFF
    m = ((hy >> 31) & 1) | ((hx >> 30) & 2)  # 2 * sign(x) + sign(y)
    if y == 0.0:
        if m <= 1:
            return y  # atan(+-0, +anything) = +-0
        return _PI if m == 2 else -_PI
    if x == 0.0:
        return -_PI_O_2 if hy < 0 else _PI_O_2
    if math.isinf(x):
        if math.isinf(y):
            if m == 0:
                return _PI_O_4
            if m == 1:
                return -_PI_O_4
            return 3.0 * _PI_O_4 if m == 2 else -3.0 * _PI_O_4
        if m == 0:
            return 0.0
        if m == 1:
            return -0.0
        return _PI if m == 2 else -_PI
    if math.isinf(y):
        return -_PI_O_2 if hy < 0 else _PI_O_2
    k = (iy - ix) >> 20
    if k > 60:  # |y/x| > 2^60
        z = _PI_O_2 + 0.5 * _PI_LO
    elif hx < 0 and k < -60:  # |y|/x < -2^60
        z = 0.0
    else:
        z = java_atan(abs(y / x))
    if m == 0:
        return z
    if m == 1:
        return -z
    if m == 2:
        return _PI - (z - _PI_LO)
    return (z - _PI_LO) - _PI


@numba.njit(cache=True, error_model="numpy")
def java_asin(x):
    """fdlibm ``__ieee754_asin`` (e_asin.c): Java's ``Math.asin``."""
    hx = _hi(x)
    ix = hx & 0x7FFFFFFF
    if ix >= 0x3FF00000:  # |x| >= 1
        if abs(x) == 1.0:
            return x * _PIO2_HI + x * _PIO2_LO
        return (x - x) / (x - x)  # NaN
    p0, p1, p2, p3, p4, p5 = _PS
    q1, q2, q3, q4 = _QS
    if ix < 0x3FE00000:  # |x| < 0.5
        if ix < 0x3E400000:  # |x| < 2^-27
            return x
        t = x * x
        p = t * (p0 + t * (p1 + t * (p2 + t * (p3 + t * (p4 + t * p5)))))
        q = 1.0 + t * (q1 + t * (q2 + t * (q3 + t * q4)))
        w = p / q
        return x + x * w
    w = 1.0 - abs(x)
    t = w * 0.5
    p = t * (p0 + t * (p1 + t * (p2 + t * (p3 + t * (p4 + t * p5)))))
    q = 1.0 + t * (q1 + t * (q2 + t * (q3 + t * q4)))
    s = math.sqrt(t)
    if ix >= 0x3FEF3333:  # |x| > 0.975
        w = p / q
        t = _PIO2_HI - (2.0 * (s + s * w) - _PIO2_LO)
    else:
        w = _from_bits(_bits(s) & ~np.int64(_LOW_MASK))
        c = (t - w * w) / (s + w)
        r = p / q
        p = 2.0 * s * r - (_PIO2_LO - 2.0 * c)
        q = _PIO4_HI - 2.0 * w
        t = _PIO4_HI - (p - q)
    return t if hx > 0 else -t


@numba.njit(cache=True, error_model="numpy")
def java_expm1(x):
    """fdlibm ``expm1`` (s_expm1.c)."""
    hx = _hi(x) & 0xFFFFFFFF  # unsigned, as fdlibm holds it
    xsb = hx & 0x80000000
    y = x if xsb == 0 else -x
    hx &= 0x7FFFFFFF
    if hx >= 0x4043687A:  # |x| >= 56 ln2
        if hx >= 0x40862E42:  # |x| >= 709.78...
            if hx >= 0x7FF00000:
                if x != x:
                    return x + x
                return x if xsb == 0 else -1.0
            if x > _O_THRESHOLD:
                return math.inf
        if xsb != 0:  # x < -56 ln2
            return -1.0
    c = 0.0
    if hx > 0x3FD62E42:  # |x| > 0.5 ln2
        if hx < 0x3FF0A2B2:  # and |x| < 1.5 ln2
            if xsb == 0:
                hi = x - _LN2_HI
                lo = _LN2_LO
                k = 1
            else:
                hi = x + _LN2_HI
                lo = -_LN2_LO
                k = -1
        else:
            k = int(_INVLN2 * x + (0.5 if xsb == 0 else -0.5))  # C truncates toward 0
            t = float(k)
            hi = x - t * _LN2_HI
            lo = t * _LN2_LO
        x = hi - lo
        c = (hi - x) - lo
    elif hx < 0x3C900000:  # |x| < 2^-54
        return x
    else:
        k = 0
    q1, q2, q3, q4, q5 = _Q
    hfx = 0.5 * x
    hxs = x * hfx
    r1 = 1.0 + hxs * (q1 + hxs * (q2 + hxs * (q3 + hxs * (q4 + hxs * q5))))
    t = 3.0 - r1 * hfx
    e = hxs * ((r1 - t) / (6.0 - x * t))
    if k == 0:
        return x - (x * e - hxs)
    e = x * (e - c) - c
    e -= hxs
    if k == -1:
        return 0.5 * (x - e) - 0.5
    if k == 1:
        if x < -0.25:
            return -2.0 * (e - (x + 0.5))
        return 1.0 + 2.0 * (x - e)
    if k <= -2 or k > 56:
        y = 1.0 - (e - x)
        y = _with_hi(y, _hi(y) + (k << 20))
        return y - 1.0
    if k < 20:
        t = _with_hi(0.0, 0x3FF00000 - (0x200000 >> k))  # 1 - 2^-k
        y = t - (e - x)
    else:
        t = _with_hi(0.0, (0x3FF - k) << 20)  # 2^-k
        y = x - (e + t)
        y += 1.0
    return _with_hi(y, _hi(y) + (k << 20))


@numba.njit(cache=True, error_model="numpy")
def java_tanh(x):
    """fdlibm ``tanh`` (s_tanh.c): Java's ``StrictMath.tanh``, which the oracle's ``Math.tanh``
    ran (its JVM had the newer tanh intrinsic turned off)."""
    jx = _hi(x)
    ix = jx & 0x7FFFFFFF
    if ix >= 0x7FF00000:  # inf or NaN
        return 1.0 / x + 1.0 if jx >= 0 else 1.0 / x - 1.0
    if ix < 0x40360000:  # |x| < 22
        if ix < 0x3C800000:  # |x| < 2^-55
            return x * (1.0 + x)
        if ix >= 0x3FF00000:  # |x| >= 1
            t = java_expm1(2.0 * abs(x))
            z = 1.0 - 2.0 / (t + 2.0)
        else:
            t = java_expm1(-2.0 * abs(x))
            z = -t / (t + 2.0)
    else:
        z = 1.0
    return z if jx >= 0 else -z


@numba.njit(cache=True, error_model="numpy", inline="always")
def java_min(a, b):
    """``Math.min``: NaN if either is NaN; ``-0.0`` is below ``0.0``."""
    if a != a:
        return a
    if a == 0.0 and b == 0.0 and _bits(b) == _NEG_ZERO_BITS:
        return b
    return a if a <= b else b


@numba.njit(cache=True, error_model="numpy", inline="always")
def java_max(a, b):
    """``Math.max``: NaN if either is NaN; ``0.0`` is above ``-0.0``."""
    if a != a:
        return a
    if a == 0.0 and b == 0.0 and _bits(a) == _NEG_ZERO_BITS:
        return b
    return a if a >= b else b


@numba.njit(cache=True, error_model="numpy", inline="always")
def java_signum(d):
    """``Math.signum``: keeps a zero's sign and NaN."""
    if d == 0.0 or d != d:
        return d
    return 1.0 if d > 0.0 else -1.0


@numba.njit(cache=True, error_model="numpy", inline="always")
def java_clip(v, lo, hi):
    """jnb's ``DoubleRange.clip``: ``Math.min(Math.max(v, lo), hi)``."""
    return java_min(java_max(v, lo), hi)


@numba.njit(cache=True, error_model="numpy", inline="always")
def java_rem(a, b):
    """Java's ``%`` on doubles: C's ``fmod`` (exact; the result has the sign of ``a``), not
    Python's ``%``. ``b`` must be positive and finite.

    ``|a| < 2b``, the common case in the kernel, skips the library call: then the result is
    ``a`` or ``a -+ b``, and that subtraction is exact (Sterbenz's lemma).
    """
    m = abs(a)
    if m < b:
        return a
    if m < 2.0 * b:
        r = a - b if a > 0.0 else a + b
        return r if r != 0.0 else 0.0 * a  # fmod(-b, b) is -0.0
    return np.fmod(a, b)


@numba.njit(cache=True, error_model="numpy", inline="always")
def java_same(a, b):
    """``Double.compare(a, b) == 0``, which a Java record's ``equals`` uses on a double field:
    NaN equals NaN, and ``0.0`` differs from ``-0.0``."""
    if a != a:
        return b != b
    return a == b and _bits(a) == _bits(b) if a == 0.0 else a == b
