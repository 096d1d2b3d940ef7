"""The six robot tasks as planner problems: ``ConstrainedFns`` over scene boxes.

    fns = task_fns(get_task("dual_fixed"))            # cached per (task, tol, margin)
    params = scene_params(task, obstacles)            # SceneParams, one scene
    res = cbirrt.plan(fns, cfg, starts, goals, stack_params([...]), lower, upper, key)

``params`` is the scene's collision geometry as *data*: the task's fixed boxes
(mount and scene layers) plus its ``NUM_OBSTACLES`` per-scene obstacle boxes
with an ``active`` mask (``Task.scene_boxes``), so one compiled planner serves
every scene of a task; a batch of problems carries a leading (B,) axis.

Projection is Newton / DLS (``Task.project``) to ``project_tol = tol / 2``
(50 iterations at most), so nodes and projected edge points sit well inside
the planner's residual check ``|f| <= tol`` (``planner_config``'s
``residual_tol``). ``valid`` is ``Task.is_valid``: joint limits, the
orientation side check of fixed-orientation tasks (pinned axis z > 0.9) and
a signed distance above ``margin`` (default 5 mm) to every checked self pair
and scene box. The margin keeps straight segments between densified
waypoints (at most 0.01 rad apart) collision-free: a half segment moves a
point of a Panda by well under the margin.
"""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from jaxconn.planning import cbirrt

__all__ = ["DEFAULT_MARGIN", "DEFAULT_TOL", "SceneParams", "candidate_ok",
           "latent_fns", "planner_config", "scene_params", "stack_params", "task_fns"]

DEFAULT_TOL = 1e-3      # planning tolerance on |residual|_2 (SPEC: 1e-3 or tighter)
DEFAULT_MARGIN = 0.005  # collision margin (m) of valid()


@struct.dataclass
class SceneParams:
  """One scene's collision boxes (a batch adds a leading (B,) axis)."""
  boxes: jax.Array   # (S, 2, 3) float32 [centre, half size], fixed boxes then obstacles.
  active: jax.Array  # (S,) bool: box is present.


def scene_params(task, obstacles=None) -> SceneParams:
  """obstacles (K <= 3, 2, 3) [centre, half] or None -> SceneParams of that scene."""
  boxes, active = task.scene_boxes(obstacles)
  return SceneParams(boxes=jnp.asarray(boxes, jnp.float32),
                     active=jnp.asarray(active, bool))


def stack_params(params: list[SceneParams]) -> SceneParams:
  """B SceneParams -> one with a leading (B,) axis (host-side stacking)."""
  return jax.tree.map(lambda *x: jnp.asarray(np.stack(x)), *params)


@functools.lru_cache(maxsize=None)
def task_fns(task, tol: float = DEFAULT_TOL, margin: float = DEFAULT_MARGIN,
             max_iters: int = 50) -> cbirrt.ConstrainedFns:
  """Task -> ConstrainedFns(project, valid, residual) over ``SceneParams``.

  Cached, so every call with the same task and settings returns the same
  (identity-hashed) object and ``plan`` reuses its compiled programs.
  """
  project_tol = 0.5 * tol

  def project(q, params: SceneParams):
    del params
    q_proj, ok, _ = task.project(q, tol=project_tol, max_iters=max_iters)
    return q_proj, ok

  def valid(q, params: SceneParams):
    return task.is_valid(q, params.boxes, params.active, margin)

  def residual(q, params: SceneParams):
    del params
    return task.residual(q)

  return cbirrt.ConstrainedFns(project=project, valid=valid, residual=residual)


@functools.lru_cache(maxsize=None)
def latent_fns(task, chart: cbirrt.LatentChart, tol: float = DEFAULT_TOL,
               margin: float = DEFAULT_MARGIN) -> cbirrt.ConstrainedFns:
  """``task_fns`` with a learned chart: ``cbirrt.plan`` then runs the latent planner.

  ``chart`` comes from ``jaxconn.latent.LatentModel.chart``; cached like
  ``task_fns`` so the same chart reuses the compiled planner.
  """
  return dataclasses.replace(task_fns(task, tol, margin), chart=chart)


def planner_config(tol: float = DEFAULT_TOL, **overrides) -> cbirrt.CBiRRTConfig:
  """The benchmark's CBiRRT settings (paper: step 0.05-0.5 rad, lambda 5)."""
  base = dict(step=0.1, lam=5.0, capacity=4096, max_extend_steps=64,
              edge_resolution=0.01, residual_tol=tol, shortcut_iters=50)
  base.update(overrides)
  return cbirrt.CBiRRTConfig(**base)


def candidate_ok(task, fns: cbirrt.ConstrainedFns, tol: float = DEFAULT_TOL):
  """-> jitted f(q (B, K, n), params (B, ...)) -> (B, K) bool: q passes the planner's node check.

  Candidates failing it (e.g. IK solutions closer to an obstacle than the
  planner's margin) would be INVALID problems, so every strategy chooses
  among the candidates this accepts.
  """
  return _candidate_ok(fns, float(tol), np.asarray(task.lower, np.float32).tobytes(),
                       np.asarray(task.upper, np.float32).tobytes())


@functools.lru_cache(maxsize=None)
def _candidate_ok(fns, tol, lower_bytes, upper_bytes):
  lower = jnp.asarray(np.frombuffer(lower_bytes, np.float32))
  upper = jnp.asarray(np.frombuffer(upper_bytes, np.float32))

  def one(q, params):
    ok = jnp.all(jnp.isfinite(q)) & jnp.all(q >= lower) & jnp.all(q <= upper)
    ok &= fns.valid(q, params)
    # 0.9: strictly inside the planner's own start / goal check (0.999 tol).
    return ok & (jnp.linalg.norm(fns.residual(q, params)) <= 0.9 * tol)

  return jax.jit(jax.vmap(jax.vmap(one, in_axes=(0, None)), in_axes=(0, 0)))

