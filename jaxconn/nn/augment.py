"""Null-space augmentation: ``x~ = x + N eps``, ``eps ~ N(0, sigma^2 I_{n-m})``.

``N`` (n, n-m) is the orthonormal basis of ker J(x) stored with each dataset
sample, so the step is tangent to the constraint manifold and the constraint
holds to first order. An optional ``project`` callable (one configuration ->
``(q_proj, ok)``, e.g. a task's Newton projection) pulls the point back onto the
manifold; it is vmapped over the batch here and, where it reports failure,
the unprojected point is kept. Sampling happens on the device, inside the
jitted train step.
"""

from __future__ import annotations

from collections.abc import Callable

import jax
import jax.numpy as jnp

__all__ = ["ProjectFn", "null_space_augment"]

# One configuration (n,) -> (projected configuration (n,), success ()).
ProjectFn = Callable[[jax.Array], tuple[jax.Array, jax.Array]]


def null_space_augment(
    key: jax.Array,
    q: jax.Array,
    nullspace: jax.Array,
    sigma: float | jax.Array,
    project: ProjectFn | None = None,
) -> jax.Array:
  """key, q (B,n), nullspace (B,n,r), sigma () -> augmented q (B,n)."""
  if nullspace.ndim != 3 or nullspace.shape[:2] != q.shape:
    raise ValueError(
        f"nullspace must be (B, n, r) = {q.shape} + (r,), got "
        f"{nullspace.shape}")
  eps = sigma * jax.random.normal(
      key, (q.shape[0], nullspace.shape[2]), q.dtype)
  q_aug = q + jnp.einsum("bnr,br->bn", nullspace, eps)
  if project is None:
    return q_aug
  q_proj, ok = jax.vmap(project)(q_aug)
  ok = jnp.asarray(ok, bool) & jnp.all(jnp.isfinite(q_proj), axis=-1)
  return jnp.where(ok[:, None], q_proj, q_aug)
