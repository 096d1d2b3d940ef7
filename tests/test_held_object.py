"""A held object of your own (`tasks.HeldObject`): the paper's tray and cup re-expressed as
HeldObjects reproduce their tasks; a bar with box / capsule / sphere geoms is checked against
hand-computed grasps and MuJoCo's C API (`mj_kinematics`, `mj_collision`, `PathChecker`); bad
objects are refused with the problem named."""

import dataclasses
import importlib.util
import math
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from jaxconn import scenes, tasks
from jaxconn.planning import check as check_lib
from test_collision import assert_verdicts_match_mj_collision

DOWN = np.diag([1.0, -1.0, -1.0])        # tool z down, tool x along the object's x


def _rz(a):
  c, s = math.cos(a), math.sin(a)
  return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


BAR = tasks.HeldObject(
    "bar", grasps=(((0.0, 0.2, 0.0), DOWN), ((0.0, -0.2, 0.0), DOWN)),  # left (reference), right
    geoms=(tasks.ObjectGeom("bar_rod", "capsule", (0.02,), fromto=(0, -0.25, 0, 0, 0.25, 0)),
           tasks.ObjectGeom("bar_plate", "box", (0.08, 0.05, 0.01), pos=(0.0, 0.0, 0.03),
                            quat=(math.cos(0.3), 0.0, 0.0, math.sin(0.3))),   # turned 0.6 rad about z
           tasks.ObjectGeom("bar_knob", "sphere", (0.04,), pos=(0.0, 0.0, -0.05))),
    up_axis=2)


def _register(name, base, obj, **change):
  d = dataclasses.replace(tasks.TASK_DEFS[base], name=name, obj=obj, **change)
  tasks.register_task(d)
  return tasks.get_task(name)


@pytest.fixture(scope="module")
def bar_task():
  task = _register("dual_bar_t", "dual_fixed", BAR)
  yield task
  tasks.unregister_task("dual_bar_t")


def _projected(task, keep, seed=0):
  """Up to `keep` random configurations projected onto the manifold (limits and side check pass)."""
  q, ok, _ = jax.jit(jax.vmap(task.project))(task.random_q(jax.random.PRNGKey(seed), (256,)))
  q, ok = np.asarray(q, np.float64), np.asarray(ok)
  assert ok.sum() >= 4
  return q[ok][:keep]


def test_tray_as_a_held_object_reproduces_dual_fixed():
  (xp, xm), (cp, cm) = tasks.tray_geometry()
  inv_x = (-xm.T @ xp, xm.T)                       # the reference tool in the tray frame
  tray = tasks.HeldObject("my_tray", grasps=(inv_x, (inv_x[0] + inv_x[1] @ cp, inv_x[1] @ cm)),
                          geoms=(tasks.ObjectGeom("tray", "box", tasks.TRAY_HALF),), up_axis=2)
  ref = tasks.get_task("dual_fixed")
  try:
    task = _register("dual_fixed_mine", "dual_fixed", tray)
    np.testing.assert_allclose(task.obj_in_ref[0], ref.obj_in_ref[0], atol=1e-12)
    np.testing.assert_allclose(task.obj_in_ref[1], ref.obj_in_ref[1], atol=1e-12)
    np.testing.assert_allclose(task.rel[0][0], ref.rel[0][0], atol=1e-12)
    np.testing.assert_allclose(task.rel[0][1], ref.rel[0][1], atol=1e-12)
    assert (task.n, task.m, task.up_axis) == (ref.n, ref.m, ref.up_axis)
    for k in ("body_pos", "body_quat", "geom_pos", "geom_size", "site_pos"):
      np.testing.assert_allclose(getattr(task.model, k), getattr(ref.model, k), atol=1e-9)
    assert task.xml_pairs == ref.xml_pairs
    q = np.random.default_rng(0).uniform(ref.lower, ref.upper, (32, ref.n))  # any q: the same function
    f = jax.jit(jax.vmap(lambda x: (task.residual_and_jacobian(x), ref.residual_and_jacobian(x))))
    (r1, j1), (r2, j2) = f(jnp.asarray(q, jnp.float32))
    np.testing.assert_allclose(r1, r2, atol=1e-6)
    np.testing.assert_allclose(j1, j2, atol=1e-5)
    assert task.fingerprint != ref.fingerprint     # another definition: its own datasets
  finally:
    tasks.unregister_task("dual_fixed_mine")


def test_a_one_arm_object_with_its_up_axis_along_y_is_the_cup_constraint():
  # The tool's x axis (the cup's axis) is the mug's y axis: grasp rotation Rz(90 deg).
  mug = tasks.HeldObject("mug", grasps=(((0.0, 0.0, 0.0), _rz(math.pi / 2)),), up_axis=1,
                         geoms=(tasks.ObjectGeom("mug_body", "capsule", (0.03,), fromto=(0, -0.05, 0, 0, 0.05, 0)),))
  ref = tasks.get_task("fixed_orientation")
  try:
    task = _register("fixed_mug", "fixed_orientation", mug)
    assert (task.n, task.m, task.manifold_dim) == (7, 2, 5)
    qs = np.random.default_rng(1).uniform(ref.lower, ref.upper, (16, ref.n))
    r1, r2 = jax.jit(jax.vmap(lambda x: (task.residual(x), ref.residual(x))))(jnp.asarray(qs, jnp.float32))
    np.testing.assert_allclose(r1, r2, atol=1e-6)
    # MuJoCo C on the exported scene: the object site's y axis is the tool's x axis
    q = _projected(task, 32, seed=2)
    checker = check_lib.PathChecker(task, task.mj_model(None, layers=()))
    ref_checker = check_lib.PathChecker(ref, ref.mj_model(None, layers=()))
    for x in q:
      res, side = checker.residual(x)
      res_ref, side_ref = ref_checker.residual(x)
      np.testing.assert_allclose(res, res_ref, atol=1e-9)
      assert np.linalg.norm(res) < 2e-4 and side == side_ref
      d = checker.data
      np.testing.assert_allclose(d.site_xmat[checker.object].reshape(3, 3)[:, 1],
                                 d.site_xmat[checker.tcp[0]].reshape(3, 3)[:, 0], atol=1e-9)
  finally:
    tasks.unregister_task("fixed_mug")


def test_bar_grasps_hand_computed_and_checked_with_mujoco_c(bar_task):
  task = bar_task
  assert (task.n, task.m, task.manifold_dim) == (14, 8, 6)
  # inv(g0) o g1 by hand: DOWN^T ((0, -0.2, 0) - (0, 0.2, 0)) = (0, 0.4, 0), DOWN^T DOWN = I
  np.testing.assert_allclose(task.rel[0][0], [0.0, 0.4, 0.0], atol=1e-12)
  np.testing.assert_allclose(task.rel[0][1], np.eye(3), atol=1e-12)
  np.testing.assert_allclose(task.obj_in_ref[0], [0.0, 0.2, 0.0], atol=1e-12)
  # tool targets of an object pose: the object frame composed with each grasp (float64 NumPy)
  p, r = np.array([0.5, 0.1, 1.0]), _rz(0.7)
  tp, tm = task.tool_targets(jnp.asarray(p, jnp.float32), jnp.asarray(r, jnp.float32))
  for k, (gp, gm) in enumerate(BAR.grasps):
    np.testing.assert_allclose(tp[k], p + r @ np.asarray(gp), atol=1e-6)
    np.testing.assert_allclose(tm[k], r @ gm, atol=1e-6)
  # on the manifold, by mj_kinematics on the exported scene: each tool sits at object o grasp,
  # the object's z axis is up, the plate's geom is the object frame o its own pose
  checker = check_lib.PathChecker(task, task.mj_model(None, layers=()))
  d = checker.data
  plate = checker.model.geom("bar_plate").id
  for x in _projected(task, 32, seed=3):
    res, side = checker.residual(x)
    assert np.linalg.norm(res) < 2e-4 and side
    o_p, o_m = d.site_xpos[checker.object], d.site_xmat[checker.object].reshape(3, 3)
    assert o_m[2, 2] > 1 - 1e-6
    for k, (gp, gm) in enumerate(BAR.grasps):
      np.testing.assert_allclose(d.site_xpos[checker.tcp[k]], o_p + o_m @ np.asarray(gp), atol=2e-4)
      np.testing.assert_allclose(d.site_xmat[checker.tcp[k]].reshape(3, 3), o_m @ gm, atol=2e-4)
    np.testing.assert_allclose(d.geom_xpos[plate], o_p + o_m @ [0.0, 0.0, 0.03], atol=1e-9)
    np.testing.assert_allclose(d.geom_xmat[plate].reshape(3, 3), o_m @ _rz(0.6), atol=1e-9)


def test_bar_collision_rules_and_verdicts_match_mj_collision(bar_task, rng):
  task = bar_task
  pairs = {frozenset(p) for p in task.xml_pairs}
  geoms = ("bar_rod", "bar_plate", "bar_knob")
  assert set(geoms) <= set(task.collision.cap_names + task.collision.box_names)
  assert "bar_plate" in task.collision.box_names and "bar_knob" in task.collision.cap_names
  hand = [g for g in task.collision.cap_names + task.collision.box_names if g.startswith("left_hand")]
  assert hand and all(frozenset((g, h)) not in pairs for g in geoms for h in hand)  # it holds the bar
  assert all(frozenset((g, "left_link3_col0")) in pairs for g in geoms)
  obstacles = np.array([[[0.5, 0.0, 1.0], [0.1, 0.1, 0.1]], [[0.45, 0.3, 0.9], [0.05, 0.05, 0.2]]])
  # configurations near the manifold put the bar between the hands, where the obstacles are
  q = _projected(task, 40, seed=4)
  noisy = np.clip(q[:, None] + rng.normal(0, 0.3, (len(q), 8, task.n)), task.lower, task.upper)
  assert_verdicts_match_mj_collision(task, obstacles, noisy.reshape(-1, task.n)[:300])


@pytest.mark.parametrize("change, match", [
    (dict(grasps=()), "grasps must be a non-empty tuple"),
    (dict(grasps=(((0, 0, 0), np.eye(3)),)), "the bar is held by 1 arm\\(s\\) \\(one grasp each\\), the robot has 2"),
    (dict(grasps=(((0, 0, 0), 2 * np.eye(3)), ((0, 0, 0), np.eye(3)))), "grasps\\[0\\] rotation must be a rotation matrix"),
    (dict(grasps=(((0, 0), np.eye(3)), ((0, 0, 0), np.eye(3)))), "grasps\\[0\\] position must be 3 finite numbers"),
    (dict(up_axis=3), "up_axis must be 0, 1 or 2"),
    (dict(name="my bar"), "must be an identifier"),
    (dict(geoms=(tasks.ObjectGeom("g", "cylinder", (0.1, 0.1)),)), "type must be 'box', 'capsule' or 'sphere'"),
    (dict(geoms=(tasks.ObjectGeom("g", "box", (0.1, 0.1)),)), "a box needs size = 3 positive number"),
    (dict(geoms=(tasks.ObjectGeom("g", "sphere", (-0.1,)),)), "a sphere needs size = 1 positive number"),
    (dict(geoms=(tasks.ObjectGeom("g", "capsule", (0.1,)),)), "a capsule needs fromto"),
    (dict(geoms=(tasks.ObjectGeom("g", "capsule", (0.1,), fromto=(0, 0, 0, 0, 0, 0)),)), "end points coincide"),
    (dict(geoms=(tasks.ObjectGeom("g", "box", (0.1, 0.1, 0.1), fromto=(0, 0, 0, 1, 0, 0)),)), "fromto is for capsules"),
    (dict(geoms=(tasks.ObjectGeom("g", "box", (0.1, 0.1, 0.1), quat=(0, 0, 0, 0)),)), "non-zero quaternion"),
    (dict(geoms=(tasks.ObjectGeom("g", "sphere", (0.1,)), tasks.ObjectGeom("g", "sphere", (0.2,)))), "names must be non-empty and differ"),
    (dict(geoms=(tasks.ObjectGeom("left_link3_col0", "sphere", (0.1,)),)), "'left_link3_col0' has the name of another geom"),
    (dict(geoms=(tasks.ObjectGeom("obstacle0", "sphere", (0.1,)),)), "'obstacle0' has the name of another geom"),
    (dict(geoms=(tasks.ObjectGeom("base", "sphere", (0.1,)),)), "'base' has the name of another geom"),
    (dict(geoms=((0.1, 0.1, 0.1),)), "must be a jaxconn.tasks.ObjectGeom"),
])
def test_bad_objects_name_the_problem(change, match):
  obj = dataclasses.replace(BAR, **change)
  d = dataclasses.replace(tasks.TASK_DEFS["dual_fixed"], name="dual_bad", obj=obj)
  with pytest.raises(ValueError, match=match):
    tasks.register_task(d)
  assert "dual_bad" not in tasks.TASK_DEFS


def test_one_grasp_needs_fixed_orientation():
  mug = tasks.HeldObject("mug", grasps=(((0.0, 0.0, 0.0), np.eye(3)),))
  d = dataclasses.replace(tasks.TASK_DEFS["fixed_orientation"], name="loose_mug", obj=mug,
                          fixed_orientation=False)
  with pytest.raises(ValueError, match="the mug is held by one arm.*no constraint"):
    tasks.register_task(d)


def test_the_dual_bar_example_registers_and_configures():
  path = pathlib.Path(__file__).resolve().parents[1] / "configs" / "examples" / "dual_bar.py"
  spec = importlib.util.spec_from_file_location("dual_bar_example", path)
  module = importlib.util.module_from_spec(spec)
  spec.loader.exec_module(module)
  try:
    task = tasks.get_task("dual_bar")
    assert (task.n, task.m, task.manifold_dim, task.up_axis) == (14, 8, 6, 2)
    np.testing.assert_allclose(task.rel[0][0], [0.0, 0.4, 0.0], atol=1e-12)
    cfg = module.get_config("quick")
    assert (cfg.task, cfg.meta.dof, cfg.meta.manifold_dim, cfg.model.feature_dim) == ("dual_bar", 14, 6, 64)
    assert scenes.SCENE_SPECS["dual_bar"] == scenes.SCENE_SPECS["dual_fixed"]
  finally:
    tasks.unregister_task("dual_bar")
