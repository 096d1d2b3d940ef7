"""Task constraints on end-effector frames: closed chains and pinned axes.

A constraint maps the world poses of the task's tool frames (sites) to a residual vector
that is zero on the constraint manifold:

- `ClosedChain`: for each non-reference arm i, ``E = C_i^-1 T_0^-1 T_i`` (``T_0`` the
  reference tool frame, ``C_i`` the desired relative pose); residual ``[t(E), log(R(E))]``,
  6 equations per arm.
- `AxisUp`: one axis of a frame (a tool frame, optionally composed with a fixed offset such
  as tool -> tray) pinned to world +z; residual = the axis' world x and y components (2
  equations). The side condition (axis not flipped, ``z > 0.9``) is checked by `axis_up_ok`.

`project` is the batched-by-vmap Newton / damped-least-squares projection
``q <- q - J^T (J J^T + mu I)^-1 f``; `nullspace` the orthonormal basis of ker J.
Everything takes ONE configuration; vmap at the call site.
"""

from __future__ import annotations

import dataclasses
from typing import Callable

import jax
import jax.numpy as jnp
import numpy as np

from jaxconn.kinematics import matmul3, matvec3

HI = jax.lax.Precision.HIGHEST
# Defaults of `project` (and so of CBiRRT's projection and the OMPL peer's): DLS damping
# mu of ``J^T (J J^T + mu I)^-1 f`` and the inf-norm clip of one step (rad).
PROJECT_DAMPING = 1e-6
PROJECT_MAX_STEP = 0.5


def so3_log(r: jax.Array) -> jax.Array:
  """Rotation matrix (3, 3) -> rotation vector (3,), smooth at the identity."""
  v = 0.5 * jnp.stack([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
  cos = jnp.clip(0.5 * (r[0, 0] + r[1, 1] + r[2, 2] - 1.0), -1.0, 1.0)
  s2 = jnp.sum(v * v)
  small = s2 < 1e-12
  s = jnp.sqrt(jnp.where(small, 1.0, s2))
  theta = jnp.arctan2(s, cos)
  scale = jnp.where(small, 1.0 + s2 / 6.0, theta / s)
  return scale * v


def skew(v: jax.Array) -> jax.Array:
  """(3,) -> the cross-product matrix (3, 3)."""
  z = jnp.zeros((), v.dtype)
  return jnp.stack([jnp.stack([z, -v[2], v[1]]), jnp.stack([v[2], z, -v[0]]), jnp.stack([-v[1], v[0], z])])


def so3_right_jacobian_inv(phi: jax.Array) -> jax.Array:
  """Inverse right Jacobian of SO(3) at rotation vector phi (3,) -> (3, 3).

  d log(R exp([d]x)) = Jr^-1(log R) d; smooth at phi = 0 (series for small angles).
  """
  t2 = jnp.sum(phi * phi)
  small = t2 < 1e-8
  t = jnp.sqrt(jnp.where(small, 1.0, t2))
  coef = jnp.where(small, 1.0 / 12.0 + t2 / 720.0,
                   1.0 / jnp.where(small, 1.0, t2) - (1.0 + jnp.cos(t)) / (2.0 * t * jnp.sin(t)))
  k = skew(phi)
  return jnp.eye(3, dtype=phi.dtype) + 0.5 * k + coef * matmul3(k, k)


def pose_error(p0, r0, p1, r1, c_pos, c_mat) -> jax.Array:
  """Residual (6,) of ``E = C^-1 T0^-1 T1`` for poses (p (3,), r (3, 3)) and constant C."""
  rel_p = matvec3(r0.T, p1 - p0)
  rel_r = matmul3(r0.T, r1)
  e_p = matvec3(c_mat.T, rel_p - c_pos)
  e_r = matmul3(c_mat.T, rel_r)
  return jnp.concatenate([e_p, so3_log(e_r)])


@dataclasses.dataclass(frozen=True)
class ClosedChain:
  """Closed-chain constraint: frame ``frames[i]`` relative to ``frames[0]`` equals ``rel[i-1]``."""
  frames: tuple[int, ...]     # indices into the task's tool-frame list, reference first
  rel_pos: np.ndarray         # (k-1, 3) desired relative translations C_i
  rel_mat: np.ndarray         # (k-1, 3, 3) desired relative rotations C_i

  @property
  def dim(self) -> int:
    return 6 * (len(self.frames) - 1)

  def residual(self, pos: jax.Array, mat: jax.Array) -> jax.Array:
    """Tool frames pos (k, 3), mat (k, 3, 3) -> residual (6 (k-1),)."""
    ref = self.frames[0]
    errs = [pose_error(pos[ref], mat[ref], pos[f], mat[f], self.rel_pos[i].astype(pos.dtype),
                       self.rel_mat[i].astype(pos.dtype))
            for i, f in enumerate(self.frames[1:])]
    return jnp.concatenate(errs)

  def jacobian(self, pos, mat, jacp, jacr) -> jax.Array:
    """Analytic d residual / dq (6 (k-1), n) from the tools' geometric Jacobians (k, 3, n)."""
    ref = self.frames[0]
    p0, r0 = pos[ref], mat[ref]
    del p0
    rows = []
    for i, f in enumerate(self.frames[1:]):
      cm = self.rel_mat[i].astype(pos.dtype)
      a = matmul3(cm.T, r0.T)                                   # C^T R0^T
      # translation: C^T R0^T (dp1 - dp0 - w0 x (p1 - p0))
      d = pos[f] - pos[ref]
      jt = jnp.einsum("ij,jn->in", a, jacp[f] - jacp[ref] + jnp.einsum("ij,jn->in", skew(d), jacr[ref],
                                                                       precision=HI), precision=HI)
      # rotation: Jr^-1(log E) R1^T (w1 - w0)
      e_r = matmul3(a, mat[f])
      jr = jnp.einsum("ij,jk,kn->in", so3_right_jacobian_inv(so3_log(e_r)), mat[f].T, jacr[f] - jacr[ref],
                      precision=HI)
      rows += [jt, jr]
    return jnp.concatenate(rows)


@dataclasses.dataclass(frozen=True)
class AxisUp:
  """Pins axis ``axis`` of (tool frame ``frame``) o (offset rotation) to world +z."""
  frame: int
  axis: int                   # 0 = x, 1 = y, 2 = z of the offset frame
  offset_mat: np.ndarray      # (3, 3) rotation of the constrained frame in the tool frame

  dim: int = 2

  def world_axis(self, mat: jax.Array) -> jax.Array:
    """Tool rotations (k, 3, 3) -> the constrained axis in world coordinates (3,)."""
    r = matmul3(mat[self.frame], self.offset_mat.astype(mat.dtype))
    return r[:, self.axis]

  def residual(self, pos: jax.Array, mat: jax.Array) -> jax.Array:
    del pos
    return self.world_axis(mat)[:2]

  def jacobian(self, pos, mat, jacp, jacr) -> jax.Array:
    """d residual / dq (2, n): d a = w x a = -[a]x w."""
    del pos, jacp
    a = self.world_axis(mat)
    return -jnp.einsum("ij,jn->in", skew(a), jacr[self.frame], precision=HI)[:2]


def axis_up_ok(constraint: AxisUp, mat: jax.Array, min_cos: float = 0.9) -> jax.Array:
  """Side check of `AxisUp`: the pinned axis points up, not down."""
  return constraint.world_axis(mat)[2] > min_cos


def dls_step(f: jax.Array, jac: jax.Array, damping: float) -> jax.Array:
  """Damped least-squares step ``J^T (J J^T + mu I)^-1 f`` -> (n,)."""
  jjt = jnp.matmul(jac, jac.T, precision=HI)
  lam = damping * jnp.eye(jac.shape[0], dtype=jac.dtype)
  y = jnp.linalg.solve(jjt + lam, f)
  return jnp.matmul(jac.T, y, precision=HI)


def project(fj: Callable[[jax.Array], tuple], q: jax.Array, lower, upper, *,
            tol: float = 1e-4, max_iters: int = 50, damping: float = PROJECT_DAMPING,
            max_step: float = PROJECT_MAX_STEP):
  """Newton / DLS projection of one configuration onto ``f(q) = 0``.

  `fj(q) -> (f (m,), J (m, n))`, or ``(f, J, side_ok ())`` with a side condition computed
  from the same kinematics pass. q (n,) -> (q_proj (n,), ok bool, |f| float). Steps are
  clipped to `max_step` (inf-norm) for robustness far from the manifold; iteration stops at
  ``|f| < tol`` (2-norm) or after `max_iters` steps. ok also requires joint limits, a finite
  result and the side condition (e.g. an orientation side check) at the result.

  The loop body evaluates `fj` at the current point, then steps unless it has converged, so
  the program holds one copy of `fj` (one forward-kinematics walk) instead of three (before
  the loop, in it, and the side check after it): a third of the projection's compile size,
  the same iterates, one kinematics pass less per projection with a side condition.
  """
  lower = jnp.asarray(lower, q.dtype)
  upper = jnp.asarray(upper, q.dtype)

  def body(state):
    qc, i, _, _, _ = state
    out = fj(qc)
    f, jac = out[0], out[1]
    fnorm = jnp.linalg.norm(f)
    side = jnp.ones_like(fnorm, bool)  # like fnorm: varying inside shard_map, as the carry
    if len(out) > 2:
      side &= jnp.asarray(out[2], bool)
    go = (i < max_iters) & (fnorm >= tol) & jnp.isfinite(fnorm)
    dq = dls_step(f, jac, damping)
    dq = dq * jnp.minimum(1.0, max_step / (jnp.max(jnp.abs(dq)) + 1e-12))
    return jnp.where(go, qc - dq, qc), i + go.astype(i.dtype), fnorm, side, go

  # Scalars made *like* q[0], so that inside shard_map they carry q's varying type.
  like = q[0]
  start = (q, jnp.zeros_like(like, jnp.int32), jnp.full_like(like, jnp.inf),
           jnp.zeros_like(like, bool), jnp.ones_like(like, bool))
  qp, _, fnorm, side, _ = jax.lax.while_loop(lambda s: s[4], body, start)
  ok = (fnorm < tol) & side & jnp.all(qp >= lower) & jnp.all(qp <= upper) & jnp.all(jnp.isfinite(qp))
  return qp, ok, fnorm


def nullspace(jac: jax.Array) -> jax.Array:
  """Orthonormal basis (n, n - m) of ker J for a full-row-rank J (m, n), via the SVD."""
  m, n = jac.shape
  _, _, vt = jnp.linalg.svd(jac, full_matrices=True)
  return vt[m:].T
