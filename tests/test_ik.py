"""IK: poses of random valid configurations are solved; solutions are distinct, valid, exact."""

import functools

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from jaxconn import ik, tasks
from jaxconn.planning import check as check_lib


@pytest.mark.parametrize("name,n_poses", [("fixed_orientation", 24), ("dual", 12)])
def test_reachable_poses_are_solved(name, n_poses):
  task = tasks.get_task(name)
  q0 = task.random_q(jax.random.PRNGKey(3), (256,))

  @jax.jit  # one compilation for the three (run eagerly, is_valid alone took 10 s)
  def reference(q0):
    qp, ok, _ = jax.vmap(task.project)(q0)
    return qp, ok & jax.vmap(task.is_valid)(qp), jax.vmap(task.object_pose)(qp)

  qp, valid, (pos, mat) = reference(q0)
  valid = np.asarray(valid)
  q_ref = np.asarray(qp)[valid][:n_poses]
  assert len(q_ref) == n_poses
  pos, mat = np.asarray(pos)[valid][:n_poses], np.asarray(mat)[valid][:n_poses]
  qs, keep, err = ik.solve_batch(task, jax.random.PRNGKey(4), pos, mat, restarts=64, max_iters=200)
  keep = np.asarray(keep)
  assert keep.any(axis=1).mean() >= 0.9
  qs = np.asarray(qs)
  # Independent check with MuJoCo C (float64): the object site reaches the target position and
  # orientation, the task's constraint holds (mj_kinematics residual, side check), no
  # self-contact (mj_collision without scene boxes, as solved), limits; distinct solutions.
  data = mujoco.MjData(task.model)
  checker = check_lib.PathChecker(task, task.mj_model(None, layers=()))
  for p in range(len(q_ref)):
    sols = qs[p][keep[p]]
    for s in sols:
      data.qpos[:] = s
      mujoco.mj_kinematics(task.model, data)
      np.testing.assert_allclose(data.site_xpos[task.object_site], pos[p], atol=2e-4)
      rel = data.site_xmat[task.object_site].reshape(3, 3).T @ np.asarray(mat[p], np.float64)
      skew = rel - rel.T  # 2 sin(angle) [axis]_x: well conditioned at small angles (arccos is not)
      angle = np.arcsin(min(1.0, np.linalg.norm([skew[2, 1], skew[0, 2], skew[1, 0]]) / 2))
      assert angle < 2e-4, angle
      res, side = checker.residual(s)
      assert np.linalg.norm(res) < 2e-4 and side
      assert checker.collides(s) == 0
      assert np.all(s >= task.lower) and np.all(s <= task.upper)
    if len(sols) > 1:
      dist = np.linalg.norm(sols[:, None] - sols[None], axis=-1)
      assert np.all(dist[~np.eye(len(sols), dtype=bool)] > 0.01)


def test_distinct_mask_hand_computed():
  qs = jnp.array([[0.0, 0], [0.005, 0], [1, 0], [1, 0.02], [2, 0]])
  valid = jnp.array([True, True, True, True, False])
  np.testing.assert_array_equal(ik.distinct_mask(qs, valid), [True, False, True, True, False])
  np.testing.assert_array_equal(ik.distinct_mask(qs, valid, max_keep=1), [True, False, False, False, False])


def test_solve_batch_checks_concrete_poses():
  task = tasks.get_task("fixed_orientation")
  key = jax.random.PRNGKey(0)
  with pytest.raises(ValueError, match="NaN"):
    ik.solve_batch(task, key, np.full((2, 3), np.nan), np.tile(np.eye(3), (2, 1, 1)))
  with pytest.raises(ValueError, match="proper rotation"):
    ik.solve_batch(task, key, np.zeros((1, 3)), -np.eye(3)[None])
  with pytest.raises(ValueError, match="takes P poses"):
    ik.solve_batch(task, key, np.zeros(3), np.eye(3))


def test_check_pose_errors():
  with pytest.raises(ValueError, match="NaN"):
    ik.check_pose(np.full(3, np.nan), np.eye(3))
  with pytest.raises(ValueError, match="rotation"):
    ik.check_pose(np.zeros(3), 2 * np.eye(3))
  with pytest.raises(ValueError, match="batch shape"):
    ik.check_pose(np.zeros((2, 3)), np.eye(3))


@functools.lru_cache(maxsize=None)
def _colliding_elbow_case():
  """A valid fixed_orientation configuration and an obstacle box beside its elbow.

  The box (6 cm cube) sits on the circle the elbow (link4 origin) sweeps in the arm's
  self-motion about the shoulder-wrist axis, tangentially off the elbow and just close enough
  to penetrate the arm by less than 1 cm. The hand is 0.25 m away or more, so the object
  pose stays reachable and a self-motion clears the box. (A box straight outside the elbow
  would sit at a stationary point of the self-motion, where the gradient repair has no
  direction to take.)
  """
  task = tasks.get_task("fixed_orientation")
  qp, ok, _ = jax.jit(jax.vmap(task.project))(task.random_q(jax.random.PRNGKey(7), (64,)))
  valid = np.asarray(ok & jax.vmap(task.is_valid)(qp))
  q0 = np.asarray(qp)[valid][0]
  data = mujoco.MjData(task.model)
  data.qpos[:] = q0
  mujoco.mj_kinematics(task.model, data)
  shoulder, elbow, wrist = (data.xpos[task.model.body(b).id].copy() for b in ("link2", "link4", "link6"))
  assert np.linalg.norm(elbow - data.site_xpos[task.object_site]) > 0.25
  axis = (wrist - shoulder) / np.linalg.norm(wrist - shoulder)
  radial = (elbow - shoulder) - axis * np.dot(elbow - shoulder, axis)
  tangent = np.cross(axis, radial / np.linalg.norm(radial))
  distance = jax.jit(task.min_distance)
  for t in np.arange(0.05, 0.3, 0.005):            # move the box in until it touches the arm
    obstacle = np.array([[elbow + t * tangent, [0.03, 0.03, 0.03]]])
    d0 = float(distance(jnp.asarray(q0), *map(jnp.asarray, task.scene_boxes(obstacle))))
    if -0.01 < d0 < 0:
      return task, q0, obstacle
  raise AssertionError("no box position penetrates the arm by less than 1 cm")


def test_repair_moves_a_colliding_solution_along_its_self_motion_and_leaves_clear_ones():
  task, q0, obstacle = _colliding_elbow_case()
  checker = check_lib.PathChecker(task, task.mj_model(obstacle))
  assert checker.collides(q0) > 0                    # MuJoCo C sees the arm in the box
  pos, mat = task.object_pose(jnp.asarray(q0))
  tp, tm = task.tool_targets(pos, mat)
  fix = jax.jit(lambda q, boxes, active: ik.repair(task, q, tp, tm, boxes, active, iters=40))
  boxes, active = (jnp.asarray(x) for x in task.scene_boxes(obstacle))
  q, err = fix(jnp.asarray(q0), boxes, active)
  q = np.asarray(q)
  assert float(err) < 1e-4
  assert np.linalg.norm(q - q0) > 0.05               # it moved ...
  assert checker.collides(q) == 0                    # ... out of contact (MuJoCo C) ...
  assert float(task.min_distance(jnp.asarray(q), boxes, active)) > 0
  assert np.all(q >= task.lower) and np.all(q <= task.upper)
  data = mujoco.MjData(task.model)                   # ... holding the object pose (MuJoCo C)
  data.qpos[:] = q
  mujoco.mj_kinematics(task.model, data)
  np.testing.assert_allclose(data.site_xpos[task.object_site], np.asarray(pos, np.float64), atol=2e-4)
  rel = data.site_xmat[task.object_site].reshape(3, 3).T @ np.asarray(mat, np.float64)
  assert np.abs(rel - np.eye(3)).max() < 4e-4
  res, side = checker.residual(q)
  assert np.linalg.norm(res) < 2e-4 and side
  # Without the box q0 has more than the 1 cm clearance: the penalty is zero and q0 stays
  # (up to the final pose re-solve).
  boxes, active = (jnp.asarray(x) for x in task.scene_boxes(None))
  assert float(task.min_distance(jnp.asarray(q0), boxes, active)) > 0.01
  q, _ = fix(jnp.asarray(q0), boxes, active)
  np.testing.assert_allclose(np.asarray(q), q0, atol=1e-4)


def test_solve_pose_with_repair_keeps_valid_seeds_and_adds_solutions():
  task, q0, obstacle = _colliding_elbow_case()
  boxes, active = (jnp.asarray(x) for x in task.scene_boxes(obstacle))
  pos, mat = task.object_pose(jnp.asarray(q0))
  # min_dist 0: every valid seed is kept, so keep counts the valid seeds (64 seeds: 23 reach
  # the pose, one of them inside the box)
  def solve(rep):
    return ik.solve_pose(task, jax.random.PRNGKey(5), pos, mat, restarts=64, boxes=boxes,
                         active=active, max_iters=200, min_dist=0.0, repair_iters=rep)
  # Both in one program: the plain solve is the same computation in both, so "unchanged" can be
  # checked bit for bit (two programs may fuse, and so round, it differently: tests/conftest.py).
  (q_a, keep_a, _), (q_b, keep_b, _) = jax.jit(lambda: (solve(0), solve(40)))()
  keep_a, keep_b = np.asarray(keep_a), np.asarray(keep_b)
  # the seeds valid without repair are returned unchanged and stay solutions
  np.testing.assert_array_equal(np.asarray(q_b)[keep_a], np.asarray(q_a)[keep_a])
  assert keep_b.sum() > keep_a.sum()                 # the box made some seeds collide; repair frees them
  checker = check_lib.PathChecker(task, task.mj_model(obstacle))
  assert all(checker.collides(q) == 0 for q in np.asarray(q_b)[keep_b])


def test_solve_batch_rejects_negative_repair_iters():
  task = tasks.get_task("fixed_orientation")
  with pytest.raises(ValueError, match="repair_iters"):
    ik.solve_batch(task, jax.random.PRNGKey(0), np.zeros((1, 3)), np.eye(3)[None], repair_iters=-1)


def test_solve_batch_repairs_only_the_unsolved_poses_with_their_own_seeds(monkeypatch):
  """The host-side second pass: solved rows come from the batch as they are, each unsolved
  pose is re-solved once with repair, with the key `solve_many` gave that pose."""
  task = tasks.get_task("fixed_orientation")
  P, R, n = 3, 4, task.n
  base_q = jnp.arange(P * R * n, dtype=jnp.float32).reshape(P, R, n)
  base_keep = jnp.array([[True, False, False, False], [False] * R, [False, True, False, False]])
  base_err = jnp.ones((P, R))
  monkeypatch.setattr(ik, "_solve_many_jit", lambda *a, **k: (base_q, base_keep, base_err))
  calls = []

  def fake_pose(task_, key, pos, mat, **kw):
    calls.append((np.asarray(key), np.asarray(pos), kw["repair_iters"], kw["repair_seeds"]))
    return -jnp.ones((R, n)), jnp.array([False, False, True, False]), jnp.zeros(R)
  monkeypatch.setattr(ik, "_solve_pose_jit", fake_pose)
  key = jax.random.PRNGKey(3)
  pos = np.array([[0.5, 0.0, 0.4], [0.6, 0.1, 0.3], [0.4, -0.1, 0.5]], np.float32)
  mat = np.broadcast_to(np.eye(3), (P, 3, 3))
  q, keep, err = ik.solve_batch(task, key, pos, mat, restarts=R, repair_iters=7, repair_seeds=2)
  assert len(calls) == 1                             # only pose 1 had no solution
  k1, p1, iters, seeds = calls[0]
  np.testing.assert_array_equal(k1, np.asarray(jax.random.split(key, P)[1]))
  np.testing.assert_array_equal(p1, pos[1])
  assert (iters, seeds) == (7, 2)
  q, keep, err = map(np.asarray, (q, keep, err))
  np.testing.assert_array_equal(q[[0, 2]], np.asarray(base_q)[[0, 2]])
  np.testing.assert_array_equal(keep[[0, 2]], np.asarray(base_keep)[[0, 2]])
  np.testing.assert_array_equal(q[1], -np.ones((R, n)))
  np.testing.assert_array_equal(keep[1], [False, False, True, False])
  np.testing.assert_array_equal(err[1], np.zeros(R))


def test_solve_follows_the_clamped_dls_iteration():
  # ik.solve's loop on a hand-checkable problem (f = |q|^2 - 1, the unit circle, through a
  # stand-in task), against the same iteration in float64 NumPy: DLS steps clipped to max_step
  # (inf-norm), the iterate clamped to the limits after each step, until |f| < tol or
  # max_iters steps; the returned error is |f| at the returned q.
  import types

  from dls_reference import circle_dls, circle_fj
  fake = types.SimpleNamespace(
      lower=np.array([-3.0, -3.0]), upper=np.array([3.0, 0.5]),
      ik_residual_and_jacobian=lambda q, tp, tm: circle_fj(q))
  # ik.solve's defaults: tol 1e-5, damping 1e-4, max_step 0.3
  ref = lambda q, max_iters: circle_dls(  # noqa: E731
      q, max_iters, 1e-5, 1e-4, 0.3, fake.lower, fake.upper)

  # (2.5, 0): clipped steps of 0.3; (0.3, 0.9): the upper limit 0.5 of q1 binds at once;
  # max_iters 0 and 1; a start on the circle takes no step.
  for q0, iters in [((2.5, 0.0), 100), ((2.5, 0.0), 3), ((0.3, 0.9), 100), ((0.2, 0.1), 0),
                    ((0.2, 0.1), 1), ((0.6, 0.8), 100)]:
    q, e = ik.solve(fake, None, None, jnp.asarray(q0, jnp.float32), max_iters=iters)
    q_ref, e_ref = ref(q0, iters)
    np.testing.assert_allclose(np.asarray(q), q_ref, atol=2e-6)
    np.testing.assert_allclose(float(e), e_ref, atol=5e-6)
  # the limit held: the solution with q1 <= 0.5 on the circle has q0 = sqrt(0.75)
  q, e = ik.solve(fake, None, None, jnp.asarray([0.3, 0.9]))
  np.testing.assert_allclose(np.asarray(q), [np.sqrt(0.75), 0.5], atol=1e-5)
  assert float(e) < 1e-5
  # a NaN start stops at once with an infinite error instead of iterating on NaN
  q, e = ik.solve(fake, None, None, jnp.asarray([np.nan, 0.0], jnp.float32))
  assert np.isinf(float(e))
