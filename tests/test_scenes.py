"""Scenes: determinism, candidates checked with MuJoCo C in their scene, file round trip, errors."""

import dataclasses

import mujoco
import numpy as np
import pytest

from jaxconn import scenes, tasks
from jaxconn.planning import check as check_lib
from jaxconn.planning import tasks as ptasks

TASK = "dual_fixed"
KW = dict(num=2, seed=3, attempts=24, progress=False, batch_scenes=2, max_iters=100)


@pytest.fixture(scope="module")
def generated():
  return scenes.generate_scenes(TASK, **KW)


def test_same_seed_same_scenes(generated):
  again = scenes.generate_scenes(TASK, **KW)
  for name, a in generated.arrays().items():
    np.testing.assert_array_equal(getattr(again, name), a, err_msg=name)
  assert len(generated) == 2 and np.all(generated.num_candidates() >= scenes.MIN_CANDIDATES)
  # The fingerprint benchmark records carry: equal for equal scenes, changed by one value.
  assert again.fingerprint() == generated.fingerprint()
  q = generated.start_q.copy()
  q[0, 0, 0] = np.nextafter(q[0, 0, 0], np.float32(10))
  assert dataclasses.replace(generated, start_q=q).fingerprint() != generated.fingerprint()


def test_min_candidates_resamples_only_the_scenes_below_it(generated, monkeypatch):
  """A spec's min_candidates above a scene's smaller candidate set sends that scene back for
  another draw; a scene that already meets it keeps its first draw, bit for bit."""
  counts = generated.num_candidates().min(axis=1)  # (S,) the smaller side per scene
  need = int(counts.min()) + 1
  monkeypatch.setitem(scenes.SCENE_SPECS, TASK, dataclasses.replace(scenes.SCENE_SPECS[TASK], min_candidates=need))
  stats = {}
  again = scenes.generate_scenes(TASK, stats=stats, **KW)
  assert np.all(again.num_candidates() >= need) and stats["required_candidates"] == need
  low = counts < need
  assert stats["ik_rejects"] >= int(low.sum()) and np.all(again.tries[low] > generated.tries[low])
  for i in np.flatnonzero(~low):
    np.testing.assert_array_equal(again.start_candidates(i), generated.start_candidates(i))
    np.testing.assert_array_equal(again.goal_candidates(i), generated.goal_candidates(i))
    assert again.tries[i] == generated.tries[i]
  with pytest.raises(ValueError, match=f"attempts >= {need}"):
    scenes.generate_scenes(TASK, **dict(KW, attempts=need - 1))
  # The same rule given as an argument (the CLI's --min-candidates) overrides the spec's.
  monkeypatch.setitem(scenes.SCENE_SPECS, TASK, dataclasses.replace(scenes.SCENE_SPECS[TASK], min_candidates=2))
  by_arg = scenes.generate_scenes(TASK, min_candidates=need, **KW)
  for name, a in again.arrays().items():
    np.testing.assert_array_equal(getattr(by_arg, name), a, err_msg=name)
  with pytest.raises(ValueError, match="min_candidates must be >= 2"):
    scenes.generate_scenes(TASK, min_candidates=1, **KW)
  with pytest.raises(SystemExit):  # the CLI names the problem (argparse error), before any IK
    scenes.main(["--task", TASK, "--attempts", "24", "--min-candidates", "30", "--out", "unused"])


def _tool_frames(model, data, task):
  return ([data.site_xpos[s].copy() for s in task.tool_sites],
          [data.site_xmat[s].reshape(3, 3).copy() for s in task.tool_sites])


def _rot_angle(r):
  """Rotation angle of a near-identity rotation from its skew part (robust to round-off)."""
  w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / 2
  return np.arcsin(min(np.linalg.norm(w), 1.0))


def test_candidates_valid_in_their_scene_with_mujoco(generated):
  task = tasks.get_task(TASK)
  (c_pos, c_mat), = task.rel
  s = generated
  for i in range(len(s)):
    model = task.mj_model(obstacles=s.obstacles_for(i), layers=("mount", "scene"))
    # MuJoCo reports a contact for any checked pair closer than the margin: none within 5 mm.
    model.geom_margin[:] = scenes.MARGIN
    data = mujoco.MjData(model)
    for cands, pos, mat in ((s.start_candidates(i), s.start_pos[i], s.start_mat[i]),
                            (s.goal_candidates(i), s.goal_pos[i], s.goal_mat[i])):
      assert len(cands) >= scenes.MIN_CANDIDATES
      for q in cands.astype(np.float64):
        assert np.all(q >= task.lower) and np.all(q <= task.upper)
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_collision(model, data)
        assert data.ncon == 0
        # The held object is at the scene's pose (float64, MuJoCo's own kinematics).
        np.testing.assert_allclose(data.site_xpos[task.object_site], pos, atol=2e-4)
        r_obj = data.site_xmat[task.object_site].reshape(3, 3)
        assert _rot_angle(r_obj.T @ mat) < 2e-4
        # Closed chain: tool 2 in tool 1 is the grasp transform; the tray's z stays vertical.
        (p0, p1), (r0, r1) = _tool_frames(model, data, task)
        e_t = r0.T @ (p1 - p0) - c_pos
        e_r = _rot_angle(c_mat.T @ (r0.T @ r1))
        tray_z = r0 @ task.obj_in_ref[1][:, 2]
        assert np.sqrt(e_t @ e_t + e_r ** 2 + tray_z[0] ** 2 + tray_z[1] ** 2) < 1e-4


def _place_index(spec, pos):
  lo, hi = np.array([p.lo for p in spec.places]), np.array([p.hi for p in spec.places])
  inside = np.all((pos[:, None] >= lo - 1e-6) & (pos[:, None] <= hi + 1e-6), axis=-1)
  assert np.all(inside.sum(1) == 1)
  return inside.argmax(1)


def test_start_and_goal_in_their_places(generated):
  spec = scenes.SCENE_SPECS[TASK]
  for pos in (generated.start_pos, generated.goal_pos):
    _place_index(spec, pos)
  # Start and goal are on different tables; level trays (*_fixed).
  assert np.all(np.sign(generated.start_pos[:, 1]) != np.sign(generated.goal_pos[:, 1]))
  np.testing.assert_allclose(generated.start_mat[:, :, 2], [[0, 0, 1]] * 2, atol=1e-6)


def test_save_load_round_trip_and_export(generated, tmp_path):
  path = generated.save(tmp_path / f"{TASK}.npz")
  loaded = scenes.load_scenes(TASK, tmp_path)
  assert loaded.path == str(path) and (loaded.seed, loaded.attempts) == (3, 24)
  for name, a in generated.arrays().items():
    np.testing.assert_array_equal(getattr(loaded, name), a, err_msg=name)
  assert loaded.start_q.dtype == np.float32 and loaded.obstacles.dtype == np.float64
  assert loaded.task_fingerprint == generated.task_fingerprint == tasks.get_task(TASK).fingerprint
  xml = loaded.export_xml(1, tmp_path / "scene1.xml")
  model = mujoco.MjModel.from_xml_path(xml)
  np.testing.assert_allclose(model.geom_pos[model.geom("obstacle2").id], loaded.obstacles[1, 2, 0], atol=1e-5)  # MJCF: 6 digits
  boxes, active = loaded.boxes_for(1)
  np.testing.assert_allclose(boxes[-3:], loaded.obstacles[1])
  assert active[-3:].all()


def test_missing_corrupt_and_wrong_files(generated, tmp_path):
  with pytest.raises(FileNotFoundError, match=r"python -m jaxconn.scenes --task dual_fixed"):
    scenes.load_scenes(TASK, tmp_path)
  bad = tmp_path / f"{TASK}.npz"
  bad.write_bytes(b"not a zip file")
  with pytest.raises(ValueError, match=rf"{bad}.*corrupt.*python -m jaxconn.scenes --task {TASK}"):
    scenes.load_scenes(TASK, bad)
  generated.save(bad)
  with pytest.raises(ValueError, match="holds task 'dual_fixed', not 'dual'"):
    scenes.load_scenes("dual", bad)
  d = dict(np.load(bad))
  d["goal_q"] = d["goal_q"][..., :7]
  np.savez(bad, **d)
  with pytest.raises(ValueError, match=r"goal_q has shape .*expected .*regenerate"):
    scenes.load_scenes(TASK, bad)
  # made for another definition of the task (its fingerprint): refused; no stamp: not checked
  dataclasses.replace(generated, task_fingerprint="0123456789abcdef").save(bad)
  with pytest.raises(ValueError, match=r"earlier definition of task 'dual_fixed' \(task fingerprint "
                     r"0123456789abcdef, now [0-9a-f]{16}\).*regenerate it with"):
    scenes.load_scenes(TASK, bad)
  dataclasses.replace(generated, task_fingerprint="").save(bad)
  assert scenes.load_scenes(TASK, bad).task_fingerprint == ""


@pytest.mark.parametrize("name", sorted(scenes.SCENE_SPECS))
def test_packaged_scenes(name):
  s = scenes.load_scenes(name)
  spec = scenes.SCENE_SPECS[name]
  assert len(s) == 100 and s.seed == 0 and s.attempts >= spec.min_candidates >= scenes.MIN_CANDIDATES
  assert s.max_iters == spec.max_iters
  assert np.all(s.num_candidates() >= spec.min_candidates)
  assert np.all(_place_index(spec, s.start_pos) != _place_index(spec, s.goal_pos))
  assert s.margin == ptasks.DEFAULT_MARGIN == scenes.MARGIN


@pytest.mark.parametrize("name", ["fixed_orientation", "tocabi_dual"])
def test_packaged_candidates_pass_the_planners_check(name):
  """Every stored candidate of every packaged scene is one jaxconn.bench can plan from
  (candidate_ok: limits, side check, 5 mm margin, residual), so no scene is lost to
  "no candidates"."""
  s = scenes.load_scenes(name)
  task = s.task
  ok_fn = ptasks.candidate_ok(task, ptasks.task_fns(task))
  params = ptasks.stack_params([ptasks.scene_params(task, s.obstacles_for(i)) for i in range(len(s))])
  for q, mask in ((s.start_q, s.start_mask), (s.goal_q, s.goal_mask)):
    ok = np.asarray(ok_fn(np.asarray(q, np.float32), params))
    bad = np.argwhere(np.asarray(mask) & ~ok)
    assert len(bad) == 0, f"{len(bad)} stored candidates fail candidate_ok, e.g. (scene, k) {bad[:5].tolist()}"


@pytest.mark.parametrize("name", sorted(scenes.SCENE_SPECS))
def test_packaged_candidates_valid_with_mujoco(name):
  """The IK solutions stored in the packaged scenes (the first two scenes of every task), checked
  with MuJoCo C alone in float64: the held object at the scene's pose, the task's constraint
  (PathChecker residual and side check), joint limits, no contact within the 5 mm margin."""
  s = scenes.load_scenes(name)
  task = s.task
  for i in range(2):
    model = task.mj_model(obstacles=s.obstacles_for(i), layers=("mount", "scene"))
    model.geom_margin[:] = scenes.MARGIN
    checker = check_lib.PathChecker(task, model)
    data = checker.data
    for cands, pos, mat in ((s.start_candidates(i), s.start_pos[i], s.start_mat[i]),
                            (s.goal_candidates(i), s.goal_pos[i], s.goal_mat[i])):
      assert len(cands) >= scenes.MIN_CANDIDATES
      for q in cands.astype(np.float64):
        assert np.all(q >= task.lower) and np.all(q <= task.upper)
        res, side = checker.residual(q)
        assert np.linalg.norm(res) < 2e-4 and side, (i, np.linalg.norm(res), side)
        np.testing.assert_allclose(data.site_xpos[task.object_site], pos, atol=2e-4)
        r_obj = data.site_xmat[task.object_site].reshape(3, 3)
        assert _rot_angle(r_obj.T @ mat) < 2e-4
        mujoco.mj_collision(model, data)
        assert data.ncon == 0, (i, [[model.geom(g).name for g in pair]
                                    for pair in data.contact.geom[:3]])
