"""Paths on a constraint manifold: edge interpolation, extraction, shortcutting.

An *edge* between two configurations on the manifold is not the straight chord
but the chord's projection: ``N = ceil(|qb - qa| / spacing)`` evenly spaced
chord points, each projected onto the manifold (``edge_points``). The planner
validates edges through exactly these points and the final path is densified
through them, so the densified path is the curve that was checked. Paths are
fixed-capacity arrays ``(P, n)`` with a waypoint ``count``; rows past it are
zero. Every function handles one problem (vmap for batches) and takes the
problem's functions as closures of one configuration.
"""

from __future__ import annotations

from collections.abc import Callable

import jax
import jax.numpy as jnp

from jaxconn.planning import tree as tree_lib

__all__ = ["edge_points", "extract", "polyline_length", "shortcut", "shortcut_batch",
           "splice"]

# One configuration (n,) -> (projected configuration (n,), success ()).
ProjectFn = Callable[[jax.Array], tuple[jax.Array, jax.Array]]
# (from (n,), to (n,), enabled ()) -> (new waypoints strictly between them
# (S, n), how many are filled (), whether the last one connects to `to` ()).
# Disabled calls must do no work beyond returning "not reached".
SteerFn = Callable[[jax.Array, jax.Array, jax.Array],
                   tuple[jax.Array, jax.Array, jax.Array]]


def edge_points(qa: jax.Array, qb: jax.Array, project: ProjectFn,
                spacing: float, max_segments: int
                ) -> tuple[jax.Array, jax.Array, jax.Array]:
  """qa (n,), qb (n,) -> (points (M+1, n), segments (), ok (M+1,)), M = max_segments.

  ``points[0] = qa``; ``points[k] = project(qa + k/N (qb - qa))`` for
  ``0 < k < N``; ``points[k] = qb`` for ``k >= N``, with
  ``N = ceil(|qb - qa| / spacing)`` in ``[1, M]``. ``ok[k]`` says the
  projection of point k succeeded (True at the ends and padding); every ``ok``
  is False when the edge needs more than M segments.
  """
  length = jnp.linalg.norm(qb - qa)
  need = jnp.ceil(length / spacing)
  segments = jnp.clip(need, 1, max_segments).astype(jnp.int32)
  k = jnp.arange(1, max_segments)
  t = (k / segments).astype(qa.dtype)
  projected, ok = jax.vmap(project)(qa + t[:, None] * (qb - qa))
  interior = k < segments
  inner = jnp.where(interior[:, None], projected, qb)
  points = jnp.concatenate([qa[None], inner, qb[None]])
  ok = jnp.concatenate([jnp.ones((1,), bool), jnp.asarray(ok, bool) | ~interior,
                        jnp.ones((1,), bool)])
  return points, segments, ok & (need <= max_segments)


def extract(trees: tree_lib.TreePair,
            link: jax.Array) -> tuple[jax.Array, jax.Array]:
  """link (2,) -> (path (2C, n) start root ... link[0], link[1] ... goal root, count ()).

  ``link`` holds the slots of tree 0 and tree 1 joined by the connecting edge.
  """
  b0, n0 = tree_lib.branch(trees, jnp.int32(0), link[0])
  b1, n1 = tree_lib.branch(trees, jnp.int32(1), link[1])
  p = jnp.arange(2 * trees.capacity)
  head = p < n0
  rows = jnp.where(head[:, None], b0[jnp.clip(n0 - 1 - p, 0, trees.capacity - 1)],
                   b1[jnp.clip(p - n0, 0, trees.capacity - 1)])
  count = n0 + n1
  return jnp.where((p < count)[:, None], rows, 0), count


def polyline_length(points: jax.Array, count: jax.Array) -> jax.Array:
  """points (P, n), count () -> joint-space (2-norm) length () of points[:count]."""
  seg = jnp.linalg.norm(jnp.diff(points, axis=0), axis=-1)
  return jnp.sum(jnp.where(jnp.arange(seg.shape[0]) < count - 1, seg, 0))


def splice(path: jax.Array, count: jax.Array, i: jax.Array, j: jax.Array,
           seg: jax.Array, k: jax.Array) -> tuple[jax.Array, jax.Array]:
  """path (P, n), count, i, j, seg (S, n), k -> path with (i, j) replaced by seg[:k], new count.

  Waypoints ``i`` and ``j`` are kept; the caller checks that the result fits.
  """
  size, num_seg = path.shape[0], seg.shape[0]
  p = jnp.arange(size)
  from_seg = (p > i) & (p <= i + k)
  src = jnp.where(p <= i, p, p - (i + 1 + k) + j)
  rows = jnp.where(from_seg[:, None], seg[jnp.clip(p - i - 1, 0, num_seg - 1)],
                   path[jnp.clip(src, 0, size - 1)])
  new_count = count - (j - i - 1) + k
  return jnp.where((p < new_count)[:, None], rows, 0), new_count


def _pick(count: jax.Array, key: jax.Array):
  """One shortcut round's choice: -> (i, j, usable, next key)."""
  key, k_i, k_j = jax.random.split(key, 3)
  usable = count >= 3
  i = jax.random.randint(k_i, (), 0, jnp.maximum(count - 2, 1))
  j = jax.random.randint(k_j, (), i + 2, jnp.maximum(count, i + 3))
  return i, j, usable, key


def _accept(path: jax.Array, count: jax.Array, i: jax.Array, j: jax.Array,
            usable: jax.Array, seg: jax.Array, k: jax.Array,
            reached: jax.Array) -> tuple[jax.Array, jax.Array]:
  """Splices path[i], seg[:k], path[j] in where it connects, is shorter and fits."""
  size = path.shape[0]
  pts = jnp.concatenate([path[i][None], seg, path[j][None]])
  # New section: path[i], seg[:k], path[j]; pad rows repeat path[j].
  pts = jnp.where((jnp.arange(pts.shape[0]) <= k)[:, None], pts, path[j])
  new_len = jnp.sum(jnp.linalg.norm(jnp.diff(pts, axis=0), axis=-1))
  old = jnp.linalg.norm(jnp.diff(path, axis=0), axis=-1)
  idx = jnp.arange(size - 1)
  old_len = jnp.sum(jnp.where((idx >= i) & (idx < j), old, 0))
  better = (usable & reached & (new_len < old_len)
            & (count - (j - i - 1) + k <= size))
  new_path, new_count = splice(path, count, i, j, seg, k)
  return jnp.where(better, new_path, path), jnp.where(better, new_count, count)


def shortcut(path: jax.Array, count: jax.Array, key: jax.Array, steer: SteerFn,
             num_iters: int) -> tuple[jax.Array, jax.Array]:
  """path (P, n), count (), key -> (shortened path (P, n), count ()).

  Each of ``num_iters`` rounds picks waypoints ``i < j - 1`` at random, steers
  from ``path[i]`` to ``path[j]`` along the manifold and splices the new
  section in where it connects, is shorter (joint space) and fits. Waypoints
  keep their validity because ``steer`` only returns validated sections.
  A path with ``count < 3`` is returned unchanged (``steer`` is not called
  for it).
  """

  def body(_, carry):
    path, count, key = carry
    i, j, usable, key = _pick(count, key)
    seg, k, reached = steer(path[i], path[j], usable)
    path, count = _accept(path, count, i, j, usable, seg, k, reached)
    return path, count, key

  path, count, _ = jax.lax.fori_loop(0, num_iters, body, (path, count, key))
  return path, count


def shortcut_batch(paths: jax.Array, counts: jax.Array, keys: jax.Array,
                   steer: SteerFn, num_iters: int) -> tuple[jax.Array, jax.Array]:
  """paths (G, P, n), counts (G,), keys (G, ...) -> ``shortcut`` of every row.

  ``steer`` takes and returns the batch: (from (G, n), to (G, n), enabled
  (G,)) -> (sections (G, S, n), filled (G,), reached (G,)), so that it can
  size its work by the whole batch (``jaxconn.planning.cbirrt`` bounds its
  edge checks by the longest step in the batch). Row g's result equals
  ``shortcut(paths[g], counts[g], keys[g], steer_g, num_iters)`` for the
  per-row steer that ``steer`` applies to row g.
  """

  def body(_, carry):
    paths, counts, keys = carry
    i, j, usable, keys = jax.vmap(_pick)(counts, keys)
    rows = jnp.arange(paths.shape[0])
    seg, k, reached = steer(paths[rows, i], paths[rows, j], usable)
    paths, counts = jax.vmap(_accept)(paths, counts, i, j, usable, seg, k, reached)
    return paths, counts, keys

  paths, counts, _ = jax.lax.fori_loop(0, num_iters, body, (paths, counts, keys))
  return paths, counts
