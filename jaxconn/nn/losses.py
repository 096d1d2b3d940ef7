"""Multi-scale supervised InfoNCE (equations (1)-(2) of the paper).

Conventions (the paper leaves them open; the NumPy reference in
``tests/test_losses.py`` follows the same ones):

* The batch holds ``B`` anchors ``x_i`` and their null-space augmented views
  ``x~_i``: ``2B`` embeddings, view of row ``i`` is row ``i + B`` (and back).
* **Symmetric anchoring** (SimCLR's NT-Xent): every one of the ``2B``
  embeddings is an anchor, so both views receive gradient.
* Positives of anchor ``a`` at scale ``k``: every ``b != a`` of the ``2B`` set
  with ``y_b^(k) == y_a^(k) != -1``, plus ``a``'s own other view (always).
  A noise anchor (label -1) has only its view; noise points are never
  positives of each other.
* Denominator: every ``b != a`` of the ``2B`` set (both views).
* The positive term is ``log sum_{b in P} exp(s_ab / tau)`` -- the sum sits
  *inside* the log exactly as in eq. (1) (SupCon's ``L_in``), not an average
  of per-positive logs.
* **Mean over anchors**, not the paper's sum: the loss is then independent of
  the batch size (it equals the paper's sum divided by ``2B``; with Adam the
  constant factor does not change the updates apart from Adam's epsilon).
* Scales are combined as ``sum_k lambda_k L^(k)`` with ``lambda_k >= 0``,
  ``sum_k lambda_k = 1``, checked on the host by :func:`scale_weights`.

Cost: one ``exp`` of the (2B, 2B) similarity matrix serves all K scales;
the per-scale positive sums are row-wise dot products with a (K, B, B) label
mask (the two views share labels), about 6x faster on a CPU than K masked
``logsumexp`` passes over (K, 2B, 2B). Each row is shifted by its maximum, so
nothing overflows; a row always has at least one positive (its view), so
nothing is NaN.
"""

from __future__ import annotations

from collections.abc import Sequence

import jax
import jax.numpy as jnp
import numpy as np

__all__ = ["multiscale_info_nce", "scale_weights"]


def scale_weights(num_scales: int,
                  weights: Sequence[float] | None = None) -> np.ndarray:
  """Validated lambda_k: (K,) float32, uniform when ``weights`` is None."""
  if num_scales < 1:
    raise ValueError(f"need at least one label scale, got {num_scales}")
  if weights is None:
    return np.full((num_scales,), 1.0 / num_scales, np.float32)
  w = np.asarray(weights, np.float64)
  if w.shape != (num_scales,):
    raise ValueError(
        f"scale_weights has shape {w.shape}, expected ({num_scales},): one "
        "lambda_k per pseudo-label scale")
  if not np.all(np.isfinite(w)) or np.any(w < 0):
    raise ValueError(f"scale_weights must be finite and >= 0, got {w.tolist()}")
  if abs(w.sum() - 1.0) > 1e-6:
    raise ValueError(
        f"scale_weights must sum to 1 (eq. 2), got sum {w.sum():.6g} for "
        f"{w.tolist()}")
  return w.astype(np.float32)


def multiscale_info_nce(
    z_anchor: jax.Array,
    z_view: jax.Array,
    labels: jax.Array,
    weights: jax.Array,
    tau: float | jax.Array,
) -> tuple[jax.Array, jax.Array]:
  """(B,p), (B,p), (K,B) int, (K,), () -> (loss (), per-scale losses (K,)).

  Pure and jit-compatible (it is jitted as part of the train step). ``labels``
  are the pseudo-labels of the anchors (-1 = noise); the views share them.
  """
  b = z_anchor.shape[0]
  if z_view.shape != z_anchor.shape:
    raise ValueError(f"views {z_view.shape} != anchors {z_anchor.shape}")
  if labels.ndim != 2 or labels.shape[1] != b:
    raise ValueError(f"labels must be (K, {b}), got {labels.shape}")
  z = jnp.concatenate([z_anchor, z_view], axis=0)  # (2B, p)
  z = z * jax.lax.rsqrt(jnp.maximum(jnp.sum(z * z, -1, keepdims=True), 1e-24))
  idx = jnp.arange(2 * b)
  view = (idx + b) % (2 * b)
  # Cosine similarity / tau, the anchor itself excluded (-inf).
  logits = jnp.where(idx[:, None] != idx[None, :], (z @ z.T) / tau, -jnp.inf)
  shift = jax.lax.stop_gradient(jnp.max(logits, axis=-1, keepdims=True))
  e = jnp.exp(logits - shift)  # (2B, 2B) in [0, 1], one exp for all scales
  log_den = jnp.log(jnp.sum(e, axis=-1))  # >= log 1: the row max is in it

  # Both views share the labels, so fold the column halves first:
  # e2[h, i, j] = e[hB + i, j] + e[hB + i, B + j] (both views of sample j).
  # Then for j == i it holds exactly the view term (e_aa = 0), and the
  # positives of row hB + i at scale k are {j : same_k[i, j]}.
  e2 = (e[:, :b] + e[:, b:]).reshape(2, b, b)
  i = jnp.arange(b)
  same = ((labels[:, :, None] == labels[:, None, :]) & (labels[:, :, None] >= 0)
          | (i[:, None] == i[None, :])[None])  # (K, B, B)
  num = jnp.einsum("kij,hij->khi", same.astype(e.dtype), e2).reshape(-1, 2 * b)
  # For tau < ~2/87 `num` can underflow in float32; it is never below the
  # view's own term, which then stands in for it (safe log: no inf * 0).
  ok = num > 0
  log_num = jnp.maximum(
      jnp.where(ok, jnp.log(jnp.where(ok, num, 1.0)), -jnp.inf),
      (logits[idx, view] - shift[:, 0])[None])
  per_scale = jnp.mean(log_den[None] - log_num, axis=-1)  # (K,)
  return jnp.sum(weights * per_scale), per_scale
