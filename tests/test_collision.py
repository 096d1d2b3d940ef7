"""Signed distances vs MuJoCo's C API (mj_geomDistance, mj_collision) and hand-computed cases."""

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from jaxconn import collision as col
from jaxconn import tasks


def test_segment_segment_brute_force(rng):
  for _ in range(50):
    p1, q1, p2, q2 = rng.normal(size=(4, 3))
    if rng.random() < 0.2:
      q2 = p2  # a point
    t = np.linspace(0, 1, 801)
    a = p1 + t[:, None] * (q1 - p1)
    b = p2 + t[:, None] * (q2 - p2)
    brute = np.min(np.linalg.norm(a[:, None] - b[None], axis=-1))
    d = float(col.segment_segment(*map(jnp.asarray, (p1, q1, p2, q2))))
    assert brute - 5e-3 <= d <= brute + 1e-6


def test_box_sdf_hand_computed():
  h = jnp.array([1.0, 2.0, 3.0])
  assert float(col.box_sdf(jnp.array([0.0, 0.0, 0.0]), h)) == pytest.approx(-1.0)
  assert float(col.box_sdf(jnp.array([2.0, 0.0, 0.0]), h)) == pytest.approx(1.0)
  assert float(col.box_sdf(jnp.array([4.0, 6.0, 3.0]), h)) == pytest.approx(5.0)
  # A lower bound, below the true 1.0 by at most half the final bracket (10 m segment).
  d = float(col.segment_box(jnp.array([-5.0, 3.0, 0.0]), jnp.array([5.0, 3.0, 0.0]), h))
  assert 1.0 - 0.5 * 10.0 * col._INVPHI ** col.GOLDEN_ITERS - 1e-6 <= d <= 1.0 + 1e-6


def _np_box_sdf(p, h):
  d = np.abs(p) - h
  return np.linalg.norm(np.maximum(d, 0.0), axis=-1) + np.minimum(d.max(-1), 0.0)


def test_segment_box_broadcasts_and_bounds_dense_float64_samples(rng):
  """(5, 4, 3) segments against (4, 3) boxes in one call; each result a lower bound of the
  float64 SDF's minimum over 2,001 points of its segment, within the golden-section slack."""
  p0 = rng.uniform(-1.5, 1.5, size=(5, 4, 3))
  p1 = p0 + rng.normal(scale=0.6, size=(5, 4, 3))
  half = rng.uniform(0.05, 0.8, size=(4, 3))
  d = np.asarray(col.segment_box(jnp.asarray(p0, jnp.float32), jnp.asarray(p1, jnp.float32),
                                 jnp.asarray(half, jnp.float32)))
  assert d.shape == (5, 4)
  t = np.linspace(0.0, 1.0, 2001)[:, None, None, None]
  dense = _np_box_sdf(p0 + t * (p1 - p0), half).min(0)
  length = np.linalg.norm(p1 - p0, axis=-1)
  slack = 0.5 * length * col._INVPHI ** col.GOLDEN_ITERS + 1e-5
  sample_gap = length / 2000  # the dense minimum overshoots the true one by at most this
  assert np.all(d <= dense + 1e-5)
  assert np.all(d >= dense - sample_gap - slack)


def test_smallest_is_the_minimum(rng):
  d = rng.normal(size=(7, 19, 14)).astype(np.float32)
  d[3, 5, 2] = -4.0
  assert float(col.smallest(jnp.asarray(d))) == -4.0
  batched = jax.jit(jax.vmap(col.smallest))(jnp.asarray(d))
  np.testing.assert_array_equal(np.asarray(batched), d.reshape(7, -1).min(-1))


# Capsule/box and box/box distances are lower bounds: below the truth by at most half the
# final golden-section bracket times the segment (edge) length; the longest edge in any
# scene is the 2.7 m base box of `triple`.
LOWER_BOUND_SLACK = 1e-4 + 0.5 * 2.7 * col._INVPHI ** col.GOLDEN_ITERS


def _obstacles(rng, k=3):
  c = rng.uniform([0.2, -0.6, 0.2], [0.8, 0.6, 1.3], size=(k, 3))
  h = rng.uniform(0.03, 0.15, size=(k, 3))
  return np.stack([c, h], 1)


@pytest.mark.parametrize("name", ["fixed_orientation", "dual", "triple", "tocabi_dual"])
def test_pair_distances_match_mj_geomDistance(name, rng):
  task = tasks.get_task(name)
  obstacles = _obstacles(rng)
  model = task.mj_model(obstacles)
  boxes, active = task.scene_boxes(obstacles)
  cm = task.collision
  qs = rng.uniform(task.lower, task.upper, size=(6, task.n))
  fn = jax.jit(jax.vmap(lambda q: (col.self_distances(cm, *task.geom_poses(q)),
                                   col.scene_distances(cm, *task.geom_poses(q), jnp.asarray(boxes, jnp.float32),
                                                       jnp.asarray(active)))))
  self_d, scene_d = map(np.asarray, fn(jnp.asarray(qs, jnp.float32)))
  names = cm.cap_names + cm.box_names
  self_pairs = [(cm.cap_names[i], cm.cap_names[j]) for i, j in cm.cc_pairs] + \
               [(cm.cap_names[i], cm.box_names[j]) for i, j in cm.cb_pairs] + \
               [(cm.box_names[i], cm.box_names[j]) for i, j in cm.bb_pairs]
  static_rows = [cm.cap_names[i] for i in np.nonzero(cm.cap_static)[0]] + \
                [cm.box_names[i] for i in np.nonzero(cm.box_static)[0]]
  box_names = [b.name for b in task.boxes] + list(task.obstacle_geoms)
  del names
  data = mujoco.MjData(model)
  fromto = np.zeros(6)
  for k, q in enumerate(qs):
    data.qpos[:] = q
    mujoco.mj_kinematics(model, data)
    for p, (a, b) in enumerate(self_pairs):
      ref = mujoco.mj_geomDistance(model, data, model.geom(a).id, model.geom(b).id, 10.0, fromto)
      if p >= len(cm.cc_pairs) and ref < 0:  # capsule/box penetration: sign exact, depth a bound
        assert self_d[k, p] < 1e-5, (a, b, self_d[k, p], ref)
      else:  # exact for capsule pairs; a lower bound within 1e-4 where a box is involved
        assert ref - LOWER_BOUND_SLACK < self_d[k, p] < ref + 1e-5, (a, b, self_d[k, p], ref)
    for r, a in enumerate(static_rows):
      for s, b in enumerate(box_names):
        if not active[s]:
          continue
        ref = mujoco.mj_geomDistance(model, data, model.geom(a).id, model.geom(b).id, 10.0, fromto)
        ours = scene_d[k, r, s]
        if ref < 0:  # penetration of a box: sign exact, depth only bounded
          assert ours < 1e-5, (a, b, ours, ref)
        else:  # a lower bound, within the golden-section slack
          assert ref - LOWER_BOUND_SLACK < ours < ref + 1e-5, (a, b, ours, ref)


def assert_verdicts_match_mj_collision(task, obstacles, qs, margin=1e-3):
  """Free / colliding of `task.min_distance` agrees with mj_collision over the exported pair
  list at every q of `qs`, except within `margin` of contact; both verdicts occur."""
  model = task.mj_model(obstacles)
  boxes, active = task.scene_boxes(obstacles)
  dist = np.asarray(jax.jit(jax.vmap(lambda q: task.min_distance(q, jnp.asarray(boxes, jnp.float32),
                                                                 jnp.asarray(active))))(jnp.asarray(qs, jnp.float32)))
  data = mujoco.MjData(model)
  n_free = 0
  for k, q in enumerate(qs):
    data.qpos[:] = q
    mujoco.mj_kinematics(model, data)
    mujoco.mj_collision(model, data)
    deepest = min([c.dist for c in data.contact[: data.ncon]], default=np.inf)
    mj_free = data.ncon == 0
    n_free += mj_free
    ours_free = dist[k] > 0
    if ours_free != mj_free:
      assert abs(dist[k]) < margin or abs(deepest) < margin, (k, dist[k], deepest)
    if ours_free:  # never free where MuJoCo penetrates deeper than the margin
      assert deepest > -margin
  assert 0 < n_free < len(qs)  # the sample exercises both verdicts


@pytest.mark.parametrize("name", ["fixed_orientation", "dual_fixed", "triple", "tocabi_dual_fixed"])
def test_collision_verdicts_match_mj_collision(name, rng):
  """Free / colliding agrees with mj_collision over the exported pair list, except near contact."""
  task = tasks.get_task(name)
  obstacles = _obstacles(rng)
  assert_verdicts_match_mj_collision(task, obstacles, rng.uniform(task.lower, task.upper, size=(300, task.n)))
