"""Benchmark pipeline: real-task planning checked by MuJoCo's C API, strategies, records, tables.

The real-task test compiles the planner for fixed_orientation (about a minute on a 2-core
CPU); closed-chain paths (dual_fixed) are checked from committed benchmark records in
test_check_paths.py, since compiling that planner takes minutes on a CPU. Scenes come from a small stand-in with the arrays of ``jaxconn.scenes.Scenes``
(candidates from ``ik.solve_batch``), so the tests do not depend on packaged scene files.
"""

import dataclasses
import json
import pathlib
import subprocess

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from jaxconn import _io, bench, ik, query, tasks
from jaxconn.planning import cbirrt
from jaxconn.planning import check as check_lib
from jaxconn.planning import tasks as ptasks

# Cheap planner settings for the CPU (fewer compiled edge sizes, no shortcutting).
TEST_PLANNER = dict(step=0.05, lam=2.0, shortcut_iters=0)
FAR = [[-1.6, 0.0, 0.1], [-1.6, 1.0, 0.1], [-1.6, -1.0, 0.1]]  # obstacles out of reach


@dataclasses.dataclass
class StandInScenes:
  """The arrays of jaxconn.scenes.Scenes, for a few easy scenes."""
  task_name: str
  obstacles: np.ndarray
  start_pos: np.ndarray
  start_mat: np.ndarray
  goal_pos: np.ndarray
  goal_mat: np.ndarray
  start_q: np.ndarray
  start_mask: np.ndarray
  goal_q: np.ndarray
  goal_mask: np.ndarray
  fp: str = "stand-in"

  def fingerprint(self) -> str:  # jaxconn.scenes.Scenes.fingerprint's role
    return self.fp

  def export_xml(self, i, path, **kw):
    return tasks.get_task(self.task_name).export_xml(path, obstacles=self.obstacles[i], **kw)


def stand_in_scenes(name, num=2, seed=0, restarts=8, draws=128):
  """Scenes whose start / goal object poses come from valid projected configurations (so IK
  has solutions); candidates = that configuration + distinct IK solutions from `restarts` seeds.
  """
  task = tasks.get_task(name)
  fns = ptasks.task_fns(task)
  key = jax.random.PRNGKey(seed)
  obstacles = np.array([[c, [0.05, 0.05, 0.05]] for c in FAR])
  sp = ptasks.stack_params([ptasks.scene_params(task, obstacles)])
  project = jax.jit(jax.vmap(lambda x: task.project(x, tol=1e-4)))
  valid = lambda x: np.asarray(ptasks.candidate_ok(task, fns)(x[None], sp)[0])  # noqa: E731
  q, _, _ = project(task.random_q(key, (draws,)))
  q = np.asarray(q)[valid(q)]
  q = q[:2 * num]
  assert len(q) == 2 * num, "too few valid projected configurations"
  pos, mat = jax.vmap(task.object_pose)(jnp.asarray(q))
  boxes, active = task.scene_boxes(obstacles)
  qi, keep, _ = ik.solve_batch(task, key, pos, mat, jnp.asarray(boxes, jnp.float32),
                               jnp.asarray(active), restarts=restarts, max_iters=50)
  cand = np.concatenate([q[:, None], np.asarray(qi)], 1).astype(np.float32)
  mask = np.concatenate([np.ones((len(q), 1), bool), np.asarray(keep)], 1)
  pos, mat = np.asarray(pos, np.float64), np.asarray(mat, np.float64)
  return StandInScenes(name, np.repeat(obstacles[None], num, 0), pos[0::2], mat[0::2], pos[1::2],
                       mat[1::2], cand[0::2], mask[0::2], cand[1::2], mask[1::2])


# ------------------------------------------------------------- strategies ---


def test_select_pairs_respect_masks_and_match_references(bundle_dir):
  rng = np.random.default_rng(1)
  starts, goals = rng.normal(size=(5, 6, 7)), rng.normal(size=(5, 4, 7))
  smask, gmask = rng.random((5, 6)) < 0.5, rng.random((5, 4)) < 0.5
  smask[:, 0] = gmask[:, -1] = True
  fm = query.FeatureModel.load(bundle_dir)
  for s in bench.STRATEGIES:
    i, j = bench.select_pairs(s, starts, smask, goals, gmask, model=fm, scene_ids=range(10, 15))
    assert smask[np.arange(5), i].all() and gmask[np.arange(5), j].all(), s
  i, j = bench.select_pairs("joint", starts, smask, goals, gmask)
  for q in range(5):
    d = [(np.linalg.norm(starts[q, a] - goals[q, b]), a, b) for a in range(6) for b in range(4)
         if smask[q, a] and gmask[q, b]]
    assert (i[q], j[q]) == min(d)[1:]
  fi, fj, _ = fm.select_pair(starts, goals, start_mask=smask, goal_mask=gmask, metric="joint")
  np.testing.assert_array_equal((i, j), (fi, fj))
  i, j = bench.select_pairs("feature", starts, smask, goals, gmask, model=fm)
  f_s, f_g = np.asarray(fm.embed(starts)), np.asarray(fm.embed(goals))
  for q in range(5):
    d = np.linalg.norm(f_s[q][:, None] - f_g[q][None], axis=-1)
    d[~smask[q]] = np.inf
    d[:, ~gmask[q]] = np.inf
    assert d[i[q], j[q]] <= d.min() + 1e-5
  # Random: a scene's pick depends on (seed, scene id) only.
  a = bench.select_pairs("random", starts, smask, goals, gmask, scene_ids=range(10, 15))
  b = bench.select_pairs("random", starts[2:], smask[2:], goals[2:], gmask[2:], scene_ids=range(12, 15))
  np.testing.assert_array_equal(np.stack(a)[:, 2:], np.stack(b))
  with pytest.raises(ValueError, match="no start"):
    bench.select_pairs("joint", starts, np.zeros_like(smask), goals, gmask)


def test_cli_rejects_unknown_names():
  with pytest.raises(SystemExit, match="valid: cbirrt, latent"):
    bench.main(["--planner", "rrtstar"])
  with pytest.raises(SystemExit, match="unknown task"):
    bench.main(["--task", "quadruple"])
  with pytest.raises(ValueError, match="unknown planner 'rrtstar'"):
    bench.run_task("dual", planner="rrtstar")


@pytest.mark.parametrize("args,match", [
    (["--time-limit", "0"], "--time-limit: must be a finite number > 0, got '0'"),
    (["--time-limit", "nan"], "--time-limit: must be a finite number > 0, got 'nan'"),
    (["--time-limit", "soon"], "--time-limit: 'soon' is not a number"),
    (["--scenes", "-1"], "--scenes: must be a finite number > 0, got '-1'"),
    (["--scenes", "2.5"], "--scenes: '2.5' is not an integer"),
    (["--lanes", "0"], "--lanes: must be a finite number > 0, got '0'"),
    (["--step", "0"], "--step: must be a finite number > 0, got '0'"),
    (["--compact-every", "-1"], "--compact-every must be >= 0")])
def test_cli_rejects_bad_numbers(capsys, args, match):
  with pytest.raises(SystemExit) as e:
    bench.main(args)
  assert e.value.code == 2 and match in capsys.readouterr().err


def test_cli_rejects_a_tree_ceiling_below_the_capacity(tmp_path):
  # CBiRRTConfig refuses it before any model, scene or record is touched.
  with pytest.raises(SystemExit, match="max_capacity 2048 is below capacity 4096.*--max-capacity"):
    bench.main(["--task", "dual", "--capacity", "4096", "--max-capacity", "2048",
                "--out", str(tmp_path), "--no-progress"])
  assert not any(tmp_path.iterdir())


def test_missing_model_and_scene_files_are_bench_errors(tmp_path):
  # A missing foo.bundle is not trained into (training writes <dir>/model.bundle).
  with pytest.raises(bench.BenchError, match=r"no model bundle at .*foo.bundle: pass an existing"):
    bench.ensure_model("dual", str(tmp_path / "foo.bundle"), None)
  bad = tmp_path / "model.bundle"
  bad.write_bytes(b"not a bundle")
  with pytest.raises(bench.BenchError, match=r"model.bundle is not a jaxconn model bundle"):
    bench.ensure_model("dual", str(tmp_path), None)
  with pytest.raises(bench.BenchError, match=r"python -m jaxconn.scenes --task dual"):
    bench.load_scenes("dual", str(tmp_path / "none"))


# ------------------------------------------------------------ real tasks ---


def _run_and_check(name, tmp_path, bundle=None, time_limit=20.0, **scene_kw):
  scenes = stand_in_scenes(name, **scene_kw)
  strategies = ("random", "joint") + (("feature",) if bundle else ())
  records = bench.run_task(name, strategies=strategies, num_scenes=2, time_limit=time_limit,
                           out=tmp_path, checkpoint=str(bundle), scenes=scenes, check=2,
                           capacity=512, planner_overrides=TEST_PLANNER, progress=False)
  task = tasks.get_task(name)
  solved = 0
  for s, rec in records.items():
    on_disk = json.loads(bench.record_path(tmp_path, name, "cbirrt", s).read_text())
    assert on_disk["queries"].keys() == {"0", "1"} and on_disk["environment"]["device"]
    for key, e in on_disk["queries"].items():
      i = int(key)
      assert e["obstacles"] == scenes.obstacles[i].tolist()
      start = scenes.start_q[i, e["start_index"]]
      goal = scenes.goal_q[i, e["goal_index"]]
      assert scenes.start_mask[i, e["start_index"]] and scenes.goal_mask[i, e["goal_index"]]
      if not e["success"]:
        continue
      solved += 1
      path = bench.load_path(tmp_path / e["waypoints"])
      assert e["check"] is not None and e["check"]["ok"], e["check"]
      report = check_lib.PathChecker(task, tmp_path / e["scene_xml"]).check(path, start, goal)
      assert report.ok, report.problems
      assert report.num_points > len(path)  # segments were subdivided
      assert abs(e["path_length"] - np.linalg.norm(np.diff(path.astype(np.float64), axis=0),
                                                   axis=-1).sum()) < 1e-3
  assert solved >= 2, "expected at least two of the easy queries to be solved"
  return scenes, records


def test_fixed_orientation_paths_pass_mujoco_check_and_resume(tmp_path, bundle_dir):
  name = "fixed_orientation"
  scenes, records = _run_and_check(name, tmp_path, bundle_dir)
  task = tasks.get_task(name)
  # The checker rejects broken paths: a moved waypoint, a wrong start, an obstacle in the way.
  e = next(e for r in records.values() for e in r["queries"].values() if e["success"])
  path = bench.load_path(tmp_path / e["waypoints"])
  start = scenes.start_q[e["scene"], e["start_index"]]
  checker = check_lib.PathChecker(task, tmp_path / e["scene_xml"])
  bent = path.copy()
  bent[len(path) // 2, 1] += 0.05  # joint 0 (about world z) keeps the cup upright
  assert any("residual" in p for p in checker.check(bent).problems)
  assert any("start" in p for p in checker.check(path, start + 1e-3, None).problems)
  mid = path[len(path) // 2]
  checker.residual(mid)
  tcp = checker.data.site_xpos[checker.tcp[0]].copy()
  blocked = check_lib.PathChecker(task, task.mj_model(np.array([[tcp, [0.03] * 3]])))
  assert any("collision" in p for p in blocked.check(path).problems)
  # Resume: nothing left to plan; other settings are refused.
  def no_plan(*a, **k):
    raise AssertionError("planned again")
  again = bench.run_task(name, strategies=tuple(records), num_scenes=2, time_limit=20.0, out=tmp_path,
                         checkpoint=str(bundle_dir), scenes=scenes, capacity=512,
                         planner_overrides=TEST_PLANNER, progress=False, plan_fn=no_plan)
  assert again.keys() == records.keys()
  with pytest.raises(bench.BenchError, match="other settings"):
    bench.run_task(name, strategies=("joint",), num_scenes=2, time_limit=5.0, out=tmp_path,
                   scenes=scenes, capacity=512, planner_overrides=TEST_PLANNER, progress=False,
                   plan_fn=no_plan)
  written = bench.write_tables(tmp_path)
  assert [p.name for p in written] == ["table1.md", "success_rates.png"]
  table = (tmp_path / "table1.md").read_text()
  assert "| Fixed Orientation | Feature-Space |" in table and "| 100 |" in table  # paper's 100 %
  assert "6.599 ± 11.533" in table and "2 scenes" in table
  # Our cells, recomputed from the records on disk: mean ± std of the solved queries' times,
  # success %, n, mean path length, MuJoCo-C checks passed / made.
  for s in records:
    qs = list(json.loads(bench.record_path(tmp_path, name, "cbirrt", s).read_text())
              ["queries"].values())
    won = [q for q in qs if q["success"]]
    t = np.array([q["time_s"] for q in won], np.float64)
    checks = [q["check"] for q in qs if q["check"]]
    cells = (f"{t.mean():.3f} ± {t.std():.3f} | {100 * len(won) / len(qs):.0f} | {len(qs)} | "
             f"{np.mean([q['path_length'] for q in won]):.2f} | "
             f"{sum(c['ok'] for c in checks)}/{len(checks)} |") if won else "- | 0 | "
    assert f"| Fixed Orientation | {bench.STRATEGY_NAMES[s]} | {cells}" in table, s


def fake_result(starts, goals, ok, fail, capacity=0):
  """A PlanResult solving problems ``ok`` with the straight start-goal path; status ``fail`` else."""
  b = len(starts)
  paths = [np.stack([s, g]) if o else np.zeros((0, starts.shape[1]), np.float32)
           for o, s, g in zip(ok, starts, goals)]
  return cbirrt.PlanResult(
      success=ok, status=np.where(ok, cbirrt.Status.SOLVED, fail),
      time_s=np.where(ok, 0.5, np.nan), iterations=np.full(b, 3), steps=np.full(b, 9),
      tree_sizes=np.ones((b, 2), int), paths=paths, path_length=np.where(ok, 1.0, np.nan),
      elapsed_s=1.0, postprocess_s=0.1, capacity=capacity, setup_s=7.5)


def test_path_files_round_trip_bit_for_bit(tmp_path):
  # A piecewise-straight path (100 points on each of 10 pieces between random configurations)
  # plus bit patterns that make the differences wrap around 2^32.
  rng = np.random.default_rng(0)
  knots = rng.uniform(-2, 2, size=(11, 14))
  t = np.linspace(0, 1, 100, endpoint=False)[:, None, None]
  q = (knots[:-1] + t * np.diff(knots, axis=0)).transpose(1, 0, 2).reshape(-1, 14)
  q = q.astype(np.float32)
  q[3] = [np.inf, -np.inf, np.nan, -0.0, 0.0, 1e-45, -1e-45, 3.4e38, -3.4e38, 1, -1, 2, -2, 0.5]
  f = tmp_path / "p.npz"
  _io.atomic_write(f, lambda h: _io.save_waypoints(h, q), mode="wb")
  back = bench.load_path(f)
  assert back.dtype == np.float32 and back.shape == q.shape
  np.testing.assert_array_equal(back.view(np.uint32), q.view(np.uint32))  # NaN payloads too
  # NumPy alone decodes it, as the record format documents.
  plain = np.cumsum(np.load(f)["bits_delta"], axis=0, dtype=np.uint32).view(np.float32)
  np.testing.assert_array_equal(plain.view(np.uint32), q.view(np.uint32))
  # Same path, same bytes (fixed zip timestamps); smaller than the .npy by far.
  g = tmp_path / "again.npz"
  _io.atomic_write(g, lambda h: _io.save_waypoints(h, q.copy()), mode="wb")
  assert f.read_bytes() == g.read_bytes()
  smooth = np.delete(q, 3, axis=0)
  _io.atomic_write(g, lambda h: _io.save_waypoints(h, smooth), mode="wb")
  np.save(tmp_path / "old.npy", smooth)
  assert g.stat().st_size < 0.5 * (tmp_path / "old.npy").stat().st_size
  np.testing.assert_array_equal(bench.load_path(tmp_path / "old.npy"), smooth)  # older records
  # A one-waypoint path, a wrong shape and a foreign .npz.
  _io.atomic_write(g, lambda h: _io.save_waypoints(h, q[:1]), mode="wb")
  np.testing.assert_array_equal(bench.load_path(g).view(np.uint32), q[:1].view(np.uint32))
  with pytest.raises(ValueError, match=r"\(L, n\)"):
    _io.save_waypoints(tmp_path / "x", q[0])
  np.savez(tmp_path / "other.npz", q=q)
  with pytest.raises(ValueError, match="not a path file"):
    bench.load_path(tmp_path / "other.npz")


@pytest.fixture(scope="module")
def fo_scenes():
  """Two stand-in fixed_orientation scenes for the fake-planner tests."""
  return stand_in_scenes("fixed_orientation", num=2)


def test_record_survives_partial_runs(tmp_path, fo_scenes):
  """A fake planner: records are written per batch, finished scenes skipped, failures kept."""
  name, scenes, calls = "fixed_orientation", fo_scenes, []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    calls.append(len(starts))
    return fake_result(starts, goals, np.arange(len(starts)) % 2 == 0, fail=0)

  kw = dict(strategies=("random", "joint"), time_limit=1.0, out=tmp_path, scenes=scenes,
            check=0, progress=False, plan_fn=fake_plan, batch_scenes=1)
  bench.run_task(name, num_scenes=1, **kw)
  stale = tmp_path / "scenes_xml" / f"{name}_1.xml"  # left by other scene files
  stale.parent.mkdir(exist_ok=True)
  stale.write_text("<mujoco/>")
  logs = []
  bench.run_task(name, num_scenes=2, log=logs.append, **kw)
  assert calls == [2, 2]  # scene 0 then only scene 1
  # Without the bar, one line per query; an unsolved one has no time, only the limit.
  assert f"[bench] {name} scene 1 random: SOLVED after 0.50 s, 3 iterations (2 of 2)" in logs
  assert f"[bench] {name} scene 1 joint: TIMEOUT (limit 1 s), 3 iterations (2 of 2)" in logs
  fresh = scenes.export_xml(1, tmp_path / "fresh.xml", shared_base=True)
  assert stale.read_text() == pathlib.Path(fresh).read_text()  # re-exported, not reused
  # A file (or a link to one) that already holds this MJCF is not rewritten.
  stale.unlink()
  stale.symlink_to(pathlib.Path("..") / "fresh.xml")
  scenes.export_xml(1, stale, shared_base=True)
  assert stale.is_symlink() and stale.read_text() == pathlib.Path(fresh).read_text()
  path = bench.record_path(tmp_path, name, "cbirrt", "joint")
  rec = json.loads(path.read_text())
  assert sorted(rec["queries"]) == ["0", "1"]
  assert {q["status"] for q in rec["queries"].values()} <= {"SOLVED", "TIMEOUT"}
  assert rec["settings"]["scenes"] == scenes.fingerprint()
  assert not list(tmp_path.rglob("*.tmp"))

  # Other scene files (another fingerprint) are refused, and so is a record without one.
  other = dataclasses.replace(scenes, fp="another")
  with pytest.raises(bench.BenchError, match="other scene files.*--scenes-path.*results/scenes_v2 for tocabi_dual"):
    bench.run_task(name, num_scenes=2, **{**kw, "scenes": other})
  del rec["settings"]["scenes"]
  path.write_text(json.dumps(rec))
  with pytest.raises(bench.BenchError, match=f'before records named their scene files.*"scenes": "{scenes.fp}"'):
    bench.run_task(name, num_scenes=2, **kw)
  assert calls == [2, 2]


def test_batch_queries_plans_each_query_alone_with_the_same_inputs(tmp_path, fo_scenes):
  """--batch-queries 1: one query per call, scene by scene, the inputs --batch-scenes gives."""
  def run(out, **batching):
    calls = []

    def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
      calls.append((np.asarray(starts), np.asarray(goals), np.asarray(keys)))
      return fake_result(starts, goals, np.ones(len(starts), bool), fail=0)

    bench.run_task("fixed_orientation", strategies=("random", "joint"), num_scenes=2,
                   time_limit=1.0, out=out, scenes=fo_scenes, check=0, progress=False,
                   plan_fn=fake_plan, **batching)
    return calls

  alone = run(tmp_path / "q", batch_queries=1)
  by_scene = run(tmp_path / "s", batch_scenes=1)
  assert [len(c[0]) for c in alone] == [1, 1, 1, 1] and [len(c[0]) for c in by_scene] == [2, 2]
  flat = [tuple(a[b] for a in c) for c in by_scene for b in range(len(c[0]))]
  for (s1, g1, k1), (s2, g2, k2) in zip([tuple(a[0] for a in c) for c in alone], flat,
                                        strict=True):
    np.testing.assert_array_equal(s1, s2)
    np.testing.assert_array_equal(g1, g2)
    np.testing.assert_array_equal(k1, k2)
  for s in ("random", "joint"):
    a, b = (json.loads(bench.record_path(tmp_path / d, "fixed_orientation", "cbirrt", s)
                       .read_text())["queries"] for d in ("q", "s"))
    assert {k: (e["start_index"], e["goal_index"]) for k, e in a.items()} == \
        {k: (e["start_index"], e["goal_index"]) for k, e in b.items()}
    assert [e["batch"]["queries"] for e in a.values()] == [1, 1]
  with pytest.raises(ValueError, match="batch_scenes or batch_queries"):
    bench.run_task("fixed_orientation", out=tmp_path, scenes=fo_scenes, batch_scenes=1,
                   batch_queries=1)


def test_lanes_reach_the_planner_and_the_settings(tmp_path, fo_scenes):
  """--lanes K: the planner gets lanes=K (lanes 1: the plain call, no keyword), the
  record's settings say K, and a record of another K is not resumed into."""
  seen = []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    seen.append(kw.get("lanes"))
    res = fake_result(starts, goals, np.ones(len(starts), bool), fail=0)
    k = kw.get("lanes", 1)
    return dataclasses.replace(res, lanes=k, winner_steps=res.steps - 5 if k > 1 else res.steps)

  kw = dict(strategies=("joint",), num_scenes=1, time_limit=1.0, scenes=fo_scenes, check=0,
            progress=False, plan_fn=fake_plan)
  logs = []
  bench.run_task("fixed_orientation", out=tmp_path / "k4", lanes=4, log=logs.append, **kw)
  bench.run_task("fixed_orientation", out=tmp_path / "k1", **kw)
  assert seen == [4, None]
  assert any("4 lanes per query" in line for line in logs)
  rec = lambda d: json.loads(bench.record_path(tmp_path / d, "fixed_orientation", "cbirrt",
                                               "joint").read_text())
  assert rec("k4")["settings"]["lanes"] == 4 and "lanes" not in rec("k1")["settings"]
  # the winning lane's steps beside the all-lanes sum; none without lanes
  assert [(q["steps"], q["winner_steps"]) for q in rec("k4")["queries"].values()] == [(9, 4)]
  assert "winner_steps" not in rec("k1")["queries"]["0"]
  with pytest.raises(bench.BenchError):
    bench.run_task("fixed_orientation", out=tmp_path / "k4", lanes=2, **kw)
  with pytest.raises(ValueError, match="lanes"):
    bench.run_task("fixed_orientation", out=tmp_path / "k0", lanes=0, **kw)


def test_step_reaches_the_planner_and_the_settings(tmp_path, fo_scenes, monkeypatch):
  """--step D: run_task gets planner_overrides {"step": D} (none without it), the planner's
  config has step D, the record's settings say D, and a record of another step is not
  resumed into."""
  cfgs = []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    cfgs.append(cfg)
    return fake_result(starts, goals, np.ones(len(starts), bool), fail=0)

  kw = dict(strategies=("joint",), num_scenes=1, time_limit=1.0, scenes=fo_scenes, check=0,
            progress=False, plan_fn=fake_plan)
  bench.run_task("fixed_orientation", out=tmp_path / "s", planner_overrides={"step": 0.25}, **kw)
  bench.run_task("fixed_orientation", out=tmp_path / "d", **kw)
  assert [c.step for c in cfgs] == [0.25, ptasks.planner_config().step]
  settings = json.loads(bench.record_path(
      tmp_path / "s", "fixed_orientation", "cbirrt", "joint").read_text())["settings"]
  assert settings["planner_config"]["step"] == 0.25
  with pytest.raises(bench.BenchError, match="step"):
    bench.run_task("fixed_orientation", out=tmp_path / "s", **kw)
  seen = []
  monkeypatch.setattr(bench, "run_task", lambda *a, **k: seen.append(k["planner_overrides"]))
  monkeypatch.setattr(bench, "write_tables", lambda *a, **k: [])
  for argv in (["--step", "0.3"], []):
    bench.main(["--task", "dual", "--no-progress", "--out", str(tmp_path / "cli"), *argv])
  assert seen == [{"step": 0.3}, None]


def test_xla_flags_are_settings_so_records_of_other_flags_are_not_resumed(tmp_path, fo_scenes,
                                                                          monkeypatch):
  """XLA_FLAGS (set: whitespace-normalised in the settings; unset or blank: no key) keep a
  run from resuming into a record whose searches another compilation made."""
  calls = []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    calls.append(len(starts))
    return fake_result(starts, goals, np.ones(len(starts), bool), fail=0)

  kw = dict(strategies=("joint",), num_scenes=1, time_limit=1.0, scenes=fo_scenes, check=0,
            progress=False, plan_fn=fake_plan)
  settings = lambda d: json.loads(bench.record_path(
      tmp_path / d, "fixed_orientation", "cbirrt", "joint").read_text())["settings"]
  monkeypatch.setenv("XLA_FLAGS", "  --xla_a=1   --xla_b=2 ")
  bench.run_task("fixed_orientation", out=tmp_path / "f", **kw)
  assert settings("f")["xla_flags"] == "--xla_a=1 --xla_b=2"
  monkeypatch.setenv("XLA_FLAGS", "--xla_a=1 --xla_b=2")  # the same flags: resumed, nothing left
  bench.run_task("fixed_orientation", out=tmp_path / "f", **kw)
  assert calls == [1]
  monkeypatch.setenv("XLA_FLAGS", "--xla_a=1")
  with pytest.raises(bench.BenchError, match="xla_flags"):
    bench.run_task("fixed_orientation", out=tmp_path / "f", **kw)
  for blank in (None, " "):
    if blank is None:
      monkeypatch.delenv("XLA_FLAGS")
    else:
      monkeypatch.setenv("XLA_FLAGS", blank)
    with pytest.raises(bench.BenchError, match="xla_flags"):
      bench.run_task("fixed_orientation", out=tmp_path / "f", **kw)
  bench.run_task("fixed_orientation", out=tmp_path / "none", **kw)
  assert "xla_flags" not in settings("none") and calls == [1, 1]


def test_iteration_budget_reaches_the_planner_the_settings_and_the_tables(tmp_path, fo_scenes):
  """--max-iterations N: the planner gets max_iters=N (none without it), the settings and
  the table's settings line say N, a query that spent it is stored BUDGET (a failure,
  logged as such), and a record of another budget, or of none, is not resumed into."""
  seen = []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    seen.append(kw.get("max_iters"))
    return fake_result(starts, goals, np.arange(len(starts)) == 0, fail=cbirrt.Status.BUDGET)

  kw = dict(strategies=("joint",), num_scenes=2, time_limit=1000.0, scenes=fo_scenes, check=0,
            progress=False, plan_fn=fake_plan)
  logs = []
  bench.run_task("fixed_orientation", out=tmp_path / "b", max_iterations=2500,
                 log=logs.append, **kw)
  bench.run_task("fixed_orientation", out=tmp_path / "n", **kw)
  assert seen == [2500, None]
  rec = lambda d: json.loads(bench.record_path(tmp_path / d, "fixed_orientation", "cbirrt",
                                               "joint").read_text())
  assert rec("b")["settings"]["max_iterations"] == 2500
  assert "max_iterations" not in rec("n")["settings"]
  assert [(q["success"], q["status"]) for q in rec("b")["queries"].values()] == [
      (True, "SOLVED"), (False, "BUDGET")]
  assert any("2,500 iterations per search" in line for line in logs)
  assert any("scene 1 joint: BUDGET (budget 2,500 iterations)" in line for line in logs)
  table = (tmp_path / "b" / "table1.md")
  bench.write_tables(tmp_path / "b")
  assert "budget 2,500 iterations per search" in table.read_text()
  assert "iterations per search" not in (bench.write_tables(tmp_path / "n") and
                                         (tmp_path / "n" / "table1.md").read_text())
  for other in (tmp_path / "b", tmp_path / "n"):  # another budget / a budget where none was
    with pytest.raises(bench.BenchError, match="max_iterations"):
      bench.run_task("fixed_orientation", out=other, max_iterations=1000, **kw)
  for bad in (0, -5, 2.5, True, 2 ** 31):
    with pytest.raises(ValueError, match="max_iterations"):
      bench.run_task("fixed_orientation", out=tmp_path / "x", max_iterations=bad, **kw)


def test_compaction_reaches_the_planner_and_the_record(tmp_path, fo_scenes):
  """compact_every reaches the planner only when given (None: cbirrt's default), stays out
  of the settings (a timing option: records resume across it), and the widths the search
  ran at and the compaction time land in each query's batch info and the log."""
  seen = []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    seen.append(kw.get("compact_every"))
    res = fake_result(starts, goals, np.ones(len(starts), bool), fail=0)
    return dataclasses.replace(res, widths=(len(starts), 1), compact_s=2.5)

  kw = dict(strategies=("joint",), time_limit=1.0, scenes=fo_scenes, check=0,
            progress=False, plan_fn=fake_plan)
  logs = []
  bench.run_task("fixed_orientation", out=tmp_path, num_scenes=1, compact_every=0,
                 log=logs.append, **kw)
  bench.run_task("fixed_orientation", out=tmp_path, num_scenes=2, log=logs.append, **kw)
  assert seen == [0, None]
  rec = json.loads(bench.record_path(tmp_path, "fixed_orientation", "cbirrt", "joint").read_text())
  assert "compact_every" not in json.dumps(rec["settings"])
  assert [q["batch"]["widths"] for q in rec["queries"].values()] == [[1, 1], [1, 1]]
  assert [q["batch"]["compact_s"] for q in rec["queries"].values()] == [2.5, 2.5]
  assert any("narrowed to 1 -> 1 rows" in line and "2.5 s compacting" in line for line in logs)


def test_progress_bar_redraws_at_most_every_mininterval(tmp_path, fo_scenes, monkeypatch, capsys):
  """The planner reports after every chunk (a batch of 300 on a GPU: thousands of reports);
  the bar redraws only when TQDM_MININTERVAL has passed, not at every report (session 39's
  device logs held 200 KB of redrawn bars)."""
  monkeypatch.setenv("TQDM_MININTERVAL", "60")

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    b = len(starts)
    for k in range(500):
      kw["progress"](cbirrt.Progress(elapsed_s=0.001 * k, status=np.zeros(b, int), iterations=np.full(b, k)))
    return fake_result(starts, goals, np.ones(b, bool), fail=0)

  bench.run_task("fixed_orientation", strategies=("joint",), num_scenes=2, time_limit=1.0, out=tmp_path,
                 scenes=fo_scenes, check=0, progress=True, plan_fn=fake_plan, log=lambda *a: None)
  err = capsys.readouterr().err
  assert "2/2" in err and err.count("\r") < 10, err.count("\r")


def test_resuming_other_strategies_needs_no_model(tmp_path, fo_scenes, bundle_dir):
  """Feature-Space done, Random left: the model is neither loaded nor needed."""
  name, calls = "fixed_orientation", []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    calls.append(len(starts))
    return fake_result(starts, goals, np.ones(len(starts), bool), fail=0)

  kw = dict(time_limit=1.0, out=tmp_path, scenes=fo_scenes, check=0, progress=False,
            plan_fn=fake_plan, num_scenes=2)
  bench.run_task(name, strategies=("feature",), checkpoint=str(bundle_dir), **kw)
  bench.run_task(name, strategies=("random", "feature"), checkpoint=str(tmp_path / "none"), **kw)
  assert calls == [2, 2]
  rec = json.loads(bench.record_path(tmp_path, name, "cbirrt", "random").read_text())
  assert sorted(rec["queries"]) == ["0", "1"]


def test_feature_records_resume_only_with_their_model(tmp_path, fo_scenes, bundle_dir):
  """The record keeps the model's payload hash; another model is refused, an old record
  (no hash yet) resumes with a note naming bench/check_pairs.py and gets the hash."""
  from jaxconn import query
  name, calls, notes = "fixed_orientation", [], []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    calls.append(len(starts))
    return fake_result(starts, goals, np.ones(len(starts), bool), fail=0)

  kw = dict(time_limit=1.0, out=tmp_path, scenes=fo_scenes, check=0, progress=False,
            plan_fn=fake_plan, strategies=("feature",), checkpoint=str(bundle_dir),
            log=notes.append)
  bench.run_task(name, num_scenes=1, **kw)
  path = bench.record_path(tmp_path, name, "cbirrt", "feature")
  rec = json.loads(path.read_text())
  sha = query.FeatureModel.load(bundle_dir).header["payload_sha256"]
  assert rec["model_sha256"] == sha
  rec["model_sha256"] = "0" * 64
  path.write_text(json.dumps(rec))
  with pytest.raises(bench.BenchError, match=f"1 queries ran with feature model 00000000.*"
                                             f"model {sha[:8]}.*--checkpoint"):
    bench.run_task(name, num_scenes=2, **kw)
  del rec["model_sha256"]
  path.write_text(json.dumps(rec))
  bench.run_task(name, num_scenes=2, **kw)
  assert any("predates model fingerprints" in n and "check_pairs.py" in n for n in notes)
  rec = json.loads(path.read_text())
  assert rec["model_sha256"] == sha and sorted(rec["queries"]) == ["0", "1"]
  assert calls == [1, 1]


def test_raising_the_tree_ceiling_replans_only_full_queries(tmp_path, fo_scenes):
  """Resume with a higher capacity ceiling: FULL queries are planned again, nothing else."""
  name, scenes, calls = "fixed_orientation", fo_scenes, []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    # Problem 1 of the first batch fills trees below 1,000 nodes; all else solves.
    calls.append((len(starts), cfg.capacity_ceiling))
    full = (np.arange(len(starts)) == 1) & (cfg.capacity_ceiling < 1000)
    return fake_result(starts, goals, ~full, fail=cbirrt.Status.FULL, capacity=cfg.capacity)

  kw = dict(strategies=("joint",), time_limit=1.0, out=tmp_path, scenes=scenes, check=0,
            progress=False, plan_fn=fake_plan, capacity=512)
  bench.run_task(name, num_scenes=2, max_capacity=0, **kw)
  path = bench.record_path(tmp_path, name, "cbirrt", "joint")
  rec = json.loads(path.read_text())
  assert [rec["queries"][k]["status"] for k in "01"] == ["SOLVED", "FULL"]
  # Records from before max_capacity existed resume as "no growth".
  del rec["settings"]["planner_config"]["max_capacity"]
  path.write_text(json.dumps(rec))
  bench.run_task(name, num_scenes=2, max_capacity=0, **kw)
  assert calls == [(2, 512)]
  # A lower ceiling, or any other setting changed with it, is refused.
  for bad in (dict(capacity=256), dict(time_limit=2.0, max_capacity=4096)):
    with pytest.raises(bench.BenchError, match="other settings"):
      bench.run_task(name, num_scenes=2, **{**kw, "max_capacity": 0, **bad})
  logs = []
  bench.run_task(name, num_scenes=2, max_capacity=4096, log=logs.append, **kw)
  assert calls == [(2, 512), (1, 4096)]  # only scene 1 again
  assert any("512 -> 4096" in m and "scenes 1" in m for m in logs)
  # Without the bar, each planned query gets a line; the first batch says it compiles.
  done = [m for m in logs if m.startswith(f"[bench] {name} scene 1 joint: SOLVED after ")]
  assert len(done) == 1 and done[0].endswith("iterations (1 of 1)")
  assert any("(scene 1) in one batch" in m and "compiling first" in m for m in logs)
  new = json.loads(path.read_text())
  assert new["queries"]["0"] == rec["queries"]["0"]
  assert new["queries"]["1"]["status"] == "SOLVED"
  assert new["queries"]["1"]["batch"]["capacity"] == 512  # the fake's cfg.capacity
  assert new["queries"]["1"]["batch"]["setup_s"] == 7.5  # the fake's time before its clock
  assert any("batch of 1: set-up 7.5 s (compilation), search 1.0 s" in m for m in logs)
  assert any(m.startswith(f"[bench] {name}: 1 query prepared in ") for m in logs)
  assert new["settings"]["planner_config"]["max_capacity"] == 4096
  assert [u["replanned_full"] for u in new["upgrades"]] == [[1]]
  assert new["upgrades"][0]["from"] == {"capacity": 512, "max_capacity": 0}
  bench.run_task(name, num_scenes=2, max_capacity=4096, **kw)  # all done now
  assert len(calls) == 2
  # A raised ceiling with nothing to re-plan is still written down.
  bench.run_task(name, num_scenes=2, max_capacity=8192, **kw)
  assert len(calls) == 2
  new = json.loads(path.read_text())
  assert new["settings"]["planner_config"]["max_capacity"] == 8192
  assert [u["replanned_full"] for u in new["upgrades"]] == [[1], []]


def test_git_commit_marks_uncommitted_code(tmp_path):
  """Records name the commit; a run from a tree with uncommitted code says so."""
  git = lambda *a: subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *a],
                                  cwd=tmp_path, check=True, capture_output=True, text=True)
  assert bench.git_commit(tmp_path) is None  # not a checkout
  git("init", "-q")
  (tmp_path / "jaxconn").mkdir()
  (tmp_path / "jaxconn" / "m.py").write_text("x = 1\n")
  (tmp_path / "notes.md").write_text("a\n")
  git("add", ".")
  git("commit", "-q", "-m", "c")
  head = git("rev-parse", "--short", "HEAD").stdout.strip()
  assert bench.git_commit(tmp_path) == head
  (tmp_path / "notes.md").write_text("b\n")  # not code: still clean
  (tmp_path / "jaxconn" / "new.py").write_text("")  # untracked: still clean
  assert bench.git_commit(tmp_path) == head
  (tmp_path / "jaxconn" / "m.py").write_text("x = 2\n")
  assert bench.git_commit(tmp_path) == head + "+dirty"


def test_records_name_the_host_cpu_model(tmp_path):
  """A CPU timing names its CPU: the first processor of /proc/cpuinfo, written in the table."""
  two = ("processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 23\nmodel\t\t: 1\n"
         "model name\t: AMD EPYC\nflags\t\t: fpu avx2\n\n"
         "processor\t: 1\ncpu family\t: 25\nmodel\t\t: 17\nmodel name\t: Other CPU\n")
  assert bench.cpu_model(two) == "AMD EPYC (family 23, model 1)"
  # no family / model fields (e.g. some ARM kernels): the name alone
  assert bench.cpu_model("processor\t: 0\nmodel name\t: ARMv8 Processor rev 1\n") == \
      "ARMv8 Processor rev 1"
  env = bench.environment()
  assert env["host_cpu_model"] == bench.cpu_model() and env["host_cores"] >= 1
  if pathlib.Path("/proc/cpuinfo").exists():
    first = pathlib.Path("/proc/cpuinfo").read_text().split("\n\n")[0]
    names = [ln.split(":", 1)[1].strip() for ln in first.splitlines() if ln.startswith("model name")]
    assert not names or env["host_cpu_model"].startswith(names[0])
  rec = _fake_record("triple", "joint", {0}, range(2))
  rec["environment"] = dict(rec["environment"], device="cpu: cpu x1",
                            host_cpu_model="AMD EPYC (family 23, model 1)", host_cores=1)
  bench._write_json(bench.record_path(tmp_path, "triple", "cbirrt", "joint"), rec)
  bench.write_tables(tmp_path)
  text = (tmp_path / "table1.md").read_text()
  assert "device cpu: cpu x1 on AMD EPYC (family 23, model 1), 1 core(s) usable," in text
  assert "XLA_FLAGS" not in text
  rec["environment"]["xla_flags"] = "--xla_cpu_max_isa=AVX2"  # flags that change the code
  bench._write_json(bench.record_path(tmp_path, "triple", "cbirrt", "joint"), rec)
  bench.write_tables(tmp_path)
  assert ", XLA_FLAGS `--xla_cpu_max_isa=AVX2`, commit" in (tmp_path / "table1.md").read_text()


def test_bench_scripts_records_name_commit_and_host_like_the_benchmarks():
  """bench/train.py's environment(), which bench/{ik,kinematics,labels,query,scaling,train}.py
  write into their results, holds jaxconn.bench.environment()'s fields (the commit, mujoco,
  the host CPU model and usable cores) beside the ones their Markdown reads."""
  import importlib.util

  import mujoco
  spec = importlib.util.spec_from_file_location(
      "train_bench", pathlib.Path(__file__).resolve().parents[1] / "bench" / "train.py")
  script = importlib.util.module_from_spec(spec)
  spec.loader.exec_module(script)
  env, base = script.environment(), bench.environment()
  for k in ("jax", "mujoco", "numpy", "host_cpu_model", "host_cores", "git_commit"):
    assert env[k] == base[k], k
  assert env["mujoco"] == mujoco.__version__
  assert env["cpu"] == bench.cpu_model() and env["device"] == str(jax.devices()[0])
  assert env["platform"] == jax.devices()[0].platform and env["cpu_count"] >= env["host_cores"]


def test_mcnemar_exact_by_hand_and_against_scipy():
  from scipy import stats
  assert bench.mcnemar_exact(0, 0) == 1.0
  assert bench.mcnemar_exact(1, 2) == 1.0           # 2 * (1 + 3) / 8, capped
  assert bench.mcnemar_exact(0, 6) == 2 / 64
  assert bench.mcnemar_exact(9, 1) == 2 * 11 / 1024
  for a, b in [(3, 11), (7, 2), (20, 35), (0, 1)]:
    assert bench.mcnemar_exact(a, b) == pytest.approx(
        stats.binomtest(min(a, b), a + b, 0.5).pvalue, rel=1e-12)


def _fake_record(task, strategy, solved, scenes):
  queries = {str(i): {"scene": i, "success": i in solved, "status": "SOLVED" if i in solved
                      else "TIMEOUT", "time_s": 1.0 if i in solved else None,
                      "path_length": 2.0 if i in solved else None, "check": None}
             for i in scenes}
  return {"format": bench.FORMAT, "version": bench.VERSION, "task": task, "planner": "cbirrt",
          "strategy": strategy, "queries": queries, "environment": {"command": "fake"},
          "settings": {"time_limit": 100.0, "tol": 1e-3, "margin": 5e-3,
                       "planner_config": {"step": 0.1}}}


def test_tables_pair_the_ordering_by_scene(tmp_path):
  solved = {"feature": {0, 1, 2, 4}, "joint": {0, 1, 3, 5, 6}, "random": {0}}
  for s, ok in solved.items():
    bench._write_json(bench.record_path(tmp_path, "triple", "cbirrt", s),
                      _fake_record("triple", s, ok, range(8 if s != "random" else 4)))
  c = bench.paired_counts(*(json.loads(bench.record_path(tmp_path, "triple", "cbirrt", s)
                                       .read_text())["queries"] for s in ("feature", "joint")))
  assert c == {"scenes": 8, "both": 2, "only_a": 2, "only_b": 3, "neither": 1, "p": 1.0}
  bench.write_tables(tmp_path)
  text = (tmp_path / "table1.md").read_text()
  assert ("| Triple Manipulation | Feature-Space vs Joint-Space | 8 | 2 | 3 | 2 | 1 | 1 | "
          "Feature-Space < Joint-Space by 1; within chance (p >= 0.05) |") in text
  # Random ran scenes 0-3 only: paired over those (J solved 0, 1, 3; R solved 0)
  assert "| Triple Manipulation | Joint-Space vs Random | 4 | 2 | 0 | 1 | 1 | 0.5 | holds |" in text
