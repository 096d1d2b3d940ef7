"""Batched inverse kinematics for held-object poses (damped least squares with restarts).

Given the object's world pose, every arm's tool target follows from the grasp (see
`Task.tool_targets`), and all arms are solved jointly (their residuals are independent
blocks). `solve` handles one seed; `solve_pose` adds restarts and picks distinct valid
solutions; vmap over poses at the caller (see `solve_batch`).

Redundant arms (7-DoF Panda, 8-DoF Tocabi) reach a held-object pose on a self-motion
manifold, and a seed can converge on a colliding part of it although free parts exist.
`repair` (``repair_iters > 0``) moves such a seed along the null space of the tool-pose
Jacobian, down the gradient of a clearance penalty, while holding the pose.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from jaxconn import constraints as cons


def solve(task, target_pos, target_mat, q0, *, max_iters: int = 100, tol: float = 1e-5,
          damping: float = 1e-4, max_step: float = 0.3):
  """LM / DLS IK from one seed q0 (n,) -> (q (n,), |e| of the tool pose error).

  Steps are clipped (inf-norm `max_step`) and the iterate is clamped to the joint limits.
  The loop body evaluates the pose error and its Jacobian at the current iterate, then
  steps unless it has converged (|e| < tol) or used `max_iters` steps: one copy of the
  kinematics in the program instead of two (before the loop and in it), the same iterates.
  """
  lower = jnp.asarray(task.lower, q0.dtype)
  upper = jnp.asarray(task.upper, q0.dtype)

  def body(s):
    q, i, _, _ = s
    f, jac = task.ik_residual_and_jacobian(q, target_pos, target_mat)
    e = jnp.linalg.norm(f)
    go = (i < max_iters) & (e >= tol)  # NaN: False, stop
    dq = cons.dls_step(f, jac, damping)
    dq = dq * jnp.minimum(1.0, max_step / (jnp.max(jnp.abs(dq)) + 1e-12))
    return jnp.where(go, jnp.clip(q - dq, lower, upper), q), i + go.astype(i.dtype), e, go

  like = q0[0]  # loop scalars like q0's entries (their varying type inside shard_map)
  q, _, e, _ = jax.lax.while_loop(
      lambda s: s[3], body,
      (q0, jnp.zeros_like(like, jnp.int32), jnp.full_like(like, jnp.inf),
       jnp.ones_like(like, bool)))
  return q, jnp.where(jnp.isfinite(e), e, jnp.inf)


def repair(task, q, target_pos, target_mat, boxes=None, active=None, *, iters: int = 40,
           margin: float = 0.0, clearance: float = 0.01, step: float = 0.05, damping: float = 1e-4,
           tol: float = 1e-5, max_iters: int = 50):
  """Self-motion collision repair of one IK solution q (n,) -> q (n,), |e| of the pose error.

  Penalty ``P(q) = sum_i max(0, margin + clearance - d_i(q))^2`` over every checked pair's
  signed distance d_i (`Task.distances`, with the scene boxes). Each of `iters` steps moves
  along ``-(I - J^+ J) grad P`` (J: the tool-pose Jacobian, so the move is a self-motion to
  first order), scaled to an inf-norm of ``step (1 - k / iters)`` (a shrinking step, so the
  iterate settles instead of oscillating about the clearance boundary), together with one DLS
  step back onto the pose, clamped to the joint limits. A final `solve` re-converges the pose
  to `tol`. Where P is zero (nothing within `clearance` of `margin`) q does not move.
  """
  lower = jnp.asarray(task.lower, q.dtype)
  upper = jnp.asarray(task.upper, q.dtype)
  bar = margin + clearance

  def penalty(x):
    d = task.distances(x, boxes, active)
    return jnp.sum(jnp.square(jnp.maximum(bar - d, 0.0)))

  def body(k, x):
    g = jax.grad(penalty)(x)
    f, jac = task.ik_residual_and_jacobian(x, target_pos, target_mat)
    g_null = g - cons.dls_step(jnp.matmul(jac, g, precision=cons.HI), jac, damping)
    size = jnp.max(jnp.abs(g_null))
    scale = step * (1.0 - k / iters) / jnp.maximum(size, 1e-12)
    move = jnp.where(size > 1e-9, scale, 0.0) * g_null
    return jnp.clip(x - move - cons.dls_step(f, jac, damping), lower, upper)

  q = jax.lax.fori_loop(0, iters, body, q)
  return solve(task, target_pos, target_mat, q, max_iters=max_iters, tol=tol)


def distinct_mask(qs: jax.Array, valid: jax.Array, min_dist: float = 0.01, max_keep: int | None = None):
  """Greedy first-come selection of valid rows pairwise > `min_dist` apart (2-norm). (R,n)->(R,)."""
  r = qs.shape[0]
  max_keep = r if max_keep is None else max_keep

  def body(i, keep):
    d = jnp.linalg.norm(qs - qs[i], axis=-1)
    clash = jnp.any(keep & (d <= min_dist))
    ok = valid[i] & ~clash & (jnp.sum(keep) < max_keep)
    return keep.at[i].set(ok)

  return jax.lax.fori_loop(0, r, body, jnp.zeros(r, bool))


def solve_pose(task, key, obj_pos, obj_mat, *, restarts: int = 64, max_keep: int | None = None,
               boxes=None, active=None, tol: float = 1e-5, accept_tol: float = 1e-4,
               constraint_tol: float = 1e-4, max_iters: int = 100, min_dist: float = 0.01,
               margin: float = 0.0, repair_iters: int = 0, repair_seeds: int = 8):
  """IK for one object pose from `restarts` random seeds.

  Each seed iterates until its tool-pose error is below `tol` (or `max_iters`); a result
  is a solution when its error is below `accept_tol` (float32 iterates that stall just
  above `tol` near a joint limit are still exact to the dataset tolerance).

  -> q (R, n), keep (R,) distinct valid solutions (limits, side check, collision-free in
  the given scene boxes, constraint residual < constraint_tol), err (R,) pose errors.
  With ``repair_iters > 0`` up to `repair_seeds` seeds that reached the pose but are not
  valid (they collide) are moved by `repair` before the check (the first ones in seed order;
  repairing only these keeps the cost near that of the plain solve); seeds that were valid are
  left exactly as they were. The default 0 keeps the datasets and packaged scene candidates
  of earlier versions reproducible.
  Measured on poses of random valid configurations (bench/ik.py, results/ik_cpu.md).
  """
  tp, tm = task.tool_targets(obj_pos, obj_mat)
  seeds = task.random_q(key, (restarts,))
  qs, err = jax.vmap(lambda q0: solve(task, tp, tm, q0, max_iters=max_iters, tol=tol))(seeds)
  if len(task.arm_dofs) > 1:
    qs, err = recombine_arms(task, qs, tp, tm, accept_tol)

  def checks(qs, err):
    valid = jax.vmap(lambda q: task.is_valid(q, boxes, active, margin))(qs)
    cres = jax.vmap(lambda q: jnp.linalg.norm(task.residual(q)))(qs)
    return valid & (err < accept_tol) & (cres < constraint_tol)

  valid = checks(qs, err)
  if repair_iters > 0:
    # repair only the first `repair_seeds` converged-but-invalid seeds (vmap would pay for all)
    use = ~valid & (err < accept_tol)
    k = min(repair_seeds, qs.shape[0])
    idx = jax.lax.top_k(use.astype(jnp.int32), k)[1]   # ties: lower index first
    fixed, fixed_err = jax.vmap(lambda q: repair(task, q, tp, tm, boxes, active, iters=repair_iters,
                                                 margin=margin, tol=tol))(qs[idx])
    use_k = use[idx]
    qs = qs.at[idx].set(jnp.where(use_k[:, None], fixed, qs[idx]))
    err = err.at[idx].set(jnp.where(use_k, fixed_err, err[idx]))
    valid = checks(qs, err)
  return qs, distinct_mask(qs, valid, min_dist, max_keep), err


def recombine_arms(task, qs, target_pos, target_mat, accept_tol: float = 1e-4):
  """Mixes the arms of R multi-arm IK results: (R, n) -> (R, n), pose errors (R,).

  Given the object pose the arms' targets are independent, so a seed in which arm a
  converged and arm b did not still holds a usable solution for arm a. Result r takes, for
  every arm, that arm's r-th best seed (cycling over the seeds in which it converged), so a
  pose is solved when every arm converged in SOME seed rather than all in the same one
  (for three arms with per-seed success p: 1 - (1 - p)^R per arm instead of 1 - (1 - p^3)^R).
  Arm-arm collisions of the mixed results are left to the validity check that follows.
  """
  r = qs.shape[0]
  f = jax.vmap(lambda q: task.ik_residual(q, target_pos, target_mat))(qs)
  arm_err = jnp.linalg.norm(f.reshape(r, -1, 6), axis=-1)            # (R, arms)
  parts, start = [], 0
  for a, dof in enumerate(task.arm_dofs):
    order = jnp.argsort(arm_err[:, a])
    n_ok = jnp.maximum(jnp.sum(arm_err[:, a] < accept_tol), 1)
    pick = order[jnp.arange(r) % n_ok]
    parts.append(qs[pick, start:start + dof])
    start += dof
  mixed = jnp.concatenate(parts, axis=1)
  err = jax.vmap(lambda q: jnp.linalg.norm(task.ik_residual(q, target_pos, target_mat)))(mixed)
  return mixed, err


def pose_keys(key, num: int):
  """The per-pose keys of `solve_many` (so `solve_batch`'s repair pass reuses the same seeds)."""
  return jax.random.split(key, num)


def solve_many(task, key, obj_pos, obj_mat, boxes=None, active=None, *, restarts: int = 64,
               max_keep: int | None = None, max_iters: int = 100, repair_iters: int = 0,
               repair_seeds: int = 8):
  """`solve_pose` over P poses: obj_pos (P, 3), obj_mat (P, 3, 3) -> q (P,R,n), keep (P,R), err (P,R)."""
  keys = pose_keys(key, obj_pos.shape[0])
  return jax.vmap(lambda k, p, m: solve_pose(task, k, p, m, restarts=restarts, max_keep=max_keep,
                                             boxes=boxes, active=active, max_iters=max_iters,
                                             repair_iters=repair_iters,
                                             repair_seeds=repair_seeds))(keys, obj_pos, obj_mat)


_STATIC = ("task", "restarts", "max_keep", "max_iters", "repair_iters", "repair_seeds")
_solve_many_jit = jax.jit(solve_many, static_argnames=_STATIC)
_solve_pose_jit = jax.jit(solve_pose, static_argnames=_STATIC)


def solve_batch(task, key, obj_pos, obj_mat, boxes=None, active=None, *, restarts: int = 64,
                max_keep: int | None = None, max_iters: int = 100, repair_iters: int = 0,
                repair_seeds: int = 8):
  """Jitted `solve_many` (task and sizes static). Concrete poses are checked on the host first
  (`check_pose`: shapes, NaN, proper rotations), so a bad pose is an error that names it rather
  than an empty result that looks like an unreachable pose.

  ``repair_iters > 0``: the poses that the plain solve leaves without a solution are solved
  again one by one, with the same seeds and `repair` (so their rows are what ``solve_many``
  with repair gives; solved poses are returned as solved). One pose per call: on XLA:CPU
  (jax 0.10.2, 2 cores) the repair vmapped over 16-20 poses x 64 seeds sometimes sat idle for
  minutes (all threads waiting), where one pose takes seconds.
  """
  concrete = not any(isinstance(x, jax.core.Tracer) for x in (obj_pos, obj_mat))
  if concrete:
    check_pose(obj_pos, obj_mat)
    if np.ndim(obj_pos) != 2:
      raise ValueError(f"solve_batch takes P poses: pos (P, 3), mat (P, 3, 3); got pos "
                       f"{np.shape(obj_pos)} (use solve_pose for one pose)")
  if repair_iters < 0:
    raise ValueError(f"repair_iters must be >= 0 (0: no collision repair), got {repair_iters}")
  sizes = dict(restarts=restarts, max_keep=max_keep, max_iters=max_iters)
  qs, keep, err = _solve_many_jit(task, key, obj_pos, obj_mat, boxes, active, **sizes)
  if repair_iters == 0:
    return qs, keep, err
  if not concrete:
    raise ValueError("solve_batch with repair_iters > 0 needs concrete poses (it picks the "
                     "unsolved ones on the host); call solve_many inside jit instead")
  keys = pose_keys(key, np.shape(obj_pos)[0])
  for p in np.flatnonzero(~np.asarray(keep).any(-1)):
    q, k, e = _solve_pose_jit(task, keys[p], jnp.asarray(obj_pos[p]), jnp.asarray(obj_mat[p]),
                              boxes=boxes, active=active, repair_iters=repair_iters,
                              repair_seeds=repair_seeds, **sizes)
    qs, keep, err = qs.at[p].set(q), keep.at[p].set(k), err.at[p].set(e)
  return qs, keep, err


def check_pose(obj_pos, obj_mat):
  """Host-side validation of object poses: pos (..., 3), mat (..., 3, 3) rotation, finite."""
  p, r = np.asarray(obj_pos, np.float64), np.asarray(obj_mat, np.float64)
  if p.shape[-1:] != (3,) or r.shape[-2:] != (3, 3) or p.shape[:-1] != r.shape[:-2]:
    raise ValueError(f"object poses need pos (..., 3) and mat (..., 3, 3) with the same batch shape; "
                     f"got {p.shape} and {r.shape}")
  if not (np.all(np.isfinite(p)) and np.all(np.isfinite(r))):
    raise ValueError("object pose contains NaN or inf")
  orth = np.abs(np.einsum("...ji,...jk->...ik", r, r) - np.eye(3)).max() if r.size else 0.0
  if orth > 1e-4 or (r.size and np.any(np.linalg.det(r) < 0)):
    raise ValueError(f"object rotation is not a proper rotation matrix (|R^T R - I| = {orth:.2e}); "
                     "orthonormalise it first")
  return p, r
