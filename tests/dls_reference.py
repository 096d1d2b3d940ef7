"""The unit circle f(q) = |q|^2 - 1 (J = 2 q^T) as a hand-checkable constraint, and the clipped
damped-least-squares iteration on it in float64 NumPy: the reference of the projection and IK
loop tests (tests/test_constraints.py, tests/test_ik.py)."""

import jax.numpy as jnp
import numpy as np


def circle_fj(q):
  """(f (1,), J (1, n)) of the unit circle, in JAX."""
  return jnp.stack([q @ q - 1.0]), 2.0 * q[None, :]


def circle_dls(q, max_iters, tol, mu, clip, lower=None, upper=None):
  """-> (q, |f| at q): steps J^T (J J^T + mu)^-1 f clipped to `clip` (inf-norm), the iterate
  clamped to [lower, upper] after each step when limits are given, until |f| < tol or
  `max_iters` steps."""
  q = np.asarray(q, np.float64)
  for i in range(max_iters + 1):
    f, jac = np.array([q @ q - 1.0]), 2.0 * q[None, :]
    if abs(f[0]) < tol or i == max_iters:
      return q, abs(f[0])
    dq = jac.T @ np.linalg.solve(jac @ jac.T + mu * np.eye(1), f)
    q = q - dq * min(1.0, clip / (np.abs(dq).max() + 1e-12))
    if lower is not None:
      q = np.clip(q, lower, upper)
