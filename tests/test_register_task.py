"""Your own task and robot (`tasks.register_task`): the shipped example configs/examples/ur_cup.py
against MuJoCo's C API and a float64 Denavit-Hartenberg reference, the collision rules, the
definition checks, and task plugins in a fresh process ($JAXCONN_TASKS)."""

import dataclasses
import importlib.util
import json
import math
import os
import pathlib
import subprocess
import sys

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from jaxconn import bench, scenes, tasks
from jaxconn import kinematics as kin
from test_bench import _fake_record
from test_collision import assert_verdicts_match_mj_collision

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "configs" / "examples" / "ur_cup.py"


def _import_example(module_name="ur_cup_example"):
  spec = importlib.util.spec_from_file_location(module_name, EXAMPLE)
  module = importlib.util.module_from_spec(spec)
  spec.loader.exec_module(module)
  return module


@pytest.fixture(scope="module")
def example():
  module = _import_example()
  yield module
  tasks.unregister_task("ur_cup")  # the other test files of this worker see the paper's six only


def _dh_tool(q, dh, base, gripper):
  """Standard DH in float64: T = Tz(base) prod_i Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) Tz(gripper)."""
  t = np.eye(4)
  t[:3, 3] = base
  for qi, (a, d, alpha) in zip(q, dh):
    c, s, ca, sa = math.cos(qi), math.sin(qi), math.cos(alpha), math.sin(alpha)
    t = t @ np.array([[c, -s * ca, s * sa, a * c], [s, c * ca, -c * sa, a * s], [0, sa, ca, d], [0, 0, 0, 1]])
  t = t @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, gripper], [0, 0, 0, 1.0]])
  return t[:3, 3], t[:3, :3]


def test_example_kinematics_match_dh_and_mujoco_c(example, rng):
  task = tasks.get_task("ur_cup")
  assert (task.n, task.m, task.manifold_dim, task.feature_dim) == (6, 2, 4, 32)
  assert "ur_cup" in tasks.list_tasks()
  # limits of +-pi: planned within the exported MJCF's +-3.14159 (6 significant digits), so that
  # paths up to a limit pass PathChecker on the exported scene
  exported = mujoco.MjModel.from_xml_string(task.spec.to_xml()).jnt_range
  assert np.all(task.lower >= exported[:, 0]) and np.all(task.upper <= exported[:, 1])
  np.testing.assert_allclose(task.upper, 3.14159, atol=3e-7)
  qs = rng.uniform(task.lower, task.upper, size=(12, task.n))
  qs[0] = 0.0
  fk = jax.jit(jax.vmap(lambda q: (kin.fk(task.chain, q), kin.site_jacobians(task.chain, q, task.tool_sites))))
  (xpos, xmat), (pos, mat, jacp, jacr) = fk(jnp.asarray(qs, jnp.float32))
  # the zero pose by hand: the arm stretched along -x at shoulder height, the wrist offsets along -y
  np.testing.assert_allclose(pos[0, 0], [-(0.425 + 0.3922), -(0.1333 + 0.0996 + 0.10),
                                         0.5 + 0.1625 - 0.0997], atol=1e-5)
  data = mujoco.MjData(task.model)
  for k, q in enumerate(qs):
    p_ref, r_ref = _dh_tool(q, example.DH, example.BASE, example.GRIPPER)
    np.testing.assert_allclose(pos[k, 0], p_ref, atol=1e-5)
    np.testing.assert_allclose(mat[k, 0], r_ref, atol=1e-5)
    data.qpos[:] = q
    mujoco.mj_kinematics(task.model, data)
    mujoco.mj_comPos(task.model, data)
    np.testing.assert_allclose(xpos[k], data.xpos, atol=1e-5)
    np.testing.assert_allclose(np.asarray(xmat[k]).reshape(-1, 9), data.xmat, atol=1e-5)
    jp, jr = np.zeros((3, task.n)), np.zeros((3, task.n))
    mujoco.mj_jacSite(task.model, data, jp, jr, int(task.tool_sites[0]))
    np.testing.assert_allclose(jacp[k, 0], jp, atol=1e-5)
    np.testing.assert_allclose(jacr[k, 0], jr, atol=1e-5)


def test_example_collision_rules_and_verdicts_match_mj_collision(example, rng):
  task = tasks.get_task("ur_cup")
  pairs = {frozenset(p) for p in task.xml_pairs}
  # the robot's own rules: the base stands on the pedestal, the gripper holds the cup, links
  # of one arm are checked from three apart on
  assert frozenset(("base_col", "pedestal")) not in pairs and frozenset(("base_col", "table_l")) not in pairs
  assert frozenset(("link1_col0", "pedestal")) in pairs
  assert frozenset(("gripper_col", "cup")) not in pairs and frozenset(("link3_col1", "cup")) in pairs
  assert frozenset(("link1_col0", "link3_col0")) not in pairs
  assert frozenset(("link1_col0", "link4_col0")) in pairs
  # every robot geom collides through the explicit pairs only
  robot = [g for g in task.collision.cap_names if g != "cup"]
  assert len(robot) == 10 and all(task.model.geom(g).contype == 0 for g in robot)
  obstacles = np.array([[[0.45, 0.0, 0.75], [0.08, 0.06, 0.12]], [[0.4, 0.4, 0.8], [0.06, 0.06, 0.06]]])
  assert_verdicts_match_mj_collision(task, obstacles, rng.uniform(task.lower, task.upper, size=(300, task.n)))


def test_register_is_idempotent_and_refuses_other_definitions(example):
  d = tasks.TASK_DEFS["ur_cup"]
  assert tasks.register_task(example.TASK, example.SCENES) is d          # the same definition
  again = _import_example("ur_cup_again")                                 # a second import
  assert again.TASK is not example.TASK and tasks.TASK_DEFS["ur_cup"] is d
  moved = dataclasses.replace(d, feature_dim=16)
  with pytest.raises(ValueError, match="already registered.*replace=True"):
    tasks.register_task(moved, example.SCENES)
  try:
    tasks.register_task(moved, example.SCENES, replace=True)
    assert tasks.get_task("ur_cup").feature_dim == 16
  finally:
    tasks.register_task(d, example.SCENES, replace=True)
  assert tasks.get_task("ur_cup").feature_dim == 32
  with pytest.raises(ValueError, match="paper's tasks and cannot be replaced"):
    tasks.register_task(dataclasses.replace(d, name="dual"))
  with pytest.raises(ValueError, match="cannot be removed"):
    tasks.unregister_task("dual")


def _one_link_arm(joint, geom):
  def build(worldbody):
    b = worldbody.add_body(name="l1", pos=[0, 0, 0.1])
    b.add_joint(name="j1", type=joint, axis=[0, 0, 1], range=[-1, 1])
    b.add_geom(name="c1", type=geom, size=[0.05, 0.1, 0])
    b.add_site(name="tcp", pos=[0, 0, 0.3])
    return {"arms": [{"joints": ["j1"], "links": [("l1", ["c1"])], "tcp": "tcp"}]}
  return build


def _unlisted_joint_arm(worldbody):
  b = worldbody.add_body(name="l1", pos=[0, 0, 0.1])
  b.add_joint(name="j1", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1], range=[-1, 1])
  b.add_geom(name="c1", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.05, 0, 0])
  b2 = b.add_body(name="l2", pos=[0, 0, 0.2])
  b2.add_joint(name="j2", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[1, 0, 0], range=[-1, 1])
  b2.add_site(name="tcp", pos=[0, 0, 0.1])
  return {"arms": [{"joints": ["j1"], "links": [("l1", ["c1"])], "tcp": "tcp"}]}


@pytest.mark.parametrize("change, match", [
    (dict(name="my task"), "must be an identifier"),
    (dict(obj="bottle"), "unknown object 'bottle'; valid: cup, tray, chair"),
    (dict(fixed_orientation=False), "without it the task has no constraint"),
    (dict(obj="tray"), "the tray is held by 2 arm"),
    (dict(robot="kuka"), "robot must be 'panda', 'tocabi' or a robot builder"),
    (dict(robot="panda", arms=()), "robot 'panda' needs arms"),
    (dict(robot="panda", arms=(("a_", (0, 0, 0), 0.0), ("a_", (0, 1, 0), 0.0))), "must differ"),
    (dict(arms=(("", (0, 0, 0), 0.0),)), "arms must be \\(\\) for robot"),
    (dict(robot=_one_link_arm(mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtGeom.mjGEOM_CYLINDER)), "'c1' is a mjGEOM_CYLINDER; collision geoms must be spheres, capsules or boxes"),
    (dict(robot=_one_link_arm(mujoco.mjtJoint.mjJNT_SLIDE, mujoco.mjtGeom.mjGEOM_SPHERE)), "hinge joints only"),
    (dict(robot=_unlisted_joint_arm), r"the arms list the joints \['j1'\], the model has \['j1', 'j2'\]"),
    (dict(robot=lambda wb: {"arms": [{"joints": []}]}), "arm 0 has no links, tcp"),
    (dict(robot=lambda wb: {"arms": []}), "non-empty 'arms' list"),
    (dict(mount=(tasks.Box("pedestal", (0, 0, 0), (0.1, 0.1, 0.1), "scene"),)), "layer='mount'"),
    (dict(scene=(tasks.Box("obstacle9", (0, 0, 0), (0.1, 0.1, 0.1), "scene"),)), "is taken"),
    (dict(scene=(tasks.Box("t", (0, 0, 0), (0.1, 0.0, 0.1), "scene"),)), "positive half sizes"),
    (dict(feature_dim=0), "feature_dim must be a positive int"),
])
def test_bad_definitions_name_the_problem(example, change, match):
  d = dataclasses.replace(tasks.TASK_DEFS["ur_cup"], **{"name": "ur_cup_bad", **change})
  with pytest.raises(ValueError, match=match):
    tasks.register_task(d)
  assert "ur_cup_bad" not in tasks.TASK_DEFS


def test_bad_regions_and_scene_specs(example):
  d = dataclasses.replace(tasks.TASK_DEFS["ur_cup"], name="ur_cup_bad")
  r = d.region
  for region, match in ((dataclasses.replace(r, lo=(1.0, 0, 0)), "lo <= hi"),
                        (dataclasses.replace(r, tilt=-0.1), "tilt must be >= 0"),
                        (dataclasses.replace(r, base_mat=np.diag([1.0, 1.0, -1.0])), "rotation matrix"),
                        (dataclasses.replace(r, hi=(1.0, np.nan, 1.0)), "finite numbers")):
    with pytest.raises(ValueError, match=match):
      tasks.register_task(dataclasses.replace(d, region=region))
  spec = example.SCENES
  for bad, match in ((dataclasses.replace(spec, places=spec.places[:1]), "at least two PoseRange"),
                     (dataclasses.replace(spec, obstacles=spec.obstacles[:2]), "exactly 3 BoxRange"),
                     (dataclasses.replace(spec, obstacles=(dataclasses.replace(spec.obstacles[0], anchor="table"),)
                                          + spec.obstacles[1:]), "anchor 'table'"),
                     (dataclasses.replace(spec, max_iters=0), "max_iters must be a positive int"),
                     (dataclasses.replace(spec, min_candidates=1), "min_candidates must be an int >= 2")):
    with pytest.raises(ValueError, match=match):
      tasks.register_task(d, bad)
  with pytest.raises(TypeError, match="SceneSpec"):
    tasks.register_task(d, {"places": ()})
  assert "ur_cup_bad" not in tasks.TASK_DEFS
  tasks.register_task(d)  # no scene spec: datasets and models, no scenes
  try:
    with pytest.raises(ValueError, match="has no scene spec.*scene_spec=SceneSpec"):
      scenes.generate_scenes("ur_cup_bad", num=1)
  finally:
    tasks.unregister_task("ur_cup_bad")
  with pytest.raises(KeyError, match="register_task.*JAXCONN_TASKS"):
    tasks.get_task("ur_cup_bad")


def _run(code, env_tasks, *args):
  env = dict(os.environ, JAXCONN_TASKS=env_tasks, PYTHONPATH=str(ROOT))
  return subprocess.run([sys.executable, *args] if args else [sys.executable, "-c", code],
                        capture_output=True, text=True, env=env, cwd=ROOT, timeout=600)


def test_plugins_load_in_a_fresh_process(tmp_path):
  out = _run("from jaxconn import tasks; print(tasks.get_task('ur_cup').n)", str(EXAMPLE))
  assert out.returncode == 0 and out.stdout.strip() == "6", out.stderr
  broken = tmp_path / "broken_tasks.py"
  broken.write_text("raise ImportError('no such robot package')\n")
  out = _run("from jaxconn import tasks; tasks.get_task('ur_cup')", f"{EXAMPLE}{os.pathsep}{broken}")
  assert out.returncode != 0
  assert f"task plugin '{broken}' (from $JAXCONN_TASKS) failed to load: ImportError: no such robot package" \
      in out.stderr
  out = _run("from jaxconn import tasks; tasks.get_task('ur_cup')", str(tmp_path / "missing.py"))
  assert "failed to load: FileNotFoundError" in out.stderr


def test_scene_cli_and_tables_for_a_registered_task(example, tmp_path):
  # python -m jaxconn.scenes finds the plugin's scene spec (the CLI runs jaxconn.scenes' main)
  out = _run(None, str(EXAMPLE), "-m", "jaxconn.scenes", "--task", "ur_cup", "--num", "2",
             "--attempts", "24", "--out", str(tmp_path), "--no-progress")
  assert out.returncode == 0, out.stderr
  summary = json.loads((tmp_path / "ur_cup.json").read_text())
  assert summary["num"] == 2 and summary["min_candidates"] >= scenes.MIN_CANDIDATES
  s = scenes.load_scenes("ur_cup", tmp_path)
  assert s.start_q.shape[-1] == 6
  # every stored candidate reaches its pose (float64 DH) with the cup upright
  for i in range(2):
    for q in s.start_q[i][s.start_mask[i]]:
      p, r = _dh_tool(np.asarray(q, np.float64), example.DH, example.BASE, example.GRIPPER)
      np.testing.assert_allclose(p, s.start_pos[i], atol=2e-3)
      assert r[2, 0] > 1 - 1e-3  # tool x along world z
  for strategy, solved in (("random", {0}), ("joint", {0, 1})):
    bench._write_json(bench.record_path(tmp_path, "ur_cup", "cbirrt", strategy),
                      _fake_record("ur_cup", strategy, solved, range(2)))
  written = bench.write_tables(tmp_path)
  assert tmp_path / "table_registered.md" in written and not (tmp_path / "table1.md").exists()
  text = (tmp_path / "table_registered.md").read_text()
  assert "| ur_cup | Joint-Space | 1.000 ± 0.000 | 100 | 2 |" in text
  assert "| ur_cup | Joint-Space vs Random | 2 | 1 | 0 | 1 | 0 | 1 | holds |" in text


def test_tasks_cli_lists_and_exports_registered_tasks(tmp_path):
  out = _run(None, str(EXAMPLE), "-m", "jaxconn.tasks", "--task", "ur_cup,dual", "--export", str(tmp_path))
  assert out.returncode == 0, out.stderr
  assert "| ur_cup | add_arm | cup | 6 | 2 | 4 | 32 | yes | a 6-DoF arm" in out.stdout
  assert "| dual | panda x2 | tray | 14 | 6 | 8 | 64 | yes |" in out.stdout
  model = mujoco.MjModel.from_xml_path(str(tmp_path / "ur_cup.xml"))  # standalone, qpos = q
  data = mujoco.MjData(model)
  mujoco.mj_kinematics(model, data)
  np.testing.assert_allclose(data.site("tcp").xpos, [-0.8172, -0.3329, 0.5628], atol=1e-6)
  out = _run(None, "", "-m", "jaxconn.tasks", "--task", "ur_cup")  # no plugin: unknown
  assert out.returncode == 2 and "unknown task(s) ['ur_cup']; valid: dual, dual_fixed" in out.stderr


def test_a_changed_task_does_not_reuse_its_old_dataset(example, tmp_path):
  from jaxconn import data
  d = dataclasses.replace(tasks.TASK_DEFS["ur_cup"], name="ur_cup_fp")
  tasks.register_task(d)
  try:
    fp = tasks.get_task("ur_cup_fp").fingerprint
    assert fp != tasks.get_task("ur_cup").fingerprint  # the name is part of what a task is
    cfg = dict(num_samples=8, mode="project", chunk_size=64, max_iters=30)
    path = data.generate("ur_cup_fp", cfg, tmp_path, progress=False)
    assert data.load_dataset(path)["manifest"]["task_fingerprint"] == fp
    assert data.generate("ur_cup_fp", cfg, tmp_path, progress=False) == path  # unchanged: reused
    wider = dataclasses.replace(d, scene=d.scene + (tasks.Box("shelf", (0.0, 0.6, 0.3), (0.1, 0.1, 0.3), "scene"),))
    tasks.register_task(wider, replace=True)
    assert tasks.get_task("ur_cup_fp").fingerprint != fp
    with pytest.raises(ValueError, match="generated for another definition of task 'ur_cup_fp'.*delete it"):
      data.generate("ur_cup_fp", cfg, tmp_path, progress=False)
    # a partial dataset (chunks) of another definition is refused too, not resumed
    stem = data.dataset_stem("ur_cup_fp", data._cfg(cfg), 0)
    (tmp_path / f"{stem}.npz").unlink()
    (tmp_path / f"{stem}.chunks").mkdir()
    (tmp_path / f"{stem}.chunks" / "task_fingerprint.txt").write_text(fp)
    with pytest.raises(ValueError, match="the partial dataset .* another definition"):
      data.generate("ur_cup_fp", cfg, tmp_path, progress=False)
  finally:
    tasks.unregister_task("ur_cup_fp")
  # the paper's tasks: the same fingerprint in a fresh process
  out = _run("from jaxconn import tasks; print(tasks.get_task('dual').fingerprint)", "")
  assert out.returncode == 0 and out.stdout.strip() == tasks.get_task("dual").fingerprint
