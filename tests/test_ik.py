"""IK: poses of random valid configurations are solved; solutions are distinct, valid, exact."""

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
