"""Step 2 of the planner (:mod:`paperrepro.studies.planning`): the discrete search over level sequences.

Every sequence of levels on the grid from ``phi = 0`` back to ``phi = 0`` is composed in SE(2) from the
stroke primitives (:func:`paperrepro.studies.segments.primitive_table`): all of a given number of segments
(:func:`sequences`), every cycle of a few segments (:func:`cycles`).  :func:`beam_search` chains cycles
and completes each chain with the cycle nearest (k-d tree) to what is left of the target (meet in the
middle); :func:`reach_bound` is the necessary condition checked before any search.
"""

from __future__ import annotations

import numpy as np

from paperrepro.studies.segments import compose, relative

__all__ = ["BEAM", "CYCLE_SEGMENTS", "STEP_SEGMENTS", "sequences", "cycles", "beam_search", "reach_bound"]

BEAM = 40  # chains of cycles kept per depth of the beam search
CYCLE_SEGMENTS = 4  # cycles (0 -> ... -> 0) of up to this many segments are enumerated
STEP_SEGMENTS = 3  # chains are extended by cycles of up to this many segments


def sequences(table: np.ndarray, grid, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Every level sequence of ``n`` segments from ``phi = 0`` back to ``phi = 0``, composed.

    Returns
    -------
    full : ndarray (m, n + 1) of int
        Level indices into ``grid`` (first and last the index of 0; no level repeated consecutively), in
        lexicographic order of the interior indices.
    poses : ndarray (m, 3)
        The composed SE(2) motion of each (m, m, rad).
    """
    g = len(grid)
    zero = int(np.argmin(np.abs(np.asarray(grid))))
    # level by level: every prefix is composed once and then extended by every next level (lexicographic
    # order kept), each sequence's poses the same left-to-right products as composing it alone
    full = np.full((1, 1), zero, dtype=np.int64)
    pose = np.zeros((1, 3))
    for k in range(n):
        nxt = np.arange(g, dtype=np.int64) if k < n - 1 else np.array([zero], dtype=np.int64)
        src = np.repeat(np.arange(len(full)), len(nxt))
        step = np.tile(nxt, len(full))
        keep = step != full[src, -1]
        src, step = src[keep], step[keep]
        pose = compose(pose[src], table[full[src, -1], step])
        full = np.concatenate([full[src], step[:, None]], axis=1)
    return full, pose


def cycles(
    table: np.ndarray, grid, max_segments: int = CYCLE_SEGMENTS, min_segments: int = 2
) -> tuple[list, np.ndarray]:
    """Every level sequence from ``phi = 0`` back to ``phi = 0`` of ``min_segments .. max_segments`` segments, composed.

    Returns
    -------
    seqs : list of tuple of int
        Level indices into ``grid`` (first and last the index of 0; no level repeated consecutively).
    poses : ndarray (n, 3)
        The composed SE(2) motion of each (m, m, rad).
    """
    seqs, poses = [], []
    for n in range(min_segments, max_segments + 1):
        full, pose = sequences(table, grid, n)
        seqs.extend(map(tuple, full.tolist()))
        poses.append(pose)
    return seqs, np.concatenate(poses)


def _embed(pose: np.ndarray, length: float) -> np.ndarray:
    """Points ``(x, y, L cos theta, L sin theta)``: Euclidean distance there ~ the pose error with theta wrapped."""
    return np.stack([pose[..., 0], pose[..., 1], length * np.cos(pose[..., 2]), length * np.sin(pose[..., 2])], -1)


def beam_search(table: np.ndarray, grid, target, n_max: int, length: float = 1.0, beam: int = BEAM) -> list:
    """Sequences of cycles (:func:`cycles`) whose composed motion approaches ``target``, shortest first.

    A plan is a chain of cycles ``c_1 ... c_k`` then a last cycle ``c`` chosen as the nearest (k-d tree over
    every cycle) to ``(c_1 ... c_k)^-1 target`` (meet in the middle).  At each depth the ``beam`` chains whose
    best completion is nearest the target are extended by every cycle of at most :data:`STEP_SEGMENTS`
    segments.

    Parameters
    ----------
    table : ndarray (G, G, 3)
        :func:`paperrepro.studies.segments.primitive_table`.
    grid : sequence of float
        Its levels (rad); must contain 0.
    target : (3,) array
        ``(X, Y, Theta)`` (m, m, rad).
    n_max : int
        Most segments of a plan.
    length : float
        Metres per radian in the pose error.
    beam : int
        Chains kept per depth.

    Returns
    -------
    list of (float, tuple)
        ``(composed error, levels)`` of the complete plans found, ordered by number of segments, then error.
    """
    from scipy.spatial import cKDTree

    grid = np.asarray(grid, dtype=float)
    target = np.asarray(target, dtype=float)
    seqs, poses = cycles(table, grid)
    lengths = np.array([len(q) - 1 for q in seqs])
    tree = cKDTree(_embed(poses, length))
    steps = np.flatnonzero(lengths <= STEP_SEGMENTS)
    found = []
    chains = [((), np.zeros(3), 0)]  # (cycle indices, pose, segments)
    seen = set()
    while chains:
        at = np.array([c[1] for c in chains])
        dist, idx = tree.query(_embed(relative(at, target), length), k=8)
        for (chain, _pose, n), ds, js in zip(chains, dist, idx):
            for d, j in zip(ds, js):
                if n + lengths[j] <= n_max:
                    key = (*chain, j)
                    if key not in seen:
                        seen.add(key)
                        found.append((float(d), n + int(lengths[j]), key))
        # extend every chain by every short cycle, keep those whose completion is nearest
        src = np.repeat(np.arange(len(chains)), len(steps))
        nxt = np.tile(steps, len(chains))
        seg = np.array([chains[i][2] for i in src]) + lengths[nxt]
        ok = seg + 2 <= n_max  # room for a last cycle
        src, nxt, seg = src[ok], nxt[ok], seg[ok]
        if not len(src):
            break
        new = compose(at[src], poses[nxt])
        d, _ = tree.query(_embed(relative(new, target), length), k=1)
        sel = np.argsort(d)[:beam]
        chains = [((*chains[src[i]][0], int(nxt[i])), new[i], int(seg[i])) for i in sel]
    tail: dict = {}  # cycle index -> its levels after the first (rad): chains share cycles, each is looked up once
    out = []
    for d, _n, key in sorted(found, key=lambda r: (r[1], r[0])):
        levels = [0.0]
        for j in key:
            if j not in tail:
                tail[j] = tuple(float(v) for v in grid[list(seqs[j][1:])])
            levels.extend(tail[j])
        out.append((d, tuple(levels)))
    return out


def reach_bound(table: np.ndarray, n: int) -> tuple[float, float]:
    """Largest distance (m) and rotation (rad) any ``n`` segments can produce: ``n`` times the largest primitive.

    A necessary condition only (a segment's motion depends on its levels alone, so ``n`` of them move at
    most ``n`` times the largest single one).
    """
    return n * float(np.hypot(table[..., 0], table[..., 1]).max()), n * float(np.abs(table[..., 2]).max())
