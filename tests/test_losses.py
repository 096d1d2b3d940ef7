"""Multi-scale InfoNCE vs a plain float64 loop over equation (1)."""

import jax
import numpy as np
import pytest

from jaxconn.nn import losses


def reference_loss(za, zv, labels, weights, tau):
  """Eq. (1)-(2) written as loops, float64; same conventions as the module:
  2B anchors (both views), positives = same non-noise label or own view,
  denominator = every other sample, mean over anchors."""
  z = np.concatenate([za, zv]).astype(np.float64)
  z = z / np.linalg.norm(z, axis=1, keepdims=True)
  b = len(za)
  total, per_scale = 0.0, []
  for k in range(labels.shape[0]):
    y = np.concatenate([labels[k], labels[k]])
    lk = 0.0
    for i in range(2 * b):
      num, den = 0.0, 0.0
      for j in range(2 * b):
        if j == i:
          continue
        e = np.exp(z[i] @ z[j] / tau)
        den += e
        if j == (i + b) % (2 * b) or (y[i] != -1 and y[j] == y[i]):
          num += e
      lk += -np.log(num / den)
    per_scale.append(lk / (2 * b))
    total += weights[k] * per_scale[-1]
  return total, np.array(per_scale)


def _problem(seed, b=6, p=4, k=3, num_labels=3, noise=0.3):
  rng = np.random.default_rng(seed)
  za = rng.normal(size=(b, p)).astype(np.float32)
  zv = (za + 0.3 * rng.normal(size=(b, p))).astype(np.float32)
  labels = rng.integers(0, num_labels, (k, b))
  labels[rng.random((k, b)) < noise] = -1
  w = rng.random(k)
  return za, zv, labels.astype(np.int32), (w / w.sum()).astype(np.float32)


_loss = jax.jit(losses.multiscale_info_nce)


@pytest.mark.parametrize("seed", range(5))
@pytest.mark.parametrize("tau", [0.07, 0.5])
def test_matches_numpy_loop(seed, tau):
  za, zv, y, w = _problem(seed)
  loss, per = _loss(za, zv, y, w, tau)
  ref, ref_per = reference_loss(za, zv, y, w, tau)
  np.testing.assert_allclose(per, ref_per, rtol=1e-5, atol=1e-5)
  np.testing.assert_allclose(loss, ref, rtol=1e-5, atol=1e-5)


def test_gradient_matches_finite_differences_of_reference():
  za, zv, y, w = _problem(7, b=4, p=3, k=2)
  tau = 0.2
  ga, gv = jax.grad(lambda a, v: _loss(a, v, y, w, tau)[0], (0, 1))(za, zv)
  x0 = np.concatenate([za, zv]).astype(np.float64)
  fd = np.zeros_like(x0)
  eps = 1e-6
  for idx in np.ndindex(*x0.shape):
    xp, xm = x0.copy(), x0.copy()
    xp[idx] += eps
    xm[idx] -= eps
    fd[idx] = (reference_loss(xp[:4], xp[4:], y, w, tau)[0] -
               reference_loss(xm[:4], xm[4:], y, w, tau)[0]) / (2 * eps)
  np.testing.assert_allclose(np.concatenate([ga, gv]), fd, rtol=1e-3,
                             atol=2e-5)


def test_invariant_to_batch_permutation_and_label_renaming():
  za, zv, y, w = _problem(3, b=8)
  loss = _loss(za, zv, y, w, 0.07)[0]
  perm = np.random.default_rng(0).permutation(8)
  np.testing.assert_allclose(_loss(za[perm], zv[perm], y[:, perm], w, 0.07)[0],
                             loss, rtol=1e-6)
  renamed = np.where(y >= 0, 100 - 7 * y, -1).astype(np.int32)
  np.testing.assert_allclose(_loss(za, zv, renamed, w, 0.07)[0], loss,
                             rtol=1e-6)


def test_all_noise_is_plain_simclr_and_finite():
  """Noise anchors keep only their view: equals NT-Xent; no NaN in grads."""
  za, zv, _, _ = _problem(4, b=5, k=1)
  y = np.full((1, 5), -1, np.int32)
  loss, grads = jax.value_and_grad(
      lambda a: _loss(a, zv, y, np.ones(1, np.float32), 0.07)[0])(za)
  z = np.concatenate([za, zv]).astype(np.float64)
  z /= np.linalg.norm(z, axis=1, keepdims=True)
  s = z @ z.T / 0.07
  np.fill_diagonal(s, -np.inf)
  view = (np.arange(10) + 5) % 10
  ntxent = np.mean(np.log(np.exp(s).sum(1)) - s[np.arange(10), view])
  np.testing.assert_allclose(loss, ntxent, rtol=1e-5)
  assert np.all(np.isfinite(grads))


def test_noise_points_are_not_positives_of_each_other():
  za, zv, _, _ = _problem(5, b=4, k=1)
  w = np.ones(1, np.float32)
  noise = np.full((1, 4), -1, np.int32)
  same = np.zeros((1, 4), np.int32)
  assert _loss(za, zv, noise, w, 0.1)[0] > _loss(za, zv, same, w, 0.1)[0]
  # Distinct labels everywhere behave exactly like noise.
  np.testing.assert_allclose(_loss(za, zv, np.arange(4)[None], w, 0.1)[0],
                             _loss(za, zv, noise, w, 0.1)[0], rtol=1e-6)


def test_tiny_temperature_stays_finite():
  za, zv, y, w = _problem(6)
  loss, grads = jax.value_and_grad(lambda a: _loss(a, zv, y, w, 1e-3)[0])(za)
  assert np.isfinite(loss) and np.all(np.isfinite(grads))


def test_scale_weights_validation():
  np.testing.assert_allclose(losses.scale_weights(4), [0.25] * 4)
  np.testing.assert_allclose(losses.scale_weights(2, (0.3, 0.7)), [0.3, 0.7])
  with pytest.raises(ValueError, match="sum to 1"):
    losses.scale_weights(2, (0.5, 0.6))
  with pytest.raises(ValueError, match=">= 0"):
    losses.scale_weights(2, (1.5, -0.5))
  with pytest.raises(ValueError, match="shape"):
    losses.scale_weights(3, (0.5, 0.5))
  with pytest.raises(ValueError, match="at least one"):
    losses.scale_weights(0)


def test_shape_errors():
  za, zv, y, w = _problem(0)
  with pytest.raises(ValueError, match="labels"):
    losses.multiscale_info_nce(za, zv, y[:, :3], w, 0.1)
  with pytest.raises(ValueError, match="views"):
    losses.multiscale_info_nce(za, zv[:3], y, w, 0.1)
