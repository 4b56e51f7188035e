"""Arenas: the cases of the navigation domain.

An arena is written in one of two formats. A **grid** (the LLM's format) is a 1 m x 1 m room
written as a 15 x 15 grid string, rows joined by ``|``, with row 0 at the top. Cells are ``s``
(start, exactly one), ``t`` (target, exactly one), ``w`` (wall) and ``e`` (empty), and the
target must be reachable from the start through non-wall cells.
:func:`parse_grid` validates a grid (reporting every problem at once, as an :class:`ArenaError`
whose ``problems`` say where and how to fix) and builds an :class:`Arena`, whose ``segments``
follow JGEA's ``Arena.fromGrid``: the frame, then one zero-thickness segment per maximal wall run.
An **arena of segments** (:class:`SegmentArena`, :func:`parse_segments`) has any extent, walls
at any angle, and a start and a target that are points or ranges, written on one line as
``extent W H; start X Y; target X Y; wall X1 Y1 X2 Y2; ...`` in metres with y downward (JGEA's
frame). :func:`parse_arena` reads either. Both kinds give their geometry to the kernels as an
:class:`ArenaGeometry`: ``paper_geometry()`` (y upward, today's kernel; the same arrays as
``segments``, ``start`` and ``target``) and ``jgea_geometry(cell_size)`` (metres, y downward).

Around that value:

* arena files, one ``name grid`` per line: :func:`load_arenas`, :func:`parse_arena_text`,
  :func:`dump_arenas`, :func:`save_arenas`;
* built-in sets shipped with the package (``expert``, ``classic``, the authors' ``jgea-train``,
  and the held-out test sets of :data:`TEST_SETS`): :func:`load_builtin`,
  :func:`builtin_names`, :func:`builtin_path`, :func:`held_out_reason`, and
  :func:`resolve_arenas` for specs such as ``builtin:expert`` or a file path;
* drawing arenas and trajectories to PNG: :func:`render_arenas` (imports matplotlib only when
  called);
* generating and editing arenas, always valid and deterministic given a ``numpy`` Generator:
  :func:`random_arena` (straight wall runs), :func:`generate_arena` (structured motifs of the
  :data:`ARENA_KINDS`: barriers, U-traps, corridors, rooms, mazes, ... with a difficulty
  knob), :func:`mutate_arena`, and :func:`minimal_repair`, which turns any string
  into a valid arena and lists what it changed.

Example:
    >>> from currigen.domains.navigation.arena import load_builtin, parse_grid
    >>> arena = load_builtin("expert")[1]
    >>> arena.name, arena.start_cell, arena.segments.shape
    ('single_barrier', (12, 7), (5, 4))
"""

from currigen.domains.navigation.arena._arena import Arena, parse_grid
from currigen.domains.navigation.arena._builtin import (
    TEST_SETS,
    UnknownArenaSetError,
    builtin_description,
    builtin_names,
    builtin_path,
    held_out_reason,
    load_builtin,
    resolve_arenas,
)
from currigen.domains.navigation.arena._files import (
    ArenaFileError,
    LineError,
    dump_arenas,
    load_arenas,
    parse_arena_text,
    save_arenas,
)
from currigen.domains.navigation.arena._geometry import CELL, cell_centre
from currigen.domains.navigation.arena._grid import SIZE, ArenaError, GridProblem
from currigen.domains.navigation.arena._kernel_geometry import (
    JGEA_CELL_SIZE,
    ArenaGeometry,
    jgea_grid_geometry,
)
from currigen.domains.navigation.arena._motifs import ARENA_KINDS, describe_kind, generate_arena
from currigen.domains.navigation.arena._mutate import mutate_arena
from currigen.domains.navigation.arena._parse import AnyArena, parse_arena
from currigen.domains.navigation.arena._random import random_arena
from currigen.domains.navigation.arena._reach import ROBOT_RADIUS, solvable
from currigen.domains.navigation.arena._render import render_arenas, sheet_size_px
from currigen.domains.navigation.arena._repair import minimal_repair
from currigen.domains.navigation.arena._segment_arena import SegmentArena, parse_segments
from currigen.domains.navigation.arena._segment_text import is_segment_text

__all__ = [
    "ARENA_KINDS",
    "CELL",
    "JGEA_CELL_SIZE",
    "ROBOT_RADIUS",
    "SIZE",
    "TEST_SETS",
    "AnyArena",
    "Arena",
    "ArenaError",
    "ArenaFileError",
    "ArenaGeometry",
    "GridProblem",
    "LineError",
    "SegmentArena",
    "UnknownArenaSetError",
    "builtin_description",
    "builtin_names",
    "builtin_path",
    "cell_centre",
    "describe_kind",
    "dump_arenas",
    "generate_arena",
    "held_out_reason",
    "is_segment_text",
    "jgea_grid_geometry",
    "load_arenas",
    "load_builtin",
    "minimal_repair",
    "mutate_arena",
    "parse_arena",
    "parse_arena_text",
    "parse_grid",
    "parse_segments",
    "random_arena",
    "render_arenas",
    "sheet_size_px",
    "resolve_arenas",
    "save_arenas",
    "solvable",
]
