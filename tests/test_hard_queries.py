"""bench/hard_queries.py: the benchmark's own picks for the chosen scenes, mapped back to their ids."""

import importlib.util
import json
import pathlib

import numpy as np
import pytest

from jaxconn import bench
from jaxconn import scenes as scenes_lib

from test_bench import fake_result

_PATH = pathlib.Path(__file__).resolve().parents[1] / "bench" / "hard_queries.py"
_spec = importlib.util.spec_from_file_location("hard_queries", _PATH)
hard_queries = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(hard_queries)


def test_picks_lanes_and_scene_ids_are_the_benchmarks(tmp_path):
  name, ids = "fixed_orientation", [52, 3]
  full = scenes_lib.load_scenes(name)
  seen = []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    seen.append((np.asarray(starts), np.asarray(goals), kw.get("lanes"), kw.get("max_iters")))
    return fake_result(starts, goals, np.array([True, False] * (len(starts) // 2)), fail=0)

  out = tmp_path / "hq"
  summary = hard_queries.main(["--task", name, "--scene-ids", ",".join(map(str, ids)),
                               "--strategy", "random,joint", "--lanes", "3", "--time-limit", "7",
                               "--max-iterations", "50", "--out", str(out), "--check", "0",
                               "--no-progress"], plan_fn=fake_plan)
  # The picks are those of the benchmark on the full scene set (Random drawn per scene id).
  want = {}
  for s in ("random", "joint"):
    i, j = bench.select_pairs(s, full.start_q[ids], full.start_mask[ids], full.goal_q[ids],
                              full.goal_mask[ids], scene_ids=ids)
    want.update({(sid, s): (int(a), int(b)) for sid, a, b in zip(ids, i, j)})
  got = {(r["scene"], r["strategy"]): (r["start_index"], r["goal_index"]) for r in summary["queries"]}
  assert got == want and len(got) == 4
  assert want[(52, "random")] != want[(52, "joint")]  # the two strategies really differ here
  # What was planned: those pairs' configurations, with the lanes and the budget asked for.
  (starts, goals, lanes, budget), = seen
  assert lanes == 3 and budget == 50 and len(starts) == 4
  planned = {tuple(np.round(np.concatenate([a, b]), 6)) for a, b in zip(starts, goals)}
  assert planned == {tuple(np.round(np.concatenate([full.start_q[sid, a], full.goal_q[sid, b]]), 6))
                     for (sid, _), (a, b) in want.items()}
  # Files: the summary on disk is what main returned; the table names the benchmark's ids.
  disk = json.loads((out / "hard_queries.json").read_text())
  assert disk["queries"] == summary["queries"] and disk["scene_ids"] == ids
  assert disk["lanes"] == 3 and disk["scenes"] == full.fingerprint()
  table = (out / "hard_queries.md").read_text()
  for (sid, s), (a, b) in want.items():
    assert f"| {sid} | {s} | ({a}, {b}) |" in table
  assert {r["status"] for r in summary["queries"]} == {"SOLVED", "TIMEOUT"}
  # The subset the records ran on is saved beside them (bench/check_paths.py --scenes-path).
  sub = scenes_lib.load_scenes(name, out / "scenes")
  record = json.loads(bench.record_path(out, name, "cbirrt", "joint").read_text())
  assert sub.fingerprint() == record["settings"]["scenes"] != full.fingerprint()
  np.testing.assert_array_equal(sub.goal_q, full.goal_q[ids])


@pytest.mark.parametrize("args, message", [
    (["--scene-ids", "3,3"], "distinct ids"),
    (["--scene-ids", "100"], "outside 0..99"),
    (["--scene-ids", "3", "--strategy", "best"], "unknown strategies"),
])
def test_bad_arguments_are_named(tmp_path, args, message):
  def no_plan(*a, **k):
    raise AssertionError("planned")
  with pytest.raises(SystemExit, match=message):
    hard_queries.main(["--task", "fixed_orientation", "--out", str(tmp_path), *args], plan_fn=no_plan)
