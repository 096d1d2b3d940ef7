"""Encoder phi and SimCLR projection head (flax linen).

* Input standardisation ``(q - mean) / std`` with ``mean`` and ``std`` kept in
  the non-trainable ``'norm'`` variable collection: they are set once from the
  training set (:func:`init_variables`), saved with the params in checkpoints
  and bundles, and never recomputed at query time.
* Encoder: a 4-layer MLP -- ``len(hidden)`` (3 in the configs) Dense + ReLU
  layers and a final *linear* Dense layer to ``feature_dim``. Its output is the
  feature phi(q) that queries use (eq. 3).
* Projection head: Dense(proj_hidden) + ReLU + Dense(proj_dim). The InfoNCE
  loss is applied to its output (SimCLR convention); the head is discarded by
  queries, though it is kept in the bundle.

With ``hidden=(256, 256, 256)`` the dual-arm models (n = 14, d = 64) have about
156 k float32 parameters, ~610 KB: the paper's "approximately 600 KB".
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import flax.linen as nn
import jax
import jax.numpy as jnp
import numpy as np

__all__ = ["ConnectivityModel", "Encoder", "init_variables", "num_params"]


class Encoder(nn.Module):
  """q (..., n) -> standardised -> 4-layer MLP -> feature (..., feature_dim)."""

  hidden: Sequence[int]
  feature_dim: int

  @nn.compact
  def __call__(self, q: jax.Array) -> jax.Array:
    n = q.shape[-1]
    mean = self.variable("norm", "mean", jnp.zeros, (n,), jnp.float32)
    std = self.variable("norm", "std", jnp.ones, (n,), jnp.float32)
    h = (q - mean.value) / std.value
    for i, width in enumerate(self.hidden):
      h = nn.relu(nn.Dense(width, name=f"dense_{i}")(h))
    return nn.Dense(self.feature_dim, name=f"dense_{len(self.hidden)}")(h)


class ConnectivityModel(nn.Module):
  """q (..., n) -> (feature (..., feature_dim), projection (..., proj_dim))."""

  hidden: Sequence[int]
  feature_dim: int
  proj_hidden: int
  proj_dim: int

  def setup(self):
    self.encoder = Encoder(self.hidden, self.feature_dim)
    self.head = [nn.Dense(self.proj_hidden), nn.Dense(self.proj_dim)]

  def embed(self, q: jax.Array) -> jax.Array:
    """q (..., n) -> feature phi(q) (..., feature_dim)."""
    return self.encoder(q)

  def __call__(self, q: jax.Array) -> tuple[jax.Array, jax.Array]:
    feature = self.encoder(q)
    z = self.head[1](nn.relu(self.head[0](feature)))
    return feature, z


def init_variables(model: ConnectivityModel, key: jax.Array,
                   q_train: np.ndarray) -> dict[str, Any]:
  """key, q_train (N,n) -> {'params', 'norm': {'encoder': {'mean', 'std'}}}.

  ``std`` is floored at 1e-6 so a joint that never moves does not divide by 0.
  """
  q_train = np.asarray(q_train, np.float64)
  variables = model.init(key, jnp.zeros((1, q_train.shape[1]), jnp.float32))
  norm = {"encoder": {
      "mean": jnp.asarray(q_train.mean(0), jnp.float32),
      "std": jnp.asarray(np.maximum(q_train.std(0), 1e-6), jnp.float32)}}
  return {"params": variables["params"], "norm": norm}


def num_params(tree: Any) -> int:
  """Total number of scalars in a pytree of arrays."""
  return int(sum(np.size(x) for x in jax.tree_util.tree_leaves(tree)))
