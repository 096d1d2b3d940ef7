"""A pair of fixed-capacity rooted trees for one bidirectional planning problem.

Tree 0 grows from the start, tree 1 from the goal. Each tree is an array of
``capacity`` slots with a ``size`` counter and parent indices; slot 0 is the
root. Nothing grows: adding to a full tree is refused and reported. Every
function handles one problem; batches come from ``jax.vmap`` at the planner's
entry point. Writes touch one slot (``mode="drop"`` scatters), so a vmapped,
jitted loop updates the trees in place instead of copying them.
"""

from __future__ import annotations

import functools

import jax
import jax.numpy as jnp
from flax import struct

__all__ = ["TreePair", "add", "branch", "init", "nearest", "nearest_within",
           "search_limits"]


@struct.dataclass
class TreePair:
  """Two rooted trees (C slots each) in configuration space R^n.

  Slots ``[0, size[t])`` of tree ``t`` are filled; empty slots hold zeros and
  parent -1.
  """
  nodes: jax.Array   # (2, C, n) configurations; [t, 0] is tree t's root.
  parent: jax.Array  # (2, C) int32 parent slot in the same tree; -1 at roots.
  size: jax.Array    # (2,) int32 filled slots per tree.

  @property
  def capacity(self) -> int:
    return self.nodes.shape[1]


def init(start: jax.Array, goal: jax.Array, capacity: int) -> TreePair:
  """start (n,), goal (n,) -> trees rooted at start (tree 0) and goal (tree 1)."""
  nodes = jnp.zeros((2, capacity) + start.shape, start.dtype)
  nodes = nodes.at[:, 0].set(jnp.stack([start, goal]))
  return TreePair(
      nodes=nodes,
      parent=jnp.full((2, capacity), -1, jnp.int32),
      size=jnp.ones((2,), jnp.int32))


def add(trees: TreePair, t: jax.Array, q: jax.Array, parent: jax.Array,
        enabled: jax.Array) -> tuple[TreePair, jax.Array, jax.Array]:
  """t (), q (n,), parent (), enabled () -> (trees, new slot (), added ()).

  Adds ``q`` as a child of slot ``parent`` of tree ``t`` where ``enabled`` and
  the tree has room; otherwise leaves the trees unchanged (``added`` False).
  """
  idx = trees.size[t]
  added = enabled & (idx < trees.capacity)
  slot = jnp.where(added, idx, trees.capacity)  # out of range -> dropped
  return trees.replace(
      nodes=trees.nodes.at[t, slot].set(q, mode="drop"),
      parent=trees.parent.at[t, slot].set(parent, mode="drop"),
      size=trees.size.at[t].add(added.astype(jnp.int32))), idx, added


def nearest(trees: TreePair, t: jax.Array, q: jax.Array,
            limit: int | None = None,
            cols: tuple[int, int] | None = None) -> jax.Array:
  """t (), q (n,) -> slot () of tree t's filled node nearest to q (2-norm).

  Only slots below the static ``limit`` (default: all) are searched; the
  caller guarantees ``size[t] <= limit``. ``cols = (lo, hi)`` (static)
  measures the distance over coordinates ``lo:hi`` only (the latent planner's
  nodes hold a configuration and its latent code). Ties go to the lowest slot.
  """
  limit = trees.capacity if limit is None else limit
  nodes = trees.nodes[t, :limit]
  if cols is not None:
    nodes, q = nodes[:, cols[0]:cols[1]], q[cols[0]:cols[1]]
  # A sum over the coordinates written out and min-then-first-index instead
  # of argmin: plain elementwise work and reductions over slots, several
  # times faster on CPUs than reducing the short minor axis / argmin's
  # (value, index) pairs.
  d2 = sum(jnp.square(nodes[:, i] - q[i]) for i in range(q.shape[0]))
  slots = jnp.arange(limit)
  d2 = jnp.where(slots < trees.size[t], d2, jnp.inf)
  best = jnp.min(jnp.where(d2 == jnp.min(d2), slots, limit))
  return jnp.minimum(best, trees.size[t] - 1).astype(jnp.int32)


def search_limits(capacity: int, smallest: int = 256) -> tuple[int, ...]:
  """-> static slot limits (doubling, last = capacity) for ``nearest_within``."""
  limits = [capacity]
  while limits[-1] > smallest and limits[-1] % 2 == 0:
    limits.append(limits[-1] // 2)
  return tuple(sorted(limits))


def nearest_within(trees: TreePair, t: jax.Array, q: jax.Array,
                   limits: tuple[int, ...], which: jax.Array,
                   cols: tuple[int, int] | None = None) -> jax.Array:
  """t (), q (n,), which () -> ``nearest`` searching only slots < limits[which].

  ``which`` should be the same for a whole batch (computed outside vmap): then
  ``lax.switch`` stays a branch and the search costs O(limit), not O(C).
  """
  branches = [functools.partial(nearest, limit=limit, cols=cols) for limit in limits]
  return jax.lax.switch(which, branches, trees, t, q)


def branch(trees: TreePair, t: jax.Array,
           idx: jax.Array) -> tuple[jax.Array, jax.Array]:
  """t (), idx () -> (nodes (C, n) from slot idx up to the root, count ()).

  Rows past ``count`` are zero.
  """
  out = jnp.zeros_like(trees.nodes[0])

  def body(carry):
    k, slot, out = carry
    return k + 1, trees.parent[t, slot], out.at[k].set(trees.nodes[t, slot])

  count, _, out = jax.lax.while_loop(
      lambda c: (c[1] >= 0) & (c[0] < trees.capacity), body,
      (jnp.int32(0), jnp.asarray(idx, jnp.int32), out))
  return out, count
