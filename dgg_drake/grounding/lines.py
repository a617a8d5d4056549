"""Lines of objects beyond the plain rows of scene_geometry.rows: lines that do not run along a
side of the table ("the diagonal line", "the slanted line of blocks going corner to corner"),
and rows of a grid with an empty place in them ("the front row" of a grid of four places with
three blocks). A row noun can ground to them and selectors count among their members as they
count in a row."""

from __future__ import annotations

import numpy as np

OBLIQUE_MIN_MEMBERS = 4
"""A line across the table is at least this many objects: three objects in clutter fall on some
slanted line by chance far more often than four evenly spaced ones do."""
OBLIQUE_DEPTH_M = 0.02
"""Every member of a line across the table is at most this far from the line through its ends
[m]: laid out by hand, not three or four objects that happen to be roughly in line."""
OBLIQUE_MIN_ANGLE_DEG = 15.0
"""A line whose direction is within this angle of a side of the table is a row along that side
(scene_geometry.rows finds those)."""
EVEN_SPACING_RATIO = 1.3
"""Neighbours along a line across the table are evenly spaced: the largest gap at most this many
times the smallest (a line someone laid out, not objects that happen to line up)."""


EMPTY_PLACE_RATIO = (1.8, 2.2)
"""A gap between two evenly spaced runs of one line is one empty place when it is this many times
their spacing (between these bounds): a grid's row with a block missing is still one row."""


def across_empty_places(runs: list[list[int]], along: np.ndarray) -> list[list[int]]:
    """`runs` (object indices in order along one line, split where neighbours are far apart) with
    neighbouring runs joined where the gap between them is one empty place of their spacing.

    Args:
        runs: Runs of one line, in order; each run's members in order along it.
        along: (N,) every object's coordinate along the line [m].
    """
    out = [list(runs[0])] if runs else []
    for run in runs[1:]:
        previous = out[-1]
        steps = [*np.diff(along[previous]), *np.diff(along[run])]
        gap = along[run[0]] - along[previous[-1]]
        if steps and min(steps) > 1e-6 and max(steps) <= EVEN_SPACING_RATIO * min(steps):
            spacing = float(np.mean(steps))
            if EMPTY_PLACE_RATIO[0] * spacing <= gap <= EMPTY_PLACE_RATIO[1] * spacing:
                out[-1] = [*previous, *run]
                continue
        out.append(list(run))
    return out


def without_columns(*directions: list[tuple[int, ...]]) -> list[tuple[int, ...]]:
    """The lines of each direction (lists of lines along the table's two axes), less the columns
    of a grid: a line every member of which stands in a line of the other direction, when that
    direction has more lines than its own ("the front row" of a three-by-four grid is one of its
    three rows; the lines crossing them are its columns, not rows between them)."""
    out: list[tuple[int, ...]] = []
    for own, lines in enumerate(directions):
        others = [line for k, group in enumerate(directions) if k != own for line in group]
        crossed = {i for line in others for i in line}
        for line in lines:
            if len(others) > len(lines) and all(i in crossed for i in line):
                continue
            out.append(line)
    return out


def oblique_lines(
    local: np.ndarray, candidates: list[int], gap: float, existing: list[tuple[int, ...]]
) -> list[tuple[int, ...]]:
    """Straight, evenly spaced runs of >= OBLIQUE_MIN_MEMBERS of `candidates` whose direction is
    at least OBLIQUE_MIN_ANGLE_DEG from both table axes, each as sorted indices, not a subset of
    a line in `existing` or of another found here.

    Args:
        local: (N, 2) object centres in the table's frame [m].
        candidates: Indices of the objects that may stand in a line.
        gap: Largest distance between neighbours along the line [m].
        existing: Lines already found (the rows along the table's sides).
    """
    found: list[tuple[int, ...]] = []
    index = np.asarray(candidates, dtype=int)
    if len(index) < OBLIQUE_MIN_MEMBERS:
        return found
    points = local[index]
    for a, b in _neighbour_pairs(points, gap):
        run = _run_through(points, a, b, points[b] - points[a], OBLIQUE_DEPTH_M, gap)
        if run is not None:
            line = tuple(sorted(int(index[k]) for k in run))
            if line not in found:
                found.append(line)
    known = [set(line) for line in existing]
    maximal = [line for line in found if not any(set(line) < set(other) for other in found)]
    return [line for line in maximal if not any(set(line) <= other for other in known)]


def _neighbour_pairs(points: np.ndarray, gap: float) -> list[tuple[int, int]]:
    """Pairs (a, b), a < b, of `points` (n, 2) that may be neighbours of a line across the table:
    at most `gap` apart, at least OBLIQUE_MIN_ANGLE_DEG from both axes, and with another point
    about one step further along on either side (an evenly spaced line has one), all at once."""
    offset = points[None, :, :] - points[:, None, :]  # [a, b] = b - a
    length = np.linalg.norm(offset, axis=2)
    min_sine = np.sin(np.radians(OBLIQUE_MIN_ANGLE_DEG))
    with np.errstate(invalid="ignore", divide="ignore"):
        sines = np.abs(offset) / length[:, :, None]
    pairs = np.triu(np.ones_like(length, dtype=bool), 1) & (length > 1e-6) & (length <= gap)
    pairs &= sines.min(axis=2, initial=np.inf, where=np.isfinite(sines)) >= min_sine
    tolerance = (EVEN_SPACING_RATIO - 1.0) * length + 2 * OBLIQUE_DEPTH_M
    ahead = points[None, :, :] + offset  # one step past b
    behind = points[:, None, :] - offset  # one step before a
    near_ahead = np.linalg.norm(ahead[:, :, None, :] - points[None, None, :, :], axis=3).min(axis=2) <= tolerance
    near_behind = np.linalg.norm(behind[:, :, None, :] - points[None, None, :, :], axis=3).min(axis=2) <= tolerance
    a, b = np.nonzero(pairs & (near_ahead | near_behind))
    return list(zip(a.tolist(), b.tolist()))


def _run_through(points: np.ndarray, a: int, b: int, u: np.ndarray, depth: float, gap: float) -> list[int] | None:
    """The members (indices into `points`) of the straight, evenly spaced run through neighbours
    a and b along direction u (any length), or None if there is none of OBLIQUE_MIN_MEMBERS."""
    u = u / np.linalg.norm(u)
    normal = np.array([-u[1], u[0]])
    relative = points - points[a]
    along, across = relative @ u, relative @ normal
    near = np.flatnonzero(np.abs(across) <= 2 * depth)  # the straightness check below is exact
    near = near[np.argsort(along[near], kind="stable")]
    runs: list[list[int]] = [[]]
    for k in near:
        if runs[-1] and along[k] - along[runs[-1][-1]] > gap:
            runs.append([])
        runs[-1].append(int(k))
    run = next(r for r in runs if a in r)
    if len(run) < OBLIQUE_MIN_MEMBERS or b not in run:
        return None
    steps = np.diff(along[run])
    if steps.min() <= 1e-6 or steps.max() > EVEN_SPACING_RATIO * steps.min():
        return None
    # Straight: every member within `depth` of the line through the run's two ends.
    ends = points[run[-1]] - points[run[0]]
    direction = ends / np.linalg.norm(ends)
    off = (points[run] - points[run[0]]) @ np.array([-direction[1], direction[0]])
    if np.abs(off).max() > depth:
        return None
    return run


PARALLEL_MAX_ANGLE_DEG = 20.0
"""Two lines whose directions are at most this far apart are parallel: rows of one layout."""


def parallel_to(points: np.ndarray, lines: list, index: int) -> tuple[list, int]:
    """(the lines parallel to lines[index], in their order, with it among them; its index there),
    or (lines, index) when no other line is parallel to it.

    Args:
        points: (N, 2) object centres [m].
        lines: Lines of object indices.
        index: The line the others are compared with.
    """
    directions = [_direction(points[list(line)]) for line in lines]
    cosine = np.cos(np.radians(PARALLEL_MAX_ANGLE_DEG))
    keep = [k for k, d in enumerate(directions) if abs(float(d @ directions[index])) >= cosine]
    if len(keep) < 2:
        return lines, index  # a line alone in its direction ("the row by me" of an L) is ranked among all
    return [lines[k] for k in keep], keep.index(index)


def _direction(points: np.ndarray) -> np.ndarray:
    """(2,) unit direction of the line through `points` (k, 2), k >= 2: its principal axis."""
    centred = points - points.mean(axis=0)
    return np.linalg.svd(centred, full_matrices=False)[2][0]
