"""jaxconn.bench --scene-ids and bench/merge_records.py: disjoint runs merge into the full run."""

import importlib.util
import json
import pathlib
import shutil

import numpy as np
import pytest

from jaxconn import bench
from jaxconn import scenes as scenes_lib

from test_bench import fake_result

_PATH = pathlib.Path(__file__).resolve().parents[1] / "bench" / "merge_records.py"
_spec = importlib.util.spec_from_file_location("merge_records", _PATH)
merge_records = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(merge_records)

NAME = "fixed_orientation"
STRATS = ("random", "joint")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
  """One run over scenes 0-3 and two over {2, 0} and {1, 3}, with a fake planner that solves a
  query by its key alone (so a query planned elsewhere ends the same)."""
  root = tmp_path_factory.mktemp("runs")
  scenes = scenes_lib.load_scenes(NAME)
  seen = {}

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    keys = np.asarray(keys)
    seen.setdefault(run, []).append((np.asarray(starts), np.asarray(goals), keys))
    return fake_result(starts, goals, keys[:, 1] % 2 == 0, fail=0)

  kw = dict(strategies=STRATS, time_limit=1.0, scenes=scenes, check=0, progress=False,
            plan_fn=fake_plan, batch_queries=1)
  for run, ids in (("full", None), ("a", [2, 0]), ("b", [1, 3])):
    bench.run_task(NAME, out=root / run, num_scenes=4, scene_ids=ids, **kw)
  return root, seen


def _rec(folder, strategy):
  return json.loads(bench.record_path(folder, NAME, "cbirrt", strategy).read_text())


def test_scene_ids_plan_exactly_the_full_runs_queries(runs):
  root, seen = runs
  for s in STRATS:
    full, a, b = (_rec(root / r, s)["queries"] for r in ("full", "a", "b"))
    assert sorted(a, key=int) == ["0", "2"] and sorted(b, key=int) == ["1", "3"]
    assert {**a, **b} == full  # same picks, statuses, path files, scene files
  # Same starts, goals and PRNG keys per query: batch by batch (one query each), in order
  full_calls = seen["full"]
  order = {"a": [0, 2], "b": [1, 3]}
  for run, ids in order.items():
    for k, sid in enumerate(ids):
      for strat in range(len(STRATS)):
        got = seen[run][len(STRATS) * k + strat]
        want = full_calls[len(STRATS) * sid + strat]
        for x, y in zip(got, want):
          np.testing.assert_array_equal(x, y)


def test_merge_gives_the_full_record_and_tables(runs, tmp_path):
  root, _ = runs
  out = tmp_path / "merged"
  assert merge_records.main([str(out), str(root / "a"), str(root / "b")]) == 0
  for s in STRATS:
    merged, full = _rec(out, s), _rec(root / "full", s)
    assert merged["queries"] == full["queries"]
    assert list(merged["queries"]) == ["0", "1", "2", "3"]
    assert merged["settings"] == full["settings"]
    assert [(m["from"], m["scenes"]) for m in merged["merged"]] == [
        (str(root / "a"), [0, 2]), (str(root / "b"), [1, 3])]
    for e in merged["queries"].values():
      assert (out / e["scene_xml"]).read_bytes() == (root / "full" / e["scene_xml"]).read_bytes()
      if e["waypoints"]:
        np.testing.assert_array_equal(bench.load_path(out / e["waypoints"]),
                                      bench.load_path(root / "full" / e["waypoints"]))
  # the per-scene MJCFs' shared base came along, so MuJoCo loads them from the merged folder
  import mujoco
  mujoco.MjModel.from_xml_path(str(out / merged["queries"]["3"]["scene_xml"]))
  assert (out / "table1.md").is_file()
  # merging is incremental (OUT's record is one more source) and a repeated source changes nothing
  before = _rec(out, "joint")
  merge_records.merge(out, [root / "a"], log=lambda *_: None)
  assert _rec(out, "joint") == before


def test_merge_refuses_what_is_not_one_benchmark(runs, tmp_path):
  root, _ = runs
  quiet = dict(log=lambda *_: None)
  # another setting (here: the time limit) -> not the same queries
  other = tmp_path / "other"
  shutil.copytree(root / "b", other)
  rec = _rec(other, "joint")
  rec["settings"]["time_limit"] = 2.0
  bench._write_json(bench.record_path(other, NAME, "cbirrt", "joint"), rec)
  with pytest.raises(merge_records.MergeError, match="settings"):
    merge_records.merge(tmp_path / "m1", [root / "a", other], **quiet)
  # another commit -> not one setup
  rec = _rec(root / "b", "joint")
  rec["environment"]["git_commit"] = "0000000"
  bench._write_json(bench.record_path(other, NAME, "cbirrt", "joint"), rec)
  with pytest.raises(merge_records.MergeError, match="git_commit"):
    merge_records.merge(tmp_path / "m2", [root / "a", other], **quiet)
  # the same scene with another result
  rec = _rec(root / "full", "joint")
  rec["queries"]["0"]["iterations"] += 1
  bench._write_json(bench.record_path(other, NAME, "cbirrt", "joint"), rec)
  with pytest.raises(merge_records.MergeError, match="scene 0"):
    merge_records.merge(tmp_path / "m3", [root / "a", other], **quiet)
  # a path file the record names but the folder lacks
  shutil.rmtree(other)
  shutil.copytree(root / "b", other)
  solved = next(e for s in STRATS for e in _rec(other, s)["queries"].values() if e["waypoints"])
  (other / solved["waypoints"]).unlink()
  with pytest.raises(merge_records.MergeError, match="missing"):
    merge_records.merge(tmp_path / "m4", [other], **quiet)
  # no records at all, and the command line's exit status
  assert merge_records.main([str(tmp_path / "m5"), str(tmp_path)]) == 2


def test_scene_ids_bad_input_names_the_problem(tmp_path):
  parse = bench.scene_id_list
  assert parse("0-3,7") == [0, 1, 2, 3, 7] and parse(" 5 ") == [5]
  for bad, what in (("3-1", "empty"), ("1,x", "no scene index"), ("2,1-3", "twice"),
                    ("", "no scene index")):
    with pytest.raises(Exception, match=what):
      parse(bad)
  with pytest.raises(SystemExit):
    bench.main(["--task", NAME, "--scene-ids", "4-2", "--out", str(tmp_path)])
  scenes = scenes_lib.load_scenes(NAME)
  kw = dict(strategies=("joint",), scenes=scenes, check=0, progress=False, out=tmp_path,
            plan_fn=lambda *a, **k: pytest.fail("planned"))
  with pytest.raises(bench.BenchError, match=r"\[100\] are not in the scene file .*0-99.*--scene-ids"):
    bench.run_task(NAME, scene_ids=[3, 100], **kw)
  with pytest.raises(bench.BenchError, match="distinct"):
    bench.run_task(NAME, scene_ids=[3, 3], **kw)
  with pytest.raises(bench.BenchError, match="non-empty list of integers"):
    bench.run_task(NAME, scene_ids=[1.5], **kw)


# ------------------------------------------------------------ bench/cpu_parallel.py ---

_CP = pathlib.Path(__file__).resolve().parents[1] / "bench" / "cpu_parallel.py"
_cspec = importlib.util.spec_from_file_location("cpu_parallel", _CP)
cpu_parallel = importlib.util.module_from_spec(_cspec)
_cspec.loader.exec_module(cpu_parallel)


def test_cpu_parallel_splits_interleaved_and_refuses_its_own_flags(tmp_path, capsys):
  assert cpu_parallel.split(7, 3) == [[0, 3, 6], [1, 4], [2, 5]]
  assert cpu_parallel.split(2, 4) == [[0], [1]]
  assert sorted(sum(cpu_parallel.split(100, 16), [])) == list(range(100))
  base = ["--task", NAME, "--cores", "0", "--out", str(tmp_path)]
  for extra, what in ((["--", "--scene-ids", "1"], "--scene-ids"),
                      (["--", "--batch-scenes", "2"], "--batch-scenes")):
    with pytest.raises(SystemExit):
      cpu_parallel.main(base + extra)
    assert what in capsys.readouterr().err
  with pytest.raises(SystemExit):
    cpu_parallel.main(["--task", NAME, "--cores", "0,100000", "--out", str(tmp_path)])
  assert "not usable here" in capsys.readouterr().err


def test_cpu_parallel_runs_pinned_parts_and_merges_them(tmp_path):
  """A real benchmark process (Joint-Space, scenes 0 and 1, 2 s limit) pinned to one core
  (one part: a second would double the test's compilation; the merge of several parts is
  tested above); the merged record holds both scenes and says where they ran."""
  import os
  import subprocess
  import sys
  cores = sorted(os.sched_getaffinity(0))[:1]
  out = tmp_path / "cp"
  res = subprocess.run(
      [sys.executable, str(_CP), "--task", NAME, "--strategy", "joint", "--scenes", "2",
       "--cores", ",".join(map(str, cores)), "--out", str(out), "--report-s", "5",
       "--", "--time-limit", "2", "--check", "1", "--max-capacity", "0"],
      capture_output=True, text=True, timeout=900)
  assert res.returncode == 0, res.stderr[-3000:]
  assert "(2 of 2 queries); merging" in res.stdout, res.stdout[-2000:]
  merged = _rec(out, "joint")
  parts = cpu_parallel.split(2, len(cores))
  assert list(merged["queries"]) == ["0", "1"]
  assert [m["scenes"] for m in merged["merged"]] == parts
  for m, ids in zip(merged["merged"], parts):
    assert m["environment"]["host_cores"] == 1  # pinned
    assert f"--scene-ids {','.join(map(str, ids))} --batch-queries 1" in m["environment"]["command"]
  assert (out / "table1.md").is_file() and (out / "parts" / "p0.log").is_file()
