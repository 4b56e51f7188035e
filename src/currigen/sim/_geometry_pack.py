"""Packs arenas into the flat axis-aligned segment arrays the kernels read."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ArenaPack:
    """Flat geometry of several arenas.

    Attributes:
        hseg: ``(H, 3)`` horizontal segments ``(y, x_lo, x_hi)``.
        h_ptr: ``(A+1,)`` arena a owns ``hseg[h_ptr[a]:h_ptr[a+1]]``.
        vseg: ``(V, 3)`` vertical segments ``(x, y_lo, y_hi)``.
        v_ptr: ``(A+1,)`` offsets into ``vseg``.
        starts, targets: ``(A, 2)`` in metres.
    """

    hseg: np.ndarray
    h_ptr: np.ndarray
    vseg: np.ndarray
    v_ptr: np.ndarray
    starts: np.ndarray
    targets: np.ndarray


def split_segments(segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Splits ``(n, 4)`` axis-aligned segments into horizontal and vertical rows.

    Raises:
        ValueError: A segment is neither horizontal nor vertical.
    """
    seg = np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    horizontal = seg[:, 1] == seg[:, 3]
    vertical = (seg[:, 0] == seg[:, 2]) & ~horizontal
    if not (horizontal | vertical).all():
        bad = seg[~(horizontal | vertical)][0]
        raise ValueError(
            f"segment {bad.tolist()} is not axis-aligned; the kernels need walls "
            "parallel to the frame"
        )
    h = seg[horizontal]
    v = seg[vertical]
    hrows = np.column_stack([h[:, 1], np.minimum(h[:, 0], h[:, 2]), np.maximum(h[:, 0], h[:, 2])])
    vrows = np.column_stack([v[:, 0], np.minimum(v[:, 1], v[:, 3]), np.maximum(v[:, 1], v[:, 3])])
    return hrows.reshape(-1, 3), vrows.reshape(-1, 3)


def pack_arenas(arenas: Sequence) -> ArenaPack:
    """Packs objects with ``segments``, ``start`` and ``target`` (e.g. ``Arena``)."""
    hs, vs = [], []
    h_ptr = [0]
    v_ptr = [0]
    for arena in arenas:
        h, v = split_segments(arena.segments)
        hs.append(h)
        vs.append(v)
        h_ptr.append(h_ptr[-1] + len(h))
        v_ptr.append(v_ptr[-1] + len(v))
    return ArenaPack(
        hseg=np.ascontiguousarray(np.concatenate(hs) if hs else np.zeros((0, 3))),
        h_ptr=np.array(h_ptr, dtype=np.int64),
        vseg=np.ascontiguousarray(np.concatenate(vs) if vs else np.zeros((0, 3))),
        v_ptr=np.array(v_ptr, dtype=np.int64),
        starts=np.array([a.start for a in arenas], dtype=np.float64).reshape(-1, 2),
        targets=np.array([a.target for a in arenas], dtype=np.float64).reshape(-1, 2),
    )
