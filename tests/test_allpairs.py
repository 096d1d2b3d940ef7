"""All-pairs study: AUC and calibration against hand counts, and an end-to-end run with a fake planner.

The end-to-end test uses the packaged fixed_orientation scenes (the real candidate filter) and
a fake ``plan_fn`` whose verdict is a known function of the pair (connected iff the joint
distance is below a threshold), so the metrics it must produce are known exactly.
"""

import dataclasses
import itertools
import json

import numpy as np
import pytest

from jaxconn import allpairs, query, scenes as scenes_lib, tasks
from jaxconn.planning import cbirrt
from jaxconn.planning import tasks as ptasks

TASK = "fixed_orientation"


def brute_auc(scores, labels):
  pos = [s for s, y in zip(scores, labels) if y]
  neg = [s for s, y in zip(scores, labels) if not y]
  wins = sum(1.0 if p > n else 0.5 if p == n else 0.0 for p, n in itertools.product(pos, neg))
  return wins / (len(pos) * len(neg))


# --------------------------------------------------------------- metrics ---


@pytest.mark.parametrize("scores,labels", [
    ([0.1, 0.4, 0.35, 0.8], [0, 0, 1, 1]),               # the textbook 0.75
    ([1, 1, 1, 1], [0, 1, 0, 1]),                       # all tied: 0.5
    ([3, 1, 2, 2, 2, 0, 5], [1, 0, 1, 0, 1, 0, 0]),     # ties across classes
    ([-2, -1, 0, 1], [1, 1, 0, 0]),                     # perfectly reversed: 0
])
def test_auc_matches_brute_force_pair_count(scores, labels):
  assert allpairs.auc(scores, labels) == pytest.approx(brute_auc(scores, labels), abs=1e-12)


def test_auc_random_with_ties_and_roc_area():
  rng = np.random.default_rng(0)
  for _ in range(20):
    n = int(rng.integers(2, 40))
    s = rng.integers(0, 5, n).astype(float)  # many ties
    y = rng.random(n) < 0.4
    if y.all() or not y.any():
      continue
    a = allpairs.auc(s, y)
    assert a == pytest.approx(brute_auc(s, y), abs=1e-12)
    fpr, tpr = allpairs.roc_curve(s, y)
    assert fpr[0] == tpr[0] == 0 and fpr[-1] == tpr[-1] == 1
    area = np.sum(np.diff(fpr) * (tpr[1:] + tpr[:-1]) / 2)  # trapezoids: ties -> 1/2
    assert area == pytest.approx(a, abs=1e-12)


def test_auc_single_class_and_bad_input():
  assert allpairs.auc([0.1, 0.2], [1, 1]) is None
  assert allpairs.auc([0.1, 0.2], [False, False]) is None
  assert allpairs.auc([], []) is None
  with pytest.raises(ValueError, match="both classes"):
    allpairs.roc_curve([0.1, 0.2], [1, 1])
  with pytest.raises(ValueError, match="finite"):
    allpairs.auc([np.nan, 0.2], [0, 1])
  with pytest.raises(ValueError, match="differ"):
    allpairs.auc([0.1, 0.2, 0.3], [0, 1])
  with pytest.raises(ValueError, match="0/1"):
    allpairs.auc([0.1, 0.2], [0, 2])


def test_calibration_bins_on_hand_cases():
  p = [0.05, 0.15, 0.12, 0.95, 1.0, 0.5, 0.55, 0.1]
  y = [0, 0, 1, 1, 1, 0, 1, 1]
  bins = allpairs.calibration(p, y, bins=10, mode="width")
  assert [b["count"] for b in bins] == [1, 3, 0, 0, 0, 2, 0, 0, 0, 2]
  assert bins[1]["lo"] == pytest.approx(0.1) and bins[1]["hi"] == pytest.approx(0.2)
  assert bins[1]["mean_p"] == pytest.approx((0.15 + 0.12 + 0.1) / 3)  # 0.1 opens bin 1
  assert bins[1]["rate"] == pytest.approx(2 / 3)
  assert bins[2]["mean_p"] is None and bins[2]["rate"] is None
  assert bins[9]["mean_p"] == pytest.approx(0.975) and bins[9]["rate"] == 1.0  # 1.0 closes it
  ece = allpairs.expected_calibration_error(bins)
  want = (abs(0.05 - 0) + 3 * abs((0.37 / 3) - 2 / 3) + 2 * abs(0.525 - 0.5)
          + 2 * abs(0.975 - 1)) / 8
  assert ece == pytest.approx(want)
  # Equal count: sorted p split into runs of 3, 3, 2.
  bins = allpairs.calibration(p, y, bins=3, mode="count")
  assert [b["count"] for b in bins] == [3, 3, 2]
  assert [(b["lo"], b["hi"]) for b in bins] == [(0.05, 0.12), (0.15, 0.55), (0.95, 1.0)]
  assert [b["rate"] for b in bins] == pytest.approx([2 / 3, 1 / 3, 1.0])
  assert [b["count"] for b in allpairs.calibration(p[:2], y[:2], bins=10)] == [1, 1]
  assert allpairs.expected_calibration_error([]) is None
  with pytest.raises(ValueError, match=r"\[0, 1\]"):
    allpairs.calibration([1.5], [1])
  with pytest.raises(ValueError, match="bin mode"):
    allpairs.calibration(p, y, mode="quantile")


# ------------------------------------------------------------ end to end ---


class FakePlanner:
  """Connected iff ||start - goal|| < threshold; records what each call received."""

  def __init__(self, threshold):
    self.threshold, self.calls = threshold, []

  def __call__(self, fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    budget = np.asarray(kw["max_iters"])
    self.calls.append(dict(starts=np.asarray(starts), goals=np.asarray(goals),
                           boxes=np.asarray(params.boxes), keys=np.asarray(keys), budget=budget,
                           time_limit=kw["time_limit"], cfg=cfg))
    b = len(starts)
    ok = (np.linalg.norm(np.asarray(starts) - np.asarray(goals), axis=-1) < self.threshold)
    ok &= budget > 0
    status = np.where(ok, cbirrt.Status.SOLVED, np.where(budget > 0, cbirrt.Status.TIMEOUT,
                                                         cbirrt.Status.BUDGET))
    return cbirrt.PlanResult(
        success=ok, status=status, time_s=np.where(ok, 0.5, np.nan), iterations=np.ones(b, int),
        steps=np.ones(b, int), tree_sizes=np.ones((b, 2), int),
        paths=[np.zeros((0, starts.shape[1]), np.float32)] * b,
        path_length=np.full(b, np.nan), elapsed_s=1.0, postprocess_s=0.0)


def test_end_to_end_with_fake_planner_and_resume(tmp_path, bundle_dir):
  scenes = scenes_lib.load_scenes(TASK)
  task = tasks.get_task(TASK)
  # Threshold: the median joint distance over the candidate pairs of the first 3 scenes.
  d = np.linalg.norm(scenes.start_q[:3, :, None] - scenes.goal_q[:3, None], axis=-1)
  m = scenes.start_mask[:3, :, None] & scenes.goal_mask[:3, None]
  fake = FakePlanner(float(np.median(d[m])))
  kw = dict(num_scenes=3, time_limit=2.0, max_candidates=3, checkpoint=str(bundle_dir),
            out=tmp_path, batch_scenes=2, progress=False, scenes=scenes, log=lambda *a: None)
  rec = allpairs.run(TASK, plan_fn=fake, **kw)

  # Two groups (scenes 0-1, then 2), padded to one batch size with budget-0 problems.
  assert len(fake.calls) == 2
  assert len(fake.calls[0]["starts"]) == len(fake.calls[1]["starts"]) == 18
  assert (fake.calls[0]["budget"] > 0).all()
  assert (fake.calls[1]["budget"][:9] > 0).all() and (fake.calls[1]["budget"][9:] == 0).all()
  fns = ptasks.task_fns(task)
  ok_fn = ptasks.candidate_ok(task, fns)
  first = 0
  for s in range(3):
    e = rec["scenes"][str(s)]
    call = fake.calls[s // 2]
    si, gi = np.array(e["start_index"]), np.array(e["goal_index"])
    assert len(si) == len(gi) == 3 and e["num_pairs"] == 9
    # The candidates pass the scene mask and the planner's check; pairs are start-major.
    sp = ptasks.stack_params([ptasks.scene_params(task, scenes.obstacles[s])])
    assert np.asarray(ok_fn(scenes.start_q[s, si][None], sp)).all()
    assert np.asarray(ok_fn(scenes.goal_q[s, gi][None], sp)).all()
    assert scenes.start_mask[s, si].all() and scenes.goal_mask[s, gi].all()
    lo = first if s < 2 else 0
    np.testing.assert_array_equal(call["starts"][lo:lo + 9], np.repeat(scenes.start_q[s, si], 3, 0))
    np.testing.assert_array_equal(call["goals"][lo:lo + 9], np.tile(scenes.goal_q[s, gi], (3, 1)))
    np.testing.assert_array_equal(call["boxes"][lo:lo + 9],
                                  np.repeat(np.asarray(sp.boxes), 9, 0))  # the scene's obstacles
    first += 9
    dj = np.linalg.norm(scenes.start_q[s, si][:, None] - scenes.goal_q[s, gi][None], axis=-1)
    np.testing.assert_array_equal(e["connected"], (dj < fake.threshold).astype(int))
    np.testing.assert_allclose(e["joint_distance"], dj, rtol=1e-6)
    fm = query.FeatureModel.load(bundle_dir)
    fd = np.linalg.norm(np.asarray(fm.embed(scenes.start_q[s, si]))[:, None]
                        - np.asarray(fm.embed(scenes.goal_q[s, gi]))[None], axis=-1)
    np.testing.assert_allclose(e["feature_distance"], fd, rtol=1e-5, atol=1e-6)
    for strategy, pick in e["top1"].items():
      a, b = e["start_index"].index(pick["start_index"]), e["goal_index"].index(pick["goal_index"])
      assert pick["connected"] == bool(e["connected"][a][b]), strategy
    # Joint top-1 = the smallest joint distance, connected whenever any pair is.
    assert e["top1"]["joint"]["connected"] == bool(np.any(e["connected"]))
  keys = np.concatenate([fake.calls[0]["keys"], fake.calls[1]["keys"][:9]])
  assert len({tuple(k) for k in keys}) == 27  # one key per pair

  sm = rec["summary"]
  assert sm["pairs"] == 27 and sm["scenes"] == 3
  y = np.concatenate([np.ravel(rec["scenes"][str(s)]["connected"]) for s in range(3)])
  dj = np.concatenate([np.ravel(rec["scenes"][str(s)]["joint_distance"]) for s in range(3)])
  assert sm["connected"] == y.sum() and 0 < y.sum() < 27
  assert sm["auc"]["joint"]["pooled"] == 1.0  # the fake's verdict is a joint-distance cut
  assert sm["auc"]["joint"]["pooled"] == brute_auc(-dj, y)
  assert sm["top1"]["joint"]["success"] == sm["top1"]["oracle"]["success"]
  assert sum(b["count"] for b in sm["calibration"]["bins"]) == 27
  assert sm["status_counts"] == {"SOLVED": int(y.sum()), "TIMEOUT": int(27 - y.sum())}
  on_disk = json.loads(allpairs.record_path(tmp_path, TASK).read_text())
  assert on_disk["summary"] == json.loads(json.dumps(sm)) and on_disk["environment"]["device"]
  written = allpairs.write_report(on_disk, tmp_path)
  assert [p.suffix for p in written] == [".md", ".png"] and all(p.stat().st_size for p in written)
  md = written[0].read_text()
  assert "| Joint-Space (-joint distance) | 1.000 |" in md
  e0 = rec["scenes"]["0"]
  assert f"| 0 | 9 | {int(np.sum(e0['connected']))} |" in md and sm["scene_ids"] == [0, 1, 2]
  assert not list(tmp_path.glob("*.tmp"))

  # Resume: nothing left to plan; other settings are refused.
  def no_plan(*a, **k):
    raise AssertionError("planned again")
  again = allpairs.run(TASK, plan_fn=no_plan, command="resumed", **kw)
  assert again["summary"] == rec["summary"]
  assert again["environment"]["command"] != "resumed"  # the planning run's environment stays
  assert again["scoring"]["command"] == "resumed"  # ... and the re-scoring run is named
  assert "scored by commit" in allpairs.write_report(again, tmp_path)[0].read_text()
  with pytest.raises(allpairs.AllPairsError, match="other settings"):
    allpairs.run(TASK, plan_fn=no_plan, **{**kw, "time_limit": 5.0})


def test_bad_inputs_are_refused(tmp_path, bundle_dir):
  kw = dict(out=tmp_path, progress=False, log=lambda *a: None)
  with pytest.raises(allpairs.AllPairsError, match="unknown task 'quadruple'; valid: "):
    allpairs.run("quadruple", **kw)
  with pytest.raises(allpairs.AllPairsError, match="no model bundle at .*python -m jaxconn.train"):
    allpairs.run(TASK, checkpoint=str(tmp_path / "nothing"), **kw)
  broken = tmp_path / "broken.bundle"
  broken.write_bytes(b"JAXCONN-BUNDLE\n{}")
  with pytest.raises(allpairs.AllPairsError, match=f"{broken}: corrupt bundle header"):
    allpairs.run(TASK, checkpoint=str(broken), **kw)
  with pytest.raises(SystemExit, match="jaxconn.allpairs: unknown task"):
    allpairs.main(["--task", "quadruple", "--out", str(tmp_path)])
  scenes = scenes_lib.load_scenes(TASK)
  empty = dataclasses.replace(scenes, start_mask=np.zeros_like(scenes.start_mask))
  with pytest.raises(allpairs.AllPairsError, match="none of the first 2 scenes"):
    allpairs.run(TASK, num_scenes=2, checkpoint=str(bundle_dir), scenes=empty,
                 plan_fn=FakePlanner(1.0), **kw)


def test_scene_ids_pick_the_scenes_studied(tmp_path, bundle_dir):
  # --scene-ids studies exactly those scenes (e.g. the ones a benchmark failed), in id order.
  scenes = scenes_lib.load_scenes(TASK)
  fake = FakePlanner(1.0)
  kw = dict(time_limit=2.0, max_candidates=2, checkpoint=str(bundle_dir), out=tmp_path,
            progress=False, scenes=scenes, log=lambda *a: None)
  rec = allpairs.run(TASK, plan_fn=fake, scene_ids=[3, 1, 3], **kw)
  assert sorted(rec["scenes"]) == ["1", "3"] and rec["summary"]["scene_ids"] == [1, 3]
  planned = np.concatenate([c["starts"][c["budget"] > 0] for c in fake.calls])
  want = np.concatenate([np.repeat(scenes.start_q[s, rec["scenes"][str(s)]["start_index"]],
                                   len(rec["scenes"][str(s)]["goal_index"]), 0) for s in (1, 3)])
  np.testing.assert_array_equal(planned, want)
  n = len(scenes.obstacles)
  for bad in ([n], [-1], []):
    with pytest.raises(allpairs.AllPairsError, match=f"the task has scenes 0-{n - 1}"):
      allpairs.run(TASK, plan_fn=fake, scene_ids=bad, **kw)
  with pytest.raises(SystemExit):
    allpairs.main(["--task", TASK, "--scene-ids", "1,x", "--out", str(tmp_path)])


def test_tree_growth_option_reaches_the_planner(tmp_path, bundle_dir):
  # --max-capacity goes into the planner's config (and the record's settings); below the
  # starting capacity it is refused. Fixed trees that fill are named in the report.
  kw = dict(num_scenes=1, time_limit=2.0, max_candidates=2, checkpoint=str(bundle_dir),
            progress=False, log=lambda *a: None)
  fake = FakePlanner(1e9)
  rec = allpairs.run(TASK, plan_fn=fake, out=tmp_path / "grow", capacity=512, max_capacity=4096, **kw)
  assert {(c["cfg"].capacity, c["cfg"].max_capacity) for c in fake.calls} == {(512, 4096)}
  assert rec["settings"]["planner_config"]["max_capacity"] == 4096
  with pytest.raises(allpairs.AllPairsError, match="max_capacity 256 is below capacity 512"):
    allpairs.run(TASK, plan_fn=fake, out=tmp_path / "bad", capacity=512, max_capacity=256, **kw)

  def full(fns, cfg, starts, goals, params, lower, upper, keys, **k):
    r = FakePlanner(0.0)(fns, cfg, starts, goals, params, lower, upper, keys, **k)
    return dataclasses.replace(r, status=np.where(np.asarray(k["max_iters"]) > 0, cbirrt.Status.FULL, r.status))

  rec = allpairs.run(TASK, plan_fn=full, out=tmp_path / "full", capacity=512, **kw)
  assert rec["summary"]["status_counts"]["FULL"] == rec["summary"]["pairs"] > 0
  text = allpairs.write_report(rec, tmp_path / "full")[0].read_text()
  assert f"{rec['summary']['pairs']} pairs filled their 512-node trees" in text
