"""The OMPL peer (bench/peers/ompl_rrtconnect.py): callbacks, records, tables; a real plan if ompl is installed."""

import importlib.util
import json
import pathlib
import sys

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from jaxconn import bench, tasks
from jaxconn.planning import check as check_lib
from jaxconn.planning import tasks as ptasks

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench" / "peers"))
import ompl_rrtconnect as peer  # noqa: E402

HAVE_OMPL = importlib.util.find_spec("ompl") is not None
FAR = np.array([[c, [0.05, 0.05, 0.05]] for c in
                ([-1.6, 0.0, 0.1], [-1.6, 1.0, 0.1], [-1.6, -1.0, 0.1])])


def _manifold_points(task, num, seed=0):
  q, _, _ = jax.jit(jax.vmap(lambda x: task.project(x, tol=1e-5)))(
      task.random_q(jax.random.PRNGKey(seed), (num,)))
  return np.asarray(q, np.float64)


@pytest.mark.parametrize("name", ["fixed_orientation", "dual_fixed"])
def test_mujoco_callbacks_match_jax(name, tmp_path):
  """MujocoFns (the OMPL callbacks) = Task.residual_and_jacobian / Task.is_valid."""
  task = tasks.get_task(name)
  scenes = bench.load_scenes(name)
  xml = task.export_xml(tmp_path / "s.xml", obstacles=scenes.obstacles[0])
  mj = peer.MujocoFns(task, xml, ptasks.DEFAULT_MARGIN)
  rng = np.random.default_rng(0)
  q = np.concatenate([_manifold_points(task, 40), rng.uniform(task.lower, task.upper, (40, task.n))])
  f_ref, j_ref = (np.asarray(a) for a in jax.jit(jax.vmap(task.residual_and_jacobian))(
      jnp.asarray(q, jnp.float32)))
  for k in range(len(q)):
    f, jac = mj.residual_and_jacobian(q[k])
    np.testing.assert_allclose(f, f_ref[k], atol=1e-4)
    np.testing.assert_allclose(mj.residual(q[k]), f, atol=1e-12)
    np.testing.assert_allclose(jac, j_ref[k], atol=1e-4)
  if name != "fixed_orientation":
    return  # validity: one task is enough (the same code path for all)
  sp = ptasks.scene_params(task, scenes.obstacles[0])
  v_ref = np.asarray(jax.jit(jax.vmap(lambda x: task.is_valid(
      x, sp.boxes, sp.active, ptasks.DEFAULT_MARGIN)))(jnp.asarray(q, jnp.float32)))
  v = np.array([mj.valid(x) for x in q])
  assert v.any() and not v.all()
  assert (v == v_ref).mean() >= 0.97  # margin: MuJoCo exact vs our certified lower bound


def _fake_plan(calls):
  def plan(task, fns, start, goal, time_limit, settings, seed=None):
    calls.append((np.array(start), np.array(goal)))
    if len(calls) % 2:  # odd calls (the random strategy): "solved", a straight path
      path = np.linspace(start, goal, 5).astype(np.float64)
      return {"success": True, "status": "SOLVED", "time_s": 1.5, "iterations": 7,
              "steps": 11, "path": path, "postprocess_s": 0.1, "ompl_status": "Exact solution"}
    return {"success": False, "status": "TIMEOUT", "time_s": None, "iterations": 3,
            "steps": 5, "path": np.zeros((0, task.n)), "postprocess_s": 0.0,
            "ompl_status": "Timeout"}
  return plan


def test_records_resume_and_tables(tmp_path):
  scenes = bench.load_scenes("fixed_orientation")
  calls = []
  recs = peer.run_task("fixed_orientation", strategies=("random", "joint"), num_scenes=2,
                       time_limit=3.0, out=tmp_path, scenes=scenes, check=5,
                       plan_fn=_fake_plan(calls), log=lambda *a: None)
  assert len(calls) == 4
  path = bench.record_path(tmp_path, "fixed_orientation", "ompl", "random")
  rec = json.loads(path.read_text())
  assert rec["format"] == "jaxconn-bench" and rec["planner"] == "ompl"
  assert rec["settings"]["planner_config"]["delta"] == 0.01
  assert rec["settings"]["tol"] == ptasks.DEFAULT_TOL
  assert "ompl" in rec["environment"]
  q0 = rec["queries"]["0"]
  # the start handed to the planner is the recorded candidate of the packaged scene
  np.testing.assert_array_equal(calls[0][0], scenes.start_q[0][q0["start_index"]])
  assert q0["success"] and q0["time_s"] == 1.5 and q0["status"] == "SOLVED"
  wp = bench.load_path(tmp_path / q0["waypoints"])
  assert wp.shape == (5, 7) and q0["path_length"] > 0
  # the re-check ran on the (invalid) straight path and says so
  assert q0["check"] is not None and not q0["check"]["ok"]
  assert recs["random"]["queries"]["1"]["success"]
  assert not recs["joint"]["queries"]["1"]["success"]
  assert recs["joint"]["queries"]["1"]["status"] == "TIMEOUT"
  # same pairs as jaxconn.bench would pick (joint: the closest accepted pair)
  fns = ptasks.task_fns(tasks.get_task("fixed_orientation"))
  ok = ptasks.candidate_ok(tasks.get_task("fixed_orientation"), fns)
  sp = ptasks.stack_params([ptasks.scene_params(tasks.get_task("fixed_orientation"),
                                                scenes.obstacles[i]) for i in (0, 1)])
  sm = scenes.start_mask[:2] & np.asarray(ok(scenes.start_q[:2].astype(np.float32), sp))
  gm = scenes.goal_mask[:2] & np.asarray(ok(scenes.goal_q[:2].astype(np.float32), sp))
  i, j = bench.select_pairs("joint", scenes.start_q[:2], sm, scenes.goal_q[:2], gm)
  joint = json.loads(bench.record_path(tmp_path, "fixed_orientation", "ompl", "joint").read_text())
  assert [joint["queries"][str(k)]["start_index"] for k in (0, 1)] == i.tolist()
  assert [joint["queries"][str(k)]["goal_index"] for k in (0, 1)] == j.tolist()

  # resume: nothing left to plan
  def boom(*a, **k):
    raise AssertionError("planned a finished query")
  peer.run_task("fixed_orientation", strategies=("random", "joint"), num_scenes=2,
                time_limit=3.0, out=tmp_path, scenes=scenes, plan_fn=boom, log=lambda *a: None)
  with pytest.raises(bench.BenchError, match="other settings"):
    peer.run_task("fixed_orientation", strategies=("random",), num_scenes=2, time_limit=4.0,
                  out=tmp_path, scenes=scenes, plan_fn=boom, log=lambda *a: None)

  # tables: no CBiRRT records -> no table; with them, OMPL columns beside CBiRRT's
  assert not (tmp_path / "table1.md").exists() and bench.write_tables(tmp_path) == []
  cb = json.loads(path.read_text())
  cb["planner"], cb["settings"] = "cbirrt", {**cb["settings"], "planner_config": {"step": 0.1}}
  for e in cb["queries"].values():
    e.update(success=False, status="TIMEOUT", time_s=None, check=None)
  bench._write_json(bench.record_path(tmp_path, "fixed_orientation", "cbirrt", "random"), cb)
  only_peer = {**json.loads(path.read_text()), "task": "dual"}  # a task only OMPL ran
  bench._write_json(bench.record_path(tmp_path, "dual", "ompl", "random"), only_peer)
  bench.write_tables(tmp_path)
  text = (tmp_path / "table1.md").read_text()
  assert "| OMPL time (s) | OMPL success (%) |" in text
  row = next(line for line in text.splitlines() if line.startswith("| Fixed Orientation | Random"))
  cells = [c.strip() for c in row.split("|")[1:-1]]
  assert cells[2] == "-" and cells[3] == "0"                      # CBiRRT
  assert cells[7] == "1.500 ± 0.000" and cells[8] == "100 (n 2, check 0/2)"  # OMPL
  assert cells[9:] == ["6.599 ± 11.533", "92"]                     # paper
  assert "`fixed_orientation` OMPL: " in text and "delta 0.01 rad" in text
  assert ("| Dual Manipulation | Random | - | - | - | - | - | 1.500 ± 0.000 | "
          "100 (n 2, check 0/2) | 37.403 ± 34.414 | 31 |") in text
  (tmp_path / "dual" / "ompl_random.json").unlink()
  # without peer records the layout is the CBiRRT-only one
  (tmp_path / "fixed_orientation" / "ompl_random.json").unlink()
  (tmp_path / "fixed_orientation" / "ompl_joint.json").unlink()
  bench.write_tables(tmp_path)
  text = (tmp_path / "table1.md").read_text()
  assert "OMPL" not in text and text.count("|---") == 9


@pytest.mark.skipif(not HAVE_OMPL, reason="ompl not installed (pip install -e '.[peers]')")
def test_ompl_plans_an_easy_query(tmp_path):
  task = tasks.get_task("fixed_orientation")
  xml = task.export_xml(tmp_path / "far.xml", obstacles=FAR)
  fns = peer.MujocoFns(task, xml, ptasks.DEFAULT_MARGIN)
  pts = [q for q in _manifold_points(task, 64, seed=3) if fns.valid(q)]
  # the closest valid pair at least 0.3 rad apart: an easy but non-trivial query
  d = np.linalg.norm(np.array(pts)[:, None] - np.array(pts)[None], axis=-1)
  d[d < 0.3] = np.inf
  a, b = np.unravel_index(np.argmin(d), d.shape)
  start, goal = pts[a].astype(np.float32), pts[b].astype(np.float32)
  res = peer.plan_query(task, fns, start, goal, 20.0, peer.OmplSettings(simplify_s=0.5), seed=1)
  assert res["success"], res["ompl_status"]
  path = res["path"]
  assert np.linalg.norm(np.diff(path, axis=0), axis=-1).max() <= 0.0101
  report = check_lib.PathChecker(task, xml).check(path, start, goal)
  assert report.ok, report.problems


def test_newton_project_is_cbirrts_projection(tmp_path):
  """The peer's projection (float64, MuJoCo C callbacks) follows jaxconn.constraints.project
  (JAX float32): both converge from off-manifold starts, to the same points."""
  task = tasks.get_task("dual_fixed")
  settings = peer.OmplSettings()
  mj = peer.MujocoFns(task, task.export_xml(tmp_path / "s.xml"), ptasks.DEFAULT_MARGIN)
  rng = np.random.default_rng(3)
  on = _manifold_points(task, 12, seed=1)
  q0 = np.concatenate([on + rng.normal(0.0, 0.3, on.shape),
                       rng.uniform(task.lower, task.upper, (12, task.n))])
  ref = jax.jit(jax.vmap(lambda x: task.project(x, tol=settings.project_tol,
                                                max_iters=settings.max_iters)))
  q_ref, _, fnorm_ref = (np.asarray(a) for a in ref(jnp.asarray(q0, jnp.float32)))
  ok_ref = fnorm_ref < settings.project_tol
  out = [peer.newton_project(mj.residual_and_jacobian, q.copy(), settings) for q in q0]
  ok = np.array([o[1] for o in out])
  assert ok_ref.all() and ok.all()  # the clipped DLS steps converge from all of these starts
  for (q, _), q_r in zip(out, q_ref):
    assert np.linalg.norm(mj.residual(q)) <= settings.project_tol
    np.testing.assert_allclose(q, q_r, atol=1e-3)


def _circle_fj(q):
  """The unit circle in the plane: f = |q|^2 - 1 (hand-checkable geodesics)."""
  return np.array([q @ q - 1.0]), 2.0 * q[None, :]


@pytest.mark.parametrize("target, end", [
    ((0.0, 1.0), "reached"),       # a quarter turn: the projected walk gets there
    ((-1.0, 0.0), "no_progress"),  # the antipode: the first step projects back onto the start
    ((0.0, 0.5), "no_progress"),   # off the manifold: it stalls at (0, 1), 0.5 away
])
def test_traverse_manifold_hand_cases(target, end):
  settings = peer.OmplSettings(delta=0.05, project_tol=1e-9)
  got, walk = peer.traverse_manifold(_circle_fj, np.array([1.0, 0.0]), np.array(target), settings)
  assert got == end
  np.testing.assert_allclose(np.linalg.norm(walk, axis=1), 1.0, atol=1e-8)  # on the circle
  steps = np.linalg.norm(np.diff(walk, axis=0), axis=1)
  assert (steps <= 2 * settings.delta).all()
  if target == (0.0, 1.0):  # ~ (pi/2) / delta steps, ending within delta of the target
    assert np.linalg.norm(walk[-1] - target) <= settings.delta
    assert abs(len(walk) - np.pi / 2 / 0.05) < 4
  if target == (-1.0, 0.0):
    assert len(walk) == 1
  if target == (0.0, 0.5):
    np.testing.assert_allclose(walk[-1], [0.0, 1.0], atol=0.05)


@pytest.mark.skipif(not HAVE_OMPL, reason="ompl not installed (pip install -e '.[peers]')")
def test_extension_walks_match_ompls_interpolate(tmp_path):
  """geodesic_walks' replay ends "reached" exactly when OMPL's own
  ConstrainedStateSpace::interpolate moves RRTConnect's extension off the root."""
  task = tasks.get_task("fixed_orientation")
  xml = task.export_xml(tmp_path / "far.xml", obstacles=FAR)
  fns = peer.MujocoFns(task, xml, ptasks.DEFAULT_MARGIN)
  pts = _manifold_points(task, 9, seed=5)
  root, targets = pts[0], pts[1:]
  res = peer.geodesic_walks(task, fns, root, len(targets), peer.OmplSettings(delta=0.05),
                            targets=targets)
  moved = [r["ompl_moved"] for r in res["rows"]]
  reached = [r["replay_end"] == "reached" for r in res["rows"]]
  assert moved == reached and res["summary"]["replay_agrees"] == len(targets)
  assert any(moved) and not all(moved), moved  # both outcomes occur among these targets
  for r in res["rows"]:
    assert (r["replay_remaining"] <= 0.05) == (r["replay_end"] == "reached")
    assert r["sample_on_manifold"]
